"""The free-surface clamp: a wall or body compresses a fluid particle only once the two
are in contact, i.e. once the particle's kernel support is full.

  σ_i = Σ_j V_j W_ij (fluid, self included) + Σ_b V_b W_ib (walls and bodies),
  dρ_i/dt|walls ← min(dρ_i/dt|walls, 0)  where σ_i < σ_s  (``prm.surface_clamp``),

dρ_i/dt|walls being the wall and body neighbours' share of the continuity equation
(their velocity and, for the Riemann-type corrections, their density flux).

Why: the continuity equation counts every neighbour within 2h, also one across air.  A
body approaching the water at a small angle (the wedge's face ahead of the jet root)
then compresses the surface particles before it touches them: the air gap inside the
kernel acts as a cushion, the water is pushed off ahead of the contact, and the
pressure peak runs ahead of the real one.  A particle in contact has a full support
(water on one side, the wall's layers on the other: σ ≈ 1) and is not affected; a
particle whose support the air cuts has σ ≈ 0.75 (the first row below a flat surface at
h = 1.5 Δx).  Only the walls' share is limited: the fluid's own compression, and so the
still water's hydrostatic state, are untouched, and a wall never adds expansion.  σ is
formed in the rates' pair loop (:mod:`.rates`, ``Fluid.support``); measured on the 10°
wedge in docs/accuracy.md, "The ringing".
"""

from numba import njit


@njit(cache=True, inline="always")
def wall_compression(rate, support, prm):
    """The walls' share of dρ_i/dt (kg/m³/s) under the clamp: ``rate`` unless the kernel
    support ``support`` = σ_i (1) is below prm.surface_clamp and ``rate`` compresses,
    then 0.  With prm.surface_clamp = 0 (off) always ``rate``."""
    if rate > 0.0 and support < prm.surface_clamp:
        return 0.0
    return rate
