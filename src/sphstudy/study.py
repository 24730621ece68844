"""Parameter studies: the sweep table, one run per (scene, resolution, correction), filtering,
aggregation into one dataset per scene, and the peak table.

The gauge ratio Π is not a sweep axis of solver runs: gauges are passive, so
every run evaluates all Π of the study at once (its ``ratio`` dimension) and
the per-Π work happens here, vectorised.  Nothing here knows about Snakemake;
the workflow calls these functions through thin adapters.
"""

from __future__ import annotations

import json
import re
import sys
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from .config import ConfigError, RunConfig, make_run_config
from .filters import CFC_CLASSES, butterworth_filter, cfc_filter, sample_rate_of
from ._version import __version__
from .accuracy import ideal_gauge_reading, reference_band
from .output import atomic_output, partial_path, scene_params, study_scene_params, write_netcdf
from .scenes import SCENES, build_scene, get_scene, import_scene_module, load_scene_file

_FILTER = re.compile(r"^(raw|cfc(\d+)|butter(\d+(?:\.\d+)?))$")


def replicate_shift(k: int) -> float:
    """Relative sample-rate change of a study's k-th run of one configuration
    (``sample_rate_shift``): k × 5e-4 (at 20 kHz: 20 000, 20 010, 20 020 Hz, …; the
    perturbed runs of docs/accuracy.md are 20 000, 19 990 and 20 010 Hz).  The steps are
    cut at the sample times, so each shift perturbs the run by fractions of a time step.
    The rate only rises, so a filter the first run's rate allows (SAE J211-1 wants at
    least 10 × the CFC) holds for every replicate."""
    return 5e-4 * max(int(k), 0)


@dataclass(frozen=True, kw_only=True)
class StudyRun:
    """One solver run of a study: scene, resolution value, correction, the replicate (the
    k-th of the configuration's runs perturbed by :func:`replicate_shift`) and its file
    stem."""

    scene: str
    resolution: float
    correction: str
    replicate: int = 0

    @property
    def run_id(self) -> str:
        """File stem, e.g. ``spacing0.006_rusanov``, ``b_over_s50_none`` or, for a
        replicate k > 0, ``spacing0.006_rusanov_r2``."""
        stem = f"{get_scene(self.scene).RESOLUTION}{self.resolution:g}_{self.correction}"
        return f"{stem}_r{self.replicate}" if self.replicate else stem


def parse_filter(name: str) -> tuple[str, float]:
    """('raw', 0), ('cfc', CFC class in Hz) or ('butter', cutoff in Hz) from a filter name."""
    m = _FILTER.match(str(name))
    if m is None:
        raise ConfigError(f"field 'filters' = {name!r}: must be raw, cfcN (N one of "
                          f"{', '.join(map(str, CFC_CLASSES))}) or butterF (cutoff F in Hz)")
    if m.group(2):
        cfc = int(m.group(2))
        if cfc not in CFC_CLASSES:
            raise ConfigError(f"field 'filters' = {name!r}: CFC must be one of "
                              f"{', '.join(map(str, CFC_CLASSES))}")
        return "cfc", float(cfc)
    if m.group(3):
        return "butter", float(m.group(3))
    return "raw", 0.0


def import_study_scenes(study: dict) -> None:
    """Make the study's scenes known in this process: import its ``scene_modules`` (modules
    or ``.py`` files that register scenes with :func:`sphstudy.scenes.register`) and read
    the scene files of entries with a ``file`` (registered under the entry's name)."""
    for name in study.get("scene_modules", []):
        import_scene_module(str(name))
    for name, entry in study.get("scenes", {}).items():
        if isinstance(entry, dict) and entry.get("file"):
            try:
                load_scene_file(str(entry["file"]), name=str(name))
            except ConfigError as exc:
                raise ConfigError(f"study scene {name!r}: {exc}") from None


def study_runs(study: dict) -> list[StudyRun]:
    """The solver runs of ``study`` (scene × resolution × correction × the scene's
    ``replicates``, default 1), in a stable order.

    Imports the study's ``scene_modules`` first (every entry point of a study job passes
    through here)."""
    import_study_scenes(study)
    return [StudyRun(scene=scene, resolution=float(res), correction=corr, replicate=k)
            for scene, spec_ in study["scenes"].items()
            for res in spec_["resolutions"] for corr in study["corrections"]
            for k in range(int(spec_.get("replicates", 1)))]


