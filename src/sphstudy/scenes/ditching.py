"""3D guided ditching of a flat plate (SMAES / CNR-INSEAN tests; paper §5.3)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..fields import ConfigError, spec
from ..geometry import lattice_block, wall_layers
from .base import (BodySpec, Motion, Scene, SceneDescription, SolverSettings, SymmetryPlane,
                   WindowSpec, frozen_array)
from .plate import (PLATE_DEFAULTS_WHY, PLATE_SOLVER_DEFAULTS, check_clear_of_bottom,
                    plate_particles, spray_root_speed, submersion_time, surface_gauges,
                    surface_segments, tank)


@dataclass(frozen=True, kw_only=True)
class DitchingParams:
    """Parameters of the ``ditching3d`` scene (defaults: the paper's SMAES load case).

    The scene recommends ``plate.PLATE_SOLVER_DEFAULTS`` (correction ``riemann``, α = 0.1,
    no tension, slip walls; the reasons are given there).  The active window (water
    frozen 2 L ahead of the spray root and 0.75 L behind the trailing edge) changes the
    gauge, panel and force histories by at most 0.25 %, 0.33 % and 0.61 % of their peaks
    against the whole tank at Δx = 50 mm, for 1.2 × less loop time; the earlier window
    (1.25 L, 0.5 L), sized in the earlier tank, moved them by 1.4–1.8 % in this one
    (docs/accuracy.md, "The active window").
    The tank (1.5 W of water beside the plate's side edge, 0.8 L deep) is one whose
    pressures at ξ = 0.25 a larger one (2 W, 1 L) moves by under 1 % at Δx = 25 mm (the
    vertical force by 3 %); the earlier 0.5 W × 0.3 L put the gauge peaks 7 % and the force
    25 % high (docs/accuracy.md, "The ditching tank").
    """

    pitch: float = spec(10.0, "pitch angle α, leading edge up (kept constant)", "deg",
                        lo=1.0, hi=45.0)
    vx: float = spec(50.0, "horizontal speed U (kept constant)", "m/s", lo=0.0, hi=200.0)
    vz: float = spec(1.5, "vertical (downward) speed V (kept constant)", "m/s", lo=0.0,
                     hi=50.0, lo_open=True)
    spacing: float = spec(0.02, "particle spacing Δx (coarse default; paper: h = 10 mm, i.e. "
                          "Δx = 6.7 mm at h/Δx = 1.5)", "m", lo=0.0, hi=0.2, lo_open=True)
    plate_length: float = spec(1.0, "plate length L", "m", lo=0.0, hi=20.0, lo_open=True)
    plate_width: float = spec(0.5, "plate width", "m", lo=0.0, hi=10.0, lo_open=True)
    plate_thickness: float = spec(0.015, "plate thickness", "m", lo=0.0, hi=1.0, lo_open=True)
    gauges: tuple = spec((0.25,), "gauge positions ξ on the centre line (η = 0) from the "
                         "trailing edge", lo=0.0, hi=1.0)
    ratios: tuple = spec((1.0, 1.5, 2.0, 3.0, 4.0), "gauge size ratios Π = hg/h", lo=1.0,
                         hi=20.0)
    contact_area: float = spec(0.0016, "area of the square contact panel centred on each gauge",
                               "m^2", lo=0.0, hi=1.0, lo_open=True)
    tank_depth: float = spec(0.8, "water depth over the plate length", lo=0.05, hi=10.0)
    tank_side: float = spec(1.5, "water beyond the plate's side edge, over the plate width",
                            lo=0.05, hi=10.0)
    tank_ahead: float = spec(0.25, "water ahead of the leading edge's final position, over L",
                             lo=0.0, hi=10.0)
    tank_behind: float = spec(0.1, "water behind the trailing edge's start, over L", lo=0.0,
                              hi=10.0)
    end_margin: float = spec(0.5, "run past the geometric wetting of the foremost gauge by "
                             "this fraction", lo=0.0, hi=10.0)
    window_ahead: float = spec(2.0, "active window: water farther than this ahead of the "
                               "spray root (the calm level's geometric intersection with "
                               "the plate), over L, is frozen until the root comes within "
                               "it (0: no window, the whole tank is computed)",
                               lo=0.0, hi=10.0)
    window_behind: float = spec(0.75, "active window: water farther than this behind the "
                                "trailing edge, over L, is frozen once the plate has left "
                                "it (with window_ahead > 0)", lo=0.0, hi=10.0)


def build_ditching(p: DitchingParams, solver: SolverSettings) -> SceneDescription:
    """Rigid plate pitched α, advancing at U and sinking at V, half model about y = 0.

    The flow is symmetric about the plate's centre plane, so only y ≥ 0 is
    simulated, against a symmetry wall at y = 0 that rises above the plate
    (water pushed up along the plate must not cross it); the plane is declared, so the
    plate's loads include the mirrored water's.  The run ends
    ``end_margin`` after the geometric wetting time of the foremost gauge (the
    calm level reaching it, an upper bound with pile-up), so the domain is only
    as long as the plate travels by then: water from ``tank_behind`` L behind
    the trailing edge's start to ``tank_ahead`` L ahead of the final leading
    edge, ``tank_side`` widths beyond the side edge and ``tank_depth`` L deep
    (the plate penetrates only V t_end).  c0 follows from the spray-root
    speed U + V/tan α.  At t = 0 the trailing edge touches the calm level.
    """
    dx = p.spacing
    layers = wall_layers(solver.h_factor * dx, dx)
    pitch = math.radians(p.pitch)
    L = p.plate_length
    half = 0.5 * p.plate_width
    end = (1.0 + p.end_margin) * submersion_time(L, p.pitch, p.vz, max(p.gauges))
    le_end = p.vx * end + L * math.cos(pitch)
    lo = np.array([-p.tank_behind * L, 0.0, -p.tank_depth * L])
    hi = np.array([le_end + p.tank_ahead * L, half + p.tank_side * p.plate_width, 0.0])
    fluid, walls, lo, hi = tank(lo, hi, dx, layers, wall_height=4 * dx)
    pad = (layers + 2) * dx
    top = L * math.sin(pitch) + max(p.plate_thickness, layers * dx) + pad
    symmetry_top = lattice_block((lo[0] - layers * dx, -layers * dx, 4 * dx),
                                 (hi[0] + layers * dx, 0.0, top), dx)
    walls = np.vstack([walls, symmetry_top])
    local = plate_particles(L, p.plate_thickness, half, dx, layers)
    motion = Motion.constant_velocity((0.0, 0.0, 0.0), (p.vx, 0.0, -p.vz), angle=pitch)
    body = BodySpec(name="plate", local=frozen_array(local),
                    position=frozen_array([0.0, 0.0, 0.0]), angle=pitch, motion=motion)
    gauges = surface_gauges(p.gauges, L, 3)
    # overlap-weighted: the panel keeps the paper's area and centre at any spacing (with
    # centre membership its footprint was 1250 / 400 / 578 mm² at 25 / 20 / 17 mm)
    segments = surface_segments(gauges, local, edge=math.sqrt(p.contact_area), layers=layers,
                                spacing=dx)
    return SceneDescription(
        name="ditching3d", dimension=3, spacing=dx, fluid_pos=frozen_array(fluid),
        fluid_vel=frozen_array(np.zeros_like(fluid)), fluid_depth=frozen_array(-fluid[:, 2]),
        wall_pos=frozen_array(walls), domain_lo=frozen_array(lo - pad),
        domain_hi=frozen_array([hi[0] + pad, hi[1] + pad, top]),
        u_max=spray_root_speed(p.vx, p.vz, p.pitch), end_time=end, sample_rate=20000.0,
        bodies=(body,), gauges=gauges, segments=segments, ratios=tuple(p.ratios), spray_z=0.0,
        window=(WindowSpec(body=0, behind=-p.window_behind * L, ahead=p.window_ahead * L,
                           speed=p.vz / math.tan(pitch)) if p.window_ahead > 0.0 else None),
        symmetry=(SymmetryPlane(axis=1, at=0.0),))


class Ditching(Scene):
    """3D guided plate ditching after the SMAES/CNR-INSEAN tests, half model."""

    name = "ditching3d"
    Params = DitchingParams
    SOLVER_DEFAULTS = PLATE_SOLVER_DEFAULTS
    DEFAULTS_WHY = PLATE_DEFAULTS_WHY

    def check(self, p: DitchingParams, solver: SolverSettings) -> None:
        if p.plate_width / p.spacing < 8:
            raise ConfigError(f"field 'spacing' = {p.spacing!r}: the plate width must be "
                              f"resolved by at least 8 particles, i.e. <= "
                              f"{p.plate_width / 8} m")
        sink = (1.0 + p.end_margin) * max(p.gauges) * p.plate_length * math.sin(
            math.radians(p.pitch))
        check_clear_of_bottom(tank_depth=p.tank_depth, length=p.plate_length, sink=sink,
                              spacing=p.spacing)
        if p.contact_area ** 0.5 > p.plate_width:
            raise ConfigError(f"field 'contact_area' = {p.contact_area!r}: the panel must "
                              f"fit on the plate, <= {p.plate_width ** 2} m^2")

    def build(self, p: DitchingParams, solver: SolverSettings) -> SceneDescription:
        return build_ditching(p, solver)
