"""Pair interactions of weakly compressible SPH: EOS, wall state, rates.

Model (Monaghan 1994, 2005; paper eqs. 1–2):
  p = p0 + B[(ρ/ρ0)^γ − 1], B = c0² ρ0 / γ                      (Tait/Murnaghan)
  dρ_i/dt = Σ_j m_j v_ij · ∇_i W_ij                              (continuity)
  dv_i/dt = −Σ_j m_j (p_i/ρ_i² + p_j/ρ_j² + Π_ij) ∇_i W_ij + g  (momentum)
  Π_ij = (−α c̄ μ_ij + β μ_ij²)/ρ̄ if v_ij·r_ij < 0 else 0,
  μ_ij = h v_ij·r_ij / (r_ij² + η²), η² = 0.01 h²              (Monaghan & Gingold 1983)
Walls: generalised wall boundary of Adami, Hu & Adams (2012), eq. 27:
  p_w = [Σ_f p_f W_wf + (g − a_w) · Σ_f ρ_f r_wf W_wf] / Σ_f W_wf,
  ρ_w from the inverse EOS, wall velocity = velocity of the wall material;
  wall pressures (and the fluid pressure seen by a wall) are floored at
  p_wall_min so that walls never attract fluid.

Memory layout: every evaluation first packs what a neighbour contributes into
one row per particle, in cell order (``packed[k]`` for sorted index k):
columns [0, dim) position, [dim, 2 dim) velocity, then ρ, p/ρ², c, m
(PACK_* offsets below).  The pair loops then stream through contiguous rows
without indirection; each particle writes only its own outputs.
"""

import math

from numba import njit, prange

from .neighbors import cell_coordinate, cell_window
from .smoothing import wendland_c2, wendland_c2_gradient_factor


@njit(cache=True, inline="always")
def pack_width(dim):
    """Columns of a packed row: position, velocity, ρ, p/ρ², c, m."""
    return 2 * dim + 4


@njit(cache=True, error_model="numpy", inline="always")
def tait_pressure(rho, prm):
    """(p, c): Tait pressure p0 + B[(ρ/ρ0)^γ − 1] (Pa) and sound speed c0 (ρ/ρ0)^((γ−1)/2) (m/s).

    The pressure is floored at p0 + prm.p_min (cavitation: water cannot carry
    more tension than about one atmosphere below ambient); below it the fluid
    expands without further pull.
    """
    ratio = rho / prm.rho0
    if prm.gamma == 7.0:
        # γ = 7: (ρ/ρ0)^7 and (ρ/ρ0)^3 by multiplication, 10× cheaper than pow
        r3 = ratio * ratio * ratio
        r7 = r3 * r3 * ratio
    else:
        r7 = ratio ** prm.gamma
        r3 = ratio ** (0.5 * (prm.gamma - 1.0))
    return max(prm.p0 + prm.B * (r7 - 1.0), prm.p0 + prm.p_min), prm.c0 * r3


@njit(cache=True, error_model="numpy", inline="always")
def tait_internal_energy(rho, prm):
    """Specific elastic energy of the Tait EOS, e(ρ) = ∫_ρ0^ρ p/ρ'² dρ' (J/kg):

    e = B/(ρ0 (γ − 1)) [(ρ/ρ0)^(γ−1) − 1] + (p0 − B)(1/ρ0 − 1/ρ),  ≈ c0² δ²/2 for
    ρ = ρ0 (1 + δ).  The fluid's density never falls below the cavitation density
    (it is clipped there), so the pressure floor does not enter.
    """
    ratio = rho / prm.rho0
    if prm.gamma == 7.0:
        r3 = ratio * ratio * ratio
        rg1 = r3 * r3
    else:
        rg1 = ratio ** (prm.gamma - 1.0)
    return (prm.B / (prm.rho0 * (prm.gamma - 1.0)) * (rg1 - 1.0)
            + (prm.p0 - prm.B) * (1.0 / prm.rho0 - 1.0 / rho))


@njit(cache=True, error_model="numpy")
def tait_density(p, prm):
    """Inverse Tait EOS ρ(p) = ρ0 [1 + (p − p0)/B]^(1/γ), kg/m³ (floored at 1e-3 ρ0)."""
    base = 1.0 + (p - prm.p0) / prm.B
    if base < 1e-3:
        base = 1e-3
    return prm.rho0 * base ** (1.0 / prm.gamma)


