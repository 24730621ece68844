"""Evidence that the engine is fast and accurate: the cost-vs-error ladder and the
stability stress map (used by ``benchmarks/`` and by the workflow's evidence rules).

Every function runs :func:`sphstudy.run` in this process and returns table rows of
plain numbers (SI units, errors relative, 1).
"""

from __future__ import annotations

import functools
import math
import resource
import sys
import time
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd
import xarray as xr

from . import accuracy, theory
from .config import SolverConfig, make_run_config
from .diagnostics import SimulationDiverged
from .filters import sample_rate_of
from .output import atomic_output
from .run import run
from .scenes import build_scene
from .solver import acoustic_time_step

CORRECTIONS = ("none", "shepard", "rusanov", "delta")
#: the solver's default Rusanov strength ε (SolverConfig.rusanov_eps)
RUSANOV_EPS = SolverConfig.__dataclass_fields__["rusanov_eps"].default

# ---------------------------------------------------------------- cost vs error


def peak_rss_mb() -> float:
    """Peak resident memory of this process so far, MB (getrusage; bytes on macOS)."""
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / 2**20 if sys.platform == "darwin" else peak / 2**10


def series_name(correction: str, rusanov_eps: float = RUSANOV_EPS) -> str:
    """Label of a ladder series: the correction, with the Rusanov strength ε when it is
    not the default (e.g. ``"rusanov ε=1"``)."""
    if correction == "rusanov" and rusanov_eps != RUSANOV_EPS:
        return f"rusanov ε={rusanov_eps:g}"
    return correction


def cost_vs_error_row(spacing: float, correction: str, *, threads: int,
                      end_time: float = 0.02, rusanov_eps: float = RUSANOV_EPS) -> dict:
    """One rung of the wedge ladder: errors (sphstudy.accuracy) and costs as a table row.

    The 10° wedge at 3 m/s (wedge2d defaults, half model) runs to ``end_time`` (s; P3
    at 0.45 m is wetted at 16.6 ms).  Costs: solver wall time (s), fluid particle-steps
    per second, and the process's peak resident memory so far (MB; run the finest rung
    last, or alone, to read its own).  Python's tracemalloc is not used: it slowed the run
    loop 1.7 × (measured at 8 mm).  ``rusanov_eps`` is the Rusanov flux's strength ε (used
    by ``correction="rusanov"`` only); rows carry it and their :func:`series_name`.
    """
    ds = run("wedge2d", spacing=spacing, correction=correction, end_time=end_time,
             ratios="1,2,4", threads=threads, progress=False, rusanov_eps=rusanov_eps)
    row = {"spacing_m": spacing, "h_m": float(ds.attrs["h"]), "correction": correction,
           "rusanov_eps": rusanov_eps, "series": series_name(correction, rusanov_eps),
           "n_fluid": int(ds.attrs["n_fluid"]), "steps": int(ds.attrs["steps"]),
           "wall_s": float(ds.attrs["wall_time_s"]), "threads": threads,
           "peak_rss_MB": peak_rss_mb()}
    row["particle_steps_per_s"] = row["n_fluid"] * row["steps"] / row["wall_s"]
    force = accuracy.wedge_force_errors(ds)
    row["force_l2_wagner"], row["force_band"] = force["wagner"], force["band"]
    for gauge, e in accuracy.wedge_peak_errors(ds, ratio=2.0).items():
        for key in ("peak_raw", "peak_cfc", "arrival", "arrival_cfc"):
            row[f"{gauge}_{key}"] = e[key]
        row[f"{gauge}_ideal_gauge"] = ideal_gauge_error(e["x"], 2.0 * row["h_m"])
    return row


def ideal_gauge_error(x: float, hg: float, *, deadrise: float = 10.0,
                      velocity: float = 3.0) -> float:
    """What a gauge of smoothing length ``hg`` (m) at horizontal ``x`` (m) on the wedge's face
    reads in Wagner's exact flow (theory.wagner_gauge_peak), relative to the Zhao–Faltinsen
    peak: the error of a perfect solver's raw peak, from the gauge's averaging alone."""
    ideal = theory.wagner_gauge_peak(x, hg, deadrise, velocity)
    return ideal / theory.zhao_faltinsen_peak_pressure(velocity) - 1.0


