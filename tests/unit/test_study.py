"""The study's sweep table: replicates of a configuration, their run ids and settings."""

from pathlib import Path

import pandas as pd
import pytest
import yaml

from sphstudy.config import ConfigError
from sphstudy.study import check_study, peak_spread, run_config, study_runs, warm_up

ROOT = Path(__file__).resolve().parents[2]


def _study(**wedge):
    study = yaml.safe_load((ROOT / "config" / "quick.yaml").read_text())
    study["scenes"]["wedge2d"].update(wedge)
    return study


def test_replicates_run_each_configuration_at_shifted_sample_rates():
    study = _study(replicates=3)
    runs = [r for r in study_runs(study) if r.scene == "wedge2d"]
    assert len(runs) == 2 * 2 * 3                               # res × corr × replicates
    ids = [r.run_id for r in runs if r.resolution == 0.02 and r.correction == "none"]
    # the first replicate keeps the plain file stem, so a study's earlier runs stay valid
    assert ids == ["spacing0.02_none", "spacing0.02_none_r1", "spacing0.02_none_r2"]
    shifts = [run_config(study, r).solver.sample_rate_shift for r in runs[:3]]
    assert shifts == [0.0, 5e-4, 1e-3]
    # the plate, without the key, runs once per configuration
    assert {r.replicate for r in study_runs(study) if r.scene == "flat_plate2d"} == {0}


@pytest.mark.parametrize("bad", [0, 21, 1.5, True])
def test_a_bad_replicate_count_is_refused_naming_the_key(bad):
    with pytest.raises(ConfigError, match=r"'scenes\.wedge2d\.replicates'"):
        check_study(_study(replicates=bad))


def test_the_spread_of_a_peak_table_is_mean_std_and_count_over_the_replicates():
    rows = pd.DataFrame({"scene": "wedge2d", "resolution": 0.01, "correction": "riemann",
                         "method": ["gauge"] * 3 + ["contact"], "gauge": "P1",
                         "ratio": [2.0, 2.0, 2.0, float("nan")], "filter": "raw",
                         "peak_pressure_Pa": [300e3, 330e3, 315e3, 200e3],
                         "reference_Pa": 357e3, "ideal_gauge_Pa": [277e3] * 3 + [float("nan")],
                         "replicate": [0, 1, 2, 0]})
    out = peak_spread(rows)
    gauge = out[out.method == "gauge"].iloc[0]
    assert gauge.runs == 3 and gauge.peak_mean_Pa == pytest.approx(315e3)
    assert gauge.peak_std_Pa == pytest.approx(15e3)             # sample σ (ddof 1)
    assert gauge.ideal_gauge_Pa == 277e3
    contact = out[out.method == "contact"].iloc[0]              # Π is NaN for a panel
    assert contact.runs == 1 and pd.isna(contact.peak_std_Pa)


def test_a_warm_up_for_a_pair_the_study_lacks_is_refused():
    # the workflow warms one (scene, correction) per job: a pair outside the study would
    # compile nothing and leave its runs to compile at once, so it fails instead
    with pytest.raises(ValueError, match="no \\(scene, correction\\) of the study"):
        warm_up(_study(), threads=1, scenes=["wedge2d"], corrections=["riemann"])
