"""Brute-force twins of the engine's searches, for the tests only.

They share nothing with the engine but the kernel function, so a test that compares
the two checks the engine's cell lists and traversal.
"""

import math

import numpy as np
from numba import njit, prange

from sphstudy.numerics.neighbors import cell_window, row_span, window_row
from sphstudy.numerics.smoothing import wendland_c2


@njit(cache=True)
def _within(pos, i, j, r2max):
    r2 = 0.0
    for d in range(pos.shape[1]):
        dx = pos[i, d] - pos[j, d]
        r2 += dx * dx
    return r2 < r2max


@njit(cache=True)
def neighbour_pairs_brute_force(pos, radius):
    """All ordered pairs (i, j), i != j, |r_ij| < radius, by the O(N²) search."""
    n = pos.shape[0]
    r2max = radius * radius
    m = 0
    for i in range(n):
        for j in range(n):
            if j != i and _within(pos, i, j, r2max):
                m += 1
    out = np.empty((m, 2), np.int64)
    m = 0
    for i in range(n):
        for j in range(n):
            if j != i and _within(pos, i, j, r2max):
                out[m, 0] = i
                out[m, 1] = j
                m += 1
    return out


@njit(cache=True)
def neighbour_pairs_engine(pos, radius, lo, inv_cell, dims, rc, start, order):
    """All ordered pairs (i, j), i != j, |r_ij| < radius, found with the engine's own
    traversal (``cell_window`` → ``window_row`` → ``row_span``, as every kernel does)."""
    n = pos.shape[0]
    dim = pos.shape[1]
    r2max = radius * radius
    out = np.empty((n * n, 2), np.int64)
    m = 0
    for i in range(n):
        x2 = pos[i, 2] if dim == 3 else 0.0
        cx, y_lo, y_hi, z_lo, z_hi = cell_window(pos[i, 0], pos[i, 1], x2, dim, lo, inv_cell,
                                                 dims, rc)
        for iz in range(z_lo, z_hi):
            for iy in range(y_lo, y_hi):
                a, b = row_span(start, dims, rc, cx, window_row(iy, iz, dim, dims))
                for k in range(a, b):
                    j = order[k]
                    if j != i and _within(pos, i, j, r2max):
                        out[m, 0] = i
                        out[m, 1] = j
                        m += 1
    return out[:m].copy()


@njit(cache=True, parallel=True, error_model="numpy")
def kernel_average_brute_force(points, pos, values, vol, hg, alpha_g, out_value, out_sum):
    """Shepard average of ``values`` at ``points`` by an O(M·N) search.

    out_value : (m,) averaged value (NaN where Σ V W = 0); out_sum : (m,) Σ V W (1).
    """
    dim = pos.shape[1]
    for g in prange(points.shape[0]):
        s = 0.0
        sv = 0.0
        for j in range(pos.shape[0]):
            r2 = 0.0
            for d in range(dim):
                dx = points[g, d] - pos[j, d]
                r2 += dx * dx
            w = wendland_c2(math.sqrt(r2), hg, alpha_g) * vol[j]
            s += w
            sv += w * values[j]
        out_sum[g] = s
        out_value[g] = sv / s if s > 0.0 else math.nan
