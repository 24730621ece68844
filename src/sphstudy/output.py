"""The result contract of a run: the dataset's layout, its one reader, and the one atomic
writer of every file the project writes (netCDF, CSV, PNG, VTU, checkpoints).

A run dataset has diagnostics on ``time``, gauge/contact/body records on ``time``
(``LOADS``), particle snapshots on ``snapshot_time × particle × axis``, SI units in the
attributes and the full config as JSON in ``attrs["config"]``, read back by
:func:`run_config_of` (and its two views :func:`scene_params`, :func:`solver_settings`);
a study file's shared scene parameters by :func:`study_scene_params`.
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
from pathlib import Path
from xml.etree import ElementTree as ET

import meshio
import numpy as np
import xarray as xr

from ._version import __version__

#: units are UDUNITS strings; a pair is (2D, 3D): a 2D run holds quantities per unit depth
DIAGNOSTICS = {
    "kinetic_energy": (("J m-1", "J"), "kinetic energy of the fluid"),
    "total_mass": (("kg m-1", "kg"), "total fluid mass"),
    "max_speed": ("m/s", "largest fluid particle speed"),
    "min_density": ("kg/m^3", "smallest fluid density"),
    "max_density": ("kg/m^3", "largest fluid density"),
    "dt": ("s", "last time step"),
    "retired": ("1", "spray particles retired after leaving the domain above spray_z"),
}


LOADS = {
    "p_gauge": (("ratio", "gauge"), "Pa", "gauge pressure relative to p0 (NaN while dry)"),
    "kernel_sum": (("ratio", "gauge"), "1", "Shepard denominator sum_j V_j W(r_gj, hg)"),
    "gauge_position": (("gauge", "axis"), "m", "gauge position"),
    "p_contact": (("segment",), "Pa", "contact normal force over contact area"),
    "body_force": (("body", "axis"), ("N m-1", "N"), "hydrodynamic force on the body"),
    "body_moment": (("body",), ("N m m-1", "N m"),
                    "hydrodynamic pitch moment about the reference point, x-to-z positive"),
    "body_position": (("body", "axis"), "m", "body reference point"),
    "body_velocity": (("body", "axis"), "m/s", "body reference point velocity"),
    "body_angle": (("body",), "rad", "body pitch, counter-clockwise in the x-z plane"),
}


def _unit(unit, dim: int) -> str:
    """The UDUNITS string of ``unit`` (one string, or a (2D, 3D) pair) in ``dim`` D."""
    return unit if isinstance(unit, str) else unit[0 if dim == 2 else 1]


def _depth_comment(unit) -> dict:
    """CF comment of a quantity per unit depth (a (2D, 3D) unit pair)."""
    return {} if isinstance(unit, str) else {"comment": "per unit depth (y) in a 2D run"}


def _time_coord(dim: str, times, long_name: str) -> tuple:
    """A CF time coordinate on ``dim``: elapsed simulated time (s) from t = 0; the samples'
    ``time`` is the dataset's T axis."""
    axis = {"axis": "T"} if dim == "time" else {}
    return (dim, times, {"units": "s", "long_name": long_name, "standard_name": "time",
                         **axis})


def _label_coords(axes) -> dict:
    return {"axis": ("axis", axes, {"long_name": "Cartesian component (2D: x-z plane)"})}


def run_config_of(ds: xr.Dataset) -> dict:
    """The config a run dataset was made with: {"scene", "params", "solver"} (its
    ``config`` attribute, :meth:`~sphstudy.config.RunConfig.to_json`)."""
    return json.loads(ds.attrs["config"])


def scene_params(ds: xr.Dataset) -> dict:
    """The scene parameters a run dataset was made with."""
    return run_config_of(ds)["params"]


def solver_settings(ds: xr.Dataset) -> dict:
    """The solver settings a run dataset was made with."""
    return run_config_of(ds)["solver"]


def study_scene_params(ds: xr.Dataset) -> dict:
    """The scene parameters shared by the runs of a study file (its ``scene_params``
    attribute, written by :func:`sphstudy.study.filter_run` without the resolution)."""
    return json.loads(ds.attrs["scene_params"])


def run_dataset(config, scene, sim, *, times, records, loads, snapshot_times, snapshots,
                wall_time: float, threads: int) -> xr.Dataset:
    """Assemble a run's result: ``records`` and ``loads`` are one dict per sample time
    (``times``, s), ``snapshots`` one dict per ``snapshot_times`` entry; ``wall_time`` (s)
    and ``threads`` are recorded in the attributes."""
    ds = _dataset(config, scene, sim, times, records, snapshot_times, snapshots, wall_time,
                  threads)
    return ds.merge(_loads_dataset(scene, sim, loads, times))


