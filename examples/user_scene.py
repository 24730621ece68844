"""A scene defined outside the package: still water over a submerged step.

Register it by importing this file: ``sphstudy run --import examples/user_scene.py step_tank
--out step.nc``, ``scene_modules: [examples/user_scene.py]`` in a study config, or in Python
``import_scene_module("examples/user_scene.py")`` (a plain ``import`` of a module on the
path does the same).  The step is a fixed rigid body; gauges sit in the water above it and
beside it, where the pressure at rest is ρ0 g depth.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sphstudy.fields import ConfigError, spec
from sphstudy.geometry import box_particles, lattice_block, wall_layers, wall_shell
from sphstudy.scenes import (BodySpec, GaugeSpec, Scene, SceneDescription, SolverSettings,
                             frozen_array, register)


@dataclass(frozen=True, kw_only=True)
class StepTankParams:
    """Parameters of the ``step_tank`` scene."""

    depth: float = spec(0.5, "water depth H", "m", lo=0.0, hi=10.0, lo_open=True)
    width: float = spec(1.0, "tank width", "m", lo=0.0, hi=10.0, lo_open=True)
    step_height: float = spec(0.2, "height of the step on the bottom", "m", lo=0.0, hi=10.0,
                              lo_open=True)
    step_width: float = spec(0.3, "width of the step, from the left wall", "m", lo=0.0,
                             hi=10.0, lo_open=True)
    spacing: float = spec(0.025, "particle spacing Δx", "m", lo=0.0, hi=1.0, lo_open=True)
    ratios: tuple = spec((1.0, 2.0), "gauge size ratios Π = hg/h", lo=1.0, hi=20.0)


def build_step_tank(p: StepTankParams, solver: SolverSettings) -> SceneDescription:
    """Water at rest to depth H over a rigid step; released in hydrostatic balance."""
    dx, g = p.spacing, solver.gravity
    layers = wall_layers(solver.h_factor * dx, dx)
    water = lattice_block((0.0, 0.0), (p.width, p.depth), dx)
    # the step's particles fill [0, step_width] × [0, step_height]; no water inside it
    outside = ~((water[:, 0] < p.step_width) & (water[:, 1] < p.step_height))
    water = water[outside]
    step = box_particles((p.step_width, p.step_height), dx)
    walls = wall_shell((0.0, 0.0), (p.width, p.depth + 4 * dx), dx, layers)
    pad = (layers + 1) * dx
    gauges = (GaugeSpec(name="ABOVE", position=frozen_array(
                  [0.5 * p.step_width, 0.5 * (p.step_height + p.depth)])),
              GaugeSpec(name="BESIDE", position=frozen_array(
                  [0.5 * (p.step_width + p.width), 0.5 * p.depth])))
    return SceneDescription(
        name="step_tank", dimension=2, spacing=dx, fluid_pos=frozen_array(water),
        fluid_vel=frozen_array(np.zeros_like(water)),
        fluid_depth=frozen_array(p.depth - water[:, 1]), wall_pos=frozen_array(walls),
        domain_lo=frozen_array([-pad, -pad]),
        domain_hi=frozen_array([p.width + pad, p.depth + 0.5 * p.depth + pad]),
        u_max=math.sqrt(2.0 * g * p.depth), end_time=10.0 * math.sqrt(p.depth / g),
        sample_rate=20.0 / math.sqrt(p.depth / g),
        bodies=(BodySpec(name="step", local=frozen_array(step), position=frozen_array(
            [0.5 * p.step_width, 0.5 * p.step_height])),),
        gauges=gauges, ratios=tuple(p.ratios))


class StepTank(Scene):
    """Still water over a submerged step (a user scene, examples/user_scene.py)."""

    name = "step_tank"
    Params = StepTankParams
    GRAVITY_DRIVEN = True          # water at rest: c0 and the end time scale with √(g H)

    def check(self, p: StepTankParams, solver: SolverSettings) -> None:
        if p.step_height >= p.depth - 4 * p.spacing:
            raise ConfigError(f"field 'step_height' = {p.step_height!r}: the step must stay "
                              f"4 spacings under the surface, <= {p.depth - 4 * p.spacing:.3g} m")
        if p.step_width >= p.width:
            raise ConfigError(f"field 'step_width' = {p.step_width!r}: must be < width = "
                              f"{p.width} m")

    def build(self, p: StepTankParams, solver: SolverSettings) -> SceneDescription:
        return build_step_tank(p, solver)


register(StepTank())
