"""The engine's own divergence detection: each criterion stops the run at once,
names the criterion and the offending particles, and a healthy run never trips it."""

import dataclasses

import numpy as np
import pytest

from sphstudy.config import SolverConfig
from sphstudy.diagnostics import SimulationDiverged
from sphstudy.geometry import lattice_block
from sphstudy.scenes.base import SceneDescription, frozen_array
from sphstudy.solver import Simulation
from sphstudy.state import STATUS_ENERGY, STATUS_NAMES, STATUS_PENETRATION, STATUS_SPEED

DX = 0.02


def _tank_with_floor(dim: int) -> SceneDescription:
    """Resting water block on a 3-layer floor (u_max = 1 m/s, so c0 = 10 m/s)."""
    extent = np.full(dim, 0.2)
    fluid = lattice_block(np.zeros(dim), extent, DX)
    lo = np.zeros(dim)
    lo[-1] = -3 * DX
    hi = extent.copy()
    hi[-1] = 0.0
    floor = lattice_block(lo, hi, DX)        # layers at z = −Δx/2, −3Δx/2, −5Δx/2
    depth = extent[-1] - fluid[:, -1]
    return SceneDescription(
        name="floor", dimension=dim, spacing=DX, fluid_pos=frozen_array(fluid),
        fluid_vel=frozen_array(np.zeros_like(fluid)), fluid_depth=frozen_array(depth),
        wall_pos=frozen_array(floor), domain_lo=frozen_array(np.full(dim, -1.0)),
        domain_hi=frozen_array(np.full(dim, 1.0)), u_max=1.0, end_time=0.01, sample_rate=1000)


def _stopped(scene: SceneDescription, **solver) -> SimulationDiverged:
    sim = Simulation(scene, SolverConfig(progress=False, **solver))
    with pytest.raises(SimulationDiverged) as info:
        sim.advance_to(scene.end_time)
    return info.value


@pytest.mark.parametrize("dim", [2, 3])
def test_a_particle_inside_the_floor_is_a_penetration(dim):
    sc = _tank_with_floor(dim)
    pos = np.array(sc.fluid_pos)
    k = int(np.argmin(np.abs(pos - 0.1).sum(1) - pos[:, -1]))   # a bottom particle mid-tank
    pos[k, -1] = -1.5 * DX                   # on the second wall layer: Σ V W ≈ 0.97
    exc = _stopped(dataclasses.replace(sc, fluid_pos=frozen_array(pos)))
    assert exc.criterion == STATUS_NAMES[STATUS_PENETRATION]
    assert exc.particles[0] == k and exc.step == 1
    assert "Σ V W" in exc.details


def test_a_particle_faster_than_the_speed_limit_stops_the_run():
    sc = _tank_with_floor(2)
    vel = np.zeros_like(sc.fluid_vel)
    vel[7] = (12.0, 0.0)                     # 1.2 c0
    exc = _stopped(dataclasses.replace(sc, fluid_vel=frozen_array(vel)), energy_limit=1e3)
    assert exc.criterion == STATUS_NAMES[STATUS_SPEED]
    assert exc.particles[0] == 7 and exc.step == 1
    # the same particle at 0.9 c0 is allowed: the run goes on (one sample period)
    vel[7] = (9.0, 0.0)
    sim = Simulation(dataclasses.replace(sc, fluid_vel=frozen_array(vel)),
                     SolverConfig(progress=False, energy_limit=1e3))
    sim.advance_to(1e-3)


def test_kinetic_energy_from_nowhere_stops_the_run():
    sc = _tank_with_floor(2)
    sim = Simulation(sc, SolverConfig(progress=False))
    # kinetic energy that no source supplied (the tank started at rest, no wall moves):
    # every particle at 0.5 m/s after the start, 0.25 × ½ M u_max², far above the floor
    sim.fluid.vel[:, 0] = 0.5
    with pytest.raises(SimulationDiverged) as info:
        sim.advance_to(sc.end_time)
    exc = info.value
    assert exc.criterion == STATUS_NAMES[STATUS_ENERGY]
    assert "kinetic energy" in exc.details and "supplied" in exc.details and exc.step == 1
    # the same velocities as the initial condition are supplied energy: the run goes on
    vel = np.tile([0.5, 0.0], (sc.n_fluid, 1))
    sim = Simulation(dataclasses.replace(sc, fluid_vel=frozen_array(vel)),
                     SolverConfig(progress=False))
    sim.advance_to(1e-3)


def test_a_real_blow_up_is_stopped_by_the_energy_check():
    import sphstudy
    # CFL 1 on the coarse wedge without a correction: the stress map's unstable corner.
    # The old absolute bound (½ M u_max²) let it run to 13 ms; energy from nowhere stops it
    # much earlier
    with pytest.raises(SimulationDiverged) as info:
        sphstudy.run("wedge2d", spacing=0.02, cfl=1.0, ratios="2", sample_rate=2000.0,
                     correction="none", threads=1, progress=False)
    assert info.value.criterion == STATUS_NAMES[STATUS_ENERGY]
    assert info.value.time < 0.013


def test_the_resting_tank_trips_no_criterion():
    sim = Simulation(_tank_with_floor(2), SolverConfig(progress=False))
    sim.advance_to(0.01)
    # Σ V W of the first layer at a flat floor is 0.25 (h = 1.5 Δx), far below the 0.8 limit
    assert 0.2 < sim.fluid.wall_sum.max() < 0.35


def test_work_of_the_moving_body_matches_its_load_times_velocity():
    # the energy check integrates Σ m a_ib · v_b of the wall pairs every step; the body's
    # load from this water is the exact reaction of those pair forces, so ∫ −F · V dt over
    # the samples must agree up to the time quadrature (trapezoid at 50 µs against per-step
    # sums: measured 0.16 %).  The half model's body also carries the mirrored water's load
    # (its symmetry plane), which is work on the water beyond the plane, not on this water:
    # the balance holds for the load without it, and the load with it does more work
    from sphstudy.config import make_run_config
    from sphstudy.numerics.integrate import evaluate_loads
    from sphstudy.scenes import build_scene
    cfg = make_run_config("wedge2d", {"spacing": 0.02, "correction": "rusanov",
                                      "progress": False})
    sim = Simulation(build_scene(cfg.scene, cfg.params, cfg.solver),
                     cfg.solver)
    own = sim.prm._replace(sym_on=np.zeros_like(sim.prm.sym_on))
    times = np.linspace(0.0, 0.012, 241)
    power = [[0.0, 0.0]]
    for t in times[1:]:
        sim.advance_to(t)
        both = float(-sim.bodies.force[0] @ sim.bodies.vel[0])
        evaluate_loads(sim.fluid, sim.boundary, sim.bodies, sim.grid, own)
        power.append([float(-sim.bodies.force[0] @ sim.bodies.vel[0]), both])
        evaluate_loads(sim.fluid, sim.boundary, sim.bodies, sim.grid, sim.prm)
    power = np.array(power)
    work, work_mirrored = np.sum(0.5 * (power[1:] + power[:-1]) * np.diff(times)[:, None],
                                 axis=0)
    assert work > 100.0                                  # the wedge is well into the water
    assert sim.bodies.work_in[0] == pytest.approx(work, rel=0.01)
    assert work_mirrored > 1.001 * work