def cost_vs_error_table(spacings, corrections=CORRECTIONS, *, threads: int,
                        echo=None, rusanov_eps: float = RUSANOV_EPS) -> pd.DataFrame:
    """The ladder: :func:`cost_vs_error_row` for every spacing (m) × correction.

    ``echo`` (optional callable) receives a one-line summary after each run.
    """
    rows = []
    for spacing in spacings:
        for corr in corrections:
            r = cost_vs_error_row(float(spacing), corr, threads=threads,
                                  rusanov_eps=rusanov_eps)
            rows.append(r)
            if echo is not None:
                echo(f"dx {spacing:g} {r['series']:8s} {r['wall_s']:7.1f} s "
                     f"{r['particle_steps_per_s'] / 1e6:5.2f} M p-steps/s  force L2 "
                     f"{r['force_l2_wagner']:.3f} (band {r['force_band']:.3f})  P2 raw "
                     f"{r['P2_peak_raw']:+.3f} cfc {r['P2_peak_cfc']:+.3f} "
                     f"arrival {r['P2_arrival']:+.3f}")
    return pd.DataFrame(rows)


def wedge_scene_check(correction: str, *, threads: int, **overrides) -> dict:
    """The paper-scene figures of a ``wedge2d`` run at the scene's defaults (4 mm, to
    chine wetting + 20 %) with ``correction``: per gauge the arrival of the Π = 2 peak
    against Wagner's contact time and the peak against Zhao–Faltinsen (350 kPa), raw
    and CFC 1000 (:func:`sphstudy.accuracy.wedge_peak_errors`); the vertical force at
    10 ms, raw and CFC 1000, against Wagner and the modified Logvinovich model
    (:func:`sphstudy.accuracy.wedge_force_at`); particle count, steps and wall time (s).
    ``overrides`` go to :func:`sphstudy.run` (e.g. ``spacing``)."""
    ds = run("wedge2d", correction=correction, threads=threads, progress=False, **overrides)
    params = accuracy.scene_params(ds)
    eps = float(accuracy.solver_settings(ds)["rusanov_eps"])
    row = {"correction": correction, "rusanov_eps": eps,
           "series": series_name(correction, eps), "spacing_m": float(ds.attrs["spacing"]),
           "tank_half_width": params["tank_half_width"], "tank_depth": params["tank_depth"],
           "end_time_s": round(float(ds.time.values[-1]), 9),
           "sample_rate_hz": round(sample_rate_of(ds.time.values), 6),
           "n_fluid": int(ds.attrs["n_fluid"]), "steps": int(ds.attrs["steps"]),
           "wall_s": float(ds.attrs["wall_time_s"]), "threads": threads}
    for gauge, e in accuracy.wedge_peak_errors(ds, ratio=2.0).items():
        for key in ("arrival", "arrival_cfc", "peak_raw", "peak_cfc"):
            row[f"{gauge}_{key}"] = e[key]
    for name, cfc in (("raw", None), ("cfc", 1000.0)):
        f = accuracy.wedge_force_at(ds, 0.010, cfc=cfc)
        row[f"force_10ms_{name}_N_per_m"] = f["force"]
        row[f"force_10ms_{name}_wagner"], row[f"force_10ms_{name}_mlm"] = f["wagner"], f["mlm"]
    return row


def wedge_spread_table(sample_rates, *, correction: str = "rusanov", threads: int,
                       echo=None, **overrides) -> pd.DataFrame:
    """How much of a wedge figure is one run's luck: :func:`wedge_scene_check` once per
    sample rate (Hz), with ``overrides`` (e.g. ``spacing``) the same for every run.

    A run stops exactly on each sample time, so sample rates a few parts in 10⁴ apart
    shorten different steps by fractions of dt and nothing else: same particles, same
    physics, same numerics.  The runs then differ by what that perturbation grows into
    (the impact's acoustic ringing is not damped within the run) and by where the samples
    fall; the spread of the figures over them is what a single raw peak can be trusted to.
    One row per run; see :func:`spread_summary`.
    """
    rows = []
    for rate in sample_rates:
        rows.append(wedge_scene_check(correction, threads=threads, sample_rate=float(rate),
                                      **overrides))
        if echo is not None:
            r = rows[-1]
            echo(f"{rate:g} Hz {r['wall_s']:6.1f} s  " + "  ".join(
                f"{g} raw {r[f'{g}_peak_raw']:+.3f} CFC {r[f'{g}_peak_cfc']:+.3f} "
                f"arrival {r[f'{g}_arrival']:+.3f}" for g in ("P1", "P2", "P3")))
    return pd.DataFrame(rows)


