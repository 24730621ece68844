"""Particle shifting (numerics/shifting.py): the term's invariants on a lattice.  The
verified physics with shifting on (still tank, dam break) runs with the corrections'
checks in test_corrections.py.

The lattice checks use the still tank's initial state (a regular lattice of spacing Δx in
a walled tank, hydrostatic density) with a velocity field imposed, so that D = A h |v| Δt
is known, and call the term directly.
"""

import numpy as np
import pytest

from sphstudy.numerics.integrate import evaluate_rates
from sphstudy.numerics.shifting import apply_shift, shift_due, shift_particles, shift_vectors

from .helpers import simulation

DX = 0.05
H = 1.0
G = 9.81
U = 1.0          # m/s, imposed speed (sets D)
SHEAR = 2.0      # 1/s, du_x/dz of the imposed velocity
DT = 1e-3        # s


def lattice_shift(*, displace=None, shifting_surface=None):
    """Shift vectors, carried ρ and v on the still tank's lattice with v = (U + S z, 0);
    ``displace`` = (particle index, (dx, dz) in units of Δx) moves one particle first."""
    over = {"shifting": 2.0}
    if shifting_surface is not None:
        over["shifting_surface"] = shifting_surface
    sim = simulation("hydrostatic", spacing=DX, depth=H, width=1.0, **over)
    f = sim.fluid
    f.vel[:, 0] = U + SHEAR * f.pos[:, 1]
    f.vel[:, 1] = 0.0
    if displace is not None:
        i, (ox, oz) = displace
        f.pos[i] += DX * np.array([ox, oz])
    return (sim, *shift_step(sim))


def shift_step(sim):
    """(δr, ρ, v after the shift) of the fluid's current state, the state left untouched."""
    f = sim.fluid
    evaluate_rates(f, sim.boundary, sim.grid, sim.prm, sim.scratch, False, True)
    shift = np.zeros_like(f.pos)
    shift_vectors(f.shift_grad, f.vel, DT, sim.prm, shift)
    pos, vel, rho = f.pos.copy(), f.vel.copy(), f.rho.copy()
    apply_shift(pos, vel, rho, f.mass, f.shift_grad, shift, f.active)
    np.testing.assert_allclose(pos - f.pos, shift, rtol=1e-6, atol=1e-15)
    return shift, rho, vel


def centre_particle(sim):
    f = sim.fluid
    return int(np.argmin((f.pos[:, 0] - 0.5) ** 2 + (f.pos[:, 1] - 0.5) ** 2))


def test_a_regular_lattice_is_not_shifted_and_a_displaced_particle_goes_back():
    sim, shift0, _, _ = lattice_shift()
    i = centre_particle(sim)
    sim, shift, _, _ = lattice_shift(displace=(i, (0.2, 0.0)))
    f = sim.fluid
    # a particle pushed 0.2 Δx towards +x is moved back (−x), by less than it was displaced
    assert shift[i, 0] < 0.0
    assert abs(shift[i, 0]) < 0.2 * DX
    assert abs(shift[i, 1]) < 0.05 * abs(shift[i, 0])          # symmetric in z
    # the neighbour it approached is pushed away from it (+x)
    right = int(np.argmin((f.pos[:, 0] - f.pos[i, 0] - 0.8 * DX) ** 2
                          + (f.pos[:, 1] - f.pos[i, 1]) ** 2))
    assert shift[right, 0] > 0.0
    # the regular interior lattice, away from the walls, the surface and the displaced
    # particle: only the hydrostatic density's tiny volume gradient moves it (measured
    # below 1e-4 of the displaced particle's shift)
    interior = ((np.abs(f.pos[:, 0] - 0.5) < 0.3) & (f.pos[:, 1] > 0.2) & (f.pos[:, 1] < 0.8)
                & (np.hypot(*(f.pos - f.pos[i]).T) > 3 * sim.h))
    assert np.abs(shift0[interior]).max() < 1e-3 * abs(shift[i, 0])