def study_run_by_id(study: dict, scene: str, run_id: str) -> StudyRun:
    """The run of ``study`` with this scene and file stem (KeyError if there is none)."""
    for run in study_runs(study):
        if run.scene == scene and run.run_id == run_id:
            return run
    raise KeyError(f"no run {run_id!r} of scene {scene!r} in the study")


def run_config(study: dict, run: StudyRun, *, threads: int | None = None) -> RunConfig:
    """Validated config of one study run (raises :class:`ConfigError` naming the key)."""
    scene_spec = study["scenes"][run.scene]
    overrides = {**scene_spec.get("params", {}),
                 get_scene(run.scene).RESOLUTION: run.resolution,
                 "correction": run.correction,
                 "ratios": tuple(float(r) for r in study["ratios"]),
                 "progress": False}
    if run.replicate:
        overrides["sample_rate_shift"] = replicate_shift(run.replicate)
    if threads is not None:
        overrides["threads"] = threads
    try:
        return make_run_config(run.scene, overrides)
    except ConfigError as exc:
        raise ConfigError(f"study scene {run.scene!r}: {exc}") from None


def check_study(study: dict) -> list[StudyRun]:
    """Check everything a study needs before any job starts; returns its runs.

    Study structure (keys, types) is the workflow schema's job; this checks the
    physics: known scenes, a non-empty Π list with Π ≥ 1, known corrections
    and filters, and every run's full config through :mod:`sphstudy.config`.
    """
    import_study_scenes(study)
    for scene in study["scenes"]:
        if scene not in SCENES:
            raise ConfigError(f"field 'scenes' has {scene!r}: must be one of "
                              f"{', '.join(sorted(SCENES))}")
    ratios = study.get("ratios") or []
    if not ratios:
        raise ConfigError("field 'ratios' is empty: give at least one gauge ratio Π >= 1")
    if any(float(r) < 1.0 for r in ratios):
        raise ConfigError(f"field 'ratios' = {ratios!r}: every Π must be >= 1")
    for name in study["filters"]:
        parse_filter(name)
    for scene, spec_ in study["scenes"].items():
        k = spec_.get("replicates", 1)
        if isinstance(k, bool) or not isinstance(k, int) or not 1 <= k <= 20:
            raise ConfigError(f"field 'scenes.{scene}.replicates' = {k!r}: must be a whole "
                              f"number of runs per configuration, 1 to 20")
    runs = study_runs(study)
    for run in runs:
        run_config(study, run)
    return runs


def simulate(study: dict, run: StudyRun, *, out: str | Path, threads: int,
             checkpoint_every: float = 600.0) -> Path:
    """Run one study run with exactly ``threads`` numba threads and write its netCDF file.

    While it runs, the complete state is checkpointed every ``checkpoint_every``
    wall seconds to ``<out>.ckpt.npz``; a run that was killed resumes from there
    (bit for bit) when started again.  While it runs, ``<out stem>.partial.nc`` holds the
    result so far (:func:`sphstudy.run.run`'s ``partial``).  The checkpoint and the partial
    file are removed once the run file is written.
    """
    from .run import run as run_scene

    out = Path(out)
    checkpoint = out.with_name(out.name + ".ckpt.npz")
    if checkpoint.exists():
        print(f"resuming from checkpoint {checkpoint}", file=sys.stderr)
    ds = run_scene(run_config(study, run, threads=threads), checkpoint=str(checkpoint),
                   checkpoint_wall=checkpoint_every, resume=True, partial=partial_path(out))
    path = write_netcdf(ds, out)
    checkpoint.unlink(missing_ok=True)
    partial_path(out).unlink(missing_ok=True)
    return path


def _apply_filter(values: np.ndarray, name: str, rate: float) -> np.ndarray:
    kind, freq = parse_filter(name)
    if kind == "cfc":
        return cfc_filter(values, cfc=freq, sample_rate=rate)
    if kind == "butter":
        return butterworth_filter(values, cutoff=freq, sample_rate=rate)
    return np.array(values, dtype=float)