def spread_summary(table: pd.DataFrame, columns) -> pd.DataFrame:
    """Per column: runs, mean, sample standard deviation, min, max and max − min (NaN
    rows skipped), indexed by column name."""
    stats = {}
    for c in columns:
        x = table[c].to_numpy(dtype=float)
        x = x[np.isfinite(x)]
        stats[c] = {"runs": x.size, "mean": x.mean() if x.size else math.nan,
                    "std": x.std(ddof=1) if x.size > 1 else math.nan,
                    "min": x.min() if x.size else math.nan,
                    "max": x.max() if x.size else math.nan}
        stats[c]["range"] = stats[c]["max"] - stats[c]["min"]
    return pd.DataFrame.from_dict(stats, orient="index")


def wedge_root_row(spacing: float, *, h_factor: float = 1.5, correction: str = "rusanov",
                   threads: int, window: tuple[float, float] = (0.002, 0.0065)) -> dict:
    """How far the wedge's pressure peak runs ahead of Wagner's wetted half-width.

    Runs ``wedge2d`` (10°, 3 m/s) at ``spacing`` (m) and h = ``h_factor`` Δx to the end
    of ``window`` (s) with particle snapshots every 0.5 ms and takes, over the
    snapshots in ``window``, the median of x_peak − c_Wagner
    (:func:`sphstudy.accuracy.wedge_peak_positions`): ``offset_m``, also in spacings
    and in smoothing lengths.  A peak that leads by d reaches a gauge at horizontal x
    when Wagner's c is at x − d, so its arrival error is about −d / x:
    ``arrival_P1`` … for the scene's gauges (0.15, 0.30, 0.45 m along the face).
    """
    ds = run("wedge2d", spacing=spacing, h_factor=h_factor, correction=correction,
             end_time=window[1], snapshot_interval=0.0005, threads=threads, progress=False)
    r = accuracy.wedge_peak_positions(ds)
    t = r.snapshot_time.values
    m = (t >= window[0] - 1e-12) & (t <= window[1] + 1e-12)
    offset = float(np.median((r.x_peak - r.c_wagner).values[m]))
    h = float(ds.attrs["h"])
    row = {"spacing_m": spacing, "h_m": h, "h_over_dx": h / spacing, "correction": correction,
           "n_fluid": int(ds.attrs["n_fluid"]), "wall_s": float(ds.attrs["wall_time_s"]),
           "snapshots": int(m.sum()), "offset_m": offset, "offset_dx": offset / spacing,
           "offset_h": offset / h}
    params = accuracy.scene_params(ds)
    for k, s in enumerate(params["gauges"], start=1):
        row[f"arrival_P{k}"] = -offset / (s * math.cos(math.radians(params["deadrise"])))
    return row


def hydrostatic_row(particles_over_h: int, correction: str, *, threads: int,
                    settle: float = 20.0, window: float = 5.0,
                    c0_factor: float = 10.0) -> dict:
    """One rung of the still-tank ladder (H = 1 m, 2D, Δx = H / ``particles_over_h``):
    after ``settle`` × √(H/g) of simulated time, the centre-line gauges' largest
    relative error per Π (sphstudy.accuracy.hydrostatic_gauge_error) against ρ0 g depth
    and against the still state of the run's Tait fluid, for the last sample and for
    the mean over the last ``window`` × √(H/g) (the settled reading, without the phase
    of the residual acoustic modes); and the solver wall time (s).  ``c0_factor``:
    c0 / u_max with u_max = √(2gH) (the model fluid's compressibility adds
    g d / (2 c0²) to its still pressure at depth d)."""
    scale = math.sqrt(1.0 / 9.81)
    end, since = settle * scale, (settle - window) * scale
    spacing = 1.0 / particles_over_h
    ds = run("hydrostatic", spacing=spacing, correction=correction, end_time=end,
             sample_rate=100.0 / (end - since), ratios="1,2,4", threads=threads,
             c0_factor=c0_factor, progress=False)
    row = {"spacing_m": spacing, "particles_over_H": int(particles_over_h),
           "correction": correction, "c0_factor": float(c0_factor),
           "c0": float(ds.attrs["c0"]), "n_fluid": int(ds.attrs["n_fluid"]),
           "steps": int(ds.attrs["steps"]), "wall_s": float(ds.attrs["wall_time_s"])}
    for ratio in (1.0, 2.0, 4.0):
        for ref, prefix in (("rho0", "gauge_error"), ("tait", "tait_error")):
            row[f"{prefix}_pi{ratio:g}"] = accuracy.hydrostatic_gauge_error(
                ds, ratio=ratio, since=since, reference=ref)
        row[f"last_sample_error_pi{ratio:g}"] = accuracy.hydrostatic_gauge_error(ds,
                                                                                 ratio=ratio)
    return row


