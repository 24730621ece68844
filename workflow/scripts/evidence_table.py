"""Adapter: an experiment's rows, concatenated in plan order, into its table (rule
evidence_table); the wedge ladder's log gets the observed orders."""
import contextlib

import pandas as pd

from sphstudy.evidence import convergence_order, monotone_over_last
from sphstudy.output import atomic_output

with open(snakemake.log[0], "w") as log, contextlib.redirect_stdout(log), \
        contextlib.redirect_stderr(log):
    table = pd.concat([pd.read_csv(f) for f in snakemake.input], ignore_index=True)
    if snakemake.params.experiment == "wedge_ladder":
        for column in ("force_l2_wagner", "force_band", "P2_peak_raw"):
            print(f"{column}: observed order in h {convergence_order(table, column)}; "
                  f"decreasing over the last three rungs {monotone_over_last(table, column)}")
    with atomic_output(snakemake.output[0]) as tmp:
        table.to_csv(tmp, index=False)
    print(f"{len(table)} rows")
