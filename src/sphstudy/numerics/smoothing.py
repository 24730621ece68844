"""Wendland C2 smoothing kernel (Wendland 1995; Dehnen & Aly 2012), support 2h.

W(q) = α_D (1 − q/2)⁴ (2q + 1),  q = r/h ≤ 2,
α_D = 7/(4π h²) in 2D and 21/(16π h³) in 3D.
∇_i W_ij = F(q) r_ij with F = −5 α_D (1 − q/2)³ / h²  (1/m^(d+2)),
which needs no division by r and is finite at r = 0.
"""

import math

from numba import njit


@njit(cache=True)
def wendland_c2_alpha(h, dim):
    """Normalisation α_D of the Wendland C2 kernel, 1/m^dim."""
    if dim == 2:
        return 7.0 / (4.0 * math.pi * h * h)
    return 21.0 / (16.0 * math.pi * h * h * h)


@njit(cache=True, error_model="numpy", inline="always")
def wendland_c2(r, h, alpha_d):
    """Kernel value W(r) = α_D (1 − q/2)⁴ (2q + 1) for q = r/h < 2, else 0 (1/m^dim)."""
    # r × (1/h): 1/h is loop-invariant in the pair loops, which then multiply, not divide
    q = r * (1.0 / h)
    if q >= 2.0:
        return 0.0
    w = 1.0 - 0.5 * q
    w2 = w * w
    return alpha_d * w2 * w2 * (2.0 * q + 1.0)


@njit(cache=True, error_model="numpy", inline="always")
def wendland_c2_gradient_factor(r, h, alpha_d):
    """F(r) such that ∇_i W_ij = F r_ij, F = −5 α_D (1 − q/2)³ / h² (1/m^(dim+2))."""
    # the constants grouped so that 1/h and −5 α_D / h² are loop-invariant: no division
    # per pair (the order of the products changes the last bit of F, not the kernel)
    q = r * (1.0 / h)
    if q >= 2.0:
        return 0.0
    w = 1.0 - 0.5 * q
    return (-5.0 * alpha_d / (h * h)) * (w * w * w)


@njit(cache=True, error_model="numpy", inline="always")
def pair_smoothing(h_i, h_j, multi, prm, dim):
    """Kernel of a pair: (h_ij m, α_D(h_ij) 1/m^dim, η² = 0.01 h_ij² m², support² 4 h_ij² m²).

    With a smoothing length per particle (``multi``: ``prm.multi_h``, passed as a literal
    by the hot loops, so that the uniform path compiles to the loop it always was) the pair
    uses the mean h_ij = (h_i + h_j)/2, which keeps ∇_i W_ij = −∇_j W_ji, so the pair forces
    stay antisymmetric and momentum is conserved across a change of resolution (Monaghan
    2005, Rep. Prog. Phys. 68, §2.7).  Otherwise every pair has prm.h and the constants come
    from ``prm`` unchanged (loop-invariant in the pair loops).
    """
    if multi:
        h = 0.5 * (h_i + h_j)
        return h, wendland_c2_alpha(h, dim), 0.01 * h * h, 4.0 * h * h
    return prm.h, prm.alpha_d, prm.eta2, 4.0 * prm.h * prm.h
