"""Error metrics against the references: exact on synthetic signals placed on a real run."""

import math

import numpy as np
import pytest

import sphstudy
from sphstudy import accuracy, theory


@pytest.fixture(scope="module")
def wedge_run():
    return sphstudy.run("wedge2d", spacing=0.02, end_time=0.024, ratios="1,2",
                        correction="rusanov", snapshot_interval=0.004, progress=False)


def test_force_errors_are_zero_on_wagner_and_measure_the_band(wedge_run):
    ds = wedge_run.copy(deep=True)
    t = ds.time.values
    f_w = theory.wagner_force(t, 10.0, 3.0)
    ds["body_force"].loc[dict(body="wedge", axis="z")] = f_w / 2.0      # half model
    err = accuracy.wedge_force_errors(ds)
    assert err["wagner"] == pytest.approx(0.0, abs=1e-12) and err["band"] == 0.0
    ds["body_force"].loc[dict(body="wedge", axis="z")] = 0.25 * f_w     # half of Wagner
    err = accuracy.wedge_force_errors(ds)
    assert err["wagner"] == pytest.approx(0.5, rel=1e-9)
    assert err["band"] == pytest.approx(theory.MLM_FORCE_RATIO_10DEG - 0.5, rel=1e-9)


def test_force_at_a_time_on_wagner_raw_and_filtered(wedge_run):
    # the half model carrying exactly Wagner's force: zero error against Wagner at 10 ms,
    # MLM's ratio against MLM; CFC 1000 leaves a linear ramp unchanged (measured 2e-16)
    ds = wedge_run.copy(deep=True)
    f_w = theory.wagner_force(ds.time.values, 10.0, 3.0)
    ds["body_force"].loc[dict(body="wedge", axis="z")] = f_w / 2.0
    raw = accuracy.wedge_force_at(ds, 0.010)
    assert raw["force"] == pytest.approx(67.32e3, rel=1e-3)             # the notes' figure
    assert raw["wagner"] == pytest.approx(0.0, abs=1e-9)
    assert raw["mlm"] == pytest.approx(1.0 / theory.MLM_FORCE_RATIO_10DEG - 1.0, rel=1e-9)
    assert abs(accuracy.wedge_force_at(ds, 0.010, cfc=1000.0)["wagner"]) < 1e-6


def test_peak_errors_are_zero_on_a_pulse_of_the_reference_at_wagner_time(wedge_run):
    ds = wedge_run.copy(deep=True)
    t = ds.time.values
    ref = theory.zhao_faltinsen_peak_pressure(3.0)
    for k, s in enumerate((0.15, 0.30, 0.45)):
        tw = theory.wagner_contact_time(s * math.cos(math.radians(10.0)), 10.0, 3.0)
        tk = t[np.argmin(np.abs(t - tw))]
        pulse = ref * np.exp(-0.5 * ((t - tk) / 0.002) ** 2)     # broad: CFC 1000 keeps it
        ds["p_gauge"].loc[dict(ratio=2.0, gauge=f"P{k + 1}")] = pulse
    err = accuracy.wedge_peak_errors(ds, ratio=2.0)
    for name, e in err.items():
        assert e["peak_raw"] == pytest.approx(0.0, abs=1e-12)
        assert abs(e["peak_cfc"]) < 0.005
        assert abs(e["arrival"]) < 0.5 / 20000.0 / 0.0037     # half a sample at P1's 3.7 ms
        assert abs(e["arrival_cfc"]) < 0.5 / 20000.0 / 0.0037  # zero-phase filter: no delay
    assert np.isnan(accuracy.wedge_peak_errors(ds, cfc=None)["P1"]["arrival_cfc"])


