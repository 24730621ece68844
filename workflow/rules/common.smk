# Config validation and the sweep table.  The schema checks the study's structure;
# sphstudy.study.check_study checks the physics (scenes, Π, corrections, every run's
# config) so that a bad value fails here, before any job starts, naming the key.
import json

from snakemake.utils import min_version, validate

from sphstudy.config import ConfigError
from sphstudy.study import check_study, finest_resolution, run_config

min_version("8.0")


validate(config, "../schemas/config.schema.yaml")
try:
    RUNS = check_study(config)
except ConfigError as exc:
    raise ValueError(f"invalid study config: {exc}") from None

OUT = config["out"]
RUN_BY_ID = {(r.scene, r.run_id): r for r in RUNS}
SCENES = list(config["scenes"])


# one warm-up record per (scene, correction): the warm_up rule's output
WARM_RECORD = f"{OUT}/logs/numba_warm_up/{{scene}}/{{correction}}.txt"


def warm_file(wildcards):
    """The warm-up record of a run's (scene, correction).  One file per pair, with no
    params: a new scene or correction adds a warm-up job instead of rerunning the one
    warm-up, which Snakemake 9 would run alone and leave the new solver jobs, behind an
    ancient() input, to a second call (snakemake/snakemake#4166)."""
    run = study_run(wildcards)
    return WARM_RECORD.format(scene=run.scene, correction=run.correction)


# Params as canonical JSON, so that key order or filter/report edits in the config never
# look like a parameter change to Snakemake.
def run_study(wildcards):
    """The part of the study that makes one run, as canonical JSON: its scene entry cut to
    its resolution and to replicates up to its own, its correction, the ratios and the
    scene modules.  The simulate job rebuilds the run from it, and it changes only when
    something this run depends on does."""
    run = study_run(wildcards)
    entry = dict(config["scenes"][run.scene], resolutions=[run.resolution],
                 replicates=run.replicate + 1)
    part = {"scenes": {run.scene: entry}, "corrections": [run.correction],
            "ratios": config["ratios"], "scene_modules": config.get("scene_modules", [])}
    return json.dumps(part, sort_keys=True)


def run_ids(scene, *, first_only=False):
    """File stems of a scene's runs; ``first_only``: the first replicate of each
    configuration only (the time-history dataset holds one run per configuration)."""
    return [r.run_id for r in RUNS if r.scene == scene and not (first_only and r.replicate)]


def study_run(wildcards):
    return RUN_BY_ID[(wildcards.scene, wildcards.run_id)]


def report_gauges(scene):
    return config["report"]["gauges"][scene]


def study_outputs():
    out = [f"{OUT}/benchmarks.csv"]
    for scene in SCENES:
        out += [f"{OUT}/{scene}/study.nc", f"{OUT}/{scene}/peaks.csv",
                f"{OUT}/{scene}/plots/pressure_fields.png",
                f"{OUT}/{scene}/plots/body_force.png"]
        for g in report_gauges(scene):
            out += [f"{OUT}/{scene}/plots/peaks_vs_ratio_{g}.png",
                    f"{OUT}/{scene}/plots/histories_{g}.png",
                    f"{OUT}/{scene}/plots/gauge_vs_contact_{g}.png"]
    return out


def finest(scene):
    return finest_resolution(config, scene)
