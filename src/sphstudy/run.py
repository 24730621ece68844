"""Run a scene: the Python outer loop over sample times around the numba time loop.

It schedules the stops (samples, snapshots, checkpoints) and records what each stop
takes; the layout of the result is :func:`sphstudy.output.run_dataset`'s."""

from __future__ import annotations

import logging
import time as _time
from pathlib import Path

import numpy as np
import xarray as xr
from tqdm.auto import tqdm

from .checkpoint import load_checkpoint, restore_simulation, save_checkpoint
from .config import RunConfig, check_fits_memory, make_run_config
from .diagnostics import SimulationDiverged, sample_diagnostics
from .fields import ConfigError
from .output import run_dataset, write_netcdf
from .scenes import build_scene
from .solver import Simulation, acoustic_time_step, set_threads

_log = logging.getLogger(__name__)
#: progress lines per run at INFO (one every 1/PROGRESS_LINES of the samples)
PROGRESS_LINES = 20


def check_sample_rate(rate: float, dt_acoustic: float) -> None:
    """Refuse a sample rate (Hz) whose period is below the acoustic time step (s).

    Samples land exactly on their times, so a faster rate would only shorten
    steps: the samples would not resolve anything the time step does not.
    """
    if 1.0 / rate < dt_acoustic:
        raise ConfigError(f"field 'sample_rate' = {rate!r}: above what the time step "
                          f"resolves (acoustic dt = {dt_acoustic:.3g} s); must be <= "
                          f"{1.0 / dt_acoustic:.4g} Hz")


def sample_times(end_time: float, rate: float) -> np.ndarray:
    """Uniform sample times k/rate, k = 0 … ⌈end_time·rate⌉ (s).

    The record ends on the first sample at or after ``end_time``, so the series
    stay uniformly sampled (the filters need it) and cover the requested time.
    """
    n = int(np.ceil(end_time * rate - 1e-9))
    return np.arange(n + 1) / rate


def snapshot_times(end_time: float, interval: float) -> np.ndarray:
    """Snapshot times interval, 2·interval, … and always ``end_time`` (s)."""
    if interval <= 0.0:
        return np.array([end_time])
    t = np.arange(1, int(np.floor(end_time / interval + 1e-9)) + 1) * interval
    return t if t.size and t[-1] >= end_time - 1e-12 else np.append(t, end_time)


def stop_times(times: np.ndarray, snaps: np.ndarray, *, tol: float = 1e-12) -> np.ndarray:
    """The times (s) a run stops at: the samples after t = 0 and the snapshots, in order.

    A snapshot within ``tol`` of a sample is taken at the sample: k·interval and
    j/rate can differ in the last bit where they are equal in exact arithmetic, and
    two stops that close would record that sample twice.
    """
    i = np.clip(np.searchsorted(times, snaps), 1, times.size - 1)
    nearest = np.where(snaps - times[i - 1] < times[i] - snaps, times[i - 1], times[i])
    return np.union1d(times[1:], np.where(np.abs(nearest - snaps) <= tol, nearest, snaps))


def _snapshot(sim: Simulation) -> dict[str, np.ndarray]:
    """The fluid particles in id order and the wall and body particles in scene order
    (their pressure and density are the wall state extrapolated from the fluid)."""
    f, b = sim.fluid, sim.boundary
    return {"position": sim.by_id(f.pos).astype(np.float32),
            "velocity": sim.by_id(f.vel).astype(np.float32),
            "pressure": sim.by_id(f.p).astype(np.float32),
            "density": sim.by_id(f.rho).astype(np.float32),
            "boundary_position": b.pos.astype(np.float32),
            "boundary_velocity": b.vel.astype(np.float32),
            "boundary_pressure": b.p.astype(np.float32),
            "boundary_density": b.rho.astype(np.float32)}


