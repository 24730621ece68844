"""Pressure corrections: the paper's Shepard re-initialisation and Rusanov flux, and δ-SPH.

Each correction is one CORRECTION_* code of :data:`sphstudy.state.CORRECTIONS`; the
active one is ``prm.correction`` with its ``prm.correction_*`` settings.  It acts through two
hooks, so the pair loops and the time loop never name a correction:

* a density-diffusion term in the continuity equation, summed pair by pair
  (:func:`diffusion_active`, :func:`diffusion_pair`) and scaled once per particle
  (:func:`diffusion_rate`): ``rusanov``, ``delta``, ``riemann`` (its u* is the Rusanov flux),
  ``antuono`` (δ-SPH with the renormalised density gradient of a pass before the rates',
  :func:`density_gradient`);
* a change of an approaching pair's dissipation Π_ij in the momentum equation
  (:func:`pair_dissipation`): ``riemann`` adds the limited Riemann pressure
  (:func:`riemann_dissipation`, in the pair loops :func:`riemann_viscous_dissipation`)
  between fluid particles;
* a periodic re-initialisation after a step (:func:`periodic_correction`): ``shepard``.

A new correction adds its code to the table and its branch here.
"""

import math

from numba import njit, prange

from ..state import (CORRECTION_ANTUONO, CORRECTION_DELTA, CORRECTION_RIEMANN,
                     CORRECTION_RUSANOV, CORRECTION_SHEPARD, PACK_M, PACK_RHO)

#: η of the low-dissipation limiter β = min(η ΔU / c̄, 1) (Zhang, Hu & Adams 2017)
RIEMANN_LIMITER = 3.0
from .neighbors import cell_window, row_span, window_row
from .smoothing import pair_smoothing, wendland_c2, wendland_c2_gradient_factor


@njit(cache=True, error_model="numpy", inline="always")
def delta_diffusion(f, rz, rho_i, rho_j, m_j, gr, prm):
    """One pair's share of the δ-SPH density diffusion, ``delta`` and ``antuono``.

    dρ_i/dt += δ h c0 Σ_j ψ_ij · ∇_i W_ij V_j with

    * ``delta`` (Molteni & Colagrossi 2009, the hydrostatic part removed as Fourtakas et
      al. 2019): ψ_ij = 2 (ρ_j − ρ_i − ρ^H_ji) r_ji / |r_ij|², ρ^H_ji = ρ0 g (z_i − z_j) / c0²
      the linearised hydrostatic density difference, gr = 0;
    * ``antuono`` (Antuono et al. 2010, Comput. Phys. Commun. 181, eq. 7):
      ψ_ij = 2 (ρ_j − ρ_i) r_ji / |r_ij|² − (⟨∇ρ⟩^L_i + ⟨∇ρ⟩^L_j), correction_hydro = 0 and
      gr = (⟨∇ρ⟩^L_i + ⟨∇ρ⟩^L_j) · r_ij (kg/m³) from :func:`density_gradient`.  The two
      halves cancel exactly for any linear density field, whatever the kernel support: in
      δ-SPH's first form they cancel only in a full support, so a pressure gradient at the
      free surface or against a body (where the fluid sum is cut) feeds a spurious
      density flux of order δ c0 |∇ρ|.

    With ∇_i W_ij = F r_ij and V_j ≈ m_j / ρ_i both are (2 δ h c0 / ρ_i) Σ_j F m_j (ρ_i − ρ_j
    + ρ0 g r_z / c0² − gr / 2); this function returns the summand F m_j (…)
    (kg²/m^(dim+3)), the caller applies 2 δ h c0 / ρ_i once per particle.  rz = z_i − z_j (m).
    """
    return f * m_j * (rho_i - rho_j + prm.correction_hydro * rz - 0.5 * gr)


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
    delta = prm.correction == CORRECTION_DELTA or prm.correction == CORRECTION_ANTUONO
    return delta and not wall_pass


@njit(cache=True, error_model="numpy", inline="always")
def diffusion_pair(f, r2, rz, rho_i, rho_j, p_i, pr_j, m_j, gr, prm):
    """The pair summand of the active diffusion term (see the two functions above).

    f: kernel gradient factor F; r2 = |r_ij|² (m²); rz = z_i − z_j (m); p_i (Pa) and
    pr_j = p_j/ρ_j² of the neighbour's packed row; m_j (kg, kg/m in 2D); gr: the pair's
    (⟨∇ρ⟩^L_i + ⟨∇ρ⟩^L_j) · r_ij for ``antuono`` (kg/m³), else 0.
    """
    if prm.correction == CORRECTION_RUSANOV or prm.correction == CORRECTION_RIEMANN:
        return rusanov_diffusion(f, r2, rz, p_i, pr_j * rho_j * rho_j, m_j, prm)
    return delta_diffusion(f, rz, rho_i, rho_j, m_j, gr, prm)


