"""Typed, validated configuration of a run: the solver settings and their assembly with a
scene's parameters.

Every field carries its meaning, unit and allowed range (:mod:`sphstudy.fields`);
:func:`make_run_config` turns ``key=value`` overrides (from Python or the CLI) into a
validated :class:`RunConfig`.  This is the only place where input is checked: the
engine trusts what it receives.
"""

from __future__ import annotations

import dataclasses
import difflib
import json
import os
from dataclasses import dataclass
from typing import Any

from .fields import ConfigError, describe, parse_value, spec, validate
from .scenes import Scene, get_scene, resolve_scene
from .state import CORRECTION_NAMES, CORRECTIONS

__all__ = ["ConfigError", "RunConfig", "SolverConfig", "check_fits_memory", "describe",
           "make_run_config", "spec", "validate"]


@dataclass(frozen=True, kw_only=True)
class SolverConfig:
    """Numerical settings of the SPH solver (scene-independent)."""

    # h/Δx = 1.5: the Wendland C2 gradient moment Σ V r ⊗ ∇W on the initial lattice is close
    # to the identity there, and it sets the pressure bias of a settled tank (docs/accuracy.md)
    h_factor: float = spec(1.5, "smoothing length over particle spacing h/Δx", lo=1.0, hi=2.5)
    cfl: float = spec(0.2, "Courant number of the time step", lo=0.0, hi=1.5, lo_open=True)
    alpha: float = spec(0.02, "Monaghan artificial viscosity α (0.1: impact runs without "
                        "density diffusion stay stable)", lo=0.0, hi=1.0)
    # a body sliding past the water at U drags it through the viscous term with a stress of
    # order α ρ c0 U; walls are slip walls in the inviscid model, so scenes with fast
    # tangential motion set wall_alpha = 0
    wall_alpha: float | None = spec(None, "artificial viscosity α between fluid and wall/body "
                                    "particles; empty: same as alpha; 0: slip walls",
                                    lo=0.0, hi=1.0, optional=True)
    beta: float = spec(0.0, "Monaghan artificial viscosity β", lo=0.0, hi=2.0)
    gamma: float = spec(7.0, "Tait EOS exponent γ", lo=1.0, hi=10.0)
    rho0: float = spec(1000.0, "reference density ρ0", "kg/m^3", lo=0.0, hi=1e5, lo_open=True)
    p0: float = spec(0.0, "reference (background) pressure p0 of the EOS", "Pa", lo=0.0, hi=1e7)
    c0: float | None = spec(None, "reference sound speed; empty: c0_factor × scene u_max",
                            "m/s", lo=0.0, hi=1e5, lo_open=True, optional=True)
    c0_factor: float = spec(10.0, "c0 / expected maximum flow speed (paper eq. 2: >= 10)",
                            lo=1.0, hi=100.0)
    gravity: float = spec(9.81, "gravitational acceleration along -z", "m/s^2", lo=0.0, hi=100.0)
    cavitation_pressure: float = spec(-1.0e5, "floor of the fluid pressure relative to p0 "
                                      "(vapour pressure below ambient)", "Pa", lo=-1e9, hi=0.0)
    wall_min_pressure: float = spec(0.0, "floor of the pressure acting across walls, relative "
                                    "to p0 (0: walls carry no tension)", "Pa", lo=-1e6, hi=0.0)
    end_time: float | None = spec(None, "simulated time; empty: the scene's physical end time",
                                  "s", lo=0.0, hi=1e4, lo_open=True, optional=True)
    sample_rate: float | None = spec(None, "rate of recorded time series; empty: scene default",
                                     "Hz", lo=0.0, hi=1e7, lo_open=True, optional=True)
    sample_rate_shift: float = spec(0.0, "relative change of the sample rate (5e-4: 20 010 Hz "
                                    "for 20 kHz): the steps are cut at the sample times, so "
                                    "this perturbs the run by fractions of a time step; runs "
                                    "repeated with a few shifts give the run-to-run spread",
                                    lo=-0.01, hi=0.01)
    snapshot_interval: float = spec(0.0, "time between particle snapshots, 0 = final state only",
                                    "s", lo=0.0, hi=1e4)
    gauge_dry_sum: float = spec(0.1, "a gauge whose kernel sum Σ V W is below this reports NaN "
                                "(dry); a fully wetted gauge has ≈ 1, one on a wall ≈ 0.5",
                                lo=0.0, hi=1.0, lo_open=True)
    gauge_walls: bool = spec(False, "gauges also average the wetted wall/body particles' "
                             "extrapolated pressure (false: fluid only, as the paper)",
                             choices=(True, False))
    density_band: float = spec(0.5, "run stops if |ρ/ρ0 − 1| exceeds this", lo=0.0, hi=10.0,
                               lo_open=True)
    dt_floor_ratio: float = spec(1e-3, "run stops if Δt < this × CFL h / c0", lo=0.0, hi=1.0,
                                 lo_open=True)
    # Σ_b V_b W_ib at a flat wall (h = 1.5 Δx) rises from about 0.25 at the first fluid layer
    # through 0.5 on the wall surface to 0.75 at the first wall layer; 0.8 flags a particle
    # that has passed the first wall layer (healthy runs' peaks: docs/accuracy.md)
    wall_sum_limit: float = spec(0.8, "run stops if a fluid particle's wall kernel sum "
                                 "Σ_b V_b W_ib exceeds this (the particle is inside a wall or "
                                 "body)", lo=0.5, hi=10.0, lo_open=True)
    speed_limit: float = spec(1.0, "run stops if a fluid particle is faster than this × c0 "
                              "(weak compressibility needs Mach ≪ 1)", lo=0.0, hi=100.0,
                              lo_open=True)
    # healthy runs stay below 1 (the dam break's walls come closest), runs that blew up
    # without tripping any other criterion lie well above 1.25 (docs/accuracy.md)
    energy_limit: float = spec(1.25, "run stops if the fluid's kinetic energy exceeds this × "
                               "the energy supplied to it (initial kinetic energy, work of "
                               "moving walls and bodies, potential and elastic energy "
                               "released) + 1e-3 × ½ M u_max²", lo=0.0, hi=1e6, lo_open=True)
    correction: str = spec("none", "pressure correction: " + "; ".join(
        f"{name} ({doc})" for name, (_, doc) in CORRECTIONS.items()),
        choices=CORRECTION_NAMES)
    rusanov_eps: float = spec(0.5, "strength ε of the Rusanov flux, also the u* of riemann "
                              "(paper: about 0.5)",
                              lo=0.0, hi=2.0, lo_open=True)
    shepard_every: int = spec(20, "steps between Shepard re-initialisations (paper: f = 20)",
                              lo=1, hi=100000)
    delta: float = spec(0.1, "δ of the δ-SPH density diffusion (delta, antuono)", lo=0.0,
                        hi=1.0, lo_open=True)
    # A = 2 is the middle of Skillen et al.'s (2013) range 1-6 and DualSPHysics' default
    shifting: float = spec(0.0, "particle shifting coefficient A of δr = −A h |v| Δt ∇C "
                           "(Lind et al. 2012 with Skillen et al. 2013's D; 0: off); "
                           "combines with every correction", lo=0.0, hi=10.0)
    # applied every k steps with Δt the time since the last shift: the same displacement
    # per unit time at 1/k of the sums' cost (docs/accuracy.md, particle shifting)
    shifting_every: int = spec(3, "steps between particle shifts; each shifts with the "
                               "time since the last one as Δt", lo=1, hi=10)
    # ∇·r below a flat surface of the lattice at h = 1.5 Δx (measured): 1.24, 1.82, then
    # 1.995 from the third layer on (2D); 2.00, 2.83, 3.002 (3D).  0.96 dim puts the first
    # two layers, whose supports the surface cuts, in the surface band: with DualSPHysics'
    # 1.5 the second layer is shifted towards the surface and a still tank's pressure
    # near the surface drifts by 2 % (docs/accuracy.md, particle shifting)
    shifting_surface: float | None = spec(None, "position divergence ∇·r below which a "
                                          "particle is in the free-surface band and is "
                                          "shifted along the surface only; empty: 0.96 × "
                                          "dim (1.92 in 2D, 2.88 in 3D)", lo=0.0, hi=3.0,
                                          optional=True)
    # 0.9: between a particle in contact with a wall (σ ≈ 1) and the first row of a free
    # surface (σ ≈ 0.75 at h = 1.5 Δx; the second 0.99); docs/accuracy.md, "The ringing"
    surface_clamp: float = spec(0.0, "kernel support Σ V W (fluid and walls) below which "
                                "walls and bodies do not compress a fluid particle: a body "
                                "across an air gap inside the kernel is not yet in contact "
                                "(free-surface clamp); 0: off",
                                lo=0.0, hi=0.99)
    # 0.95: between the first row of a free surface (σ ≈ 0.75, 0.82 in a corner, at
    # h = 1.5 Δx) and the second (0.99); docs/accuracy.md, "The mean excess over the ideal
    # gauge"
    surface_reset: float = spec(0.0, "kernel support Σ V W (fluid and walls) below which a "
                                "fluid particle is on the free surface: after every step "
                                "its pressure is kept within [0, ρ0 g 2h]: no tension, and no "
                                "more than a surface at rest holds within the kernel's "
                                "reach; 0: off",
                                lo=0.0, hi=0.99)
    riemann_walls: bool = spec(False, "riemann only: walls and bodies through the same "
                               "limited Riemann interface as fluid pairs, posed along the "
                               "wall's normal against a mirrored state (velocity 2 v_wall − "
                               "v_i, Zhang et al. 2017), on top of wall_alpha",
                               choices=(True, False))
    reorder_every: int = spec(20, "steps between reorderings of particle memory by cell",
                              lo=1, hi=100000)
    cell_reach: int = spec(2, "neighbour cells per kernel support (cell edge 2h/cell_reach)",
                           choices=(1, 2, 3))
    threads: int | None = spec(None, "numba threads; empty: all cores", lo=1, hi=1024,
                               optional=True)
    progress: bool = spec(True, "show a tqdm progress bar", choices=(True, False))


