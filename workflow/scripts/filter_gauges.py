"""Adapter: raw and filtered gauge/contact pressures of one run (rule filter_gauges)."""
import contextlib

from sphstudy.study import filter_run
from sphstudy.study import import_study_scenes

import_study_scenes(snakemake.config)   # scenes of scene_modules and scene files

with open(snakemake.log[0], "w") as log, contextlib.redirect_stderr(log):
    filter_run(snakemake.input[0], resolution=snakemake.params.resolution,
               filters=list(snakemake.params.filters), out=snakemake.output[0],
               replicate=snakemake.params.replicate)
