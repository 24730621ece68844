"""Adapter: combine a scene's filtered runs into study.nc with dask (rule aggregate)."""
import contextlib

from sphstudy.study import aggregate, history_text

with open(snakemake.log[0], "w") as log, contextlib.redirect_stderr(log):
    aggregate(list(snakemake.input), out=snakemake.output[0],
              history=history_text(dict(snakemake.params.study)))
