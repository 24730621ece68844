# Wall time and throughput of every solver run, from Snakemake's benchmark records and
# the runs' own counters.


rule benchmark_table:
    input:
        records=[f"{OUT}/benchmarks/{r.scene}/{r.run_id}.tsv" for r in RUNS],
        runs=[f"{OUT}/{r.scene}/runs/{r.run_id}.nc" for r in RUNS],
    output:
        f"{OUT}/benchmarks.csv",
    log:
        f"{OUT}/logs/benchmark_table.log",
    conda:
        "../envs/sphstudy.yaml"
    script:
        "../scripts/benchmark_table.py"
