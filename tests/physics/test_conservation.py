"""Conservation laws of the pair forces: a free droplet without walls or gravity."""

import numpy as np

from sphstudy.config import SolverConfig
from sphstudy.scenes.base import SceneDescription, frozen_array
from sphstudy.geometry import lattice_block
from sphstudy.solver import Simulation


def _droplet(dim):
    dx = 0.02
    pos = lattice_block(np.zeros(dim), np.full(dim, 0.3 if dim == 2 else 0.16), dx)
    rng = np.random.default_rng(3)
    vel = rng.normal(0.0, 0.3, pos.shape)
    vel -= vel.mean(0)
    vel[:, 0] += 0.5                       # net drift 0.5 m/s along x
    zeros = np.zeros(pos.shape[0])
    return SceneDescription(
        name="droplet", dimension=dim, spacing=dx, fluid_pos=frozen_array(pos),
        fluid_vel=frozen_array(vel), fluid_depth=frozen_array(zeros),
        wall_pos=frozen_array(np.zeros((0, dim))), domain_lo=frozen_array(np.full(dim, -2.0)),
        domain_hi=frozen_array(np.full(dim, 2.0)), u_max=1.0, end_time=0.1, sample_rate=100)


def test_momentum_and_mass_conserved_2d_and_3d():
    for dim in (2, 3):
        sim = Simulation(_droplet(dim), SolverConfig(gravity=0.0, alpha=0.1, progress=False))
        f = sim.fluid
        p0 = (f.mass[:, None] * f.vel).sum(0)
        m0 = f.mass.sum()
        sim.advance_to(0.05)
        p1 = (f.mass[:, None] * f.vel).sum(0)
        # the pair forces are antisymmetric, so momentum changes only by round-off
        # (~1e-16 relative per step, a few hundred steps)
        assert np.allclose(p1, p0, rtol=0, atol=1e-12 * np.abs(p0).max())
        assert f.mass.sum() == m0
        assert sim.steps > 50


def _shot(spray_z):
    """A resting droplet with one particle shot upward at 20 m/s out of a 0.5 m box."""
    import dataclasses
    sc = _droplet(2)
    vel = np.zeros_like(sc.fluid_vel)
    top = np.argmax(sc.fluid_pos[:, 1])
    vel[top] = (0.0, 20.0)
    return dataclasses.replace(sc, fluid_vel=frozen_array(vel), spray_z=spray_z,
                               domain_lo=frozen_array([-0.2, -0.2]),
                               domain_hi=frozen_array([0.5, 0.5])), top


# the shot particle is at 2 c0 and carries more kinetic energy than ½ M u_max²: both
# stop criteria are relaxed here so that the domain rules are what is tested
_SHOT_SOLVER = SolverConfig(gravity=0.0, progress=False, speed_limit=5.0, energy_limit=100.0)


def test_spray_above_spray_z_is_retired_and_the_run_goes_on():
    scene, top = _shot(spray_z=0.0)
    sim = Simulation(scene, _SHOT_SOLVER)
    m0 = sim.fluid.mass.sum()
    sim.advance_to(0.05)                         # 20 m/s × 0.05 s = 1 m: it left the box
    retired = sim.fluid.mass == 0.0
    assert retired.sum() == 1 and sim.fluid.ids[retired][0] == top
    assert sim.fluid.mass.sum() < m0
    assert np.all(sim.fluid.vel[retired] == 0.0)


def test_leaving_below_spray_z_stops_with_a_diagnosis():
    from sphstudy.diagnostics import SimulationDiverged
    scene, top = _shot(spray_z=10.0)
    sim = Simulation(scene, _SHOT_SOLVER)
    try:
        sim.advance_to(0.05)
    except SimulationDiverged as exc:
        assert exc.criterion == "particle left the computational domain"
        assert exc.particles == [top] and exc.step > 0 and 0 < exc.time < 0.05
    else:
        raise AssertionError("the run should have stopped")


def test_cavitation_floor_of_the_eos():
    from sphstudy.numerics.eos import tait_pressure
    sim = Simulation(_droplet(2), SolverConfig(gravity=0.0, progress=False,
                                               cavitation_pressure=-5e3))
    prm = sim.prm
    p, c = tait_pressure(1010.0, prm)
    assert abs(p / (prm.B * ((1010.0 / 1000.0) ** 7 - 1.0)) - 1) < 1e-12   # Tait above the floor
    assert tait_pressure(700.0, prm)[0] == -5e3              # held at the floor below it