def test_the_shift_scales_with_speed_and_is_capped():
    sim = simulation("hydrostatic", spacing=DX, depth=H, width=1.0, shifting=2.0)
    i = centre_particle(sim)
    f = sim.fluid
    f.pos[i, 0] += 0.2 * DX
    out = []
    for speed in (0.5, 1.0, 1e4):
        f.vel[:, 0] = speed
        f.vel[:, 1] = 0.0
        shift, _, _ = shift_step(sim)
        out.append(np.hypot(*shift[i]))
    assert out[1] == pytest.approx(2.0 * out[0], rel=1e-12)     # D ∝ |v|
    assert out[2] == pytest.approx(0.1 * sim.h, rel=1e-12)      # |δr| ≤ 0.1 h


def test_free_surface_particles_move_along_the_surface_only():
    sim, shift, _, _ = lattice_shift(shifting_surface=0.0)        # surface treatment off
    f = sim.fluid
    top = (f.pos[:, 1] > H - DX) & (np.abs(f.pos[:, 0] - 0.5) < 0.3)
    # without the treatment the surface particles are pushed out of the water (+z)
    outward = shift[top, 1]
    assert np.all(outward > 0.0)
    sim, shift, _, _ = lattice_shift()
    # with it, their normal (vertical) shift is gone: below 1e-6 of the untreated one
    assert np.abs(shift[top, 1]).max() < 1e-6 * outward.min()


def test_shifted_particles_carry_density_and_velocity_to_first_order():
    sim = simulation("hydrostatic", spacing=DX, depth=H, width=1.0)
    i = centre_particle(sim)
    sim, shift, rho, vel = lattice_shift(displace=(i, (0.0, 0.2)))
    f = sim.fluid
    assert shift[i, 1] < 0.0                       # pushed back down
    # the hydrostatic lattice's density gradient dρ/dz = −ρ g / c² (Tait, linearised) and
    # the imposed shear du_x/dz = S; the SPH gradient at a particle 0.2 Δx off its lattice
    # site is within a few per cent of them (the kernel moment at h = 1.5 Δx; measured
    # 1-2 %), asserted 5 %
    c2 = sim.prm.c0 ** 2
    expect_rho = shift[i, 1] * (-f.rho[i] * G / c2)
    assert rho[i] - f.rho[i] == pytest.approx(expect_rho, rel=0.05)
    assert vel[i, 0] - f.vel[i, 0] == pytest.approx(shift[i, 1] * SHEAR, rel=0.05)
    assert vel[i, 1] - f.vel[i, 1] == pytest.approx(0.0, abs=1e-3 * abs(shift[i, 1] * SHEAR))


def test_a_shift_every_k_steps_moves_by_the_time_since_the_last_one():
    # shifting_every = 3: the first two steps only advance the clock, the third shifts with
    # Δt = the three steps' sum, which for the same sums is exactly one shift of 3 dt
    # (D ∝ Δt), so the displacement per unit time is that of a shift every step
    sim = simulation("hydrostatic", spacing=DX, depth=H, width=1.0, shifting=2.0,
                     shifting_every=3)
    f = sim.fluid
    i = centre_particle(sim)
    f.vel[:, 0] = U + SHEAR * f.pos[:, 1]
    f.vel[:, 1] = 0.0
    f.pos[i] += DX * np.array([0.2, 0.0])
    evaluate_rates(f, sim.boundary, sim.grid, sim.prm, sim.scratch, False, True)
    expect = np.zeros_like(f.pos)
    shift_vectors(f.shift_grad, f.vel, 0.5 * DT + 0.3 * DT + 0.2 * DT, sim.prm, expect)
    pos0 = f.pos.copy()
    assert [shift_due(sim.prm, step) for step in range(1, 7)] == [False, False, True] * 2
    for dt, due in ((0.5 * DT, False), (0.3 * DT, False)):
        shift_particles(f, sim.prm, sim.scratch, dt, due)
        np.testing.assert_array_equal(f.pos, pos0)               # not due: nothing moves
    shift_particles(f, sim.prm, sim.scratch, 0.2 * DT, True)
    # to the rounding of positions of order 1 m (2.2e-16 m): the displaced particle's shift
    # is about 1e-3 m, so its relative error is of order 1e-13, asserted 1e-9
    assert abs(expect[i, 0]) > 1e-7
    np.testing.assert_allclose(f.pos - pos0, expect, rtol=1e-9, atol=1e-15)
    assert f.shift_time[0] == 0.0                                # the clock restarts
