"""Error metrics of runs against the references in :mod:`sphstudy.theory` (SI units).

Each error function takes a run dataset (the output of :func:`sphstudy.run`) and
returns plain numbers, so benchmarks and the workflow can tabulate them;
:func:`reference_band` and :func:`ideal_gauge_reading` give a study's peak table and plots
the reference of a scene (from its parameters).
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr
from scipy.optimize import minimize_scalar

from . import theory
from .filters import cfc_filter, sample_rate_of
from .geometry import lattice_count
from .output import scene_params, solver_settings


def wedge_reference_peak(deadrise: float, velocity: float, *,
                         rho0: float = 1000.0) -> tuple[float, str]:
    """(Pa, name) of the peak a wedge's gauges are judged against: the Zhao–Faltinsen
    similarity peak (:func:`sphstudy.theory.zhao_faltinsen_cp`) up to its table's 40°,
    Wagner's ½ρċ² beyond it."""
    if deadrise <= theory.ZHAO_FALTINSEN_MAX_DEADRISE:
        return (theory.zhao_faltinsen_peak_pressure(velocity, deadrise=deadrise, rho0=rho0),
                "zhao_faltinsen")
    return theory.wagner_peak_pressure(deadrise, velocity, rho0=rho0), "wagner"


def wedge_peak_errors(ds: xr.Dataset, *, ratio: float = 2.0,
                      cfc: float | None = 1000.0) -> dict:
    """Per gauge of a ``wedge2d`` run: peak (raw and CFC-filtered) and arrival errors.

    Returns ``{gauge: {"peak_raw", "peak_cfc", "arrival", "arrival_cfc": e, "x": m}}``
    with relative errors (1) of the Π = ``ratio`` gauge's peak against the reference peak
    at the run's deadrise (:func:`wedge_reference_peak`) and of the raw and the filtered
    peak's time against Wagner's contact time at the gauge's horizontal position x (the
    J211 filter runs forward and backward, so it shifts no peak in time; it keeps a
    single noise spike from deciding the arrival).  ``cfc`` None
    skips the filter (the *_cfc entries NaN), for runs sampled below the 10 kHz
    that CFC 1000 needs.
    """
    p = scene_params(ds)
    beta, v = p["deadrise"], p["velocity"]
    rho0 = float(ds.attrs["rho0"])
    ref, _ = wedge_reference_peak(beta, v, rho0=rho0)
    t = ds.time.values
    rate = sample_rate_of(ds.time.values)
    out = {}
    for k, name in enumerate(ds.gauge.values):
        raw = ds.p_gauge.sel(gauge=name, ratio=ratio).values
        entry = dict.fromkeys(("peak_raw", "peak_cfc", "arrival", "arrival_cfc", "x"), math.nan)
        out[str(name)] = entry
        if not np.any(np.isfinite(raw)):
            continue
        s = float(p["gauges"][k])
        entry["x"] = x = s * math.cos(math.radians(beta))
        t_ref = float(theory.wagner_contact_time(x, beta, v))
        entry["peak_raw"] = float(np.nanmax(raw)) / ref - 1.0
        entry["arrival"] = float(t[np.nanargmax(raw)]) / t_ref - 1.0
        if cfc is not None:
            filtered = cfc_filter(raw, cfc=cfc, sample_rate=rate)
            entry["peak_cfc"] = float(np.nanmax(filtered)) / ref - 1.0
            entry["arrival_cfc"] = float(t[np.nanargmax(filtered)]) / t_ref - 1.0
    return out


