"""Analytical and experimental references (SI units), each with its source."""

from __future__ import annotations

import numpy as np

#: Martin & Moyce (1952), n² = 2 column (height 2a): surge front Z = x/a against
#: T = t √(2g/a), digitised (shared/reference/README.md §4).
MARTIN_MOYCE_FRONT = np.array([
    (0.832, 1.217), (1.219, 1.474), (1.997, 2.292), (2.547, 2.995), (3.345, 4.134),
    (4.034, 4.944), (4.418, 5.881), (5.091, 6.980), (5.685, 7.945), (6.306, 8.966),
    (6.822, 9.986), (7.439, 10.963)])


def hydrostatic_pressure(depth, *, rho0: float = 1000.0, g: float = 9.81):
    """Hydrostatic pressure p = ρ0 g depth (Pa) at ``depth`` (m) below the free surface."""
    return rho0 * g * np.asarray(depth, dtype=float)


def dam_break_time(T, *, a: float, g: float = 9.81):
    """Dimensional time t = T / √(2g/a) (s) of the Martin & Moyce time T."""
    return np.asarray(T) / np.sqrt(2.0 * g / a)


#: Smiley (1951) run 4: measured maxima along the centre line, Pa (one smaller gauge: 427 kPa).
SMILEY_RUN4_PEAK_BAND = (3.0e5, 4.0e5)


def wagner_peak_pressure(deadrise_deg: float, velocity: float, *, rho0: float = 1000.0) -> float:
    """Wagner jet-root pressure ½ ρ ċ², ċ = π V / (2 tan β), Pa (357.1 kPa at 10°, 3 m/s)."""
    c_dot = np.pi * velocity / (2.0 * np.tan(np.radians(deadrise_deg)))
    return 0.5 * rho0 * c_dot ** 2


def wagner_contact_time(x, deadrise_deg: float, velocity: float):
    """Time (s) at which Wagner's wetted half-width c = πVt/(2 tan β) reaches horizontal ``x`` (m)."""
    return 2.0 * np.asarray(x, float) * np.tan(np.radians(deadrise_deg)) / (np.pi * velocity)


def wagner_force(t, deadrise_deg: float, velocity: float, *, rho0: float = 1000.0):
    """Wagner vertical force per unit length on the whole wedge, ρ π³ V³ t / (4 tan² β), N/m."""
    tb = np.tan(np.radians(deadrise_deg))
    return rho0 * np.pi ** 3 * velocity ** 3 * np.asarray(t, float) / (4.0 * tb * tb)
