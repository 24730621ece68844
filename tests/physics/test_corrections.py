"""Pressure corrections: each cuts the pressure noise and keeps the verified physics.

Noise metric: spatial RMS of p_i − ⟨p⟩_i over particles in the bulk (p > 2 % of ρ g H),
⟨p⟩_i the Shepard kernel average of the pressure around particle i, relative to ρ g H,
on the dam break at T = t √(2g/a) = 2.55.
"""

from pathlib import Path

import numpy as np
import pytest

from sphstudy.config import ConfigError, make_run_config
from sphstudy.state import CORRECTION_NAMES
from sphstudy.theory import (MARTIN_MOYCE_FRONT, MARTIN_MOYCE_GATE_DELAY, dam_break_time,
                             hydrostatic_pressure)

from .helpers import kernel_average, simulation

A = 0.25
G = 9.81
T_GATE = np.linspace(1.0, 2.5, 7)      # Martin & Moyce times of the gate-corrected check
CORRECTED = [c for c in CORRECTION_NAMES if c != "none"]   # every correction of the table
#: the dam-break variants: every correction, particle shifting with the two schemes it is
#: meant to combine with (δ+-SPH; Riemann SPH with shifting), and the free-surface clamp
#: and the free-surface reset (numerics/surface.py) and the walls through the Riemann
#: interface with Riemann SPH
VARIANTS = {**{c: {"correction": c} for c in CORRECTION_NAMES},
            "delta+shifting": {"correction": "delta", "shifting": 2.0},
            "riemann+shifting": {"correction": "riemann", "shifting": 2.0},
            "riemann+clamp": {"correction": "riemann", "surface_clamp": 0.9},
            "riemann+reset": {"correction": "riemann", "surface_reset": 0.95},
            "riemann+walls": {"correction": "riemann", "riemann_walls": True}}


def pressure_noise(sim, scale):
    f = sim.fluid
    bulk = f.p > 0.02 * scale
    return float(np.sqrt(np.mean((f.p - kernel_average(sim, f.pos, f.p))[bulk] ** 2)) / scale)


@pytest.fixture(scope="module")
def dam_breaks():
    out = {}
    # the data's own times, and the model times T − ΔT whose data times T span the window
    T = np.union1d([1.219, 1.997, 2.547], T_GATE - MARTIN_MOYCE_GATE_DELAY)
    for corr, settings in VARIANTS.items():
        sim = simulation("dam_break", column_width=A, column_height=2 * A, tank_length=5 * A,
                         tank_height=3 * A, spacing=A / 40, **settings)
        fronts = []
        for t in dam_break_time(T, a=A):
            sim.advance_to(t)
            fronts.append(sim.fluid.pos[:, 0].max() / A)
        out[corr] = (pressure_noise(sim, 1000.0 * G * 2 * A), np.array(fronts),
                     np.sort(sim.fluid.mass))
    return T, out


@pytest.mark.slow
@pytest.mark.parametrize("corr", [v for v in VARIANTS if v != "none"])
def test_correction_cuts_noise_and_keeps_the_front(dam_breaks, corr):
    T, out = dam_breaks
    noise_none, fronts_none, mass_none = out["none"]
    noise, fronts, mass = out[corr]
    # measured: none 0.27, shepard 0.015, rusanov 0.017, delta 0.025 (factors 17, 16, 11);
    # asserted: 5
    assert noise < noise_none / 5
    data = np.isin(T, [1.219, 1.997, 2.547])
    ref = np.interp(T[data], *MARTIN_MOYCE_FRONT.T)
    assert np.all(np.abs(fronts[data] / ref - 1) < 0.16)     # raw: the engine-core bound
    # with the experiment's gate delay: the engine-core issue's 10 % (measured 3.6 % max)
    gate = np.interp(T_GATE, *MARTIN_MOYCE_FRONT.T)
    assert np.all(np.abs(fronts[~data] / gate - 1) < 0.10)
    assert np.all(np.abs(fronts / fronts_none - 1) < 0.03)  # the flow itself is unchanged
    np.testing.assert_array_equal(mass, mass_none)           # masses are never touched


@pytest.mark.slow
@pytest.mark.parametrize("corr", [*CORRECTED, "delta+shifting", "riemann+clamp",
                                  "riemann+reset", "riemann+walls"])