@njit(cache=True, error_model="numpy", inline="always")
def diffusion_rate(prm, total, rho_i, cs_i):
    """dρ_i/dt (kg/m³/s) of the summed pair terms ``total``: ε/(ρ_i c_i) × Σ (Rusanov,
    riemann) or 2 δ h c0 / ρ_i × Σ (δ-SPH: delta, antuono)."""
    if prm.correction == CORRECTION_RUSANOV or prm.correction == CORRECTION_RIEMANN:
        return prm.correction_strength / (rho_i * cs_i) * total
    return 2.0 * prm.correction_strength / rho_i * total


@njit(cache=True, inline="always")
def diffusion_scale(prm, h):
    """Factor (1) of a pair summand with its own smoothing length h (m) under more than
    one spacing: δ-SPH's δ h c0 is the pair's, h/prm.h of :func:`diffusion_rate`'s (so the
    pair's mass flux stays antisymmetric); the Rusanov flux has no h (1)."""
    if prm.correction == CORRECTION_RUSANOV or prm.correction == CORRECTION_RIEMANN:
        return 1.0
    return h / prm.h


@njit(cache=True, error_model="numpy", inline="always")
def pair_dissipation(prm, wall_pair, visc, rho_bar, r, r2, vr, rho_i, rho_j, cs_i, cs_j, un):
    """Π_ij (m⁵/(kg s²)) of an approaching pair under the active correction: Monaghan's
    artificial viscosity visc / ρ̄ (``visc`` = −α c̄ μ_ij + β μ_ij² with the pair's α,
    m²/s², ``rho_bar`` = ρ̄ = (ρ_i + ρ_j)/2), plus for ``riemann`` the limited Riemann
    pressure (:func:`riemann_dissipation`, both over one denominator,
    :func:`riemann_viscous_dissipation`) between fluid particles and, with
    ``prm.riemann_walls``, across walls.

    Inputs: the pair's distance r (m) and its square r2 (m²), vr = v_ij · r_ij (m²/s,
    negative), densities (kg/m³) and sound speeds (m/s); ``wall_pair`` tells fluid–wall
    pairs (whose forces the walls feel through the same function) from fluid–fluid ones.
    Across a wall the Riemann problem is posed along the wall's normal n_w against the
    wall's mirrored state (Zhang et al. 2017, §3.3): the wall's pressure is the fluid's
    extrapolated one (Adami et al. 2012, already in ρ_j, c_j) and its velocity 2 v_w − v_i,
    so the jump is ΔU = −2 un, un = (v_i − v_w) · n_w (m/s), where the fluid approaches the
    wall (un < 0), and nothing where it slides along it or leaves.  The resulting pressure
    acts through the pair's kernel gradient like the wall's pressure itself.  Without
    ``riemann_walls`` wall pairs keep the wall's α only.
    """
    if prm.correction == CORRECTION_RIEMANN:
        if not wall_pair:
            return riemann_viscous_dissipation(visc, rho_bar, r, r2, vr, rho_i, rho_j, cs_i,
                                               cs_j)
        # vr < 0: an approaching pair only, as between fluid particles (the pair loops call
        # this for every pair, with vr clipped at 0)
        if prm.riemann_walls and un < 0.0 and vr < 0.0:
            return visc / rho_bar + riemann_jump_dissipation(-2.0 * un, rho_i, rho_j, cs_i,
                                                             cs_j)
    return visc / rho_bar


@njit(cache=True, error_model="numpy", inline="always")
def riemann_viscous_dissipation(visc, rho_bar, r, r2, vr, rho_i, rho_j, cs_i, cs_j):
    """Monaghan's visc / ρ̄ plus :func:`riemann_dissipation` (m⁵/(kg s²)), with one division
    instead of three.

    With ΔU = −vr / r ≥ 0, the limited jump's c̄ β ΔU = min(η ΔU, c̄) ΔU = min(η vr²,
    −c̄ vr r) / r², so

      Π_ij = [visc ρ_i ρ_j r² + ρ̄² min(η vr², −c̄ vr r)] / (ρ̄ ρ_i ρ_j r²),

    the same value as the sum of the two terms up to round-off.  The 1e-300 in the
    denominator (against ρ̄ ρ_i ρ_j r² ≈ 1e9 r² kg³/m⁷) rounds nothing for r > 1e-150 m and
    gives a particle's own pair (r = 0, vr = 0, visc = 0: the pair loops evaluate every
    pair, vr clipped at 0) exactly 0, not 0/0.
    """
    c = 0.5 * (cs_i + cs_j)
    rr = rho_i * rho_j
    jump = rho_bar * rho_bar * min(RIEMANN_LIMITER * vr * vr, -c * vr * r)
    return (visc * rr * r2 + jump) / (rho_bar * rr * r2 + 1e-300)