def filter_run(run_file: str | Path, *, resolution: float, filters: list[str],
               out: str | Path, replicate: int = 0) -> Path:
    """Gauge and contact pressures of one run, raw and filtered, on a ``filter`` axis.

    The result carries ``resolution`` and ``correction`` as length-1 dimensions
    so that the runs of a scene combine by coordinates; Pa throughout.  ``replicate``
    (the run's index among the configuration's perturbed runs) and the sample rate (Hz)
    go to its attributes for the peak table.
    """
    with xr.open_dataset(run_file) as ds:
        t = ds.time.values
        rate = sample_rate_of(t)
        scene = get_scene(ds.attrs["scene"])
        res_name = scene.RESOLUTION
        data = {}
        for var in ("p_gauge", "p_contact"):
            raw = ds[var].values
            stacked = np.stack([_apply_filter(raw, f, rate) for f in filters])
            data[var] = (("filter", *ds[var].dims), stacked, dict(ds[var].attrs))
        # the geometry and the body's load and motion travel with the pressures: the
        # slamming force is the wedge's headline quantity
        for var in ("kernel_sum", "segment_area", "segment_center", "gauge_position",
                    "body_force", "body_position"):
            data[var] = ds[var]
        out_ds = xr.Dataset(data, coords={"filter": list(filters), "time": ds.time,
                                          "ratio": ds.ratio, "gauge": ds.gauge,
                                          "segment": ds.segment, "body": ds.body,
                                          "axis": ds.axis})
        out_ds = out_ds.expand_dims(resolution=[float(resolution)],
                                    correction=np.array([ds.attrs["correction"]], object))
        out_ds["resolution"].attrs.update(units=scene.resolution_units,
                                          long_name=f"resolution parameter {res_name}")
        out_ds["wall_time"] = (("resolution", "correction"), [[ds.attrs["wall_time_s"]]],
                               {"units": "s", "long_name": "solver wall time"})
        out_ds["n_fluid"] = (("resolution", "correction"), [[ds.attrs["n_fluid"]]],
                             {"units": "1", "long_name": "fluid particles"})
        out_ds["h"] = (("resolution", "correction"), [[ds.attrs["h"]]],
                       {"units": "m", "long_name": "smoothing length h (gauge hg = ratio h)"})
        params = scene_params(ds)
        params.pop(res_name, None)        # differs between runs; it is the resolution axis
        out_ds.attrs.update(scene=ds.attrs["scene"], scene_params=json.dumps(params,
                                                                             sort_keys=True),
                            replicate=int(replicate), sample_rate_Hz=float(rate))
        out_ds = out_ds.load()
    out_ds["filter"].attrs["long_name"] = "low-pass filter (raw: none; cfcN: SAE J211-1)"
    out_ds["correction"].attrs["long_name"] = "pressure correction"
    return write_netcdf(out_ds, out)


def aggregate(files: list[str | Path], *, out: str | Path, history: str) -> Path:
    """Combine the filtered runs of one scene into ``study.nc`` (lazily, with dask).

    Dimensions resolution × correction × filter × ratio × gauge × time (gauge
    pressures) and × segment × time (contact pressures); CF attributes; the
    study config in ``history``.
    """
    ds = xr.open_mfdataset([str(f) for f in files], combine="by_coords",
                           data_vars="minimal", coords="minimal", compat="override",
                           join="outer", combine_attrs="drop_conflicts")
    for name in ds.variables:          # the first file's string widths must not truncate
        if ds[name].dtype.kind in "UO":
            ds[name].encoding.pop("dtype", None)
    ds.attrs.update(Conventions="CF-1.8", title=f"sphstudy parameter study, scene "
                    f"{ds.attrs.get('scene', '?')}", history=history)
    ds["p_gauge"].attrs.update(units="Pa", long_name="gauge pressure relative to p0 "
                               "(NaN while dry)")
    ds["p_contact"].attrs.update(units="Pa", long_name="contact normal force over contact area")
    try:
        return write_netcdf(ds.load(), out)
    finally:
        ds.close()


def _peak_rows(p: np.ndarray, t: np.ndarray, window: float):
    """Peak value, its time and the mean over ``window`` s after it, per leading index."""
    flat = p.reshape(-1, p.shape[-1])
    rows = []
    for series in flat:
        if not np.any(np.isfinite(series)):
            rows.append((np.nan, np.nan, np.nan))
            continue
        k = int(np.nanargmax(series))
        after = series[(t > t[k]) & (t <= t[k] + window)]
        rows.append((series[k], t[k], np.nanmean(after) if np.any(np.isfinite(after))
                     else np.nan))
    return rows


