"""2D guided flat-plate ditching after Smiley (1951) run 4 (paper §5.2)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..fields import ConfigError, spec
from ..geometry import wall_layers
from .base import BodySpec, Motion, Scene, SceneDescription, SolverSettings, frozen_array
from .plate import (PLATE_DEFAULTS_WHY, PLATE_SOLVER_DEFAULTS, check_clear_of_bottom,
                    plate_particles, spray_root_speed, submersion_time, surface_gauges,
                    surface_segments, tank)


@dataclass(frozen=True, kw_only=True)
class FlatPlateParams:
    """Parameters of the ``flat_plate2d`` scene (defaults: Smiley run 4).

    The scene recommends ``plate.PLATE_SOLVER_DEFAULTS`` (correction ``riemann``, α = 0.1,
    no tension, slip walls; the reasons are given there).
    """

    pitch: float = spec(6.0, "pitch angle α, leading edge up (kept constant)", "deg",
                        lo=1.0, hi=45.0)
    vx: float = spec(13.35, "horizontal speed U (kept constant by the guide)", "m/s",
                     lo=0.0, hi=200.0)
    vz: float = spec(1.77, "vertical (downward) speed V at touch-down", "m/s", lo=0.0,
                     hi=50.0, lo_open=True)
    b_over_s: float = spec(50.0, "resolution: plate width b over particle spacing s (paper "
                           "10–100, default 50: s = 6.1 mm)", lo=5.0, hi=400.0)
    plate_length: float = spec(1.524, "plate length L", "m", lo=0.0, hi=20.0, lo_open=True)
    plate_thickness: float = spec(0.018288, "plate thickness", "m", lo=0.0, hi=1.0,
                                  lo_open=True)
    plate_width: float = spec(0.3048, "plate width b (only defines the resolution b/s)", "m",
                              lo=0.0, hi=10.0, lo_open=True)
    vertical: str = spec("prescribed", "vertical motion: 'prescribed' (constant vz, as the "
                         "paper's trolley) or 'free' (the carriage mass falls under gravity and "
                         "the water load)", choices=("prescribed", "free"))
    carriage_mass: float = spec(499.0, "mass of plate and carriage for vertical='free' (Smiley: "
                                "1100 lb, recalled); per unit depth it is divided by b", "kg",
                                lo=0.0, hi=1e5, lo_open=True)
    gauges: tuple = spec((0.2, 0.4, 0.6, 0.8), "gauge positions ξ along the lower surface "
                         "from the trailing edge (0.4 is the paper's)", lo=0.0, hi=1.0)
    ratios: tuple = spec((1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 10.0), "gauge size ratios Π = hg/h",
                         lo=1.0, hi=20.0)
    segment_length: float = spec(0.0127, "length of the contact panels centred on the gauges "
                                 "(Smiley's gauge diameter)", "m", lo=0.0, hi=1.0, lo_open=True)
    tank_depth: float = spec(0.5, "water depth over the plate length", lo=0.05, hi=10.0)
    tank_ahead: float = spec(0.25, "water ahead of the leading edge's final position, over L",
                             lo=0.0, hi=10.0)
    tank_behind: float = spec(0.1, "water behind the trailing edge's start, over L", lo=0.0,
                              hi=10.0)
    end_margin: float = spec(0.05, "run past the geometric full-submersion time by this "
                             "fraction", lo=-0.9, hi=5.0)

    @property
    def spacing(self) -> float:
        """Particle spacing s = b / (b/s), m."""
        return self.plate_width / self.b_over_s


def build_flat_plate(p: FlatPlateParams, solver: SolverSettings) -> SceneDescription:
    """Rigid plate pitched α, advancing at U and sinking at V into water at rest.

    At t = 0 the trailing edge touches the calm level z = 0 at x = 0.  The
    guide locks pitch and horizontal speed; the vertical motion is prescribed
    (default, as the paper's trolley) or free with the carriage mass.  The run
    ends ``end_margin`` after the geometric full submersion (the leading edge
    reaches the calm level), which bounds the wetting with pile-up from above.
    Smallest sufficient domain: water only from ``tank_behind`` L behind the
    start of the trailing edge to ``tank_ahead`` L ahead of the final leading
    edge, and ``tank_depth`` L deep (the plate penetrates L sin α ≈ 0.1 L; the
    depth keeps the bottom beyond the wetted length's pressure field).  c0 is
    set from the spray-root speed U + V/tan α.  Spray leaving the domain above
    the calm level is retired.  The plate is a rigid slab of boundary particles
    at least one kernel support thick.
    """
    dx = p.spacing
    layers = wall_layers(solver.h_factor * dx, dx)
    pitch = math.radians(p.pitch)
    L = p.plate_length
    end = (1.0 + p.end_margin) * submersion_time(L, p.pitch, p.vz)
    le_end = p.vx * end + L * math.cos(pitch)
    lo = np.array([-p.tank_behind * L, -p.tank_depth * L])
    hi = np.array([le_end + p.tank_ahead * L, 0.0])
    fluid, walls, lo, hi = tank(lo, hi, dx, layers, wall_height=4 * dx)
    local = plate_particles(L, p.plate_thickness, None, dx, layers)
    if p.vertical == "prescribed":
        motion = Motion.constant_velocity((0.0, 0.0), (p.vx, -p.vz), angle=pitch)
    else:
        motion = Motion.dynamic(velocity=(p.vx, -p.vz), mass=p.carriage_mass / p.plate_width,
                                free=(False, True, False))
    body = BodySpec(name="plate", local=frozen_array(local), position=frozen_array([0.0, 0.0]),
                    angle=pitch, motion=motion)
    gauges = surface_gauges(p.gauges, L, 2)
    # overlap-weighted: the panel keeps Smiley's 12.7 mm and the gauge's centre at any
    # spacing, where whole columns spanned one or two spacings about the nearest column
    segments = surface_segments(gauges, local, edge=p.segment_length, layers=layers,
                                spacing=dx)
    pad = (layers + 2) * dx
    top = L * math.sin(pitch) + max(p.plate_thickness, layers * dx) + pad
    return SceneDescription(
        name="flat_plate2d", dimension=2, spacing=dx, fluid_pos=frozen_array(fluid),
        fluid_vel=frozen_array(np.zeros_like(fluid)), fluid_depth=frozen_array(-fluid[:, 1]),
        wall_pos=frozen_array(walls), domain_lo=frozen_array(lo - pad),
        domain_hi=frozen_array([hi[0] + pad, top]),
        u_max=spray_root_speed(p.vx, p.vz, p.pitch), end_time=end, sample_rate=20000.0,
        bodies=(body,), gauges=gauges, segments=segments, ratios=tuple(p.ratios), spray_z=0.0)


class FlatPlate(Scene):
    """2D guided flat-plate ditching after Smiley (1951) run 4 (paper §5.2)."""

    name = "flat_plate2d"
    Params = FlatPlateParams
    SOLVER_DEFAULTS = PLATE_SOLVER_DEFAULTS
    DEFAULTS_WHY = PLATE_DEFAULTS_WHY
    RESOLUTION = "b_over_s"
    FINER = 1

    def check(self, p: FlatPlateParams, solver: SolverSettings) -> None:
        if p.plate_length / p.spacing < 20:
            raise ConfigError(f"field 'b_over_s' = {p.b_over_s!r}: the plate length must be "
                              f"resolved by at least 20 particles, i.e. b/s >= "
                              f"{20 * p.plate_width / p.plate_length:.3g}")
        sink = (1.0 + p.end_margin) * p.plate_length * math.sin(math.radians(p.pitch))
        check_clear_of_bottom(tank_depth=p.tank_depth, length=p.plate_length, sink=sink,
                              spacing=p.spacing)

    def build(self, p: FlatPlateParams, solver: SolverSettings) -> SceneDescription:
        return build_flat_plate(p, solver)
