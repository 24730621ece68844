"""Study plots (matplotlib, PNG): peak pressure vs Π, time histories, pressure fields,
gauge vs contact pressure.  Pressures are shown in kPa, times in ms."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import xarray as xr  # noqa: E402

from .evidence.tables import rung_spread  # noqa: E402
from .output import atomic_output  # noqa: E402
from .scenes import get_scene  # noqa: E402
from .study import peak_spread  # noqa: E402

KPA = 1e-3
MS = 1e3


def _save(fig, out: str | Path) -> Path:
    with atomic_output(out) as tmp:
        fig.savefig(tmp, dpi=110, bbox_inches="tight", format="png")
    plt.close(fig)
    return Path(out)


#: line styles and markers by resolution rank (finest first), colours by correction
_RES_STYLES = [("-", "o"), ("--", "s"), (":", "^"), ("-.", "D"), ((0, (1, 3)), "v")]


def plot_peaks_vs_ratio(peaks: pd.DataFrame, *, gauge: str, band, out: str | Path,
                        resolution: str = "resolution", unit: str = "",
                        finer: int = -1) -> Path:
    """Peak gauge pressure vs Π, one panel per filter: colour = correction, line style and
    marker = resolution (``resolution`` = its name, ``unit``; ``finer`` −1 where smaller is
    finer), the reference ``band`` (low, high, label; Pa) shaded and, where the peak table
    carries it, what an ideal gauge of each Π reads in the exact flow at the finest
    resolution (black).  Π ticks at the studied values; the legend outside the data.
    Where the table holds several replicates of a configuration (runs perturbed by
    fractions of a time step, column ``replicate``), each point is their mean with an
    error bar of ± one standard deviation, so a difference between Π, corrections or
    resolutions can be read against the run-to-run spread."""
    rows = peaks[(peaks.method == "gauge") & (peaks.gauge == gauge)]
    runs = int(peak_spread(rows).runs.min()) if len(rows) else 1
    filters = list(dict.fromkeys(rows["filter"]))
    ratios = sorted(rows.ratio.dropna().unique())
    resolutions = _finest_first(rows.resolution.unique(), finer)
    colours = _correction_colours(dict.fromkeys(rows.correction))
    unit = "" if unit in ("", "1") else f" {unit}"          # b/s is a pure number
    fig, axes = plt.subplots(1, len(filters), figsize=(4.6 * len(filters) + 2.2, 4.2),
                             squeeze=False, sharey=True)
    for ax, flt in zip(axes[0], filters):
        sub = rows[rows["filter"] == flt]
        groups = list(peak_spread(sub).groupby(["resolution", "correction"]))
        for n, ((res, corr), grp) in enumerate(groups):
            grp = grp.sort_values("ratio")
            ls, mk = _RES_STYLES[resolutions.index(float(res)) % len(_RES_STYLES)]
            label = f"{corr}, {resolution} = {res:g}{unit}"
            if grp.runs.max() > 1:
                # the configurations' error bars side by side at each Π (2 % apart on
                # the log axis), not on top of each other
                dodge = np.exp(0.02 * (n - 0.5 * (len(groups) - 1)))
                ax.errorbar(grp.ratio * dodge, grp.peak_mean_Pa * KPA,
                            yerr=grp.peak_std_Pa * KPA,
                            ls=ls, marker=mk, ms=4, capsize=2.5, elinewidth=0.9,
                            color=colours[corr], label=label)
            else:
                ax.plot(grp.ratio, grp.peak_mean_Pa * KPA, ls=ls, marker=mk, ms=4,
                        color=colours[corr], label=label)
        if "ideal_gauge_Pa" in sub and sub.ideal_gauge_Pa.notna().any():
            ideal = (sub[sub.resolution == resolutions[0]].groupby("ratio").ideal_gauge_Pa
                     .first().sort_index())
            ax.plot(ideal.index, ideal.values * KPA, color="k", lw=1.6, marker="x", ms=5,
                    label=f"ideal gauge in the exact flow, {resolution} = "
                    f"{resolutions[0]:g}{unit}")
        if band is not None:
            ax.axhspan(band[0] * KPA, band[1] * KPA, color="0.85", zorder=0, label=band[2])
        ax.set(xscale="log", xlabel="gauge ratio Π = hg / h", title=f"{gauge}, filter {flt}")
        ax.set_xticks(ratios, [f"{r:g}" for r in ratios])
        ax.minorticks_off()
        ax.grid(True, alpha=0.3)
    axes[0, 0].set_ylabel("peak pressure (kPa)" if runs == 1 else
                          f"peak pressure (kPa), mean ± σ of {runs} perturbed runs")
    handles, labels = axes[0, -1].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5),
               title="correction, resolution")
    fig.tight_layout()
    return _save(fig, out)


def plot_histories(ds: xr.Dataset, *, gauge: str, ratio: float, filter_name: str,
                   out: str | Path, reference: dict | None = None) -> Path:
    """The paper's figures 4/5 at one gauge, finest resolution: corrections (Π fixed, raw),
    Π (first correction, raw) and raw vs ``filter_name`` (first correction, Π fixed).

    ``reference`` (:func:`sphstudy.accuracy.pressure_reference`): a theory's pressure
    history on ``ds.time`` (Pa) and its arrival time (s), drawn in every panel."""
    res = _finest(ds)
    g = ds["p_gauge"].sel(resolution=res, gauge=gauge)
    t = ds.time.values * MS
    corr0 = str(ds.correction.values[0])
    fig, axes = plt.subplots(1, 3, figsize=(16, 5), sharey=True)
    colours = _correction_colours(ds.correction.values)
    for corr in ds.correction.values:
        axes[0].plot(t, g.sel(correction=corr, ratio=ratio, filter="raw") * KPA, lw=0.8,
                     color=colours[str(corr)], label=str(corr))
    axes[0].set_title(f"corrections, Π = {ratio:g}, raw")
    for r in ds.ratio.values:
        axes[1].plot(t, g.sel(correction=corr0, ratio=r, filter="raw") * KPA, lw=0.8,
                     label=f"Π = {r:g}")
    axes[1].set_title(f"gauge ratio, {corr0}, raw")
    for flt in ("raw", filter_name):
        axes[2].plot(t, g.sel(correction=corr0, ratio=ratio, filter=flt) * KPA, lw=0.8,
                     label=flt)
    axes[2].set_title(f"filtering, {corr0}, Π = {ratio:g}")
    for ax in axes:
        if reference is not None:
            ax.plot(t, reference["pressure"] * KPA, color="k", lw=1.2, ls="--",
                    label="Wagner (outer solution, capped at ½ρċ²)")
            ax.axvline(reference["arrival"] * MS, color="k", lw=0.8, ls=":",
                       label="Wagner arrival")
        ax.set(xlabel="time (ms)")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)
        ax.grid(True, alpha=0.3)
    res_name = get_scene(ds.attrs["scene"]).RESOLUTION
    axes[0].set_ylabel(f"pressure at {gauge} (kPa), {res_name} = {res:g}"
                       f"{_unit_suffix(ds)}")
    fig.tight_layout()
    return _save(fig, out)


def plot_body_force(ds: xr.Dataset, *, out: str | Path, reference: dict | None = None) -> Path:
    """Vertical water force on the body over time (raw) for every run of a study (colour =
    correction, line style = resolution) against ``reference``
    (:func:`sphstudy.accuracy.force_reference`: Wagner's force and the modified Logvinovich
    model's, with the factor from the simulated body to the whole one)."""
    t = ds.time.values * MS
    scene = get_scene(ds.attrs["scene"])
    factor = reference["factor"] if reference else 1.0
    colours = _correction_colours(ds.correction.values)
    styles = _resolution_styles(ds.resolution.values, scene)
    fz = ds["body_force"].isel(body=0).sel(axis=str(ds.axis.values[-1]))
    fig, ax = plt.subplots(figsize=(9, 4.5))
    if reference is not None:
        ax.plot(t, reference["wagner"] * KPA, color="k", lw=1.4, label="Wagner")
        if reference.get("mlm") is not None:
            ax.fill_between(t, reference["mlm"] * KPA, reference["wagner"] * KPA, color="0.85",
                            label="modified Logvinovich – Wagner", zorder=0)
    unit = _unit_suffix(ds)
    for res in ds.resolution.values:
        for corr in ds.correction.values:
            y = fz.sel(resolution=res, correction=corr).values * factor
            ax.plot(t, y * KPA, lw=0.9, color=colours[str(corr)], ls=styles[float(res)],
                    label=f"{corr}, {scene.RESOLUTION} = {res:g}{unit}")
    per = "kN/m" if ds.attrs.get("dimension", 2) == 2 else "kN"
    ax.set(xlabel="time (ms)", ylabel=f"vertical force on the whole body ({per})",
           title=f"{ds.attrs['scene']}: slamming force"
           + ("" if factor == 1.0 else f" (half model × {factor:g})"))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
    fig.tight_layout()
    return _save(fig, out)


def _correction_colours(corrections) -> dict[str, str]:
    """One colour per correction (matplotlib's cycle in the study's order), in every plot."""
    return {str(c): f"C{k}" for k, c in enumerate(corrections)}


def _finest_first(resolutions, finer: int) -> list[float]:
    """The resolution values, finest first (``finer`` −1: smaller values are finer)."""
    return sorted({float(r) for r in resolutions}, reverse=finer > 0)


def _resolution_styles(resolutions, scene) -> dict[float, str]:
    """Line style per resolution, finest first, as in the peak-vs-Π plot (solid: finest)."""
    order = _finest_first(resolutions, scene.FINER)
    return {r: _RES_STYLES[k % len(_RES_STYLES)][0] for k, r in enumerate(order)}


def _unit_suffix(ds: xr.Dataset) -> str:
    unit = ds["resolution"].attrs.get("units", "1")
    return "" if unit == "1" else f" {unit}"


def plot_gauge_vs_contact(ds: xr.Dataset, *, gauge: str, ratio: float, filter_name: str,
                          out: str | Path) -> Path:
    """Gauge pressure against contact force over contact area at the same point (paper fig. 6).

    A gauge without a panel of its name (a scene with gauges in open water, or without
    panels) is drawn alone, and the title says so."""
    res = _finest(ds)
    t = ds.time.values * MS
    panel = "segment" in ds.dims and gauge in [str(s) for s in ds.segment.values]
    fig, ax = plt.subplots(figsize=(7, 4))
    for corr in ds.correction.values:
        sel = dict(resolution=res, correction=corr, filter=filter_name)
        line, = ax.plot(t, ds["p_gauge"].sel(**sel, gauge=gauge, ratio=ratio) * KPA, lw=0.9,
                        label=f"p_gauge Π = {ratio:g}, {corr}")
        if panel:
            ax.plot(t, ds["p_contact"].sel(**sel, segment=gauge) * KPA, lw=0.9, ls="--",
                    color=line.get_color(), label=f"p_contact, {corr}")
    what = "gauge vs contact pressure" if panel else "gauge pressure (no contact panel here)"
    ax.set(xlabel="time (ms)", ylabel="pressure (kPa)",
           title=f"{gauge}: {what}, {filter_name}, resolution {res:g}")
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.3)
    return _save(fig, out)


