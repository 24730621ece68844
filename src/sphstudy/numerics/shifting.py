"""Particle shifting: a small displacement of each fluid particle down the gradient of the
particle concentration, so that the particles stay near a regular arrangement where the
flow would stretch or clump them (the source of much of WCSPH's pressure noise).

Fickian shifting with the anti-clumping term of Lind et al. (2012, J. Comput. Phys. 231)
and the velocity-scaled diffusion coefficient of Skillen et al. (2013, Comput. Methods
Appl. Mech. Eng. 265):

  δr_i = −D_i ∇C_i,   D_i = A h |v_i| Δt,
  ∇C_i = Σ_j [1 + R (W_ij / W(Δx))^n] ∇_i W_ij V_j   (R = 0.2, n = 4; j fluid and wall),

so a particle at rest does not move and a still tank stays still.  Walls and bodies enter
C with their volumes, so a particle near a wall is not pushed into it.  Near a free surface
(position divergence ∇·r = −Σ_j r_ij·∇_i W_ij V_j below ``prm.shift_surface``; ≈ dim inside
the water) only the component tangential to the surface, normal n = −∇C/|∇C|, is kept, so
the surface is not smeared (Lind et al. 2012).  |δr| is capped at ``prm.shift_max``.

The shifted particle carries its density and velocity to first order (Skillen et al.
2013): ψ_i ← ψ_i + δr_i · ∇ψ_i with ∇ψ_i = Σ_j (ψ_j − ψ_i) ∇_i W_ij V_j over fluid
neighbours.  Masses are untouched, so mass is conserved exactly.

The sums run inside the rates' pair loop (:mod:`.rates`, :func:`shift_pair`), over the
same pairs and at the same evaluation state, so shifting adds no neighbour pass; they
are kept per particle in ``Fluid.shift_grad`` (columns: ∇C, ∇·r, ∇ρ, ∇v row by row, see
:func:`shift_columns`) and applied after the step's corrector (:func:`shift_particles`).

The shift is applied every ``prm.shift_every`` steps (:func:`shift_due`), with Δt the time
since the last shift (``Fluid.shift_time``), so the displacement per unit time is that of
a shift every step.  Shifting acts on the advective time scale (|v| Δt ≲ 0.03 h per
acoustic step), so applying it every few acoustic steps is an operator splitting of the
same diffusion, and the pair loop forms the sums only on the steps that use them.
"""

import math

from numba import njit, prange

from .smoothing import wendland_c2

#: R and n of the anti-clumping term (Lind et al. 2012; Monaghan 2000's tensile correction)
SHIFT_CLUMP_R = 0.2
SHIFT_CLUMP_N = 4


@njit(cache=True, inline="always")
def shift_columns(dim):
    """Columns of ``Fluid.shift_grad`` in ``dim`` dimensions: ∇C at [0, dim), ∇·r at dim,
    ∇ρ at [dim + 1, 2 dim + 1), ∂v_a/∂x_b at 2 dim + 1 + a dim + b; (count, ∇·r, ∇ρ, ∇v)."""
    return 2 * dim + 1 + dim * dim, dim, dim + 1, 2 * dim + 1


@njit(cache=True, error_model="numpy", inline="always")
def shift_pair(f, r2, m_j, rho_j, prm):
    """One pair's weights for the shifting sums: (F V_j, [1 + R (W_ij/W(Δx))^n] F V_j).

    f: the pair's kernel gradient factor F (∇_i W_ij = F r_ij, 1/m^(dim+2)); r2 = |r_ij|²
    (m²); V_j = m_j/ρ_j (a wall particle's row holds ρ_w V_w and ρ_w).  The exact volume
    matters: V_j ≈ m_j/ρ_i would turn a smooth compression into a concentration gradient
    ∇C ≈ ∇ρ/ρ and shift particles out of the high-pressure zone.  The caller forms
    ∇C += the second × r_ij, ∇·r −= the first × r², and for fluid neighbours
    ∇ψ += (ψ_j − ψ_i) × the first × r_ij.
    """
    fv = f * m_j / rho_j
    q = wendland_c2(math.sqrt(r2), prm.h, prm.alpha_d) * prm.shift_inv_wdx
    q2 = q * q
    return fv, (1.0 + SHIFT_CLUMP_R * q2 * q2) * fv


