"""Time integration: one force evaluation per step, second order, variable dt.

Scheme (kick–drift–kick with a predicted evaluation state):
  v½ = vⁿ + ½Δt aⁿ,  ρ½ = ρⁿ + ½Δt Dⁿ,  xⁿ⁺¹ = xⁿ + Δt v½
  evaluate a, D at (xⁿ⁺¹, vⁿ + Δt aⁿ, ρⁿ + Δt Dⁿ)
  vⁿ⁺¹ = v½ + ½Δt aⁿ⁺¹,  ρⁿ⁺¹ = ρ½ + ½Δt Dⁿ⁺¹
Positions are exact to O(Δt²) per step and velocities/densities use the
trapezoidal rule, so the scheme is second order with one evaluation per step.

Time step (Monaghan 1992; Monaghan & Kos 1999):
  Δt = CFL · min( min_i h_i / (c_i + max_j |μ_ij|),  min_i √(h_i / |a_i|) ), ≤ dt_max.
"""

import math

import numpy as np
from numba import njit, prange

from ..state import CORRECTION_ANTUONO, STATUS_DT_COLLAPSE, STATUS_OK
from .bodies import (body_loads, correct_bodies, place_body_particles,
                     predict_bodies)
from .checks import _particle_energies, energy_supplied, step_status
from .corrections import density_gradient, density_gradient_2d, periodic_correction
from .neighbors import build_cell_list, gather, gather_rows
from .pairs import pack_fluid
from .rates import fluid_rates_2d, fluid_rates_3d
from .shifting import shift_due, shift_particles
from .surface import free_surface_reset
from .walls import boundary_forces, wall_state
from .window import update_window


@njit(cache=True, parallel=True, error_model="numpy")
def stable_time_step(f, prm):
    """CFL-limited Δt (s) from the acoustic/viscous and the force criteria, each particle
    with its own h (``Fluid.h``)."""
    dt_cv = np.inf
    dt_f = np.inf
    dim = f.acc.shape[1]
    for i in prange(f.pos.shape[0]):
        a2 = 0.0
        for d in range(dim):
            a2 += f.acc[i, d] * f.acc[i, d]
        h = f.h[i]
        dt_cv = min(dt_cv, h / (f.cs[i] + f.mu[i]))
        dt_f = min(dt_f, math.sqrt(h / math.sqrt(a2 + 1e-300)))
    return min(prm.cfl * min(dt_cv, dt_f), prm.dt_max)


@njit(cache=True, parallel=True, error_model="numpy")
def predict(pos, vel, vel_half, acc, rho, rho_half, drho, active, dt):
    """Half kick and drift; leaves the predicted (vⁿ + Δt aⁿ, ρⁿ + Δt Dⁿ) in vel, rho.

    Frozen particles (``active`` 0, :mod:`.window`) are left as they are.  The fluid
    arrays are passed one by one: numba's prange can lose writes made through arrays
    taken out of a NamedTuple.
    """
    dim = pos.shape[1]
    for i in prange(pos.shape[0]):
        if active[i] == 0:
            continue
        for d in range(dim):
            vh = vel[i, d] + 0.5 * dt * acc[i, d]
            vel_half[i, d] = vh
            pos[i, d] += dt * vh
            vel[i, d] += dt * acc[i, d]
        rho_half[i] = rho[i] + 0.5 * dt * drho[i]
        rho[i] += dt * drho[i]


@njit(cache=True, error_model="numpy", inline="always")
def _correct_particle(i, pos, vel, vel_half, acc, rho_arr, rho_half, drho, mass, wall_sum, dt,
                      prm):
    """Corrector of one particle and its checks.

    Returns the flags (non-finite, density out of band, out of domain, inside a
    wall, faster than the speed limit) and its speed squared (m²/s²).
    """
    dim = pos.shape[1]
    if mass[i] == 0.0:
        # retired spray particle: stays parked
        for d in range(dim):
            vel[i, d] = 0.0
        rho_arr[i] = prm.rho0
        return 0, 0, 0, 0, 0, 0.0
    ok = True
    outside = False
    v2 = 0.0
    for d in range(dim):
        v = vel_half[i, d] + 0.5 * dt * acc[i, d]
        vel[i, d] = v
        v2 += v * v
        x = pos[i, d]
        if not (math.isfinite(v) and math.isfinite(x)):
            ok = False
        elif x < prm.dom_lo[d] or x > prm.dom_hi[d]:
            outside = True
    # below the cavitation density the pressure is floored anyway: clip ρ there
    # so separating spray does not run its density down to nothing
    rho = max(rho_half[i] + 0.5 * dt * drho[i], prm.rho_cav)
    rho_arr[i] = rho
    if not math.isfinite(rho):
        ok = False
    if ok and outside and pos[i, dim - 1] > prm.spray_z:
        for d in range(dim):
            pos[i, d] = prm.dom_hi[d] + 1e6
            vel[i, d] = 0.0
        mass[i] = 0.0
        rho_arr[i] = prm.rho0
        return 0, 0, 0, 0, 0, 0.0
    if not ok:
        return 1, 0, 0, 0, 0, 0.0
    band = 1 if rho < prm.rho_lo or rho > prm.rho_hi else 0
    inside = 1 if wall_sum[i] > prm.wall_sum_max else 0
    fast = 1 if v2 > prm.v2_max else 0
    return 0, band, 1 if outside else 0, inside, fast, v2


