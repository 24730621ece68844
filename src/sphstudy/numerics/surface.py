"""The free surface seen through the kernel support of a fluid particle,

  σ_i = Σ_j V_j W_ij (fluid, self included) + Σ_b V_b W_ib (walls and bodies),

≈ 1 where the support is full (water all round, or water on one side and the wall's layers
on the other) and ≈ 0.75 in the first row below a flat surface at h = 1.5 Δx (the second
row 0.99).  σ is formed in the rates' pair loop (:mod:`.rates`, ``Fluid.support``).  Two
uses, each off by default:

The clamp (``prm.surface_clamp`` = σ_s): a wall or body compresses a fluid particle only
once the two are in contact, i.e. once the particle's kernel support is full,

  dρ_i/dt|walls ← min(dρ_i/dt|walls, 0)  where σ_i < σ_s,

dρ_i/dt|walls being the wall and body neighbours' share of the continuity equation
(their velocity and, for the Riemann-type corrections, their density flux).  Why: the
continuity equation counts every neighbour within 2h, also one across air.  A body
approaching the water at a small angle (the wedge's face ahead of the jet root) then
compresses the surface particles before it touches them.  Only the walls' share is
limited: the fluid's own compression, and so the still water's hydrostatic state, are
untouched, and a wall never adds expansion.

The reset (``prm.surface_reset`` = σ_fs): the dynamic free-surface condition on the particles
whose support the surface cuts.  Such a particle lies within 2h of the surface, which holds
no tension and, at rest, at most the hydrostatic pressure of that depth:

  ρ_i ← min(max(ρ_i, ρ0), ρ(p0 + ρ0 g 2h))  where σ_i < σ_fs, after every step,

so 0 ≤ p_i − p0 ≤ ρ0 g 2h there (p_i = p0 without gravity).  A still surface row
(p = ρ0 g Δx/2) is untouched; a compressed one is brought back to the pressure the
surface can hold, and a stretched one keeps no memory of its expansion.  It is
the free-surface particles' p = 0 of MPS (particle number density below β n0, β = 0.97;
Koshizuka & Oka 1996, Nucl. Sci. Eng. 123) and of incompressible SPH (ρ* < 0.99 ρ0; Shao &
Lo 2003, Adv. Water Resour. 26), as a bound on the weakly compressible density rather than
a value, so that the hydrostatic state near the surface is kept (p = 0 at a particle Δx/2
below the surface is an error of ρ0 g Δx/2).  Why: the continuity equation lets the
water's own convergence compress a surface row, and nothing relieves it: the row's missing
neighbours (air) exert no pressure on it, so a surface row driven into slower water ahead
(the wedge's jet root, before the face meets it) carries several hundred kPa that a real
free surface cannot hold.  σ_fs = 0.95 lies between the first row (0.75, in a corner
0.82) and the second (0.99).  What it does to the wedges' peaks, and why it is not a
default: docs/accuracy.md, "The free-surface reset".
"""

from numba import njit, prange

from .eos import tait_density


@njit(cache=True, inline="always")
def wall_compression(rate, support, prm):
    """The walls' share of dρ_i/dt (kg/m³/s) under the clamp: ``rate`` unless the kernel
    support ``support`` = σ_i (1) is below prm.surface_clamp and ``rate`` compresses,
    then 0.  With prm.surface_clamp = 0 (off) always ``rate``."""
    if rate > 0.0 and support < prm.surface_clamp:
        return 0.0
    return rate


@njit(cache=True, parallel=True, error_model="numpy")
def free_surface_reset(rho, support, wall_sum, mass, h, active, prm):
    """Clip ρ_i (kg/m³) to [ρ0, ρ(p0 + ρ0 g 2h_i)], so 0 ≤ p_i − p0 ≤ ρ0 g 2h_i (Pa), on
    every fluid particle whose kernel support σ_i = ``support`` + ``wall_sum`` (1, of the
    step's evaluation) is below prm.surface_reset; h_i (m) is the particle's smoothing
    length (``h``, read with ``prm.multi_h``); frozen (``active`` 0) and retired (``mass``
    0) particles are left as they are.  Returns the number of particles whose density it
    changed."""
    rho_cap = tait_density(prm.p0 + prm.rho0 * prm.g * 2.0 * prm.h, prm)
    n = 0
    for i in prange(rho.shape[0]):
        if prm.multi_h:
            rho_cap = tait_density(prm.p0 + prm.rho0 * prm.g * 2.0 * h[i], prm)
        if (active[i] != 0 and mass[i] > 0.0 and (rho[i] > rho_cap or rho[i] < prm.rho0)
                and support[i] + wall_sum[i] < prm.surface_reset):
            rho[i] = min(max(rho[i], prm.rho0), rho_cap)
            n += 1
    return n
