"""Reading a scene file: the YAML's keys checked one by one into a
:class:`~sphstudy.scenes.file_content.SceneFile`; the mesh (trimesh) and a motion table (CSV)
it names are read here too.  Every bad key raises :class:`~sphstudy.fields.ConfigError` with
one line naming it (``body.motion.velocity``) and its allowed values; the keys are
documented in ``docs/scene_files.md``."""

from __future__ import annotations

import difflib
import math
from pathlib import Path
from typing import Any

import numpy as np

from ..fields import ConfigError
from ..geometry import mesh_problem, polygon_area, polygon_is_simple
from .base import Motion, frozen_array
from .file_content import (AXES, DOFS, FACES, OPTIONAL, REQUIRED, SYMMETRY_FACE, BodyFile,
                           PanelFile, SceneFile)


class _Reader:
    """Checks on the raw YAML values; every error names the dotted key and the file."""

    def __init__(self, source: str):
        self.source = source

    def fail(self, key: str, value: Any, why: str) -> ConfigError:
        shown = repr(value)
        if len(shown) > 60:
            shown = shown[:57] + "..."
        return ConfigError(f"{self.source}: field '{key}' = {shown}: {why}")

    def mapping(self, raw: Any, key: str, *, required=(), optional=()) -> dict:
        if not isinstance(raw, dict):
            raise self.fail(key, raw, f"must be a mapping with keys {', '.join(required + optional)}")
        allowed = tuple(required) + tuple(optional)
        for k in raw:
            if k not in allowed:
                close = difflib.get_close_matches(str(k), allowed, n=1)
                hint = f"; did you mean '{close[0]}'?" if close else ""
                where = f"{key}.{k}" if key else str(k)
                raise ConfigError(f"{self.source}: unknown field '{where}'; allowed: "
                                  f"{', '.join(allowed)}{hint}")
        for k in required:
            if k not in raw:
                where = f"{key}.{k}" if key else k
                raise ConfigError(f"{self.source}: field '{where}' is missing (required)")
        return raw

    def number(self, raw: Any, key: str, *, lo: float | None = None, hi: float | None = None,
               lo_open: bool = False, unit: str = "") -> float:
        text = f"[{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}]"
        if lo_open:
            text = "(" + text[1:]
        text += f" {unit}" if unit else ""
        if isinstance(raw, bool) or not isinstance(raw, (int, float)) or not math.isfinite(raw):
            raise self.fail(key, raw, f"must be a finite number in {text}")
        if (lo is not None and (raw <= lo if lo_open else raw < lo)) or \
                (hi is not None and raw > hi):
            raise self.fail(key, raw, f"must be in {text}")
        return float(raw)

    def vector(self, raw: Any, key: str, dim: int, *, unit: str = "m") -> np.ndarray:
        if not isinstance(raw, (list, tuple)) or len(raw) != dim:
            raise self.fail(key, raw, f"must be a list of {dim} numbers ({unit}) for "
                                      f"dimension {dim}")
        return np.array([self.number(v, f"{key}[{i}]", unit=unit) for i, v in enumerate(raw)])

    def flag(self, raw: Any, key: str) -> bool:
        if not isinstance(raw, bool):
            raise self.fail(key, raw, "must be true or false")
        return raw

    def names(self, raw: Any, key: str, choices: tuple) -> tuple:
        if not isinstance(raw, (list, tuple)) or any(v not in choices for v in raw):
            raise self.fail(key, raw, f"must be a list of {', '.join(choices)}")
        if len(set(raw)) != len(raw):
            raise self.fail(key, raw, "lists a name twice")
        return tuple(raw)

    def file(self, raw: Any, key: str, base: Path) -> Path:
        """An existing file named by ``raw``, relative to ``base`` unless absolute."""
        path = Path(self.text(raw, key))
        path = path if path.is_absolute() else base / path
        if not path.is_file():
            raise self.fail(key, raw, f"no such file ({path})")
        return path

    def text(self, raw: Any, key: str) -> str:
        if not isinstance(raw, str) or not raw.strip():
            raise self.fail(key, raw, "must be a non-empty string")
        return raw.strip()