def plot_pressure_fields(run_files: list[str | Path], *, time: float, out: str | Path) -> Path:
    """Fluid pressure at the snapshot nearest ``time`` (s), one panel per run (paper fig. 2),
    on one colour scale (0 to the largest of the runs' 99.5th percentiles), with the walls
    (light grey) and bodies (dark grey) drawn and the view on the water."""
    frames = []
    for path in run_files:
        with xr.open_dataset(path) as ds:
            k = int(np.argmin(np.abs(ds.snapshot_time.values - time)))
            frame = {"pos": ds.snapshot_position.values[k],
                     "p": ds.snapshot_pressure.values[k] * KPA,
                     "t": float(ds.snapshot_time.values[k]), "corr": ds.attrs["correction"],
                     "dx": float(ds.attrs["spacing"])}
            if "snapshot_boundary_position" in ds:
                frame["bpos"] = ds.snapshot_boundary_position.values[k]
                frame["bkind"] = ds.boundary_body.values
            frames.append(frame)
    vmax = max(max(float(np.nanpercentile(f["p"], 99.5)), 1e-3) for f in frames)
    fig, axes = plt.subplots(len(frames), 1, figsize=(10, 3.2 * len(frames)), squeeze=False,
                             sharex=True, sharey=True)
    for ax, f in zip(axes[:, 0], frames):
        pos = f["pos"]
        ok = np.isfinite(pos[:, 0])
        lo, hi = pos[ok].min(axis=0), pos[ok].max(axis=0)
        pad = 0.03 * (hi - lo).max()
        view = [lo[0] - pad, hi[0] + pad, lo[-1] - pad, hi[-1] + pad]
        if "bpos" in f:
            walls, body = f["bkind"] == 0, f["bkind"] > 0
            ax.scatter(f["bpos"][walls, 0], f["bpos"][walls, -1], s=0.6, color="0.75",
                       linewidths=0)
            ax.scatter(f["bpos"][body, 0], f["bpos"][body, -1], s=2.0, color="0.2",
                       linewidths=0)
            if body.any():
                # the water round the body, where the impact is
                b_lo, b_hi = f["bpos"][body].min(axis=0), f["bpos"][body].max(axis=0)
                w = (b_hi - b_lo)[:-1].max() if pos.shape[1] == 2 else (b_hi - b_lo)[0]
                view = [max(view[0], b_lo[0] - 0.25 * w), min(view[1], b_hi[0] + 0.5 * w),
                        max(view[2], b_lo[-1] - 0.5 * w), b_hi[-1] + 0.1 * w]
        ax.set(xlim=view[:2], ylim=view[2:])
        # markers a particle spacing across on the axes (about 7.5 in of the figure's 10)
        size = (0.9 * f["dx"] * 7.5 * 72 / (view[1] - view[0])) ** 2
        sc = ax.scatter(pos[ok, 0], pos[ok, -1], c=f["p"][ok], s=size, cmap="viridis",
                        vmin=0.0, vmax=vmax, linewidths=0, zorder=0)
        ax.set(aspect="equal", title=f"{f['corr']}, t = {f['t'] * MS:.1f} ms", ylabel="z (m)")
    fig.colorbar(sc, ax=axes[:, 0].tolist(), label="p (kPa), one scale for all panels",
                 shrink=0.8)
    axes[-1, 0].set_xlabel("x (m)")
    return _save(fig, out)


