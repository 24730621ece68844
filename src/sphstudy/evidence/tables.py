"""Table helpers of the evidence: series names, the ladder statistics, run-to-run spread."""

from __future__ import annotations

import math
import resource
import sys

import numpy as np
import pandas as pd

from ..config import SolverConfig

#: the solver's default Rusanov strength ε (SolverConfig.rusanov_eps)
RUSANOV_EPS = SolverConfig.__dataclass_fields__["rusanov_eps"].default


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


def ladder_series(table: pd.DataFrame) -> pd.Series:
    """Each ladder row's series: its ``series`` column, else its correction (older tables)."""
    if "series" in table:
        return table["series"].fillna(table["correction"])
    return table["correction"]


def rung_spread(table: pd.DataFrame, columns) -> pd.DataFrame:
    """Per series and rung (h): the number of runs, and each column's mean and sample
    standard deviation over the rung's runs (runs perturbed by fractions of a time step;
    a rung of one run has σ NaN).  Columns ``series``, ``h_m``, ``runs``, ``<col>``,
    ``<col>_std``, with ``spacing_m`` and ``wall_s`` (mean) where the table has them."""
    keep = [c for c in ("spacing_m", "wall_s") if c in table and c not in columns]
    grouped = table.assign(series=ladder_series(table)).groupby(["series", "h_m"], sort=False)
    out = grouped[list(columns) + keep].mean()
    for c in columns:
        out[f"{c}_std"] = grouped[c].std(ddof=1)
    out.insert(0, "runs", grouped.size())
    return out.reset_index()


def convergence_order(table: pd.DataFrame, column: str) -> dict[str, float]:
    """Observed order: slope of log|mean error| against log h per series (least squares
    over the rungs; a rung of several perturbed runs counts with its mean)."""
    out = {}
    means = rung_spread(table, [column])
    for corr, grp in means.groupby("series"):
        err = np.abs(grp[column].to_numpy())
        ok = err > 0
        if ok.sum() >= 2:
            out[corr] = float(np.polyfit(np.log(grp.h_m[ok]), np.log(err[ok]), 1)[0])
    return out


def monotone_over_last(table: pd.DataFrame, column: str, rungs: int = 3) -> dict[str, bool]:
    """Whether |mean error| decreases strictly over the ``rungs`` finest rungs, per series."""
    out = {}
    means = rung_spread(table, [column]).sort_values("h_m", ascending=False)
    for corr, grp in means.groupby("series"):
        err = np.abs(grp[column].to_numpy())[-rungs:]
        out[corr] = bool(err.size == rungs and np.all(np.diff(err) < 0))
    return out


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
