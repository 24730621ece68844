# One solver run per (scene, resolution, correction); every Π of the study comes out of
# it as the run's `ratio` dimension.  Its params are the run's full config and nothing
# else, so changing filters or report settings never reruns a solver job.


rule warm_up:
    output:
        WARM,
    params:
        study=SOLVER_STUDY,
    threads: config["threads"]
    log:
        f"{OUT}/logs/numba_warm_up.log",
    conda:
        "../envs/sphstudy.yaml"
    script:
        "../scripts/warm_up.py"


rule simulate:
    input:
        ancient(WARM),
    output:
        f"{OUT}/{{scene}}/runs/{{run_id}}.nc",
    params:
        study=SOLVER_STUDY,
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