@njit(cache=True, parallel=True, error_model="numpy")
def pack_fluid(pos, vel, rho, mass, order, prm, out_p, out_cs, packed):
    """EOS for every fluid particle, then its packed row in cell order.

    out_p (Pa) and out_cs (m/s) are indexed by particle; packed by sorted index.
    """
    dim = pos.shape[1]
    for k in prange(order.shape[0]):
        i = order[k]
        p, c = tait_pressure(rho[i], prm)
        out_p[i] = p
        out_cs[i] = c
        for d in range(dim):
            packed[k, d] = pos[i, d]
            packed[k, dim + d] = vel[i, d]
        packed[k, 2 * dim] = rho[i]
        packed[k, 2 * dim + 1] = p / (rho[i] * rho[i])
        packed[k, 2 * dim + 2] = c
        packed[k, 2 * dim + 3] = mass[i]


@njit(cache=True, error_model="numpy", inline="always")
def pair_momentum_continuity(r2, vr, rho_i, rho_j, pr_i, pr_j, cs_i, cs_j, m_j, alpha, prm):
    """Scalar pair terms for one neighbour, independent of the dimension.

    ``alpha`` is the artificial-viscosity α of the pair: prm.alpha between fluid
    particles, prm.alpha_wall between fluid and wall particles.

    Returns (cm, dc, mu, F): dv_i/dt += cm r_ij (cm = −m_j (p_i/ρ_i² + p_j/ρ_j² + Π_ij) F),
    dρ_i/dt += dc (= m_j F v_ij·r_ij), |μ_ij| (m/s) for the viscous time step, and the
    Wendland C2 gradient factor F itself.
    """
    r = math.sqrt(r2)
    f = wendland_c2_gradient_factor(r, prm.h, prm.alpha_d)
    visc = 0.0
    mu = 0.0
    if vr < 0.0:
        mu = prm.h * vr / (r2 + prm.eta2)
        visc = (-alpha * 0.5 * (cs_i + cs_j) * mu + prm.beta * mu * mu) / (0.5 * (rho_i + rho_j))
    dc = m_j * f * vr
    cm = -m_j * (pr_i + pr_j + visc) * f
    return cm, dc, -mu, f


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
    return f * m_j * (rho_i - rho_j + prm.delta_hydro * rz)


@njit(cache=True, error_model="numpy", inline="always")
def rusanov_diffusion(f, r2, rz, p_i, p_j, m_j, prm):
    """One pair's share of the Rusanov (acoustic Riemann, GPH) density flux.

    The acoustic solution of the pair (paper eq. 5) moves the continuity velocity
    by u* − ū = (p_i − p_j)/(Z_i + Z_j) along r_ij (Z = ρ c), so eq. 4 gains
    2 ε Σ_j m_j F |r_ij| (p_i − p_j)/(Z_i + Z_j) ≈ (ε / Z_i) Σ_j m_j F |r_ij| (p_i − p_j),
    the form of eq. 6 without its Courant linearisation (no Δt, no χ).  Returns the
    summand m_j F |r| (p_i − p_j + ρ0 g r_z): as for δ-SPH (Fourtakas et al. 2019) the
    hydrostatic jump is removed, else the flux drives a still tank away from balance
    (25 % off in 20 √(H/g)).  The caller applies ε / Z_i once per particle.  The
    velocity part of the solution (p*, "similar to artificial viscosity") is left to
    the Monaghan term: in full it acts like α ≈ 1 and damped the dam break by 20 %.
    """
    return m_j * f * math.sqrt(r2) * (p_i - p_j + prm.rho0 * prm.g * rz)


@njit(cache=True, error_model="numpy", inline="always")
def wall_side_pr(p_i, rho_i, prm):
    """p_i/ρ_i² used against wall particles, with p_i floored at prm.p_wall_min (Pa).

    A wall cannot pull fluid: tensile particle noise next to a wall would
    otherwise suck particles into it.
    """
    return max(p_i, prm.p_wall_min) / (rho_i * rho_i)


