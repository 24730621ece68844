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
