"""How far one wedge run's peaks can be trusted: the same run at sample rates a few parts
in 10⁴ apart (sphstudy.evidence.wedge_spread_table).

A run stops exactly on its sample times, so the rates differ only in which steps are cut
short, by fractions of dt.  Prints per gauge the Π = 2 peak against Zhao–Faltinsen (350
kPa), raw and CFC 1000, and the arrival against Wagner, for every run, then their mean,
standard deviation and range.

Usage: python benchmarks/wedge_spread.py [--rates 20000,19990,20010,19980,20020]
       [--correction rusanov] [--rusanov-eps 0.5] [--spacing 0.002] [--tank-half-width 1.5]
       [--tank-depth 1.0] [--end-time 0.02] [--threads 2]
→ benchmarks/results/wedge_spread.csv (one row per run; a rerun replaces the rows of its
  own correction, ε, spacing and tank and keeps the others).  The defaults are the
  quick 2 mm wedge of the README (about 5.5 min a run on 2 cores, 28 min in all).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from sphstudy import evidence
from sphstudy.output import atomic_output

RESULTS = Path(__file__).parent / "results"
FIGURES = [f"{g}_{k}" for g in ("P1", "P2", "P3")
           for k in ("peak_raw", "peak_cfc", "arrival", "arrival_cfc")] + [
    "force_10ms_raw_wagner", "force_10ms_cfc_wagner"]
CASE = ["correction", "rusanov_eps", "spacing_m", "tank_half_width", "tank_depth"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rates", default="20000,19990,20010,19980,20020")
    ap.add_argument("--correction", default="rusanov")
    ap.add_argument("--rusanov-eps", type=float, default=evidence.RUSANOV_EPS,
                    help="strength ε of the Rusanov flux (correction rusanov only)")
    ap.add_argument("--spacing", type=float, default=0.002)
    ap.add_argument("--tank-half-width", type=float, default=1.5)
    ap.add_argument("--tank-depth", type=float, default=1.0)
    ap.add_argument("--end-time", type=float, default=0.02)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    table = evidence.wedge_spread_table(
        [float(r) for r in args.rates.split(",")], correction=args.correction,
        threads=args.threads, echo=lambda s: print(s, flush=True), spacing=args.spacing,
        tank_half_width=args.tank_half_width, tank_depth=args.tank_depth,
        end_time=args.end_time, rusanov_eps=args.rusanov_eps)
    print(evidence.spread_summary(table, FIGURES).to_string(float_format="%+.3f"))
    out = RESULTS / "wedge_spread.csv"
    if out.exists():
        table = evidence.replace_rows(pd.read_csv(out), table, CASE)
    with atomic_output(out) as tmp:
        table.to_csv(tmp, index=False)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
