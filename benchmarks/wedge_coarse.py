"""The 10° wedge at the scene's defaults (4 mm, a few minutes on 2 cores), per correction.

Prints, per gauge P1–P3, the arrival of the Π = 2 peak against Wagner's contact time and
the peak against Zhao–Faltinsen (350 kPa; Wagner's 357 kPa is 2 % higher), raw and after
CFC 1000, and the vertical force at 10 ms against Wagner (67.32 kN/m) and the modified
Logvinovich force (0.839 × Wagner), raw and CFC 1000 (sphstudy.evidence.wedge_scene_check).

Usage: python benchmarks/wedge_coarse.py [--corrections delta,rusanov] [--threads 2]
       [--spacing M] [--tank-half-width K] [--tank-depth K] [--end-time S]
→ benchmarks/results/wedge_coarse.json: one row per correction, spacing and tank; a rerun
  replaces its own rows and keeps the others.  The options change the scene from its
  defaults (4 mm, tank 3 × 2 wetted half-widths), e.g. 2 mm in a 1.5 × 1.0 tank: about as
  many particles as the defaults and twice the steps.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from sphstudy import evidence
from sphstudy.output import atomic_output

RESULTS = Path(__file__).parent / "results"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corrections", default="delta,rusanov")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--spacing", type=float, default=None)
    ap.add_argument("--tank-half-width", type=float, default=None)
    ap.add_argument("--tank-depth", type=float, default=None)
    ap.add_argument("--end-time", type=float, default=None)
    args = ap.parse_args()
    overrides = {k: v for k, v in (("spacing", args.spacing),
                                   ("tank_half_width", args.tank_half_width),
                                   ("tank_depth", args.tank_depth),
                                   ("end_time", args.end_time)) if v is not None}
    out = RESULTS / "wedge_coarse.json"
    rows = json.loads(out.read_text()) if out.exists() else []
    for corr in args.corrections.split(","):
        r = evidence.wedge_scene_check(corr, threads=args.threads, **overrides)
        rows = [old for old in rows if _key(old) != _key(r)] + [r]
        print(f"{corr}: {r['n_fluid']} fluid, {r['wall_s']:.0f} s")
        for g in ("P1", "P2", "P3"):
            print(f"  {g} arrival {r[f'{g}_arrival']:+.3f} (CFC {r[f'{g}_arrival_cfc']:+.3f})  "
                  f"peak raw {r[f'{g}_peak_raw']:+.3f} CFC 1000 {r[f'{g}_peak_cfc']:+.3f}")
        print(f"  F(10 ms) raw {r['force_10ms_raw_N_per_m'] / 1e3:.1f} kN/m "
              f"(Wagner {r['force_10ms_raw_wagner']:+.3f}, MLM {r['force_10ms_raw_mlm']:+.3f}); "
              f"CFC 1000 {r['force_10ms_cfc_N_per_m'] / 1e3:.1f} kN/m "
              f"(Wagner {r['force_10ms_cfc_wagner']:+.3f}, MLM {r['force_10ms_cfc_mlm']:+.3f})",
              flush=True)
    with atomic_output(out) as tmp:
        tmp.write_text(json.dumps(rows, indent=1) + "\n")
    print(f"wrote {out}")


def _key(row: dict) -> tuple:
    return (row["correction"], row["spacing_m"], row["tank_half_width"], row["tank_depth"],
            row["end_time_s"])


if __name__ == "__main__":
    main()