def _parse_motion(r: _Reader, raw: Any, dim: int, position: np.ndarray | None, angle: float,
                  base: Path) -> Motion:
    key = "body.motion"
    if raw is None or raw == "fixed":
        return Motion()
    m = r.mapping(raw, key, optional=("velocity", "table", "free", "mass", "inertia",
                                      "gravity", "omega"))
    if "table" in m:
        if set(m) - {"table"}:
            raise r.fail(key, raw, "a motion table takes no other keys")
        return _motion_table(r, m["table"], dim, position, angle, base)
    if "free" in m:
        free = r.names(m["free"], f"{key}.free", DOFS[dim])
        if not free:
            raise r.fail(f"{key}.free", m["free"], f"must list at least one of "
                                                   f"{', '.join(DOFS[dim])}")
        if "mass" not in m:
            raise ConfigError(f"{r.source}: field '{key}.mass' is missing (required with "
                              f"'free', kg, kg/m in 2D)")
        mass = r.number(m["mass"], f"{key}.mass", lo=0.0, lo_open=True, unit="kg")
        if "pitch" in free and "inertia" not in m:
            raise ConfigError(f"{r.source}: field '{key}.inertia' is missing (required when "
                              f"'pitch' is free, kg m^2 about the shape's origin)")
        inertia = r.number(m.get("inertia", 1.0), f"{key}.inertia", lo=0.0, lo_open=True,
                           unit="kg m^2")
        velocity = (r.vector(m["velocity"], f"{key}.velocity", dim, unit="m/s")
                    if "velocity" in m else np.zeros(dim))
        omega = r.number(m.get("omega", 0.0), f"{key}.omega", unit="rad/s")
        gravity = r.flag(m.get("gravity", True), f"{key}.gravity")
        return Motion.dynamic(velocity=velocity, mass=mass, inertia=inertia, omega=omega,
                              free=tuple(d in free for d in DOFS[dim]), gravity=gravity)
    for k in ("mass", "inertia", "gravity"):
        if k in m:
            raise r.fail(f"{key}.{k}", m[k], "only a free body ('free') takes it")
    if "velocity" not in m:
        raise ConfigError(f"{r.source}: field '{key}' needs 'velocity', 'table' or 'free'")
    velocity = r.vector(m["velocity"], f"{key}.velocity", dim, unit="m/s")
    omega = r.number(m.get("omega", 0.0), f"{key}.omega", unit="rad/s")
    if omega == 0.0:
        return Motion.constant_velocity(position, velocity, angle=angle)
    # position and pitch are linear in time: a two-row table is exact
    return Motion.from_function(lambda s: (position + s * velocity, velocity, angle + omega * s,
                                           omega), np.array([0.0, 1e6]))


def _motion_table(r: _Reader, raw: Any, dim: int, position: np.ndarray | None, angle: float,
                  base: Path) -> Motion:
    """A prescribed motion from a CSV file with a header: t (s), x, [y,] z (m) of the shape's
    origin and optionally pitch (deg); velocities are its central differences."""
    import pandas as pd

    key = "body.motion.table"
    path = r.file(raw, key, base)
    try:
        table = pd.read_csv(path, skipinitialspace=True)
    except (ValueError, pd.errors.ParserError) as exc:
        raise r.fail(key, raw, f"cannot be read as CSV ({exc})") from None
    need = ["t", *AXES[dim]]
    missing = [c for c in need if c not in table.columns]
    extra = [c for c in table.columns if c not in need + ["pitch"]]
    if missing or extra:
        raise r.fail(key, raw, f"needs the columns {', '.join(need)} and optionally pitch "
                               f"(deg); {'missing ' + ', '.join(missing) if missing else 'unknown ' + ', '.join(map(str, extra))}")
    values = table.to_numpy(dtype=float, na_value=np.nan)
    if len(table) < 2 or not np.isfinite(values).all():
        raise r.fail(key, raw, "needs at least two rows of finite numbers")
    t = table["t"].to_numpy(float)
    if t[0] != 0.0 or np.any(np.diff(t) <= 0.0):
        raise r.fail(key, raw, "column t must start at 0 s and increase")
    x = table[need[1:]].to_numpy(float)
    pitch = np.radians(table["pitch"].to_numpy(float)) if "pitch" in table else np.full(len(t), angle)
    if position is not None and np.linalg.norm(x[0] - position) > 1e-9 * max(1.0, np.abs(x).max()):
        raise r.fail("body.position", position.tolist(),
                     f"must be the motion table's first row {x[0].tolist()} (or be left out)")
    edge = 2 if len(t) > 2 else 1
    v = np.gradient(x, t, axis=0, edge_order=edge) if len(t) > 2 else np.repeat(
        [(x[1] - x[0]) / (t[1] - t[0])], 2, axis=0)
    omega = np.gradient(pitch, t, edge_order=edge) if len(t) > 2 else np.repeat(
        (pitch[1] - pitch[0]) / (t[1] - t[0]), 2)
    return Motion(kind="prescribed", velocity=tuple(v[0]), omega=float(omega[0]),
                  t=frozen_array(t), x=frozen_array(x), v=frozen_array(v),
                  angle=frozen_array(pitch), omega_table=frozen_array(omega))