def wedge_peak_positions(ds: xr.Dataset, *, band: float = 2.0) -> xr.Dataset:
    """Where the pressure peak runs along the face of a ``wedge2d`` run, against Wagner.

    At every particle snapshot, the fluid particles within ``band`` spacings below the
    face (vertically) are binned by horizontal distance x from the keel in bins one
    spacing wide; ``x_peak`` (m) is the centre of the bin of highest mean pressure,
    ``p_peak`` (Pa) that mean.  ``c_wagner`` (m) is Wagner's wetted half-width
    πVt/(2 tan β) (Zhao–Faltinsen's 10° peak lies at 0.99 of it) and ``lead`` (1) is
    x_peak / c_wagner − 1: positive where the model's peak runs ahead, which makes a
    gauge's peak arrive early by about lead × its Wagner contact time.  Snapshots
    before c_wagner reaches 5 spacings or after it passes the chine are left out.
    Needs particle snapshots (``snapshot_interval``).
    """
    p = scene_params(ds)
    beta, v = p["deadrise"], p["velocity"]
    dx = float(ds.attrs["spacing"])
    tb = math.tan(math.radians(beta))
    x_chine = p["keel_to_chine"] * math.cos(math.radians(beta))
    times = ds.snapshot_time.values
    keel = ds.body_position.isel(body=0)
    keel_x = np.interp(times, ds.time.values, keel.sel(axis="x").values)
    keel_z = np.interp(times, ds.time.values, keel.sel(axis="z").values)
    c_w = theory.wagner_half_width(times, beta, v)
    keep = (c_w >= 5 * dx) & (c_w <= x_chine)
    if not np.any(keep):
        raise ValueError("no particle snapshot while the face is wetting: set "
                         "'snapshot_interval' shorter than the chine-wetting time")
    x_peak, p_peak = [], []
    edges = np.arange(0.0, x_chine + dx, dx)
    for k in np.flatnonzero(keep):
        pos = ds.snapshot_position.isel(snapshot_time=k).values
        pres = ds.snapshot_pressure.isel(snapshot_time=k).values
        x = np.abs(pos[:, 0] - keel_x[k])
        below = keel_z[k] + x * tb - pos[:, -1]
        sel = (below > -0.5 * dx) & (below < band * dx) & (x < x_chine)
        bins = np.digitize(x[sel], edges) - 1
        total = np.bincount(bins, weights=pres[sel], minlength=edges.size)
        count = np.bincount(bins, minlength=edges.size)
        mean = np.where(count > 0, total / np.maximum(count, 1), -np.inf)
        i = int(np.argmax(mean))
        x_peak.append(edges[i] + 0.5 * dx)
        p_peak.append(mean[i])
    t = times[keep]
    x_peak = np.array(x_peak)
    coords = {"snapshot_time": t}
    return xr.Dataset({
        "x_peak": ("snapshot_time", x_peak, {"units": "m", "long_name": "peak position x"}),
        "p_peak": ("snapshot_time", np.array(p_peak), {"units": "Pa"}),
        "c_wagner": ("snapshot_time", c_w[keep], {"units": "m"}),
        "lead": ("snapshot_time", x_peak / c_w[keep] - 1.0, {"units": "1"}),
    }, coords=coords)


def wedge_force_errors(ds: xr.Dataset) -> dict:
    """Relative L2 errors of a ``wedge2d`` run's vertical force over the wetting phase.

    The wetting phase is 0 < t ≤ min(end, Wagner's chine-wetting time).  Returns
    ``{"wagner": e, "band": e}``: against Wagner's force ρπ³V³t/(4 tan²β), and
    the distance to the band [modified Logvinovich, Wagner] (0 inside it;
    10° only, else NaN), both normalised by ‖F_Wagner‖.  The half model's force
    is doubled.
    """
    p = scene_params(ds)
    beta, v = p["deadrise"], p["velocity"]
    rho0 = float(ds.attrs["rho0"])
    t = ds.time.values
    t_chine = float(theory.wagner_contact_time(
        p["keel_to_chine"] * math.cos(math.radians(beta)), beta, v))
    m = (t > 0.0) & (t <= t_chine + 1e-12)
    fz = ds.body_force.isel(body=0).sel(axis="z").values[m] * (2.0 if p["symmetric"] else 1.0)
    f_w = theory.wagner_force(t[m], beta, v, rho0=rho0)
    norm = float(np.linalg.norm(f_w))
    out = {"wagner": float(np.linalg.norm(fz - f_w)) / norm, "band": math.nan}
    if beta == 10.0:
        lo = theory.MLM_FORCE_RATIO_10DEG * f_w
        outside = fz - np.clip(fz, lo, f_w)
        out["band"] = float(np.linalg.norm(outside)) / norm
    return out


