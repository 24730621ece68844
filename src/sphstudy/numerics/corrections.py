"""Pressure corrections: the paper's Shepard re-initialisation and Rusanov flux, and δ-SPH.

Each correction is one CORRECTION_* code of :data:`sphstudy.state.CORRECTIONS`; the
active one is ``prm.correction`` with its ``prm.correction_*`` settings.  It acts through two
hooks, so the pair loops and the time loop never name a correction:

* a density-diffusion term in the continuity equation, summed pair by pair
  (:func:`diffusion_active`, :func:`diffusion_pair`) and scaled once per particle
  (:func:`diffusion_rate`): ``rusanov``, ``delta``, ``riemann`` (its u* is the Rusanov flux);
* a change of an approaching pair's dissipation Π_ij in the momentum equation
  (:func:`pair_dissipation`): ``riemann`` adds the limited Riemann pressure
  (:func:`riemann_dissipation`) between fluid particles;
* a periodic re-initialisation after a step (:func:`periodic_correction`): ``shepard``.

A new correction adds its code to the table and its branch here.
"""

import math

from numba import njit, prange

from ..state import (CORRECTION_DELTA, CORRECTION_RIEMANN, CORRECTION_RUSANOV,
                     CORRECTION_SHEPARD)

#: η of the low-dissipation limiter β = min(η ΔU / c̄, 1) (Zhang, Hu & Adams 2017)
RIEMANN_LIMITER = 3.0
from .neighbors import cell_window, row_span, window_row
from .smoothing import wendland_c2


@njit(cache=True, error_model="numpy", inline="always")
def delta_diffusion(f, rz, rho_i, rho_j, m_j, prm):
    """One pair's share of the δ-SPH density diffusion (Molteni & Colagrossi 2009, with
    the hydrostatic part removed as Fourtakas et al. 2019):

    dρ_i/dt += δ h c0 Σ_j ψ_ij · ∇_i W_ij V_j,  ψ_ij = 2 (ρ_j − ρ_i − ρ^H_ji) r_ji / |r_ij|²,
    ρ^H_ji = ρ0 g (z_i − z_j) / c0² (linearised hydrostatic density difference).  With
    ∇_i W_ij = F r_ij and V_j ≈ m_j / ρ_i this is (2 δ h c0 / ρ_i) Σ_j F m_j (ρ_i − ρ_j +
    ρ0 g r_z / c0²); this function returns the summand F m_j (…) (kg²/m^(dim+3)), the
    caller applies 2 δ h c0 / ρ_i once per particle.  rz = z_i − z_j (m).
    """
    return f * m_j * (rho_i - rho_j + prm.correction_hydro * rz)


@njit(cache=True, error_model="numpy", inline="always")
def rusanov_diffusion(f, r2, rz, p_i, p_j, m_j, prm):
    """One pair's share of the Rusanov (acoustic Riemann, GPH) density flux.

    The acoustic solution of the pair (paper eq. 5) moves the continuity velocity
    by u* − ū = (p_i − p_j)/(Z_i + Z_j) along r_ij (Z = ρ c), so eq. 4 gains
    2 ε Σ_j m_j F |r_ij| (p_i − p_j)/(Z_i + Z_j) ≈ (ε / Z_i) Σ_j m_j F |r_ij| (p_i − p_j),
    the form of eq. 6 without its Courant linearisation (no Δt, no χ).  Returns the
    summand m_j F |r| (p_i − p_j + ρ0 g r_z): as for δ-SPH (Fourtakas et al. 2019) the
    hydrostatic jump is removed, else the flux drives a still tank away from hydrostatic
    balance.  The caller applies ε / Z_i once per particle.  The velocity part of the
    solution (p*, "similar to artificial viscosity") is left to the Monaghan term, which
    it would otherwise duplicate with an effective α of order 1.
    """
    return m_j * f * math.sqrt(r2) * (p_i - p_j + prm.rho0 * prm.g * rz)


@njit(cache=True, inline="always")
def diffusion_active(prm, wall_pass):
    """Whether the correction adds a pair term to the continuity equation in this pass.

    δ-SPH diffuses between fluid particles only (a wall's extrapolated density is not a
    fluid state to diffuse towards); the Rusanov flux acts across walls too.
    """
    if prm.correction == CORRECTION_RUSANOV or prm.correction == CORRECTION_RIEMANN:
        return True
    return prm.correction == CORRECTION_DELTA and not wall_pass


@njit(cache=True, error_model="numpy", inline="always")
def diffusion_pair(f, r2, rz, rho_i, rho_j, p_i, pr_j, m_j, prm):
    """The pair summand of the active diffusion term (see the two functions above).

    f: kernel gradient factor F; r2 = |r_ij|² (m²); rz = z_i − z_j (m); p_i (Pa) and
    pr_j = p_j/ρ_j² of the neighbour's packed row; m_j (kg, kg/m in 2D).
    """
    if prm.correction == CORRECTION_RUSANOV or prm.correction == CORRECTION_RIEMANN:
        return rusanov_diffusion(f, r2, rz, p_i, pr_j * rho_j * rho_j, m_j, prm)
    return delta_diffusion(f, rz, rho_i, rho_j, m_j, prm)


@njit(cache=True, error_model="numpy", inline="always")
def diffusion_rate(prm, total, rho_i, cs_i):
    """dρ_i/dt (kg/m³/s) of the summed pair terms ``total``: ε/(ρ_i c_i) × Σ (Rusanov,
    riemann) or 2 δ h c0 / ρ_i × Σ (δ-SPH)."""
    if prm.correction == CORRECTION_RUSANOV or prm.correction == CORRECTION_RIEMANN:
        return prm.correction_strength / (rho_i * cs_i) * total
    return 2.0 * prm.correction_strength / rho_i * total


