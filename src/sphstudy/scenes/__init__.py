"""Scenes: one :class:`~sphstudy.scenes.base.Scene` class each, and the registry.

``register(scene)`` is the one way a scene becomes known to :func:`sphstudy.run`, the
command line and the study; the built-in scenes register themselves the same way, so a
scene defined in user code is a first-class citizen.
"""

from __future__ import annotations

import importlib
import importlib.util
import re
import sys
from pathlib import Path

from ..fields import ConfigError
from .base import (BodySpec, GaugeSpec, Motion, Scene, SceneDescription, SegmentSpec,
                   SolverSettings, SymmetryPlane, WindowSpec, frozen_array)
from .dam_break import DamBreak
from .ditching import Ditching
from .flat_plate import FlatPlate
from .from_file import FileScene, is_scene_file, scene_from_file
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


def import_scene_module(name: str) -> None:
    """Import a module (a dotted name, or a path to a ``.py`` file) that registers scenes.

    Importing twice does nothing the second time; a module that cannot be found raises
    :class:`ConfigError` naming it.
    """
    path = Path(name)
    if path.suffix == ".py":
        key = "sphstudy_user_scenes." + re.sub(r"\W", "_", str(path.resolve()))
        if key in sys.modules:
            return
        if not path.is_file():
            raise ConfigError(f"scene module {name!r}: no such file")
        spec = importlib.util.spec_from_file_location(key, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[key] = module
        try:
            spec.loader.exec_module(module)
        except BaseException:
            del sys.modules[key]
            raise
        return
    try:
        importlib.import_module(name)
    except ModuleNotFoundError as exc:
        raise ConfigError(f"scene module {name!r}: cannot be imported ({exc})") from None


def load_scene_file(path, *, name: str | None = None) -> Scene:
    """Read the YAML scene file ``path`` (:func:`~sphstudy.scenes.from_file.scene_from_file`)
    and register it; returns the scene.

    Reading a file again replaces the scene it registered before (the file may have
    changed); a name taken by a scene that did not come from a file raises
    :class:`ConfigError`.
    """
    scene = scene_from_file(path, name=name)
    old = SCENES.get(scene.name)
    if old is not None and not isinstance(old, FileScene):
        raise ConfigError(f"{path}: field 'name' = {scene.name!r}: taken by the scene "
                          f"'{scene.name}' ({old.summary}); give the file another name")
    return register(scene, replace=True)


def resolve_scene(name: str) -> str:
    """The registered name of ``name``: a scene file path (``.yaml``/``.yml``) is read and
    registered first; any other name must be registered (:class:`ConfigError` if not)."""
    if is_scene_file(name):
        return load_scene_file(name).name
    return get_scene(name).name


def build_scene(name: str, params, solver: SolverSettings) -> SceneDescription:
    """Build the registered scene ``name`` from its validated parameters and the solver
    settings (``h_factor`` sizes the wall layers, ``gravity`` the hydrostatic start)."""
    return get_scene(name).build(params, solver)


for _scene in (Hydrostatic(), DamBreak(), Wedge(), FlatPlate(), Ditching()):
    register(_scene)

__all__ = ["BodySpec", "FileScene", "GaugeSpec", "Motion", "SCENES", "Scene",
           "SceneDescription", "SegmentSpec", "SolverSettings", "SymmetryPlane", "WindowSpec",
           "build_scene",
           "frozen_array", "get_scene", "import_scene_module", "is_scene_file",
           "load_scene_file", "register", "resolve_scene", "scene_from_file"]