def _ladder(row, resolutions, corrections, *, threads: int, echo, describe) -> pd.DataFrame:
    """``row(n, correction, threads=...)`` for every resolution n × correction, echoing
    ``describe(row)`` after each when ``echo`` is given."""
    rows = []
    for n in resolutions:
        for corr in corrections:
            rows.append(row(int(n), corr, threads=threads))
            if echo is not None:
                echo(describe(rows[-1]))
    return pd.DataFrame(rows)


def _describe_still_tank(r: dict) -> str:
    return (f"still tank {r['particles_over_H']}/H {r['correction']:8s} c0 = "
            f"{r['c0_factor']:g} u_max {r['wall_s']:6.1f} s  "
            "settled gauge error vs ρ0 g d / Tait: "
            + "  ".join(f"Π={k} {r[f'gauge_error_pi{k}']:.4f}/{r[f'tait_error_pi{k}']:.4f}"
                        for k in (1, 2, 4)))


def hydrostatic_table(resolutions, corrections=CORRECTIONS, *, threads: int,
                      echo=None, c0_factor: float = 10.0) -> pd.DataFrame:
    """:func:`hydrostatic_row` for every resolution (particles over H) × correction."""
    return _ladder(functools.partial(hydrostatic_row, c0_factor=c0_factor), resolutions,
                   corrections, threads=threads, echo=echo, describe=_describe_still_tank)


def dam_break_row(particles_over_a: int, correction: str, *, threads: int) -> dict:
    """One rung of the dam-break ladder: the Martin & Moyce column (a = 0.25 m, 2a high,
    Δx = a / ``particles_over_a``) to T = 3, with the largest front error over
    1 ≤ T ≤ 2.5 (sphstudy.accuracy.dam_break_front_error; positive: the SPH front
    leads), the errors at T = 1 and 2.5, the largest error with the data's time origin
    corrected by the gate delay ΔT = 0.175 (theory.MARTIN_MOYCE_GATE_DELAY), the shift
    that fits best (accuracy.dam_break_time_shift) and the error left at it, and the
    solver wall time (s)."""
    a = 0.25
    ds = run("dam_break", spacing=a / particles_over_a, correction=correction,
             snapshot_interval=0.1 / math.sqrt(2.0 * 9.81 / a), threads=threads,
             progress=False)
    rel = accuracy.dam_break_front_errors(ds)
    shift = accuracy.dam_break_time_shift(ds)
    at = {T: float(np.interp(T, rel["T"].values, rel.values)) for T in (1.0, 2.5)}
    return {"particles_over_a": int(particles_over_a), "correction": correction,
            "n_fluid": int(ds.attrs["n_fluid"]), "steps": int(ds.attrs["steps"]),
            "wall_s": float(ds.attrs["wall_time_s"]),
            "front_error_max": accuracy.dam_break_front_error(ds),
            "front_error_T1": at[1.0], "front_error_T2.5": at[2.5],
            "front_error_max_gate": accuracy.dam_break_front_error(
                ds, time_shift=theory.MARTIN_MOYCE_GATE_DELAY),
            "time_shift_fit": shift,
            "front_error_max_fit": accuracy.dam_break_front_error(ds, time_shift=shift)}


def _describe_dam_break(r: dict) -> str:
    return (f"dam break {r['particles_over_a']}/a {r['correction']:8s} {r['wall_s']:6.1f} s  "
            f"front error max {r['front_error_max']:+.3f} (T=1 {r['front_error_T1']:+.3f}, "
            f"T=2.5 {r['front_error_T2.5']:+.3f}); gate-corrected {r['front_error_max_gate']:+.3f}, "
            f"best shift {r['time_shift_fit']:.3f} leaves {r['front_error_max_fit']:+.3f}")


def dam_break_table(resolutions, corrections=CORRECTIONS, *, threads: int,
                    echo=None) -> pd.DataFrame:
    """:func:`dam_break_row` for every resolution (particles over a) × correction."""
    return _ladder(dam_break_row, resolutions, corrections, threads=threads, echo=echo,
                   describe=_describe_dam_break)


