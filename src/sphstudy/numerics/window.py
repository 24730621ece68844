"""The active window: fluid far from a moving body is frozen, not integrated.

A body that travels far through still water (the ditching plate advancing at U)
disturbs only the water near it; the water it has not reached yet is at rest in
its hydrostatic state, and the water it has left far behind no longer acts on the
loads it carries.  The window is the x-range [X_k + behind, X_k + ahead + s t]
about the reference point X_k of one body (``prm.window_body``), moving with it;
its front may run ahead of the body at s = ``prm.window_speed`` (m/s), e.g. with a
spray root that moves along a sinking plate.  At the
start of each step every fluid particle is marked active (inside) or frozen
(outside) from its position and the body's pose at tⁿ; the mark holds for the
whole step.  A frozen particle keeps its position, velocity and density: it is
not kicked, drifted, shifted or re-initialised and its rates are not formed (acc
= 0, Dρ/Dt = 0), but it stays a neighbour, so the active water next to it sees
still water (ahead) or the wake as it was when the window left it (behind) instead
of a cut support.  Walls are updated only within one support 2h of the window
(:func:`~.walls.wall_state`); the others keep their last state, which only frozen
fluid sees.

The window is a domain truncation like a finite tank: the scene that uses one
must show that the loads it records do not depend on it (the ditching scene's
tests compare with the whole tank).
"""

import math

from numba import njit, prange


@njit(cache=True)
def window_bounds(bd, prm, t, out):
    """Fill out[0], out[1] (m) with the window's x-range at time t (s) about body
    ``prm.window_body``'s reference point at its current pose; (−inf, inf) when there is
    no window."""
    if prm.window_body < 0:
        out[0] = -math.inf
        out[1] = math.inf
        return
    x = bd.pos[prm.window_body, 0]
    out[0] = x + prm.window_behind
    out[1] = x + prm.window_ahead + prm.window_speed * t


@njit(cache=True, parallel=True)
def mark_active(pos, bounds, active):
    """active[i] = 1 if bounds[0] ≤ x_i ≤ bounds[1] (m), else 0 (frozen for this step)."""
    lo = bounds[0]
    hi = bounds[1]
    for i in prange(pos.shape[0]):
        x = pos[i, 0]
        active[i] = 1 if x >= lo and x <= hi else 0


@njit(cache=True)
def update_window(f, bd, prm, t):
    """Window bounds (``f.window``) and marks (``f.active``) for the step starting at t
    (s); nothing without a window (every particle stays active)."""
    if prm.window_body < 0:
        return
    window_bounds(bd, prm, t, f.window)
    mark_active(f.pos, f.window, f.active)
