"""sphstudy: weakly compressible SPH for water impact, with pressure gauges.

Use as a library::

    import sphstudy
    ds = sphstudy.run("dam_break", spacing=0.0125, progress=False)
"""

from ._version import __version__
from .config import RunConfig, SolverConfig, make_run_config
from .diagnostics import SimulationDiverged
from .fields import ConfigError
from .run import run
from .scenes import SCENES, Scene, build_scene, register
from .solver import Simulation

__all__ = ["ConfigError", "RunConfig", "SCENES", "Scene", "Simulation", "SimulationDiverged",
           "SolverConfig", "__version__", "build_scene", "make_run_config", "register", "run"]