def replace_rows(old: pd.DataFrame, new: pd.DataFrame, key) -> pd.DataFrame:
    """``old`` without the rows whose ``key`` columns match a row of ``new``, then ``new``
    (a rerun of some rungs or cases replaces their records and keeps the others)."""
    key = list(key)
    keep = ~old.set_index(key).index.isin(new.set_index(key).index)
    return pd.concat([old[keep], new], ignore_index=True)


def ladder_series(table: pd.DataFrame) -> pd.Series:
    """Each ladder row's series: its ``series`` column, else its correction (older tables)."""
    if "series" in table:
        return table["series"].fillna(table["correction"])
    return table["correction"]


def convergence_order(table: pd.DataFrame, column: str) -> dict[str, float]:
    """Observed order: slope of log|error| against log h per series (least squares)."""
    out = {}
    for corr, grp in table.groupby(ladder_series(table)):
        err = np.abs(grp[column].to_numpy())
        ok = err > 0
        if ok.sum() >= 2:
            out[corr] = float(np.polyfit(np.log(grp.h_m[ok]), np.log(err[ok]), 1)[0])
    return out


def monotone_over_last(table: pd.DataFrame, column: str, rungs: int = 3) -> dict[str, bool]:
    """Whether |error| decreases strictly over the ``rungs`` finest rungs, per series."""
    out = {}
    table = table.sort_values("h_m", ascending=False)
    for corr, grp in table.groupby(ladder_series(table)):
        err = np.abs(grp[column].to_numpy())[-rungs:]
        out[corr] = bool(err.size == rungs and np.all(np.diff(err) < 0))
    return out


# ---------------------------------------------------------------- stability stress map

#: base point of the stress runs: coarse, so that one run takes seconds
STRESS_BASE = {
    "wedge2d": {"spacing": 0.02, "velocity": 3.0},
    "flat_plate2d": {"b_over_s": 10, "speed": math.hypot(13.35, 1.77)},
}
#: Smiley run 4's sink ratio vz/vx, kept when the plate's impact speed is varied, so
#: that the flow is self-similar and a run covers the same travel in particle spacings
PLATE_SINK_RATIO = 1.77 / 13.35
STRESS_CFL = (0.1, 0.3, 0.6, 1.0, 1.5)          # CFL axis of the c0/u_max map
STRESS_CFL_SWEEPS = (0.2, 0.6, 1.0)             # CFL axis of the other maps
STRESS_C0_FACTOR = (3.0, 6.0, 10.0, 20.0, 40.0)
STRESS_ALPHA = (0.0, 0.02, 0.05, 0.1, 0.2)
STRESS_WEDGE_SPEED = (1.0, 3.0, 10.0, 20.0, 30.0)
STRESS_PLATE_SPEED = (5.0, 13.47, 30.0, 60.0)
STRESS_SPACING = (0.03, 0.02, 0.015)
#: samples per run (the sample period is never shorter than the acoustic time step)
STRESS_SAMPLES = 100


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


def stress_cases(corrections=CORRECTIONS) -> list[StressCase]:
    """The stress map, per correction: maps of the CFL number against c0/u_max, α,
    impact speed and resolution for the wedge, and against impact speed for the plate;
    the settings not on a map keep the base point (STRESS_BASE, c0/u_max = 10, α = 0.1)."""
    cases = []
    w, pl = STRESS_BASE["wedge2d"], STRESS_BASE["flat_plate2d"]
    for corr in corrections:
        wedge = dict(scene="wedge2d", correction=corr, speed=w["velocity"],
                     resolution=w["spacing"])
        cases += [StressCase(**wedge, sweep="c0_factor", cfl=c, c0_factor=f)
                  for f in STRESS_C0_FACTOR for c in STRESS_CFL]
        for c in STRESS_CFL_SWEEPS:
            cases += [StressCase(**wedge, sweep="alpha", cfl=c, alpha=a) for a in STRESS_ALPHA]
            cases += [StressCase(**{**wedge, "speed": v}, sweep="speed", cfl=c)
                      for v in STRESS_WEDGE_SPEED]
            cases += [StressCase(**{**wedge, "resolution": s}, sweep="resolution", cfl=c)
                      for s in STRESS_SPACING]
            cases += [StressCase(scene="flat_plate2d", correction=corr, sweep="speed", cfl=c,
                                 speed=v, resolution=pl["b_over_s"])
                      for v in STRESS_PLATE_SPEED]
    return cases