@njit(cache=True, error_model="numpy", inline="always")
def _sum_rows_2d(xi, zi, vxi, vzi, rho_i, pr_i, cs_i, pk, start, cx, cz, dims, rc, dcoef,
                 alpha, prm, wall_pass):
    """Σ over the neighbours of a point among one packed particle set (2D).

    Returns (ax, az, dρ, μmax, Σ V_j W_ij, Σ a_ij · v_j) in m/s², kg/m³/s, m/s, 1,
    W/kg; the last two (V_j = m_j/ρ_j: the penetration check; a_ij · v_j: the power
    per unit fluid mass of the wall particles' forces, zero for fixed walls) are only
    formed when ``wall_pass``.
    """
    support2 = 4.0 * prm.h * prm.h
    nx = dims[0]
    ax = 0.0
    az = 0.0
    dr = 0.0
    dd = 0.0
    rd = 0.0
    p_i = pr_i * rho_i * rho_i
    mumax = 0.0
    vw = 0.0
    pw = 0.0
    for iz in range(max(cz - rc, 0), min(cz + rc + 1, dims[1])):
        a = start[iz * nx + max(cx - rc, 0)]
        b = start[iz * nx + min(cx + rc, nx - 1) + 1]
        for j in range(a, b):
            rx = xi - pk[j, 0]
            rz = zi - pk[j, 1]
            r2 = rx * rx + rz * rz
            if r2 < support2:
                vr = (vxi - pk[j, 2]) * rx + (vzi - pk[j, 3]) * rz
                cm, dc, mu, fw = pair_momentum_continuity(r2, vr, rho_i, pk[j, 4], pr_i, pk[j, 5],
                                                          cs_i, pk[j, 6], pk[j, 7], alpha, prm)
                ax += cm * rx
                az += cm * rz
                dr += dc
                if dcoef > 0.0:
                    dd += delta_diffusion(fw, rz, rho_i, pk[j, 4], pk[j, 7], prm)
                if prm.rusanov_eps > 0.0:
                    rd += rusanov_diffusion(fw, r2, rz, p_i, pk[j, 5] * pk[j, 4] * pk[j, 4],
                                            pk[j, 7], prm)
                if wall_pass:
                    vw += pk[j, 7] / pk[j, 4] * wendland_c2(math.sqrt(r2), prm.h, prm.alpha_d)
                    pw += cm * (rx * pk[j, 2] + rz * pk[j, 3])
                mumax = max(mumax, mu)
    if dcoef > 0.0:
        dr += 2.0 * dcoef / rho_i * dd
    if prm.rusanov_eps > 0.0:
        dr += prm.rusanov_eps / (rho_i * cs_i) * rd
    return ax, az, dr, mumax, vw, pw


@njit(cache=True, error_model="numpy", inline="always")
def _sum_rows_3d(xi, yi, zi, vxi, vyi, vzi, rho_i, pr_i, cs_i, pk, start, cx, cy, cz, dims,
                 rc, dcoef, alpha, prm, wall_pass):
    """Σ over the neighbours of a point among one packed particle set (3D).

    Returns (ax, ay, az, dρ, μmax, Σ V_j W_ij, Σ a_ij · v_j) as :func:`_sum_rows_2d`.
    """
    support2 = 4.0 * prm.h * prm.h
    nx = dims[0]
    ny = dims[1]
    ax = 0.0
    ay = 0.0
    az = 0.0
    dr = 0.0
    dd = 0.0
    rd = 0.0
    p_i = pr_i * rho_i * rho_i
    mumax = 0.0
    vw = 0.0
    pw = 0.0
    for iz in range(max(cz - rc, 0), min(cz + rc + 1, dims[2])):
        for iy in range(max(cy - rc, 0), min(cy + rc + 1, ny)):
            row = iy + ny * iz
            a = start[row * nx + max(cx - rc, 0)]
            b = start[row * nx + min(cx + rc, nx - 1) + 1]
            for j in range(a, b):
                rx = xi - pk[j, 0]
                ry = yi - pk[j, 1]
                rz = zi - pk[j, 2]
                r2 = rx * rx + ry * ry + rz * rz
                if r2 < support2:
                    vr = (vxi - pk[j, 3]) * rx + (vyi - pk[j, 4]) * ry + (vzi - pk[j, 5]) * rz
                    cm, dc, mu, fw = pair_momentum_continuity(r2, vr, rho_i, pk[j, 6], pr_i,
                                                              pk[j, 7], cs_i, pk[j, 8], pk[j, 9],
                                                              alpha, prm)
                    ax += cm * rx
                    ay += cm * ry
                    az += cm * rz
                    dr += dc
                    if dcoef > 0.0:
                        dd += delta_diffusion(fw, rz, rho_i, pk[j, 6], pk[j, 9], prm)
                    if prm.rusanov_eps > 0.0:
                        rd += rusanov_diffusion(fw, r2, rz, p_i, pk[j, 7] * pk[j, 6] * pk[j, 6],
                                                pk[j, 9], prm)
                    if wall_pass:
                        vw += pk[j, 9] / pk[j, 6] * wendland_c2(math.sqrt(r2), prm.h,
                                                                prm.alpha_d)
                        pw += cm * (rx * pk[j, 3] + ry * pk[j, 4] + rz * pk[j, 5])
                    mumax = max(mumax, mu)
    if dcoef > 0.0:
        dr += 2.0 * dcoef / rho_i * dd
    if prm.rusanov_eps > 0.0:
        dr += prm.rusanov_eps / (rho_i * cs_i) * rd
    return ax, ay, az, dr, mumax, vw, pw


