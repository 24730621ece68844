"""Adapter: time histories and gauge vs contact pressure at one gauge (rule plot_histories)."""
import contextlib

import xarray as xr

from sphstudy.report import plot_gauge_vs_contact, plot_histories
from sphstudy.study import import_study_scenes

import_study_scenes(snakemake.config)   # scenes of scene_modules and scene files

with open(snakemake.log[0], "w") as log, contextlib.redirect_stderr(log):
    kw = dict(gauge=snakemake.wildcards.gauge, ratio=float(snakemake.params.ratio),
              filter_name=snakemake.params.filter)
    with xr.open_dataset(snakemake.input[0]) as ds:
        plot_histories(ds, out=snakemake.output.histories, **kw)
        plot_gauge_vs_contact(ds, out=snakemake.output.contact, **kw)
