"""Adapter: peak table of a scene's filtered runs, every replicate (rule peaks)."""
import contextlib

from sphstudy.study import write_peaks
from sphstudy.study import import_study_scenes

import_study_scenes(snakemake.config)   # scenes of scene_modules and scene files

with open(snakemake.log[0], "w") as log, contextlib.redirect_stderr(log):
    write_peaks(list(snakemake.input), post_window=snakemake.params.post_window,
                out=snakemake.output[0])
