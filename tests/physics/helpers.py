"""Small helpers shared by the physics tests."""

import numpy as np

from sphstudy.config import make_run_config
from sphstudy.numerics.smoothing import wendland_c2_alpha
from sphstudy.scenes import build_scene
from sphstudy.solver import Simulation

from ..twins import kernel_average_brute_force


def simulation(scene: str, **overrides) -> Simulation:
    cfg = make_run_config(scene, {"progress": False, **overrides})
    return Simulation(build_scene(cfg.scene, cfg.params, cfg.solver),
                      cfg.solver)


def kernel_average(sim: Simulation, points: np.ndarray, values: np.ndarray, *,
                   h: float | None = None) -> np.ndarray:
    """Shepard average of a fluid particle field at ``points`` with smoothing length ``h``
    (m; default the fluid's, the largest under more than one spacing)."""
    f = sim.fluid
    h = sim.h if h is None else h
    out = np.empty(points.shape[0])
    s = np.empty(points.shape[0])
    kernel_average_brute_force(points, f.pos, values, f.mass / f.rho, h,
                               wendland_c2_alpha(h, f.pos.shape[1]), out, s)
    return out
