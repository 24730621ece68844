"""Stability stress map: the CFL number mapped against c0/u_max, α, impact speed and
resolution (wedge) and impact speed (flat plate), under every correction.

Each run is classified by the engine itself: it either reaches its end with every
output finite (gauges may be NaN only while dry), or stops with SimulationDiverged
naming the criterion (non-finite state, density band, Δt floor, left domain,
penetration into a wall or body, speed limit, kinetic-energy blow-up).  See
sphstudy.evidence for the cases.

Usage: python benchmarks/stability.py [--corrections none,shepard,rusanov,delta]
       [--threads 2]
→ benchmarks/results/stability.csv and stability.png; exit 1 if any finished run
  holds NaN outside dry gauge intervals.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from sphstudy import evidence
from sphstudy.report import plot_stability_map

RESULTS = Path(__file__).parent / "results"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corrections", default=",".join(evidence.CORRECTIONS))
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    cases = evidence.stress_cases(args.corrections.split(","))
    table = evidence.stability_table(cases, threads=args.threads,
                                     echo=lambda s: print(s, flush=True))
    RESULTS.mkdir(exist_ok=True)
    table.to_csv(RESULTS / "stability.csv", index=False)
    plot_stability_map(table, RESULTS / "stability.png")
    print(evidence.stability_summary(table).to_string(index=False))
    print(f"{len(table)} runs; wrote {RESULTS / 'stability.csv'} and {RESULTS / 'stability.png'}")
    return 1 if (table.status == "nan_in_output").any() else 0


if __name__ == "__main__":
    sys.exit(main())
