"""The 3D ditching experiments: the plate's tank against a larger one, and the gauge
against the contact panel at the paper's ξ = 0.25 (its fig. 6).

The paper compares, at η = 0 and ξ = 0.25 of the SMAES plate (U = 50 m/s, V = 1.5 m/s,
α = 10°, h = 10 mm), the pressure of a Π = 2 gauge with the contact normal force over a
1600 mm² panel: peaks about 16 % apart, the gauge's about 2.4 ms earlier, the post-peak
mean about twice as high from the panel.  There is no exact solution; the row gives the
same three figures for one run, raw and after CFC 1000, so that a run can be put beside
the paper's, and its cost.

Each function runs :func:`sphstudy.run` in this process and returns one table row of
plain numbers (SI units, ratios 1).
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from ..filters import cfc_filter, sample_rate_of
from ..numerics.smoothing import wendland_c2_alpha, wendland_c2_gradient_factor
from ..output import scene_params
from ..run import run
from .tables import peak_rss_mb

#: gauge ratios Π whose peaks the row reports (the paper's Π = 2, and Π = 1)
DITCHING_RATIOS = (1.0, 2.0)
#: CFC class of the filtered columns (SAE J211; −3 dB at 1650 Hz)
DITCHING_CFC = 1000.0


def _peak(p: np.ndarray, t: np.ndarray) -> tuple[float, float, float]:
    """Peak (Pa), its time (s) and the mean from the peak to the end of the run (Pa)."""
    k = int(np.argmax(p))
    return float(p[k]), float(t[k]), float(p[k:].mean())


def ditching_row(ds: xr.Dataset, *, threads: int) -> dict:
    """One table row of a ``ditching3d`` run dataset ``ds``.

    Columns: the tank and window parameters, spacing (m), sample rate (Hz), particles,
    steps, wall and loop time (s), peak memory (MB), whether the body loads include the
    mirrored fluid beyond the symmetry plane (``mirrored_loads``); the contact panel's area
    (m², ``panel_area_m2``); for the first gauge position, its
    Π = 1 and 2 gauge and its contact panel, each raw and after CFC 1000: the peak (Pa),
    its time (s) and the mean from the peak to the end of the run (Pa, ``post``); the
    paper's three comparisons at Π = 2 (``gauge_over_contact`` peak ratio − 1,
    ``contact_lag_s`` the panel's peak time minus the gauge's, ``post_contact_over_gauge``
    the ratio of the post-peak means); and the plate's vertical force (N, half model):
    its peak and its mean over the last 40 % of the run.  A dry gauge (NaN) reads 0; the
    comparisons are NaN until both the gauge and the panel have read a pressure.
    """
    params = scene_params(ds)
    t = ds.time.values
    rate = sample_rate_of(t)
    row = {k: float(params[k]) for k in ("spacing", "tank_side", "tank_depth", "window_ahead",
                                         "window_behind")}
    row.update({"sample_rate_hz": round(rate, 6), "end_time_s": round(float(t[-1]), 9),
                "n_fluid": int(ds.attrs["n_fluid"]), "n_wall": int(ds.attrs["n_wall"]),
                "steps": int(ds.attrs["steps"]), "wall_s": float(ds.attrs["wall_time_s"]),
                "loop_s": float(ds.attrs["loop_time_s"]), "threads": threads,
                "peak_rss_mb": peak_rss_mb(),
                # the panel and force include the mirrored fluid's load beyond the y = 0
                # plane; a run file from before the engine had it has no such attribute
                "mirrored_loads": bool(ds.attrs.get("symmetry_planes", ""))})
    gauge = str(ds.gauge.values[0])
    row["gauge"] = gauge
    # the panel's area: 800 mm² (the paper's half panel) since the panels are
    # overlap-weighted; the footprint of its member columns in earlier runs
    row["panel_area_m2"] = float(ds.segment_area.sel(segment=gauge))
    series = {f"pi{r:g}": ds.p_gauge.sel(gauge=gauge, ratio=r).values for r in DITCHING_RATIOS}
    series["contact"] = ds.p_contact.sel(segment=gauge).values
    for name, p in series.items():
        wet = np.nan_to_num(p)                       # NaN while dry: reads nothing
        for filt, q in (("raw", wet), ("cfc", cfc_filter(wet, cfc=DITCHING_CFC,
                                                          sample_rate=rate))):
            peak, when, post = _peak(q, t)
            row[f"{name}_{filt}_Pa"] = peak
            row[f"{name}_{filt}_time_s"] = when
            row[f"{name}_{filt}_post_Pa"] = post
    for filt in ("raw", "cfc"):
        g, c = f"pi2_{filt}", f"contact_{filt}"
        wet = row[f"{g}_Pa"] > 0.0 and row[f"{c}_Pa"] > 0.0   # both have read something
        row[f"gauge_over_contact_{filt}"] = (row[f"{g}_Pa"] / row[f"{c}_Pa"] - 1.0 if wet
                                             else math.nan)
        row[f"contact_lag_{filt}_s"] = (row[f"{c}_time_s"] - row[f"{g}_time_s"] if wet
                                        else math.nan)
        row[f"post_contact_over_gauge_{filt}"] = (row[f"{c}_post_Pa"] / row[f"{g}_post_Pa"]
                                                  if wet and row[f"{g}_post_Pa"] > 0.0
                                                  else math.nan)
    fz = ds.body_force.sel(body="plate", axis="z").values
    row["force_peak_N"] = float(fz.max())
    row["force_late_mean_N"] = float(fz[t >= 0.6 * t[-1]].mean())
    return row


def ditching_check(*, threads: int, **overrides) -> dict:
    """Run ``ditching3d`` with ``overrides`` (e.g. ``spacing``, ``tank_side``,
    ``tank_depth``, ``sample_rate``; the scene's defaults otherwise) and return its
    :func:`ditching_row`."""
    ds = run("ditching3d", threads=threads, progress=False, **overrides)
    return ditching_row(ds, threads=threads)


def symmetry_column_share(*, h_over_dx: float = 1.5, dim: int = 3, offset: int = 0,
                          layers: int = 3) -> tuple[float, float]:
    """The load of a body column next to a symmetry plane, from the kernel sums.

    A flat face z = 0 over a uniform pressure p; fluid on the lattice (i + ½) Δx below it,
    body particles on the lattice above it, ``layers`` deep.  A body particle's load is the
    reaction of its fluid pairs, Σ_f 2 p V² ∇W (the engine's Wendland C2, support 2h).  The
    column ``offset`` columns from the plane (0: at y = Δx/2) is summed once with the fluid
    on both sides of the plane (a full model) and once with the fluid on its own side only
    (a half model, whose plane is a wall that does not load the body).

    Returns
    -------
    (full, half) : the column's normal load over p Δx^(dim−1), full and half model (1).
    """
    h = h_over_dx
    reach = int(np.ceil(2.0 * h)) + 1
    side = np.arange(-reach, reach + offset + 1) + 0.5
    depth = -(np.arange(reach) + 0.5)
    grids = np.meshgrid(*([side] * (dim - 1) + [depth]), indexing="ij")
    fluid = np.stack([g.ravel() for g in grids], axis=1)
    alpha = wendland_c2_alpha(h, dim)
    sums = {"full": 0.0, "half": 0.0}
    for layer in range(layers):
        body = np.full(dim, 0.5)
        body[dim - 2] += offset                 # the axis normal to the plane (y; x in 2D)
        body[-1] = layer + 0.5
        r = fluid - body
        f = np.array([wendland_c2_gradient_factor(d, h, alpha)
                      for d in np.sqrt((r * r).sum(axis=1))])
        load = 2.0 * f * r[:, -1]               # 2 p V² F(r) r_z with p = V = 1 (Δx units)
        sums["full"] += load.sum()
        sums["half"] += load[fluid[:, dim - 2] > 0.0].sum()
    return float(sums["full"]), float(sums["half"])


def plot_gauge_contact(ds: xr.Dataset, path: str) -> None:
    """The paper's fig. 6 for one run: the Π = 2 gauge and the contact panel at the first
    gauge position (kPa against ms), raw (left) and after CFC 1000 (right), with the gauge
    moved by the peaks' lag (``p_gauge,+t``) as the paper draws it."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    row = ditching_row(ds, threads=int(ds.attrs.get("threads", 0)))
    t = ds.time.values
    rate = sample_rate_of(t)
    gauge = row["gauge"]
    raw = {"gauge": np.nan_to_num(ds.p_gauge.sel(gauge=gauge, ratio=2.0).values),
           "contact": np.nan_to_num(ds.p_contact.sel(segment=gauge).values)}
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True, constrained_layout=True)
    for ax, filt in zip(axes, ("raw", "cfc")):
        p = {k: (v if filt == "raw" else cfc_filter(v, cfc=DITCHING_CFC, sample_rate=rate))
             for k, v in raw.items()}
        lag = row[f"contact_lag_{filt}_s"]
        ax.plot(t * 1e3, p["contact"] / 1e3, color="tab:red", lw=1.0,
                label=f"p_cont (panel, {row['panel_area_m2'] * 1e6:.0f} mm²)")
        ax.plot(t * 1e3, p["gauge"] / 1e3, color="tab:blue", lw=1.0, label="p_gauge (Π = 2)")
        ax.plot((t + lag) * 1e3, p["gauge"] / 1e3, color="tab:blue", lw=0.8, ls=":",
                label=f"p_gauge,+t ({lag * 1e3:+.1f} ms)")
        ax.set_title(f"{'raw' if filt == 'raw' else 'CFC 1000'}: gauge peak "
                     f"{row[f'gauge_over_contact_{filt}']:+.0%} of the panel's, post-peak mean "
                     f"panel/gauge {row[f'post_contact_over_gauge_{filt}']:.2f}", fontsize=9)
        ax.set_xlabel("time (ms)")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel(f"pressure at {gauge}, η = 0 (kPa)")
    axes[0].legend(fontsize=8, loc="upper right")
    fig.suptitle(f"ditching3d, Δx = {row['spacing'] * 1e3:g} mm, tank side "
                 f"{row['tank_side']:g} W, depth {row['tank_depth']:g} L "
                 f"(paper fig. 6: peaks about 16 % apart, gauge 2.4 ms earlier, post-peak "
                 f"mean panel/gauge about 2)", fontsize=10)
    fig.savefig(path, dpi=110)
    plt.close(fig)


#: the run of the figure in docs/accuracy.md: the scene's defaults (its tank, window,
#: symmetry-plane loads and weighted panel) at 19 mm, the finest run that fits an hour on
#: the 2-core machine
FIGURE_RUN = {"spacing": 0.019}

if __name__ == "__main__":                                          # pragma: no cover
    import sys
    if len(sys.argv) > 2:
        with xr.open_dataset(sys.argv[2]) as run_ds:
            plot_gauge_contact(run_ds.load(), sys.argv[1])
    else:
        plot_gauge_contact(run("ditching3d", threads=2, progress=False, **FIGURE_RUN),
                           sys.argv[1])