def wedge_force_at(ds: xr.Dataset, t: float, *, cfc: float | None = None) -> dict:
    """Vertical force of a 10° ``wedge2d`` run at time ``t`` (s) against the references.

    Returns ``{"force": N/m, "wagner": e, "mlm": e}``: the force on both faces (the
    half model's doubled), raw or after SAE J211 CFC ``cfc``, and its relative errors
    against Wagner's ρπ³V³t/(4 tan²β) and the modified Logvinovich force (0.839 ×
    Wagner at 10°), the two edges of the band the nonlinear force lies in.
    """
    p = scene_params(ds)
    if p["deadrise"] != 10.0:
        raise ValueError(f"the force band is tabulated for 10° only, not {p['deadrise']}°")
    fz = ds.body_force.isel(body=0).sel(axis="z").values * (2.0 if p["symmetric"] else 1.0)
    if cfc is not None:
        fz = cfc_filter(fz, cfc=cfc, sample_rate=sample_rate_of(ds.time.values))
    force = float(np.interp(t, ds.time.values, fz))
    f_w = float(theory.wagner_force(t, p["deadrise"], p["velocity"],
                                    rho0=float(ds.attrs["rho0"])))
    return {"force": force, "wagner": force / f_w - 1.0,
            "mlm": force / (theory.MLM_FORCE_RATIO_10DEG * f_w) - 1.0}


def hydrostatic_gauge_error(ds: xr.Dataset, *, ratio: float | None = None,
                            since: float | None = None, reference: str = "rho0") -> float:
    """Largest relative error of a ``hydrostatic`` run's centre-line gauges.

    Gauges P025/P050/P075 sit 0.25/0.5/0.75 H below the surface; the reference
    is ρ0 g depth.  The reading is the last sample, or with ``since`` (s) the mean
    of the samples from that time on: the still tank keeps weakly damped acoustic
    modes (period about 4H/c0), which a single sample catches at an arbitrary
    phase.  ``ratio`` picks one Π (default: the largest error over all).
    ``reference``: ``"rho0"`` — ρ0 g depth, the incompressible value; ``"tait"`` —
    the still state of the run's own weakly compressible fluid
    (:func:`sphstudy.theory.tait_hydrostatic_pressure` with the run's c0 and γ),
    which isolates the discretisation and gauge error from the compressibility
    that the choice of c0 adds (g depth / (2 c0²)).
    """
    if reference not in ("rho0", "tait"):
        raise ValueError(f"reference = {reference!r}: must be 'rho0' or 'tait'")
    p = scene_params(ds)
    depth = float(p["depth"])
    g = float(ds.attrs["gravity"])
    rho0 = float(ds.attrs["rho0"])
    gamma = float(solver_settings(ds)["gamma"])
    worst = 0.0
    for name, frac in (("P025", 0.25), ("P050", 0.5), ("P075", 0.75)):
        if reference == "tait":
            ref = float(theory.tait_hydrostatic_pressure(frac * depth, c0=float(ds.attrs["c0"]),
                                                         gamma=gamma, rho0=rho0, g=g))
        else:
            ref = float(theory.hydrostatic_pressure(frac * depth, rho0=rho0, g=g))
        series = ds.p_gauge.sel(gauge=name)
        values = (series.isel(time=-1) if since is None
                  else series.sel(time=slice(since, None)).mean("time"))
        if ratio is not None:
            values = values.sel(ratio=ratio)
        worst = max(worst, float(np.max(np.abs(values.values / ref - 1.0))))
    return worst


