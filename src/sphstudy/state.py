"""Particle bundles and constants that enter the numba kernels.

Everything here is a ``NamedTuple`` of numpy arrays or scalars, so that numba
can type it once and cache the compiled kernels on disk.  The Python side
(configs, scene descriptions) uses frozen dataclasses instead.

Axis convention: arrays of positions have shape ``(n, dim)``; in 2D the
columns are ``(x, z)``, in 3D ``(x, y, z)``.  Gravity always acts along the
last column (−z).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

#: run status codes returned by the time loop (0 = running normally)
STATUS_OK = 0
STATUS_NONFINITE = 1
STATUS_DENSITY_BAND = 2
STATUS_DT_COLLAPSE = 3
STATUS_LEFT_DOMAIN = 4
STATUS_PENETRATION = 5
STATUS_SPEED = 6
STATUS_ENERGY = 7

STATUS_NAMES = {
    STATUS_OK: "ok",
    STATUS_NONFINITE: "non-finite position, velocity or density",
    STATUS_DENSITY_BAND: "density outside the allowed band",
    STATUS_DT_COLLAPSE: "time step fell below the floor",
    STATUS_LEFT_DOMAIN: "particle left the computational domain",
    STATUS_PENETRATION: "fluid particle inside a wall or body",
    STATUS_SPEED: "particle speed above the speed limit (a fraction of c0)",
    STATUS_ENERGY: "kinetic-energy blow-up",
}


class Fluid(NamedTuple):
    """Fluid particle arrays (SI units).

    pos, vel : (n, dim) m, m/s — at the force evaluation these hold the
        predicted state.
    rho : (n,) kg/m³;  mass : (n,) kg;  ids : (n,) int64 original index.
    acc : (n, dim) m/s², drho : (n,) kg/m³/s — rates of the last evaluation.
    p : (n,) Pa (relative to p0 when p0 = 0); cs : (n,) local sound speed m/s;
    mu : (n,) max |μ_ij| m/s (time step).
    wall_sum : (n,) Σ_b V_b W_ib over wall/body particles (penetration check):
        0 away from walls, about 0.25 for the first layer at a flat wall, 0.5 on
        the wall surface, → 1 inside the wall.
    support : (n,) Σ_j V_j W_ij over fluid neighbours j (self included) at the last
        evaluation; with wall_sum the particle's kernel support, ≈ 1 when full.  Only
        formed when the free-surface clamp or reset is on (``Params.surface_clamp``,
        ``Params.surface_reset``), else 0.
    wall_power : (n,) W/kg, Σ_b a_ib · v_b: power of the moving walls' and bodies'
        forces on the particle per unit mass (energy check).
    vel_half, rho_half : half-step scratch of the integrator.
    packed : (n, 2 dim + PACK_SCALARS) neighbour rows in cell order (see ``PACK_*``).
    shift_grad : (n, 2 dim + 1 + dim²) particle shifting's sums of the last evaluation
        (∇C 1/m, ∇·r 1, ∇ρ kg/m⁴, ∇v 1/s; ``numerics.shifting.shift_columns``); (0, …)
        when shifting is off.
    shift_time : (1,) s, time since the last particle shift (the Δt of the next one).
    grad_rho : (n, dim) kg/m⁴ renormalised density gradient of the last evaluation, in
        cell order like ``packed`` (``numerics.corrections.density_gradient``); (0, dim)
        unless the correction is ``antuono``.
    active : (n,) int64, 1 where the particle is integrated this step, 0 where it is frozen
        outside the active window (``numerics.window``); all 1 without a window.
    window : (2,) m, the x-range [lo, hi] of the active window this step (±inf without).
    h : (n,) m, the particle's smoothing length (all ``Params.h`` unless ``Params.multi_h``);
    h_rows : (n,) m, the same in cell order like ``packed`` (filled with it).
    """

    pos: np.ndarray
    vel: np.ndarray
    rho: np.ndarray
    mass: np.ndarray
    ids: np.ndarray
    acc: np.ndarray
    drho: np.ndarray
    p: np.ndarray
    cs: np.ndarray
    mu: np.ndarray
    wall_sum: np.ndarray
    support: np.ndarray
    wall_power: np.ndarray
    vel_half: np.ndarray
    rho_half: np.ndarray
    packed: np.ndarray
    shift_grad: np.ndarray
    shift_time: np.ndarray
    grad_rho: np.ndarray
    active: np.ndarray
    window: np.ndarray
    h: np.ndarray
    h_rows: np.ndarray


class Boundary(NamedTuple):
    """Boundary (wall) particle arrays, generalised wall BC of Adami et al. 2012.

    pos, vel, acc : (nb, dim) m, m/s, m/s² of the wall material point.
    vol : (nb,) m³ (m² in 2D) particle volume; p, rho : the extrapolated wall
    state filled every evaluation (Pa, kg/m³); packed : (nb, 3 dim + 4) rows
    in cell order (``PACK_*``, the normal at ``PACK_NORMAL``).  body : (nb,) index of the rigid body a particle belongs to
    (−1: fixed wall); local : (nb, dim) m its body-frame position; force :
    (nb, dim) N (N/m in 2D) hydrodynamic force on it from the last evaluation;
    wet : (nb,) 1.0 where fluid lies within its support at the last evaluation.
    h : (nb,) m, the particle's smoothing length (h_factor × its spacing); h_rows : (nb,)
    m, the same in cell order like ``packed``.
    """

    pos: np.ndarray
    vel: np.ndarray
    acc: np.ndarray
    vol: np.ndarray
    p: np.ndarray
    rho: np.ndarray
    packed: np.ndarray
    body: np.ndarray
    local: np.ndarray
    force: np.ndarray
    wet: np.ndarray
    h: np.ndarray
    h_rows: np.ndarray


#: Columns of a packed neighbour row (one row per particle, in cell order): positions in
#: [0, dim), velocities in [dim, 2 dim), then the scalars at 2 dim + PACK_*.
PACK_RHO = 0        # density ρ, kg/m³
PACK_PR = 1         # p/ρ², Pa·m⁶/kg² (the momentum equation's pressure term)
PACK_C = 2          # sound speed c, m/s
PACK_M = 3          # mass m, kg (kg/m in 2D); a wall particle's ρ_w V_w
PACK_SCALARS = 4
#: a wall row carries dim more columns after its scalars, [2 dim + PACK_NORMAL, 3 dim +
#: PACK_NORMAL): the unit normal towards the fluid in its support (numerics/walls.py)
PACK_NORMAL = PACK_SCALARS

#: Pressure corrections, the one table: name → (integer code, what it does).  Every other
#: list of corrections (config choices, workflow schema, evidence grids, tests) derives
#: from it; the numerics branch on the code (``numerics/corrections.py``).
CORRECTION_NONE = 0
CORRECTION_SHEPARD = 1
CORRECTION_RUSANOV = 2
CORRECTION_DELTA = 3
CORRECTION_RIEMANN = 4
CORRECTION_ANTUONO = 5
CORRECTIONS = {
    "none": (CORRECTION_NONE, "no correction"),
    "shepard": (CORRECTION_SHEPARD, "density re-initialisation every shepard_every steps "
                "(paper eq. 3)"),
    "rusanov": (CORRECTION_RUSANOV, "acoustic Riemann (Rusanov/GPH) flux in the continuity "
                "equation, strength rusanov_eps (paper eqs. 4-6)"),
    "delta": (CORRECTION_DELTA, "δ-SPH density diffusion, strength delta, hydrostatic part "
              "removed"),
    "riemann": (CORRECTION_RIEMANN, "acoustic Riemann solver: the rusanov flux (u*, "
                "strength rusanov_eps) in the continuity equation and, between fluid "
                "particles, the Riemann pressure p* with the low-dissipation limiter of "
                "Zhang, Hu & Adams 2017 added to the artificial viscosity"),
    "antuono": (CORRECTION_ANTUONO, "δ-SPH density diffusion of Antuono et al. 2010, "
                "strength delta: the renormalised density gradient removes every linear "
                "density field from it (the hydrostatic one included), also where the "
                "kernel is cut by the free surface or a wall"),
}
CORRECTION_NAMES = tuple(CORRECTIONS)


#: body motion modes
BODY_FIXED = 0
BODY_PRESCRIBED = 1
BODY_DYNAMIC = 2


class Bodies(NamedTuple):
    """Rigid bodies (SI units; per unit depth in 2D).

    The pose is the reference point ``pos`` (nbody, dim) m and the pitch
    ``angle`` (nbody,) rad, counter-clockwise in the x–z plane (from +x toward
    +z); body-frame vectors l map to world as pos + R(angle) l.
    mode : (nbody,) BODY_* code.  mass kg, inertia kg·m² about the reference
    point.  free : (nbody, dim + 1) 1.0 where a translation (x, [y,] z) or the
    pitch is free (dynamic bodies).  gravity : (nbody,) 1.0 where gravity acts.
    vel, acc (nbody, dim); omega rad/s, alpha rad/s²; vel_half, omega_half :
    integrator scratch.  force (nbody, dim) N and moment (nbody,) N·m: the
    hydrodynamic load of the last evaluation.  work_in : (1,) J (J/m in 2D), the work
    done on the fluid by all moving walls and bodies since t = 0 (energy check).  Prescribed motion tables:
    rows tab_start[b]:tab_start[b+1] of tab_t (s), tab_x (m), tab_v (m/s),
    tab_angle (rad), tab_omega (rad/s), linearly interpolated.
    """

    mode: np.ndarray
    mass: np.ndarray
    inertia: np.ndarray
    free: np.ndarray
    gravity: np.ndarray
    pos: np.ndarray
    vel: np.ndarray
    acc: np.ndarray
    angle: np.ndarray
    omega: np.ndarray
    alpha: np.ndarray
    vel_half: np.ndarray
    omega_half: np.ndarray
    force: np.ndarray
    moment: np.ndarray
    work_in: np.ndarray
    tab_start: np.ndarray
    tab_t: np.ndarray
    tab_x: np.ndarray
    tab_v: np.ndarray
    tab_angle: np.ndarray
    tab_omega: np.ndarray


class Grid(NamedTuple):
    """Uniform cell grid over the fixed domain box, cell size 2h / reach.

    lo : (dim,) m lower corner; inv_cell : 1/cell size 1/m; dims : (dim,) cells
    per axis; reach : cells spanned by the kernel support 2h; sort_blocks : cell
    blocks of the parallel counting sort (the thread count).  Fluid and boundary particles have their own cell lists on the
    same grid: ``*_start`` (ncells + 1) offsets into ``*_order`` (particle
    indices sorted by cell); ``*_cell`` and ``*_fill`` are scratch.
    """

    lo: np.ndarray
    inv_cell: float
    dims: np.ndarray
    reach: int
    sort_blocks: int
    f_start: np.ndarray
    f_order: np.ndarray
    f_cell: np.ndarray
    f_fill: np.ndarray
    b_start: np.ndarray
    b_order: np.ndarray
    b_cell: np.ndarray
    b_fill: np.ndarray


class Scratch(NamedTuple):
    """Buffers for reordering the fluid arrays by cell (memory locality)."""

    vec: np.ndarray
    sca: np.ndarray
    idx: np.ndarray


class Params(NamedTuple):
    """Scalars of the physical model and the time integrator (SI units)."""

    h: float            # smoothing length, m
    alpha_d: float      # Wendland C2 normalisation, 7/(4πh²) or 21/(16πh³)
    rho0: float         # reference density, kg/m³
    c0: float           # reference sound speed, m/s
    gamma: float        # Tait exponent
    B: float            # Tait stiffness c0²ρ0/γ, Pa
    p0: float           # reference (background) pressure, Pa
    alpha: float        # Monaghan viscosity α between fluid particles
    alpha_wall: float   # Monaghan viscosity α between fluid and wall/body particles
    beta: float         # Monaghan viscosity β
    eta2: float         # 0.01 h², m²
    g: float            # gravity magnitude along −z, m/s²
    cfl: float          # Courant number
    dt_max: float       # upper bound of the time step, s
    dt_floor: float     # a step below this is a collapse, s
    rho_lo: float       # density band, kg/m³
    rho_hi: float
    wall_sum_max: float  # a fluid particle with Σ_b V_b W_ib above this is inside a wall
    v2_max: float       # (speed limit)², m²/s²; a faster particle stops the run
    energy_ratio: float  # E_k may not exceed this × the energy supplied (+ energy_floor)
    energy_floor: float  # J (J/m in 2D), absolute slack of the energy check
    ek0: float          # initial kinetic energy of the fluid, J (J/m in 2D)
    ep0: float          # initial potential energy Σ m g z, J
    ee0: float          # initial elastic energy Σ m e(ρ), J
    p_min: float        # cavitation floor of the fluid pressure relative to p0, Pa
    rho_cav: float      # density at that floor (ρ is clipped there), kg/m³
    p_wall_min: float   # floor of pressures acting across a wall, Pa
    moving: int         # 1 if any body moves (boundary cell list rebuilt each step)
    dynamic: int        # 1 if any body is dynamic (body loads needed every step)
    loads: int          # 1 if boundary forces are needed at all (bodies or segments)
    spray_z: float      # particles leaving the domain above this height are retired, m
    dom_lo: np.ndarray  # (dim,) domain box, m; leaving it stops the run
    dom_hi: np.ndarray
    reorder_every: int  # steps between reorderings of the fluid arrays
    # the active pressure correction (one block; numba's parallel kernels take no nested
    # bundles): its CORRECTION_* code, the steps between periodic re-initialisations
    # (shepard, else 0), its strength (ε of the Rusanov flux, also for riemann, or δ h c0
    # of δ-SPH in m²/s; else 0) and ρ0 g / c0² (kg/m⁴), the hydrostatic density gradient diffusion removes
    correction: int
    correction_every: int
    correction_strength: float
    correction_hydro: float
    # particle shifting (numerics/shifting.py): coefficient A of D = A h |v| Δt (0: off),
    # the position divergence below which a particle is in the free-surface region, the
    # inverse kernel value 1/W(Δx) of the anti-clumping term (m^dim), the cap on |δr| (m)
    # and the steps between shifts
    shift_a: float
    shift_surface: float
    shift_inv_wdx: float
    shift_max: float
    shift_every: int
    # the free-surface clamp (numerics/surface.py): the kernel support Σ V W below which
    # walls and bodies do not compress a fluid particle (0: off)
    surface_clamp: float
    # the free-surface reset (numerics/surface.py): the kernel support Σ V W below which a
    # fluid particle is on the free surface and its pressure is kept in [0, ρ0 g 2h] (0: off)
    surface_reset: float
    # riemann: 1 if wall pairs pass through the limited Riemann interface too, posed along
    # the wall's normal (numerics/corrections.py, pair_dissipation), else 0
    riemann_walls: int
    # the active window (numerics/window.py): fluid whose x lies outside [X_k + behind,
    # X_k + ahead + speed t] about the reference point X_k of body ``window_body`` is frozen
    # for the step (−1: no window, every particle is integrated); offsets in m, speed m/s
    window_body: int
    window_behind: float
    window_ahead: float
    window_speed: float
    # symmetry planes of a half (or quarter) model: sym_on[d] = 1 where the plane
    # x_d = sym_at[d] (m) bounds the fluid, which lies on its x_d > sym_at[d] side (a
    # horizontal axis only); boundary particles within 2h before it also carry the load of
    # the mirrored fluid (numerics/walls.py, boundary_forces)
    sym_on: np.ndarray
    sym_at: np.ndarray
    # a smoothing length per particle (Fluid.h, Boundary.h): 1 when the scene's particles
    # have more than one spacing; pairs then use h_ij = (h_i + h_j)/2 (numerics/smoothing.py,
    # pair_smoothing) and h, alpha_d, eta2 above are those of the largest h (cell size,
    # margins); 0: every particle has h
    multi_h: int


def empty_fluid(n: int, dim: int, *, shifting: bool = False,
                density_gradient: bool = False) -> Fluid:
    """Allocate a zero-filled :class:`Fluid` bundle for ``n`` particles (with room for the
    shifting sums if ``shifting``, for the renormalised density gradient if
    ``density_gradient``)."""
    vec = lambda: np.zeros((n, dim))  # noqa: E731
    sca = lambda: np.zeros(n)  # noqa: E731
    return Fluid(pos=vec(), vel=vec(), rho=sca(), mass=sca(),
                 ids=np.arange(n, dtype=np.int64), acc=vec(), drho=sca(),
                 p=sca(), cs=sca(), mu=sca(), wall_sum=sca(), support=sca(), wall_power=sca(),
                 vel_half=vec(), rho_half=sca(),
                 packed=np.zeros((n, 2 * dim + PACK_SCALARS)),
                 shift_grad=np.zeros((n if shifting else 0, 2 * dim + 1 + dim * dim)),
                 shift_time=np.zeros(1),
                 grad_rho=np.zeros((n if density_gradient else 0, dim)),
                 active=np.ones(n, np.int64), window=np.array([-np.inf, np.inf]),
                 h=sca(), h_rows=sca())


def empty_boundary(nb: int, dim: int) -> Boundary:
    """Allocate a zero-filled :class:`Boundary` bundle for ``nb`` particles."""
    vec = lambda: np.zeros((nb, dim))  # noqa: E731
    sca = lambda: np.zeros(nb)  # noqa: E731
    return Boundary(pos=vec(), vel=vec(), acc=vec(), vol=sca(), p=sca(),
                    rho=sca(), packed=np.zeros((nb, 3 * dim + PACK_SCALARS)),
                    body=np.full(nb, -1, np.int64), local=vec(), force=vec(), wet=sca(),
                    h=sca(), h_rows=sca())


def make_grid(lo: np.ndarray, hi: np.ndarray, support: float, reach: int, n: int, nb: int,
              sort_blocks: int = 1) -> Grid:
    """Grid covering ``[lo, hi]`` with cubic cells of edge ``support / reach`` (m)."""
    cell = support / reach
    lo = np.asarray(lo, dtype=np.float64)
    dims = np.maximum(np.ceil((np.asarray(hi) - lo) / cell).astype(np.int64), 1)
    ncells = int(np.prod(dims))
    return Grid(lo=lo, inv_cell=1.0 / cell, dims=dims, reach=int(reach),
                sort_blocks=int(sort_blocks),
                f_start=np.zeros(ncells + 1, np.int64), f_order=np.arange(n, dtype=np.int64),
                f_cell=np.zeros(n, np.int64), f_fill=np.zeros(ncells, np.int64),
                b_start=np.zeros(ncells + 1, np.int64), b_order=np.arange(nb, dtype=np.int64),
                b_cell=np.zeros(nb, np.int64), b_fill=np.zeros(ncells, np.int64))


def make_scratch(n: int, dim: int) -> Scratch:
    """Reordering buffers for ``n`` fluid particles."""
    return Scratch(vec=np.zeros((n, dim)), sca=np.zeros(n), idx=np.zeros(n, np.int64))
