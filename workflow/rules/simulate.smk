# One solver run per (scene, resolution, correction, replicate); every Π of the study
# comes out of it as the run's `ratio` dimension.  Its params are the run's full config
# and the part of the study that makes it, nothing else: changing filters or report
# settings never reruns a solver job.  Adding resolutions or replicates runs only the new
# ones; a new correction or scene runs its own warm-up and its runs (see warm_file).


rule warm_up:
    output:
        WARM_RECORD,
    wildcard_constraints:
        scene="[^/]+",
        correction="[^/]+",
    threads: config["threads"]
    log:
        f"{OUT}/logs/numba_warm_up/{{scene}}/{{correction}}.log",
    conda:
        "../envs/sphstudy.yaml"
    script:
        "../scripts/warm_up.py"


rule simulate:
    input:
        ancient(warm_file),
    output:
        f"{OUT}/{{scene}}/runs/{{run_id}}.nc",
    params:
        study=run_study,
        run=lambda w: study_run(w).run_id,
        # the run's full config (scene defaults included): a changed default reruns it
        config=lambda w: run_config(config, study_run(w)).to_json(),
    threads: config["threads"]
    log:
        f"{OUT}/logs/simulate/{{scene}}/{{run_id}}.log",
    benchmark:
        f"{OUT}/benchmarks/{{scene}}/{{run_id}}.tsv"
    conda:
        "../envs/sphstudy.yaml"
    script:
        "../scripts/simulate.py"
