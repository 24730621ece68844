"""Time integration: one force evaluation per step, second order, variable dt.

Scheme (kick–drift–kick with a predicted evaluation state):
  v½ = vⁿ + ½Δt aⁿ,  ρ½ = ρⁿ + ½Δt Dⁿ,  xⁿ⁺¹ = xⁿ + Δt v½
  evaluate a, D at (xⁿ⁺¹, vⁿ + Δt aⁿ, ρⁿ + Δt Dⁿ)
  vⁿ⁺¹ = v½ + ½Δt aⁿ⁺¹,  ρⁿ⁺¹ = ρ½ + ½Δt Dⁿ⁺¹
Positions are exact to O(Δt²) per step and velocities/densities use the
trapezoidal rule, so the scheme is second order with one evaluation per step.

Time step (Monaghan 1992; Monaghan & Kos 1999):
  Δt = CFL · min( min_i h / (c_i + max_j |μ_ij|),  min_i √(h / |a_i|) ), ≤ dt_max.
"""

import math

import numpy as np
from numba import njit, prange

from ..state import (BODY_DYNAMIC, BODY_PRESCRIBED, STATUS_DENSITY_BAND,
                     STATUS_DT_COLLAPSE, STATUS_ENERGY, STATUS_LEFT_DOMAIN, STATUS_NONFINITE,
                     STATUS_OK, STATUS_PENETRATION, STATUS_SPEED)
from .interactions import (boundary_forces, fluid_rates_2d, fluid_rates_3d, pack_fluid,
                           shepard_density, tait_internal_energy, wall_state)
from .neighbors import build_cell_list, gather, gather_rows


@njit(cache=True, parallel=True, error_model="numpy")
def stable_time_step(f, prm):
    """CFL-limited Δt (s) from the acoustic/viscous and the force criteria."""
    dt_cv = np.inf
    dt_f = np.inf
    dim = f.acc.shape[1]
    for i in prange(f.pos.shape[0]):
        a2 = 0.0
        for d in range(dim):
            a2 += f.acc[i, d] * f.acc[i, d]
        dt_cv = min(dt_cv, prm.h / (f.cs[i] + f.mu[i]))
        dt_f = min(dt_f, math.sqrt(prm.h / math.sqrt(a2 + 1e-300)))
    return min(prm.cfl * min(dt_cv, dt_f), prm.dt_max)