def _parse_body(r: _Reader, raw: Any, dim: int, base: Path) -> BodyFile:
    b = r.mapping(raw, "body", required=("shape",), optional=("name", "position", "angle",
                                                              "motion"))
    shape = r.mapping(b["shape"], "body.shape", optional=("polygon", "mesh", "scale"))
    kinds = [k for k in ("polygon", "mesh") if k in shape]
    if len(kinds) != 1:
        raise r.fail("body.shape", b["shape"], "must have exactly one of 'polygon' (2D) or "
                                               "'mesh' (3D)")
    polygon = vertices = faces = None
    if kinds[0] == "polygon":
        if dim != 2:
            raise r.fail("body.shape.polygon", "...", "is for dimension 2; in 3D give "
                                                      "'mesh: FILE.stl'")
        if "scale" in shape:
            raise r.fail("body.shape.scale", shape["scale"], "applies to a mesh only")
        pts = shape["polygon"]
        if not isinstance(pts, (list, tuple)) or len(pts) < 3:
            raise r.fail("body.shape.polygon", pts, "must be a list of at least 3 [x, z] "
                                                    "vertices (m)")
        polygon = np.array([r.vector(p, f"body.shape.polygon[{i}]", 2) for i, p in
                            enumerate(pts)])
        if not polygon_is_simple(polygon):
            raise r.fail("body.shape.polygon", pts, "must be a simple polygon (edges that "
                                                    "do not cross or touch, no repeated "
                                                    "vertex)")
        if polygon_area(polygon) < 0.0:
            polygon = polygon[::-1].copy()
    else:
        if dim != 3:
            raise r.fail("body.shape.mesh", shape["mesh"], "is for dimension 3; in 2D give "
                                                           "'polygon: [[x, z], ...]'")
        scale = r.number(shape.get("scale", 1.0), "body.shape.scale", lo=0.0, lo_open=True)
        vertices, faces = _read_mesh(r, shape["mesh"], base)
        vertices = vertices * scale
    position = r.vector(b["position"], "body.position", dim) if "position" in b else None
    angle = math.radians(r.number(b.get("angle", 0.0), "body.angle", lo=-180.0, hi=180.0,
                                  unit="deg"))
    raw_motion = b.get("motion")
    if position is None and not (isinstance(raw_motion, dict) and "table" in raw_motion):
        position = np.zeros(dim)
    motion = _parse_motion(r, raw_motion, dim, position, angle, base)
    if position is None:                   # a motion table's first row
        position = np.array(motion.x[0])
    return BodyFile(name=r.text(b.get("name", "body"), "body.name"),
                    polygon=None if polygon is None else frozen_array(polygon),
                    vertices=None if vertices is None else frozen_array(vertices),
                    faces=None if faces is None else frozen_array(faces, np.int64),
                    position=frozen_array(position), angle=angle, motion=motion)


def _read_mesh(r: _Reader, raw: Any, base: Path) -> tuple[np.ndarray, np.ndarray]:
    """A closed triangle mesh from a file trimesh reads (STL, OBJ, PLY, OFF, …)."""
    import trimesh

    key = "body.shape.mesh"
    path = r.file(raw, key, base)
    try:
        mesh = trimesh.load_mesh(path, process=True)
    except Exception as exc:     # trimesh raises many kinds for unreadable files
        raise r.fail(key, raw, f"cannot be read as a triangle mesh ({type(exc).__name__}: "
                               f"{exc})") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise r.fail(key, raw, "holds no triangle mesh")
    problem = mesh_problem(mesh.vertices, mesh.faces)
    if problem:
        raise r.fail(key, raw, f"must be a closed, non-self-intersecting surface; the mesh "
                               f"{problem}")
    faces = np.asarray(mesh.faces)
    if mesh.volume < 0.0:
        faces = faces[:, ::-1]                      # inside out: turn the normals outward
    return np.asarray(mesh.vertices, float), faces