def test_peak_positions_find_a_pressure_ridge_placed_ahead_of_wagner(wedge_run):
    # every snapshot's pressure replaced by a ridge across the face at 1.1 c_Wagner:
    # the peak is found in the one-spacing bin that holds it (|error| <= Δx = 20 mm)
    ds = wedge_run.copy(deep=True)
    t = ds.snapshot_time.values
    c_w = theory.wagner_half_width(t, 10.0, 3.0)
    x = np.abs(ds.snapshot_position.sel(axis="x").values)
    ridge = 1e5 * np.exp(-(((x - 1.1 * c_w[:, None]) / 0.03) ** 2))
    ds["snapshot_pressure"] = (ds.snapshot_pressure.dims, ridge)
    r = accuracy.wedge_peak_positions(ds)
    inside = r.c_wagner.values * 1.1 < 0.6 * math.cos(math.radians(10.0)) - 0.02
    assert inside.sum() >= 3
    err = r.x_peak.values[inside] - 1.1 * r.c_wagner.values[inside]
    assert np.abs(err).max() <= 0.02 + 1e-12
    assert np.allclose(r.lead.values, r.x_peak.values / r.c_wagner.values - 1.0)
    with pytest.raises(ValueError, match="snapshot_interval"):
        accuracy.wedge_peak_positions(ds.isel(snapshot_time=[-1]))


def test_metrics_of_a_real_coarse_run_are_finite(wedge_run):
    err = accuracy.wedge_peak_errors(wedge_run)
    assert all(np.isfinite(e["peak_raw"]) for e in err.values())
    assert np.isfinite(accuracy.wedge_force_errors(wedge_run)["wagner"])


def test_hydrostatic_gauge_error():
    # 20 particles over the depth, Π = 1: a few per cent at most right after the start
    # (a large Π reaches through the free surface and is biased low by design)
    ds = sphstudy.run("hydrostatic", spacing=0.05, end_time=0.2, sample_rate=10.0,
                      progress=False)
    base = accuracy.hydrostatic_gauge_error(ds, ratio=1.0)
    assert base < 0.05
    ds["p_gauge"][:] = ds["p_gauge"] * 1.1
    assert accuracy.hydrostatic_gauge_error(ds, ratio=1.0) > 0.1 - base - 1e-9


def test_hydrostatic_gauge_error_of_the_settled_mean():
    # an oscillation about the right value: a single sample sees its phase, the mean
    # over whole periods does not
    ds = sphstudy.run("hydrostatic", spacing=0.05, end_time=0.2, sample_rate=100.0,
                      progress=False)
    t = ds.time.values
    wave = 1.0 + 0.05 * np.cos(2 * np.pi * t / 0.04)    # samples 0.01-0.2 s: five periods
    for name, frac in (("P025", 0.25), ("P050", 0.5), ("P075", 0.75)):
        ds["p_gauge"].loc[dict(gauge=name)] = 9.81 * 1000.0 * frac * wave
    assert accuracy.hydrostatic_gauge_error(ds) == pytest.approx(0.05, rel=1e-6)
    assert accuracy.hydrostatic_gauge_error(ds, since=0.01) < 1e-12


def test_hydrostatic_gauge_error_against_the_tait_fluid():
    # gauges set to the still state of the run's Tait fluid: zero error against it, and
    # g d / (2 c0²) at the deepest gauge (0.75 H) against ρ0 g d
    ds = sphstudy.run("hydrostatic", spacing=0.05, end_time=0.1, sample_rate=20.0,
                      progress=False)
    c0 = float(ds.attrs["c0"])
    for name, frac in (("P025", 0.25), ("P050", 0.5), ("P075", 0.75)):
        ds["p_gauge"].loc[dict(gauge=name)] = theory.tait_hydrostatic_pressure(frac, c0=c0)
    assert accuracy.hydrostatic_gauge_error(ds, reference="tait") < 1e-12
    assert accuracy.hydrostatic_gauge_error(ds) == pytest.approx(9.81 * 0.75 / (2 * c0 ** 2),
                                                                 rel=1e-2)
    with pytest.raises(ValueError, match="reference"):
        accuracy.hydrostatic_gauge_error(ds, reference="exact")


def test_dam_break_front_error_on_a_synthetic_front():
    # a coarse dam break to T = 2.6 with snapshots every 0.01 s (T step 0.09); the
    # positions are then replaced by a front exactly on Martin & Moyce, and 10 % ahead
    ds = sphstudy.run("dam_break", spacing=0.025, end_time=0.3, snapshot_interval=0.01,
                      progress=False)
    front = accuracy.dam_break_front(ds)
    assert front["T"].values[0] == pytest.approx(0.01 * math.sqrt(2 * 9.81 / 0.25))
    assert np.all(np.diff(front.values) >= -1e-6)          # the surge only advances
    T = front["T"].values
    ref = np.interp(T, *theory.MARTIN_MOYCE_FRONT.T)
    for lead in (1.0, 1.1):
        x = ds.snapshot_position.values
        x[:, :, 0] = (lead * ref * 0.25)[:, None]
        ds["snapshot_position"] = (ds.snapshot_position.dims, x)
        assert accuracy.dam_break_front_error(ds) == pytest.approx(lead - 1.0, abs=1e-6)
    with pytest.raises(ValueError, match="snapshot_interval"):
        accuracy.dam_break_front_error(ds, window=(10.0, 11.0))


