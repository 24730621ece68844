"""Adapter: the plot of an evidence table (rule evidence_plot)."""
import contextlib

import pandas as pd

from sphstudy.report import plot_cost_vs_error, plot_stability_map

PLOTS = {"cost_vs_error": plot_cost_vs_error, "stability": plot_stability_map}
with open(snakemake.log[0], "w") as log, contextlib.redirect_stdout(log), \
        contextlib.redirect_stderr(log):
    PLOTS[snakemake.wildcards.plot](pd.read_csv(snakemake.input[0]), snakemake.output[0])