@njit(cache=True, parallel=True, error_model="numpy")
def fluid_rates_2d(fpk, bpk, grid, prm, acc, drho, mu_out, wall_sum, wall_power):
    """Fill acc (m/s²), drho (kg/m³/s), mu_out (m/s) from fluid and wall neighbours (2D),
    wall_sum = Σ_b V_b W_ib over the wall neighbours (penetration check) and
    wall_power = Σ_b a_ib · v_b (W/kg), the power of the moving walls' forces on the
    particle per unit mass (energy check).

    fpk, bpk : packed fluid and wall rows in cell order.  Outputs are indexed by
    particle (grid.f_order) and passed separately: numba's prange does not
    write through NamedTuple attributes.
    """
    lo = grid.lo
    dims = grid.dims
    rc = grid.reach
    for k in prange(fpk.shape[0]):
        i = grid.f_order[k]
        xi = fpk[k, 0]
        zi = fpk[k, 1]
        vxi = fpk[k, 2]
        vzi = fpk[k, 3]
        rho_i = fpk[k, 4]
        pr_i = fpk[k, 5]
        cs_i = fpk[k, 6]
        cx = cell_coordinate(xi, lo[0], grid.inv_cell, dims[0])
        cz = cell_coordinate(zi, lo[1], grid.inv_cell, dims[1])
        ax, az, dr, mu, _, _ = _sum_rows_2d(xi, zi, vxi, vzi, rho_i, pr_i, cs_i, fpk,
                                         grid.f_start, cx, cz, dims, rc, prm.delta_coef,
                                         prm.alpha, prm, False)
        prw = wall_side_pr(pr_i * rho_i * rho_i, rho_i, prm)
        bx, bz, bdr, bmu, vw, pw = _sum_rows_2d(xi, zi, vxi, vzi, rho_i, prw, cs_i, bpk,
                                                grid.b_start, cx, cz, dims, rc, 0.0,
                                                prm.alpha_wall, prm, True)
        acc[i, 0] = ax + bx
        acc[i, 1] = az + bz - prm.g
        drho[i] = dr + bdr
        mu_out[i] = max(mu, bmu)
        wall_sum[i] = vw
        wall_power[i] = pw