def dam_break_front(ds: xr.Dataset) -> xr.DataArray:
    """Surge front of a ``dam_break`` run in Martin & Moyce's variables.

    Z = x_front / a (the furthest fluid particle from the wall behind the column,
    over the column width a) at T = t √(2 g / a), one value per particle snapshot
    (set ``snapshot_interval``); coordinate ``T``.  a is the width the lattice
    filled (:func:`sphstudy.geometry.lattice_count` spacings), which differs from the
    ``column_width`` asked for where the spacing does not divide it (the throughput
    benchmark's 1 m column at Δx = 7 mm fills 143 spacings, 1.001 m).
    """
    spacing = float(ds.attrs["spacing"])
    a = float(lattice_count(float(scene_params(ds)["column_width"]), spacing)) * spacing
    g = float(ds.attrs["gravity"])
    x = ds.snapshot_position.sel(axis="x")
    z = x.max("particle") / a
    T = ds.snapshot_time.values * math.sqrt(2.0 * g / a)
    return xr.DataArray(z.values, dims="T", coords={"T": T}, name="front",
                        attrs={"units": "1", "long_name": "front position x / a"})


def dam_break_front_errors(ds: xr.Dataset, *, time_shift: float = 0.0) -> xr.DataArray:
    """Relative error Z / Z_MM − 1 of the front at every snapshot against Martin &
    Moyce (1952) (:data:`sphstudy.theory.MARTIN_MOYCE_FRONT`, linear interpolation;
    positive: the SPH front leads).

    ``time_shift`` ΔT (1) compares the model's front at T with the data at T + ΔT, the
    experiment's time origin being late by ΔT
    (:data:`sphstudy.theory.MARTIN_MOYCE_GATE_DELAY`); coordinate ``T`` is the data's
    time T + ΔT.
    """
    front = dam_break_front(ds)
    t_data = front["T"].values + time_shift
    ref = np.interp(t_data, *theory.MARTIN_MOYCE_FRONT.T)
    return xr.DataArray(front.values / ref - 1.0, dims="T", coords={"T": t_data},
                        name="front_error", attrs={"units": "1", "time_shift": time_shift})


def _in_window(rel: xr.DataArray, window: tuple[float, float]) -> xr.DataArray:
    rel = rel.where((rel["T"] >= window[0]) & (rel["T"] <= window[1]), drop=True)
    if rel.size == 0:
        raise ValueError(f"no particle snapshot at {window[0]} <= T <= {window[1]}: set "
                         f"'snapshot_interval' shorter")
    return rel


def dam_break_front_error(ds: xr.Dataset, *, window: tuple[float, float] = (1.0, 2.5),
                          time_shift: float = 0.0) -> float:
    """The :func:`dam_break_front_errors` value of largest magnitude for T in ``window``
    (with its sign; T the data's time).  Needs particle snapshots inside the window
    (``snapshot_interval`` ≤ about 0.1 √(a / 2g))."""
    rel = _in_window(dam_break_front_errors(ds, time_shift=time_shift), window)
    return float(rel.values[np.argmax(np.abs(rel.values))])


def dam_break_time_shift(ds: xr.Dataset, *, window: tuple[float, float] = (1.0, 2.5),
                         bounds: tuple[float, float] = (-0.25, 0.75)) -> float:
    """Time shift ΔT (1) that brings the model's front closest to Martin & Moyce's:
    the minimiser over ``bounds`` of the mean squared relative difference between the
    data at T and the model at T − ΔT (the snapshots interpolated linearly), T on 61
    points of ``window``.  A front of the right shape that leads the data by a
    constant time gives that lead; the error left at the shift measures the shape."""
    front = dam_break_front(ds)
    t_data = np.linspace(*window, 61)
    ref = np.interp(t_data, *theory.MARTIN_MOYCE_FRONT.T)
    t_model = front["T"].values
    if t_model[0] > window[0] - bounds[1] or t_model[-1] < window[1] - bounds[0]:
        raise ValueError(f"the snapshots must span {window[0] - bounds[1]} <= T <= "
                         f"{window[1] - bounds[0]} to fit a shift in {bounds}: set "
                         f"'snapshot_interval' and 'end_time'")

    def mean_square(shift: float) -> float:
        model = np.interp(t_data - shift, t_model, front.values)
        return float(np.mean((model / ref - 1.0) ** 2))
    fit = minimize_scalar(mean_square, bounds=bounds, method="bounded",
                          options={"xatol": 1e-4})
    return float(fit.x)