@dataclass(frozen=True, kw_only=True)
class RunConfig:
    """A scene name, its validated parameters and the solver settings."""

    scene: str
    params: Any
    solver: SolverConfig

    def to_json(self) -> str:
        """The full config as JSON (stored in every output file)."""
        return json.dumps({"scene": self.scene, "params": dataclasses.asdict(self.params),
                           "solver": dataclasses.asdict(self.solver)}, sort_keys=True)


def make_run_config(scene: str | Scene, overrides: dict[str, Any] | None = None) -> RunConfig:
    """Validated :class:`RunConfig` for ``scene`` (a registered name, a YAML scene file,
    which is then registered, or a :class:`Scene`) with ``overrides`` (key → value or string).

    Keys name a scene parameter or a :class:`SolverConfig` field; an unknown key
    raises :class:`ConfigError` with the closest known names.  The scene's
    ``SOLVER_DEFAULTS`` apply unless overridden.
    """
    sc = get_scene(resolve_scene(scene)) if isinstance(scene, str) else scene
    scene_fields = {f.name: f for f in dataclasses.fields(sc.Params)}
    solver_fields = {f.name: f for f in dataclasses.fields(SolverConfig)}
    scene_kw: dict[str, Any] = {}
    solver_kw: dict[str, Any] = {}
    for key, value in (overrides or {}).items():
        target = scene_fields.get(key) or solver_fields.get(key)
        if target is None:
            close = difflib.get_close_matches(key, list(scene_fields) + list(solver_fields), n=3)
            hint = f"; did you mean {', '.join(repr(c) for c in close)}?" if close else ""
            raise ConfigError(f"unknown field '{key}' for scene '{sc.name}'{hint}")
        parsed = parse_value(value, target.default, key, target.metadata,
                             integer=str(target.type).split("|")[0].strip() == "int")
        (scene_kw if key in scene_fields else solver_kw)[key] = parsed
    for key in sc.SOLVER_DEFAULTS:           # a scene file's `solver:` block lands here
        if key not in solver_fields:
            close = difflib.get_close_matches(key, list(solver_fields), n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            raise ConfigError(f"scene '{sc.name}': unknown field 'solver.{key}' among its "
                              f"recommended solver settings{hint}")
    solver_kw = {**sc.SOLVER_DEFAULTS, **solver_kw}
    params = validate(sc.Params(**scene_kw))
    solver = validate(SolverConfig(**solver_kw))
    if sc.GRAVITY_DRIVEN and solver.gravity <= 0.0:
        raise ConfigError(f"field 'gravity' = {solver.gravity!r}: scene '{sc.name}' is driven "
                          f"by gravity; must be in (0, 100] m/s^2")
    sc.check(params, solver)
    return RunConfig(scene=sc.name, params=params, solver=solver)


#: bytes a run holds per fluid and per boundary particle in ``dim`` dimensions: the float64
#: arrays of sphstudy.state (Fluid: pos, vel, acc, vel_half, 10 scalars, the packed row of
#: 2 dim + 4; Boundary: pos, vel, acc, local, force, 4 scalars, the packed row of
#: 3 dim + 4) with the cell lists and reorder scratch, doubled for the builder's temporaries
def bytes_per_particle(dim: int) -> tuple[int, int]:
    """(fluid, boundary) bytes per particle of a run in ``dim`` dimensions (estimate)."""
    fluid = 4 * dim + 10 + 2 * dim + 4 + dim + 2 + 2
    boundary = 5 * dim + 4 + 3 * dim + 4 + 2
    return 2 * 8 * fluid, 2 * 8 * boundary


def machine_memory() -> int | None:
    """Physical memory of this machine (bytes), None where the OS does not say."""
    try:
        return int(os.sysconf("SC_PAGE_SIZE")) * int(os.sysconf("SC_PHYS_PAGES"))
    except (AttributeError, ValueError, OSError):
        return None


def check_fits_memory(config: RunConfig, *, memory: int | None = None) -> None:
    """Refuse a run whose particles cannot fit in ``memory`` bytes (default: this machine's).

    The particle counts come from :meth:`~sphstudy.scenes.Scene.estimate_particles` (coarse
    builds, nothing of the requested size is allocated); raises :class:`ConfigError` naming
    the scene's resolution parameter, the estimate and the coarsest value that would fit.
    """
    memory = machine_memory() if memory is None else memory
    scene = get_scene(config.scene)
    counts = scene.estimate_particles(config.params, config.solver)
    if memory is None or counts is None:
        return
    n_f, n_b, dim = counts
    per_f, per_b = bytes_per_particle(dim)
    need = n_f * per_f + n_b * per_b
    if need <= memory:
        return
    key = scene.RESOLUTION
    value = getattr(config.params, key)
    factor = (need / memory) ** (1.0 / dim)
    fits = value * factor if scene.FINER < 0 else value / factor
    bound = f">= {fits:.3g}" if scene.FINER < 0 else f"<= {fits:.3g}"
    raise ConfigError(f"field '{key}' = {value!r}: about {n_f + n_b:.3g} particles "
                      f"needing {need / 2**30:.3g} GiB, more than this machine's "
                      f"{memory / 2**30:.3g} GiB; must be {bound} {scene.resolution_units}")