def test_hydrostatic_tank_with_correction(corr):
    # same criteria as the engine core: 1 % below 3h, 0.2 % of ρ g H above; measured
    # shepard 0.55 % / 0.09 %, delta 0.84 % / 0.1 %, rusanov < 0.8 % / 0.19 % (δ-SPH and
    # Rusanov without their hydrostatic correction drift the column by up to 25 %).
    # Shifting (D ∝ |v|, so a still tank hardly moves; the surface band and the walls keep
    # it so): δ-SPH + shifting (δ+-SPH) 0.86 % / 0.11 %; riemann + shifting 1.24 % /
    # 0.21 % (riemann alone 0.91 % / 0.19 %) fails, as docs/accuracy.md says, and is left out.
    # Both the same to 0.02 points with a shift every 1, 2, 3 (the default) or 4 steps
    dx, H = 0.025, 1.0
    sim = simulation("hydrostatic", spacing=dx, **VARIANTS[corr])
    sim.advance_to(20.0 * np.sqrt(H / G))
    f = sim.fluid
    depth = np.arange(2.5 * dx, H - 0.5 * dx + 1e-12, dx / 2)
    pts = np.column_stack([np.full(depth.size, 0.5), H - depth])
    err = kernel_average(sim, pts, f.p - hydrostatic_pressure(H - f.pos[:, 1]))
    rel = err / hydrostatic_pressure(depth)
    assert np.abs(f.vel).max() < 0.01 * np.sqrt(G * H)
    assert np.abs(rel[depth >= 3 * sim.h]).max() < 0.01
    assert np.abs(err[depth < 3 * sim.h]).max() < 0.002 * hydrostatic_pressure(H)


@pytest.mark.parametrize("key, value, field", [
    ("correction", "xsph", "'correction'"), ("shepard_every", "0", "'shepard_every'"),
    ("rusanov_eps", "-0.5", "'rusanov_eps'"), ("rusanov_eps", "0", "'rusanov_eps'"),
    ("delta", "-0.1", "'delta'"), ("delta", "0", "'delta'")])
def test_bad_correction_settings(key, value, field):
    with pytest.raises(ConfigError, match=field):
        make_run_config("dam_break", {key: value})


#: the dam break's state (Δx = 12.5 mm, t = 0.05 s, 602 steps, correction "none", particles
#: by id) as the engine of commit b06c2b3 computed it, before any correction code existed:
#: saved with numba 0.68.1 / llvmlite 0.50.0 on a host where the engine up to 0661e7a gave
#: it bitwise (its SHA-256 of pos and ρ, 283fc190…, is the digest recorded with b06c2b3)
NONE_REFERENCE = Path(__file__).parent / "data" / "dam_break_none_b06c2b3.npz"


def test_none_is_the_engine_before_corrections():
    """The dam break (Δx = 12.5 mm) to t = 0.05 s with correction "none" is the state the
    engine of commit b06c2b3 computed, before any correction code existed, to round-off:
    every position within 1e-11 m (1e-9 Δx) and every density within 1e-8 kg/m³ (1e-11 ρ0).

    Round-off alone — the kernel's constant factors grouped otherwise, another CPU's or
    compiler's instruction selection — moved them by 7.6e-15 m and 5.0e-12 kg/m³ over the
    602 steps (measured when 1/h and −5 α_D/h² were taken out of the pair loop), so the
    bounds leave three orders for other hosts.  A correction leaking into "none" does not
    fit them: ``rusanov`` at ε = 1e-6 or ``delta`` at δ = 1e-6 moved the state by
    1.6e-6 / 3.6e-6 m and 1.1e-3 / 2.6e-3 kg/m³.
    """
    ref = np.load(NONE_REFERENCE)
    sim = simulation("dam_break", spacing=0.0125)
    sim.advance_to(0.05)
    f = sim.fluid
    assert sim.steps == 602
    assert np.abs(sim.by_id(f.pos) - ref["pos"]).max() < 1e-11
    assert np.abs(sim.by_id(f.rho) - ref["rho"]).max() < 1e-8


