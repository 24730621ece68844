"""The stability stress map: the CFL number mapped against c0/u_max, α, impact speed and
resolution (wedge) and impact speed (flat plate), every run classified by the engine's
own stop criteria.  The grid comes from ``config/evidence.yaml`` (``stress``)."""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd
import xarray as xr

from .. import accuracy
from ..config import make_run_config
from ..diagnostics import SimulationDiverged
from ..run import run
from ..scenes import build_scene
from ..solver import acoustic_time_step


@dataclass(frozen=True, kw_only=True)
class StressCase:
    """One run of the stress map: a scene, a correction and the varied settings.

    sweep : the parameter mapped against the CFL number (c0_factor, alpha, speed,
    resolution); cfl, c0_factor, alpha (1); speed : impact speed |v|, m/s; resolution :
    spacing (m, wedge) or b/s (plate).  Settings not varied keep the scene's defaults
    (α = 0.1 for the impact scenes).
    """

    scene: str
    correction: str
    sweep: str
    cfl: float = 0.2
    c0_factor: float = 10.0
    alpha: float = 0.1
    speed: float
    resolution: float

    @property
    def case_id(self) -> str:
        return (f"{self.scene}_{self.correction}_{self.sweep}_cfl{self.cfl:g}_c0f"
                f"{self.c0_factor:g}_a{self.alpha:g}_v{self.speed:g}_r{self.resolution:g}")


def stress_cases(grid: dict, corrections) -> list[StressCase]:
    """The stress map, per correction: maps of the CFL number against c0/u_max, α,
    impact speed and resolution for the wedge, and against impact speed for the plate;
    the settings not on a map keep the base point (``grid["base"]``, c0/u_max = 10,
    α = 0.1).  ``grid`` is the ``stress`` block of ``config/evidence.yaml``."""
    cases = []
    w, pl = grid["base"]["wedge2d"], grid["base"]["flat_plate2d"]
    for corr in corrections:
        wedge = dict(scene="wedge2d", correction=corr, speed=w["velocity"],
                     resolution=w["spacing"])
        cases += [StressCase(**wedge, sweep="c0_factor", cfl=c, c0_factor=f)
                  for f in grid["c0_factor"] for c in grid["cfl"]]
        for c in grid["cfl_sweeps"]:
            cases += [StressCase(**wedge, sweep="alpha", cfl=c, alpha=a) for a in grid["alpha"]]
            cases += [StressCase(**{**wedge, "speed": v}, sweep="speed", cfl=c)
                      for v in grid["wedge_speed"]]
            cases += [StressCase(**{**wedge, "resolution": s}, sweep="resolution", cfl=c)
                      for s in grid["wedge_spacing"]]
            cases += [StressCase(scene="flat_plate2d", correction=corr, sweep="speed", cfl=c,
                                 speed=v, resolution=pl["b_over_s"])
                      for v in grid["plate_speed"]]
    return cases


def stress_settings(case: StressCase, grid: dict) -> dict:
    """The ``sphstudy.run`` keyword settings of a stress case: the plate keeps the sink
    ratio vz/vx of ``grid["plate_sink"]`` (Smiley run 4's, so that the flow is
    self-similar and a run covers the same travel in particle spacings), and a run records
    ``grid["samples"]`` samples, never faster than its acoustic time step."""
    s = {"correction": case.correction, "cfl": case.cfl, "c0_factor": case.c0_factor,
         "alpha": case.alpha, "progress": False}
    ratio = grid["plate_sink"]["vz"] / grid["plate_sink"]["vx"]
    if case.scene == "wedge2d":
        s.update(spacing=case.resolution, velocity=case.speed, ratios="2")
    else:
        vx = case.speed / math.hypot(1.0, ratio)
        s.update(b_over_s=case.resolution, vx=vx, vz=vx * ratio, ratios="2")
    cfg = make_run_config(case.scene, dict(s))
    scene = build_scene(case.scene, cfg.params, cfg.solver)
    s["sample_rate"] = min(grid["samples"] / scene.end_time,
                           1.0 / acoustic_time_step(cfg.solver, scene))
    return s


def nan_outside_dry(ds: xr.Dataset, *, dry_sum: float) -> list[str]:
    """Variables of a run that hold NaN where they should not: anywhere, except a gauge
    pressure while its kernel sum is below ``dry_sum`` (the documented dry gauge)."""
    bad = []
    for name, var in ds.data_vars.items():
        if var.dtype.kind != "f":
            continue
        nan = np.isnan(var.values)
        if name == "p_gauge":
            nan &= ~(ds.kernel_sum.values < dry_sum)
        if nan.any():
            bad.append(str(name))
    return bad


def stress_row(case: StressCase, grid: dict, *, threads: int) -> dict:
    """Run one stress case and classify it.

    stable : the run reached its end and no output variable holds NaN outside dry
    gauge intervals.  unstable : the engine stopped it (:class:`SimulationDiverged`);
    the row keeps its criterion, step, time (s) and worst particles.  A finished run
    with NaN in its output would be classified ``nan_in_output`` (a defect of the
    engine's detection, which the map must never show).  Stable wedge runs also get
    their force L2 and P2 peak errors: stable is not the same as accurate.
    """
    row = {"case": case.case_id, **asdict(case)}
    settings = stress_settings(case, grid)
    start = time.perf_counter()
    try:
        ds = run(case.scene, threads=threads, **settings)
    except SimulationDiverged as exc:
        row.update(status="unstable", criterion=exc.criterion, step=exc.step, time_s=exc.time,
                   particles=" ".join(map(str, exc.particles)), details=exc.details)
    else:
        bad = nan_outside_dry(ds, dry_sum=0.1)
        row.update(status="nan_in_output" if bad else "stable",
                   criterion=", ".join(bad), step=int(ds.attrs["steps"]),
                   time_s=float(ds.time.values[-1]), particles="", details="",
                   max_speed=float(ds.max_speed.max()),
                   max_density_dev=float(max(ds.max_density.max() / ds.attrs["rho0"] - 1,
                                             1 - ds.min_density.min() / ds.attrs["rho0"])))
        if case.scene == "wedge2d":
            row["force_l2_wagner"] = accuracy.wedge_force_errors(ds)["wagner"]
            row["P2_peak_raw"] = accuracy.wedge_peak_errors(ds, ratio=2.0,
                                                           cfc=None)["P2"]["peak_raw"]
    row["wall_s"] = time.perf_counter() - start
    return row


def stability_table(cases, grid: dict, *, threads: int, echo=None) -> pd.DataFrame:
    """:func:`stress_row` of every case, in order; ``echo`` (optional callable) gets a
    line per run."""
    rows = []
    for k, case in enumerate(cases):
        rows.append(stress_row(case, grid, threads=threads))
        if echo is not None:
            r = rows[-1]
            echo(f"[{k + 1}/{len(cases)}] {r['case']}: {r['status']} {r['criterion']} "
                 f"(step {r['step']}, t = {r['time_s']:.4g} s, {r['wall_s']:.1f} s)")
    return pd.DataFrame(rows)


def stability_summary(table: pd.DataFrame) -> pd.DataFrame:
    """Runs per correction × status × criterion."""
    return (table.fillna({"criterion": ""}).groupby(["correction", "status", "criterion"])
            .size().rename("runs").reset_index())
