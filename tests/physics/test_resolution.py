"""More than one particle spacing in a scene: a smoothing length per particle.

A scene may give each particle its own spacing Δx_i (``SceneDescription.fluid_spacing``,
``wall_spacing``, ``BodySpec.spacing``); its mass is ρ Δx_i^dim, its smoothing length
h_i = h_factor Δx_i, and every pair uses h_ij = (h_i + h_j)/2
(:func:`sphstudy.numerics.smoothing.pair_smoothing`).  The checks: one h through that
path is the uniform engine; pair forces stay antisymmetric, so momentum is conserved
across the change of resolution; a still tank with a fine surface layer stays
hydrostatic within the uniform tank's tolerances.
"""

import numpy as np
import pytest

from sphstudy.config import make_run_config
from sphstudy.fields import ConfigError
from sphstudy.geometry import lattice_block, refine_cells
from sphstudy.numerics.integrate import build_boundary_cells, evaluate_loads, evaluate_rates
from sphstudy.numerics.neighbors import support_reach
from sphstudy.scenes import build_scene
from sphstudy.solver import Simulation
from sphstudy.state import make_grid
from sphstudy.theory import hydrostatic_pressure

from .helpers import kernel_average, simulation


def test_refined_cells_keep_volume_and_lattice():
    """Each split cell holds ratio^dim particles of spacing Δx/ratio at its own cell centres:
    the volume Σ Δx_i^dim is the coarse one exactly (in binary-exact units), and the fine
    particles keep Δx/2 from the cell's faces like the coarse lattice."""
    dx = 0.25
    pts = lattice_block(np.zeros(2), np.array([1.0, 1.0]), dx)
    out, sp = refine_cells(pts, dx, pts[:, 1] > 0.5, 2)
    assert out.shape == (8 + 8 * 4, 2) and sp.shape == (40,)
    assert np.sum(sp ** 2) == 1.0
    fine = out[sp == dx / 2]
    np.testing.assert_allclose(np.unique(fine[:, 1]), [0.5625, 0.6875, 0.8125, 0.9375])
    np.testing.assert_array_equal(out[:8], pts[pts[:, 1] <= 0.5])


@pytest.mark.parametrize("dimension, spacing", [(2, 0.05), (3, 0.125)])
def test_one_h_through_the_per_particle_path_is_the_uniform_engine(dimension, spacing):
    """With every particle at the same h, the per-particle path (``multi_h`` = 1: h_ij,
    α_D(h_ij), η² and the support formed pair by pair) gives the uniform engine's rates and
    wall loads: h_ij = (h + h)/2 = h exactly and the constants are the same expressions, so
    only a different grouping by the compiler could change a last bit (1e-12 relative)."""
    out = []
    for multi in (0, 1):
        sim = simulation("hydrostatic", dimension=dimension, spacing=spacing, width=1.0,
                         depth=1.0 if dimension == 2 else 0.5, correction="riemann")
        rng = np.random.default_rng(3)
        f = sim.fluid
        f.vel[:] = rng.normal(0.0, 0.3, f.vel.shape)
        f.rho[:] *= 1.0 + rng.normal(0.0, 1e-3, f.rho.shape)
        prm = sim.prm._replace(multi_h=multi)
        evaluate_rates(f, sim.boundary, sim.grid, prm, sim.scratch, False, False)
        evaluate_loads(f, sim.boundary, sim.bodies, sim.grid, prm)
        out.append((f.acc.copy(), f.drho.copy(), f.mu.copy(), sim.boundary.force.copy()))
    for a, b in zip(*out):
        np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-12 * np.abs(a).max())


@pytest.mark.parametrize("dimension, correction", [(2, "none"), (2, "riemann"),
                                                    (3, "riemann")])
def test_momentum_is_conserved_across_a_change_of_resolution(dimension, correction):
    """Fluid with a fine layer of half the spacing, its velocities and densities disturbed:
    the fluid's Σ m_i a_i plus the walls' Σ F_b (their reaction, the same pair terms) is
    −g M ẑ, to round-off of the summed terms (1e-12 of Σ |m_i a_i|), since ∇W(h_ij) is
    antisymmetric for the pair's mean h.  The same with h_ij = h_i would miss by the pair
    terms' asymmetry, of the order of the sum itself."""
    depth = 1.0 if dimension == 2 else 0.5
    spacing = 0.05 if dimension == 2 else 0.125
    sim = simulation("hydrostatic", dimension=dimension, spacing=spacing, width=1.0,
                     depth=depth, refine_depth=depth / 2, correction=correction)
    assert sim.prm.multi_h == 1
    rng = np.random.default_rng(7)
    f, b = sim.fluid, sim.boundary
    f.vel[:] = rng.normal(0.0, 0.3, f.vel.shape)
    f.rho[:] *= 1.0 + rng.normal(0.0, 1e-3, f.rho.shape)
    evaluate_rates(f, b, sim.grid, sim.prm, sim.scratch, False, False)
    evaluate_loads(f, b, sim.bodies, sim.grid, sim.prm)
    total = (f.mass[:, None] * f.acc).sum(axis=0) + b.force.sum(axis=0)
    weight = np.zeros(dimension)
    weight[-1] = -sim.prm.g * f.mass.sum()
    scale = np.abs(f.mass[:, None] * f.acc).sum()
    np.testing.assert_allclose(total, weight, rtol=0, atol=1e-12 * scale)