def peak_table(ds: xr.Dataset, *, post_window: float, cache: dict | None = None
               ) -> pd.DataFrame:
    """Peak pressure (Pa), its time (s) and the post-peak mean (Pa) over ``post_window`` s.

    One row per resolution, correction, filter and gauge × Π (method 'gauge')
    or contact panel (method 'contact', ratio NaN), with the scene's reference peak and
    the ideal-gauge reading where a theory gives them (:func:`_reference_columns`).
    ``cache`` (a dict kept across calls) holds the ideal readings already computed, which
    the replicates of a configuration share.
    """
    t = ds.time.values
    frames = []
    g = ds["p_gauge"].transpose("resolution", "correction", "filter", "ratio", "gauge", "time")
    idx = pd.MultiIndex.from_product([g[d].values for d in g.dims[:-1]], names=g.dims[:-1])
    df = pd.DataFrame(_peak_rows(g.values, t, post_window), index=idx,
                      columns=["peak_pressure_Pa", "peak_time_s", "post_peak_mean_Pa"])
    frames.append(df.reset_index().assign(method="gauge"))
    c = ds["p_contact"].transpose("resolution", "correction", "filter", "segment", "time")
    idx = pd.MultiIndex.from_product([c[d].values for d in c.dims[:-1]], names=c.dims[:-1])
    df = pd.DataFrame(_peak_rows(c.values, t, post_window), index=idx,
                      columns=["peak_pressure_Pa", "peak_time_s", "post_peak_mean_Pa"])
    frames.append(df.reset_index().rename(columns={"segment": "gauge"})
                  .assign(method="contact", ratio=np.nan))
    out = pd.concat(frames, ignore_index=True)
    scene = ds.attrs.get("scene", "")
    out.insert(0, "scene", scene)
    out["replicate"] = int(ds.attrs.get("replicate", 0))
    out["sample_rate_Hz"] = float(ds.attrs.get("sample_rate_Hz", sample_rate_of(t)))
    _reference_columns(out, ds, scene, {} if cache is None else cache)
    cols = ["scene", "resolution", "correction", "method", "gauge", "ratio", "filter",
            "peak_pressure_Pa", "peak_time_s", "post_peak_mean_Pa", "reference_Pa",
            "peak_error", "reference", "ideal_gauge_Pa", "ideal_gauge_error", "replicate",
            "sample_rate_Hz"]
    return out[cols]


def _reference_columns(out: pd.DataFrame, ds: xr.Dataset, scene: str, cache: dict) -> None:
    """Add the scene's reference peak (the middle of its band, Pa), its label and each
    row's relative error against it, and for gauge rows what an ideal gauge of the same
    size reads in the exact flow (Pa, :func:`~sphstudy.accuracy.ideal_gauge_reading`) with
    the relative error against that."""
    params = study_scene_params(ds) if "scene_params" in ds.attrs else {}
    band = reference_band(scene, params) if params else None
    out["reference_Pa"] = 0.5 * (band[0] + band[1]) if band else np.nan
    out["reference"] = band[2] if band else ""
    out["peak_error"] = out.peak_pressure_Pa / out.reference_Pa - 1.0
    ideal = np.full(len(out), np.nan)
    if params and "h" in ds and "gauge_position" in ds:
        x0 = ds["gauge_position"].isel(time=0, axis=0)
        flow = json.dumps(params, sort_keys=True)
        for k, row in enumerate(out.itertuples()):
            if row.method != "gauge":
                continue
            sel = {"resolution": row.resolution, "correction": row.correction}
            x = float(x0.sel(gauge=row.gauge, **sel))
            hg = float(row.ratio * ds["h"].sel(**sel))
            key = (scene, flow, round(x, 12), round(hg, 12))
            if key not in cache:
                cache[key] = ideal_gauge_reading(scene, params, x=x, hg=hg)
            ideal[k] = cache[key]
    out["ideal_gauge_Pa"] = ideal
    out["ideal_gauge_error"] = out.peak_pressure_Pa / out.ideal_gauge_Pa - 1.0


def write_peaks(files: str | Path | list, *, post_window: float, out: str | Path) -> Path:
    """Write the peak table of a study dataset, or of a scene's filtered runs (every
    replicate of every configuration: one table row per run and gauge), as CSV, sorted
    by configuration and replicate."""
    files = [files] if isinstance(files, (str, Path)) else list(files)
    tables, cache = [], {}
    for f in files:
        with xr.open_dataset(f) as ds:
            tables.append(peak_table(ds, post_window=post_window, cache=cache))
    table = pd.concat(tables, ignore_index=True)
    table["_method"] = table.method.map({"gauge": 0, "contact": 1})
    table = (table.sort_values(["resolution", "correction", "_method", "gauge", "filter",
                                "ratio", "replicate"], kind="stable", na_position="last")
             .drop(columns="_method"))
    with atomic_output(out) as tmp:
        table.to_csv(tmp, index=False)
    return Path(out)


