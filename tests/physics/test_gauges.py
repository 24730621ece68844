"""Gauges and contact pressures against hydrostatics; gauges are passive."""

import dataclasses

import numpy as np
import pytest

import sphstudy
from sphstudy import theory
from sphstudy.config import SolverConfig, make_run_config
from sphstudy.scenes import build_scene
from sphstudy.solver import Simulation

G = 9.81


def _hydrostatic_scene(**params):
    cfg = make_run_config("hydrostatic", {"progress": False, **params})
    return build_scene(cfg.scene, cfg.params, cfg.solver), cfg.solver


def test_gauges_are_passive_bitwise():
    scene, solver = _hydrostatic_scene(spacing=0.05)
    bare = dataclasses.replace(scene, gauges=(), segments=())
    a, b = Simulation(scene, solver), Simulation(bare, solver)
    for t in np.linspace(0.01, 0.2, 8):
        a.advance_to(t)
        b.advance_to(t)
        a.gauge_pressures(dry_sum=0.1)            # reading a gauge must not touch the fluid
    np.testing.assert_array_equal(a.fluid.pos, b.fluid.pos)
    np.testing.assert_array_equal(a.fluid.rho, b.fluid.rho)
    assert a.steps == b.steps


def test_adding_ratios_leaves_other_gauges_unchanged():
    small = sphstudy.run("hydrostatic", spacing=0.05, end_time=0.1, ratios="1,2",
                         progress=False)
    large = sphstudy.run("hydrostatic", spacing=0.05, end_time=0.1, ratios="1,2,4,6",
                         progress=False)
    np.testing.assert_array_equal(small.p_gauge.values, large.p_gauge.sel(ratio=[1.0, 2.0]).values)


@pytest.fixture(scope="module")
def settled_tank():
    """40 particles over H = 1 m settled to t √(g/H) = 20; the last 20 % of the run is
    sampled 10 times and averaged (fluid-only gauges, wall-aware gauges, contact panels)."""
    scene, solver = _hydrostatic_scene(spacing=0.025, ratios="1,2,4")
    sim = Simulation(scene, solver)
    end = 20.0 * np.sqrt(1.0 / G)
    fluid, walls, contact = [], [], []
    for t in np.linspace(0.8 * end, end, 10):
        sim.advance_to(t)
        fluid.append(sim.gauge_pressures(dry_sum=0.1)[0])
        walls.append(sim.gauge_pressures(dry_sum=0.1, walls=True)[0])
        contact.append(sim.contact_pressures())
    names = [g.name for g in scene.gauges]
    return names, np.mean(fluid, 0), np.mean(walls, 0), np.mean(contact, 0), sim.h, sim.prm.c0


RATIOS = (1.0, 2.0, 4.0)


@pytest.mark.slow
def test_gauges_match_hydrostatic_pressure(settled_tank):
    names, fluid, walls, _, h, c0 = settled_tank
    for name, depth in (("P025", 0.25), ("P050", 0.5), ("P075", 0.75)):
        g = names.index(name)
        for r, ratio in enumerate(RATIOS):
            # inside the fluid (whole support 2 hg wetted): 1 % (measured 0.2–0.5 %)
            if depth > 2 * ratio * h:
                assert abs(fluid[r, g] / (1000.0 * G * depth) - 1) < 0.01
                # against the run's own Tait fluid, which is g d / (2 c0²) heavier at
                # depth: 0.6 % (measured 0.04–0.45 %; most of it is the SPH gradient's
                # lattice moment at h = 1.5 Δx, 0.26 % on a square lattice)
                tait = theory.tait_hydrostatic_pressure(depth, c0=c0)
                assert abs(fluid[r, g] / tait - 1) < 0.006
    g = names.index("BOTTOM")
    bottom = 1000.0 * G * 1.0
    # fluid-only gauge on the bottom: half its support lies in the wall, the average
    # sits ~0.4 hg up the gradient: 3 % for Π = 1, 2 (measured −0.7 %, −2.2 %; Π = 4: −5.6 %)
    for r in (0, 1):
        assert abs(fluid[r, g] / bottom - 1) < 0.03
    # with the wetted wall particles' extrapolated pressure the support is complete:
    # 3 % for every Π (measured +1.1 %, +0.3 %, −2.6 %)
    assert np.all(np.abs(walls[:, g] / bottom - 1) < 0.03)
    # away from walls both gauge kinds agree exactly (no wall particle in reach)
    np.testing.assert_array_equal(fluid[:, names.index("P050")], walls[:, names.index("P050")])


@pytest.mark.slow
def test_bottom_contact_pressure(settled_tank):
    # every bottom panel within 2 % of ρ g H (measured +0.3 %; the edge panels carry the
    # corner blocks under the side walls)
    contact = settled_tank[3]
    assert np.all(np.abs(contact / (1000.0 * G * 1.0) - 1) < 0.02)
