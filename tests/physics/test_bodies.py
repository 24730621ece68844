"""Rigid bodies: buoyancy of a fixed box, a gauge riding a moving body, a guided drop."""

import numpy as np
import pytest

from sphstudy.config import SolverConfig
from sphstudy.evidence import symmetry_column_share
from sphstudy.scenes.base import Motion
from sphstudy.solver import Simulation

from .bodies import bottom_gauge, box_in_still_water, tank_with_box

G = 9.81
SOLVER = SolverConfig(progress=False)


@pytest.mark.slow
def test_fixed_submerged_box_feels_its_buoyancy():
    # 0.2 m × 0.2 m box, centre 0.5 m deep in a 1 m tank, 40 particles over H; after
    # t √(g/H) = 10 the vertical force, averaged over the last 20 samples, is ρ g A: 2 %
    scene = tank_with_box(box=0.2, box_depth=0.5)
    sim = Simulation(scene, SOLVER)
    forces = []
    end = 10.0 * np.sqrt(1.0 / G)
    for t in np.linspace(0.8 * end, end, 20):
        sim.advance_to(t)
        forces.append(sim.bodies.force[0].copy())
    fz = np.mean(forces, axis=0)[1]
    buoyancy = 1000.0 * G * 0.2 * 0.2
    assert abs(fz / buoyancy - 1) < 0.02
    assert abs(np.mean(forces, axis=0)[0]) < 0.02 * buoyancy


def _box_loads(dim, **kw):
    """Body-frame positions and fluid loads (N, N/m in 2D) of the box's particles at t = 0."""
    sim = Simulation(box_in_still_water(dim=dim, **kw), SolverConfig(progress=False,
                                                                      correction="riemann"))
    m = sim.boundary.body == 0
    return sim.boundary.local[m].copy(), sim.boundary.force[m].copy()


@pytest.mark.parametrize("dim", [2, 3])
def test_half_model_body_carries_the_load_of_the_mirrored_fluid(dim):
    # A box in still water, cut by a symmetry plane, against the whole box: each body
    # particle of the half model carries the load it has in the full model.  At t = 0 the
    # water beyond the plane is the mirror image of the water before it, so the loads agree
    # but for the body particles' extrapolated wall pressure, whose Shepard sums the half
    # model forms from its own side: in hydrostatic water that differs only by the density
    # change across the kernel, Δρ/ρ ~ g 2h / c0² ≈ 1e-5 (measured 3e-6 in 2D and 3D),
    # so 1e-4 of the largest particle load.  Without the mirrored fluid (the plane not
    # declared), the column next to the plane carries 75 % of its load, the share the
    # kernel sums give (evidence.symmetry_column_share: 0.743 in 2D, 0.750 in 3D).
    ax = dim - 2
    full_local, full = _box_loads(dim, half=False)
    index = {tuple(np.round(q, 9)): i for i, q in enumerate(full_local)}
    for declare in (True, False):
        local, load = _box_loads(dim, half=True, declare=declare)
        ref = full[[index[tuple(np.round(q, 9))] for q in local]]
        if declare:
            np.testing.assert_allclose(load, ref, rtol=0, atol=1e-4 * np.abs(full).max())
        else:
            column = np.isclose(local[:, ax], local[:, ax].min()) & (local[:, -1] < 0)
            share = load[column, -1].sum() / ref[column, -1].sum()
            full_share, half_share = symmetry_column_share(dim=dim)
            assert share == pytest.approx(half_share / full_share, abs=0.02)


def test_gauge_follows_moving_body_and_is_dry_above_water():
    # the box descends at 0.5 m/s from 0.2 m above the surface into still water
    v = np.array([0.0, -0.5])
    x0 = np.array([0.5, 1.0 + 0.2])
    scene = tank_with_box(box=0.1, box_z=x0[1], spacing=0.02, tank_height=1.5,
                          motion=Motion.constant_velocity(x0, v), gauges=[bottom_gauge(0.1)],
                          ratios=(1.0, 2.0))
    sim = Simulation(scene, SOLVER)
    times = np.linspace(0.0, 0.5, 26)
    for t in times[1:]:
        sim.advance_to(t)
        pos = sim.gauge_positions()[0]
        np.testing.assert_allclose(pos, x0 + v * t + [0.0, -0.05], rtol=0, atol=1e-12)
        p, s = sim.gauge_pressures(dry_sum=0.1)
        clearance = pos[1] - 1.0                 # gauge height above the free surface
        if clearance > 2 * 2.0 * sim.h:          # no fluid within 2 hg for any ratio
            assert np.all(np.isnan(p)) and np.all(s == 0.0)
        if clearance < -0.1:                     # well submerged: wet, finite, positive
            assert np.all(np.isfinite(p)) and np.all(p > 0)
    np.testing.assert_allclose(sim.bodies.pos[0], x0 + v * 0.5, rtol=0, atol=1e-12)


