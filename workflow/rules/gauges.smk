# Per-run gauge post-processing: raw and filtered gauge and contact pressures.


rule filter_gauges:
    input:
        f"{OUT}/{{scene}}/runs/{{run_id}}.nc",
    output:
        f"{OUT}/{{scene}}/filtered/{{run_id}}.nc",
    params:
        filters=config["filters"],
        resolution=lambda w: study_run(w).resolution,
        replicate=lambda w: study_run(w).replicate,
    log:
        f"{OUT}/logs/filter_gauges/{{scene}}/{{run_id}}.log",
    conda:
        "../envs/sphstudy.yaml"
    script:
        "../scripts/filter_gauges.py"
