"""Adapter: pressure field snapshots of the finest runs, one per correction (rule plot_fields)."""
import contextlib

from sphstudy.report import plot_pressure_fields
from sphstudy.study import import_study_scenes

import_study_scenes(snakemake.config)   # scenes of scene_modules and scene files

with open(snakemake.log[0], "w") as log, contextlib.redirect_stderr(log):
    plot_pressure_fields(list(snakemake.input), time=float(snakemake.params.time),
                         out=snakemake.output[0])
