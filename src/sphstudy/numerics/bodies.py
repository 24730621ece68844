"""Rigid bodies made of boundary particles: prescribed and dynamic motion, the
kinematics of their particles, and the load the fluid puts on them.

Pose: reference point X and pitch θ (counter-clockwise in the x–z plane); a body
particle at body-frame l sits at x = X + R(θ) l and moves with v = V + ω × r,
a = A + α × r − ω² r.  Dynamic bodies follow Newton's law on their free DOFs with the
same kick–drift–kick scheme as the fluid (:mod:`.integrate`).
"""

import math

from numba import njit, prange

from ..state import BODY_DYNAMIC, BODY_PRESCRIBED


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
