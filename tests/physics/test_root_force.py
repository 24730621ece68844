"""The jet root's force split (sphstudy.evidence.root_force, docs/accuracy.md, "The
artificial viscosity at the root") recomputes the engine's pair forces from a state in
numpy: on a flowing state it must give the engine's own accelerations."""
import numpy as np
from scipy.spatial import cKDTree

from sphstudy.config import make_run_config
from sphstudy.evidence.root_force import pair_accelerations_of
from sphstudy.numerics.integrate import evaluate_rates
from sphstudy.scenes import build_scene
from sphstudy.solver import Simulation


def test_recomputed_pair_forces_are_the_engines():
    # the dam break with riemann after 0.1 s of flow: pairs approach and recede, so
    # Monaghan's term and the Riemann jump both act (a column at rest would test nothing)
    cfg = make_run_config("dam_break", {"progress": False, "correction": "riemann",
                                        "spacing": 0.0125, "alpha": 0.1})
    sim = Simulation(build_scene(cfg.scene, cfg.params, cfg.solver), cfg.solver)
    sim.advance_to(0.1)
    f, b, prm = sim.fluid, sim.boundary, sim.prm
    evaluate_rates(f, b, sim.grid, prm, sim.scratch, False, False)   # rates of this state
    # fluid particles with no wall particle within 2h: their rates are fluid pairs only
    far = np.isinf(cKDTree(b.pos).query(f.pos, distance_upper_bound=2.0 * prm.h)[0])
    pick = np.flatnonzero(far)
    assert pick.size > 200
    acc = pair_accelerations_of(f.pos, f.vel, f.p, f.rho, f.mass,
                                np.zeros(f.pos.shape[0], bool), pick, h=prm.h, c0=prm.c0,
                                rho0=prm.rho0, gamma=prm.gamma, alpha=prm.alpha,
                                alpha_wall=prm.alpha_wall, beta=prm.beta, riemann=True)
    diss = np.abs(acc["dissipation"]).max()
    assert diss > 1e-3 * np.abs(acc["pressure"]).max()       # the dissipation does act
    assert np.abs(acc["dissipation"] - acc["monaghan"]).max() > 0.0   # and the jump too
    total = acc["pressure"] + acc["dissipation"]
    total[:, -1] -= prm.g
    # the same formulas in another order of summation: round-off, 1e-9 of the largest
    # acceleration (a wrong factor or a missing term would be of order 1)
    scale = np.abs(f.acc[pick]).max()
    np.testing.assert_allclose(total, f.acc[pick], rtol=0.0, atol=1e-9 * scale)
