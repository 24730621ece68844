"""Reliability: bad input at the edge, checkpoint and resume, atomic outputs, determinism."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from sphstudy.checkpoint import CheckpointError
from sphstudy.cli import main
from sphstudy.config import ConfigError
from sphstudy.study import check_study

# (scene, --set items, the field the one-line message must name)
BAD_CLI = [
    ("wedge2d", ["end_time=0"], "end_time"),
    ("wedge2d", ["end_time=-1"], "end_time"),
    ("wedge2d", ["end_time=nan"], "end_time"),
    ("wedge2d", ["cfl=inf"], "cfl"),
    ("wedge2d", ["cfl=0"], "cfl"),
    ("wedge2d", ["ratios=0.5,2"], "ratios"),
    ("wedge2d", ["ratios="], "ratios"),
    ("wedge2d", ["spacng=0.01"], "spacng"),             # did-you-mean
    ("wedge2d", ["sample_rate=2e6"], "sample_rate"),     # above what the time step resolves
    ("wedge2d", ["gauges=0.1,0.9"], "gauges"),           # gauge off the face
    ("wedge2d", ["deadrise=60"], "deadrise"),
    ("wedge2d", ["velocity=0"], "velocity"),
    ("wedge2d", ["correction=xsph"], "correction"),
    ("wedge2d", ["threads=0"], "threads"),
    ("wedge2d", ["h_factor=3"], "h_factor"),
    ("wedge2d", ["symmetric=maybe"], "symmetric"),
    ("wedge2d", ["tank_depth=0.1"], "tank_depth"),       # the wedge would hit the bottom
    ("wedge2d", ["alpha=nan"], "alpha"),
    ("wedge2d", ["c0=-5"], "c0"),
    ("wedge2d", ["spacing=0.2"], "spacing"),
    ("flat_plate2d", ["b_over_s=2"], "b_over_s"),
    ("flat_plate2d", ["vertical=falling"], "vertical"),
    ("flat_plate2d", ["tank_depth=0.05"], "tank_depth"),  # the plate would hit the bottom
    ("flat_plate2d", ["gauges=0.4,1.2"], "gauges"),       # gauge beyond the plate
    ("flat_plate2d", ["pitch=abc"], "pitch"),
    ("ditching3d", ["spacing=0.1"], "spacing"),
    ("ditching3d", ["contact_area=1.0"], "contact_area"),
    ("ditching3d", ["wall_alpha=2"], "wall_alpha"),
    ("hydrostatic", ["dimension=4"], "dimension"),
    ("hydrostatic", ["shepard_every=0"], "shepard_every"),
    ("no_such_scene", [], "scene"),
    ("dam_break", ["spacing"], "spacing"),
]


@pytest.mark.parametrize("scene,sets,field", BAD_CLI)
def test_bad_cli_input_exits_2_names_the_field_and_writes_nothing(tmp_path, capsys, scene,
                                                                   sets, field):
    out = tmp_path / "run.nc"
    args = ["run", scene, "--out", str(out), "--checkpoint", str(tmp_path / "c.npz")]
    for s in sets:
        args += ["--set", s]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and f"'{field}'" in err, err
    assert not list(tmp_path.iterdir())


def _study(**changes):
    study = {"scenes": {"wedge2d": {"resolutions": [0.02]}}, "corrections": ["none"],
             "ratios": [1, 2], "filters": ["raw", "cfc1000"]}
    study.update(changes)
    return study


@pytest.mark.parametrize("changes,field", [
    ({"scenes": {"wedge3d": {"resolutions": [0.02]}}}, "scenes"),
    ({"ratios": []}, "ratios"),
    ({"ratios": [0.5]}, "ratios"),
    ({"corrections": ["xsph"]}, "correction"),
    ({"filters": ["raw", "cfc2000"]}, "filters"),
    ({"filters": ["raw", "lowpass"]}, "filters"),
    ({"scenes": {"wedge2d": {"resolutions": [-0.01]}}}, "spacing"),
    ({"scenes": {"wedge2d": {"resolutions": [0.02], "params": {"deadrize": 10}}}}, "deadrize"),
])
def test_bad_study_config_names_the_key(changes, field):
    with pytest.raises(ConfigError, match=f"'{field}'"):
        check_study(_study(**changes))


RUN = ["run", "dam_break", "--quiet", "--set", "spacing=0.02", "--set", "end_time=0.4",
       "--set", "threads=2"]


def _cli(tmp, *args):
    return subprocess.Popen([sys.executable, "-m", "sphstudy.cli", *RUN, *args], cwd=tmp,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _same_run_files(a: Path, b: Path) -> None:
    with xr.open_dataset(a) as x, xr.open_dataset(b) as y:
        assert set(x.data_vars) == set(y.data_vars)
        for v in x.data_vars:
            np.testing.assert_array_equal(x[v].values, y[v].values, err_msg=v)
        ignore = {"wall_time_s", "loop_time_s"}
        assert {k: v for k, v in x.attrs.items() if k not in ignore} == \
               {k: v for k, v in y.attrs.items() if k not in ignore}


@pytest.mark.slow
def test_killed_run_resumes_bitwise_and_identical_runs_are_identical(tmp_path):
    ref = _cli(tmp_path, "--out", "ref.nc")
    assert ref.wait(timeout=300) == 0, ref.stderr.read()
    again = _cli(tmp_path, "--out", "again.nc")
    assert again.wait(timeout=300) == 0
    _same_run_files(tmp_path / "ref.nc", tmp_path / "again.nc")       # determinism
    ckpt = tmp_path / "run.ckpt.npz"
    args = ("--out", "resumed.nc", "--checkpoint", str(ckpt), "--checkpoint-sim", "0.05",
            "--resume")
    victim = _cli(tmp_path, *args)
    deadline = time.time() + 240
    while not ckpt.exists() and victim.poll() is None and time.time() < deadline:
        time.sleep(0.02)
    assert ckpt.exists() and victim.poll() is None, "no checkpoint before the run ended"
    os.kill(victim.pid, signal.SIGKILL)
    victim.wait()
    assert not (tmp_path / "resumed.nc").exists()          # nothing that looks complete
    resumed = _cli(tmp_path, *args)
    assert resumed.wait(timeout=300) == 0, resumed.stderr.read()
    _same_run_files(tmp_path / "ref.nc", tmp_path / "resumed.nc")
    assert not ckpt.exists()                                # removed once the run is complete


def test_truncated_corrupted_or_foreign_checkpoints_are_refused(tmp_path, capsys):
    import importlib

    import sphstudy
    runmod = importlib.import_module("sphstudy.run")

    ckpt = tmp_path / "c.npz"

    class Stop(Exception):
        pass

    def save_once(*args, **kwargs):
        original(*args, **kwargs)
        raise Stop

    original = runmod.save_checkpoint
    runmod.save_checkpoint = save_once
    try:
        with pytest.raises(Stop):
            sphstudy.run("hydrostatic", spacing=0.1, end_time=0.5, sample_rate=20.0,
                         progress=False, checkpoint=str(ckpt), checkpoint_sim=0.1)
    finally:
        runmod.save_checkpoint = original
    good = ckpt.read_bytes()
    # another config must not resume from it
    with pytest.raises(CheckpointError, match="another config"):
        sphstudy.run("hydrostatic", spacing=0.1, end_time=0.6, sample_rate=20.0,
                     progress=False, checkpoint=str(ckpt), resume=True)
    ckpt.write_bytes(good[: len(good) // 2])                       # truncated
    with pytest.raises(CheckpointError, match="unreadable"):
        sphstudy.run("hydrostatic", spacing=0.1, end_time=0.5, sample_rate=20.0,
                     progress=False, checkpoint=str(ckpt), resume=True)
    bad = bytearray(good)
    bad[len(bad) // 2] ^= 0xFF                                      # one flipped byte
    ckpt.write_bytes(bytes(bad))
    out = tmp_path / "run.nc"
    code = main(["run", "hydrostatic", "--quiet", "--set", "spacing=0.1", "--set",
                 "end_time=0.5", "--set", "sample_rate=20", "--checkpoint", str(ckpt),
                 "--resume", "--out", str(out)])
    assert code == 4 and not out.exists()
    err = capsys.readouterr().err
    assert "checkpoint" in err and ("corrupted" in err or "unreadable" in err)