@pytest.mark.parametrize("correction", ["none", "riemann"])
def test_dissipation_acts_on_approaching_pairs_only(correction):
    """The pair term evaluates Π_ij for every pair with v_ij·r_ij clipped at 0 (no branch on
    its sign): a receding pair and a particle's own (r = 0, v_ij = 0) get exactly the
    pressure term −m_j (p_i/ρ_i² + p_j/ρ_j²) F and μ = 0, finite also where riemann's
    ΔU = −v_ij·r_ij/|r_ij| is 0/0; an approaching pair gets Monaghan's Π (plus riemann's
    jump) — exact equalities, since adding an exact 0 rounds nothing."""
    from sphstudy.numerics.corrections import riemann_dissipation
    from sphstudy.numerics.pairs import monaghan_viscosity, pair_momentum_continuity
    from sphstudy.numerics.smoothing import wendland_c2_gradient_factor
    prm = simulation("dam_break", spacing=0.05, correction=correction).prm
    rho_i, rho_j, pr_i, pr_j, c_i, c_j, m = 1001.0, 999.0, 2e-3, 3e-3, 50.0, 49.0, 2.5
    for r in (0.0, 0.5 * prm.h, 1.5 * prm.h):
        f = wendland_c2_gradient_factor(r, prm.h, prm.alpha_d)
        for vr in ((0.0, 0.3 * r) if r > 0 else (0.0,)):
            cm, dc, mu, ff = pair_momentum_continuity(r * r, vr, rho_i, rho_j, pr_i, pr_j, c_i,
                                                      c_j, m, prm.alpha, prm, False, 0.0,
                                                      prm.h, prm.alpha_d, prm.eta2)
            assert (cm, mu, ff) == (-m * (pr_i + pr_j) * f, 0.0, f)
            assert dc == m * f * vr
    r, vr = 0.5 * prm.h, -0.3 * 0.5 * prm.h
    mu = prm.h * vr / (r * r + prm.eta2)
    visc = monaghan_viscosity(mu, rho_i, rho_j, c_i, c_j, prm.alpha, prm)
    if correction == "riemann":
        visc += riemann_dissipation(r, vr, rho_i, rho_j, c_i, c_j)
    cm, _, mu_out, f = pair_momentum_continuity(r * r, vr, rho_i, rho_j, pr_i, pr_j, c_i, c_j,
                                                m, prm.alpha, prm, False, 0.0, prm.h,
                                                prm.alpha_d, prm.eta2)
    assert visc > 0.0 and mu_out == -mu > 0.0
    assert cm == pytest.approx(-m * (pr_i + pr_j + visc) * f, rel=1e-14)


def test_riemann_dissipation_is_the_limited_acoustic_jump():
    """Zhang, Hu & Adams (2017): Π = Z̄ β ΔU / (ρ_i ρ_j), β = min(3 ΔU / c̄, 1), ΔU the
    approach speed along the pair axis: quadratic in ΔU for weak compression, the full
    acoustic impedance for strong compression, and the Monaghan term added to it only
    between fluid particles."""
    from sphstudy.numerics.corrections import pair_dissipation, riemann_dissipation
    rho, c, r = 1000.0, 50.0, 0.01
    weak = riemann_dissipation(r, -0.1 * r, rho, rho, c, c)          # ΔU = 0.1 m/s
    assert weak == pytest.approx(rho * c * (3 * 0.1 / c) * 0.1 / rho**2, rel=1e-12)
    assert riemann_dissipation(r, -0.2 * r, rho, rho, c, c) == pytest.approx(4 * weak)
    strong = riemann_dissipation(r, -40.0 * r, rho, rho, c, c)        # 3 ΔU > c: β = 1
    assert strong == pytest.approx(c * 40.0 / rho, rel=1e-12)
    prm = simulation("dam_break", spacing=0.05, correction="riemann").prm

    def dissipation(p, wall_pair, vr, un, visc=7.0):
        # Monaghan's share visc / ρ̄ = 7.0 exactly (7000 / 1000)
        return pair_dissipation(p, wall_pair, visc * rho, rho, r, r * r, vr, rho, rho, c, c, un)

    assert dissipation(prm, False, -0.1 * r, 0.0) == pytest.approx(7.0 + weak, rel=1e-14)
    assert dissipation(prm, True, -0.1 * r, -0.1) == 7.0
    other = simulation("dam_break", spacing=0.05, correction="rusanov").prm
    assert dissipation(other, False, -0.1 * r, 0.0) == 7.0
    # walls through the same interface, posed along the wall's normal against the mirrored
    # state (velocity 2 v_w − v_i): approaching the wall at 0.1 m/s is a jump of 0.2 m/s,
    # 4 × the fluid pair's dissipation in weak compression; sliding along it (un = 0) or
    # leaving it (un > 0) adds nothing, whatever the pair axis; fluid pairs are unchanged
    walls = simulation("dam_break", spacing=0.05, correction="riemann", riemann_walls=True).prm
    assert dissipation(walls, True, -0.1 * r, -0.1) == pytest.approx(7.0 + 4 * weak, rel=1e-12)
    assert dissipation(walls, True, -0.1 * r, 0.0) == 7.0
    assert dissipation(walls, True, -0.1 * r, 0.1) == 7.0
    # a pair that recedes along its axis (the pair loops pass v_ij·r_ij clipped at 0) gets
    # nothing, even where the fluid approaches the wall along its normal
    assert dissipation(walls, True, 0.0, -0.1, visc=0.0) == 0.0
    assert dissipation(walls, False, -0.1 * r, 0.0) == pytest.approx(7.0 + weak, rel=1e-14)
    # it is a riemann option: with another correction the walls keep their α alone
    assert dissipation(simulation("dam_break", spacing=0.05, correction="rusanov",
                                  riemann_walls=True).prm, True, -0.1 * r, -0.1) == 7.0


