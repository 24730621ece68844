# Plots (PNG) for the study and for `snakemake --report`.


rule plot_peaks:
    input:
        peaks=f"{OUT}/{{scene}}/peaks.csv",
        study=f"{OUT}/{{scene}}/study.nc",
    output:
        report(f"{OUT}/{{scene}}/plots/peaks_vs_ratio_{{gauge}}.png",
               caption="../report/peaks_vs_ratio.rst", category="{scene}",
               subcategory="peak pressure vs gauge ratio"),
    log:
        f"{OUT}/logs/report/{{scene}}_peaks_{{gauge}}.log",
    conda:
        "../envs/sphstudy.yaml"
    script:
        "../scripts/plot_peaks.py"


rule plot_histories:
    input:
        f"{OUT}/{{scene}}/study.nc",
    output:
        histories=report(f"{OUT}/{{scene}}/plots/histories_{{gauge}}.png",
                         caption="../report/histories.rst", category="{scene}",
                         subcategory="time histories"),
        contact=report(f"{OUT}/{{scene}}/plots/gauge_vs_contact_{{gauge}}.png",
                       caption="../report/gauge_vs_contact.rst", category="{scene}",
                       subcategory="gauge vs contact pressure"),
    params:
        ratio=config["report"]["ratio"],
        filter=config["report"]["filter"],
    log:
        f"{OUT}/logs/report/{{scene}}_histories_{{gauge}}.log",
    conda:
        "../envs/sphstudy.yaml"
    script:
        "../scripts/plot_histories.py"


rule plot_fields:
    input:
        lambda w: expand(f"{OUT}/{w.scene}/runs/{{run_id}}.nc",
                         run_id=[r.run_id for r in RUNS if r.scene == w.scene
                                 and r.resolution == finest(w.scene) and not r.replicate]),
    output:
        report(f"{OUT}/{{scene}}/plots/pressure_fields.png",
               caption="../report/pressure_fields.rst", category="{scene}",
               subcategory="pressure fields"),
    params:
        time=lambda w: config["report"]["snapshot_time"][w.scene],
    log:
        f"{OUT}/logs/report/{{scene}}_fields.log",
    conda:
        "../envs/sphstudy.yaml"
    script:
        "../scripts/plot_fields.py"


rule plot_force:
    input:
        f"{OUT}/{{scene}}/study.nc",
    output:
        report(f"{OUT}/{{scene}}/plots/body_force.png",
               caption="../report/body_force.rst", category="{scene}",
               subcategory="slamming force"),
    log:
        f"{OUT}/logs/report/{{scene}}_force.log",
    conda:
        "../envs/sphstudy.yaml"
    script:
        "../scripts/plot_force.py"
