"""Where a run stops: samples and snapshots merged without duplicates; output file modes."""

import numpy as np
import pytest

from sphstudy.run import sample_times, snapshot_times, stop_times


def test_snapshots_on_samples_do_not_record_a_sample_twice():
    # 0.005 k and j / 400 are equal in exact arithmetic but differ in the last bit for
    # some k (0.015 vs 3 / 200 ...): a plain union held 147 stops for 141 samples
    times = sample_times(0.35, 400.0)
    snaps = snapshot_times(float(times[-1]), 0.005)
    stops = stop_times(times, snaps)
    assert np.array_equal(stops, times[1:])              # every snapshot is on a sample
    off = snapshot_times(float(times[-1]), 0.0041)        # mostly between samples
    stops = stop_times(times, off)
    assert np.all(np.diff(stops) > 1e-12)
    assert np.all(np.isin(times[1:], stops))
    assert np.abs(off[:, None] - stops[None, :]).min(axis=1).max() <= 1e-12


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o002, 0o664), (0o077, 0o600)])
def test_outputs_get_the_users_umask_not_the_temporary_files_0600(tmp_path, umask, mode):
    # collaborators on a shared folder read results: a file is 0666 less the umask, as any
    # new file, for the netCDF writer and every other file through atomic_output
    import os

    import xarray as xr

    from sphstudy.output import atomic_output, write_netcdf
    old = os.umask(umask)
    try:
        nc = write_netcdf(xr.Dataset({"x": ("t", [1.0, 2.0])}), tmp_path / "a.nc")
        with atomic_output(tmp_path / "b.csv") as tmp:
            tmp.write_text("a,b\n1,2\n")
    finally:
        os.umask(old)
    assert (nc.stat().st_mode & 0o777) == mode
    assert ((tmp_path / "b.csv").stat().st_mode & 0o777) == mode


def test_a_running_run_streams_its_samples_to_a_partial_file(tmp_path):
    # while `sphstudy run` goes, FILE.partial.nc is rewritten atomically at each progress
    # line and snapshot: it opens with xarray at any moment and holds the samples so far on
    # the final file's time axis; once FILE.nc is written the partial file is gone
    import subprocess
    import sys
    import time

    import xarray as xr

    out = tmp_path / "dam.nc"
    partial = tmp_path / "dam.partial.nc"
    cmd = [sys.executable, "-m", "sphstudy.cli", "run", "dam_break", "--set", "spacing=0.01",
           "--set", "end_time=0.4", "--set", "snapshot_interval=0.1", "--set", "threads=1",
           "--quiet", "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    seen = []
    while proc.poll() is None:
        try:
            inode = partial.stat().st_ino
            with xr.open_dataset(partial) as ds:
                seen.append((ds.sizes["time"], float(ds.time[-1]),
                             ds.sizes["snapshot_time"]))
        except FileNotFoundError:              # not there yet, or removed at the end
            pass
        except OSError:
            # netCDF-C opens the path twice (once for the magic number, then in HDF5):
            # a rename or the final unlink between the two shows as an HDF error.  That
            # is the reader's race, not a broken file; a file still there under the same
            # inode that does not open is a broken file
            if partial.exists() and partial.stat().st_ino == inode:
                raise
        time.sleep(0.05)
    _, err = proc.communicate()
    assert proc.returncode == 0, err
    assert len(seen) >= 2 and seen[0][1] < 0.4
    assert all(b >= a for a, b in zip(seen, seen[1:]))       # it grows
    with xr.open_dataset(out) as ds:
        final_time = ds.time.values
        assert ds.sizes["snapshot_time"] == 4
    n, t_last, _ = seen[-1]
    np.testing.assert_allclose(final_time[n - 1], t_last)    # the same time axis
    assert not partial.exists()


def test_a_shifted_sample_rate_perturbs_the_run_by_fractions_of_a_step():
    # a study's replicates (sphstudy.study.replicate_shift: 0, 5e-4, 1e-3, …) record at
    # the scene's rate × (1 + shift); the steps are cut at the sample times, so the same
    # physics is integrated along other steps and the records differ by round-off to
    # truncation error, never by more than the run's own accuracy (here the still tank's
    # hydrostatic reading, same to 1 % of ρgH)
    import sphstudy
    from sphstudy.filters import sample_rate_of
    from sphstudy.study import replicate_shift

    assert [replicate_shift(k) for k in range(4)] == [0.0, 5e-4, 1e-3, 1.5e-3]
    base = sphstudy.run("hydrostatic", spacing=0.1, end_time=0.05, sample_rate=1000.0,
                        progress=False)
    shifted = sphstudy.run("hydrostatic", spacing=0.1, end_time=0.05, sample_rate=1000.0,
                           sample_rate_shift=-5e-4, progress=False)
    assert sample_rate_of(base.time.values) == pytest.approx(1000.0, rel=1e-9)
    assert sample_rate_of(shifted.time.values) == pytest.approx(999.5, rel=1e-9)
    assert shifted.attrs["steps"] != base.attrs["steps"] or not np.array_equal(
        shifted.p_gauge.values[..., -1], base.p_gauge.values[..., -1])
    rho_g_h = 1000.0 * 9.81 * 1.0
    np.testing.assert_allclose(shifted.p_gauge.values[..., -1], base.p_gauge.values[..., -1],
                               atol=0.01 * rho_g_h)