@njit(cache=True, parallel=True, error_model="numpy")
def correct(pos, vel, vel_half, acc, rho_arr, rho_half, drho, mass, wall_sum, wall_power,
            active, dt, prm):
    """Second half kick and checks (arrays of the fluid bundle passed one by one).

    A particle that leaves the domain above prm.spray_z (spray off an impact)
    is retired: parked far outside the grid with zero mass and velocity, so it
    no longer interacts.  Returns the counts (non-finite, outside the density
    band, outside the domain below spray_z, inside a wall — wall_sum of the
    force evaluation above prm.wall_sum_max —, faster than the speed limit) and
    the fluid's energies after the step (J, J/m in 2D): kinetic Σ ½ m v²,
    potential Σ m g z, elastic Σ m e(ρ), and the power of the moving walls on it
    Σ m wall_power (W).  The sums are parallel reductions, used only for the checks.
    Frozen particles (``active`` 0) keep their state and count only in the energies.
    """
    n_bad = 0
    n_band = 0
    n_out = 0
    n_in = 0
    n_fast = 0
    ek = 0.0
    ep = 0.0
    ee = 0.0
    pw = 0.0
    for i in prange(pos.shape[0]):
        if active[i] == 0:
            bad = band = out = inside = fast = 0
            v2 = 0.0
            for d in range(pos.shape[1]):
                v2 += vel[i, d] * vel[i, d]
        else:
            bad, band, out, inside, fast, v2 = _correct_particle(i, pos, vel, vel_half, acc,
                                                                 rho_arr, rho_half, drho,
                                                                 mass, wall_sum, dt, prm)
        n_bad += bad
        n_band += band
        n_out += out
        n_in += inside
        n_fast += fast
        if bad == 0 and mass[i] > 0.0:
            k, p, e = _particle_energies(i, pos, v2, rho_arr, mass, prm)
            ek += k
            ep += p
            ee += e
            pw += mass[i] * wall_power[i]
    return n_bad, n_band, n_out, n_in, n_fast, ek, ep, ee, pw


@njit(cache=True)
def reorder_fluid(f, grid, scratch):
    """Permute every fluid array into cell order (memory locality); order becomes identity."""
    order = grid.f_order
    gather_rows(f.pos, order, scratch.vec)
    gather_rows(f.vel, order, scratch.vec)
    gather_rows(f.vel_half, order, scratch.vec)
    gather_rows(f.acc, order, scratch.vec)
    gather(f.rho, order, scratch.sca)
    gather(f.rho_half, order, scratch.sca)
    gather(f.drho, order, scratch.sca)
    gather(f.mass, order, scratch.sca)
    gather(f.h, order, scratch.sca)
    gather(f.ids, order, scratch.idx)
    gather(f.active, order, scratch.idx)
    for k in range(order.shape[0]):
        order[k] = k


@njit(cache=True)
def build_boundary_cells(b, grid):
    """Cell list of the boundary particles (once for fixed walls, each step for moving ones)."""
    build_cell_list(b.pos, grid.lo, grid.inv_cell, grid.dims, grid.b_cell, grid.b_start,
                    grid.b_fill, grid.b_order, grid.sort_blocks)


