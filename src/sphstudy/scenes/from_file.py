"""Scenes from files: a YAML scene file (a tank of still water, one rigid body given as a 2D
polygon or a 3D triangle mesh, its motion, gauges and contact panels) becomes a
:class:`FileScene`, registered like the built-in scenes.

Reading happens once, in :func:`scene_from_file` (:mod:`~sphstudy.scenes.file_parse`): the
scene then holds the file's content frozen, and its :meth:`FileScene.build` is a pure
builder like every other scene's.  The keys are documented in ``docs/scene_files.md``.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from ..fields import ConfigError, spec
from ..geometry import (lattice_block, mesh_body_particles, polygon_body_layers, wall_layers,
                        wall_shell, whole_spacings)
from .base import (BodySpec, GaugeSpec, Scene, SceneDescription, SegmentSpec, SolverSettings,
                   SymmetryPlane, frozen_array)
from .file_content import AXES, FACES, PanelFile, SceneFile
from .file_parse import parse_scene_file
from .panels import face_panel, lattice_panel


def _make_params(sf: SceneFile) -> type:
    """The scene's parameter dataclass: the file's values are the defaults that ``--set``
    and a study may change."""
    fields = [
        ("spacing", float, spec(sf.spacing, "particle spacing Δx", "m", lo=0.0, hi=1.0,
                                lo_open=True)),
        ("u_max", float, spec(sf.u_max, "expected maximum flow speed (sets c0 = c0_factor × "
                                        "u_max)", "m/s", lo=0.0, hi=1e4, lo_open=True)),
        ("ratios", tuple, spec(sf.ratios, "gauge size ratios Π = hg/h", lo=1.0, hi=20.0)),
    ]
    return dataclasses.make_dataclass("FileSceneParams", fields, frozen=True, kw_only=True)


class FileScene(Scene):
    """A scene read from a YAML scene file (:func:`scene_from_file`)."""

    RESOLUTION = "spacing"
    FINER = -1

    def __init__(self, content: SceneFile, *, name: str):
        self.name = name
        self.content = content
        self.Params = _make_params(content)
        self.SOLVER_DEFAULTS = dict(content.solver)
        self.DEFAULTS_WHY = (f"set in the scene file {content.source}" if content.solver
                             else "")

    @property
    def summary(self) -> str:
        sf = self.content
        return f"{sf.description} (scene file {sf.source})" if sf.description else \
            f"scene file {sf.source}"

    def check(self, p, solver: SolverSettings) -> None:
        sf = self.content
        dim = sf.dimension
        src = sf.source
        extent = sf.water_hi - sf.water_lo
        if extent.min() / p.spacing < 8:
            raise ConfigError(f"field 'spacing' = {p.spacing!r}: must resolve the water box "
                              f"with at least 8 particles per axis, i.e. <= "
                              f"{extent.min() / 8:.3g} m")
        body = sf.body
        reach = 2.0 * solver.h_factor * p.spacing       # one kernel support
        if body is not None:
            world = body.world(np.asarray(body.outline))
            size = np.ptp(body.outline, axis=0).min()
            if size / p.spacing < 2:
                raise ConfigError(f"field 'spacing' = {p.spacing!r}: must resolve the body "
                                  f"(thinnest extent {size:.3g} m) with at least 2 particles, "
                                  f"i.e. <= {size / 2:.3g} m")
            names = AXES[dim]
            for axis in range(dim - 1):
                for side, bound, face in ((0, sf.water_lo[axis], FACES[dim][1 + 2 * axis]),
                                          (1, sf.water_hi[axis], FACES[dim][2 + 2 * axis])):
                    sym = side == 0 and (names[axis] in sf.symmetry)
                    reach_of = world[:, axis].min() if side == 0 else world[:, axis].max()
                    gap = (reach_of - bound) if side == 0 else (bound - reach_of)
                    need = -1e-9 * max(1.0, abs(bound)) if sym else reach
                    if gap < need:
                        what = "the symmetry plane" if sym else f"the {face} wall"
                        raise ConfigError(
                            f"{src}: field 'body.position' = {body.position.tolist()}: the body "
                            f"reaches {names[axis]} = {reach_of:.4g} m, "
                            f"{'beyond' if gap < 0 else 'within one kernel support of'} "
                            f"{what} at {names[axis]} = {bound:.4g} m (water box edge)")
            bottom = world[:, -1].min()
            sink = 0.0
            if body.motion.kind == "prescribed":
                t_end = min(sf.end_time, float(body.motion.t[-1]))
                x_end = np.array([np.interp(t_end, body.motion.t, body.motion.x[:, k])
                                  for k in range(dim)])
                sink = max(0.0, float(body.position[-1] - x_end[-1]))
            if bottom - sink - sf.water_lo[-1] < reach:
                raise ConfigError(
                    f"{src}: field 'body.position' = {body.position.tolist()}: the body's lowest "
                    f"point {'reaches' if sink == 0 else f'sinks to'} z = {bottom - sink:.4g} m "
                    f"by the end, within one kernel support ({reach:.3g} m) of the bottom at "
                    f"z = {sf.water_lo[-1]:.4g} m")
        lo, hi = self._domain(p, solver)
        for i, (name, pos, on_body) in enumerate(sf.gauges):
            if np.any(pos < lo) or np.any(pos > hi):
                raise ConfigError(f"{src}: field 'gauges[{i}].position' = {pos.tolist()}: "
                                  f"outside the domain [{lo.round(4).tolist()}, "
                                  f"{hi.round(4).tolist()}] m")
            if on_body:
                dist = float(body.surface_distance(body.local(pos))[0])
                if dist > p.spacing:
                    raise ConfigError(f"{src}: field 'gauges[{i}].position' = {pos.tolist()}: "
                                      f"{dist:.3g} m from the body surface; a gauge on the "
                                      f"body must lie within one spacing ({p.spacing:g} m)")
        for i, panel in enumerate(sf.panels):
            dist = float(body.surface_distance(body.local(panel.center))[0])
            if dist > p.spacing:
                raise ConfigError(f"{src}: field 'panels[{i}].center' = "
                                  f"{panel.center.tolist()}: {dist:.3g} m from the body "
                                  f"surface; must lie within one spacing ({p.spacing:g} m)")
            extent = panel.length or 2 * panel.radius or panel.size
            if extent < p.spacing:
                raise ConfigError(f"{src}: field 'panels[{i}]' = {panel.name!r}: "
                                  f"{extent:g} m across, less than one spacing "
                                  f"({p.spacing:g} m); it would hold no particle")

    def _domain(self, p, solver: SolverSettings) -> tuple[np.ndarray, np.ndarray]:
        sf = self.content
        layers = wall_layers(solver.h_factor * p.spacing, p.spacing)
        pad = (layers + 1) * p.spacing
        top = self._top()
        lo_w, hi_w = whole_spacings(sf.water_lo, sf.water_hi, p.spacing)
        lo, hi = lo_w - pad, hi_w + pad
        hi[-1] = top + 0.1 * float(sf.water_hi[-1] - sf.water_lo[-1])
        return lo, hi

    def _top(self) -> float:
        """The body's highest point at t = 0, else the calm surface (m)."""
        sf = self.content
        top = float(sf.water_hi[-1])
        if sf.body is not None:
            top = max(top, float(sf.body.world(np.asarray(sf.body.outline))[:, -1].max()))
        return top

    def build(self, p, solver: SolverSettings) -> SceneDescription:
        sf = self.content
        dim, dx = sf.dimension, p.spacing
        layers = wall_layers(solver.h_factor * dx, dx)
        lo_w, hi_w = whole_spacings(sf.water_lo, sf.water_hi, dx)
        fluid = lattice_block(lo_w, hi_w, dx)
        lo, hi = self._domain(p, solver)
        # walls: the shell round the water box up to wall_height above the calm level; a
        # symmetry plane rises to wall_height above the body's top, so that water squeezed
        # along it cannot slip round the body's end
        shell_hi = hi_w.copy()
        shell_hi[-1] = hi_w[-1] + sf.wall_height
        walls = [wall_shell(lo_w, shell_hi, dx, layers)]
        for axis_name in sf.symmetry:
            axis = 0 if axis_name == "x" else 1
            a = lo_w - layers * dx
            b = hi_w + layers * dx
            a[-1], b[-1] = shell_hi[-1], max(self._top(), hi_w[-1]) + sf.wall_height
            a[axis], b[axis] = lo_w[axis] - layers * dx, lo_w[axis]
            walls.append(lattice_block(a, b, dx))
        walls = np.vstack(walls)
        bodies, gauges, segments = (), [], []
        body = sf.body
        if body is not None:
            if dim == 2:
                local = polygon_body_layers(body.polygon, dx, layers)
            else:
                local = mesh_body_particles(body.vertices, body.faces, dx, layers)
            # water inside the body or closer to its surface than Δx/2 gives way, so the
            # nearest water lies 0.5–1.5 Δx off the surface and at least 1 Δx from the body's
            # first layer (keeping water on the surface lets it slip between body particles).
            # A face on a cell boundary lo + kΔx of the water box gets the wall's 1 Δx; a face
            # elsewhere leaves a wider gap, which the water closes at the start
            # (docs/scene_files.md, "Where to put a submerged body")
            world = body.world(np.asarray(body.outline))
            box = np.all((fluid > world.min(0) - dx) & (fluid < world.max(0) + dx), axis=1)
            lf = body.local(fluid[box])
            near = body.near(lf, 0.5 * dx * (1 - 1e-9))
            fluid = np.delete(fluid, np.flatnonzero(box)[near], axis=0)
            bodies = (BodySpec(name=body.name, local=frozen_array(local),
                               position=frozen_array(body.position), angle=body.angle,
                               motion=body.motion),)
            for panel in sf.panels:
                segments.append(self._segment(panel, local, dx, layers))
        for name, pos, on_body in sf.gauges:
            if on_body:
                gauges.append(GaugeSpec(name=name, body=0,
                                        position=frozen_array(body.local(pos)[0])))
            else:
                gauges.append(GaugeSpec(name=name, position=frozen_array(pos)))
        return SceneDescription(
            name=self.name, dimension=dim, spacing=dx, fluid_pos=frozen_array(fluid),
            fluid_vel=frozen_array(np.zeros_like(fluid)),
            fluid_depth=frozen_array(hi_w[-1] - fluid[:, -1]), wall_pos=frozen_array(walls),
            domain_lo=frozen_array(lo), domain_hi=frozen_array(hi), u_max=p.u_max,
            end_time=sf.end_time, sample_rate=sf.sample_rate, bodies=bodies,
            gauges=tuple(gauges), segments=tuple(segments), ratios=tuple(p.ratios),
            spray_z=float(hi_w[-1]),
            symmetry=tuple(SymmetryPlane(axis=a, at=float(lo_w[a]))
                           for a in (0 if n == "x" else 1 for n in sf.symmetry)))

    def _segment(self, panel: PanelFile, local: np.ndarray, dx: float,
                 layers: int) -> SegmentSpec:
        """The body particles under a panel: within its footprint on the tangent plane of
        the nearest surface point, and less than ``layers`` Δx deep."""
        sf = self.content
        body = sf.body
        c = body.local(panel.center)[0]
        if sf.dimension == 2:
            v = body.polygon
            best = None
            for i in range(len(v)):
                a, b = v[i], v[(i + 1) % len(v)]
                ab = b - a
                s = np.clip((c - a) @ ab / (ab @ ab), 0.0, 1.0)
                foot = a + s * ab
                dist = np.linalg.norm(c - foot)
                if best is None or dist < best[0]:
                    best = (dist, foot, ab / np.linalg.norm(ab))
            _, foot, t = best
            inward = np.array([-t[1], t[0]])              # counter-clockwise polygon
            # weighted by the share of each particle's tile of the face under the panel,
            # so the panel has its own length at any spacing (panels.face_panel)
            members, weights, area = face_panel(local, foot, t, inward, panel.length, dx,
                                                layers)
            normal = -inward
        else:
            import trimesh
            # the panel lies on the wetted surface: faces on a symmetry plane (a half model's
            # cut) do not count, even where the centre sits on their edge
            world = body.world(np.asarray(body.vertices))[body.faces]
            keep = np.ones(len(body.faces), dtype=bool)
            for axis_name in sf.symmetry:
                axis = 0 if axis_name == "x" else 1
                keep &= ~np.all(np.abs(world[:, :, axis] - sf.water_lo[axis]) < 1e-9 * dx,
                                axis=1)
            mesh = trimesh.Trimesh(body.vertices, body.faces[keep], process=False)
            foot, _, tri = trimesh.proximity.closest_point(mesh, c[None])
            foot = foot[0]
            normal = mesh.face_normals[tri[0]]
            if panel.radius:
                def inside(q):
                    return np.linalg.norm(q, axis=1) <= panel.radius
                extent = panel.radius
            else:
                e1 = np.cross(normal, [0.0, 1.0, 0.0])
                if np.linalg.norm(e1) < 1e-6:
                    e1 = np.cross(normal, [1.0, 0.0, 0.0])
                e1 /= np.linalg.norm(e1)
                e2 = np.cross(normal, e1)

                def inside(q):
                    return ((np.abs(q @ e1) <= 0.5 * panel.size)
                            & (np.abs(q @ e2) <= 0.5 * panel.size))
                extent = panel.size / math.sqrt(2.0)
            # each particle counts with the share of its lattice column's tile of the face
            # under the footprint (panels.lattice_panel); the area is what the tiles
            # cover: the nominal one where the footprint lies on the body, half of it on a
            # half model's symmetry plane (the body has no columns beyond it)
            members, weights, area = lattice_panel(local, foot, normal, inside, extent, dx,
                                                   layers)
        if members.size == 0:
            raise ConfigError(f"{sf.source}: field 'panels' = {panel.name!r}: no body "
                              f"particle lies under the panel at spacing {dx:g} m")
        return SegmentSpec(name=panel.name, body=0, members=frozen_array(members, np.int64),
                           center=frozen_array(c), normal=frozen_array(normal), area=area,
                           weights=frozen_array(weights))