@njit(cache=True, error_model="numpy", inline="always")
def riemann_dissipation(r, vr, rho_i, rho_j, cs_i, cs_j):
    """Π_ij of the acoustic Riemann solution along the pair axis with the low-dissipation
    limiter of Zhang, Hu & Adams (2017, J. Comput. Phys. 335), for an approaching pair:
    :func:`riemann_jump_dissipation` of ΔU = U_L − U_R = −v_ij·r_ij / |r_ij| = −vr / r > 0
    (m/s), the axis from i to j."""
    # + 1e-300 changes no r > 1e-284 m, and a particle's own pair (r = 0, vr = 0: the pair
    # loops evaluate every pair, vr clipped at 0) gets ΔU = 0, not 0/0
    return riemann_jump_dissipation(-vr / (r + 1e-300), rho_i, rho_j, cs_i, cs_j)


@njit(cache=True, error_model="numpy", inline="always")
def riemann_jump_dissipation(du, rho_i, rho_j, cs_i, cs_j):
    """Π_ij (m⁵/(kg s²)) of the linearised acoustic Riemann solution for a velocity jump
    du = ΔU > 0 (m/s, compression): p* = p̄ + ½ Z̄ β ΔU, Z̄ = ρ̄ c̄, β = min(η ΔU / c̄, 1),
    η = :data:`RIEMANN_LIMITER`: no dissipation in expansion, dissipation growing as the
    square of the velocity jump in weak compression (β ≪ 1) and the full acoustic impedance
    in strong compression.  In the momentum equation's symmetric form its share is
    Π_ij = 2 (p* − p̄) / (ρ_i ρ_j) = Z̄ β ΔU / (ρ_i ρ_j).
    """
    c = 0.5 * (cs_i + cs_j)
    # c̄ β = min(η ΔU, c̄): one division fewer per pair
    return 0.5 * (rho_i + rho_j) * min(RIEMANN_LIMITER * du, c) * du / (rho_i * rho_j)


#: smallest eigenvalue of the renormalisation matrix below which ⟨∇ρ⟩^L falls back to the
#: plain sum (L = I): ≈ 1 in a full support, 0.5 on a flat free surface, 0.25 (2D) and 0.19
#: (3D) in a tank's top corners, → 0 for spray with a neighbour or two, where the inverse
#: would amplify the sum's noise by 1/λ
RENORM_EIG_MIN = 0.1


@njit(cache=True, error_model="numpy", inline="always")
def _smallest_eigenvalue(m00, m01, m02, m11, m12, m22, dim):
    """Smallest eigenvalue of the symmetric matrix [[m00, m01, m02], [·, m11, m12],
    [·, ·, m22]] (its upper-left 2 × 2 block in 2D), in closed form (Smith 1961)."""
    if dim == 2:
        mid = 0.5 * (m00 + m11)
        half = 0.5 * (m00 - m11)
        return mid - math.sqrt(half * half + m01 * m01)
    q = (m00 + m11 + m22) / 3.0
    off = m01 * m01 + m02 * m02 + m12 * m12
    d0 = m00 - q
    d1 = m11 - q
    d2 = m22 - q
    p = math.sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * off) / 6.0)
    if p == 0.0:
        return q
    # r = det((M − q I) / p) / 2, in [−1, 1] up to round-off
    r = (d0 * (d1 * d2 - m12 * m12) - m01 * (m01 * d2 - m12 * m02)
         + m02 * (m01 * m12 - d1 * m02)) / (2.0 * p * p * p)
    r = min(max(r, -1.0), 1.0)
    return q + 2.0 * p * math.cos(math.acos(r) / 3.0 + 2.0 * math.pi / 3.0)


