"""Adapter: the stability stress map (rule stability)."""
import contextlib

from sphstudy.evidence import write_stability

with open(snakemake.log[0], "w") as log, contextlib.redirect_stdout(log), \
        contextlib.redirect_stderr(log):
    write_stability(snakemake.params.corrections, threads=snakemake.threads,
                    table_out=snakemake.output.table, plot_out=snakemake.output.plot)
