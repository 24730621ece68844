"""Stop criteria of a run: the per-step status from the particles' checks, and the
energies of the energy check.

SPH with artificial viscosity only dissipates, so a fluid whose kinetic energy exceeds
what was supplied to it (initial kinetic energy, work of moving walls and bodies,
potential and elastic energy released) is a numerical blow-up.
"""

from numba import njit, prange

from ..state import (STATUS_DENSITY_BAND, STATUS_ENERGY, STATUS_LEFT_DOMAIN, STATUS_NONFINITE,
                     STATUS_OK, STATUS_PENETRATION, STATUS_SPEED)
from .eos import tait_internal_energy


@njit(cache=True, error_model="numpy", inline="always")
def _particle_energies(i, pos, v2, rho, mass, prm):
    """(½ m v², m g z, m e(ρ)) of particle i (J, J/m in 2D); v2 = |v|² (m²/s²)."""
    m = mass[i]
    return (0.5 * m * v2, m * prm.g * pos[i, pos.shape[1] - 1],
            m * tait_internal_energy(rho[i], prm))


@njit(cache=True, parallel=True, error_model="numpy")
def fluid_energies(pos, vel, rho, mass, prm):
    """(kinetic Σ ½ m v², potential Σ m g z, elastic Σ m e(ρ)) of the fluid, J (J/m in 2D);
    retired spray (mass 0) counts nothing."""
    ek = 0.0
    ep = 0.0
    ee = 0.0
    for i in prange(pos.shape[0]):
        if mass[i] > 0.0:
            v2 = 0.0
            for d in range(pos.shape[1]):
                v2 += vel[i, d] * vel[i, d]
            k, p, e = _particle_energies(i, pos, v2, rho, mass, prm)
            ek += k
            ep += p
            ee += e
    return ek, ep, ee


@njit(cache=True)
def energy_supplied(ep, ee, work_in, prm):
    """Energy the fluid can have drawn on since t = 0 (J, J/m in 2D): its initial
    kinetic energy, the work of the moving walls and bodies, and the potential and
    elastic energy it has released since (each counted only when released)."""
    return prm.ek0 + work_in + max(prm.ep0 - ep, 0.0) + max(prm.ee0 - ee, 0.0)


@njit(cache=True)
def step_status(n_bad, n_band, n_out, n_in, n_fast, ek, supplied, prm):
    """Map the per-step failure counts to a status code (first failing criterion).

    Energy: the fluid's kinetic energy ek may not exceed prm.energy_ratio × the energy
    supplied to it (:func:`energy_supplied`) + prm.energy_floor: SPH with artificial
    viscosity only dissipates, so kinetic energy from nowhere is a numerical blow-up.
    """
    if n_bad > 0:
        return STATUS_NONFINITE
    if n_out > 0:
        return STATUS_LEFT_DOMAIN
    if n_in > 0:
        return STATUS_PENETRATION
    if n_fast > 0:
        return STATUS_SPEED
    if ek > prm.energy_ratio * supplied + prm.energy_floor:
        return STATUS_ENERGY
    if n_band > 0:
        return STATUS_DENSITY_BAND
    return STATUS_OK
