"""Smiley (1951) run 4 in 3D: the guided flat plate (1524 × 304.8 × 18.288 mm, pitch 6°,
U = 13.35 m/s, V = 1.77 m/s) as the ``ditching3d`` scene with Smiley's numbers, half model
about the centre plane, against the same plate in 2D (``flat_plate2d``) at the same spacing.

The paper blames its 2D overestimate at ξ = 0.4 on the missing side flow; the measured
maxima lie in 300–400 kPa (``theory.SMILEY_RUN4_PEAK_BAND``).  Each spacing is one 3D run
and one 2D run (b/s = 304.8 mm / Δx); the table holds the raw and CFC 1000 peaks of the
Π = 1, 2, 3 gauges at ξ = 0.4, the particle counts, steps and wall times.

The 3D run ends half the geometric wetting time of ξ = 0.4 after it (``end_margin`` 0.5,
the ditching scene's default; 2D: the spray root passes ξ = 0.4 by about 36 ms); the 2D
run ends at the same time.  The contact panel is Smiley's gauge face, a 12.7 mm disc,
as a square of the same area (one or two particle columns at these spacings, each
with the share of its tile that the panel covers).

Usage: python benchmarks/smiley3d.py SPACING [SPACING ...]   (m; run one at a time, coarse
first) → benchmarks/results/smiley3d.json, one entry per spacing
"""

from __future__ import annotations

import json
import math
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

import sphstudy
from sphstudy import theory
from sphstudy.filters import cfc_filter, sample_rate_of

RESULTS = Path(__file__).resolve().parent / "results" / "smiley3d.json"
PLATE = {"pitch": 6.0, "vx": 13.35, "vz": 1.77, "plate_length": 1.524,
         "plate_thickness": 0.018288}
WIDTH = 0.3048
RATIOS = (1.0, 2.0, 3.0)


def _peaks(ds, gauge: str) -> dict:
    out = {}
    t = ds.time.values
    for r in RATIOS:
        x = ds.p_gauge.sel(ratio=r, gauge=gauge).values
        out[f"pi{r:g}_raw_kPa"] = float(np.nanmax(x)) * 1e-3
        out[f"pi{r:g}_cfc1000_kPa"] = float(np.nanmax(
            cfc_filter(x, cfc=1000.0, sample_rate=sample_rate_of(t)))) * 1e-3
    c = ds.p_contact.sel(segment=gauge).values if "p_contact" in ds else None
    if c is not None:
        out["contact_raw_kPa"] = float(np.nanmax(c)) * 1e-3
    return out


def one(spacing: float) -> dict:
    row = {"spacing_m": spacing}
    t0 = time.perf_counter()
    # the whole tank of the scene's earlier size: the active window and the larger tank
    # (ditching3d's defaults) were checked at the SMAES numbers only, and the recorded
    # results were made without them
    ds3 = sphstudy.run("ditching3d", spacing=spacing, plate_width=WIDTH, gauges=(0.4,),
                       contact_area=math.pi * 0.00635 ** 2, ratios=RATIOS, progress=False,
                       window_ahead=0.0, tank_side=0.5, tank_depth=0.3, **PLATE)
    row["3d"] = {"n_fluid": int(ds3.attrs["n_fluid"]), "n_wall": int(ds3.attrs["n_wall"]),
                 "steps": int(ds3.attrs["steps"]), "end_time_s": float(ds3.time[-1]),
                 "wall_s": time.perf_counter() - t0, **_peaks(ds3, "xi0.40")}
    t0 = time.perf_counter()
    ds2 = sphstudy.run("flat_plate2d", b_over_s=WIDTH / spacing, gauges=(0.4,), ratios=RATIOS,
                       end_time=float(ds3.time[-1]), progress=False, **PLATE)
    row["2d"] = {"b_over_s": WIDTH / spacing, "n_fluid": int(ds2.attrs["n_fluid"]),
                 "steps": int(ds2.attrs["steps"]), "wall_s": time.perf_counter() - t0,
                 **_peaks(ds2, "xi0.40")}
    lo, hi = theory.SMILEY_RUN4_PEAK_BAND
    row["band_kPa"] = [lo * 1e-3, hi * 1e-3]
    row["correction"] = str(ds3.attrs["correction"])
    row["threads"] = int(ds3.attrs["threads"])
    row["machine"] = f"{platform.machine()}, {os.cpu_count()} cores"
    return row


def main(argv: list[str]) -> int:
    record = json.loads(RESULTS.read_text()) if RESULTS.exists() else {}
    for text in argv:
        row = one(float(text))
        record[f"{float(text):g}"] = row
        RESULTS.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")
        print(json.dumps(row, indent=1), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
