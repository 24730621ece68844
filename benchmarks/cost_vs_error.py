"""Run time against error: the 10° wedge at 3 m/s over a resolution ladder × corrections.

Each rung runs the wedge2d scene (half model, default tank) to 20 ms (P3 is wetted at
16.6 ms) and measures, with :mod:`sphstudy.accuracy`:
- per gauge P1–P3 the relative error of the Π = 2 peak, raw and CFC 1000, against the
  Zhao–Faltinsen peak (350 kPa), and of its time against Wagner's contact time;
- the relative L2 error of the vertical force over the wetting phase against Wagner and
  its distance to the [modified Logvinovich, Wagner] band;
and the cost: solver wall time, fluid particle-steps, throughput, peak traced memory.
It fits the observed convergence order of the force error in h per correction.

Usage: python benchmarks/cost_vs_error.py [--spacings 0.01,0.008,0.006,0.004]
       [--corrections none,shepard,rusanov,delta] [--threads 2]
→ benchmarks/results/cost_vs_error.csv and cost_vs_error.png
"""

from __future__ import annotations

import argparse
import tracemalloc
from pathlib import Path

import numpy as np
import pandas as pd

import sphstudy
from sphstudy import accuracy
from sphstudy.report import plt

RESULTS = Path(__file__).parent / "results"


def rung(spacing: float, correction: str, threads: int) -> dict:
    """One run of the ladder: errors and costs as one table row."""
    tracemalloc.start()
    ds = sphstudy.run("wedge2d", spacing=spacing, correction=correction, end_time=0.02,
                      ratios="1,2,4", threads=threads, progress=False)
    peak_mem = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    row = {"spacing_m": spacing, "h_m": float(ds.attrs["h"]), "correction": correction,
           "n_fluid": int(ds.attrs["n_fluid"]), "steps": int(ds.attrs["steps"]),
           "wall_s": float(ds.attrs["wall_time_s"]), "threads": threads,
           "peak_traced_MB": peak_mem / 2**20}
    row["particle_steps_per_s"] = row["n_fluid"] * row["steps"] / row["wall_s"]
    force = accuracy.wedge_force_errors(ds)
    row["force_l2_wagner"], row["force_band"] = force["wagner"], force["band"]
    for gauge, e in accuracy.wedge_peak_errors(ds, ratio=2.0).items():
        for key in ("peak_raw", "peak_cfc", "arrival"):
            row[f"{gauge}_{key}"] = e[key]
    return row


def convergence_order(table: pd.DataFrame, column: str) -> dict[str, float]:
    """Slope of log(error) against log(h) per correction (least squares)."""
    out = {}
    for corr, grp in table.groupby("correction"):
        err = np.abs(grp[column].to_numpy())
        ok = err > 0
        if ok.sum() >= 2:
            out[corr] = float(np.polyfit(np.log(grp.h_m[ok]), np.log(err[ok]), 1)[0])
    return out


def plot(table: pd.DataFrame, out: Path) -> None:
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for corr, grp in table.groupby("correction"):
        axes[0].loglog(grp.wall_s, grp.force_l2_wagner, marker="o", label=corr)
        axes[1].loglog(grp.wall_s, np.abs(grp.P2_peak_raw), marker="o", label=corr)
    axes[0].set(xlabel="solver wall time (s)", ylabel="force L2 error vs Wagner",
                title="vertical force, wetting phase")
    axes[1].set(xlabel="solver wall time (s)", ylabel="|P2 peak error| vs Zhao–Faltinsen",
                title="P2, Π = 2, raw")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.savefig(out, dpi=110, bbox_inches="tight")
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spacings", default="0.01,0.008,0.006,0.004")
    ap.add_argument("--corrections", default="none,shepard,rusanov,delta")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    rows = []
    for spacing in (float(s) for s in args.spacings.split(",")):
        for corr in args.corrections.split(","):
            rows.append(rung(spacing, corr, args.threads))
            r = rows[-1]
            print(f"dx {spacing:g} {corr:8s} {r['wall_s']:7.1f} s "
                  f"{r['particle_steps_per_s'] / 1e6:5.2f} M p-steps/s  force L2 "
                  f"{r['force_l2_wagner']:.3f} (band {r['force_band']:.3f})  P2 raw "
                  f"{r['P2_peak_raw']:+.3f} cfc {r['P2_peak_cfc']:+.3f} "
                  f"arrival {r['P2_arrival']:+.3f}", flush=True)
    table = pd.DataFrame(rows)
    RESULTS.mkdir(exist_ok=True)
    table.to_csv(RESULTS / "cost_vs_error.csv", index=False)
    plot(table, RESULTS / "cost_vs_error.png")
    for column in ("force_l2_wagner", "P2_peak_raw"):
        orders = convergence_order(table, column)
        print(f"observed order in h of {column}: "
              + ", ".join(f"{k} {v:+.2f}" for k, v in orders.items()))
    print(f"wrote {RESULTS / 'cost_vs_error.csv'} and {RESULTS / 'cost_vs_error.png'}")


if __name__ == "__main__":
    main()
