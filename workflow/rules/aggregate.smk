# One dataset per scene (resolution × correction × filter × ratio × gauge × time) and its
# peak table.


rule aggregate:
    input:
        lambda w: expand(f"{OUT}/{w.scene}/filtered/{{run_id}}.nc", run_id=run_ids(w.scene)),
    output:
        f"{OUT}/{{scene}}/study.nc",
    params:
        study=config,
    log:
        f"{OUT}/logs/aggregate/{{scene}}.log",
    conda:
        "../envs/sphstudy.yaml"
    script:
        "../scripts/aggregate.py"


rule peaks:
    input:
        f"{OUT}/{{scene}}/study.nc",
    output:
        f"{OUT}/{{scene}}/peaks.csv",
    params:
        post_window=config["peaks"]["post_window"],
    log:
        f"{OUT}/logs/peaks/{{scene}}.log",
    conda:
        "../envs/sphstudy.yaml"
    script:
        "../scripts/peaks.py"
