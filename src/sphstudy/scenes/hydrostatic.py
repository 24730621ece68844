"""Still water in a tank: the hydrostatic verification scene (2D or 3D)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..fields import ConfigError, spec
from ..geometry import lattice_block, refine_cells, wall_layers, wall_shell
from .base import GaugeSpec, Scene, SceneDescription, SegmentSpec, SolverSettings, frozen_array


@dataclass(frozen=True, kw_only=True)
class HydrostaticParams:
    """Parameters of the ``hydrostatic`` scene."""

    dimension: int = spec(2, "spatial dimension", choices=(2, 3))
    width: float = spec(1.0, "tank width (x, and y in 3D)", "m", lo=0.0, hi=100.0, lo_open=True)
    depth: float = spec(1.0, "water depth H", "m", lo=0.0, hi=100.0, lo_open=True)
    spacing: float = spec(0.025, "particle spacing Δx (must divide depth and width)", "m",
                          lo=0.0, hi=10.0, lo_open=True)
    ratios: tuple = spec((1.0, 2.0, 4.0), "gauge size ratios Π = hg/h", lo=1.0, hi=20.0)
    segment_length: float = spec(0.25, "edge of the contact panels tiling the tank bottom", "m",
                                 lo=0.0, hi=100.0, lo_open=True)
    refine_depth: float = spec(0.0, "depth of a surface layer of finer particles, spacing "
                               "Δx / refine_ratio (0: none; a multiple of Δx, < depth)", "m",
                               lo=0.0, hi=100.0)
    refine_ratio: int = spec(2, "Δx over the fine layer's spacing", choices=(2, 3, 4))


def build_hydrostatic(p: HydrostaticParams, solver: SolverSettings) -> SceneDescription:
    """Tank of width ``width`` filled to ``depth`` with water at rest.

    The fluid starts in hydrostatic balance (p = ρ0 g (H − z)), so it only has
    to settle the discretisation error.  Gauges P025, P050, P075 sit on the
    centre line 0.25 H, 0.5 H, 0.75 H below the surface, gauge BOTTOM on the
    tank bottom; contact panels of edge ``segment_length`` tile the bottom.  Walls rise 4Δx above the surface;
    the domain box is the tank plus half a depth of headroom.  The expected
    flow speed u_max = √(2 g H) sets c0 (the free-fall speed over H).  With
    ``refine_depth`` > 0 the cells of the top ``refine_depth`` hold ``refine_ratio``^dim
    particles of spacing Δx / ``refine_ratio`` each (:func:`~sphstudy.geometry.refine_cells`):
    the still tank across a change of resolution, with the fine gauges in it.
    """
    dx = p.spacing
    g = solver.gravity
    d = p.dimension
    lo = np.zeros(d)
    hi = np.full(d, p.width)
    hi[-1] = p.depth
    fluid = lattice_block(lo, hi, dx)
    fine = dx / p.refine_ratio
    fluid_dx = None
    if p.refine_depth > 0.0:
        fluid, fluid_dx = refine_cells(fluid, dx, fluid[:, -1] > p.depth - p.refine_depth,
                                       p.refine_ratio)
    tank_hi = hi.copy()
    tank_hi[-1] = p.depth + 4 * dx
    layers = wall_layers(solver.h_factor * dx, dx)
    walls = wall_shell(lo, tank_hi, dx, layers)
    wall_dx = None
    if p.refine_depth > 0.0:
        # the side walls beside the fine layer are as fine as it: a coarse wall particle
        # would face ratio^(dim-1) fine fluid particles and let them pass between its rows
        walls, wall_dx = refine_cells(walls, dx, walls[:, -1] > p.depth - p.refine_depth,
                                      p.refine_ratio)
    pad = (layers + 1) * dx
    dom_lo = lo - pad
    dom_hi = tank_hi + pad
    dom_hi[-1] = tank_hi[-1] + 0.5 * p.depth
    depth = p.depth - fluid[:, -1]
    centre = np.full(d, p.width / 2)
    gauges = []
    for name, frac in (("P025", 0.25), ("P050", 0.5), ("P075", 0.75), ("BOTTOM", 1.0)):
        x = centre.copy()
        x[-1] = p.depth * (1.0 - frac)
        in_fine = p.refine_depth > 0.0 and frac * p.depth < p.refine_depth
        gauges.append(GaugeSpec(name=name, position=frozen_array(x),
                                spacing=fine if in_fine else None))
    return SceneDescription(
        name="hydrostatic", gauges=tuple(gauges), ratios=tuple(p.ratios),
        segments=bottom_segments(walls, p.width, p.segment_length), dimension=d, spacing=dx,
        fluid_pos=frozen_array(fluid), fluid_vel=frozen_array(np.zeros_like(fluid)),
        fluid_depth=frozen_array(depth), wall_pos=frozen_array(walls),
        domain_lo=frozen_array(dom_lo), domain_hi=frozen_array(dom_hi),
        u_max=math.sqrt(2 * g * p.depth), end_time=20.0 * math.sqrt(p.depth / g),
        sample_rate=50.0 / math.sqrt(p.depth / g) / 10.0,
        fluid_spacing=None if fluid_dx is None else frozen_array(fluid_dx),
        wall_spacing=None if wall_dx is None else frozen_array(wall_dx))


def bottom_segments(walls: np.ndarray, width: float, edge: float) -> tuple:
    """Contact panels of edge ``edge`` (m) tiling the tank bottom [0, width]^(dim−1).

    Members are the wall particles of the bottom slab (below the bottom face,
    all layers) whose horizontal position lies in the panel; the edge panels
    take the corner blocks under the side walls too, since the fluid in a
    corner pushes its weight partly onto them.  Normal +z, area edge^(dim−1).
    """
    d = walls.shape[1]
    n = max(1, int(round(width / edge)))
    step = width / n
    below = walls[:, -1] < 0.0
    inside = np.ones(walls.shape[0], dtype=bool)
    idx = np.clip(np.floor(walls[:, :-1] / step).astype(int), 0, n - 1)
    segs = []
    for cell in np.ndindex(*([n] * (d - 1))):
        members = np.flatnonzero(below & inside & np.all(idx == np.array(cell), axis=1))
        center = np.append((np.array(cell) + 0.5) * step, 0.0)
        normal = np.zeros(d)
        normal[-1] = 1.0
        segs.append(SegmentSpec(name="BOTTOM_" + "_".join(str(c) for c in cell),
                                members=frozen_array(members, np.int64),
                                center=frozen_array(center), normal=frozen_array(normal),
                                area=step ** (d - 1)))
    return tuple(segs)


class Hydrostatic(Scene):
    """Still water in a 2D or 3D tank, against ρ0 g depth."""

    name = "hydrostatic"
    Params = HydrostaticParams
    GRAVITY_DRIVEN = True

    def check(self, p: HydrostaticParams, solver: SolverSettings) -> None:
        if p.depth / p.spacing < 4 or p.width / p.spacing < 4:
            raise ConfigError(f"field 'spacing' = {p.spacing!r}: must resolve depth and width "
                              f"with at least 4 particles, i.e. <= {min(p.depth, p.width) / 4} m")
        if p.refine_depth > 0.0:
            n = p.refine_depth / p.spacing
            if abs(n - round(n)) > 1e-6 * n or round(n) >= round(p.depth / p.spacing):
                raise ConfigError(f"field 'refine_depth' = {p.refine_depth!r}: must be a whole "
                                  f"number of spacings ({p.spacing!r} m) below depth = "
                                  f"{p.depth!r} m, or 0")
        # the lattice rounds to whole particles: a spacing that does not divide the tank
        # moves the free surface off `depth`, and the reference depth with it
        for name in ("depth", "width"):
            n = getattr(p, name) / p.spacing
            if abs(n - round(n)) > 1e-6 * n:
                raise ConfigError(f"field 'spacing' = {p.spacing!r}: must divide {name} = "
                                  f"{getattr(p, name)} m into whole particles, e.g. "
                                  f"{getattr(p, name) / round(n)!r} m ({round(n)} particles)")

    def build(self, p: HydrostaticParams, solver: SolverSettings) -> SceneDescription:
        return build_hydrostatic(p, solver)
