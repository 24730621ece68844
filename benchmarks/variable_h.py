"""What would a smoothing length per particle cost in the pair loop?

The jet root of a wedge needs a finer resolution than the rest of the tank
(docs/accuracy.md, *The jet forms late*): the water has no outlet until the body is about
9 Δx in, whatever the dissipation, and the onset follows Δx and h together.  A finer zone
near the body (static nesting, or particles split as they approach it) needs a
smoothing length per particle, with the pair's h_ij = (h_i + h_j) / 2 (symmetric, so
momentum stays conserved).  Before anything is built this benchmark bounds what that
costs per pair, on the engine's own packed rows and cell lists:

- ``uniform``: the core of :func:`sphstudy.numerics.rates.fluid_rates_2d` / ``_3d`` as
  the engine has it (one h: the candidate test, 1/h and the kernel's constants are
  loop-invariant), the Wendland C2 gradient, pressure and Monaghan terms, continuity;
- ``continuous``: h_j in one more row column, h_ij per pair, so the support (h_i + h_j)²,
  1/h_ij (one division per pair) and −5 α_D(h_ij)/h_ij² per pair;
- ``levels``: h takes the values h_0 / 2^l of refinement levels l (Barcarolo et al. 2014;
  Chiron et al. 2018); the row carries l, and the pair's constants (support², 1/h_ij,
  −5 α_D/h_ij², h_ij, η_ij²) come from a table indexed by (l_i, l_j): no division.

All particles are given the same h (level 0), so the three kernels must agree to
round-off, which the benchmark checks; the cost of the extra column and arithmetic does
not depend on the h values.  Kernels are timed alternately in one process (9 rounds of 5
calls), the median of the per-round ratios reported with its quartiles; the engine's
whole step is timed beside them for the kernel's share of a step.

Usage: python benchmarks/variable_h.py → benchmarks/results/variable_h.json
"""

from __future__ import annotations

import json
import math
import os
import platform
import time
from pathlib import Path

os.environ.setdefault("OMP_WAIT_POLICY", "ACTIVE")

import numba  # noqa: E402
import numpy as np  # noqa: E402
from numba import njit, prange  # noqa: E402

from sphstudy.numerics.neighbors import cell_window, row_span, window_row  # noqa: E402
from throughput import FLOW_TIME, build, hydrostatic  # noqa: E402

RESULTS = Path(__file__).parent / "results" / "variable_h.json"

UNIFORM, CONTINUOUS, LEVELS = 0, 1, 2
NAMES = {UNIFORM: "uniform", CONTINUOUS: "continuous", LEVELS: "levels"}


def make_core(variant: int, dim: int):
    """The pair core compiled for one ``variant`` and dimension: free variables of the
    closure, so numba takes them as constants and the dead branches are compiled out, as
    in the engine's one-h loops, written per dimension."""

    @njit(parallel=True)
    def core_rates(pk, start, dims, rc, lo, inv_cell, c, table, acc, drho):
        """Σ_j of the momentum and continuity pair terms over the rows ``pk`` (cell order).

        Columns of ``pk``: position, velocity, ρ, p/ρ², c, m (the engine's packing), then
        h (m) for ``continuous`` or the level l (as a float) for ``levels``.
        c : [4h², 1/h, −5 α_D/h², η², α, β, h, α_D h^dim] for the uniform kernel (SI);
        table[l_i, l_j] : [4 h_ij², 1/h_ij, −5 α_D(h_ij)/h_ij², h_ij, η_ij²].
        """
        s2, ih, g5, eta2, alpha, beta, h, ad_hd = c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]
        col_h = 2 * dim + 4
        for k in prange(pk.shape[0]):
            x = pk[k, 0]
            y = pk[k, 1]
            z = pk[k, 2] if dim == 3 else 0.0
            vx = pk[k, dim]
            vy = pk[k, dim + 1]
            vz = pk[k, dim + 2] if dim == 3 else 0.0
            rho_i = pk[k, 2 * dim]
            pr_i = pk[k, 2 * dim + 1]
            cs_i = pk[k, 2 * dim + 2]
            # the extra column: h_i (continuous) or the level l_i (levels)
            h_i = pk[k, col_h] if variant == CONTINUOUS else h
            l_i = int(pk[k, col_h]) if variant == LEVELS else 0
            cx, y_lo, y_hi, z_lo, z_hi = cell_window(x, y, z, dim, lo, inv_cell, dims, rc)
            ax = 0.0
            ay = 0.0
            az = 0.0
            dr = 0.0
            for iz in range(z_lo, z_hi):
                for iy in range(y_lo, y_hi):
                    a, b = row_span(start, dims, rc, cx, window_row(iy, iz, dim, dims))
                    for j in range(a, b):
                        rx = x - pk[j, 0]
                        ry = y - pk[j, 1]
                        rz = z - pk[j, 2] if dim == 3 else 0.0
                        r2 = rx * rx + ry * ry + rz * rz
                        # the pair's support, 1/h, gradient constant, h and η²
                        ps2, pih, pg5, ph, peta2 = s2, ih, g5, h, eta2
                        if variant == CONTINUOUS:
                            hs = h_i + pk[j, col_h]
                            ps2 = hs * hs
                            ph = 0.5 * hs
                            pih = 1.0 / ph
                            ih2 = pih * pih
                            pg5 = -5.0 * ad_hd * ih2 * (ih2 if dim == 2 else ih2 * pih)
                            peta2 = 0.01 * ph * ph
                        elif variant == LEVELS:
                            lj = int(pk[j, col_h])
                            ps2 = table[l_i, lj, 0]
                        if r2 < ps2:
                            if variant == LEVELS:
                                pih = table[l_i, lj, 1]
                                pg5 = table[l_i, lj, 2]
                                ph = table[l_i, lj, 3]
                                peta2 = table[l_i, lj, 4]
                            vr = (vx - pk[j, dim]) * rx + (vy - pk[j, dim + 1]) * ry
                            if dim == 3:
                                vr += (vz - pk[j, dim + 2]) * rz
                            q = math.sqrt(r2) * pih
                            f = 0.0
                            if q < 2.0:
                                w = 1.0 - 0.5 * q
                                f = pg5 * w * w * w
                            # the engine's branch-free Π_ij: v_ij·r_ij clipped at 0
                            vneg = min(vr, 0.0)
                            mu = ph * vneg / (r2 + peta2)
                            visc = ((-alpha) * 0.5 * (cs_i + pk[j, 2 * dim + 2]) * mu
                                    + beta * mu * mu) / (0.5 * (rho_i + pk[j, 2 * dim]))
                            m = pk[j, 2 * dim + 3]
                            cm = -m * (pr_i + pk[j, 2 * dim + 1] + visc) * f
                            ax += cm * rx
                            ay += cm * ry
                            az += cm * rz
                            dr += m * f * vr
            acc[k, 0] = ax
            acc[k, 1] = ay
            if dim == 3:
                acc[k, 2] = az
            drho[k] = dr

    return core_rates