def test_dam_break_front_uses_the_column_width_the_lattice_filled():
    # Δx = 0.03 m does not divide a = 0.25 m: the lattice fills 8 spacings, 0.24 m, and
    # Z = x / a and T = t √(2g/a) are taken with that width (with 0.25 m, Z(0) = 0.90)
    ds = sphstudy.run("dam_break", spacing=0.03, end_time=0.02, snapshot_interval=0.01,
                      progress=False)
    a = 8 * 0.03
    front = accuracy.dam_break_front(ds)
    assert front["T"].values[0] == pytest.approx(0.01 * math.sqrt(2 * 9.81 / a))
    x0 = float(ds.snapshot_position.isel(snapshot_time=0).sel(axis="x").max())
    assert front.values[0] == pytest.approx(x0 / a)


def test_dam_break_time_shift_recovers_a_delayed_front():
    # a front exactly on Martin & Moyce but 0.2 earlier in T: the gate-corrected error
    # at ΔT = 0.2 is zero (to the float32 of the snapshots), and the fit finds the shift
    ds = sphstudy.run("dam_break", spacing=0.025, end_time=0.35, snapshot_interval=0.005,
                      progress=False)
    T = accuracy.dam_break_front(ds)["T"].values
    x = ds.snapshot_position.values
    x[:, :, 0] = (np.interp(T + 0.2, *theory.MARTIN_MOYCE_FRONT.T) * 0.25)[:, None]
    ds["snapshot_position"] = (ds.snapshot_position.dims, x)
    assert accuracy.dam_break_front_error(ds, time_shift=0.2) == pytest.approx(0.0, abs=1e-6)
    assert accuracy.dam_break_front_error(ds) > 0.1            # raw, the front leads
    assert accuracy.dam_break_time_shift(ds) == pytest.approx(0.2, abs=0.01)
    with pytest.raises(ValueError, match="end_time"):
        accuracy.dam_break_time_shift(ds, window=(1.0, 3.0))


def test_the_wedge_references_of_the_study_plots():
    # Wagner's force is linear in t, the MLM band's lower edge 0.84 of it at 10°, and the
    # half model's force is doubled; Wagner's pressure at x is 0 before c(t) reaches x, its
    # peak capped at the jet-root value ½ ρ ċ², and decays towards the keel value ρ V ċ
    from sphstudy import theory
    from sphstudy.accuracy import force_reference, pressure_reference
    params = {"deadrise": 10.0, "velocity": 3.0, "symmetric": True}
    t = np.linspace(0.0, 0.02, 201)
    f = force_reference("wedge2d", params, t)
    np.testing.assert_allclose(f["wagner"], theory.wagner_force(t, 10.0, 3.0))
    np.testing.assert_allclose(f["mlm"], theory.MLM_FORCE_RATIO_10DEG * f["wagner"])
    assert f["factor"] == 2.0
    assert force_reference("wedge2d", {**params, "deadrise": 20.0}, t)["mlm"] is None
    assert force_reference("flat_plate2d", params, t) is None
    x = 0.15 * np.cos(np.radians(10.0))
    p = pressure_reference("wedge2d", params, x=x, t=t)
    arrival = float(theory.wagner_contact_time(x, 10.0, 3.0))
    assert p["arrival"] == pytest.approx(arrival)
    assert np.all(p["pressure"][t < arrival] == 0.0)
    assert p["pressure"].max() == pytest.approx(theory.wagner_peak_pressure(10.0, 3.0))
    c_dot = float(theory.wagner_half_width(1.0, 10.0, 3.0))
    assert p["pressure"][-1] < 1.5 * 1000.0 * 3.0 * c_dot