@pytest.mark.slow
def test_guided_drop_momentum_balance():
    # a 20 kg/m box, free in z only, falls from 5 cm above the water at 1 m/s; the change
    # of its momentum equals the time integral of (hydrodynamic force − weight): 1 %
    mass = 20.0
    motion = Motion.dynamic(velocity=(0.0, -1.0), mass=mass, free=(False, True, False))
    scene = tank_with_box(box=0.1, box_z=1.0 + 0.05 + 0.05, spacing=0.02, tank_height=1.5,
                          motion=motion)
    sim = Simulation(scene, SOLVER)
    times = np.arange(0.0, 0.15 + 1e-12, 2e-4)
    fz, vz = [sim.bodies.force[0, 1]], [sim.bodies.vel[0, 1]]
    for t in times[1:]:
        sim.advance_to(t)
        fz.append(sim.bodies.force[0, 1])
        vz.append(sim.bodies.vel[0, 1])
    fz, vz = np.array(fz), np.array(vz)
    impulse = np.trapezoid(fz - mass * G, times)
    assert vz[-1] > vz.min() + 0.1              # it decelerates on entering the water
    assert np.abs(fz).max() > 3 * mass * G      # through a real impact load
    assert abs(mass * (vz[-1] - vz[0]) - impulse) < 0.01 * abs(impulse)
    np.testing.assert_allclose(sim.bodies.vel[0, 0], 0.0)   # the locked DOF stays locked


def test_3d_pitched_plate_rides_its_prescribed_path_and_loads_it():
    # a 0.2 × 0.1 × 0.03 m plate pitched 10° enters a 3D tank at (vx, vz) = (0.5, −0.5) m/s
    from sphstudy.geometry import box_particles, lattice_block, wall_shell
    from sphstudy.scenes.base import BodySpec, GaugeSpec, SceneDescription, frozen_array
    dx = 0.025
    fluid = lattice_block((0, 0, 0), (0.6, 0.3, 0.3), dx)
    walls = wall_shell((0, 0, 0), (0.6, 0.3, 0.4), dx, 3)
    x0 = np.array([0.2, 0.15, 0.36])
    pitch = np.radians(10.0)
    v = np.array([0.5, 0.0, -0.5])
    body = BodySpec(name="plate", local=frozen_array(box_particles((0.2, 0.1, 0.03), dx)),
                    position=frozen_array(x0), angle=pitch,
                    motion=Motion.constant_velocity(x0, v, angle=pitch))
    gauge = GaugeSpec(name="G", body=0, position=frozen_array([0.05, 0.0, -0.015]))
    scene = SceneDescription(
        name="plate3d", dimension=3, spacing=dx, fluid_pos=frozen_array(fluid),
        fluid_vel=frozen_array(np.zeros_like(fluid)), fluid_depth=frozen_array(0.3 - fluid[:, 2]),
        wall_pos=frozen_array(walls), domain_lo=frozen_array([-0.1] * 3),
        domain_hi=frozen_array([0.7, 0.4, 0.8]), u_max=2.0, end_time=0.1, sample_rate=100.0,
        bodies=(body,), gauges=(gauge,), ratios=(1.0, 2.0))
    sim = Simulation(scene, SOLVER)
    sim.advance_to(0.15)
    c, s = np.cos(pitch), np.sin(pitch)
    expected = x0 + 0.15 * v + [c * 0.05 + s * 0.015, 0.0, s * 0.05 - c * 0.015]
    np.testing.assert_allclose(sim.gauge_positions()[0], expected, atol=1e-12)
    p, _ = sim.gauge_pressures(dry_sum=0.1)
    assert np.all(np.isfinite(p))                 # the gauge is under water by now
    assert sim.bodies.force[0, 2] > 0.0           # the water pushes the plate up


