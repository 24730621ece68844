"""Walls and bodies as boundary particles: the generalised wall boundary of Adami, Hu &
Adams (2012) and the hydrodynamic force on every boundary particle.

Wall state (Adami et al. 2012, eq. 27):
  p_w = [Σ_f p_f W_wf + (g − a_w) · Σ_f ρ_f r_wf W_wf] / Σ_f W_wf,
  ρ_w from the inverse EOS, wall velocity = velocity of the wall material.
Wall pressures (and the fluid pressure seen by a wall) are floored at p_wall_min, so
that walls never attract fluid.

Wall normal: n_w = −Σ_f ρ_f r_wf W_wf / |…|, the direction from the wall particle to the
fluid in its support (r_wf = x_w − x_f), formed from the same sums; on a flat wall under
water it is the wall's normal, at an edge of the wetted area it leans towards the water.
Packed with the wall's row (``PACK_NORMAL``) when ``prm.riemann_walls`` needs it; zero
where no fluid is near (and everywhere when it is off).
"""

import math

from numba import njit, prange

from ..state import PACK_C, PACK_M, PACK_NORMAL, PACK_PR, PACK_RHO
from .eos import tait_density, tait_pressure
from .neighbors import cell_window, row_span, window_row
from .pairs import pair_momentum_continuity
from .smoothing import pair_smoothing, wendland_c2


@njit(cache=True, error_model="numpy", inline="always")
def wall_side_pr(p_i, rho_i, prm):
    """p_i/ρ_i² used against wall particles, with p_i floored at prm.p_wall_min (Pa).

    A wall cannot pull fluid: tensile particle noise next to a wall would
    otherwise suck particles into it.
    """
    return max(p_i, prm.p_wall_min) / (rho_i * rho_i)


@njit(cache=True, error_model="numpy", inline="always")
def _wall_sums(x0, x1, x2, h_w, dim, fpk, fh, f_start, lo, inv_cell, dims, reach, prm, multi):
    """Σ_f W_wf, Σ_f p_f W_wf and Σ_f ρ_f r_wf W_wf (3 components, unused ones 0) at point
    (x0, x1[, x2]) (m) of smoothing length h_w (m), over the packed fluid rows ``fpk`` (their
    smoothing lengths ``fh``) of the cell list (f_start, lo, inv_cell, dims, reach); each
    pair's kernel is :func:`~.smoothing.pair_smoothing`'s (``multi``: prm.multi_h as a
    literal).  The grid comes as its
    arrays, not as the Grid tuple: handed the tuple inside the parallel loop, the same sum
    ran measurably slower (docs/accuracy.md, "The cost per pair in 3D")."""
    cx, y_lo, y_hi, z_lo, z_hi = cell_window(x0, x1, x2, dim, lo, inv_cell, dims, reach)
    irho = 2 * dim + PACK_RHO
    ipr = 2 * dim + PACK_PR
    sw = 0.0
    spw = 0.0
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    for iz in range(z_lo, z_hi):
        for iy in range(y_lo, y_hi):
            a, e = row_span(f_start, dims, reach, cx, window_row(iy, iz, dim, dims))
            for j in range(a, e):
                r0 = x0 - fpk[j, 0]
                r1 = x1 - fpk[j, 1]
                r2 = 0.0
                if dim == 3:
                    r2 = x2 - fpk[j, 2]
                rr = r0 * r0 + r1 * r1 + r2 * r2
                h, alpha_d, _, support2 = pair_smoothing(h_w, fh[j], multi, prm, dim)
                if rr < support2:
                    wk = wendland_c2(math.sqrt(rr), h, alpha_d)
                    rho = fpk[j, irho]
                    sw += wk
                    spw += fpk[j, ipr] * rho * rho * wk
                    rw = rho * wk
                    s0 += rw * r0
                    s1 += rw * r1
                    s2 += rw * r2
    return sw, spw, s0, s1, s2


@njit(cache=True, error_model="numpy", inline="always")
def _pack_wall(kb, w, bpos, bvel, bvol, bh, p, rho, bpk, bh_rows, prm):
    """Row kb of the packed walls (and of their smoothing lengths bh_rows, m) from wall
    particle w's state p (Pa), ρ (kg/m³)."""
    dim = bpos.shape[1]
    _, c = tait_pressure(rho, prm)
    for d in range(dim):
        bpk[kb, d] = bpos[w, d]
        bpk[kb, dim + d] = bvel[w, d]
    bpk[kb, 2 * dim + PACK_RHO] = rho
    bpk[kb, 2 * dim + PACK_PR] = p / (rho * rho)
    bpk[kb, 2 * dim + PACK_C] = c
    bpk[kb, 2 * dim + PACK_M] = rho * bvol[w]
    bh_rows[kb] = bh[w]