def stress_settings(case: StressCase) -> dict:
    """The ``sphstudy.run`` keyword settings of a stress case."""
    s = {"correction": case.correction, "cfl": case.cfl, "c0_factor": case.c0_factor,
         "alpha": case.alpha, "progress": False}
    if case.scene == "wedge2d":
        s.update(spacing=case.resolution, velocity=case.speed, ratios="2")
    else:
        vx = case.speed / math.hypot(1.0, PLATE_SINK_RATIO)
        s.update(b_over_s=case.resolution, vx=vx, vz=vx * PLATE_SINK_RATIO, ratios="2")
    cfg = make_run_config(case.scene, dict(s))
    scene = build_scene(case.scene, cfg.params, cfg.solver)
    s["sample_rate"] = min(STRESS_SAMPLES / scene.end_time,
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


def stress_row(case: StressCase, *, threads: int) -> dict:
    """Run one stress case and classify it.

    stable : the run reached its end and no output variable holds NaN outside dry
    gauge intervals.  unstable : the engine stopped it (:class:`SimulationDiverged`);
    the row keeps its criterion, step, time (s) and worst particles.  A finished run
    with NaN in its output would be classified ``nan_in_output`` (a defect of the
    engine's detection, which the map must never show).  Stable wedge runs also get
    their force L2 and P2 peak errors: stable is not the same as accurate.
    """
    row = {"case": case.case_id, **asdict(case)}
    settings = stress_settings(case)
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


def stability_table(cases, *, threads: int, echo=None) -> pd.DataFrame:
    """:func:`stress_row` of every case, in order (``echo`` as in cost_vs_error_table)."""
    rows = []
    for k, case in enumerate(cases):
        rows.append(stress_row(case, threads=threads))
        if echo is not None:
            r = rows[-1]
            echo(f"[{k + 1}/{len(cases)}] {r['case']}: {r['status']} {r['criterion']} "
                 f"(step {r['step']}, t = {r['time_s']:.4g} s, {r['wall_s']:.1f} s)")
    return pd.DataFrame(rows)


def stability_summary(table: pd.DataFrame) -> pd.DataFrame:
    """Runs per correction × status × criterion."""
    return (table.fillna({"criterion": ""}).groupby(["correction", "status", "criterion"])
            .size().rename("runs").reset_index())


def write_cost_vs_error(spacings, corrections, hydrostatic_resolutions, dam_break_resolutions,
                        *, threads: int, table_out, plot_out, hydrostatic_out,
                        dam_break_out) -> None:
    """Run the wedge, still-tank and dam-break ladders; write their CSV tables and the
    wedge's log–log plot (atomically)."""
    from .report import plot_cost_vs_error
    table = cost_vs_error_table(spacings, corrections, threads=threads, echo=print)
    still = hydrostatic_table(hydrostatic_resolutions, corrections, threads=threads, echo=print)
    surge = dam_break_table(dam_break_resolutions, corrections, threads=threads, echo=print)
    for frame, out in ((table, table_out), (still, hydrostatic_out), (surge, dam_break_out)):
        with atomic_output(out) as tmp:
            frame.to_csv(tmp, index=False)
    plot_cost_vs_error(table, plot_out)


def write_stability(corrections, *, threads: int, table_out, plot_out) -> None:
    """Run the stress map and write its CSV table and map plot (atomically).

    Raises RuntimeError (after writing nothing) if a finished run holds NaN outside
    dry gauge intervals: the engine's detection would have missed a failure.
    """
    from .report import plot_stability_map
    table = stability_table(stress_cases(corrections), threads=threads, echo=print)
    missed = table[table.status == "nan_in_output"]
    if len(missed):
        raise RuntimeError(f"runs finished with NaN in their output: {list(missed.case)}")
    with atomic_output(table_out) as tmp:
        table.to_csv(tmp, index=False)
    plot_stability_map(table, plot_out)


__all__ = ["CORRECTIONS", "StressCase", "convergence_order", "cost_vs_error_row",
           "cost_vs_error_table", "dam_break_row", "dam_break_table", "hydrostatic_row",
           "hydrostatic_table", "ideal_gauge_error", "ladder_series", "monotone_over_last",
           "nan_outside_dry", "replace_rows", "series_name", "spread_summary",
           "stability_summary", "stability_table", "stress_cases", "stress_row",
           "stress_settings", "wedge_root_row", "wedge_scene_check", "wedge_spread_table",
           "write_cost_vs_error", "write_stability"]
