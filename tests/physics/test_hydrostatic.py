"""Still water in a tank settles to the hydrostatic pressure p = ρ0 g depth.

The measure is the kernel (Shepard) average, at points of the vertical centre
line, of the particle errors p_j − ρ0 g (H − z_j): it averages the acoustic and
disorder noise of single particles over ~30 neighbours without adding the
one-sided interpolation bias that a plain average of p_j has near the surface.
"""

import numpy as np
import pytest

from sphstudy.theory import hydrostatic_pressure

from .helpers import kernel_average, simulation

G = 9.81
H = 1.0


def _settled_profile(dim, spacing, width):
    sim = simulation("hydrostatic", dimension=dim, spacing=spacing, width=width, depth=H)
    m0 = sim.fluid.mass[np.argsort(sim.fluid.ids)].copy()
    sim.advance_to(20.0 * np.sqrt(H / G))          # t √(g/H) = 20
    f = sim.fluid
    depth = np.arange(2.5 * spacing, H - 0.5 * spacing + 1e-12, spacing / 2)
    pts = np.tile(np.full(dim, width / 2), (depth.size, 1))
    pts[:, -1] = H - depth
    err = kernel_average(sim, pts, f.p - hydrostatic_pressure(H - f.pos[:, -1]))
    return sim, m0, depth, err / hydrostatic_pressure(depth)


@pytest.mark.slow
def test_hydrostatic_tank_2d():
    # 40 particles over H, h = 1.5 Δx
    sim, m0, depth, rel = _settled_profile(2, 0.025, 1.0)
    h = sim.h
    assert np.abs(sim.fluid.vel).max() < 0.01 * np.sqrt(G * H)
    # below the kernel-truncated surface layer (depth >= 3h): within 1 % (measured 0.94 %)
    assert np.abs(rel[depth >= 3 * h]).max() < 0.01
    # between the top two layers and 3h the error is a ~10 Pa offset of the surface layer:
    # within 0.2 % of ρ0 g H absolute (measured 0.11 %), up to 1.8 % relative
    near = (depth > 2 * 0.025) & (depth < 3 * h)
    assert np.abs(rel[near] * depth[near] / H).max() < 0.002
    # mass is carried by the particles: every particle keeps its mass bit for bit
    # (compared by particle id, since the cell sort reorders the arrays)
    np.testing.assert_array_equal(sim.fluid.mass[np.argsort(sim.fluid.ids)], m0)


@pytest.mark.slow
def test_hydrostatic_tank_3d():
    # 16 particles over H, tank 0.5 m × 0.5 m; the criterion is 2 % (measured 1.2 %)
    sim, m0, depth, rel = _settled_profile(3, 0.0625, 0.5)
    assert np.abs(sim.fluid.vel).max() < 0.01 * np.sqrt(G * H)
    assert np.abs(rel[depth > 2 * 0.0625]).max() < 0.02
    np.testing.assert_array_equal(sim.fluid.mass[np.argsort(sim.fluid.ids)], m0)