def plot_cost_vs_error(table: pd.DataFrame, out: str | Path) -> Path:
    """Log–log error against solver wall time of the wedge ladder, a line per series: the
    vertical force's L2 error against Wagner and its distance to the [modified
    Logvinovich, Wagner] band over the wetting phase, and the |P2 peak error| (Π = 2, raw).

    A rung of several runs (perturbed by fractions of a time step) is drawn at its mean
    with ± one standard deviation; points are labelled with their spacing in mm."""
    from matplotlib.ticker import NullFormatter

    panels = (("force_l2_wagner", "relative L2 error", "vertical force against Wagner"),
              ("force_band", "distance to the band", "vertical force against [MLM, Wagner]"),
              ("P2_peak_raw", "|relative error|", "P2 peak (Π = 2, raw) against Zhao–Faltinsen"))
    rungs = rung_spread(table, [c for c, _, _ in panels])
    fig, axes = plt.subplots(1, len(panels), figsize=(15, 4.4), constrained_layout=True)
    for ax, (col, ylabel, title) in zip(axes, panels):
        for series, grp in rungs.groupby("series", sort=False):
            grp = grp.sort_values("wall_s")
            y = np.abs(grp[col].to_numpy())
            sd = grp[f"{col}_std"].fillna(0.0).to_numpy()
            ax.errorbar(grp.wall_s, y, yerr=[np.minimum(sd, 0.9 * y), sd], marker="o",
                        capsize=3, label=series)
            for x, yy, dx in zip(grp.wall_s, y, grp.spacing_m):
                ax.annotate(f"{dx * 1e3:g}", (x, yy), textcoords="offset points",
                            xytext=(4, 3), fontsize=7, alpha=0.8)
        ax.set(xscale="log", yscale="log", xlabel="solver wall time (s)", ylabel=ylabel,
               title=title)
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.grid(True, which="both", alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside right center", title="series\n(labels: Δx in mm)",
               fontsize=8)
    return _save(fig, out)