@njit(cache=True, parallel=True, error_model="numpy")
def wall_state(bpos, bvel, bacc, bvol, bh, b_order, fpk, fh, grid, prm, window, out_p, out_rho,
               out_wet, bpk, bh_rows):
    """Adami et al. (2012) eq. 27 wall pressure p_w (Pa) and ρ_w (kg/m³), then packed wall rows.

    A wall particle with no fluid in its support gets p_w = p0, ρ_w = ρ0; p_w is
    floored at prm.p_wall_min (walls carry no tension).  With ``prm.riemann_walls`` the
    row also carries the wall's normal towards the fluid (module docstring).  Loops over walls in cell order: out_p,
    out_rho and out_wet (1 where fluid is within 2h, else 0) are indexed by particle, bpk
    and bh_rows (the smoothing lengths bh, m) by sorted index; fh: the fluid rows' smoothing
    lengths (m).  Only walls within 2h of the active window's x-range ``window`` (m,
    :mod:`.window`) are updated: the others, seen by frozen fluid alone, keep their last
    p_w, ρ_w and wet mark and are packed with a zero normal.
    """
    dim = bpos.shape[1]
    inorm = 2 * dim + PACK_NORMAL
    lo = window[0] - 2.0 * prm.h
    hi = window[1] + 2.0 * prm.h
    for kb in prange(b_order.shape[0]):
        w = b_order[kb]
        if bpos[w, 0] < lo or bpos[w, 0] > hi:
            _pack_wall(kb, w, bpos, bvel, bvol, bh, out_p[w], out_rho[w], bpk, bh_rows, prm)
            if prm.riemann_walls:
                for d in range(dim):
                    bpk[kb, inorm + d] = 0.0
            continue
        x2 = bpos[w, 2] if dim == 3 else 0.0
        if prm.multi_h:
            sw, spw, s0, s1, s2 = _wall_sums(bpos[w, 0], bpos[w, 1], x2, bh[w], dim, fpk, fh,
                                             grid.f_start, grid.lo, grid.inv_cell, grid.dims,
                                             grid.reach, prm, True)
        else:
            sw, spw, s0, s1, s2 = _wall_sums(bpos[w, 0], bpos[w, 1], x2, bh[w], dim, fpk, fh,
                                             grid.f_start, grid.lo, grid.inv_cell, grid.dims,
                                             grid.reach, prm, False)
        if sw > 0.0:
            # (g − a_w)·Σ ρ r W with g = (0, …, −g)
            if dim == 2:
                gdot = -bacc[w, 0] * s0 + (-prm.g - bacc[w, 1]) * s1
            else:
                gdot = -bacc[w, 0] * s0 - bacc[w, 1] * s1 + (-prm.g - bacc[w, 2]) * s2
            p = max((spw + gdot) / sw, prm.p_wall_min)
        else:
            p = prm.p0
        rho = tait_density(p, prm)
        out_p[w] = p
        out_rho[w] = rho
        out_wet[w] = 1.0 if sw > 0.0 else 0.0
        _pack_wall(kb, w, bpos, bvel, bvol, bh, p, rho, bpk, bh_rows, prm)
        if prm.riemann_walls:
            s_norm = math.sqrt(s0 * s0 + s1 * s1 + s2 * s2)
            inv = -1.0 / s_norm if s_norm > 0.0 else 0.0
            bpk[kb, inorm] = s0 * inv
            bpk[kb, inorm + 1] = s1 * inv
            if dim == 3:
                bpk[kb, inorm + 2] = s2 * inv


@njit(cache=True, error_model="numpy", inline="always")
def _fluid_load(x0, x1, x2, v0, v1, v2, n0, n1, n2, rho_w, pr_w, cs_w, m_w, h_w, fpk, fh, grid,
                prm, multi):
    """Σ_f −m_f cm_fw r_fw (N, N/m in 2D) on a boundary particle at (x0, x1, x2) m moving
    at (v0, v1, v2) m/s, with normal (n0, n1, n2) (``prm.riemann_walls``), packed state
    ρ_w, p_w/ρ_w², c_w, m_w and smoothing length h_w (m; the fluid rows' are fh; ``multi``:
    prm.multi_h as a literal); the unused third components are 0 in 2D."""
    dim = grid.lo.shape[0]
    irho = 2 * dim + PACK_RHO
    ipr = 2 * dim + PACK_PR
    ic = 2 * dim + PACK_C
    im = 2 * dim + PACK_M
    cx, y_lo, y_hi, z_lo, z_hi = cell_window(x0, x1, x2, dim, grid.lo, grid.inv_cell,
                                             grid.dims, grid.reach)
    f0 = 0.0
    f1 = 0.0
    f2 = 0.0
    for iz in range(z_lo, z_hi):
        for iy in range(y_lo, y_hi):
            a, e = row_span(grid.f_start, grid.dims, grid.reach, cx,
                            window_row(iy, iz, dim, grid.dims))
            for j in range(a, e):
                r0 = fpk[j, 0] - x0
                r1 = fpk[j, 1] - x1
                r2 = fpk[j, 2] - x2 if dim == 3 else 0.0
                rr = r0 * r0 + r1 * r1 + r2 * r2
                # the pair as the fluid's pass forms it (fluid first): the same kernel
                h, ad, e2, support2 = pair_smoothing(fh[j], h_w, multi, prm, dim)
                if rr < support2:
                    u0 = fpk[j, dim] - v0
                    u1 = fpk[j, dim + 1] - v1
                    u2 = fpk[j, dim + 2] - v2 if dim == 3 else 0.0
                    vr = u0 * r0 + u1 * r1 + u2 * r2
                    rho_f = fpk[j, irho]
                    prw = wall_side_pr(fpk[j, ipr] * rho_f * rho_f, rho_f, prm)
                    un = u0 * n0 + u1 * n1 + u2 * n2 if prm.riemann_walls else 0.0
                    cm, _, _, _ = pair_momentum_continuity(rr, vr, rho_f, rho_w, prw, pr_w,
                                                           fpk[j, ic], cs_w, m_w,
                                                           prm.alpha_wall, prm, True, un,
                                                           h, ad, e2)
                    s = -fpk[j, im] * cm
                    f0 += s * r0
                    f1 += s * r1
                    f2 += s * r2
    return f0, f1, f2


