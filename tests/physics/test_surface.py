"""The free surface through the kernel support (numerics/surface.py): where the support
thresholds fall on a still tank's lattice; the clamp's limit and what it is for, the wedge's
contact arriving when the face reaches the water, not through a cushion of air earlier; the
reset's bound on the surface row's pressure, [0, ρ0 g 2h], and what it is for, the wedge's
surface row ahead of the jet root no longer carrying a pressure the free surface cannot hold.  The still tank and the
dam break with the clamp or the reset on run with the corrections' checks in
test_corrections.py.
"""

import numpy as np
import pytest

from sphstudy.evidence import ideal_gauge_error, wedge_root_row, wedge_scene_check
from sphstudy.numerics.eos import tait_pressure
from sphstudy.numerics.surface import free_surface_reset, wall_compression

from .helpers import simulation

DX = 0.05
H = 1.0


def test_the_threshold_separates_the_surface_rows_from_full_supports():
    # the still tank's initial lattice (h = 1.5 Δx): σ = Σ V W over water and walls is
    # 1 to the lattice's kernel-sum accuracy wherever the support is full, against the
    # walls and in the bottom corners included, and drops only within 2h of the surface
    sim = simulation("hydrostatic", spacing=DX, depth=H, width=1.0, surface_clamp=0.9)
    f = sim.fluid
    sigma = f.support + f.wall_sum
    below = H - f.pos[:, 1]
    deep = below > 2 * sim.h + 1e-9
    assert np.abs(sigma[deep] - 1.0).max() < 0.02       # measured: 1.005
    # measured by row from the surface: 0.75 (0.82 in the corners), 0.986, then 1.005
    top = below < DX                                      # the first row, Δx/2 below
    assert sigma[top].max() < 0.85
    second = (below > DX) & (below < 2 * DX)
    assert sigma[second].min() > 0.95
    # so the clamp (threshold 0.9) and the reset (0.95) reach the first row only, and all of it
    assert np.all(below[sigma < 0.9] < DX)
    assert np.all(sigma[top] < 0.95) and np.all(below[sigma < 0.95] < DX)


def test_the_reset_bounds_the_surface_rows_pressure_and_touches_nothing_else():
    sim = simulation("hydrostatic", spacing=DX, depth=H, width=1.0, surface_reset=0.95)
    f = sim.fluid
    prm = sim.prm
    below = H - f.pos[:, 1]
    top = below < DX
    # the still surface row (p = ρ0 g Δx/2 < ρ0 g 2h) is left as it is
    rho = f.rho.copy()
    assert free_surface_reset(rho, f.support, f.wall_sum, f.mass, f.h, f.active, prm) == 0
    np.testing.assert_array_equal(rho, f.rho)
    rng = np.random.default_rng(3)
    rho = prm.rho0 * (1.0 + 0.01 * rng.standard_normal(f.rho.size))  # compressed, expanded
    before = rho.copy()
    mass = f.mass.copy()
    n = free_surface_reset(rho, f.support, f.wall_sum, f.mass, f.h, f.active, prm)
    p_top = np.array([tait_pressure(r, prm)[0] for r in before[top]]) - prm.p0
    p_row = np.array([tait_pressure(r, prm)[0] for r in rho[top]]) - prm.p0
    p_max = prm.rho0 * prm.g * 2.0 * prm.h
    cap = p_top > p_max                                   # the row's compressed ones
    stretched = before[top] < prm.rho0                    # and its expanded ones
    assert n == cap.sum() + stretched.sum() and cap.sum() > 0 and stretched.sum() > 0
    np.testing.assert_allclose(p_row[cap], p_max, rtol=1e-9)    # brought back to the bound
    np.testing.assert_array_equal(rho[top][stretched], prm.rho0)   # no tension kept
    keep = ~cap & ~stretched
    np.testing.assert_array_equal(rho[top][keep], before[top][keep])   # the others: kept
    np.testing.assert_array_equal(rho[~top], before[~top])      # and nothing else changes
    np.testing.assert_array_equal(f.mass, mass)                 # the masses are never touched
    # frozen and retired particles are left as they are
    active = f.active.copy()
    active[top] = 0
    rho = before.copy()
    assert free_surface_reset(rho, f.support, f.wall_sum, f.mass, f.h, active, sim.prm) == 0
    np.testing.assert_array_equal(rho, before)
    off = simulation("hydrostatic", spacing=DX, depth=H, width=1.0)
    rho = before.copy()
    assert free_surface_reset(rho, off.fluid.support, off.fluid.wall_sum, off.fluid.mass,
                              off.fluid.h, off.fluid.active, off.prm) == 0


def test_walls_compress_only_in_full_support():
    sim = simulation("hydrostatic", spacing=DX, depth=H, width=1.0, surface_clamp=0.9)
    # compressing and cut: nothing; in full support: kept; expanding: kept
    assert wall_compression(5.0, 0.75, sim.prm) == 0.0
    assert wall_compression(5.0, 0.95, sim.prm) == 5.0
    assert wall_compression(-5.0, 0.75, sim.prm) == -5.0
    off = simulation("hydrostatic", spacing=DX, depth=H, width=1.0).prm
    assert wall_compression(5.0, 0.5, off) == 5.0


@pytest.mark.slow
def test_the_wedge_contact_no_longer_runs_ahead_through_the_air_gap():
    # Where the wedge's pressure peak runs against Wagner's c(t) (docs/accuracy.md, "Where
    # the peak runs"): at 8 mm it leads by 2.6 h, about a spacing of air between the
    # water and the 10° face magnified by π / (2 tan β) = 8.9 along it.  The clamp takes
    # the cushion away: measured (riemann) 0.20 h against 2.53 h, P1's arrival error from
    # the lead −1.6 % against −21 %.  Asserted: a third of the lead at most.
    base = wedge_root_row(0.008, correction="riemann", threads=2)
    clamp = wedge_root_row(0.008, correction="riemann", threads=2, surface_clamp=0.9)
    assert base["offset_h"] > 1.5                 # the lead it removes is there without it
    assert abs(clamp["offset_h"]) < base["offset_h"] / 3


@pytest.mark.slow
def test_the_reset_takes_the_surface_rows_excess_off_the_wedge_gauges():
    # docs/accuracy.md, "The mean excess over the ideal gauge": at 10 mm the raw Π = 2 peaks
    # of riemann stand +37 / +45 / +62 % above what an ideal gauge of the same size reads in
    # Wagner's flow (the whole excess carried by the surface row ahead of the root).  With the
    # reset, measured −8 / −12 / −10 % (the runs at 10 mm repeat to 0.1 %: no spread to allow
    # for).  Asserted: within 20 %, the bound at 4 mm, at every gauge; and the force at
    # 10 ms, which the row does not carry, within 10 % of Wagner (measured −4.4 %).
    dx = 0.01
    row = wedge_scene_check("riemann", threads=2, spacing=dx, end_time=0.02,
                            surface_reset=0.95)
    for gauge, s in (("P1", 0.15), ("P2", 0.30), ("P3", 0.45)):
        ideal = 1.0 + ideal_gauge_error(s * np.cos(np.radians(10.0)), 2.0 * 1.5 * dx)
        assert abs((1.0 + row[f"{gauge}_peak_raw"]) / ideal - 1.0) < 0.20, gauge
    assert abs(row["force_10ms_raw_wagner"]) < 0.10