def is_scene_file(name: str) -> bool:
    """Whether a scene name given on the command line or in a study is a scene file path."""
    return str(name).lower().endswith((".yaml", ".yml"))


def scene_from_file(path: str | Path, *, name: str | None = None) -> FileScene:
    """Read a YAML scene file into a :class:`FileScene` (not registered: use
    :func:`sphstudy.scenes.load_scene_file` for that).

    Parameters
    ----------
    path : the ``.yaml``/``.yml`` file; meshes and motion tables it names are read
        relative to its folder.
    name : the scene's name; default the file's ``name`` key, else its stem.

    Raises
    ------
    ConfigError
        One line naming the first bad key, its value and what is allowed.
    """
    import yaml

    path = Path(path)
    if path.suffix.lower() not in (".yaml", ".yml"):
        raise ConfigError(f"field 'scene' = {str(path)!r}: a scene file must end in .yaml "
                          f"or .yml")
    if not path.is_file():
        raise ConfigError(f"field 'scene' = {str(path)!r}: no such scene file")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise ConfigError(f"{path}: not valid YAML{where} "
                          f"({getattr(exc, 'problem', None) or exc})") from None
    content = parse_scene_file(data, source=str(path), base=path.parent)
    scene_name = name or (data.get("name") if isinstance(data, dict) else None) or path.stem
    return FileScene(content, name=str(scene_name))
