"""Run diagnostics and the divergence diagnosis."""

from __future__ import annotations

import math

import numpy as np

from .numerics.checks import energy_supplied, fluid_energies
from .state import (STATUS_DENSITY_BAND, STATUS_ENERGY, STATUS_LEFT_DOMAIN, STATUS_NAMES,
                    STATUS_NONFINITE, STATUS_PENETRATION, STATUS_SPEED)


class SimulationDiverged(RuntimeError):
    """The run failed a stability criterion; nothing of it is written.

    Attributes: step, time (s), criterion (text), particles (original ids of
    the worst particles), details (text).
    """

    def __init__(self, *, step: int, time: float, criterion: str, particles: list[int],
                 details: str):
        self.step, self.time, self.criterion = step, time, criterion
        self.particles, self.details = particles, details
        super().__init__(f"simulation diverged at step {step}, t = {time:.6g} s: {criterion}; "
                         f"worst particles {particles}: {details}")


def _worst(score: np.ndarray, k: int = 5) -> np.ndarray:
    return np.argsort(-score, kind="stable")[:k]


def diagnose(sim, status: int) -> SimulationDiverged:
    """Build the :class:`SimulationDiverged` for a failed ``status`` of ``sim``."""
    f, prm = sim.fluid, sim.prm
    if status == STATUS_NONFINITE:
        bad = ~(np.isfinite(f.pos).all(1) & np.isfinite(f.vel).all(1) & np.isfinite(f.rho))
        idx = np.flatnonzero(bad)[:5]
        details = f"{int(bad.sum())} particles with non-finite state"
    elif status == STATUS_LEFT_DOMAIN:
        out = np.maximum(prm.dom_lo - f.pos, 0).max(1) + np.maximum(f.pos - prm.dom_hi, 0).max(1)
        idx = _worst(out)
        idx = idx[out[idx] > 0]
        details = "; ".join(f"id {f.ids[i]} at {np.round(f.pos[i], 4).tolist()} m" for i in idx)
    elif status == STATUS_PENETRATION:
        idx = _worst(f.wall_sum)
        details = (f"wall kernel sum limit {prm.wall_sum_max:.3g}; "
                   + "; ".join(f"id {f.ids[i]} Σ V W = {f.wall_sum[i]:.3f} at "
                               f"{np.round(f.pos[i], 4).tolist()} m" for i in idx))
    elif status in (STATUS_SPEED, STATUS_ENERGY):
        speed = np.linalg.norm(f.vel, axis=1)
        idx = _worst(speed)
        ek, ep, ee = fluid_energies(f.pos, f.vel, f.rho, f.mass, prm)
        supplied = energy_supplied(ep, ee, float(sim.bodies.work_in[0]), prm)
        details = (f"speed limit {math.sqrt(prm.v2_max):.4g} m/s; kinetic energy {ek:.4g} "
                   f"against {supplied:.4g} supplied (work of moving walls "
                   f"{sim.bodies.work_in[0]:.4g}), limit {prm.energy_ratio:g} × supplied + "
                   f"{prm.energy_floor:.3g} (J, J/m in 2D); fastest "
                   + "; ".join(f"id {f.ids[i]} |v| = {speed[i]:.4g} m/s at "
                               f"{np.round(f.pos[i], 4).tolist()} m" for i in idx))
    elif status == STATUS_DENSITY_BAND:
        dev = np.abs(f.rho / prm.rho0 - 1.0)
        idx = _worst(dev)
        details = "; ".join(f"id {f.ids[i]} ρ = {f.rho[i]:.1f} kg/m³ at "
                            f"{np.round(f.pos[i], 4).tolist()} m" for i in idx)
    else:
        a = np.linalg.norm(f.acc, axis=1)
        idx = _worst(np.nan_to_num(a, nan=np.inf))
        details = (f"Δt floor {prm.dt_floor:.3g} s; largest |a| "
                   + ", ".join(f"{a[i]:.3g}" for i in idx) + " m/s²")
    return SimulationDiverged(step=sim.steps, time=sim.t, criterion=STATUS_NAMES[status],
                              particles=[int(f.ids[i]) for i in idx], details=details)


def sample_diagnostics(sim) -> dict[str, float]:
    """Global diagnostics (SI): kinetic energy J (J/m in 2D), total mass kg (kg/m),
    max |v| m/s, min/max density kg/m³, last Δt s, retired spray particles."""
    f = sim.fluid
    v2 = np.einsum("ij,ij->i", f.vel, f.vel)
    # exactly rounded sums: numpy's SIMD reductions depend on the arrays' memory
    # alignment, so they could differ in the last bit between two identical runs
    return {"kinetic_energy": 0.5 * math.fsum(f.mass * v2),
            "total_mass": math.fsum(f.mass),
            "max_speed": float(np.sqrt(v2.max())) if v2.size else 0.0,
            "min_density": float(f.rho.min()), "max_density": float(f.rho.max()),
            "dt": float(sim.dt), "retired": float(np.count_nonzero(f.mass == 0.0))}
