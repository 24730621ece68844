"""Shared parts of the guided flat-plate ditching scenes (2D Smiley plate, 3D SMAES plate).

The plate's body frame has its origin at the trailing edge of the lower
surface, x along the plate towards the leading edge, z up out of the lower
surface (y across the plate in 3D, from the centre plane).  A positive pitch α
rotates the leading edge up, so the trailing edge touches the water first.
"""

from __future__ import annotations

import math

import numpy as np

from ..config import ConfigError
from ..geometry import box_particles, lattice_block, wall_shell, whole_spacings
from .base import GaugeSpec, SegmentSpec, frozen_array

#: Solver settings the plate scenes recommend (used unless set), and why.
PLATE_SOLVER_DEFAULTS = {"correction": "riemann", "alpha": 0.1, "cavitation_pressure": 0.0,
                         "wall_alpha": 0.0}
PLATE_DEFAULTS_WHY = ("correction = riemann, as for the wedge: on the 2D Smiley plate at "
                      "b/s = 25 its peaks repeat within 0.2 % over runs perturbed by "
                      "fractions of a step, as rusanov's do, where without a correction the "
                      "Π = 2 peak at ξ = 0.4 scatters by 21 % (docs/accuracy.md, \"The "
                      "impact scenes' defaults\"); α = 0.1 and no tension, as for the "
                      "wedge: the spray sheet is a few particles thick and clumps under "
                      "tension; slip walls (wall_alpha = 0): the plate slides past the "
                      "water at about U, and wall-fluid artificial viscosity would drag it "
                      "with a stress of order α ρ c0 U")


def check_clear_of_bottom(*, tank_depth: float, length: float, sink: float,
                          spacing: float) -> None:
    """Refuse a tank (``tank_depth`` × ``length`` m deep) that the trailing edge, sinking
    ``sink`` m by the end, would reach within 4 particle spacings."""
    if tank_depth * length < sink + 4 * spacing:
        raise ConfigError(f"field 'tank_depth' = {tank_depth!r}: the trailing edge sinks "
                          f"{sink:.3g} m by the end, so the plate would hit the tank bottom; "
                          f"must be >= {(sink + 4 * spacing) / length:.3g}")


def plate_particles(length: float, thickness: float, half_width: float | None,
                    spacing: float, layers: int) -> np.ndarray:
    """Body-frame particles of a rigid plate whose lower surface is the plane z = 0.

    The particle slab is at least ``layers`` Δx thick, whatever the physical
    ``thickness`` (m): the Adami wall needs a full kernel support of boundary
    particles under the wetted face, and the dry upper face carries no load.
    In 3D (``half_width`` given, m) the slab spans y ∈ [0, half_width], the
    half of the plate on the positive side of the symmetry plane.
    """
    slab = max(thickness, layers * spacing)
    if half_width is None:
        pts = box_particles((length, slab), spacing)
        return pts + [0.5 * length, 0.5 * slab]
    pts = box_particles((length, half_width, slab), spacing)
    return pts + [0.5 * length, 0.5 * half_width, 0.5 * slab]


def surface_gauges(xis, length: float, dimension: int) -> tuple[GaugeSpec, ...]:
    """Gauges on the lower surface's centre line at relative positions ξ from the trailing edge."""
    out = []
    for xi in xis:
        pos = np.zeros(dimension)
        pos[0] = xi * length
        out.append(GaugeSpec(name=f"xi{xi:.2f}", body=0, position=frozen_array(pos)))
    return tuple(out)


def _pitch(x: np.ndarray, spacing: float) -> float:
    """The spacing (m) of a regular lattice's distinct coordinates ``x``; ``spacing``
    where there is one only."""
    n = np.unique(np.round(x / spacing, 6)).size
    return float((x.max() - x.min()) / (n - 1)) if n > 1 else spacing


def surface_segments(gauges, local: np.ndarray, *, edge: float, layers: int,
                     spacing: float) -> tuple[SegmentSpec, ...]:
    """Contact panels of edge ``edge`` (m) centred on each gauge of the lower surface.

    A member is every body particle of the slab (all ``layers``) whose column's footprint
    (its tile of the plate: the columns' pitch, near Δx, along each axis, centred on it)
    the panel overlaps, weighted by the covered fraction
    (:class:`~sphstudy.scenes.base.SegmentSpec`), and the area is the panel's own,
    edge² (edge in 2D) where it lies on the plate, at any spacing.  The pitch is the
    plate's edge over its whole number of columns (:func:`~sphstudy.geometry.box_particles`),
    so the footprints tile the plate.  On a symmetry plane (3D half model, gauge at y = 0)
    only the y ≥ 0 half of the panel exists.
    """
    dim = local.shape[1]
    normal = np.zeros(dim)
    normal[-1] = -1.0
    near_face = local[:, -1] < layers * spacing
    out = []
    for g in gauges:
        # covered fraction of each column's footprint, axis by axis: the length of
        # [x − d/2, x + d/2] ∩ [g − e/2, g + e/2] over d, d the columns' pitch along the axis
        weight = near_face.astype(np.float64)
        footprint = 1.0
        for axis in range(dim - 1):
            x = local[:, axis]
            d = _pitch(x[near_face], spacing)
            footprint *= d
            lo = np.maximum(x - 0.5 * d, g.position[axis] - 0.5 * edge)
            hi = np.minimum(x + 0.5 * d, g.position[axis] + 0.5 * edge)
            weight *= np.clip(hi - lo, 0.0, None) / d
        inside = weight > 1e-9
        w = weight[inside]
        # the area counts each column's weight once, not once per layer
        _, first = np.unique(np.round(local[inside, :-1] / spacing, 6), axis=0,
                             return_index=True)
        out.append(SegmentSpec(name=g.name, body=0,
                               members=frozen_array(np.flatnonzero(inside), np.int64),
                               center=g.position, normal=frozen_array(normal),
                               area=math.fsum(w[first]) * footprint,
                               weights=frozen_array(w)))
    return tuple(out)


def submersion_time(length: float, pitch_deg: float, vz: float, fraction: float = 1.0) -> float:
    """Time (s) for the calm level to reach ``fraction`` of the plate from the trailing edge.

    Geometric (no pile-up): the trailing edge starts at the calm level and
    sinks at ``vz``, so the point ξL is reached when vz t = ξ L sin α.  The
    pile-up of the water ahead of the plate wets it earlier, so this bounds the
    wetting time from above.
    """
    return fraction * length * math.sin(math.radians(pitch_deg)) / vz


def spray_root_speed(vx: float, vz: float, pitch_deg: float) -> float:
    """Speed of the spray root relative to the plate, U + V / tan α (m/s).

    The intersection of the sinking, advancing plate with the calm level moves
    along it at V / tan α and the plate moves at U through the water, so the
    water meets the spray root at about this speed: it sets c0.
    """
    return vx + vz / math.tan(math.radians(pitch_deg))


def tank(lo, hi, spacing: float, layers: int, *, wall_height: float) -> tuple[np.ndarray, ...]:
    """Fluid lattice filling [lo, hi] and an open-top wall shell rising ``wall_height`` above it.

    The box is first resized to whole spacings (:func:`whole_spacings`), so the calm
    surface stays at hi[-1] where the plate's trailing edge starts.  Returns the fluid,
    the walls and the resized lo, hi.
    """
    lo, hi = whole_spacings(lo, hi, spacing)
    fluid = lattice_block(lo, hi, spacing)
    top = hi.copy()
    top[-1] += wall_height
    return fluid, wall_shell(lo, top, spacing, layers), lo, hi