@njit(cache=True, error_model="numpy", inline="always")
def _shift_of(sg, i, dim, speed, dt, prm):
    """δr_i (3 components, the unused one 0) from particle i's sums: −A h |v| Δt ∇C, its
    normal part removed in the free-surface region, capped at prm.shift_max."""
    c0 = sg[i, 0]
    c1 = sg[i, 1]
    c2 = sg[i, 2] if dim == 3 else 0.0
    coef = -prm.shift_a * prm.h * speed * dt
    s0 = coef * c0
    s1 = coef * c1
    s2 = coef * c2
    if sg[i, dim] < prm.shift_surface:
        # free-surface region: keep the tangential part only (n = −∇C/|∇C|)
        gg = c0 * c0 + c1 * c1 + c2 * c2
        if gg > 0.0:
            sn = (s0 * c0 + s1 * c1 + s2 * c2) / gg
            s0 -= sn * c0
            s1 -= sn * c1
            s2 -= sn * c2
    ss = s0 * s0 + s1 * s1 + s2 * s2
    if ss > prm.shift_max * prm.shift_max:
        scale = prm.shift_max / math.sqrt(ss)
        s0 *= scale
        s1 *= scale
        s2 *= scale
    return s0, s1, s2


@njit(cache=True, parallel=True, error_model="numpy")
def shift_vectors(sg, vel, dt, prm, out_shift):
    """δr_i (m) of every fluid particle from its sums ``sg`` (``Fluid.shift_grad``) and its
    velocity (m/s) after a step of ``dt`` (s); out_shift (n, dim)."""
    dim = vel.shape[1]
    for i in prange(vel.shape[0]):
        speed = 0.0
        for d in range(dim):
            speed += vel[i, d] * vel[i, d]
        s0, s1, s2 = _shift_of(sg, i, dim, math.sqrt(speed), dt, prm)
        out_shift[i, 0] = s0
        out_shift[i, 1] = s1
        if dim == 3:
            out_shift[i, 2] = s2


@njit(cache=True, parallel=True, error_model="numpy")
def apply_shift(pos, vel, rho, mass, sg, shift, active):
    """pos += δr, and ρ, v carried to the shifted position to first order (live particles;
    not retired ones, mass 0, nor frozen ones, ``active`` 0, :mod:`.window`)."""
    dim = pos.shape[1]
    _, _, irho, ivel = shift_columns(dim)
    for i in prange(pos.shape[0]):
        if mass[i] == 0.0 or active[i] == 0:
            continue
        drho = 0.0
        for b in range(dim):
            drho += shift[i, b] * sg[i, irho + b]
        for a in range(dim):
            dv = 0.0
            for b in range(dim):
                dv += shift[i, b] * sg[i, ivel + a * dim + b]
            vel[i, a] += dv
        for b in range(dim):
            pos[i, b] += shift[i, b]
        rho[i] += drho


@njit(cache=True, inline="always")
def shift_due(prm, step):
    """True if particle shifting is on and due after step number ``step`` (from 1)."""
    return prm.shift_a > 0.0 and step % prm.shift_every == 0


@njit(cache=True)
def shift_particles(f, prm, scratch, dt, due):
    """Particle shifting after a step of ``dt`` (s); nothing if ``prm.shift_a`` is 0.

    Adds ``dt`` to the time since the last shift (``f.shift_time``); if ``due``
    (:func:`shift_due`) shifts with that time as Δt, from the sums of the step's
    evaluation (``f.shift_grad``; the positions have not moved since), using
    ``scratch.vec`` for δr, and restarts the clock.
    """
    if prm.shift_a <= 0.0:
        return
    f.shift_time[0] += dt
    if not due:
        return
    shift_vectors(f.shift_grad, f.vel, f.shift_time[0], prm, scratch.vec)
    apply_shift(f.pos, f.vel, f.rho, f.mass, f.shift_grad, scratch.vec, f.active)
    f.shift_time[0] = 0.0
