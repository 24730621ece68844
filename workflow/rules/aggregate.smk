# One dataset per scene (resolution × correction × filter × ratio × gauge × time, the
# first replicate of each configuration) and the peak table of every run.


rule aggregate:
    input:
        lambda w: expand(f"{OUT}/{w.scene}/filtered/{{run_id}}.nc",
                         run_id=run_ids(w.scene, first_only=True)),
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


# every replicate's peaks, from the filtered runs (their sample times differ, so they do
# not share the study dataset's time axis)
rule peaks:
    input:
        lambda w: expand(f"{OUT}/{w.scene}/filtered/{{run_id}}.nc", run_id=run_ids(w.scene)),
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