@njit(cache=True, parallel=True, error_model="numpy")
def fluid_rates_3d(fpk, bpk, grid, prm, acc, drho, mu_out, wall_sum, wall_power):
    """As :func:`fluid_rates_2d` in 3D."""
    lo = grid.lo
    dims = grid.dims
    rc = grid.reach
    for k in prange(fpk.shape[0]):
        i = grid.f_order[k]
        xi = fpk[k, 0]
        yi = fpk[k, 1]
        zi = fpk[k, 2]
        vxi = fpk[k, 3]
        vyi = fpk[k, 4]
        vzi = fpk[k, 5]
        rho_i = fpk[k, 6]
        pr_i = fpk[k, 7]
        cs_i = fpk[k, 8]
        cx = cell_coordinate(xi, lo[0], grid.inv_cell, dims[0])
        cy = cell_coordinate(yi, lo[1], grid.inv_cell, dims[1])
        cz = cell_coordinate(zi, lo[2], grid.inv_cell, dims[2])
        ax, ay, az, dr, mu, _, _ = _sum_rows_3d(xi, yi, zi, vxi, vyi, vzi, rho_i, pr_i, cs_i, fpk,
                                             grid.f_start, cx, cy, cz, dims, rc,
                                             prm.delta_coef, prm.alpha, prm, False)
        prw = wall_side_pr(pr_i * rho_i * rho_i, rho_i, prm)
        bx, by, bz, bdr, bmu, vw, pw = _sum_rows_3d(xi, yi, zi, vxi, vyi, vzi, rho_i, prw,
                                                    cs_i, bpk, grid.b_start, cx, cy, cz, dims,
                                                    rc, 0.0, prm.alpha_wall, prm, True)
        acc[i, 0] = ax + bx
        acc[i, 1] = ay + by
        acc[i, 2] = az + bz - prm.g
        drho[i] = dr + bdr
        mu_out[i] = max(mu, bmu)
        wall_sum[i] = vw
        wall_power[i] = pw


@njit(cache=True, error_model="numpy", inline="always")
def _wall_sums(x, fpk, grid, prm):
    """Σ_f W_wf, Σ_f p_f W_wf and Σ_f ρ_f r_wf W_wf (3 components, unused ones 0) at point x."""
    dim = x.shape[0]
    lo = grid.lo
    dims = grid.dims
    rc = grid.reach
    nx = dims[0]
    support2 = 4.0 * prm.h * prm.h
    x2 = x[2] if dim == 3 else 0.0
    cx, y_lo, y_hi, z_lo, z_hi = cell_window(x[0], x[1], x2, dim, lo, grid.inv_cell, dims, rc)
    irho = 2 * dim
    sw = 0.0
    spw = 0.0
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    for iz in range(z_lo, z_hi):
        for iy in range(y_lo, y_hi):
            row = iz if dim == 2 else iy + dims[1] * iz
            a = grid.f_start[row * nx + max(cx - rc, 0)]
            e = grid.f_start[row * nx + min(cx + rc, nx - 1) + 1]
            for j in range(a, e):
                r0 = x[0] - fpk[j, 0]
                r1 = x[1] - fpk[j, 1]
                r2 = 0.0
                if dim == 3:
                    r2 = x[2] - fpk[j, 2]
                rr = r0 * r0 + r1 * r1 + r2 * r2
                if rr < support2:
                    wk = wendland_c2(math.sqrt(rr), prm.h, prm.alpha_d)
                    rho = fpk[j, irho]
                    sw += wk
                    spw += fpk[j, irho + 1] * rho * rho * wk
                    rw = rho * wk
                    s0 += rw * r0
                    s1 += rw * r1
                    s2 += rw * r2
    return sw, spw, s0, s1, s2


@njit(cache=True, parallel=True, error_model="numpy")
def wall_state(bpos, bvel, bacc, bvol, b_order, fpk, grid, prm, out_p, out_rho, out_wet, bpk):
    """Adami et al. (2012) eq. 27 wall pressure p_w (Pa) and ρ_w (kg/m³), then packed wall rows.

    A wall particle with no fluid in its support gets p_w = p0, ρ_w = ρ0; p_w is
    floored at prm.p_wall_min (walls carry no tension).  Loops over walls in
    cell order: out_p, out_rho and out_wet (1 where fluid is within 2h, else 0)
    are indexed by particle, bpk by sorted index.
    """
    dim = bpos.shape[1]
    for kb in prange(b_order.shape[0]):
        w = b_order[kb]
        sw, spw, s0, s1, s2 = _wall_sums(bpos[w], fpk, grid, prm)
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
        _, c = tait_pressure(rho, prm)
        out_p[w] = p
        out_rho[w] = rho
        out_wet[w] = 1.0 if sw > 0.0 else 0.0
        for d in range(dim):
            bpk[kb, d] = bpos[w, d]
            bpk[kb, dim + d] = bvel[w, d]
        bpk[kb, 2 * dim] = rho
        bpk[kb, 2 * dim + 1] = p / (rho * rho)
        bpk[kb, 2 * dim + 2] = c
        bpk[kb, 2 * dim + 3] = rho * bvol[w]


