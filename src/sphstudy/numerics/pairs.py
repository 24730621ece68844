"""Pair terms of weakly compressible SPH (Monaghan 1994, 2005; paper eq. 1) and the
packed neighbour rows they read.

  dρ_i/dt = Σ_j m_j v_ij · ∇_i W_ij                              (continuity)
  dv_i/dt = −Σ_j m_j (p_i/ρ_i² + p_j/ρ_j² + Π_ij) ∇_i W_ij + g  (momentum)
  Π_ij = (−α c̄ μ_ij + β μ_ij²)/ρ̄ if v_ij·r_ij < 0 else 0,
  μ_ij = h v_ij·r_ij / (r_ij² + η²), η² = 0.01 h²              (Monaghan & Gingold 1983)

Memory layout: every evaluation first packs what a neighbour contributes into
one row per particle, in cell order (``packed[k]`` for sorted index k): columns
[0, dim) position, [dim, 2 dim) velocity, then ρ, p/ρ², c, m at 2 dim + PACK_*
(:mod:`sphstudy.state`).  The pair loops then stream through contiguous rows
without indirection; each particle writes only its own outputs.
"""

import math

from numba import njit, prange

from ..state import PACK_C, PACK_M, PACK_PR, PACK_RHO
from .corrections import pair_dissipation
from .eos import tait_pressure
from .smoothing import wendland_c2_gradient_factor


@njit(cache=True, parallel=True, error_model="numpy")
def pack_fluid(pos, vel, rho, mass, h, order, prm, out_p, out_cs, packed, h_rows):
    """EOS for every fluid particle, then its packed row and smoothing length in cell order.

    out_p (Pa) and out_cs (m/s) are indexed by particle; packed and h_rows (m) by sorted
    index.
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
        packed[k, 2 * dim + PACK_RHO] = rho[i]
        packed[k, 2 * dim + PACK_PR] = p / (rho[i] * rho[i])
        packed[k, 2 * dim + PACK_C] = c
        packed[k, 2 * dim + PACK_M] = mass[i]
        h_rows[k] = h[i]


@njit(cache=True, error_model="numpy", inline="always")
def monaghan_numerator(mu, cs_i, cs_j, alpha, prm):
    """Numerator −α c̄ μ_ij + β μ_ij² (m²/s²) of Monaghan & Gingold's (1983) Π_ij;
    μ_ij (m/s, negative)."""
    return -alpha * 0.5 * (cs_i + cs_j) * mu + prm.beta * mu * mu


@njit(cache=True, error_model="numpy", inline="always")
def monaghan_viscosity(mu, rho_i, rho_j, cs_i, cs_j, alpha, prm):
    """Monaghan & Gingold (1983) artificial viscosity of an approaching pair,
    Π_ij = (−α c̄ μ_ij + β μ_ij²) / ρ̄ (m⁵/(kg s²)); μ_ij (m/s, negative)."""
    return monaghan_numerator(mu, cs_i, cs_j, alpha, prm) / (0.5 * (rho_i + rho_j))


@njit(cache=True, error_model="numpy", inline="always")
def pair_momentum_continuity(r2, vr, rho_i, rho_j, pr_i, pr_j, cs_i, cs_j, m_j, alpha, prm,
                             wall_pair, un, h, alpha_d, eta2):
    """Scalar pair terms for one neighbour, independent of the dimension.

    ``alpha`` is the artificial-viscosity α of the pair: prm.alpha between fluid
    particles, prm.alpha_wall between fluid and wall particles (``wall_pair``).  The
    active correction may change an approaching pair's Π_ij
    (:func:`~.corrections.pair_dissipation`); un = (v_i − v_w) · n_w (m/s) is a wall
    pair's velocity along the wall's normal, for walls through the Riemann interface (0
    otherwise).  h (m), alpha_d and eta2 (m²): the pair's kernel
    (:func:`~.smoothing.pair_smoothing`).

    Returns (cm, dc, mu, F): dv_i/dt += cm r_ij (cm = −m_j (p_i/ρ_i² + p_j/ρ_j² + Π_ij) F),
    dρ_i/dt += dc (= m_j F v_ij·r_ij), |μ_ij| (m/s) for the viscous time step, and the
    Wendland C2 gradient factor F itself.
    """
    r = math.sqrt(r2)
    f = wendland_c2_gradient_factor(r, h, alpha_d)
    # Π_ij acts on approaching pairs only: evaluated for every pair with v_ij·r_ij clipped
    # at 0 (a receding pair gets exactly 0), without a branch on its sign, which a
    # disordered flow makes unpredictable
    vneg = min(vr, 0.0)
    mu = h * vneg / (r2 + eta2)
    # Monaghan's Π_ij = numerator / ρ̄, divided there: riemann adds its jump over the same
    # denominator (one division per pair for both)
    visc = pair_dissipation(prm, wall_pair, monaghan_numerator(mu, cs_i, cs_j, alpha, prm),
                            0.5 * (rho_i + rho_j), r, r2, vneg, rho_i, rho_j, cs_i, cs_j, un)
    dc = m_j * f * vr
    cm = -m_j * (pr_i + pr_j + visc) * f
    return cm, dc, -mu, f