@pytest.mark.parametrize("dimension", [2, 3])
def test_cells_of_the_fine_h_find_the_pairs_of_the_coarse_cells(dimension):
    """Under more than one h the cells are sized for the smallest h and each particle
    searches only as far as its widest pair reaches (h_i + h_max): a fine particle 3 cells,
    a coarse one 4 (the grid's reach, 2 × the h ratio).  On a disordered two-zone tank the
    rates and the walls' loads are those of cells sized for the largest h, where every
    particle searches the coarse window: a missed pair would change them at the pair's
    size (≈ 1e-2 of the sum), the search order only at round-off (1e-12)."""
    depth = 1.0 if dimension == 2 else 0.5
    spacing = 0.05 if dimension == 2 else 0.125
    sim = simulation("hydrostatic", dimension=dimension, spacing=spacing, width=1.0,
                     depth=depth, refine_depth=depth / 2, correction="riemann")
    f, b, prm = sim.fluid, sim.boundary, sim.prm
    assert sim.grid.reach == 4
    assert support_reach(f.h.min(), prm.h, sim.grid.inv_cell, sim.grid.reach) == 3
    rng = np.random.default_rng(11)
    f.pos[:] += rng.uniform(-0.3, 0.3, f.pos.shape) * (f.h / 1.5)[:, None]
    f.vel[:] = rng.normal(0.0, 0.3, f.vel.shape)
    out = []
    coarse = make_grid(prm.dom_lo, prm.dom_hi, 2.0 * prm.h, 2, f.pos.shape[0], b.pos.shape[0])
    for grid in (sim.grid, coarse):
        build_boundary_cells(b, grid)
        evaluate_rates(f, b, grid, prm, sim.scratch, False, False)
        evaluate_loads(f, b, sim.bodies, grid, prm)
        out.append((f.acc.copy(), f.drho.copy(), f.mu.copy(), b.force.copy(), b.p.copy()))
    for a, c in zip(*out):
        np.testing.assert_allclose(a, c, rtol=1e-12, atol=1e-12 * np.abs(c).max())


def test_a_gauge_is_sized_by_the_resolution_at_it():
    """h_g = Π h with the h of the particles around the gauge: the still tank's gauges in a
    fine layer of Δx/2 have half the h of those below it."""
    sim = simulation("hydrostatic", spacing=0.05, refine_depth=0.5)
    h = sim.prm.h
    np.testing.assert_array_equal(sim.gauge_h, [h / 2, h, h, h])     # P025 in the layer
    assert sim.prm.h == 1.5 * 0.05 and sim.fluid.h.min() == h / 2


def test_fine_layer_refusals():
    """Bad input names its field: a fine layer that is no whole number of spacings, and
    particle shifting (its anti-clumping term assumes one Δx) with more than one spacing."""
    with pytest.raises(ConfigError, match="'refine_depth'"):
        cfg = make_run_config("hydrostatic", {"spacing": 0.05, "refine_depth": 0.07})
        build_scene("hydrostatic", cfg.params, cfg.solver)
    cfg = make_run_config("hydrostatic", {"spacing": 0.05, "refine_depth": 0.25,
                                          "shifting": 0.5})
    with pytest.raises(ConfigError, match="'shifting'"):
        Simulation(build_scene("hydrostatic", cfg.params, cfg.solver), cfg.solver)


def _tank_profile(**refine):
    """The 2D tank of ``test_hydrostatic`` (H = 1 m, Δx = 25 mm, h = 1.5 Δx) at half its width,
    settled for t √(g/H) = 20: the kernel-averaged pressure error on the centre line (Pa)."""
    sim = simulation("hydrostatic", dimension=2, spacing=0.025, width=0.5, depth=1.0,
                     **refine)
    m0 = sim.by_id(sim.fluid.mass)
    sim.advance_to(20.0 * np.sqrt(1.0 / 9.81))
    f = sim.fluid
    depth = np.arange(2.5 * 0.025, 1.0 - 0.5 * 0.025 + 1e-12, 0.025 / 2)
    pts = np.tile(np.full(2, 0.25), (depth.size, 1))
    pts[:, -1] = 1.0 - depth
    err = kernel_average(sim, pts, f.p - hydrostatic_pressure(1.0 - f.pos[:, -1]))
    return sim, m0, depth, err, hydrostatic_pressure(depth)