@njit(cache=True, parallel=True, error_model="numpy")
def boundary_forces(bpk, fpk, b_order, grid, prm, out_force):
    """Hydrodynamic force (N, N/m in 2D) on every boundary particle from its fluid neighbours.

    f_w = Σ_f −m_f cm_fw r_fw with the same pair term cm as the fluid's
    momentum equation (fluid argument first), so the loads on walls and bodies
    are exactly the reaction of what the fluid feels.  out_force is indexed by
    particle.
    """
    dim = bpk.shape[1] // 2 - 2
    lo = grid.lo
    dims = grid.dims
    rc = grid.reach
    nx = dims[0]
    support2 = 4.0 * prm.h * prm.h
    irho = 2 * dim
    for kb in prange(bpk.shape[0]):
        w = b_order[kb]
        x0 = bpk[kb, 0]
        x1 = bpk[kb, 1]
        x2 = bpk[kb, 2] if dim == 3 else 0.0
        cx, y_lo, y_hi, z_lo, z_hi = cell_window(x0, x1, x2, dim, lo, grid.inv_cell, dims, rc)
        rho_w = bpk[kb, irho]
        pr_w = bpk[kb, irho + 1]
        cs_w = bpk[kb, irho + 2]
        m_w = bpk[kb, irho + 3]
        f0 = 0.0
        f1 = 0.0
        f2 = 0.0
        for iz in range(z_lo, z_hi):
            for iy in range(y_lo, y_hi):
                row = iz if dim == 2 else iy + dims[1] * iz
                a = grid.f_start[row * nx + max(cx - rc, 0)]
                e = grid.f_start[row * nx + min(cx + rc, nx - 1) + 1]
                for j in range(a, e):
                    r0 = fpk[j, 0] - x0
                    r1 = fpk[j, 1] - x1
                    r2 = fpk[j, 2] - x2 if dim == 3 else 0.0
                    rr = r0 * r0 + r1 * r1 + r2 * r2
                    if rr < support2:
                        vr = (fpk[j, dim] - bpk[kb, dim]) * r0 + (fpk[j, dim + 1] - bpk[kb, dim + 1]) * r1
                        if dim == 3:
                            vr += (fpk[j, dim + 2] - bpk[kb, dim + 2]) * r2
                        rho_f = fpk[j, irho]
                        prw = wall_side_pr(fpk[j, irho + 1] * rho_f * rho_f, rho_f, prm)
                        cm, _, _, _ = pair_momentum_continuity(rr, vr, rho_f, rho_w, prw, pr_w,
                                                               fpk[j, irho + 2], cs_w, m_w,
                                                               prm.alpha_wall, prm)
                        s = -fpk[j, irho + 3] * cm
                        f0 += s * r0
                        f1 += s * r1
                        f2 += s * r2
        out_force[w, 0] = f0
        out_force[w, 1] = f1
        if dim == 3:
            out_force[w, 2] = f2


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
    lo = grid.lo
    dims = grid.dims
    rc = grid.reach
    nx = dims[0]
    support2 = 4.0 * prm.h * prm.h
    for k in prange(pos.shape[0]):
        i = grid.f_order[k]
        x2 = pos[i, 2] if dim == 3 else 0.0
        cx, y_lo, y_hi, z_lo, z_hi = cell_window(pos[i, 0], pos[i, 1], x2, dim, lo,
                                                 grid.inv_cell, dims, rc)
        s = 0.0
        sv = 0.0
        for iz in range(z_lo, z_hi):
            for iy in range(y_lo, y_hi):
                row = iz if dim == 2 else iy + dims[1] * iz
                c0 = row * nx + max(cx - rc, 0)
                c1 = row * nx + min(cx + rc, nx - 1) + 1
                for kk in range(grid.f_start[c0], grid.f_start[c1]):
                    j = grid.f_order[kk]
                    r2 = 0.0
                    for d in range(dim):
                        dd = pos[i, d] - pos[j, d]
                        r2 += dd * dd
                    if r2 < support2:
                        w = wendland_c2(math.sqrt(r2), prm.h, prm.alpha_d) * mass[j]
                        s += w
                        sv += w / rho[j]
                for kk in range(grid.b_start[c0], grid.b_start[c1]):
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