def parse_scene_file(data: Any, *, source: str = "scene file", base: Path = Path(".")) -> SceneFile:
    """Check the parsed YAML ``data`` of a scene file and return its :class:`SceneFile`.

    ``base`` is the folder that relative mesh and table paths start from.  Raises
    :class:`~sphstudy.fields.ConfigError` naming the first bad key.
    """
    r = _Reader(source)
    d = r.mapping(data, "", required=REQUIRED, optional=OPTIONAL)
    dim = d["dimension"]
    if dim not in (2, 3) or isinstance(dim, bool):
        raise r.fail("dimension", dim, "must be 2 or 3")
    spacing = r.number(d["spacing"], "spacing", lo=0.0, hi=1.0, lo_open=True, unit="m")
    w = r.mapping(d["water"], "water", required=("lo", "hi"))
    lo, hi = r.vector(w["lo"], "water.lo", dim), r.vector(w["hi"], "water.hi", dim)
    if np.any(hi <= lo):
        raise r.fail("water.hi", w["hi"], f"must exceed water.lo = {w['lo']} on every axis")
    tank = r.mapping(d["tank"], "tank", optional=("walls", "symmetry", "wall_height"))
    walls = r.names(tank.get("walls", []), "tank.walls", FACES[dim])
    sym_axes = ("x",) if dim == 2 else ("x", "y")
    symmetry = r.names(tank.get("symmetry", []), "tank.symmetry", sym_axes)
    for axis in symmetry:
        if SYMMETRY_FACE[axis] in walls:
            raise r.fail("tank.walls", list(walls), f"'{SYMMETRY_FACE[axis]}' is the symmetry "
                                                    f"plane {axis} = {lo[0 if axis == 'x' else 1]:g} m")
    closed = set(walls) | {SYMMETRY_FACE[a] for a in symmetry}
    for face in FACES[dim]:
        if face not in closed:
            raise r.fail("tank.walls", list(walls), f"face '{face}' must be a wall (or the "
                                                    f"symmetry plane of tank.symmetry)")
    depth = float(hi[-1] - lo[-1])
    wall_height = r.number(tank.get("wall_height", 0.1 * depth), "tank.wall_height", lo=0.0,
                           unit="m")
    body = _parse_body(r, d["body"], dim, base) if d.get("body") is not None else None
    gauges = []
    raw_gauges = d.get("gauges") or []
    if not isinstance(raw_gauges, list):
        raise r.fail("gauges", raw_gauges, "must be a list of {name, position, on_body}")
    for i, g in enumerate(raw_gauges):
        key = f"gauges[{i}]"
        g = r.mapping(g, key, required=("name", "position"), optional=("on_body",))
        on_body = r.flag(g.get("on_body", False), f"{key}.on_body")
        if on_body and body is None:
            raise r.fail(f"{key}.on_body", True, "there is no body")
        gauges.append((r.text(g["name"], f"{key}.name"),
                       r.vector(g["position"], f"{key}.position", dim), on_body))
    names = [g[0] for g in gauges]
    if len(set(names)) != len(names):
        raise r.fail("gauges", names, "gauge names must be unique")
    panels = []
    raw_panels = d.get("panels") or []
    if not isinstance(raw_panels, list):
        raise r.fail("panels", raw_panels, "must be a list of {name, center, length}")
    if raw_panels and body is None:
        raise r.fail("panels", raw_panels, "panels lie on the body, and there is no body")
    for i, p in enumerate(raw_panels):
        key = f"panels[{i}]"
        extent = ("length",) if dim == 2 else ("radius", "size")
        p = r.mapping(p, key, required=("name", "center"), optional=extent)
        given = [k for k in extent if k in p]
        if len(given) != 1:
            raise r.fail(key, p, f"needs exactly one of {', '.join(extent)} (m)")
        size = r.number(p[given[0]], f"{key}.{given[0]}", lo=0.0, lo_open=True, unit="m")
        panels.append(PanelFile(name=r.text(p["name"], f"{key}.name"),
                                center=frozen_array(r.vector(p["center"], f"{key}.center", dim)),
                                **{given[0]: size}))
    u_max = r.number(d["u_max"], "u_max", lo=0.0, hi=1e4, lo_open=True, unit="m/s")
    end_time = r.number(d["end_time"], "end_time", lo=0.0, hi=1e4, lo_open=True, unit="s")
    sample_rate = r.number(d.get("sample_rate", 20000.0), "sample_rate", lo=0.0, hi=1e7,
                           lo_open=True, unit="Hz")
    ratios = d.get("ratios", [1.0, 2.0])
    if not isinstance(ratios, list) or not ratios:
        raise r.fail("ratios", ratios, "must be a non-empty list of numbers in [1, 20]")
    ratios = tuple(r.number(v, f"ratios[{i}]", lo=1.0, hi=20.0) for i, v in enumerate(ratios))
    solver = d.get("solver") or {}
    if not isinstance(solver, dict):
        raise r.fail("solver", solver, "must be a mapping of solver settings")
    # its keys are solver settings, checked with the scene's recommended settings when a
    # run is configured (sphstudy.config.make_run_config)
    if "name" in d:
        r.text(d["name"], "name")
    description = r.text(d["description"], "description") if "description" in d else ""
    return SceneFile(source=source, description=description, dimension=dim, spacing=spacing,
                     water_lo=frozen_array(lo), water_hi=frozen_array(hi), walls=walls, symmetry=symmetry,
                     wall_height=wall_height, body=body, gauges=tuple(gauges),
                     panels=tuple(panels), u_max=u_max, end_time=end_time,
                     sample_rate=sample_rate, ratios=ratios, solver=dict(solver))


