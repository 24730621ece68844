# sphstudy parameter study: scene × resolution × correction solver runs, Π inside each run.
# the default study, unless --configfile names another (which then replaces it instead of
# being merged into it key by key)
if not workflow.overwrite_configfiles:

    configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/gauges.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/benchmark.smk"
include: "workflow/rules/evidence.smk"


rule all:
    input:
        study_outputs(),