def run(config: RunConfig | str, *, progress: bool | None = None,
        checkpoint: str | None = None, checkpoint_wall: float = 600.0,
        checkpoint_sim: float | None = None, resume: bool = False,
        frames: int | None = None, partial: str | Path | None = None,
        **overrides) -> xr.Dataset:
    """Run one simulation and return its results.

    Parameters
    ----------
    config : RunConfig or str
        A validated config, or a scene name whose parameters and solver
        settings are given as keyword ``overrides`` (e.g. ``spacing=0.01``).
    progress : bool, optional
        Show the tqdm progress bar; default from ``config.solver.progress``.
    checkpoint : str, optional
        File (``.npz``) for checkpoints of the complete run state, written
        atomically at a sample time once ``checkpoint_wall`` seconds of wall
        time or ``checkpoint_sim`` seconds of simulated time have passed since
        the last one.  Not part of the result.
    frames : int, optional
        Where ``snapshot_interval`` is 0 (the default: the final state only), take this
        many snapshots evenly spaced over the run instead (the CLI's ``--vtk`` asks for
        20).
    partial : str or Path, optional
        A netCDF file (``FILE.partial.nc``, see :func:`~sphstudy.output.partial_path`) that
        holds the result so far, in the final layout: rewritten atomically at each of the
        progress lines (about ``PROGRESS_LINES`` per run) and each snapshot, so it opens
        with xarray at any moment.  The caller removes it once the result is written; a
        run that diverges removes it, one that is killed leaves it behind.
    resume : bool
        Continue from ``checkpoint`` if it exists (bit for bit as if the run had
        not stopped, with the same thread count); a missing file starts afresh,
        an unusable one raises :class:`~sphstudy.checkpoint.CheckpointError`.

    Returns
    -------
    xarray.Dataset
        Diagnostics on ``time`` (s), particle snapshots on ``snapshot_time``
        (s) × ``particle`` × ``axis``, run attributes; SI units in attrs.

    Raises
    ------
    ConfigError
        invalid input, or a scene whose estimated particles do not fit in this machine's
        memory (:func:`~sphstudy.config.check_fits_memory`), before anything is allocated.
    SimulationDiverged
        a stability criterion failed (nothing is returned).
    """
    if isinstance(config, str):
        config = make_run_config(config, overrides)
    elif overrides:
        raise TypeError("overrides are only accepted with a scene name")
    cfg = config.solver
    check_fits_memory(config)
    threads = set_threads(cfg.threads)
    scene = build_scene(config.scene, config.params, cfg)
    end_time = cfg.end_time if cfg.end_time is not None else scene.end_time
    rate = cfg.sample_rate if cfg.sample_rate is not None else scene.sample_rate
    rate *= 1.0 + cfg.sample_rate_shift
    check_sample_rate(rate, acoustic_time_step(cfg, scene))
    times = sample_times(end_time, rate)
    end_time = float(times[-1])
    interval = cfg.snapshot_interval
    if frames and interval == 0.0:
        interval = end_time / frames
    snaps = snapshot_times(end_time, interval)
    targets = stop_times(times, snaps)
    wall0 = _time.perf_counter()
    sim = Simulation(scene, cfg)
    log = _RunLog()
    log.sample(sim, cfg)
    first, wall_before = 0, 0.0
    if resume and checkpoint is not None and Path(checkpoint).exists():
        header, arrays, recorded = load_checkpoint(checkpoint, config_json=config.to_json())
        restore_simulation(sim, header, arrays)
        log = _RunLog.from_arrays(recorded)
        first, wall_before = int(header["meta"]["next_target"]), float(header["meta"]["wall_s"])
        sim.loop_time = float(header["meta"].get("loop_s", 0.0))
    last_ckpt_wall, last_ckpt_t = _time.perf_counter(), sim.t
    _log.info("%s: %d fluid and %d boundary particles, h = %.4g m, %d threads, to t = %.4g s "
              "with %d samples at %.6g Hz%s", scene.name, scene.n_fluid, scene.n_boundary,
              sim.h, threads, end_time, times.size, rate,
              f", resumed at t = {sim.t:.4g} s" if first else "")
    every = max(1, (times.size - 1) // PROGRESS_LINES)
    watch = _Progress(sim, end_time)
    show = cfg.progress if progress is None else progress
    with tqdm(total=float(end_time), initial=float(sim.t), disable=not show, unit="s",
              unit_scale=False,
              bar_format="{l_bar}{bar}| {n:.4g}/{total:.4g} s [{elapsed}<{remaining}{postfix}]",
              desc=f"{scene.name} N={scene.n_fluid}") as bar:
        for k in range(first, targets.size):
            t = targets[k]
            try:
                steps = sim.advance_to(t)
            except SimulationDiverged:
                # a diverged run has no result: what it streamed so far goes with it (a
                # killed run cannot clean up, and leaves its partial file behind)
                if partial is not None:
                    Path(partial).unlink(missing_ok=True)
                raise
            stream = False
            if np.any(np.isclose(times, t, rtol=0, atol=1e-12)):
                log.sample(sim, cfg)
                if len(log.records) % every == 0 or k + 1 == targets.size:
                    watch.report(sim)
                    stream = True
            if np.any(np.isclose(snaps, t, rtol=0, atol=1e-12)):
                log.snapshots.append(_snapshot(sim))
                stream = True
            if partial is not None and stream and k + 1 < targets.size:
                write_netcdf(run_dataset(
                    config, scene, sim, times=times[:len(log.records)], records=log.records,
                    loads=log.loads, snapshot_times=snaps[:len(log.snapshots)],
                    snapshots=log.snapshots, threads=threads,
                    wall_time=wall_before + _time.perf_counter() - wall0),
                    partial, compress=False)
            bar.update(float(t) - bar.n)
            bar.set_postfix(steps=sim.steps, last=steps, refresh=False)
            now = _time.perf_counter()
            due = (now - last_ckpt_wall >= checkpoint_wall
                   or (checkpoint_sim is not None and sim.t - last_ckpt_t >= checkpoint_sim))
            if checkpoint is not None and due and k + 1 < targets.size:
                save_checkpoint(checkpoint, sim, config_json=config.to_json(),
                                recorded=log.to_arrays(),
                                meta={"next_target": k + 1, "loop_s": sim.loop_time,
                                      "wall_s": wall_before + now - wall0})
                last_ckpt_wall, last_ckpt_t = _time.perf_counter(), sim.t
    wall = wall_before + _time.perf_counter() - wall0
    return run_dataset(config, scene, sim, times=times, records=log.records, loads=log.loads,
                       snapshot_times=snaps, snapshots=log.snapshots, wall_time=wall,
                       threads=threads)


class _Progress:
    """INFO lines of a running simulation: sim time, dt, steps, throughput and ETA."""

    def __init__(self, sim: Simulation, end_time: float):
        self.t0, self.steps0, self.wall0 = sim.t, sim.steps, _time.perf_counter()
        self.end_time = end_time
        self.n = sim.scene.n_fluid

    def report(self, sim: Simulation) -> None:
        wall = _time.perf_counter() - self.wall0
        done = (sim.t - self.t0) / max(self.end_time - self.t0, 1e-300)
        rate = self.n * (sim.steps - self.steps0) / max(wall, 1e-9)
        eta = wall * (1.0 - done) / done if done > 0 else float("nan")
        _log.info("t = %.5g s (%3.0f %%), dt = %.3g s, %d steps, %.3g M particle-steps/s, "
                  "%.0f s elapsed, ETA %.0f s", sim.t, 100.0 * sim.t / self.end_time, sim.dt,
                  sim.steps, rate / 1e6, wall, eta)


class _RunLog:
    """What a run has recorded so far: diagnostics, loads and snapshots, as lists of dicts."""

    def __init__(self):
        self.records, self.loads, self.snapshots = [], [], []

    def sample(self, sim: Simulation, cfg) -> None:
        self.records.append(sample_diagnostics(sim))
        self.loads.append(sample_loads(sim, cfg))

    def to_arrays(self) -> dict[str, np.ndarray]:
        """Stacked arrays (prefix records./loads./snap.) for a checkpoint."""
        out = {}
        for prefix, rows in (("records", self.records), ("loads", self.loads),
                             ("snap", self.snapshots)):
            out[f"{prefix}"] = np.array(len(rows))
            for key in (rows[0] if rows else {}):
                out[f"{prefix}.{key}"] = np.stack([np.asarray(r[key]) for r in rows])
        return out

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray]) -> "_RunLog":
        log = cls()
        for prefix, rows in (("records", log.records), ("loads", log.loads),
                             ("snap", log.snapshots)):
            keys = [k[len(prefix) + 1:] for k in arrays if k.startswith(prefix + ".")]
            for i in range(int(arrays[prefix])):
                row = {key: arrays[f"{prefix}.{key}"][i] for key in keys}
                if prefix == "records":
                    row = {key: value.item() if value.ndim == 0 else value
                           for key, value in row.items()}
                rows.append(row)
        return log


def sample_loads(sim: Simulation, cfg) -> dict[str, np.ndarray]:
    """Gauge pressures and kernel sums, gauge positions, contact pressures, body state."""
    p, s = sim.gauge_pressures(dry_sum=cfg.gauge_dry_sum, walls=cfg.gauge_walls)
    bd = sim.bodies
    return {"p_gauge": p, "kernel_sum": s, "gauge_position": sim.gauge_positions(),
            "p_contact": sim.contact_pressures(), "body_force": bd.force.copy(),
            "body_moment": bd.moment.copy(), "body_position": bd.pos.copy(),
            "body_velocity": bd.vel.copy(), "body_angle": bd.angle.copy()}