def reference_band(scene: str, params: dict) -> tuple[float, float, str] | None:
    """(low, high, label) in Pa of the reference peak pressure of a study scene, if any.

    wedge2d: Wagner's jet-root pressure with the ±3 % band of the Zhao–Faltinsen
    similarity solution; flat_plate2d at Smiley run 4's conditions: the measured
    300–400 kPa band.  Other scenes have none.
    """
    if scene == "wedge2d":
        p = theory.wagner_peak_pressure(params["deadrise"], params["velocity"])
        return 0.97 * p, 1.03 * p, f"Wagner / Zhao–Faltinsen {p * 1e-3:.0f} kPa ± 3 %"
    if scene == "flat_plate2d" and params.get("pitch") == 6.0 and params.get("vx") == 13.35:
        lo, hi = theory.SMILEY_RUN4_PEAK_BAND
        return lo, hi, "Smiley (1951) run 4, measured maxima"
    return None


def ideal_gauge_reading(scene: str, params: dict, *, x: float, hg: float) -> float:
    """What an ideal gauge of smoothing length ``hg`` (m) at horizontal ``x`` (m) on the
    body reads in the exact flow (Pa), where a theory gives it (wedge2d: Wagner's flow,
    :func:`sphstudy.theory.wagner_gauge_peak`); NaN elsewhere."""
    if scene != "wedge2d" or not (np.isfinite(x) and np.isfinite(hg)):
        return float("nan")
    return theory.wagner_gauge_peak(abs(x), hg, params["deadrise"], params["velocity"])


def force_reference(scene: str, params: dict, t) -> dict | None:
    """What the vertical force on a study scene's body should be at times ``t`` (s), where a
    theory gives it; None elsewhere.

    wedge2d: Wagner's force on the whole wedge (N/m), and at 10° deadrise the modified
    Logvinovich model's (:data:`~sphstudy.theory.MLM_FORCE_RATIO_10DEG` of it); ``factor``
    turns the simulated body's force into the whole wedge's (2 for the half model)."""
    if scene != "wedge2d":
        return None
    wagner = theory.wagner_force(t, params["deadrise"], params["velocity"])
    mlm = (theory.MLM_FORCE_RATIO_10DEG * wagner if params["deadrise"] == 10.0 else None)
    return {"wagner": wagner, "mlm": mlm, "factor": 2.0 if params["symmetric"] else 1.0}


def pressure_reference(scene: str, params: dict, *, x: float, t) -> dict | None:
    """Wagner's pressure history at horizontal ``x`` (m) from the keel of a wedge2d study and
    its arrival time, where the wetted half-width c(t) reaches x; None for other scenes.

    The outer solution is singular at the contact point, so it is capped at the jet-root
    peak ½ ρ ċ² (:func:`~sphstudy.theory.wagner_peak_pressure`), the height of the composite
    solution's peak."""
    if scene != "wedge2d" or not np.isfinite(x):
        return None
    beta, v = params["deadrise"], params["velocity"]
    outer = theory.wagner_outer_pressure(x, t, beta, v)
    return {"pressure": np.minimum(outer, theory.wagner_peak_pressure(beta, v)),
            "arrival": float(theory.wagner_contact_time(abs(x), beta, v))}