def level_table(h0: float, alpha_d_hd: float, dim: int, levels: int = 3) -> np.ndarray:
    """The pair constants for h_l = h0 / 2^l: [4 h_ij², 1/h_ij, −5 α_D/h_ij², h_ij, η²]."""
    t = np.zeros((levels, levels, 5))
    for li in range(levels):
        for lj in range(levels):
            hij = 0.5 * (h0 / 2 ** li + h0 / 2 ** lj)
            t[li, lj] = [4 * hij ** 2, 1 / hij, -5 * alpha_d_hd / hij ** (dim + 2), hij,
                         0.01 * hij ** 2]
    return t


def run_case(sim, rounds: int) -> dict:
    """Time the three kernels on ``sim``'s packed rows and the engine's step, interleaved."""
    sim.advance_to(1e9, max_steps=5)    # packed rows that match the cell lists
    g, prm = sim.grid, sim.prm
    dim = sim.fluid.pos.shape[1]
    # a copy: the engine's steps below repack its own rows in place
    base = sim.fluid.packed[:, :2 * dim + 4].copy()
    n = base.shape[0]
    ad_hd = prm.alpha_d * prm.h ** dim        # 7/(4π) in 2D, 21/(16π) in 3D
    c = np.array([4 * prm.h ** 2, 1 / prm.h, -5 * prm.alpha_d / prm.h ** 2, prm.eta2,
                  prm.alpha, prm.beta, prm.h, ad_hd])
    table = level_table(prm.h, ad_hd, dim)
    rows = {UNIFORM: base,
            CONTINUOUS: np.hstack([base, np.full((n, 1), prm.h)]),
            LEVELS: np.hstack([base, np.zeros((n, 1))])}
    out = {v: (np.zeros((n, dim)), np.zeros(n)) for v in rows}
    lo = g.lo.astype(np.float64)
    start = g.f_start.copy()
    dims = np.asarray(g.dims)

    cores = {v: make_core(v, dim) for v in rows}

    def call(v):
        cores[v](rows[v], start, dims, g.reach, lo, g.inv_cell, c, table, *out[v])

    for v in rows:                      # compile, and the result each kernel gives
        call(v)
    times = {key: [] for key in (*NAMES.values(), "engine_step")}
    for _ in range(rounds):
        for v in rows:
            t0 = time.perf_counter()
            for _ in range(5):
                call(v)
            times[NAMES[v]].append((time.perf_counter() - t0) / 5)
        t0 = time.perf_counter()
        sim.advance_to(1e9, max_steps=5)
        times["engine_step"].append((time.perf_counter() - t0) / 5)
    scale = np.abs(out[UNIFORM][0]).max()
    deviation = {NAMES[v]: float(np.abs(out[v][0] - out[UNIFORM][0]).max() / scale)
                 for v in (CONTINUOUS, LEVELS)}
    t = {key: np.array(v) for key, v in times.items()}
    ratios = {}
    for name in ("continuous", "levels"):
        r = t[name] / t["uniform"]
        ratios[name] = {"median": float(np.median(r)),
                        "quartiles": [float(np.quantile(r, 0.25)), float(np.quantile(r, 0.75))]}
    return {"n_fluid": int(n), "dimension": dim, "rounds": rounds,
            "median_s": {key: float(np.median(v)) for key, v in t.items()},
            "cost_over_uniform": ratios,
            "uniform_share_of_step": float(np.median(t["uniform"] / t["engine_step"])),
            "max_acc_deviation_of_max": deviation}


def main() -> None:
    numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
    dam = build(0.007)
    # after FLOW_TIME of flow the pairs approach and recede at random (throughput.py)
    dam.advance_to(FLOW_TIME)
    out = {"machine": {"cpu": platform.processor() or platform.machine(),
                       "threads": numba.get_num_threads(), "numba": numba.__version__},
           "dam_break_2d": run_case(dam, rounds=9),
           "hydrostatic_3d": run_case(hydrostatic(3, 1.0 / 34), rounds=9)}
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
