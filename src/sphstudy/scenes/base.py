"""A scene: the class every scene is (:class:`Scene`), and the frozen description its
builder returns (:class:`SceneDescription`) with its parts."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, ClassVar, Protocol

import numpy as np

from ..fields import ConfigError, validate


def frozen_array(a, dtype=np.float64) -> np.ndarray:
    """A read-only copy of ``a``."""
    out = np.array(a, dtype=dtype)
    out.setflags(write=False)
    return out


@dataclass(frozen=True, kw_only=True)
class Motion:
    """How a rigid body moves (SI units).

    kind : "fixed", "prescribed" or "dynamic".
    Prescribed: a table of times ``t`` (s), reference-point positions ``x``
    (m), velocities ``v`` (m/s), pitch ``angle`` (rad) and ``omega`` (rad/s),
    linearly interpolated (a Python callable is sampled into such a table by
    :meth:`from_function`).  Dynamic: ``velocity`` and ``omega`` are the
    initial values, ``mass`` (kg, kg/m in 2D), ``inertia`` (kg·m² about the
    reference point), ``free`` flags per DOF (x, [y,] z, pitch) and
    ``gravity`` (whether g acts on the body).  A locked DOF keeps its initial
    velocity (e.g. a trolley at constant horizontal speed).
    """

    kind: str = "fixed"
    velocity: tuple = ()
    omega: float = 0.0
    t: np.ndarray | None = None
    x: np.ndarray | None = None
    v: np.ndarray | None = None
    angle: np.ndarray | None = None
    omega_table: np.ndarray | None = None
    mass: float = 1.0
    inertia: float = 1.0
    free: tuple = ()
    gravity: bool = True

    @classmethod
    def constant_velocity(cls, x0, velocity, *, angle: float = 0.0,
                          duration: float = 1e6) -> "Motion":
        """Prescribed translation at constant ``velocity`` (m/s) from ``x0`` (m)."""
        x0 = np.asarray(x0, float)
        v = np.asarray(velocity, float)
        return cls(kind="prescribed", velocity=tuple(v), t=frozen_array([0.0, duration]),
                   x=frozen_array([x0, x0 + duration * v]), v=frozen_array([v, v]),
                   angle=frozen_array([angle, angle]), omega_table=frozen_array([0.0, 0.0]))

    @classmethod
    def from_function(cls, fn, times) -> "Motion":
        """Prescribed motion from ``fn(t) -> (x, v, angle, omega)`` sampled at ``times`` (s)."""
        rows = [fn(t) for t in times]
        return cls(kind="prescribed", velocity=tuple(np.asarray(rows[0][1], float)),
                   t=frozen_array(times), x=frozen_array([r[0] for r in rows]),
                   v=frozen_array([r[1] for r in rows]),
                   angle=frozen_array([r[2] for r in rows]),
                   omega_table=frozen_array([r[3] for r in rows]))

    @classmethod
    def dynamic(cls, *, velocity, mass: float, inertia: float = 1.0, free: tuple,
                omega: float = 0.0, gravity: bool = True) -> "Motion":
        """A body moved by its hydrodynamic load (and gravity) on its ``free`` DOFs."""
        return cls(kind="dynamic", velocity=tuple(float(v) for v in velocity), omega=omega,
                   mass=mass, inertia=inertia, free=tuple(bool(f) for f in free),
                   gravity=gravity)


@dataclass(frozen=True, kw_only=True)
class BodySpec:
    """A rigid body made of boundary particles.

    local : (n, dim) m particle positions in the body frame (relative to the
    reference point); position : (dim,) m initial reference point; angle : rad
    initial pitch (counter-clockwise in the x–z plane); spacing : (n,) m each particle's
    spacing Δx (its volume Δx^dim, its h = h_factor Δx), None: the scene's ``spacing``.
    """

    name: str
    local: np.ndarray
    position: np.ndarray
    angle: float = 0.0
    motion: Motion = field(default_factory=Motion)
    spacing: np.ndarray | None = None


@dataclass(frozen=True, kw_only=True)
class GaugeSpec:
    """A passive pressure gauge: world position (body = −1) or body-frame position.

    spacing : m, the particle spacing Δx at the gauge, whose h = h_factor Δx the gauge's
    size h_g = Π h is measured in; None: the scene's ``spacing``.
    """

    name: str
    position: np.ndarray
    body: int = -1
    spacing: float | None = None


@dataclass(frozen=True, kw_only=True)
class SegmentSpec:
    """A contact panel: its boundary particles, outward normal and area.

    body = −1: members index the fixed wall particles (``wall_pos``), center and
    normal are world vectors; else members index the body's ``local`` array and
    center/normal are in the body frame.  normal points out of the structure
    into the fluid; area in m² (3D) or m (2D, per unit depth).  ``weights`` (one per
    member, in (0, 1]) is the share of each member's force that acts on the panel: the
    fraction of its column's tile of the surface (about Δx per axis) that the panel covers, so that a panel cut
    across columns has its own area at any spacing; None counts every member whole.
    """

    name: str
    members: np.ndarray
    center: np.ndarray
    normal: np.ndarray
    area: float
    body: int = -1
    weights: np.ndarray | None = None


@dataclass(frozen=True, kw_only=True)
class WindowSpec:
    """An active window moving with body ``body`` (:mod:`sphstudy.numerics.window`).

    Fluid whose x lies outside [X + behind, X + ahead + speed t] (m, offsets from the
    body's reference point X along x; speed m/s, the front's own speed relative to the
    body; t s) is frozen for the step: not integrated, still a neighbour.
    """

    body: int
    behind: float
    ahead: float
    speed: float = 0.0


@dataclass(frozen=True, kw_only=True)
class SymmetryPlane:
    """A symmetry plane of a half (or quarter) model: x_axis = ``at`` (m), the fluid on its
    x_axis > at side; ``axis`` is horizontal (0: x; 1: y in 3D).

    The scene builds the plane's wall particles itself (as for any wall); declaring the
    plane makes the body and wall particles within 2h before it also carry the load of the
    mirrored fluid, which the plane's wall does not give them (:func:`sphstudy.numerics.walls.boundary_forces`).
    """

    axis: int
    at: float = 0.0


@dataclass(frozen=True, kw_only=True)
class SceneDescription:
    """Particles, walls, bodies, gauges and run defaults of one scene (SI units).

    fluid_pos, fluid_vel : (n, dim) m, m/s.  fluid_depth : (n,) m depth below
    the free surface; the solver starts each particle at the hydrostatic
    pressure ρ0 g depth (density through the EOS).
    wall_pos : (nb, dim) m fixed wall particles.  domain_lo/hi : (dim,) m; a
    fluid particle leaving it stops the run.  u_max : expected maximum flow
    speed, m/s (sets c0).  end_time : s; sample_rate : Hz.  ratios : gauge
    size ratios Π = h_g / h evaluated for every gauge.  spray_z : m; a fluid
    particle leaving the domain above this height is retired as spray (mass 0),
    anywhere else it stops the run (default: never retired).  window : an active window
    (:class:`WindowSpec`) outside which the fluid is frozen; None: all fluid is integrated.
    symmetry : the model's symmetry planes (:class:`SymmetryPlane`, one per axis at most).

    More than one resolution: ``fluid_spacing`` (n,) and ``wall_spacing`` (nb_wall,) m give
    each particle its own spacing Δx (mass ρ Δx^dim, volume Δx^dim, smoothing length
    h_factor Δx; bodies: :class:`BodySpec` ``spacing``); ``spacing`` is then the largest of
    them.  None: every particle has ``spacing``.
    """

    name: str
    dimension: int
    spacing: float
    fluid_pos: np.ndarray
    fluid_vel: np.ndarray
    fluid_depth: np.ndarray
    wall_pos: np.ndarray
    domain_lo: np.ndarray
    domain_hi: np.ndarray
    u_max: float
    end_time: float
    sample_rate: float
    bodies: tuple = ()
    gauges: tuple = ()
    segments: tuple = ()
    ratios: tuple = (1.0, 2.0)
    spray_z: float = float("inf")
    window: WindowSpec | None = None
    symmetry: tuple = ()
    fluid_spacing: np.ndarray | None = None
    wall_spacing: np.ndarray | None = None

    @property
    def multi_resolution(self) -> bool:
        """Whether the particles have more than one spacing."""
        parts = [self.fluid_spacing, self.wall_spacing] + [b.spacing for b in self.bodies]
        return any(a is not None and np.any(np.asarray(a) != self.spacing) for a in parts)

    def particle_spacings(self) -> tuple[np.ndarray, np.ndarray]:
        """(fluid (n,), boundary (n_boundary,)) m: every particle's spacing Δx, the walls'
        first, then each body's in order."""
        def each(a, n):
            return np.full(n, self.spacing) if a is None else np.asarray(a, dtype=np.float64)
        fluid = each(self.fluid_spacing, self.n_fluid)
        bound = [each(self.wall_spacing, self.n_wall)]
        bound += [each(b.spacing, b.local.shape[0]) for b in self.bodies]
        return fluid, np.concatenate(bound) if bound else np.zeros(0)

    @property
    def n_fluid(self) -> int:
        return self.fluid_pos.shape[0]

    @property
    def n_wall(self) -> int:
        return self.wall_pos.shape[0]

    @property
    def n_boundary(self) -> int:
        return self.n_wall + sum(b.local.shape[0] for b in self.bodies)


