"""Run time against error: the 10° wedge at 3 m/s over a resolution ladder × corrections.

Each rung runs the wedge2d scene (half model, default tank) to 20 ms (P3 is wetted at
16.6 ms) and measures, with :mod:`sphstudy.accuracy`:
- per gauge P1–P3 the relative error of the Π = 2 peak, raw and CFC 1000, against the
  Zhao–Faltinsen peak (350 kPa), and of its time against Wagner's contact time;
- the relative L2 error of the vertical force over the wetting phase against Wagner and
  its distance to the [modified Logvinovich, Wagner] band;
and the cost: solver wall time, fluid particle-steps, throughput, peak traced memory.
It fits the observed convergence order of each error in h per correction and says
whether it decreases over the last three rungs.  A second ladder runs the still 2D tank
(H = 1 m, 20 √(H/g)) and records the centre-line gauges' settled error against ρ0 g depth
and against the still state of the run's own Tait fluid (theory.tait_hydrostatic_pressure).
A third runs the Martin & Moyce dam break (a = 0.25 m) and records the front error over
1 <= T <= 2.5, raw and with the experiment's gate delay (theory.MARTIN_MOYCE_GATE_DELAY),
and the delay that fits best (accuracy.dam_break_time_shift).

Usage: python benchmarks/cost_vs_error.py [--spacings 0.01,0.008,0.006,0.004]
       [--hydrostatic-resolutions 20,40,60,80] [--hydrostatic-c0-factor 10]
       [--dam-break-resolutions 20,40,80]
       [--corrections none,shepard,rusanov,delta] [--rusanov-eps 0.5] [--parts wedge,hydrostatic,dam_break] [--threads 2]
→ benchmarks/results/cost_vs_error.csv, cost_vs_error.png, hydrostatic_ladder.csv,
  dam_break_ladder.csv
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from sphstudy import evidence
from sphstudy.report import plot_cost_vs_error

RESULTS = Path(__file__).parent / "results"


def _merged(new: pd.DataFrame, path: Path, append: bool,
            key=("spacing_m", "correction")) -> pd.DataFrame:
    """``new`` alone, or with ``append`` the rows of ``path`` it does not replace."""
    if not (append and path.exists()):
        return new
    key = list(key)
    both = evidence.replace_rows(pd.read_csv(path), new, key)
    return both.sort_values(key, ascending=[key[0] != "spacing_m"] + [True] * (len(key) - 1),
                            ignore_index=True)


def _write(table: pd.DataFrame, name: str, append: bool, key=("spacing_m", "correction")) -> None:
    """Write a ladder table (merged into the existing one with ``append``) to results/."""
    _merged(table, RESULTS / name, append, key).to_csv(RESULTS / name, index=False)
    print(f"wrote {RESULTS / name}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spacings", default="0.01,0.008,0.006,0.004")
    ap.add_argument("--corrections", default=",".join(evidence.CORRECTIONS))
    ap.add_argument("--hydrostatic-resolutions", default="20,40,60,80",
                    help="particles over the still tank's depth H = 1 m")
    ap.add_argument("--dam-break-resolutions", default="20,40,80",
                    help="particles over the dam-break column width a = 0.25 m")
    ap.add_argument("--hydrostatic-c0-factor", type=float, default=10.0,
                    help="the still tank's c0 / u_max, u_max = sqrt(2 g H)")
    ap.add_argument("--rusanov-eps", type=float, default=evidence.RUSANOV_EPS,
                    help="strength ε of the Rusanov flux in the wedge ladder (rusanov only)")
    ap.add_argument("--parts", default="wedge,hydrostatic,dam_break")
    ap.add_argument("--append", action="store_true",
                    help="add the rungs to the existing tables (same rung and correction "
                         "replaced) instead of starting new ones")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    RESULTS.mkdir(exist_ok=True)
    if "hydrostatic" in args.parts:
        still = evidence.hydrostatic_table(
            [int(s) for s in args.hydrostatic_resolutions.split(",")],
            args.corrections.split(","), threads=args.threads,
            echo=lambda s: print(s, flush=True), c0_factor=args.hydrostatic_c0_factor)
        _write(still, "hydrostatic_ladder.csv", args.append,
               key=("spacing_m", "correction", "c0_factor"))
    if "dam_break" in args.parts:
        surge = evidence.dam_break_table(
            [int(s) for s in args.dam_break_resolutions.split(",")],
            args.corrections.split(","), threads=args.threads,
            echo=lambda s: print(s, flush=True))
        _write(surge, "dam_break_ladder.csv", args.append, key=("particles_over_a", "correction"))
    if "wedge" not in args.parts:
        return
    table = evidence.cost_vs_error_table([float(s) for s in args.spacings.split(",")],
                                         args.corrections.split(","), threads=args.threads,
                                         echo=lambda s: print(s, flush=True),
                                         rusanov_eps=args.rusanov_eps)
    table = _merged(table, RESULTS / "cost_vs_error.csv", args.append,
                    key=("spacing_m", "correction", "rusanov_eps"))
    table.to_csv(RESULTS / "cost_vs_error.csv", index=False)
    plot_cost_vs_error(table, RESULTS / "cost_vs_error.png")
    for column in ("force_l2_wagner", "force_band", "P2_peak_raw"):
        orders = evidence.convergence_order(table, column)
        mono = evidence.monotone_over_last(table, column)
        print(f"{column}: observed order in h "
              + ", ".join(f"{k} {v:+.2f}" for k, v in orders.items())
              + "; decreasing over the last three rungs: "
              + ", ".join(f"{k} {'yes' if v else 'no'}" for k, v in mono.items()))
    print(f"wrote {RESULTS / 'cost_vs_error.csv'} and {RESULTS / 'cost_vs_error.png'}")


if __name__ == "__main__":
    main()