def _loads_dataset(scene, sim, loads, times) -> xr.Dataset:
    axes = ["x", "z"] if scene.dimension == 2 else ["x", "y", "z"]
    data = {}
    for name, (dims, unit, long_name) in LOADS.items():
        values = np.stack([rec[name] for rec in loads], axis=-1)
        data[name] = xr.DataArray(values, dims=(*dims, "time"),
                                  attrs={"units": _unit(unit, scene.dimension),
                                         "long_name": long_name, **_depth_comment(unit)})
    centers = np.array([sim.to_world(s.body, np.asarray(s.center, float))[0]
                        for s in scene.segments]).reshape(len(scene.segments), scene.dimension)
    data["segment_center"] = xr.DataArray(centers, dims=("segment", "axis"), attrs={
        "units": "m", "long_name": "contact segment centre at t = 0"})
    area = ("m", "m2")
    data["segment_area"] = xr.DataArray(
        np.array([s.area for s in scene.segments], float), dims="segment",
        attrs={"units": _unit(area, scene.dimension), "long_name": "contact area",
               **_depth_comment(area)})
    coords = {"ratio": ("ratio", np.asarray(scene.ratios, float),
                        {"units": "1", "long_name": "gauge size ratio hg / h"}),
              "gauge": ("gauge", [g.name for g in scene.gauges], {"long_name": "gauge name"}),
              "segment": ("segment", [s.name for s in scene.segments],
                          {"long_name": "contact panel name"}),
              "body": ("body", [b.name for b in scene.bodies], {"long_name": "rigid body name"}),
              **_label_coords(axes), "time": _time_coord("time", times, "simulated time")}
    return xr.Dataset(data, coords=coords)


def _dataset(config, scene, sim, times, records, snaps, snapshots, wall, threads) -> xr.Dataset:
    axes = ["x", "z"] if scene.dimension == 2 else ["x", "y", "z"]
    data = {}
    for name, (unit, long_name) in DIAGNOSTICS.items():
        data[name] = xr.DataArray(np.array([r[name] for r in records]), dims="time",
                                  attrs={"units": _unit(unit, scene.dimension),
                                         "long_name": long_name, **_depth_comment(unit)})
    dim, n, nb = scene.dimension, scene.n_fluid, scene.n_boundary
    if snapshots:
        stack = {k: np.stack([s[k] for s in snapshots]) for k in snapshots[0]}
    else:                     # a run file written while the run goes, before its first one
        stack = {}
        for prefix, m in (("", n), ("boundary_", nb)):
            stack.update({f"{prefix}position": np.zeros((0, m, dim)),
                          f"{prefix}velocity": np.zeros((0, m, dim)),
                          f"{prefix}pressure": np.zeros((0, m)),
                          f"{prefix}density": np.zeros((0, m))})
    for prefix, index, what in (("", "particle", "fluid particle"),
                                ("boundary_", "boundary_particle", "wall or body particle")):
        for name, unit, vector in (("position", "m", True), ("velocity", "m/s", True),
                                   ("pressure", "Pa", False), ("density", "kg/m^3", False)):
            dims = ("snapshot_time", index, "axis") if vector else ("snapshot_time", index)
            long_name = f"{what} {name}" + (" relative to p0" if name == "pressure" else "")
            if prefix and name in ("pressure", "density"):
                long_name += " (the wall state extrapolated from the fluid)"
            data[f"snapshot_{prefix}{name}"] = xr.DataArray(
                stack[prefix + name], dims=dims, attrs={"units": unit, "long_name": long_name})
    # which structure each boundary particle belongs to: 0 a fixed wall, k + 1 body k
    kind = np.zeros(nb, dtype=np.int32)
    start = scene.n_wall
    for k, body in enumerate(scene.bodies):
        kind[start:start + body.local.shape[0]] = k + 1
        start += body.local.shape[0]
    data["boundary_body"] = xr.DataArray(kind, dims="boundary_particle", attrs={
        "units": "1", "long_name": "structure of the boundary particle: 0 a fixed wall, "
        "k + 1 the body k of the body coordinate"})
    c = sim.constants()
    ds = xr.Dataset(data, coords={
        "time": _time_coord("time", times, "simulated time"),
        "snapshot_time": _time_coord("snapshot_time", snaps,
                                     "simulated time of the particle snapshot"),
        "particle": ("particle", np.arange(scene.n_fluid),
                     {"long_name": "fluid particle id", "units": "1"}),
        "boundary_particle": ("boundary_particle", np.arange(nb),
                              {"long_name": "wall and body particle index (walls first, "
                                            "then each body's)", "units": "1"}),
        **_label_coords(axes)})
    ds.attrs.update({
        "Conventions": "CF-1.8", "title": f"sphstudy run of scene {scene.name}",
        "scene": scene.name, "dimension": scene.dimension, "spacing": scene.spacing,
        "spacing_units": "m", "h": c.h, "h_units": "m", "c0": c.c0, "c0_units": "m/s",
        "rho0": config.solver.rho0, "rho0_units": "kg/m^3", "gravity": config.solver.gravity,
        "gravity_units": "m/s^2", "gravity_direction": "-z",
        "correction": config.solver.correction,
        "n_fluid": scene.n_fluid,
        "n_wall": scene.n_wall, "steps": sim.steps, "wall_time_s": wall,
        "loop_time_s": sim.loop_time, "threads": threads,
        # the half model's planes, whose mirrored fluid the body loads include
        "symmetry_planes": ", ".join(f"{'xyz'[s.axis]} = {s.at:g} m" for s in scene.symmetry),
        "sphstudy_version": __version__, "config": config.to_json()})
    return ds