#: short labels of the engine's stop criteria in the stability map
_CRITERION_LABEL = {"non-finite position, velocity or density": "NaN",
                    "density outside the allowed band": "ρ",
                    "time step fell below the floor": "Δt",
                    "particle left the computational domain": "out",
                    "fluid particle inside a wall or body": "pen",
                    "particle speed above the speed limit (a fraction of c0)": "v",
                    "kinetic-energy blow-up": "Ek"}
_SWEEPS = (("c0_factor", "wedge2d", "c0 / u_max (wedge)"),
           ("alpha", "wedge2d", "artificial viscosity α (wedge)"),
           ("speed", "wedge2d", "wedge impact speed (m/s)"),
           ("resolution", "wedge2d", "wedge spacing (m)"),
           ("speed", "flat_plate2d", "plate impact speed |v| (m/s)"))


def plot_stability_map(table: pd.DataFrame, out: str | Path) -> Path:
    """Stability maps: a row per correction, a panel per parameter mapped against the CFL
    number.  Green circle: stable; red cross: stopped by the engine, labelled with the
    criterion's short name (NaN, ρ, Δt, out, pen, v, Ek)."""
    corrections = list(dict.fromkeys(table.correction))
    fig, axes = plt.subplots(len(corrections), len(_SWEEPS),
                             figsize=(3.3 * len(_SWEEPS), 2.5 * len(corrections)),
                             squeeze=False, constrained_layout=True)
    for row, corr in zip(axes, corrections):
        for ax, (sweep, scene, label) in zip(row, _SWEEPS):
            sub = table[(table.correction == corr) & (table.scene == scene)
                        & (table.sweep == sweep)]
            ycol = {"c0_factor": "c0_factor", "alpha": "alpha"}.get(sweep, sweep)
            values = sorted(sub[ycol].unique())
            y = sub[ycol].map({v: k for k, v in enumerate(values)})
            ok = (sub.status == "stable").to_numpy()
            ax.scatter(sub.cfl[ok], y[ok], marker="o", color="tab:green", s=36)
            ax.scatter(sub.cfl[~ok], y[~ok], marker="x", color="tab:red", s=46)
            for xv, yv, crit, st in zip(sub.cfl, y, sub.criterion.fillna(""), sub.status):
                if st != "stable":
                    ax.annotate(_CRITERION_LABEL.get(crit, "?"), (xv, yv), fontsize=7,
                                xytext=(3, 3), textcoords="offset points", color="tab:red")
            ax.set_xscale("log")
            ax.set_xticks(sorted(sub.cfl.unique()), [f"{c:g}" for c in sorted(sub.cfl.unique())])
            ax.minorticks_off()
            ax.set_yticks(range(len(values)), [f"{v:g}" for v in values])
            ax.set_ylim(-0.6, len(values) - 0.4)
            ax.set_title(corr, fontsize=8)
            ax.set_ylabel(label, fontsize=7)
            ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("CFL number", fontsize=8)
    from matplotlib.lines import Line2D
    keys = [Line2D([], [], ls="", marker="o", color="tab:green", label="stable to the end"),
            Line2D([], [], ls="", marker="x", color="tab:red",
                   label="stopped by the engine, labelled by its criterion:")]
    keys += [Line2D([], [], ls="", label=f"{short}: {long}")
             for long, short in _CRITERION_LABEL.items()]
    fig.legend(handles=keys, loc="outside right center", fontsize=7, handlelength=1.0)
    return _save(fig, out)


def _finest(ds: xr.Dataset) -> float:
    """The finest resolution value of a study dataset (its scene says which way)."""
    return get_scene(ds.attrs["scene"]).finest(ds.resolution.values)

