"""Gauges: kernel (Shepard-normalised) averages of the fluid pressure at points.

p_g = Σ_j p_j V_j W(|x_g − x_j|, h_g) / Σ_j V_j W(|x_g − x_j|, h_g),  h_g = Π h,
V_j = m_j / ρ_j, h the smoothing length of the resolution at the gauge (Shepard 1968;
the pressure gauge particles of Siemann & Groenenboom, §4.1).  A gauge is passive: it
reads the fluid and writes only its own outputs.
"""

import math

import numpy as np
from numba import njit, prange

from .eos import tait_pressure
from .neighbors import cell_window, row_span, window_row
from .smoothing import wendland_c2, wendland_c2_alpha


@njit(cache=True, error_model="numpy")
def _gauge_sums(x, hg, pos, rho, mass, bpos, bp, bvol, bwet, walls, grid, prm):
    """(Σ V W, Σ p V W) over fluid particles within 2 h_g of point x (cell list).

    With ``walls`` the wetted wall and body particles join the sums with their
    extrapolated pressure (Adami et al. 2012), which completes the support of a
    gauge on a surface.
    """
    dim = pos.shape[1]
    alpha_g = wendland_c2_alpha(hg, dim)
    rc = int(math.ceil(2.0 * hg * grid.inv_cell))
    x2 = x[2] if dim == 3 else 0.0
    cx, y_lo, y_hi, z_lo, z_hi = cell_window(x[0], x[1], x2, dim, grid.lo, grid.inv_cell,
                                             grid.dims, rc)
    support2 = 4.0 * hg * hg
    s = 0.0
    sp = 0.0
    for iz in range(z_lo, z_hi):
        for iy in range(y_lo, y_hi):
            row = window_row(iy, iz, dim, grid.dims)
            a, e = row_span(grid.f_start, grid.dims, rc, cx, row)
            for k in range(a, e):
                j = grid.f_order[k]
                r2 = 0.0
                for d in range(dim):
                    dd = x[d] - pos[j, d]
                    r2 += dd * dd
                if r2 < support2:
                    w = wendland_c2(math.sqrt(r2), hg, alpha_g) * mass[j] / rho[j]
                    p, _ = tait_pressure(rho[j], prm)
                    s += w
                    sp += w * (p - prm.p0)
            if not walls:
                continue
            a, e = row_span(grid.b_start, grid.dims, rc, cx, row)
            for k in range(a, e):
                j = grid.b_order[k]
                if bwet[j] == 0.0:
                    continue
                r2 = 0.0
                for d in range(dim):
                    dd = x[d] - bpos[j, d]
                    r2 += dd * dd
                if r2 < support2:
                    w = wendland_c2(math.sqrt(r2), hg, alpha_g) * bvol[j]
                    s += w
                    sp += w * (bp[j] - prm.p0)
    return s, sp


@njit(cache=True, parallel=True, error_model="numpy")
def gauge_pressure(points, gauge_h, ratios, pos, rho, mass, bpos, bp, bvol, bwet, walls, grid,
                   prm, dry_sum, out_p, out_sum):
    """Gauge pressures (Pa, relative to p0) for every ratio Π and gauge point.

    points : (G, dim) m; gauge_h : (G,) m, the smoothing length h of the resolution at each
    gauge (prm.h unless the scene has more than one spacing); ratios : (R,) Π = h_g / h.
    out_p, out_sum : (R, G);
    out_p is NaN where the kernel sum Σ V W is below ``dry_sum`` (dry gauge).
    walls : 0 — fluid particles only (the paper's gauge); 1 — wetted wall and
    body particles too.  The cell lists must match the positions (true right
    after a step).
    """
    ng = points.shape[0]
    for m in prange(ratios.shape[0] * ng):
        r = m // ng
        g = m % ng
        s, sp = _gauge_sums(points[g], ratios[r] * gauge_h[g], pos, rho, mass, bpos, bp, bvol, bwet,
                            walls, grid, prm)
        out_sum[r, g] = s
        out_p[r, g] = sp / s if s >= dry_sum and s > 0.0 else np.nan
