"""The Snakemake study: lint, dry runs of every config, the quick study end to end, reruns."""

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml

from ..cf import cf_problems

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def _copy_workflow(tmp: Path) -> Path:
    for name in ("Snakefile", "config", "workflow", "examples"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp / name)
    return tmp


def _snakemake(cwd: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run([*SNAKEMAKE, *args], cwd=cwd, capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise AssertionError(proc.stdout[-3000:] + proc.stderr[-3000:])
    return proc


def _write_config(tmp: Path, name: str, **changes) -> str:
    cfg = yaml.safe_load((tmp / "config" / "quick.yaml").read_text())
    cfg.update(changes)
    path = tmp / "config" / name
    path.write_text(yaml.safe_dump(cfg, sort_keys=True))    # key order differs from quick.yaml
    return str(path.relative_to(tmp))


@pytest.fixture(scope="module")
def quick_study(tmp_path_factory):
    tmp = _copy_workflow(tmp_path_factory.mktemp("study"))
    _snakemake(tmp, "--cores", "2", "--configfile", "config/quick.yaml")
    return tmp


def test_lint_and_dry_runs_of_all_configs(tmp_path):
    tmp = _copy_workflow(tmp_path)
    lint = _snakemake(tmp, "--lint")
    assert "Congratulations" in lint.stdout + lint.stderr
    for cfg in ("config.yaml", "quick.yaml", "paper.yaml"):
        _snakemake(tmp, "-n", "--cores", "2", "--configfile", f"config/{cfg}")
    # a scene registered by a user module takes part like a built-in one
    user = _write_config(tmp, "user.yaml", scene_modules=["examples/user_scene.py"],
                         scenes={"step_tank": {"resolutions": [0.05, 0.04],
                                               "params": {"end_time": 0.1}}},
                         report={"ratio": 1, "filter": "raw", "gauges": {"step_tank": ["ABOVE"]},
                                 "snapshot_time": {"step_tank": 0.05}})
    dry = _snakemake(tmp, "-n", "--cores", "2", "--configfile", user).stdout
    assert "step_tank/runs/spacing0.04_none.nc" in dry
    # so does a scene file, under the name the study gives it
    files = _write_config(tmp, "files.yaml",
                          scenes={"my_wedge": {"file": "examples/wedge10.yaml",
                                               "resolutions": [0.01]}},
                          report={"ratio": 2, "filter": "raw", "gauges": {"my_wedge": ["P2"]},
                                  "snapshot_time": {"my_wedge": 0.01}})
    dry = _snakemake(tmp, "-n", "--cores", "2", "--configfile", files).stdout
    assert "my_wedge/runs/spacing0.01_none.nc" in dry
    # the evidence rules are not part of `all`; they run by name
    dry = _snakemake(tmp, "-n", "--cores", "2", "evidence").stdout
    assert "cost_vs_error" in dry and "stability" in dry


@pytest.mark.parametrize("changes,key", [
    ({"scenes": {"wedge3d": {"resolutions": [0.02]}}}, "scenes"),
    ({"ratios": []}, "ratios"),
    ({"ratios": [0.5, 2]}, "ratios"),
    ({"corrections": ["none", "xsph"]}, "correction"),
    ({"scenes": {"wedge2d": {"resolutions": [0.02], "replicates": 0}}}, "replicates"),
])
def test_bad_config_fails_before_any_job_naming_the_key(tmp_path, changes, key):
    tmp = _copy_workflow(tmp_path)
    proc = _snakemake(tmp, "-n", "--configfile", _write_config(tmp, "bad.yaml", **changes),
                      check=False)
    assert proc.returncode != 0
    text = proc.stdout + proc.stderr
    assert f"'{key}'" in text or f"['{key}']" in text, text[-2000:]
    assert not (tmp / "results").exists()


def test_bad_evidence_grid_fails_before_any_job_naming_the_key(tmp_path):
    tmp = _copy_workflow(tmp_path)
    grids = yaml.safe_load((tmp / "config" / "evidence.yaml").read_text())
    grids["wedge_ladder"][0]["corrections"] = ["none", "xsph"]
    (tmp / "config" / "bad_evidence.yaml").write_text(yaml.safe_dump(grids))
    proc = _snakemake(tmp, "-n", "evidence", "--config",
                      "evidence_config=config/bad_evidence.yaml", check=False)
    assert proc.returncode != 0 and "'corrections'" in proc.stdout + proc.stderr
    grids["wedge_ladder"][0] = {"spacing": [0.01]}                  # misspelt key
    (tmp / "config" / "bad_evidence.yaml").write_text(yaml.safe_dump(grids))
    proc = _snakemake(tmp, "-n", "evidence", "--config",
                      "evidence_config=config/bad_evidence.yaml", check=False)
    assert proc.returncode != 0 and "'spacing'" in proc.stdout + proc.stderr


@pytest.mark.slow
def test_evidence_is_one_job_per_run_concatenated_in_plan_order(tmp_path):
    # a tiny grid (about half a minute): two wedge rungs of two perturbed runs each, one
    # dam-break rung, one correction's stress map at one point per axis
    tmp = _copy_workflow(tmp_path)
    shutil.copy(ROOT / "tests" / "workflow" / "evidence_tiny.yaml", tmp / "config")
    run = _snakemake(tmp, "--cores", "2", "evidence", "--config",
                     "evidence_config=config/evidence_tiny.yaml")
    text = run.stdout + run.stderr
    assert "evidence_run" in text and text.count("rule evidence_run") == 2 * 2 + 1 + 4
    out = tmp / "results" / "evidence_tiny"
    ladder = pd.read_csv(out / "cost_vs_error.csv")
    assert list(ladder.spacing_m) == [0.03, 0.03, 0.025, 0.025]
    assert list(ladder.sample_rate_hz) == [10000, 10010] * 2 and set(ladder.series) == {"rusanov"}
    assert len(pd.read_csv(out / "dam_break_ladder.csv")) == 1
    stress = pd.read_csv(out / "stability.csv")
    assert list(stress.sweep) == ["c0_factor", "alpha", "speed", "speed", "resolution"]
    assert (stress.status == "stable").all()
    for png in ("cost_vs_error.png", "stability.png"):
        assert (out / png).stat().st_size > 10_000
    # nothing left to do: a second call runs no job
    again = _snakemake(tmp, "-n", "--cores", "2", "evidence", "--config",
                       "evidence_config=config/evidence_tiny.yaml")
    assert "Nothing to be done" in again.stdout + again.stderr


@pytest.mark.slow
def test_quick_study_dataset_has_the_documented_structure(quick_study):
    out = quick_study / "results" / "quick"
    ds = xr.open_dataset(out / "wedge2d" / "study.nc")
    assert ds.p_gauge.dims == ("resolution", "correction", "filter", "ratio", "gauge", "time")
    assert ds.p_contact.dims == ("resolution", "correction", "filter", "segment", "time")
    assert list(ds.filter.values) == ["raw", "cfc1000"] and list(ds.ratio.values) == [1.0, 2.0]
    assert sorted(ds.correction.values) == ["none", "rusanov"]
    np.testing.assert_allclose(sorted(ds.resolution.values), [0.015, 0.02])
    assert ds.p_gauge.attrs["units"] == "Pa" and ds.time.attrs["units"] == "s"
    assert ds.resolution.attrs["units"] == "m" and ds.attrs["Conventions"] == "CF-1.8"
    assert "quick" in ds.attrs["history"] or "wedge2d" in ds.attrs["history"]
    assert cf_problems(ds) == []
    # the geometry and the body's load travel with the pressures (2D: per unit depth)
    assert set(ds.body_force.dims) == {"resolution", "correction", "body", "axis", "time"}
    assert ds.body_force.attrs["units"] == "N m-1" and "gauge_position" in ds
    assert {"segment_center", "body_position"} <= set(ds.data_vars)
    # NaN exactly where the gauge is dry (kernel sum below the dry threshold, 0.1)
    dry = ds.kernel_sum.transpose("resolution", "correction", "ratio", "gauge", "time") < 0.1
    for flt in ds.filter.values:
        np.testing.assert_array_equal(np.isnan(ds.p_gauge.sel(filter=flt).values), dry.values)
    peaks = (out / "wedge2d" / "peaks.csv").read_text().splitlines()
    assert peaks[0].startswith("scene,resolution,correction,method,gauge,ratio,filter,"
                               "peak_pressure_Pa,peak_time_s,post_peak_mean_Pa")
    # res × corr × filter × (Π×gauge + panels) × the 2 replicates
    assert len(peaks) - 1 == 2 * 2 * 2 * (2 * 3 + 3) * 2
    # each row carries the reference (Wagner, 357 kPa at 10°, 3 m/s) and its error, and a
    # gauge row what an ideal gauge of its size reads in Wagner's flow: below the root
    # pressure, and lower for the larger Π (theory.wagner_gauge_peak)
    table = pd.read_csv(out / "wedge2d" / "peaks.csv")
    np.testing.assert_allclose(table.reference_Pa, 357e3, rtol=0.005)
    np.testing.assert_allclose(table.peak_error, table.peak_pressure_Pa / table.reference_Pa - 1)
    gauges = table[table.method == "gauge"]
    assert gauges.ideal_gauge_Pa.notna().all() and table[table.method == "contact"
                                                        ].ideal_gauge_Pa.isna().all()
    assert (gauges.ideal_gauge_Pa < table.reference_Pa[0]).all()
    one = gauges[(gauges.gauge == "P2") & (gauges.correction == "none")
                 & (gauges.resolution == 0.02) & (gauges["filter"] == "raw")
                 & (gauges.replicate == 0)]
    assert one.sort_values("ratio").ideal_gauge_Pa.is_monotonic_decreasing
    # the second replicate ran at a 5e-4 higher sample rate (10 005 Hz), which cuts its
    # steps elsewhere: the same configuration, other peaks (the perturbation acts), the
    # same ideal reading; the dataset holds the first replicate only
    assert sorted(table.replicate.unique()) == [0, 1]
    np.testing.assert_allclose(sorted(table.sample_rate_Hz.unique()), [10000.0, 10005.0])
    keys = ["resolution", "correction", "method", "gauge", "ratio", "filter"]
    pair = table[table.replicate == 0].merge(table[table.replicate == 1], on=keys)
    assert len(pair) == len(table) // 2
    assert (pair.peak_pressure_Pa_x != pair.peak_pressure_Pa_y).any()
    np.testing.assert_allclose(pair.ideal_gauge_Pa_x, pair.ideal_gauge_Pa_y)
    assert ds.attrs["replicate"] == 0
    for png in ("peaks_vs_ratio_P1", "histories_P1", "gauge_vs_contact_P1", "pressure_fields",
                "body_force"):
        assert (out / "wedge2d" / "plots" / f"{png}.png").stat().st_size > 10_000
    assert (out / "benchmarks.csv").read_text().count("\n") == 1 + 2 * 2 * 2 + 2
    # every solver job's log follows its run: the start line, progress lines, the end
    logs = sorted((out / "logs" / "simulate" / "wedge2d").glob("*.log"))
    assert len(logs) == 8
    for log in logs:
        text = log.read_text()
        assert "INFO sphstudy.run: wedge2d:" in text and "(100 %)" in text
        assert text.count("particle-steps/s") >= 5


@pytest.mark.slow
def test_changing_filters_or_report_reruns_no_solver_job(quick_study):
    for name, changes in (("filters.yaml", {"filters": ["raw", "cfc600"]}),
                          ("report.yaml", {"report": {"ratio": 1, "filter": "raw",
                                                      "gauges": {"wedge2d": ["P2"],
                                                                 "flat_plate2d": ["xi0.40"]},
                                                      "snapshot_time": {"wedge2d": 0.006,
                                                                        "flat_plate2d": 0.01}}})):
        dry = _snakemake(quick_study, "-n", "--cores", "2", "--configfile",
                         _write_config(quick_study, name, **changes)).stdout
        table = dry.split("Job stats:")[1].split("total")[0].splitlines()[3:]
        jobs = [line.split()[0] for line in table if line.strip()]
        assert "simulate" not in jobs and "warm_up" not in jobs, dry[-1500:]
        assert jobs, dry[-1500:]


@pytest.mark.slow
def test_growing_the_grid_runs_only_the_new_solver_jobs(quick_study):
    # a solver job's params are its own config and the part of the study that makes it,
    # so a third replicate or a new resolution adds jobs without rerunning the old ones;
    # a new correction adds its own warm-up per scene, and its runs come in the same call
    # (with one warm-up for the study, Snakemake 9.27 reran it alone and left the new
    # runs to a second call, snakemake/snakemake#4166)
    quick = yaml.safe_load((quick_study / "config" / "quick.yaml").read_text())
    wedge = quick["scenes"]["wedge2d"]
    for name, changes, new_jobs in (
            ("more_replicates.yaml", {"scenes": dict(quick["scenes"],
                                                     wedge2d=dict(wedge, replicates=3))},
             {"simulate": 2 * 2}),
            ("more_resolutions.yaml",
             {"scenes": dict(quick["scenes"],
                             wedge2d=dict(wedge, resolutions=[0.02, 0.015, 0.025]))},
             {"simulate": 2 * 2}),
            # the wedge's 2 resolutions × 2 replicates and the plate's one run
            ("more_corrections.yaml", {"corrections": ["none", "rusanov", "riemann"]},
             {"simulate": 2 * 2 + 1, "warm_up": 2})):
        dry = _snakemake(quick_study, "-n", "--cores", "2", "--configfile",
                         _write_config(quick_study, name, **changes)).stdout
        table = dry.split("Job stats:")[1].split("total")[0].splitlines()[3:]
        counts = {line.split()[0]: int(line.split()[1]) for line in table if line.strip()}
        assert {k: counts.get(k, 0) for k in ("simulate", "warm_up")} == \
            dict({"warm_up": 0}, **new_jobs), dry[-1500:]


@pytest.mark.slow
def test_a_study_of_a_users_scene_module_runs_end_to_end(tmp_path):
    # the solver and warm-up jobs run in their own processes: they must import the study's
    # scene_modules as the Snakefile does (before, warm-up refused 'step_tank' as unknown),
    # warm up with a sample rate the coarse tank's ms-long step allows (it asked for 10 kHz
    # at a 0.48 ms step), and a gauge without a contact panel gets its plot without one
    tmp = _copy_workflow(tmp_path)
    user = _write_config(tmp, "user.yaml", out="results/user",
                         scene_modules=["examples/user_scene.py"],
                         scenes={"step_tank": {"resolutions": [0.05],
                                               "params": {"end_time": 0.05,
                                                          "sample_rate": 1000}}},
                         corrections=["none"], filters=["raw"],
                         report={"ratio": 1, "filter": "raw",
                                 "gauges": {"step_tank": ["ABOVE"]},
                                 "snapshot_time": {"step_tank": 0.02}},
                         peaks={"post_window": 0.01})
    _snakemake(tmp, "--cores", "2", "--configfile", user)
    out = tmp / "results" / "user" / "step_tank"
    table = pd.read_csv(out / "peaks.csv")
    # the gauge above the step, 0.15 m below the surface, reads ρ0 g × its depth; its peak
    # carries the start-up oscillation of a tank released at rest at this coarse spacing
    # (+4 % measured), so 10 %
    above = table[(table.gauge == "ABOVE") & (table.ratio == 1.0)].peak_pressure_Pa.iloc[0]
    assert abs(above / (1000 * 9.81 * 0.15) - 1) < 0.10
    for png in ("peaks_vs_ratio_ABOVE", "histories_ABOVE", "gauge_vs_contact_ABOVE"):
        assert (out / "plots" / f"{png}.png").stat().st_size > 10_000


@pytest.mark.slow
def test_html_report_of_the_quick_study(quick_study):
    report = quick_study / "report.html"
    _snakemake(quick_study, "--configfile", "config/quick.yaml", "--report", str(report))
    assert report.stat().st_size > 100_000


def _descendants(pid: int) -> list[int]:
    table = subprocess.run(["ps", "-eo", "pid=,ppid="], capture_output=True, text=True).stdout
    children: dict[int, list[int]] = {}
    for line in table.splitlines():
        p, pp = map(int, line.split())
        children.setdefault(pp, []).append(p)
    out, todo = [], [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            out.append(c)
            todo.append(c)
    return out


@pytest.mark.slow
def test_killed_study_job_resumes_when_snakemake_is_rerun(tmp_path):
    import os
    import signal
    import time

    from sphstudy.study import simulate, study_run_by_id

    tmp = _copy_workflow(tmp_path)
    cfg = _write_config(tmp, "kill.yaml", checkpoint_every=1.0, corrections=["none"],
                        scenes={"wedge2d": {"resolutions": [0.012],
                                            "params": {"end_time": 0.012}}},
                        report={"ratio": 2, "filter": "raw", "gauges": {"wedge2d": ["P1"]},
                                "snapshot_time": {"wedge2d": 0.012}})
    args = [*SNAKEMAKE, "--cores", "2", "--configfile", cfg]
    proc = subprocess.Popen(args, cwd=tmp, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    run_dir = tmp / "results" / "quick" / "wedge2d" / "runs"
    ckpt = run_dir / "spacing0.012_none.nc.ckpt.npz"
    deadline = time.time() + 300
    while not ckpt.exists() and proc.poll() is None and time.time() < deadline:
        time.sleep(0.05)
    assert ckpt.exists() and proc.poll() is None, "no checkpoint while the job ran"
    for pid in [proc.pid, *_descendants(proc.pid)]:     # snakemake and its job processes
        os.kill(pid, signal.SIGKILL)
    proc.wait()
    assert not (run_dir / "spacing0.012_none.nc").exists()
    _snakemake(tmp, "--unlock", "--configfile", cfg)
    _snakemake(tmp, *args[3:])
    log = (tmp / "results" / "quick" / "logs" / "simulate" / "wedge2d" /
           "spacing0.012_none.log").read_text()
    assert "resuming from checkpoint" in log and "resumed at t =" in log and not ckpt.exists()
    # the resumed run is bit for bit the uninterrupted one
    study = yaml.safe_load((tmp / cfg).read_text())
    ref = tmp_path / "ref.nc"
    simulate(study, study_run_by_id(study, "wedge2d", "spacing0.012_none"), out=ref, threads=1)
    with xr.open_dataset(ref) as a, xr.open_dataset(run_dir / "spacing0.012_none.nc") as b:
        for v in a.data_vars:
            np.testing.assert_array_equal(a[v].values, b[v].values, err_msg=v)
