"""Scene registry: name → (parameter dataclass, pure builder).

A builder takes validated parameters and returns a frozen
:class:`~sphstudy.scenes.base.SceneDescription`; it reads no files and keeps
no globals.
"""

from __future__ import annotations

from ..config import ConfigError
from .base import SceneDescription
from .dam_break import DamBreakParams, build_dam_break
from .ditching import DitchingParams, build_ditching
from .flat_plate import FlatPlateParams, build_flat_plate
from .hydrostatic import HydrostaticParams, build_hydrostatic
from .wedge import WedgeParams, build_wedge

SCENES = {
    "hydrostatic": (HydrostaticParams, build_hydrostatic),
    "dam_break": (DamBreakParams, build_dam_break),
    "wedge2d": (WedgeParams, build_wedge),
    "flat_plate2d": (FlatPlateParams, build_flat_plate),
    "ditching3d": (DitchingParams, build_ditching),
}


def scene_params_class(name: str) -> type:
    """Parameter dataclass of scene ``name``; unknown names raise :class:`ConfigError`."""
    if name not in SCENES:
        raise ConfigError(f"field 'scene' = {name!r}: must be one of {', '.join(sorted(SCENES))}")
    return SCENES[name][0]


def build_scene(name: str, params, *, h_over_dx: float) -> SceneDescription:
    """Build scene ``name`` from its validated parameters.

    ``h_over_dx`` (the solver's h/Δx) sizes the wall layers to cover 2h.
    """
    scene_params_class(name)
    return SCENES[name][1](params, h_over_dx=h_over_dx)


__all__ = ["SCENES", "SceneDescription", "build_scene", "scene_params_class"]