@njit(cache=True, error_model="numpy", inline="always")
def pair_dissipation(prm, wall_pair, monaghan, r, vr, rho_i, rho_j, cs_i, cs_j):
    """Π_ij (m⁵/(kg s²)) of an approaching pair under the active correction: ``monaghan``
    (the artificial viscosity with the pair's α), plus for ``riemann`` between fluid
    particles the limited Riemann pressure (:func:`riemann_dissipation`).

    Inputs: the pair's distance r (m), vr = v_ij · r_ij (m²/s, negative), densities
    (kg/m³) and sound speeds (m/s); ``wall_pair`` tells fluid–wall pairs (whose forces the
    walls feel through the same function) from fluid–fluid ones.  Wall pairs keep the
    wall's α only: a Riemann jump along the pair axis against a body sliding past the
    water would drag it, and the wall form that mirrors only the normal velocity (Zhang et
    al. 2017) needs wall normals.
    """
    if prm.correction == CORRECTION_RIEMANN and not wall_pair:
        return monaghan + riemann_dissipation(r, vr, rho_i, rho_j, cs_i, cs_j)
    return monaghan


@njit(cache=True, error_model="numpy", inline="always")
def riemann_dissipation(r, vr, rho_i, rho_j, cs_i, cs_j):
    """Π_ij of the acoustic Riemann solution along the pair axis with the low-dissipation
    limiter of Zhang, Hu & Adams (2017, J. Comput. Phys. 335), for an approaching pair.

    With the axis from i to j, ΔU = U_L − U_R = −v_ij·r_ij / |r_ij| = −vr / r > 0 (m/s);
    the linearised solution gives p* = p̄ + ½ Z̄ β ΔU, Z̄ = ρ̄ c̄, β = min(η ΔU / c̄, 1),
    η = :data:`RIEMANN_LIMITER`: no dissipation in expansion, dissipation growing as the
    square of the velocity jump in weak compression (β ≪ 1) and the full acoustic impedance
    in strong compression.  In the momentum equation's symmetric form its share is
    Π_ij = 2 (p* − p̄) / (ρ_i ρ_j) = Z̄ β ΔU / (ρ_i ρ_j) (m⁵/(kg s²)).
    """
    du = -vr / r
    c = 0.5 * (cs_i + cs_j)
    beta = min(RIEMANN_LIMITER * du / c, 1.0)
    return 0.5 * (rho_i + rho_j) * c * beta * du / (rho_i * rho_j)


@njit(cache=True, parallel=True, error_model="numpy")
def shepard_density(pos, rho, mass, bpos, brho, bvol, grid, prm, out_rho):
    """Shepard density re-initialisation (paper eq. 3), kg/m³:

    ρ̃_i = Σ_j m_j W_ij / Σ_j (m_j / ρ_j) W_ij over fluid particles j (self included)
    and wall/body particles (their extrapolated ρ_w, m_w = ρ_w V_w), so that a wall
    does not cut the support.  Particles whose support is cut by the free surface
    (Σ_j V_j W_ij < 0.95, against ≈ 1 inside) keep their density: there the
    normalised average of a density gradient would shift towards the interior.
    out_rho is indexed by particle; the cell lists must match the positions.
    """
    dim = pos.shape[1]
    support2 = 4.0 * prm.h * prm.h
    for k in prange(pos.shape[0]):
        i = grid.f_order[k]
        x2 = pos[i, 2] if dim == 3 else 0.0
        cx, y_lo, y_hi, z_lo, z_hi = cell_window(pos[i, 0], pos[i, 1], x2, dim, grid.lo,
                                                 grid.inv_cell, grid.dims, grid.reach)
        s = 0.0
        sv = 0.0
        for iz in range(z_lo, z_hi):
            for iy in range(y_lo, y_hi):
                row = window_row(iy, iz, dim, grid.dims)
                a, e = row_span(grid.f_start, grid.dims, grid.reach, cx, row)
                for kk in range(a, e):
                    j = grid.f_order[kk]
                    r2 = 0.0
                    for d in range(dim):
                        dd = pos[i, d] - pos[j, d]
                        r2 += dd * dd
                    if r2 < support2:
                        w = wendland_c2(math.sqrt(r2), prm.h, prm.alpha_d) * mass[j]
                        s += w
                        sv += w / rho[j]
                a, e = row_span(grid.b_start, grid.dims, grid.reach, cx, row)
                for kk in range(a, e):
                    j = grid.b_order[kk]
                    r2 = 0.0
                    for d in range(dim):
                        dd = pos[i, d] - bpos[j, d]
                        r2 += dd * dd
                    if r2 < support2:
                        w = wendland_c2(math.sqrt(r2), prm.h, prm.alpha_d) * bvol[j]
                        s += w * brho[j]
                        sv += w
        out_rho[i] = s / sv if sv >= 0.95 else rho[i]


@njit(cache=True)
def periodic_correction(f, b, grid, prm, scratch, step):
    """Apply the correction's periodic re-initialisation after step number ``step``
    (counted from 1): Shepard every ``prm.correction_every`` steps, nothing otherwise."""
    if prm.correction == CORRECTION_SHEPARD and step % prm.correction_every == 0:
        shepard_density(f.pos, f.rho, f.mass, b.pos, b.rho, b.vol, grid, prm, scratch.sca)
        f.rho[:] = scratch.sca