class SolverSettings(Protocol):
    """What a scene builder may read of the solver settings (a
    :class:`~sphstudy.config.SolverConfig` provides it)."""

    h_factor: float     # h/Δx: sizes the wall layers to cover the support 2h
    gravity: float      # m/s², along −z


class Scene:
    """A scene: parameters in, a frozen :class:`SceneDescription` out.

    A subclass sets ``name``, ``Params`` (a frozen dataclass of :func:`~sphstudy.fields.spec`
    fields), optionally ``SOLVER_DEFAULTS`` (solver settings this scene recommends, used
    unless set, with the reasons in ``DEFAULTS_WHY``), ``RESOLUTION`` (the parameter a study
    refines) and ``FINER`` (−1: smaller values are finer, as a spacing; +1: larger, as b/s),
    ``GRAVITY_DRIVEN`` (the flow and its scales need g > 0), and implements :meth:`build`; :meth:`check` adds checks across fields.  Register an
    instance with :func:`sphstudy.scenes.register`.  A builder is pure: it reads no files and
    keeps no state.
    """

    name: ClassVar[str]
    Params: ClassVar[type]
    SOLVER_DEFAULTS: ClassVar[dict[str, Any]] = {}
    DEFAULTS_WHY: ClassVar[str] = ""
    RESOLUTION: ClassVar[str] = "spacing"
    FINER: ClassVar[int] = -1
    GRAVITY_DRIVEN: ClassVar[bool] = False

    @property
    def summary(self) -> str:
        """The first line of the class docstring."""
        return (type(self).__doc__ or self.name).strip().splitlines()[0]

    @property
    def resolution_units(self) -> str:
        """Unit of the resolution parameter (from its field spec)."""
        return {f.name: f for f in dataclasses.fields(self.Params)}[self.RESOLUTION].metadata["unit"]

    def finest(self, values) -> float:
        """The finest of the resolution ``values``."""
        return float(min(values) if self.FINER < 0 else max(values))

    def coarsest(self, values) -> float:
        """The coarsest of the resolution ``values``."""
        return float(max(values) if self.FINER < 0 else min(values))

    def check(self, params, solver: SolverSettings) -> None:
        """Checks across fields; raise :class:`~sphstudy.fields.ConfigError` naming one."""

    def estimate_particles(self, params, solver: SolverSettings) -> tuple[int, int, int] | None:
        """Estimated (fluid, boundary) particle counts of ``params`` and the scene's
        dimension, without building it.

        The scene is built at a coarser resolution, k times the spacing for k = 4096, 1024,
        …, 4, 2 (the first that passes the scene's checks and gives at least 400 particles), and
        the counts are scaled by k^dim: a volume's particles scale so, wall layers as
        k^(dim−1), so the boundary estimate errs on the large side.  None if no coarser
        build is possible (the caller then cannot check the size).  A scene with a
        cheaper exact count overrides this.
        """
        value = getattr(params, self.RESOLUTION)
        for k in (4096, 1024, 256, 64, 16, 4, 2):
            coarse = value * k if self.FINER < 0 else value / k
            try:
                p = validate(dataclasses.replace(params, **{self.RESOLUTION: coarse}))
                self.check(p, solver)
                scene = self.build(p, solver)
            except (ConfigError, ValueError, ZeroDivisionError):
                continue
            if scene.n_fluid + scene.n_boundary >= 400 or k == 2:
                scale = k ** scene.dimension
                return scene.n_fluid * scale, scene.n_boundary * scale, scene.dimension
        return None

    def build(self, params, solver: SolverSettings) -> SceneDescription:
        """The scene's particles, walls, bodies and gauges (SI units)."""
        raise NotImplementedError
