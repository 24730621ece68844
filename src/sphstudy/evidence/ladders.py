"""The verification ladders: the still tank against ρ0 g depth and the dam break against
Martin & Moyce, one rung (resolution × correction) per call."""

from __future__ import annotations

import math

import numpy as np

from .. import accuracy, theory
from ..run import run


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


def describe_still_tank(r: dict) -> str:
    return (f"still tank {r['particles_over_H']}/H {r['correction']:8s} c0 = "
            f"{r['c0_factor']:g} u_max {r['wall_s']:6.1f} s  "
            "settled gauge error vs ρ0 g d / Tait: "
            + "  ".join(f"Π={k} {r[f'gauge_error_pi{k}']:.4f}/{r[f'tait_error_pi{k}']:.4f}"
                        for k in (1, 2, 4)))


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


def describe_dam_break(r: dict) -> str:
    return (f"dam break {r['particles_over_a']}/a {r['correction']:8s} {r['wall_s']:6.1f} s  "
            f"front error max {r['front_error_max']:+.3f} (T=1 {r['front_error_T1']:+.3f}, "
            f"T=2.5 {r['front_error_T2.5']:+.3f}); gate-corrected {r['front_error_max_gate']:+.3f}, "
            f"best shift {r['time_shift_fit']:.3f} leaves {r['front_error_max_fit']:+.3f}")
