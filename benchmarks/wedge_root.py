"""How far the 10° wedge's pressure peak runs ahead of Wagner's c(t), per resolution.

The Π = 2 gauges' peaks at P1 arrive 17 % early at every spacing from 10 to 2.5 mm
(docs/accuracy.md).  This measures the cause on the particles themselves: at each
0.5 ms snapshot between 2 and 6.5 ms, the position along the face of the highest mean
pressure next to it, against Wagner's wetted half-width (sphstudy.evidence.wedge_root_row).

Usage: python benchmarks/wedge_root.py [--spacings 0.008,0.006,0.004,0.003,0.002]
       [--h-factors 1.2,2.0] [--threads 2]
→ benchmarks/results/wedge_root.csv (the h-factor rows at 4 mm)
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from sphstudy import evidence
from sphstudy.output import atomic_output

RESULTS = Path(__file__).parent / "results"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spacings", default="0.008,0.006,0.004,0.003,0.002")
    ap.add_argument("--h-factors", default="1.2,2.0")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    runs = [(float(s), 1.5) for s in args.spacings.split(",")]
    runs += [(0.004, float(f)) for f in args.h_factors.split(",") if f]
    rows = []
    for spacing, factor in runs:
        r = evidence.wedge_root_row(spacing, h_factor=factor, threads=args.threads)
        rows.append(r)
        print(f"Δx {spacing * 1e3:.1f} mm, h {r['h_m'] * 1e3:.1f} mm: peak leads Wagner by "
              f"{r['offset_m'] * 1e3:.1f} mm ({r['offset_dx']:.2f} Δx, {r['offset_h']:.2f} h); "
              f"arrival P1/P2/P3 {r['arrival_P1']:+.3f}/{r['arrival_P2']:+.3f}/"
              f"{r['arrival_P3']:+.3f}; {r['wall_s']:.0f} s", flush=True)
    with atomic_output(RESULTS / "wedge_root.csv") as tmp:
        pd.DataFrame(rows).to_csv(tmp, index=False)
    print(f"wrote {RESULTS / 'wedge_root.csv'}")


if __name__ == "__main__":
    main()
