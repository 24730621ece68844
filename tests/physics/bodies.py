"""Scenes with rigid bodies built from the library's parts, for the body and gauge tests."""

import math

import numpy as np

from sphstudy.geometry import box_particles, lattice_block, wall_layers, wall_shell
from sphstudy.scenes.base import (BodySpec, GaugeSpec, Motion, SceneDescription, SegmentSpec,
                                  SymmetryPlane, frozen_array)

G = 9.81


def tank_with_box(*, width=1.0, depth=1.0, spacing=0.025, box=0.2, box_depth=0.5,
                  motion: Motion | None = None, box_z=None, gauges=(), ratios=(1.0, 2.0),
                  tank_height=None, h_over_dx=1.5):
    """2D tank of water with a square rigid box (centre at ``box_z`` or ``box_depth`` below
    the surface); fluid particles inside the box are removed."""
    dx = spacing
    fluid = lattice_block((0.0, 0.0), (width, depth), dx)
    zc = depth - box_depth if box_z is None else box_z
    centre = np.array([width / 2, zc])
    margin = box / 2 + 0.5 * dx
    keep = ~np.all(np.abs(fluid - centre) < margin, axis=1)
    fluid = fluid[keep]
    top = tank_height if tank_height is not None else depth + 4 * dx
    layers = wall_layers(h_over_dx * dx, dx)
    walls = wall_shell((0.0, 0.0), (width, top), dx, layers)
    local = box_particles((box, box), dx)
    motion = motion or Motion()
    bottom = np.flatnonzero(local[:, 1] < -box / 2 + layers * dx)
    seg = SegmentSpec(name="BOX_BOTTOM", body=0, members=frozen_array(bottom, np.int64),
                      center=frozen_array([0.0, -box / 2]), normal=frozen_array([0.0, -1.0]),
                      area=box)
    pad = (layers + 1) * dx
    return SceneDescription(
        name="tank_with_box", dimension=2, spacing=dx, fluid_pos=frozen_array(fluid),
        fluid_vel=frozen_array(np.zeros_like(fluid)),
        fluid_depth=frozen_array(depth - fluid[:, 1]), wall_pos=frozen_array(walls),
        domain_lo=frozen_array([-pad, -pad]), domain_hi=frozen_array([width + pad, top + 1.0]),
        u_max=math.sqrt(2 * G * depth), end_time=1.0, sample_rate=1000.0,
        bodies=(BodySpec(name="box", local=frozen_array(local), position=frozen_array(centre),
                         motion=motion),),
        gauges=tuple(gauges), segments=(seg,), ratios=tuple(ratios))


def box_in_still_water(*, dim: int, half: bool, declare: bool = True, spacing=0.025,
                       width=0.5, depth=0.4, box=0.1, box_depth=0.2):
    """A fixed square (2D) or cubic (3D) box, centre ``box_depth`` below the surface of still
    water, in a tank of ``width`` about x = y = 0.  ``half``: only the side x ≥ 0 (2D) or
    y ≥ 0 (3D) against a symmetry plane there (wall particles beyond it), which the scene
    declares if ``declare``."""
    dx = spacing
    ax = dim - 2                                  # the symmetry axis: x in 2D, y in 3D
    lo = np.array([-width / 2] * (dim - 1) + [0.0])
    hi = np.array([width / 2] * (dim - 1) + [depth])
    if half:
        lo[ax] = 0.0
    fluid = lattice_block(lo, hi, dx)
    centre = np.zeros(dim)
    centre[-1] = depth - box_depth
    fluid = fluid[~np.all(np.abs(fluid - centre) < box / 2 + 0.5 * dx, axis=1)]
    layers = wall_layers(1.5 * dx, dx)
    top = hi.copy()
    top[-1] = depth + 4 * dx
    walls = wall_shell(lo, top, dx, layers)
    local = box_particles([box] * dim, dx)
    if half:
        local = local[local[:, ax] > 0.0]
    pad = (layers + 1) * dx
    return SceneDescription(
        name="box_in_still_water", dimension=dim, spacing=dx, fluid_pos=frozen_array(fluid),
        fluid_vel=frozen_array(np.zeros_like(fluid)),
        fluid_depth=frozen_array(depth - fluid[:, -1]), wall_pos=frozen_array(walls),
        domain_lo=frozen_array(lo - pad), domain_hi=frozen_array(top + pad),
        u_max=math.sqrt(2 * G * depth), end_time=1.0, sample_rate=1000.0,
        bodies=(BodySpec(name="box", local=frozen_array(local), position=frozen_array(centre)),),
        symmetry=(SymmetryPlane(axis=ax, at=0.0),) if half and declare else ())


def bottom_gauge(box):
    return GaugeSpec(name="BOX_BOTTOM", position=frozen_array([0.0, -box / 2]), body=0)