@njit(cache=True, parallel=True, error_model="numpy")
def density_gradient(fpk, fh, grid, prm, out):
    """Renormalised density gradient ⟨∇ρ⟩^L_i (kg/m⁴) of every fluid particle (Antuono et
    al. 2010; Randles & Libersky 1996):

    ⟨∇ρ⟩^L_i = L_i Σ_j (ρ_j − ρ_i) ∇_i W_ij V_j,  L_i = [Σ_j r_ji ⊗ ∇_i W_ij V_j]⁻¹,

    over fluid neighbours j (V_j = m_j/ρ_j), so it is exact for a linear field ρ however
    the support is cut; where L_i⁻¹'s smallest eigenvalue is below :data:`RENORM_EIG_MIN`
    (spray), L_i = I.  fpk: packed
    fluid rows in cell order, fh their smoothing lengths (m; each pair's kernel is
    :func:`~.smoothing.pair_smoothing`'s); ``out`` (n, dim) is indexed like fpk (cell
    order), as the rates' pair loop reads it.
    """
    dim = grid.lo.shape[0]
    irho = 2 * dim + PACK_RHO
    im = 2 * dim + PACK_M
    for k in prange(fpk.shape[0]):
        h_i = fh[k]
        x0 = fpk[k, 0]
        x1 = fpk[k, 1]
        x2 = fpk[k, 2] if dim == 3 else 0.0
        rho_i = fpk[k, irho]
        cx, y_lo, y_hi, z_lo, z_hi = cell_window(x0, x1, x2, dim, grid.lo, grid.inv_cell,
                                                 grid.dims, grid.reach)
        # M = Σ r_ji ⊗ ∇_i W_ij V_j = −Σ F V r r (symmetric); s = Σ (ρ_j − ρ_i) F V r_ij
        m00 = m01 = m02 = m11 = m12 = m22 = 0.0
        s0 = s1 = s2 = 0.0
        for iz in range(z_lo, z_hi):
            for iy in range(y_lo, y_hi):
                a, e = row_span(grid.f_start, grid.dims, grid.reach, cx,
                                window_row(iy, iz, dim, grid.dims))
                for j in range(a, e):
                    r0 = x0 - fpk[j, 0]
                    r1 = x1 - fpk[j, 1]
                    r2 = x2 - fpk[j, 2] if dim == 3 else 0.0
                    rr = r0 * r0 + r1 * r1 + r2 * r2
                    h, ad, _, support2 = pair_smoothing(h_i, fh[j], prm.multi_h != 0, prm, dim)
                    if rr < support2 and rr > 0.0:
                        fv = (wendland_c2_gradient_factor(math.sqrt(rr), h, ad)
                              * fpk[j, im] / fpk[j, irho])
                        m00 -= fv * r0 * r0
                        m01 -= fv * r0 * r1
                        m02 -= fv * r0 * r2
                        m11 -= fv * r1 * r1
                        m12 -= fv * r1 * r2
                        m22 -= fv * r2 * r2
                        dq = (fpk[j, irho] - rho_i) * fv
                        s0 += dq * r0
                        s1 += dq * r1
                        s2 += dq * r2
        well_posed = _smallest_eigenvalue(m00, m01, m02, m11, m12, m22, dim) > RENORM_EIG_MIN
        if dim == 2:
            det = m00 * m11 - m01 * m01
            if well_posed:
                out[k, 0] = (m11 * s0 - m01 * s1) / det
                out[k, 1] = (m00 * s1 - m01 * s0) / det
            else:
                out[k, 0] = s0
                out[k, 1] = s1
        else:
            c00 = m11 * m22 - m12 * m12
            c01 = m02 * m12 - m01 * m22
            c02 = m01 * m12 - m02 * m11
            det = m00 * c00 + m01 * c01 + m02 * c02
            if well_posed:
                c11 = m00 * m22 - m02 * m02
                c12 = m01 * m02 - m00 * m12
                c22 = m00 * m11 - m01 * m01
                out[k, 0] = (c00 * s0 + c01 * s1 + c02 * s2) / det
                out[k, 1] = (c01 * s0 + c11 * s1 + c12 * s2) / det
                out[k, 2] = (c02 * s0 + c12 * s1 + c22 * s2) / det
            else:
                out[k, 0] = s0
                out[k, 1] = s1
                out[k, 2] = s2


