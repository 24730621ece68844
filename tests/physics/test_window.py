"""The active window (``numerics/window.py``): water outside it is frozen exactly, and the
ditching plate's gauge, panel and force histories do not depend on it (issue 22, item 3:
within 1 %)."""

import math

import numpy as np
import pytest

from sphstudy.config import make_run_config
from sphstudy.numerics.window import mark_active
from sphstudy.run import run
from sphstudy.scenes import WindowSpec, build_scene

from .helpers import simulation

SPACING = 0.05     # m: 10 particles across the half plate, 2 607 steps to the end


def test_marks_are_the_closed_window():
    pos = np.array([[-1.0, 0.0], [0.0, 0.0], [0.5, 1.0], [1.0, 0.0], [1.0 + 1e-12, 0.0]])
    active = np.full(5, 7, np.int64)
    mark_active(pos, np.array([0.0, 1.0]), active)
    assert active.tolist() == [0, 1, 1, 1, 0]


def test_the_ditching_window_runs_with_the_spray_root():
    """The front runs ahead of the trailing edge at V / tan α, the speed at which the calm
    level's intersection with the sinking plate moves along x."""
    cfg = make_run_config("ditching3d", {"spacing": SPACING, "window_ahead": 1.25,
                                         "window_behind": 0.5})
    sc = build_scene(cfg.scene, cfg.params, cfg.solver)
    p = cfg.params
    assert sc.window == WindowSpec(body=0, behind=-0.5 * p.plate_length,
                                   ahead=1.25 * p.plate_length,
                                   speed=p.vz / math.tan(math.radians(p.pitch)))
    off = make_run_config("ditching3d", {"spacing": SPACING, "window_ahead": 0.0})
    assert build_scene(off.scene, off.params, off.solver).window is None


def test_frozen_water_keeps_its_state_bit_for_bit():
    """Water the front has not reached is neither kicked, drifted nor compressed: its
    position, velocity and density are the initial ones, exactly, while the water inside
    moves; the mass is conserved."""
    sim = simulation("ditching3d", spacing=SPACING, window_ahead=1.25, window_behind=0.5)
    f = sim.fluid
    x0, v0, rho0 = sim.by_id(f.pos).copy(), sim.by_id(f.vel).copy(), sim.by_id(f.rho).copy()
    m0 = f.mass.sum()
    sim.advance_to(0.002)
    w = sim.prm
    front = sim.bodies.pos[0, 0] + w.window_ahead + w.window_speed * sim.t
    never = x0[:, 0] > front
    assert 0.3 < never.mean() < 0.8
    x, v, rho = sim.by_id(f.pos), sim.by_id(f.vel), sim.by_id(f.rho)
    assert np.array_equal(x[never], x0[never])
    assert np.array_equal(v[never], v0[never])
    assert np.array_equal(rho[never], rho0[never])
    assert np.abs(v[~never]).max() > 0.1
    assert f.mass.sum() == pytest.approx(m0, rel=1e-12)


#: the tank the window's reach was first measured in (0.5 W beside the plate, 0.3 L deep)
WINDOW_TANK = {"tank_side": 0.5, "tank_depth": 0.3}


@pytest.fixture(scope="module", params=["window_tank", "scene_tank"])
def whole_and_window(request):
    tank = WINDOW_TANK if request.param == "window_tank" else {}
    whole = run("ditching3d", spacing=SPACING, window_ahead=0.0, progress=False, **tank)
    window = run("ditching3d", spacing=SPACING, progress=False, **tank)
    return request.param, whole, window


@pytest.mark.slow
@pytest.mark.parametrize("quantity", ["gauge", "panel", "force"])
def test_ditching_loads_do_not_depend_on_the_window(whole_and_window, quantity):
    """The Π = 2 gauge, the contact panel and the vertical plate force over the whole run,
    the scene's window (2 L ahead of the spray root, 0.75 L behind the trailing edge)
    against the whole tank: every sample within 1 % of the whole run's peak, the bound of
    issue 22.  Measured at this spacing in the scene's tank (1.5 W beside the plate, 0.8 L
    deep): 0.25 %, 0.33 % and 0.61 %, where two whole-tank runs perturbed by the sample
    rate differ by 0.02 %, 0.03 % and 0.08 %; the earlier window (1.25 L ahead, 0.5 L
    behind) gives 1.39 %, 1.75 % and 1.84 % there, so the test can fail (docs/accuracy.md,
    "The active window").  In the smaller tank the window was first sized in (0.5 W, 0.3 L)
    the earlier window gave 0.17 %, 0.21 % and 0.17 %."""
    _, whole, window = whole_and_window
    pick = {"gauge": lambda ds: ds.p_gauge.sel(ratio=2.0)[0],
            "panel": lambda ds: ds.p_contact[0],
            "force": lambda ds: ds.body_force[0, 2]}[quantity]
    a, b = pick(whole).values, pick(window).values
    # a gauge reads NaN while its support holds no water: at the same samples in both
    seen = np.isfinite(a)
    assert np.array_equal(seen, np.isfinite(b)) and seen.mean() > 0.5
    assert np.abs(b[seen] - a[seen]).max() <= 0.01 * np.abs(a[seen]).max()
