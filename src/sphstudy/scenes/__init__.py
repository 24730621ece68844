"""Scenes: one :class:`~sphstudy.scenes.base.Scene` class each, and the registry.

``register(scene)`` is the one way a scene becomes known to :func:`sphstudy.run`, the
command line and the study; the built-in scenes register themselves the same way, so a
scene defined in user code is a first-class citizen.
"""

from __future__ import annotations

from ..fields import ConfigError
from .base import (BodySpec, GaugeSpec, Motion, Scene, SceneDescription, SegmentSpec,
                   SolverSettings, frozen_array)
from .dam_break import DamBreak
from .ditching import Ditching
from .flat_plate import FlatPlate
from .hydrostatic import Hydrostatic
from .wedge import Wedge

#: name → registered scene (filled by :func:`register` only)
SCENES: dict[str, Scene] = {}


def register(scene: Scene, *, replace: bool = False) -> Scene:
    """Make ``scene`` (a :class:`Scene` instance) known under ``scene.name``; returns it.

    Raises ValueError if the name is taken (unless ``replace``) or the scene lacks its
    ``name``, ``Params`` or ``RESOLUTION`` field.
    """
    if not isinstance(scene, Scene):
        raise TypeError(f"register() takes a Scene instance, not {type(scene).__name__}")
    name = getattr(scene, "name", None)
    if not name or not hasattr(scene, "Params"):
        raise ValueError(f"{type(scene).__name__} needs a name and a Params dataclass")
    if scene.RESOLUTION not in scene.Params.__dataclass_fields__:
        raise ValueError(f"scene {name!r}: RESOLUTION {scene.RESOLUTION!r} is not a parameter")
    if name in SCENES and not replace:
        raise ValueError(f"scene {name!r} is already registered (pass replace=True)")
    SCENES[name] = scene
    return scene


def get_scene(name: str) -> Scene:
    """The registered scene ``name``; an unknown name raises :class:`ConfigError`."""
    if name not in SCENES:
        raise ConfigError(f"field 'scene' = {name!r}: must be one of {', '.join(sorted(SCENES))}")
    return SCENES[name]


def build_scene(name: str, params, solver: SolverSettings) -> SceneDescription:
    """Build the registered scene ``name`` from its validated parameters and the solver
    settings (``h_factor`` sizes the wall layers, ``gravity`` the hydrostatic start)."""
    return get_scene(name).build(params, solver)


for _scene in (Hydrostatic(), DamBreak(), Wedge(), FlatPlate(), Ditching()):
    register(_scene)

__all__ = ["BodySpec", "GaugeSpec", "Motion", "SCENES", "Scene", "SceneDescription",
           "SegmentSpec", "SolverSettings", "build_scene", "frozen_array", "get_scene",
           "register"]
