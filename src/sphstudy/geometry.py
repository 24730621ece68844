"""Particle lattices: fluid blocks and wall shells on a cubic lattice of spacing Δx.

Particles sit at cell centres, lo + (k + ½)Δx, so a wall face at coordinate
x_w has its first fluid particle at x_w + Δx/2 and its first wall particle at
x_w − Δx/2 (the arrangement assumed by the Adami et al. 2012 wall boundary).
"""

from __future__ import annotations

import numpy as np


def lattice_count(length, spacing: float) -> np.ndarray:
    """Number of lattice particles along ``length`` (m): round(length / Δx), at least 0."""
    return np.maximum(np.round(np.asarray(length, dtype=float) / spacing).astype(int), 0)


def lattice_block(lo, hi, spacing: float) -> np.ndarray:
    """Cell-centre lattice filling the box [lo, hi] (m); returns (n, dim) positions, m.

    Each axis holds :func:`lattice_count` particles, so the filled box is
    ``lattice_count(hi - lo) · Δx`` long, which differs from hi − lo by up to Δx/2
    where Δx does not divide it."""
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    counts = lattice_count(hi - lo, spacing)
    axes = [lo[d] + (np.arange(counts[d]) + 0.5) * spacing for d in range(lo.size)]
    mesh = np.meshgrid(*axes, indexing="ij")
    return np.stack([m.ravel() for m in mesh], axis=1)


def whole_spacings(lo, hi, spacing: float) -> tuple[np.ndarray, np.ndarray]:
    """The box [lo, hi] (m) resized to a whole number of particle spacings per axis.

    Horizontal axes keep ``lo`` (symmetry planes sit there) and move ``hi``; the last,
    vertical axis keeps ``hi`` (the calm free surface, where a scene's body is placed)
    and moves ``lo`` (the bottom).  A :func:`lattice_block` of the box then fills it
    exactly: its top row lies Δx/2 below ``hi[-1]``, where otherwise the surface would
    sit up to Δx/2 off the level the body expects.
    """
    lo = np.array(lo, dtype=float)
    hi = np.array(hi, dtype=float)
    n = np.maximum(np.round((hi - lo) / spacing), 1.0)
    hi[:-1] = lo[:-1] + n[:-1] * spacing
    lo[-1] = hi[-1] - n[-1] * spacing
    return lo, hi


def wall_shell(lo, hi, spacing: float, layers: int, *, open_top: bool = True) -> np.ndarray:
    """Wall particles in ``layers`` layers around the box [lo, hi] (m).

    The last axis is vertical; with ``open_top`` the shell has no lid.  The
    side walls reach up to hi[-1].
    """
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    pad = layers * spacing
    outer_hi = hi.copy() + pad
    if open_top:
        outer_hi[-1] = hi[-1]
    pts = lattice_block(lo - pad, outer_hi, spacing)
    inside = np.all((pts > lo) & (pts < hi), axis=1)
    return pts[~inside]


def wall_layers(h: float, spacing: float) -> int:
    """Number of wall layers that cover the kernel support 2h, ⌈2h/Δx⌉."""
    return int(np.ceil(2.0 * h / spacing - 1e-9))


def box_particles(size, spacing: float) -> np.ndarray:
    """Lattice filling a box of edge lengths ``size`` (m) centred on the origin (body frame).

    Used for rigid bodies: the outermost particles sit Δx/2 inside the faces,
    as for walls.  The count per axis is rounded, so an edge that is not a
    multiple of Δx gets a slightly different spacing along it.
    """
    size = np.asarray(size, dtype=float)
    counts = np.maximum(np.round(size / spacing).astype(int), 1)
    axes = [(np.arange(c) + 0.5) * (s / c) - s / 2 for c, s in zip(counts, size)]
    mesh = np.meshgrid(*axes, indexing="ij")
    return np.stack([m.ravel() for m in mesh], axis=1)


def _offset_polygon(vertices: np.ndarray, d: float) -> np.ndarray | None:
    """Convex polygon (counter-clockwise) moved inward by ``d`` (m), miter joins.

    Returns None once the offset polygon has collapsed (d beyond the inradius).
    """
    n = len(vertices)
    lines = []
    for i in range(n):
        a, b = vertices[i], vertices[(i + 1) % n]
        t = (b - a) / np.linalg.norm(b - a)
        inward = np.array([-t[1], t[0]])
        lines.append((a + d * inward, t))
    out = []
    for i in range(n):
        (p1, t1), (p2, t2) = lines[i - 1], lines[i]
        m = np.array([t1, -t2]).T
        s = np.linalg.solve(m, p2 - p1)
        out.append(p1 + s[0] * t1)
    out = np.array(out)
    x, y = out[:, 0], out[:, 1]
    area = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    return out if area > 1e-12 * d * d else None


def _resample_closed(vertices: np.ndarray, spacing: float) -> np.ndarray:
    """Points every ≈ ``spacing`` along each edge of a closed polygon (edge starts included)."""
    pts = []
    for i in range(len(vertices)):
        a, b = vertices[i], vertices[(i + 1) % len(vertices)]
        length = np.linalg.norm(b - a)
        k = max(int(round(length / spacing)), 1)
        s = (np.arange(k) + 0.5) / k
        pts.append(a + s[:, None] * (b - a))
    return np.vstack(pts)


def polygon_layers(vertices, spacing: float, layers: int) -> np.ndarray:
    """Boundary particles of a convex 2D polygon body in surface-parallel layers.

    vertices : (m, 2) m, counter-clockwise, in the body frame.  Layer k lies
    (k + ½)Δx inside the surface and carries particles every ≈ Δx along it, so
    inclined faces (a wedge's 10° bottom) are as smooth as axis-aligned walls.
    Layers stop at ``layers`` or where the offset polygon collapses; fill thin
    rectangular plates with :func:`box_particles` instead.
    """
    v = np.asarray(vertices, dtype=float)
    x, y = v[:, 0], v[:, 1]
    if 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) < 0:
        v = v[::-1]
    pts = []
    for k in range(layers):
        ring = _offset_polygon(v, (k + 0.5) * spacing)
        if ring is None:
            break
        pts.append(_resample_closed(ring, spacing))
    return np.vstack(pts)
