"""Adapter: one table of wall time and throughput for all solver runs (rule benchmark_table)."""
import contextlib

from sphstudy.study import benchmark_table

with open(snakemake.log[0], "w") as log, contextlib.redirect_stderr(log):
    benchmark_table(list(snakemake.input.records), list(snakemake.input.runs),
                    out=snakemake.output[0])
