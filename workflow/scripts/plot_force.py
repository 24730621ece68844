"""Adapter: the body's vertical force against theory (rule plot_force)."""
import contextlib

import xarray as xr

from sphstudy.accuracy import force_reference
from sphstudy.output import study_scene_params
from sphstudy.report import plot_body_force
from sphstudy.study import import_study_scenes

import_study_scenes(snakemake.config)   # scenes of scene_modules and scene files

with open(snakemake.log[0], "w") as log, contextlib.redirect_stderr(log):
    with xr.open_dataset(snakemake.input[0]) as ds:
        ref = force_reference(ds.attrs["scene"], study_scene_params(ds), ds.time.values)
        plot_body_force(ds, out=snakemake.output[0], reference=ref)