def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike):
    """Yield a temporary path beside ``path`` (same suffix); on success flush it to disk
    and rename it to ``path``.

    A writer killed or failing inside the block leaves no file under the final name, so
    nothing that looks complete is ever half written; the fsync before the rename means a
    crash of the machine cannot leave a complete name over incomplete data either.  The
    file gets the permissions of an ordinary new file (0666 less the umask), not the
    temporary file's 0600.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}",
                               dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def partial_path(path: str | os.PathLike) -> Path:
    """Where a run writing ``FILE.nc`` keeps what it has so far: ``FILE.partial.nc``."""
    path = Path(path)
    return path.with_name(path.name[:-3] + ".partial.nc" if path.name.endswith(".nc")
                          else path.name + ".partial.nc")


def write_netcdf(ds: xr.Dataset, path: str | os.PathLike, *, compress: bool = True) -> Path:
    """Write ``ds`` to ``path`` atomically (temporary file in the same folder, then rename),
    its numeric variables zlib-compressed (lossless, level 4) unless ``compress`` is false
    (the partial files a run rewrites while it goes)."""
    encoding = {name: {"zlib": True, "complevel": 4} for name, v in ds.data_vars.items()
                if compress and v.dtype.kind in "fiub" and v.ndim > 0}
    with atomic_output(path) as tmp:
        ds.to_netcdf(tmp, engine="netcdf4", encoding=encoding)
    return Path(path)


def write_vtk(ds: xr.Dataset, folder: str | os.PathLike) -> list[Path]:
    """One ``.vtu`` point cloud per particle snapshot of ``ds`` (meshio) and a ParaView
    ``.pvd`` collection listing them with their physical times (s); returns the ``.vtu``
    paths.

    Every frame holds the fluid and the wall and body particles.  Point data: velocity
    (m/s), pressure (Pa), density (kg/m³) (for walls and bodies the extrapolated wall
    state), the particle id (fluid ids, then n_fluid + the boundary index) and its type
    (0 fluid, 1 fixed wall, 2 + k body k).  2D positions are written with y = 0 so that
    ParaView shows the x–z plane.  Open ``<scene>.pvd`` in ParaView to play the frames at
    their times.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    n = ds.sizes["particle"]
    nb = ds.sizes.get("boundary_particle", 0)
    cells = [("vertex", np.arange(n + nb).reshape(-1, 1))]
    ids = np.arange(n + nb, dtype=np.int64)      # snapshots are stored in particle-id order
    kind = np.zeros(n + nb, dtype=np.int32)
    if nb:
        kind[n:] = 1 + ds["boundary_body"].values

    def frame(name, k):
        a = ds[f"snapshot_{name}"].values[k]
        if nb:
            a = np.concatenate([a, ds[f"snapshot_boundary_{name}"].values[k]])
        return a.astype(np.float64)

    for k, t in enumerate(ds["snapshot_time"].values):
        pos, vel = frame("position", k), frame("velocity", k)
        if pos.shape[1] == 2:
            pos = np.column_stack([pos[:, 0], np.zeros(n + nb), pos[:, 1]])
            vel = np.column_stack([vel[:, 0], np.zeros(n + nb), vel[:, 1]])
        mesh = meshio.Mesh(pos, cells, point_data={
            "velocity": vel, "pressure": frame("pressure", k),
            "density": frame("density", k), "id": ids, "type": kind})
        path = folder / f"{ds.attrs['scene']}_{k:05d}.vtu"
        with atomic_output(path) as tmp:
            mesh.write(tmp, file_format="vtu")
        paths.append(path)
    _write_pvd(folder / f"{ds.attrs['scene']}.pvd", paths, ds["snapshot_time"].values)
    return paths


def _write_pvd(path: Path, frames: list[Path], times: np.ndarray) -> None:
    """ParaView collection file: one DataSet per frame with its time (s)."""
    root = ET.Element("VTKFile", type="Collection", version="0.1", byte_order="LittleEndian")
    coll = ET.SubElement(root, "Collection")
    for frame, t in zip(frames, times):
        ET.SubElement(coll, "DataSet", timestep=repr(float(t)), group="", part="0",
                      file=frame.name)
    ET.indent(root)
    with atomic_output(path) as tmp:
        ET.ElementTree(root).write(tmp, encoding="utf-8", xml_declaration=True)