@njit(cache=True, parallel=True, error_model="numpy")
def boundary_forces(bpk, fpk, bh_rows, fh, b_order, grid, prm, out_force):
    """Hydrodynamic force (N, N/m in 2D) on every boundary particle from its fluid neighbours.

    f_w = Σ_f −m_f cm_fw r_fw with the same pair term cm as the fluid's
    momentum equation (fluid argument first), so the loads on walls and bodies
    are exactly the reaction of what the fluid feels.  bh_rows, fh: the smoothing lengths
    (m) of the packed rows.  out_force is indexed by particle.

    Symmetry planes (``prm.sym_on``, ``prm.sym_at``): a body or wall particle on the
    fluid's side of a plane and within 2h of it also carries the load of the mirrored fluid
    beyond it, which a full model has and a half model's plane (a wall, which loads no
    body) lacks: the column next to the plane would otherwise carry about 75 % of its load
    (``evidence.symmetry_column_share``).  The plane's own wall particles, beyond it, are
    not mirrored.  The mirror image f' of fluid particle f pairs
    with w as f pairs with w's image w' (x and v reflected), so the load is Σ over the
    images w' of every non-empty set of planes within 2h, each reflected back.
    """
    dim = grid.lo.shape[0]
    irho = 2 * dim + PACK_RHO
    ipr = 2 * dim + PACK_PR
    ic = 2 * dim + PACK_C
    im = 2 * dim + PACK_M
    inorm = 2 * dim + PACK_NORMAL
    reach = 2.0 * prm.h
    at0 = prm.sym_at[0]
    at1 = prm.sym_at[1]
    for kb in prange(bpk.shape[0]):
        w = b_order[kb]
        x0 = bpk[kb, 0]
        x1 = bpk[kb, 1]
        x2 = bpk[kb, 2] if dim == 3 else 0.0
        v0 = bpk[kb, dim]
        v1 = bpk[kb, dim + 1]
        v2 = bpk[kb, dim + 2] if dim == 3 else 0.0
        n0 = n1 = n2 = 0.0
        if prm.riemann_walls:
            n0 = bpk[kb, inorm]
            n1 = bpk[kb, inorm + 1]
            n2 = bpk[kb, inorm + 2] if dim == 3 else 0.0
        rho_w = bpk[kb, irho]
        pr_w = bpk[kb, ipr]
        cs_w = bpk[kb, ic]
        m_w = bpk[kb, im]
        h_w = bh_rows[kb]
        if prm.multi_h:
            f0, f1, f2 = _fluid_load(x0, x1, x2, v0, v1, v2, n0, n1, n2, rho_w, pr_w, cs_w, m_w,
                                     h_w, fpk, fh, grid, prm, True)
        else:
            f0, f1, f2 = _fluid_load(x0, x1, x2, v0, v1, v2, n0, n1, n2, rho_w, pr_w, cs_w, m_w,
                                     h_w, fpk, fh, grid, prm, False)
        # bit d of ``near``: the plane of axis d is within 2h (planes are on horizontal
        # axes only: x in 2D, x or y in 3D)
        near = 0
        if prm.sym_on[0] and 0.0 < x0 - at0 < reach:
            near |= 1
        if dim == 3 and prm.sym_on[1] and 0.0 < x1 - at1 < reach:
            near |= 2
        for mask in range(1, near + 1):
            if mask & near != mask:
                continue
            s0 = -1.0 if mask & 1 else 1.0
            s1 = -1.0 if mask & 2 else 1.0
            g0, g1, g2 = _fluid_load(x0 if s0 > 0.0 else 2.0 * at0 - x0,
                                     x1 if s1 > 0.0 else 2.0 * at1 - x1, x2,
                                     s0 * v0, s1 * v1, v2, s0 * n0, s1 * n1, n2,
                                     rho_w, pr_w, cs_w, m_w, h_w, fpk, fh, grid, prm,
                                     prm.multi_h != 0)
            f0 += s0 * g0
            f1 += s1 * g1
            f2 += g2
        out_force[w, 0] = f0
        out_force[w, 1] = f1
        if dim == 3:
            out_force[w, 2] = f2
