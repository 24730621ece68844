"""sphstudy: weakly compressible SPH for water impact, with pressure gauges.

Use as a library::

    import sphstudy
    ds = sphstudy.run("dam_break", spacing=0.0125, progress=False)
"""

import os as _os

# numba's OpenMP worker threads spin while they wait for work unless told otherwise; two
# runs on a 2-core machine then take ten times as long each (docs/accuracy.md, throughput).
# Passive waiting costs a single run nothing measurable.  Set before numba loads its
# threading layer (at the first parallel kernel), and only where the user has not chosen.
_os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
_os.environ.setdefault("KMP_BLOCKTIME", "0")

from ._version import __version__  # noqa: E402
from .config import RunConfig, SolverConfig, make_run_config
from .diagnostics import SimulationDiverged
from .fields import ConfigError
from .run import run
from .scenes import SCENES, Scene, build_scene, load_scene_file, register, scene_from_file
from .solver import Simulation

__all__ = ["ConfigError", "RunConfig", "SCENES", "Scene", "Simulation", "SimulationDiverged",
           "SolverConfig", "__version__", "build_scene", "load_scene_file", "make_run_config",
           "register", "run", "scene_from_file"]
