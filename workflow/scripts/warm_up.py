"""Adapter: compile numba's cache once before the fan-out (rule warm_up)."""
import contextlib

from sphstudy.study import warm_up

with open(snakemake.log[0], "w") as log, contextlib.redirect_stderr(log):
    done = warm_up(dict(snakemake.config), threads=snakemake.threads)
with open(snakemake.output[0], "w") as fh:
    fh.write("\n".join(done) + "\n")