@njit(cache=True)
def evaluate_rates(f, b, grid, prm, scratch, reorder, shift):
    """Neighbours → EOS and packing → wall state → (``antuono``: the renormalised density
    gradient) → pair forces; fills f.acc, f.drho, f.mu, and f.shift_grad if ``shift`` (a
    particle shift follows this step)."""
    build_cell_list(f.pos, grid.lo, grid.inv_cell, grid.dims, grid.f_cell, grid.f_start,
                    grid.f_fill, grid.f_order, grid.sort_blocks)
    if reorder:
        reorder_fluid(f, grid, scratch)
    pack_fluid(f.pos, f.vel, f.rho, f.mass, f.h, grid.f_order, prm, f.p, f.cs, f.packed,
               f.h_rows)
    wall_state(b.pos, b.vel, b.acc, b.vol, b.h, grid.b_order, f.packed, f.h_rows, grid, prm,
               f.window, b.p, b.rho, b.wet, b.packed, b.h_rows)
    if prm.correction == CORRECTION_ANTUONO:
        if f.pos.shape[1] == 2:
            density_gradient_2d(f.packed, f.h_rows, grid, prm, f.grad_rho)
        else:
            density_gradient(f.packed, f.h_rows, grid, prm, f.grad_rho)
    if f.pos.shape[1] == 2:
        fluid_rates_2d(f.packed, b.packed, f.h_rows, b.h_rows, grid, prm, shift, f.acc, f.drho, f.mu, f.wall_sum,
                       f.support, f.wall_power, f.shift_grad, f.grad_rho, f.active)
    else:
        fluid_rates_3d(f.packed, b.packed, f.h_rows, b.h_rows, grid, prm, shift, f.acc, f.drho, f.mu, f.wall_sum,
                       f.support, f.wall_power, f.shift_grad, f.grad_rho, f.active)


@njit(cache=True)
def evaluate_loads(f, b, bd, grid, prm):
    """Forces on every boundary particle, then the body totals."""
    boundary_forces(b.packed, f.packed, b.h_rows, f.h_rows, grid.b_order, grid, prm, b.force)
    body_loads(b, bd)


@njit(cache=True)
def advance(f, b, bd, grid, prm, scratch, t, t_end, max_steps, step0):
    """Integrate from time t to exactly t_end (s) or for max_steps steps.

    The step is: the active window (:func:`~.window.update_window`) → fluid predictor →
    body poses (if any move) → neighbours, EOS,
    walls, pair forces → body loads (every step for dynamic bodies, on the last
    step for recording) → fluid and body correctors → the free-surface reset, if on
    (:func:`~.surface.free_surface_reset`) → the correction's periodic step
    (:func:`~.corrections.periodic_correction`) → particle shifting, if on and due
    (:func:`~.shifting.shift_due`, :func:`~.shifting.shift_particles`) → checks.  The last step is
    shortened to land on t_end, so samples are taken at exact times (no
    interpolation).  Returns (t, steps, status, dt).
    """
    steps = 0
    status = STATUS_OK
    dt = 0.0
    while t < t_end and steps < max_steps:
        update_window(f, bd, prm, t)
        dt = stable_time_step(f, prm)
        if not (dt >= prm.dt_floor):
            status = STATUS_DT_COLLAPSE
            break
        last = False
        if t + 1.0001 * dt >= t_end:
            dt = t_end - t
            last = True
        predict(f.pos, f.vel, f.vel_half, f.acc, f.rho, f.rho_half, f.drho, f.active, dt)
        if prm.moving:
            predict_bodies(bd, dt, t + dt)
            place_body_particles(b.pos, b.vel, b.acc, b.body, b.local, bd)
            build_boundary_cells(b, grid)
        reorder = (step0 + steps) % prm.reorder_every == 0
        due = shift_due(prm, step0 + steps + 1)
        evaluate_rates(f, b, grid, prm, scratch, reorder, due)
        if prm.dynamic or (prm.loads and last):
            evaluate_loads(f, b, bd, grid, prm)
        n_bad, n_band, n_out, n_in, n_fast, ek, ep, ee, pw = correct(
            f.pos, f.vel, f.vel_half, f.acc, f.rho, f.rho_half, f.drho, f.mass, f.wall_sum,
            f.wall_power, f.active, dt, prm)
        bd.work_in[0] += pw * dt
        if prm.surface_reset > 0.0:
            free_surface_reset(f.rho, f.support, f.wall_sum, f.mass, f.h, f.active, prm)
        if prm.dynamic:
            correct_bodies(bd, dt, prm.g)
        periodic_correction(f, b, grid, prm, scratch, step0 + steps + 1)
        shift_particles(f, prm, scratch, dt, due)
        t = t_end if last else t + dt
        steps += 1
        status = step_status(n_bad, n_band, n_out, n_in, n_fast, ek,
                             energy_supplied(ep, ee, bd.work_in[0], prm), prm)
        if status != STATUS_OK:
            break
    return t, steps, status, dt