@njit(cache=True, parallel=True, error_model="numpy")
def predict(pos, vel, vel_half, acc, rho, rho_half, drho, dt):
    """Half kick and drift; leaves the predicted (vⁿ + Δt aⁿ, ρⁿ + Δt Dⁿ) in vel, rho.

    The fluid arrays are passed one by one: numba's prange can lose writes made
    through arrays taken out of a NamedTuple.
    """
    dim = pos.shape[1]
    for i in prange(pos.shape[0]):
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
def correct(pos, vel, vel_half, acc, rho_arr, rho_half, drho, mass, wall_sum, wall_power, dt,
            prm):
    """Second half kick and checks (arrays of the fluid bundle passed one by one).

    A particle that leaves the domain above prm.spray_z (spray off an impact)
    is retired: parked far outside the grid with zero mass and velocity, so it
    no longer interacts.  Returns the counts (non-finite, outside the density
    band, outside the domain below spray_z, inside a wall — wall_sum of the
    force evaluation above prm.wall_sum_max —, faster than the speed limit) and
    the fluid's energies after the step (J, J/m in 2D): kinetic Σ ½ m v²,
    potential Σ m g z, elastic Σ m e(ρ), and the power of the moving walls on it
    Σ m wall_power (W).  The sums are parallel reductions, used only for the checks.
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
        bad, band, out, inside, fast, v2 = _correct_particle(i, pos, vel, vel_half, acc,
                                                             rho_arr, rho_half, drho, mass,
                                                             wall_sum, dt, prm)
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


@njit(cache=True, error_model="numpy", inline="always")
def _particle_energies(i, pos, v2, rho, mass, prm):
    """(½ m v², m g z, m e(ρ)) of particle i (J, J/m in 2D); v2 = |v|² (m²/s²)."""
    m = mass[i]
    return (0.5 * m * v2, m * prm.g * pos[i, pos.shape[1] - 1],
            m * tait_internal_energy(rho[i], prm))


@njit(cache=True, parallel=True, error_model="numpy")
def fluid_energies(pos, vel, rho, mass, prm):
    """(kinetic Σ ½ m v², potential Σ m g z, elastic Σ m e(ρ)) of the fluid, J (J/m in 2D);
    retired spray (mass 0) counts nothing."""
    ek = 0.0
    ep = 0.0
    ee = 0.0
    for i in prange(pos.shape[0]):
        if mass[i] > 0.0:
            v2 = 0.0
            for d in range(pos.shape[1]):
                v2 += vel[i, d] * vel[i, d]
            k, p, e = _particle_energies(i, pos, v2, rho, mass, prm)
            ek += k
            ep += p
            ee += e
    return ek, ep, ee


@njit(cache=True)
def energy_supplied(ep, ee, work_in, prm):
    """Energy the fluid can have drawn on since t = 0 (J, J/m in 2D): its initial
    kinetic energy, the work of the moving walls and bodies, and the potential and
    elastic energy it has released since (each counted only when released)."""
    return prm.ek0 + work_in + max(prm.ep0 - ep, 0.0) + max(prm.ee0 - ee, 0.0)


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
    gather(f.ids, order, scratch.idx)
    for k in range(order.shape[0]):
        order[k] = k


@njit(cache=True)
def build_boundary_cells(b, grid):
    """Cell list of the boundary particles (once for fixed walls, each step for moving ones)."""
    build_cell_list(b.pos, grid.lo, grid.inv_cell, grid.dims, grid.b_cell, grid.b_start,
                    grid.b_fill, grid.b_order, grid.sort_blocks)


@njit(cache=True)
def evaluate_rates(f, b, grid, prm, scratch, reorder):
    """Neighbours → EOS and packing → wall state → pair forces; fills f.acc, f.drho, f.mu."""
    build_cell_list(f.pos, grid.lo, grid.inv_cell, grid.dims, grid.f_cell, grid.f_start,
                    grid.f_fill, grid.f_order, grid.sort_blocks)
    if reorder:
        reorder_fluid(f, grid, scratch)
    pack_fluid(f.pos, f.vel, f.rho, f.mass, grid.f_order, prm, f.p, f.cs, f.packed)
    wall_state(b.pos, b.vel, b.acc, b.vol, grid.b_order, f.packed, grid, prm, b.p, b.rho,
               b.wet, b.packed)
    if f.pos.shape[1] == 2:
        fluid_rates_2d(f.packed, b.packed, grid, prm, f.acc, f.drho, f.mu, f.wall_sum,
                       f.wall_power)
    else:
        fluid_rates_3d(f.packed, b.packed, grid, prm, f.acc, f.drho, f.mu, f.wall_sum,
                       f.wall_power)


@njit(cache=True, inline="always")
def rotate_xz(lx, lz, angle):
    """Rotate the (x, z) components of a body-frame vector by the pitch ``angle`` (rad)."""
    c = math.cos(angle)
    s = math.sin(angle)
    return c * lx - s * lz, s * lx + c * lz


@njit(cache=True)
def table_state(bd, k, t):
    """Prescribed pose of body k at time t (s), linear in the motion table.

    Returns (segment index, weight, 1/Δt of the segment); times beyond the
    table continue its last segment.
    """
    a = bd.tab_start[k]
    e = bd.tab_start[k + 1]
    i = a
    while i < e - 2 and bd.tab_t[i + 1] <= t:
        i += 1
    inv = 1.0 / (bd.tab_t[i + 1] - bd.tab_t[i])
    return i, (t - bd.tab_t[i]) * inv, inv


@njit(cache=True)
def predict_bodies(bd, dt, t_new):
    """Move prescribed bodies to their pose at t_new; half kick and drift dynamic ones.

    Dynamic bodies are left with the predicted velocity vⁿ + Δt aⁿ (as the fluid).
    """
    dim = bd.pos.shape[1]
    for k in range(bd.mode.shape[0]):
        if bd.mode[k] == BODY_PRESCRIBED:
            i, w, inv = table_state(bd, k, t_new)
            for d in range(dim):
                bd.pos[k, d] = bd.tab_x[i, d] + w * (bd.tab_x[i + 1, d] - bd.tab_x[i, d])
                bd.vel[k, d] = bd.tab_v[i, d] + w * (bd.tab_v[i + 1, d] - bd.tab_v[i, d])
                bd.acc[k, d] = (bd.tab_v[i + 1, d] - bd.tab_v[i, d]) * inv
            bd.angle[k] = bd.tab_angle[i] + w * (bd.tab_angle[i + 1] - bd.tab_angle[i])
            bd.omega[k] = bd.tab_omega[i] + w * (bd.tab_omega[i + 1] - bd.tab_omega[i])
            bd.alpha[k] = (bd.tab_omega[i + 1] - bd.tab_omega[i]) * inv
        elif bd.mode[k] == BODY_DYNAMIC:
            for d in range(dim):
                vh = bd.vel[k, d] + 0.5 * dt * bd.acc[k, d]
                bd.vel_half[k, d] = vh
                bd.pos[k, d] += dt * vh
                bd.vel[k, d] += dt * bd.acc[k, d]
            oh = bd.omega[k] + 0.5 * dt * bd.alpha[k]
            bd.omega_half[k] = oh
            bd.angle[k] += dt * oh
            bd.omega[k] += dt * bd.alpha[k]


@njit(cache=True)
def body_accelerations(bd, g):
    """a = F/m (+ gravity) and α = M/I of dynamic bodies, zero on locked DOFs."""
    dim = bd.pos.shape[1]
    for k in range(bd.mode.shape[0]):
        if bd.mode[k] != BODY_DYNAMIC:
            continue
        for d in range(dim):
            a = bd.force[k, d] / bd.mass[k]
            if d == dim - 1:
                a -= g * bd.gravity[k]
            bd.acc[k, d] = bd.free[k, d] * a
        bd.alpha[k] = bd.free[k, dim] * bd.moment[k] / bd.inertia[k]


@njit(cache=True)
def correct_bodies(bd, dt, g):
    """Second half kick of dynamic bodies with the new hydrodynamic load."""
    body_accelerations(bd, g)
    dim = bd.pos.shape[1]
    for k in range(bd.mode.shape[0]):
        if bd.mode[k] == BODY_DYNAMIC:
            for d in range(dim):
                bd.vel[k, d] = bd.vel_half[k, d] + 0.5 * dt * bd.acc[k, d]
            bd.omega[k] = bd.omega_half[k] + 0.5 * dt * bd.alpha[k]


@njit(cache=True, parallel=True)
def place_body_particles(bpos, bvel, bacc, body, local, bd):
    """Rigid-body kinematics of body particles: x = X + R l, v = V + ω × r, a = A + α × r − ω² r."""
    dim = bpos.shape[1]
    iz = dim - 1
    for w in prange(bpos.shape[0]):
        k = body[w]
        if k < 0:
            continue
        rx, rz = rotate_xz(local[w, 0], local[w, iz], bd.angle[k])
        om = bd.omega[k]
        al = bd.alpha[k]
        bpos[w, 0] = bd.pos[k, 0] + rx
        bpos[w, iz] = bd.pos[k, iz] + rz
        bvel[w, 0] = bd.vel[k, 0] - om * rz
        bvel[w, iz] = bd.vel[k, iz] + om * rx
        bacc[w, 0] = bd.acc[k, 0] - al * rz - om * om * rx
        bacc[w, iz] = bd.acc[k, iz] + al * rx - om * om * rz
        if dim == 3:
            bpos[w, 1] = bd.pos[k, 1] + local[w, 1]
            bvel[w, 1] = bd.vel[k, 1]
            bacc[w, 1] = bd.acc[k, 1]


@njit(cache=True)
def body_loads(b, bd):
    """Sum the boundary-particle forces into body force (N) and pitch moment (N·m).

    Serial and in particle order, so the totals are deterministic.
    """
    dim = b.pos.shape[1]
    iz = dim - 1
    bd.force[:] = 0.0
    bd.moment[:] = 0.0
    for w in range(b.pos.shape[0]):
        k = b.body[w]
        if k < 0:
            continue
        for d in range(dim):
            bd.force[k, d] += b.force[w, d]
        rx = b.pos[w, 0] - bd.pos[k, 0]
        rz = b.pos[w, iz] - bd.pos[k, iz]
        bd.moment[k] += rx * b.force[w, iz] - rz * b.force[w, 0]


@njit(cache=True)
def evaluate_loads(f, b, bd, grid, prm):
    """Forces on every boundary particle, then the body totals."""
    boundary_forces(b.packed, f.packed, grid.b_order, grid, prm, b.force)
    body_loads(b, bd)


@njit(cache=True)
def step_status(n_bad, n_band, n_out, n_in, n_fast, ek, supplied, prm):
    """Map the per-step failure counts to a status code (first failing criterion).

    Energy: the fluid's kinetic energy ek may not exceed prm.energy_ratio × the energy
    supplied to it (:func:`energy_supplied`) + prm.energy_floor: SPH with artificial
    viscosity only dissipates, so kinetic energy from nowhere is a numerical blow-up.
    """
    if n_bad > 0:
        return STATUS_NONFINITE
    if n_out > 0:
        return STATUS_LEFT_DOMAIN
    if n_in > 0:
        return STATUS_PENETRATION
    if n_fast > 0:
        return STATUS_SPEED
    if ek > prm.energy_ratio * supplied + prm.energy_floor:
        return STATUS_ENERGY
    if n_band > 0:
        return STATUS_DENSITY_BAND
    return STATUS_OK


@njit(cache=True)
def advance(f, b, bd, grid, prm, scratch, t, t_end, max_steps, step0):
    """Integrate from time t to exactly t_end (s) or for max_steps steps.

    The step is: fluid predictor → body poses (if any move) → neighbours, EOS,
    walls, pair forces → body loads (every step for dynamic bodies, on the last
    step for recording) → fluid and body correctors → periodic Shepard filter
    (correction "shepard") → checks.  The last step is
    shortened to land on t_end, so samples are taken at exact times (no
    interpolation).  Returns (t, steps, status, dt).
    """
    steps = 0
    status = STATUS_OK
    dt = 0.0
    while t < t_end and steps < max_steps:
        dt = stable_time_step(f, prm)
        if not (dt >= prm.dt_floor):
            status = STATUS_DT_COLLAPSE
            break
        last = False
        if t + 1.0001 * dt >= t_end:
            dt = t_end - t
            last = True
        predict(f.pos, f.vel, f.vel_half, f.acc, f.rho, f.rho_half, f.drho, dt)
        if prm.moving:
            predict_bodies(bd, dt, t + dt)
            place_body_particles(b.pos, b.vel, b.acc, b.body, b.local, bd)
            build_boundary_cells(b, grid)
        reorder = (step0 + steps) % prm.reorder_every == 0
        evaluate_rates(f, b, grid, prm, scratch, reorder)
        if prm.dynamic or (prm.loads and last):
            evaluate_loads(f, b, bd, grid, prm)
        n_bad, n_band, n_out, n_in, n_fast, ek, ep, ee, pw = correct(
            f.pos, f.vel, f.vel_half, f.acc, f.rho, f.rho_half, f.drho, f.mass, f.wall_sum,
            f.wall_power, dt, prm)
        bd.work_in[0] += pw * dt
        if prm.dynamic:
            correct_bodies(bd, dt, prm.g)
        if prm.shepard_every > 0 and (step0 + steps + 1) % prm.shepard_every == 0:
            shepard_density(f.pos, f.rho, f.mass, b.pos, b.rho, b.vol, grid, prm, scratch.sca)
            f.rho[:] = scratch.sca
        t = t_end if last else t + dt
        steps += 1
        status = step_status(n_bad, n_band, n_out, n_in, n_fast, ek,
                             energy_supplied(ep, ee, bd.work_in[0], prm), prm)
        if status != STATUS_OK:
            break
    return t, steps, status, dt
