"""Writing results: atomic netCDF files and VTK particle files for ParaView."""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path

import meshio
import numpy as np
import xarray as xr


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike):
    """Yield a temporary path beside ``path`` (same suffix); rename it to ``path`` on success.

    A writer killed or failing inside the block leaves no file under the final
    name, so nothing that looks complete is ever half written.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}",
                               dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_netcdf(ds: xr.Dataset, path: str | os.PathLike) -> Path:
    """Write ``ds`` to ``path`` atomically (temporary file in the same folder, then rename)."""
    with atomic_output(path) as tmp:
        ds.to_netcdf(tmp, engine="netcdf4")
    return Path(path)


def write_vtk(ds: xr.Dataset, folder: str | os.PathLike) -> list[Path]:
    """One ``.vtu`` point cloud per particle snapshot of ``ds`` (meshio), returns the paths.

    2D positions are written with y = 0 so that ParaView shows the x–z plane.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    n = ds.sizes["particle"]
    cells = [("vertex", np.arange(n).reshape(-1, 1))]
    for k, t in enumerate(ds["snapshot_time"].values):
        pos = ds["snapshot_position"].values[k].astype(np.float64)
        vel = ds["snapshot_velocity"].values[k].astype(np.float64)
        if pos.shape[1] == 2:
            pos = np.column_stack([pos[:, 0], np.zeros(n), pos[:, 1]])
            vel = np.column_stack([vel[:, 0], np.zeros(n), vel[:, 1]])
        mesh = meshio.Mesh(pos, cells, point_data={
            "velocity": vel, "pressure": ds["snapshot_pressure"].values[k].astype(np.float64),
            "density": ds["snapshot_density"].values[k].astype(np.float64)})
        path = folder / f"{ds.attrs['scene']}_{k:05d}.vtu"
        with atomic_output(path) as tmp:
            mesh.write(tmp, file_format="vtu")
        paths.append(path)
    return paths