@pytest.mark.slow
def test_tank_with_a_fine_surface_layer_stays_hydrostatic():
    """The top 0.25 m at Δx/2 (12.5 mm), the walls beside it too, the rest at 25 mm, with
    the still tank's `none`.

    No current runs (|v| < 0.01 √(gH), as in the uniform tank; measured 0.0006 m/s) and the
    fine layer, away from the change, is within the uniform tank's 1 % (measured ≤ 0.11 %,
    against up to 2.8 % of the uniform 25 mm tank there).  At the change the pressure
    carries a dipole, low above and high below, within 2.5 Δx of the coarse lattice: the sums
    Σ_j V_j ∇W(h_ij) of the particles there are not zero, and the symmetric pressure term
    balances them with a density offset proportional to the pressure (docs/accuracy.md,
    "More than one particle spacing").  It is bounded at 10 % of ρ0 g d (measured −4.5 /
    +7.7 %; ±7.8 % at Δx = 50 mm: it does not shrink with Δx, only its width does).  Below
    it the coarse water is within 1.5 % (measured 1.26 %, at the bottom, where a slow mode
    the dipole's formation set off still rings by ±30 Pa at t √(g/H) = 20; the uniform tank
    0.24 %): a bound on what the change costs, not a tolerance met as the uniform tank's.
    Every particle keeps its mass bit for bit.
    """
    sim, m0, depth, err, p_ref = _tank_profile(refine_depth=0.25)
    rel = err / p_ref
    reach = 2.5 * 0.025
    band = np.abs(depth - 0.25) <= reach
    assert np.abs(sim.fluid.vel).max() < 0.01 * np.sqrt(9.81)
    assert np.abs(rel[depth < 0.25 - reach]).max() < 0.01
    assert np.abs(rel[band]).max() < 0.10
    assert np.abs(rel[depth > 0.25 + reach]).max() < 0.015
    np.testing.assert_array_equal(sim.by_id(sim.fluid.mass), m0)


def _impact_field(**spacing):
    """The 10° wedge at 3 m/s (``wedge2d``, the scene's `riemann` defaults) in a 1.5 × 1.0
    c_end tank, at t = 4 ms: the pressure (Pa) under the face, kernel-averaged with the
    coarse run's h (12 mm) at the same 12 × 12 points for every run."""
    sim = simulation("wedge2d", tank_half_width=1.5, tank_depth=1.0, **spacing)
    sim.advance_to(0.004)
    x, z = np.meshgrid(np.linspace(0.03, 0.40, 12), np.linspace(-0.02, -0.25, 12))
    return kernel_average(sim, np.c_[x.ravel(), z.ravel()], sim.fluid.p, h=1.5 * 0.008)


@pytest.mark.slow
def test_a_fine_zone_carries_the_fine_runs_impact_pressure():
    """Δx = 8 mm with a 4 mm zone of 1.2 × 0.25 c_end (0.71 × 0.15 m) along the face gives the
    pressure field of the uniform 4 mm run, not that of the 8 mm one.

    By 4 ms the first-contact pulse (c0 = 267 m/s) has crossed the zone's bottom, 0.15 m
    down, and come back several times, and the probe points reach 0.1 m below it, so a
    change of spacing that reflected or distorted the impact's pressure would show.
    Measured, as the largest difference over the field's largest pressure (88 kPa): zone
    3.3 % (r.m.s. 1.4 %), uniform 8 mm 26 % (r.m.s. 11 %).  Where the zone's share sits was
    not located; the still tank's interface dipole (±8 % of the local pressure within 2.5
    coarse Δx of the change, ``test_tank_with_a_fine_surface_layer_stays_hydrostatic``) is
    of that order once averaged over 12 mm.  6 % bounds it with room and is a quarter of
    the coarse run's difference, so the test tells a zone that works from one that is
    merely as good as its coarse water."""
    fine = _impact_field(spacing=0.004)
    zone = _impact_field(spacing=0.008, fine_half_width=1.2, fine_depth=0.25)
    coarse = _impact_field(spacing=0.008)
    scale = np.abs(fine).max()
    assert np.abs(coarse - fine).max() / scale > 0.15
    assert np.abs(zone - fine).max() / scale < 0.06