@njit(cache=True, parallel=True, error_model="numpy")
def density_gradient_2d(fpk, fh, grid, prm, out):
    """:func:`density_gradient` written out for 2D, as the rates' pair loop is: the row loop
    keeps the coordinates in registers (the same sums in the same order, so the same
    result to the last bit)."""
    irho = 4 + PACK_RHO
    im = 4 + PACK_M
    dims = grid.dims
    rc = grid.reach
    for k in prange(fpk.shape[0]):
        h_i = fh[k]
        x0 = fpk[k, 0]
        x1 = fpk[k, 1]
        rho_i = fpk[k, irho]
        cx, _, _, z_lo, z_hi = cell_window(x0, x1, 0.0, 2, grid.lo, grid.inv_cell, dims, rc)
        m00 = m01 = m11 = s0 = s1 = 0.0
        for iz in range(z_lo, z_hi):
            a, e = row_span(grid.f_start, dims, rc, cx, iz)
            for j in range(a, e):
                r0 = x0 - fpk[j, 0]
                r1 = x1 - fpk[j, 1]
                rr = r0 * r0 + r1 * r1
                h, ad, _, support2 = pair_smoothing(h_i, fh[j], prm.multi_h != 0, prm, 2)
                if rr < support2 and rr > 0.0:
                    fv = (wendland_c2_gradient_factor(math.sqrt(rr), h, ad)
                          * fpk[j, im] / fpk[j, irho])
                    m00 -= fv * r0 * r0
                    m01 -= fv * r0 * r1
                    m11 -= fv * r1 * r1
                    dq = (fpk[j, irho] - rho_i) * fv
                    s0 += dq * r0
                    s1 += dq * r1
        if _smallest_eigenvalue(m00, m01, 0.0, m11, 0.0, 0.0, 2) > RENORM_EIG_MIN:
            det = m00 * m11 - m01 * m01
            out[k, 0] = (m11 * s0 - m01 * s1) / det
            out[k, 1] = (m00 * s1 - m01 * s0) / det
        else:
            out[k, 0] = s0
            out[k, 1] = s1


@njit(cache=True, parallel=True, error_model="numpy")
def shepard_density(pos, rho, mass, fh, bpos, brho, bvol, bh, grid, prm, active, out_rho):
    """Shepard density re-initialisation (paper eq. 3), kg/m³:

    ρ̃_i = Σ_j m_j W_ij / Σ_j (m_j / ρ_j) W_ij over fluid particles j (self included)
    and wall/body particles (their extrapolated ρ_w, m_w = ρ_w V_w), so that a wall
    does not cut the support.  Particles whose support is cut by the free surface
    (Σ_j V_j W_ij < 0.95, against ≈ 1 inside) keep their density: there the
    normalised average of a density gradient would shift towards the interior.
    Frozen particles (``active`` 0, :mod:`.window`) keep theirs too.  fh, bh: the fluid's
    and the walls' smoothing lengths (m; each pair's kernel is
    :func:`~.smoothing.pair_smoothing`'s).  out_rho is indexed by particle; the cell
    lists must match the positions.
    """
    dim = pos.shape[1]
    for k in prange(pos.shape[0]):
        i = grid.f_order[k]
        h_i = fh[i]
        if active[i] == 0:
            out_rho[i] = rho[i]
            continue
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
                    h, ad, _, support2 = pair_smoothing(h_i, fh[j], prm.multi_h != 0, prm, dim)
                    if r2 < support2:
                        w = wendland_c2(math.sqrt(r2), h, ad) * mass[j]
                        s += w
                        sv += w / rho[j]
                a, e = row_span(grid.b_start, grid.dims, grid.reach, cx, row)
                for kk in range(a, e):
                    j = grid.b_order[kk]
                    r2 = 0.0
                    for d in range(dim):
                        dd = pos[i, d] - bpos[j, d]
                        r2 += dd * dd
                    h, ad, _, support2 = pair_smoothing(h_i, bh[j], prm.multi_h != 0, prm, dim)
                    if r2 < support2:
                        w = wendland_c2(math.sqrt(r2), h, ad) * bvol[j]
                        s += w * brho[j]
                        sv += w
        out_rho[i] = s / sv if sv >= 0.95 else rho[i]


@njit(cache=True)
def periodic_correction(f, b, grid, prm, scratch, step):
    """Apply the correction's periodic re-initialisation after step number ``step``
    (counted from 1): Shepard every ``prm.correction_every`` steps, nothing otherwise."""
    if prm.correction == CORRECTION_SHEPARD and step % prm.correction_every == 0:
        shepard_density(f.pos, f.rho, f.mass, f.h, b.pos, b.rho, b.vol, b.h, grid, prm,
                        f.active, scratch.sca)
        f.rho[:] = scratch.sca