def test_free_pitch_spins_a_dry_body_rigidly():
    # a box above the water, pitch free, no gravity on it, ω0 = 2 rad/s: with no load the
    # pitch grows as ω0 t and a body-frame gauge turns with it (rigid kinematics)
    motion = Motion.dynamic(velocity=(0.0, 0.0), mass=5.0, inertia=0.1, omega=2.0,
                            free=(False, False, True), gravity=False)
    x0 = np.array([0.5, 1.3])
    scene = tank_with_box(box=0.1, box_z=x0[1], spacing=0.02, tank_height=1.6, motion=motion,
                          gauges=[bottom_gauge(0.1)])
    sim = Simulation(scene, SOLVER)
    sim.advance_to(0.2)
    assert sim.bodies.moment[0] == 0.0 and sim.bodies.force[0, 1] == 0.0
    np.testing.assert_allclose(sim.bodies.angle[0], 0.4, rtol=0, atol=1e-12)
    a = 0.4
    np.testing.assert_allclose(sim.gauge_positions()[0],
                               x0 + [0.05 * np.sin(a), -0.05 * np.cos(a)], atol=1e-12)


def _lid_momentum(**solver):
    # a 4 m lid, its lower face on the calm level of a 2 m wide, 0.2 m deep tank whose side
    # walls end at that level, slides at 1 m/s for 0.3 s: it covers the tank throughout, so
    # no edge pushes water and any momentum comes from the tangential wall-fluid terms.
    # Returns the fluid's x momentum (kg m/s per m of depth)
    from sphstudy.geometry import box_particles, lattice_block, wall_shell
    from sphstudy.scenes.base import BodySpec, SceneDescription, frozen_array
    dx, depth = 0.02, 0.2
    fluid = lattice_block((0.0, 0.0), (2.0, depth), dx)
    walls = wall_shell((0.0, 0.0), (2.0, depth), dx, 3)
    lid = BodySpec(name="lid", local=frozen_array(box_particles((4.0, 3 * dx), dx)),
                   position=frozen_array([1.0, depth + 1.5 * dx]),
                   motion=Motion.constant_velocity((1.0, depth + 1.5 * dx), (1.0, 0.0)))
    scene = SceneDescription(
        name="lid", dimension=2, spacing=dx, fluid_pos=frozen_array(fluid),
        fluid_vel=frozen_array(np.zeros_like(fluid)), fluid_depth=frozen_array(depth - fluid[:, 1]),
        wall_pos=frozen_array(walls), domain_lo=frozen_array([-1.5, -0.1]),
        domain_hi=frozen_array([3.5, 0.6]), u_max=2.0, end_time=0.3, sample_rate=100.0,
        bodies=(lid,))
    sim = Simulation(scene, SolverConfig(progress=False, alpha=0.1, **solver))
    sim.advance_to(0.3)
    return float(np.sum(sim.fluid.mass * sim.fluid.vel[:, 0])), sim


def test_slip_walls_do_not_drag_the_water_along():
    # the wall–fluid artificial viscosity acts on tangential sliding as a drag of order
    # α ρ c0 U; wall_alpha = 0 (slip walls) removes it, leaving the zero-mean pressure noise of
    # the lid's particle lattice passing over the fluid's (measured: 10.3 against 0.0015
    # kg m/s per m).  The factor 100 is a clear margin over that noise.
    dragged, a = _lid_momentum()
    slipping, b = _lid_momentum(wall_alpha=0.0)
    assert abs(slipping) < abs(dragged) / 100.0
    same, c = _lid_momentum(wall_alpha=0.1)            # explicit α equals the default: bitwise
    np.testing.assert_array_equal(a.fluid.pos, c.fluid.pos)


@pytest.mark.slow
def test_wedge_half_model_matches_full_model():
    # symmetry plane against the full wedge, 15 mm spacing, Rusanov: the CFC 1000 peak of
    # the Π = 2 gauge at P2 (wetted at 11 ms) agrees within 5 % (issue 5; measured at 8 mm:
    # 329 vs 328 kPa); the vertical force (per unit depth, half model doubled) within 3 %
    import sphstudy
    from sphstudy.filters import cfc_filter

    peaks, forces = [], []
    for symmetric in (True, False):
        ds = sphstudy.run("wedge2d", spacing=0.015, end_time=0.013, ratios="2",
                          correction="rusanov", symmetric=symmetric, progress=False)
        p = cfc_filter(ds.p_gauge.sel(gauge="P2", ratio=2.0).values, cfc=1000,
                       sample_rate=20000.0)
        peaks.append(np.nanmax(p))
        fz = ds.body_force.sel(body="wedge", axis="z").values[-1]
        forces.append(2 * fz if symmetric else fz)
    assert peaks[0] == pytest.approx(peaks[1], rel=0.05)
    assert forces[0] == pytest.approx(forces[1], rel=0.03)
