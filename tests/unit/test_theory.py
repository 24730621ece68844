"""Reference formulas against the numbers in shared/reference/README.md §1–2."""

import pytest

from sphstudy import theory


def test_wagner_wedge_numbers_for_ten_degrees_at_three_metres_per_second():
    # the reference values are quoted to 4 significant digits
    assert theory.wagner_peak_pressure(10.0, 3.0) == pytest.approx(357.1e3, rel=2e-4)
    for t, f in ((0.005, 33.66e3), (0.010, 67.32e3), (0.020, 134.63e3)):
        assert theory.wagner_force(t, 10.0, 3.0) == pytest.approx(f, rel=2e-4)
    for x, t in ((0.1, 3.742e-3), (0.2, 7.484e-3), (0.3, 11.225e-3)):
        assert theory.wagner_contact_time(x, 10.0, 3.0) == pytest.approx(t, rel=2e-4)


def test_smiley_band():
    assert theory.SMILEY_RUN4_PEAK_BAND == (3.0e5, 4.0e5)
