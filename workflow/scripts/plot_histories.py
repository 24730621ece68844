"""Adapter: time histories and gauge vs contact pressure at one gauge (rule plot_histories)."""
import contextlib

import xarray as xr

from sphstudy.accuracy import pressure_reference
from sphstudy.output import study_scene_params
from sphstudy.report import plot_gauge_vs_contact, plot_histories
from sphstudy.study import import_study_scenes

import_study_scenes(snakemake.config)   # scenes of scene_modules and scene files

with open(snakemake.log[0], "w") as log, contextlib.redirect_stderr(log):
    gauge = snakemake.wildcards.gauge
    kw = dict(gauge=gauge, ratio=float(snakemake.params.ratio),
              filter_name=snakemake.params.filter)
    with xr.open_dataset(snakemake.input[0]) as ds:
        x = float(ds.gauge_position.sel(gauge=gauge).isel(time=0, axis=0)
                  .isel(resolution=0, correction=0))
        ref = pressure_reference(ds.attrs["scene"], study_scene_params(ds), x=x,
                                 t=ds.time.values)
        plot_histories(ds, out=snakemake.output.histories, reference=ref, **kw)
        plot_gauge_vs_contact(ds, out=snakemake.output.contact, **kw)
