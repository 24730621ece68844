"""Equation of state of the weakly compressible fluid: Tait/Murnaghan (Monaghan 1994).

  p(ρ) = p0 + B[(ρ/ρ0)^γ − 1],  B = c0² ρ0 / γ                 (paper eq. 2)
  c(ρ) = c0 (ρ/ρ0)^((γ−1)/2)                                  (local sound speed)
  ρ(p) = ρ0 [1 + (p − p0)/B]^(1/γ)                             (inverse)
  e(ρ) = ∫_ρ0^ρ p/ρ'² dρ'                                      (specific elastic energy)
"""

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy", inline="always")
def tait_pressure(rho, prm):
    """(p, c): Tait pressure p0 + B[(ρ/ρ0)^γ − 1] (Pa) and sound speed c0 (ρ/ρ0)^((γ−1)/2) (m/s).

    The pressure is floored at p0 + prm.p_min (cavitation: water cannot carry
    more tension than about one atmosphere below ambient); below it the fluid
    expands without further pull.
    """
    ratio = rho / prm.rho0
    if prm.gamma == 7.0:
        # γ = 7: (ρ/ρ0)^7 and (ρ/ρ0)^3 by multiplication, 10× cheaper than pow
        r3 = ratio * ratio * ratio
        r7 = r3 * r3 * ratio
    else:
        r7 = ratio ** prm.gamma
        r3 = ratio ** (0.5 * (prm.gamma - 1.0))
    return max(prm.p0 + prm.B * (r7 - 1.0), prm.p0 + prm.p_min), prm.c0 * r3


@njit(cache=True, error_model="numpy", inline="always")
def tait_internal_energy(rho, prm):
    """Specific elastic energy of the Tait EOS, e(ρ) = ∫_ρ0^ρ p/ρ'² dρ' (J/kg):

    e = B/(ρ0 (γ − 1)) [(ρ/ρ0)^(γ−1) − 1] + (p0 − B)(1/ρ0 − 1/ρ),  ≈ c0² δ²/2 for
    ρ = ρ0 (1 + δ).  The fluid's density never falls below the cavitation density
    (it is clipped there), so the pressure floor does not enter.
    """
    ratio = rho / prm.rho0
    if prm.gamma == 7.0:
        r3 = ratio * ratio * ratio
        rg1 = r3 * r3
    else:
        rg1 = ratio ** (prm.gamma - 1.0)
    return (prm.B / (prm.rho0 * (prm.gamma - 1.0)) * (rg1 - 1.0)
            + (prm.p0 - prm.B) * (1.0 / prm.rho0 - 1.0 / rho))


@njit(cache=True, error_model="numpy", inline="always")
def tait_density_of(p_rel, rho0, B, gamma):
    """Inverse Tait EOS ρ0 [1 + p_rel/B]^(1/γ) (kg/m³) at p_rel = p − p0 (Pa).

    The base is floored at 1e-3 (ρ ≥ 0.37 ρ0 for γ = 7): far below any state the
    density band lets a run reach.
    """
    base = 1.0 + p_rel / B
    if base < 1e-3:
        base = 1e-3
    return rho0 * base ** (1.0 / gamma)


@njit(cache=True, error_model="numpy")
def tait_density(p, prm):
    """Inverse Tait EOS ρ(p) = ρ0 [1 + (p − p0)/B]^(1/γ), kg/m³, at absolute p (Pa)."""
    return tait_density_of(p - prm.p0, prm.rho0, prm.B, prm.gamma)


def tait_density_array(p_rel, *, rho0: float, B: float, gamma: float):
    """:func:`tait_density_of` for a float or an array of p − p0 (Pa) → ρ (kg/m³), in numpy.

    The same formula, evaluated by numpy for the initial states and the cavitation
    density: numpy's vectorised power rounds differently from the kernels' scalar pow
    in the last bit (for about one input in twenty), and the engine's recorded reference
    state (``tests/physics/data``) was made with this one.
    """
    return rho0 * np.maximum(1.0 + p_rel / B, 1e-3) ** (1.0 / gamma)
