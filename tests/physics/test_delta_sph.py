"""δ-SPH's density diffusion against the invariant that makes it consistent (Antuono et al.
2010): a linear density field is not diffused.  In the first form (``delta``, Molteni &
Colagrossi 2009) the pair sum cancels a linear field only in a full kernel support, so at
a free surface or a body, where the fluid sum is cut, a pressure gradient drives a
spurious density flux of order δ c0 |∇ρ|; ``antuono`` subtracts the renormalised gradient
and cancels it wherever the support is, cut or full.
"""

import numpy as np
import pytest

from sphstudy.numerics.integrate import evaluate_rates

from .helpers import simulation

DX = 0.05


def _linear_rates(corr: str, dim: int, hydro_off: bool = False):
    """dρ/dt and the gradient after the still tank's density is replaced by a linear field
    at rest: the continuity term is zero at rest, so dρ/dt is the diffusion alone."""
    sim = simulation("hydrostatic", spacing=DX, depth=0.5, width=0.4 if dim == 3 else 0.6,
                     dimension=dim, correction=corr)
    f = sim.fluid
    # ∇ρ of a hydrostatic column at c0 = 10 √(gH) and a sideways part as large
    grad = np.zeros(dim)
    grad[-1] = -2.0
    grad[0] = 2.0
    f.rho[:] = 1000.0 + f.pos @ grad
    f.vel[:] = 0.0
    prm = sim.prm._replace(correction_hydro=0.0) if hydro_off else sim.prm
    evaluate_rates(f, sim.boundary, sim.grid, prm, sim.scratch, False, prm.shift_a > 0.0)
    surface = f.pos[:, -1] > f.pos[:, -1].max() - 2 * sim.h     # supports cut by the surface
    return sim, grad, surface


@pytest.mark.parametrize("dim", [2, 3])
def test_the_renormalised_gradient_is_exact_for_a_linear_field(dim):
    sim, grad, _ = _linear_rates("antuono", dim)
    g = np.empty_like(sim.fluid.grad_rho)
    g[sim.grid.f_order] = sim.fluid.grad_rho            # cell order → particle order
    # exact up to round-off, in the corners and at the surface too (|∇ρ| = 2.8 kg/m⁴;
    # the sums' cancellation leaves ~1e-9 relative)
    assert np.abs(g - grad).max() < 1e-6 * np.abs(grad).max()


@pytest.mark.parametrize("dim", [2, 3])
def test_antuono_does_not_diffuse_a_linear_field_where_delta_does(dim):
    sim, grad, surface = _linear_rates("antuono", dim)
    # scale: the first form's flux at the surface, δ c0 |∇ρ| ~ 0.1 × 22 × 2.8 ≈ 6 kg/m³/s
    scale = sim.prm.correction_strength / sim.h * np.abs(grad).max()
    assert np.abs(sim.fluid.drho).max() < 1e-6 * scale
    first, _, _ = _linear_rates("delta", dim, hydro_off=True)
    # the first form (without the hydrostatic term, which only cancels ρ0 g z / c0²)
    # diffuses the same field at the cut supports: measured 1.9 × scale there (at the walls
    # too), against 1.5e-12 × scale for antuono
    assert np.abs(first.fluid.drho[surface]).max() > 0.1 * scale
    # and only there: in a full support it cancels up to the masses' variation with depth
    # (the tank is filled hydrostatically, m ∝ ρ_H: measured 1.5e-3 × scale)
    interior = ~surface & (first.fluid.wall_sum == 0.0)
    assert np.abs(first.fluid.drho[interior]).max() < 1e-2 * scale


def test_the_closed_form_smallest_eigenvalue_matches_numpy():
    # the well-posedness test of the renormalisation: exact to round-off on random
    # symmetric positive definite matrices, ill-conditioned ones included
    from sphstudy.numerics.corrections import _smallest_eigenvalue
    rng = np.random.default_rng(7)
    for scale in (1.0, 1e-3):
        for _ in range(20):
            a = rng.normal(size=(3, 3))
            m = a @ a.T + scale * np.eye(3)
            m3 = _smallest_eigenvalue(m[0, 0], m[0, 1], m[0, 2], m[1, 1], m[1, 2], m[2, 2], 3)
            m2 = _smallest_eigenvalue(m[0, 0], m[0, 1], 0.0, m[1, 1], 0.0, 0.0, 2)
            assert m3 == pytest.approx(np.linalg.eigvalsh(m)[0], rel=1e-9, abs=1e-12)
            assert m2 == pytest.approx(np.linalg.eigvalsh(m[:2, :2])[0], rel=1e-9, abs=1e-12)
