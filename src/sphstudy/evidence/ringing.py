"""Where the wedge's pressure ringing comes from: the pressure on the face, at the gauges
and at points in the water, recorded at a high rate around the time the jet root passes
P2, and the figures that tell a tank mode, an echo and a source at the root apart.

:func:`face_record` steps a ``wedge2d`` run itself (:meth:`Simulation.advance_to`) and
records, every 1/rate s from ``t0`` to ``t1``: the extrapolated pressure of the body's
first particle layer along the face, the P2 gauge at Π = 1, 2, 4, the pressure at 1, 3
and 6 h from P2 along the face normal (moving with the body) and at three fixed points
in the tank.  :func:`ringing_summary` reduces it to a table row, :func:`plot_face_map`
draws the record as a space-time map (``python -m sphstudy.evidence.ringing OUT.png``
reruns the figure of docs/accuracy.md).
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np
from scipy import signal

from ..config import make_run_config
from ..numerics.gauges import gauge_pressure
from ..scenes import build_scene
from ..solver import Simulation, set_threads

#: below this the record is the impact's pulse, above it the ringing (Hz)
RING_CUTOFF = 1000.0
#: fixed points in the tank (m): under the keel, far out, near the surface beside the root
FIXED_POINTS = ((0.05, -0.15), (0.5, -0.3), (0.2, -0.05))
#: distances from the face along its normal at P2, in smoothing lengths
NORMAL_PROBES = (1.0, 3.0, 6.0)
RATIOS = (1.0, 2.0, 4.0)


def face_record(*, threads: int, t0: float = 0.004, t1: float = 0.0135, rate: float = 1e5,
                **overrides) -> dict:
    """The high-rate record of a ``wedge2d`` run with ``overrides`` (scene parameters and
    solver settings, e.g. ``correction``); times in s, pressures in Pa, positions in m.

    Returns a dict of arrays: ``t``; ``face`` (time × face particle) with ``face_s``, the
    particles' distance from the keel along the face; ``gauge`` (time × Π of
    :data:`RATIOS`) at P2; ``normal`` (time × :data:`NORMAL_PROBES`); ``fixed`` (time ×
    :data:`FIXED_POINTS`); and the scalars ``h``, ``spacing``, ``c0``, ``steps``,
    ``wall_s``, ``deadrise``, ``velocity`` and ``s2`` (P2's position along the face).
    """
    cfg = make_run_config("wedge2d", {"progress": False, **overrides})
    set_threads(threads)
    scene = build_scene(cfg.scene, cfg.params, cfg.solver)
    sim = Simulation(scene, cfg.solver)
    beta = math.radians(cfg.params.deadrise)
    along = np.array([math.cos(beta), math.sin(beta)])
    normal = np.array([math.sin(beta), -math.cos(beta)])        # out of the face, into water
    s2 = cfg.params.gauges[1]
    local = np.asarray(scene.bodies[0].local)
    s_face = local @ along
    first = np.flatnonzero((-(local @ normal) < scene.spacing) & (local[:, 0] > 0.0)
                           & (s_face < cfg.params.keel_to_chine))
    first = first[np.argsort(s_face[first])]
    members = scene.n_wall + first
    probes = np.array([s2 * along + k * sim.h * normal for k in NORMAL_PROBES])
    fixed = np.array(FIXED_POINTS, dtype=float)
    ratios = np.array([1.0])
    times = np.arange(t0, t1, 1.0 / rate)
    out = {k: [] for k in ("t", "face", "gauge", "normal", "fixed")}
    gp, gs = np.empty((1, len(probes) + len(fixed))), np.empty((1, len(probes) + len(fixed)))
    start = time.perf_counter()
    for t in times:
        sim.advance_to(float(t))
        f, b = sim.fluid, sim.boundary
        g, _ = sim.gauge_pressures(dry_sum=0.1)
        pts = np.vstack([probes + sim.bodies.pos[0], fixed])
        gauge_pressure(pts, np.full(len(pts), sim.h), ratios, f.pos, f.rho, f.mass, b.pos,
                       b.p, b.vol, b.wet, 0, sim.grid, sim.prm, 0.1, gp, gs)
        out["t"].append(sim.t)
        out["face"].append(b.p[members].copy())
        out["gauge"].append(g[[list(sim.ratios).index(r) for r in RATIOS], 1])
        out["normal"].append(gp[0, :len(probes)].copy())
        out["fixed"].append(gp[0, len(probes):].copy())
    rec = {k: np.array(v) for k, v in out.items()}
    rec.update(face_s=s_face[first], h=sim.h, spacing=scene.spacing, c0=sim.prm.c0,
               steps=sim.steps, wall_s=time.perf_counter() - start,
               deadrise=cfg.params.deadrise, velocity=cfg.params.velocity, s2=s2)
    return rec


def _split(x: np.ndarray, fs: float) -> tuple[np.ndarray, np.ndarray]:
    """(pulse, ringing): 4th-order Butterworth low and high pass at RING_CUTOFF, zero-phase."""
    x = np.nan_to_num(x)
    lo = signal.butter(4, RING_CUTOFF / (fs / 2), "low", output="sos")
    hi = signal.butter(4, RING_CUTOFF / (fs / 2), "high", output="sos")
    return signal.sosfiltfilt(lo, x), signal.sosfiltfilt(hi, x)


def _dominant(y: np.ndarray, fs: float) -> float:
    f, power = signal.periodogram(y * np.hanning(y.size), fs)
    keep = f > RING_CUTOFF
    return float(f[keep][np.argmax(power[keep])])


def face_speed(rec: dict, s_a: float, s_b: float, window: tuple[float, float]) -> float:
    """Speed (m/s) at which the face pressure's ringing runs from ``s_b`` down to ``s_a`` (m
    from the keel, s_a < s_b), from the lag of the cross-correlation maximum of the two
    particles' ringing within ``window`` (s), searched over 0 < lag ≤ 0.6 ms: a wave
    running towards the keel reaches s_a after s_b.  The ringing is nearly periodic
    (0.4–0.6 ms), so a search over both signs can pick the neighbouring crest; NaN where the
    normalised correlation is below 0.5."""
    t = rec["t"]
    fs = 1.0 / float(np.median(np.diff(t)))
    w = (t >= window[0]) & (t <= window[1])
    ka, kb = (int(np.argmin(np.abs(rec["face_s"] - s))) for s in (s_a, s_b))
    a, b = (_split(rec["face"][:, k], fs)[1][w] for k in (ka, kb))
    c = signal.correlate(a, b, "full")
    lags = signal.correlation_lags(a.size, b.size)
    near = (lags > 0) & (lags <= 0.6e-3 * fs)
    j = int(np.argmax(c[near]))
    rho = c[near][j] / math.sqrt(float((a * a).sum() * (b * b).sum()))
    lag = lags[near][j] / fs
    return (rec["face_s"][kb] - rec["face_s"][ka]) / lag if rho >= 0.5 else math.nan


def ringing_summary(rec: dict) -> dict:
    """A table row of a :func:`face_record`: within ±1.5 ms of the P2 Π = 2 gauge's pulse
    peak (its record below :data:`RING_CUTOFF`), the rms (Pa) and dominant frequency (Hz)
    of the ringing (the record above it) of the gauges, the normal probes and the fixed
    points, with the pulse's peak and the raw maximum (Pa); the speed at which the face's
    ringing runs towards the keel (m/s, :func:`face_speed` between 0.15 and 0.25 m over
    the 2 ms after the root passes P2) against c0; and the run's c0, steps and wall time."""
    t = rec["t"]
    fs = 1.0 / float(np.median(np.diff(t)))
    pulse, _ = _split(rec["gauge"][:, 1], fs)
    k = int(np.argmax(pulse))
    w = np.abs(t - t[k]) <= 1.5e-3
    row = {"t_peak_s": float(t[k]), "P2_pulse_peak_pa": float(pulse[k]),
           "P2_raw_max_pa": float(np.nanmax(rec["gauge"][:, 1]))}
    series = {f"gauge_pi{r:g}": rec["gauge"][:, i] for i, r in enumerate(RATIOS)}
    series |= {f"normal_{d:g}h": rec["normal"][:, i] for i, d in enumerate(NORMAL_PROBES)}
    series |= {f"fixed_{i}": rec["fixed"][:, i] for i in range(len(FIXED_POINTS))}
    for name, x in series.items():
        y = _split(x, fs)[1][w]
        row[f"{name}_ring_rms_pa"] = float(y.std())
        row[f"{name}_ring_hz"] = _dominant(y, fs)
    t_root = t[k]
    speed = face_speed(rec, 0.15, 0.25, (t_root + 0.5e-3, t_root + 2.5e-3))
    row.update(face_speed_m_s=speed, c0_m_s=float(rec["c0"]),
               speed_over_c0=speed / float(rec["c0"]), steps=int(rec["steps"]),
               record_wall_s=float(rec["wall_s"]))
    return row


