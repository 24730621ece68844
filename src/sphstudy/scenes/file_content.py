"""The checked content of a scene file (:mod:`sphstudy.scenes.file_parse` makes it): the
tank, the body's shape, pose and motion, gauges and panels, frozen, in SI units."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..geometry import mesh_near, polygon_contains, polygon_distance
from .base import Motion

#: the top-level keys of a scene file: required, optional
REQUIRED = ("dimension", "spacing", "water", "tank", "u_max", "end_time")
OPTIONAL = ("name", "description", "body", "gauges", "panels", "sample_rate", "ratios",
            "solver")
#: tank faces per dimension (the top is the free surface), and the face a symmetry axis names
FACES = {2: ("bottom", "left", "right"), 3: ("bottom", "left", "right", "front", "back")}
SYMMETRY_FACE = {"x": "left", "y": "front"}
#: axis names per dimension (vectors, motion-table columns), the last one vertical
AXES = {2: ("x", "z"), 3: ("x", "y", "z")}
#: body degrees of freedom that ``free`` may list, in the engine's order
DOFS = {d: (*AXES[d], "pitch") for d in AXES}


@dataclass(frozen=True, kw_only=True)
class BodyFile:
    """The body of a scene file: its shape in its own frame and its pose and motion.

    polygon : (m, 2) m, counter-clockwise (2D); vertices, faces : the triangle mesh (3D),
    m and vertex indices.  position : (dim,) m of the shape's origin at t = 0; angle :
    rad, initial pitch (counter-clockwise in the x–z plane).
    """

    name: str
    polygon: np.ndarray | None
    vertices: np.ndarray | None
    faces: np.ndarray | None
    position: np.ndarray
    angle: float
    motion: Motion

    def world(self, local: np.ndarray) -> np.ndarray:
        """World positions at t = 0 of body-frame points (m)."""
        c, s = math.cos(self.angle), math.sin(self.angle)
        out = np.array(local, dtype=float, copy=True)
        out[:, 0] = c * local[:, 0] - s * local[:, -1]
        out[:, -1] = s * local[:, 0] + c * local[:, -1]
        return out + self.position

    def local(self, world: np.ndarray) -> np.ndarray:
        """Body-frame coordinates of world points at t = 0 (m)."""
        d = np.atleast_2d(np.asarray(world, float)) - self.position
        c, s = math.cos(self.angle), math.sin(self.angle)
        out = d.copy()
        out[:, 0] = c * d[:, 0] + s * d[:, -1]
        out[:, -1] = -s * d[:, 0] + c * d[:, -1]
        return out

    @property
    def outline(self) -> np.ndarray:
        """The shape's vertices in the body frame."""
        return self.polygon if self.polygon is not None else self.vertices

    def surface_distance(self, local: np.ndarray) -> np.ndarray:
        """Distance (m) of body-frame points to the body's surface."""
        if self.polygon is not None:
            return polygon_distance(local, self.polygon)
        import trimesh
        mesh = trimesh.Trimesh(self.vertices, self.faces, process=False)
        _, dist, _ = trimesh.proximity.closest_point(mesh, local)
        return dist

    def near(self, local: np.ndarray, reach: float) -> np.ndarray:
        """Whether body-frame points lie inside the body or closer than ``reach`` (m) to its
        surface (for many points: the water that gives way to the body)."""
        if self.polygon is not None:
            return polygon_contains(local, self.polygon) | (
                polygon_distance(local, self.polygon) < reach)
        return mesh_near(self.vertices, self.faces, local, reach)

    def inside(self, local: np.ndarray) -> np.ndarray:
        """Whether body-frame points lie inside the body."""
        if self.polygon is not None:
            return polygon_contains(local, self.polygon)
        import trimesh
        mesh = trimesh.Trimesh(self.vertices, self.faces, process=False)
        return mesh.contains(local)


@dataclass(frozen=True, kw_only=True)
class PanelFile:
    """A contact panel centred on the body surface: ``length`` (2D, m), or in 3D a disc of
    ``radius`` or a square of edge ``size`` (m) in the surface's tangent plane."""

    name: str
    center: np.ndarray
    length: float = 0.0
    radius: float = 0.0
    size: float = 0.0


@dataclass(frozen=True, kw_only=True)
class SceneFile:
    """The checked content of a scene file (SI units); see the module docstring."""

    source: str
    description: str
    dimension: int
    spacing: float
    water_lo: np.ndarray
    water_hi: np.ndarray
    walls: tuple
    symmetry: tuple
    wall_height: float
    body: BodyFile | None
    gauges: tuple            # (name, world position at t = 0, on_body)
    panels: tuple            # PanelFile
    u_max: float
    end_time: float
    sample_rate: float
    ratios: tuple
    solver: dict