def peak_spread(peaks: pd.DataFrame) -> pd.DataFrame:
    """Mean, standard deviation (ddof 1; NaN for one run) and number of the replicates'
    peaks (Pa) per configuration, method, gauge, Π and filter of a peak table."""
    keys = [k for k in ("scene", "resolution", "correction", "method", "gauge", "ratio",
                        "filter") if k in peaks]
    g = peaks.groupby(keys, dropna=False, sort=False).peak_pressure_Pa
    out = g.agg(peak_mean_Pa="mean", peak_std_Pa="std", runs="count").reset_index()
    first = peaks.groupby(keys, dropna=False, sort=False).first().reset_index()
    for col in ("reference_Pa", "ideal_gauge_Pa"):
        if col in first:
            out[col] = first[col].values
    return out


def history_text(study: dict) -> str:
    """netCDF ``history`` line: what made the dataset and with which study config."""
    return f"sphstudy {__version__} study; config: {json.dumps(study, sort_keys=True)}"


def warm_up(study: dict, *, threads: int, scenes: list[str] | None = None,
            corrections: list[str] | None = None) -> list[str]:
    """Compile (or load) numba's disk cache for every kernel the study's runs use.

    Runs each (scene, correction) of the study for a few steps at its coarsest
    resolution, so the fan-out's parallel jobs only load the cache and never
    compile at the same time.  ``scenes`` and ``corrections``, if given, keep only
    those of the study (the workflow warms one pair per job).  Returns what was run,
    one line each.
    """
    from .run import run as run_scene
    from .solver import acoustic_time_step

    import_study_scenes(study)
    pairs = [(s, c) for s in study["scenes"] for c in study["corrections"]
             if (scenes is None or s in scenes) and (corrections is None or c in corrections)]
    if not pairs:
        raise ValueError(f"warm_up: no (scene, correction) of the study among scenes={scenes}, "
                         f"corrections={corrections}")
    done = []
    for scene, corr in pairs:
        key = get_scene(scene).RESOLUTION
        coarse = get_scene(scene).coarsest(study["scenes"][scene]["resolutions"])
        run = StudyRun(scene=scene, resolution=float(coarse), correction=corr)
        cfg = run_config(study, run, threads=threads)
        # a few steps and two samples: the run refuses a sample rate above the time
        # step's (a coarse still tank's step is ms long, an impact's µs)
        dt = acoustic_time_step(cfg.solver, build_scene(scene, cfg.params, cfg.solver))
        short = replace(cfg.solver, end_time=max(2e-4, 4.0 * dt),
                        sample_rate=min(1e4, 0.5 / dt), sample_rate_shift=0.0,
                        snapshot_interval=0.0)
        run_scene(RunConfig(scene=scene, params=cfg.params, solver=short))
        done.append(f"{scene} {key}={coarse:g} {corr}")
    return done


def benchmark_table(records: list[str | Path], runs: list[str | Path], *,
                    out: str | Path) -> Path:
    """CSV of every solver run: wall time (Snakemake benchmark), steps, particles, throughput.

    ``particle_steps_per_s`` counts fluid particle-steps per second of the
    solver's own wall time (compile and I/O excluded), ``loop_s`` the part of it inside the
    numba time loop; ``job_s`` is the whole
    job as Snakemake measured it.
    """
    rows = []
    for rec, path in zip(records, runs):
        bench = pd.read_csv(rec, sep="\t")
        with xr.open_dataset(path) as ds:
            a = ds.attrs
            rows.append({"scene": a["scene"], "run": Path(path).stem,
                         "correction": a["correction"], "spacing_m": a["spacing"],
                         "n_fluid": a["n_fluid"], "n_wall": a["n_wall"], "steps": a["steps"],
                         "threads": a["threads"], "solver_s": a["wall_time_s"],
                         "loop_s": a.get("loop_time_s", float("nan")),
                         "job_s": float(bench["s"].iloc[0]),
                         "max_rss_MB": float(bench["max_rss"].iloc[0]),
                         "particle_steps_per_s": a["n_fluid"] * a["steps"] / a["wall_time_s"]})
    with atomic_output(out) as tmp:
        pd.DataFrame(rows).to_csv(tmp, index=False)
    return Path(out)


def finest_resolution(study: dict, scene: str) -> float:
    """The finest resolution value of ``scene`` in ``study`` (the scene says which way)."""
    return get_scene(scene).finest(study["scenes"][scene]["resolutions"])