def ringing_row(*, threads: int, label: str, **overrides) -> dict:
    """:func:`ringing_summary` of :func:`face_record` with ``overrides``, labelled."""
    rec = face_record(threads=threads, **overrides)
    return {"case": label, **{k: v for k, v in overrides.items()}, **ringing_summary(rec)}


def plot_face_map(records: dict[str, dict], path: str) -> None:
    """Space-time maps of the face pressure's ringing (above :data:`RING_CUTOFF`, kPa), one
    panel per record, with Wagner's contact point s = c / cos β (dashed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(records), figsize=(5.2 * len(records), 5.2), sharey=True,
                             squeeze=False, constrained_layout=True)
    for ax, (title, rec) in zip(axes[0], records.items()):
        t = rec["t"]
        fs = 1.0 / float(np.median(np.diff(t)))
        ring = np.array([_split(rec["face"][:, k], fs)[1]
                         for k in range(rec["face"].shape[1])]).T
        s = rec["face_s"]
        beta = math.radians(float(rec["deadrise"]))
        s_w = math.pi * float(rec["velocity"]) * t / (2 * math.tan(beta)) / math.cos(beta)
        im = ax.pcolormesh(s, t * 1e3, ring / 1e3, vmin=-60, vmax=60, cmap="RdBu_r",
                           shading="nearest", rasterized=True)
        ax.plot(s_w, t * 1e3, "k--", lw=1, label="Wagner contact")
        ax.axvline(float(rec["s2"]), color="0.4", lw=0.8, ls=":", label="P2")
        ax.set_xlim(0.1, min(0.5, s.max()))
        ax.set_ylim(t[0] * 1e3, t[-1] * 1e3)
        ax.set_xlabel("distance from the keel along the face (m)")
        ax.set_title(title, fontsize=10)
    axes[0][0].set_ylabel("time (ms)")
    axes[0][0].legend(loc="upper left", fontsize=8)
    fig.colorbar(im, ax=axes[0].tolist(), shrink=0.8,
                 label=f"face pressure above {RING_CUTOFF / 1e3:g} kHz (kPa)")
    fig.savefig(path, dpi=110)
    plt.close(fig)


#: the two runs of the figure in docs/accuracy.md
FIGURE_RUNS = {"riemann (scene defaults otherwise)": {"correction": "riemann"},
               "riemann, surface_clamp = 0.9": {"correction": "riemann", "surface_clamp": 0.9}}

if __name__ == "__main__":                                          # pragma: no cover
    plot_face_map({k: face_record(threads=2, **v) for k, v in FIGURE_RUNS.items()},
                  sys.argv[1])
