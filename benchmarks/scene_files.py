"""Scene files against what they stand for: the shipped examples run as a user runs them.

* ``wedge``: ``examples/wedge10.yaml`` against the built-in ``wedge2d`` with its defaults at
  the same spacing (6 mm): the force at 10 ms and the raw Π = 2 peaks of P1–P3.
* ``cylinder``: ``examples/cylinder.yaml``, a circular cylinder entering at constant speed:
  the slamming coefficient C_s = F / (½ ρ V² 2R) over the early entry against von Kármán's
  (π) and Wagner's (2π) (:func:`sphstudy.theory.cylinder_slamming_coefficient`).
* ``stl``: ``examples/hull3d.yaml``, a 3D body from the STL file shipped beside it, run to
  its end time.

Usage: python benchmarks/scene_files.py [wedge] [cylinder] [stl]
→ benchmarks/results/scene_files.json (each part replaces its own entry)
"""

from __future__ import annotations

import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

import sphstudy
from sphstudy import theory
from sphstudy.filters import cfc_filter, sample_rate_of

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results" / "scene_files.json"


def _peaks(ds, ratio: float = 2.0, cfc: float | None = None) -> dict[str, float]:
    """Peak Π = ``ratio`` gauge pressures (Pa), raw or CFC-filtered (SAE J211)."""
    p = ds.p_gauge.sel(ratio=ratio)
    out = {}
    for g in ds.gauge.values:
        x = p.sel(gauge=g).values
        if cfc is not None:
            x = cfc_filter(x, cfc=cfc, sample_rate=sample_rate_of(ds.time.values))
        out[str(g)] = float(np.nanmax(x))
    return out


def _force_at(ds, t: float) -> float:
    """Vertical water force on the body at ``t`` (s): N, N/m in 2D."""
    return float(ds.body_force.isel(body=0).sel(axis="z").interp(time=t))


def wedge(spacing: float = 0.006) -> dict:
    """The file's wedge against the built-in one at ``spacing`` (m)."""
    out = {"spacing_m": spacing}
    for label, scene in (("builtin", "wedge2d"), ("file", str(ROOT / "examples/wedge10.yaml"))):
        t0 = time.perf_counter()
        ds = sphstudy.run(scene, spacing=spacing, progress=False)
        out[label] = {"force_10ms_N_per_m": _force_at(ds, 0.010),
                      "peak_ratio2_Pa": _peaks(ds),
                      "peak_ratio2_cfc1000_Pa": _peaks(ds, cfc=1000.0), "n_fluid": int(ds.attrs["n_fluid"]),
                      "n_wall": int(ds.attrs["n_wall"]),
                      "wall_s": time.perf_counter() - t0}
    b, f = out["builtin"], out["file"]
    out["force_difference"] = f["force_10ms_N_per_m"] / b["force_10ms_N_per_m"] - 1.0
    for key in ("peak_ratio2_Pa", "peak_ratio2_cfc1000_Pa"):
        out[key.replace("_Pa", "_difference")] = {
            g: f[key][g] / b[key][g] - 1.0 for g in b[key]}
    return out


def cylinder(rates=(20000.0, 20003.0, 20007.0)) -> dict:
    """The cylinder example's slamming coefficient over the early entry, three runs perturbed
    by fractions of a time step (their sample rates)."""
    path = ROOT / "examples/cylinder.yaml"
    scene = sphstudy.load_scene_file(path)
    p = scene.content
    radius = -float(p.body.polygon[:, 1].min())
    speed = -float(p.body.motion.velocity[-1])
    diameter = 2.0 * radius
    marks = np.array([0.02, 0.05, 0.1, 0.2, 0.3])          # penetration s / R
    runs = []
    for rate in rates:
        t0 = time.perf_counter()
        ds = sphstudy.run(str(path), sample_rate=rate, progress=False)
        t = ds.time.values
        # the half model carries half the force; CFC 1000 takes out the acoustic ringing
        fz = 2.0 * ds.body_force.isel(body=0).sel(axis="z").values
        fz = cfc_filter(fz, cfc=1000.0, sample_rate=sample_rate_of(t))
        cs = theory.cylinder_slamming_coefficient(fz, speed, diameter)
        s_over_r = speed * t / radius
        runs.append({"sample_rate_Hz": rate, "wall_s": time.perf_counter() - t0,
                     "n_fluid": int(ds.attrs["n_fluid"]),
                     "cs_at": np.interp(marks, s_over_r, cs).tolist(),
                     "cs_early_min": float(cs[(s_over_r >= 0.02) & (s_over_r <= 0.1)].min()),
                     "cs_early_max": float(cs[(s_over_r >= 0.02) & (s_over_r <= 0.1)].max())})
    cs_at = np.array([r["cs_at"] for r in runs])
    return {"radius_m": radius, "velocity_m_s": speed, "spacing_m": p.spacing,
            "s_over_r": marks.tolist(), "cs_mean": cs_at.mean(0).tolist(),
            "cs_std": cs_at.std(0, ddof=1).tolist(),
            "von_karman": theory.VON_KARMAN_CYLINDER_CS, "wagner": theory.WAGNER_CYLINDER_CS,
            "campbell_weynberg": theory.campbell_weynberg_cs(marks * radius, diameter).tolist(),
            "early_window_s_over_r": [0.02, 0.1],
            "cs_early_min": min(r["cs_early_min"] for r in runs),
            "cs_early_max": max(r["cs_early_max"] for r in runs), "runs": runs}


def stl() -> dict:
    """The 3D STL example run to its end time at its own spacing."""
    path = ROOT / "examples/vhull3d.yaml"
    t0 = time.perf_counter()
    ds = sphstudy.run(str(path), progress=False)
    return {"spacing_m": float(ds.attrs["spacing"]), "n_fluid": int(ds.attrs["n_fluid"]),
            "n_wall": int(ds.attrs["n_wall"]), "steps": int(ds.attrs["steps"]),
            "end_time_s": float(ds.time[-1]), "wall_s": time.perf_counter() - t0,
            "force_z_end_N": 4.0 * float(ds.body_force.isel(body=0, time=-1).sel(axis="z")),
            "peak_ratio2_Pa": _peaks(ds)}


PARTS = {"wedge": wedge, "cylinder": cylinder, "stl": stl}


def main(argv: list[str]) -> int:
    parts = argv or list(PARTS)
    record = json.loads(RESULTS.read_text()) if RESULTS.exists() else {}
    for name in parts:
        record[name] = PARTS[name]()
        record[name]["machine"] = f"{platform.machine()}, {os.cpu_count()} cores"
        RESULTS.parent.mkdir(parents=True, exist_ok=True)
        RESULTS.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")
        print(json.dumps(record[name], indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
