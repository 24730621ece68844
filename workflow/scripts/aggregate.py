"""Adapter: combine a scene's filtered runs into study.nc with dask (rule aggregate)."""
import contextlib

from sphstudy.study import aggregate, history_text
from sphstudy.study import import_study_scenes

import_study_scenes(snakemake.config)   # scenes of scene_modules and scene files

with open(snakemake.log[0], "w") as log, contextlib.redirect_stderr(log):
    aggregate(list(snakemake.input), out=snakemake.output[0],
              history=history_text(dict(snakemake.params.study)))
