"""A scene registered from user code is a first-class citizen: sphstudy.run, the command
line (a fresh process) and a study all take it, with the same validation as built-ins."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import sphstudy
from sphstudy import study
from sphstudy.fields import ConfigError
from sphstudy.scenes import SCENES, Scene, get_scene, import_scene_module, register
from sphstudy.theory import hydrostatic_pressure

EXAMPLE = Path(__file__).parents[2] / "examples" / "user_scene.py"


@pytest.fixture(scope="module", autouse=True)
def step_tank():
    import_scene_module(str(EXAMPLE))
    import_scene_module(str(EXAMPLE))            # a second import registers nothing twice
    return get_scene("step_tank")


def test_registered_scene_runs_and_its_gauges_read_hydrostatics(step_tank):
    # 10 √(H/g) after a hydrostatic start at H/Δx = 20: the gauges, one above the rigid step
    # (depth 0.15 m) and one beside it (0.25 m), average the last 20 samples.  Both lie
    # deeper than 3h = 0.1125 m, where the project's hydrostatic tolerance is 1 %
    # (measured: +0.3 % and +0.5 %)
    ds = sphstudy.run("step_tank", spacing=0.025, progress=False)
    p = ds.p_gauge.sel(ratio=1.0).isel(time=slice(-20, None)).mean("time")
    depth = np.array([0.5 - 0.35, 0.5 - 0.25])
    np.testing.assert_allclose(p.values, hydrostatic_pressure(depth), rtol=0.01)
    assert ds.attrs["scene"] == "step_tank" and ds.sizes["body"] == 1


def test_registered_scene_runs_from_the_command_line_in_a_fresh_process(tmp_path):
    out = tmp_path / "step.nc"
    cmd = [sys.executable, "-m", "sphstudy.cli", "run", "--import", str(EXAMPLE), "step_tank",
           "--set", "spacing=0.05", "--set", "end_time=0.1", "--quiet", "--out", str(out)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    with xr.open_dataset(out) as ds:
        assert ds.attrs["scene"] == "step_tank"
    bad = subprocess.run(cmd[:-2] + ["--set", "step_height=0.6", "--out",
                                     str(tmp_path / "bad.nc")], capture_output=True, text=True)
    assert bad.returncode == 2 and "'step_height'" in bad.stderr
    assert not (tmp_path / "bad.nc").exists()
    listed = subprocess.run([sys.executable, "-m", "sphstudy.cli", "scenes", "--import",
                             str(EXAMPLE)], capture_output=True, text=True)
    assert "step_tank" in listed.stdout and "wedge2d" in listed.stdout


def test_registered_scene_runs_in_a_study(tmp_path):
    cfg = {"scene_modules": [str(EXAMPLE)], "corrections": ["none"], "ratios": [1, 2],
           "filters": ["raw"],
           "scenes": {"step_tank": {"resolutions": [0.05], "params": {"end_time": 0.1}}}}
    runs = study.check_study(cfg)
    assert [r.run_id for r in runs] == ["spacing0.05_none"]
    path = study.simulate(cfg, runs[0], out=tmp_path / "run.nc", threads=1)
    with xr.open_dataset(path) as ds:
        assert list(ds.ratio.values) == [1.0, 2.0]
    assert study.finest_resolution(cfg, "step_tank") == 0.05


def test_register_refuses_what_is_not_a_scene_and_a_taken_name(step_tank):
    with pytest.raises(TypeError):
        register(object())
    with pytest.raises(ValueError, match="already registered"):
        register(type(step_tank)())
    assert register(type(step_tank)(), replace=True) is SCENES["step_tank"]

    class NoResolution(Scene):
        name = "no_resolution"
        Params = type(step_tank).Params
        RESOLUTION = "b_over_s"

    with pytest.raises(ValueError, match="RESOLUTION"):
        register(NoResolution())


def test_a_missing_scene_module_is_a_config_error():
    with pytest.raises(ConfigError, match="nowhere.py"):
        import_scene_module("nowhere.py")
    with pytest.raises(ConfigError, match="no_such_module"):
        import_scene_module("no_such_module")