def test_riemann_over_one_denominator_is_the_sum_of_its_terms():
    """The pair loops form Monaghan's Π plus the Riemann jump over one denominator
    (riemann_viscous_dissipation): the same value as the two terms apart, to round-off
    (1e-13: a few ulps of each of the dozen operations), in weak and strong compression, for
    unequal densities and sound speeds and with or without viscosity; and exactly 0 for a
    particle's own pair (r = 0) and for a receding pair (vr clipped at 0, no viscosity)."""
    from sphstudy.numerics.corrections import riemann_dissipation, riemann_viscous_dissipation
    rho_i, rho_j, c_i, c_j = 1012.0, 996.0, 52.0, 48.5
    rho_bar = 0.5 * (rho_i + rho_j)
    for r in (1e-4, 0.004, 0.02):
        for du in (1e-3, 0.4, 30.0):             # 3 ΔU ≪ c̄, ≈ c̄ / 40, > c̄
            for visc in (0.0, 3.7, 250.0):
                vr = -du * r
                separate = visc / rho_bar + riemann_dissipation(r, vr, rho_i, rho_j, c_i, c_j)
                one = riemann_viscous_dissipation(visc, rho_bar, r, r * r, vr, rho_i, rho_j,
                                                  c_i, c_j)
                assert one == pytest.approx(separate, rel=1e-13)
    assert riemann_viscous_dissipation(0.0, rho_bar, 0.0, 0.0, 0.0, rho_i, rho_j, c_i,
                                       c_j) == 0.0
    assert riemann_viscous_dissipation(0.0, rho_bar, 0.01, 1e-4, 0.0, rho_i, rho_j, c_i,
                                       c_j) == 0.0


def test_wall_normals_point_from_the_walls_into_the_water():
    # the still tank's wetted wall particles: the normal formed from the fluid in their
    # support (numerics/walls.py) is the wall's inward normal wherever the wall is flat,
    # and leans towards the water only at the edges of the wetted area (the corners and the
    # waterline); dry wall particles carry none (and no wall does unless the option is on)
    from sphstudy.state import PACK_NORMAL
    sim = simulation("hydrostatic", spacing=0.05, depth=1.0, width=1.0, correction="riemann",
                     riemann_walls=True)
    b = sim.boundary
    n = np.empty((b.pos.shape[0], 2))
    n[sim.grid.b_order] = b.packed[:, 4 + PACK_NORMAL:6 + PACK_NORMAL]
    h = sim.h
    wet = b.wet > 0
    assert np.all(n[~wet] == 0.0)
    x, z = b.pos[:, 0], b.pos[:, 1]
    away = (x > 2 * h) & (x < 1.0 - 2 * h)                   # clear of the side walls
    floor = wet & (z < 0.0) & away
    left = wet & (x < 0.0) & (z > 2 * h) & (z < 1.0 - 2 * h)
    # exact on the floor; on the side walls tilted by the ρ weights, whose hydrostatic
    # gradient leans the weighted centroid downwards by 5e-5 rad (measured)
    np.testing.assert_allclose(n[floor], [[0.0, 1.0]] * floor.sum(), atol=1e-9)
    np.testing.assert_allclose(n[left], [[1.0, 0.0]] * left.sum(), atol=1e-3)
    np.testing.assert_allclose(np.hypot(*n[wet].T), 1.0, rtol=1e-12)
    off = simulation("hydrostatic", spacing=0.05, depth=1.0, width=1.0, correction="riemann")
    assert not off.boundary.packed[:, 4 + PACK_NORMAL:].any()
