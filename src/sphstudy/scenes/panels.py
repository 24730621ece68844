"""Contact panels: which boundary particles lie under a panel on a body's face, and with
what share of their tile of the face (so that a panel keeps its own size at any spacing).

Used by the scene builders (:mod:`.wedge`, :mod:`.from_file`); pure numpy.
"""

from __future__ import annotations

import numpy as np


def face_panel(local, foot, tangent, inward, length: float, spacing: float, layers: int,
               eligible=None) -> tuple[np.ndarray, np.ndarray, float]:
    """The boundary particles under a straight 2D contact panel, each with the share of its
    tile of the face that the panel covers.

    The panel is [−length/2, length/2] (m) along ``tangent`` about ``foot``, a point of the
    face (body frame); ``inward`` is the face's unit normal into the body.  Candidates are
    the particles less than ``layers`` Δx deep (and ``eligible``, a boolean mask, where
    given), grouped into their layers (depth in [kΔx, (k+1)Δx)).  Within a layer each
    particle's tile is the stretch of the face nearer to it than to its neighbours along
    the face (half a gap each way, at most Δx), so the tiles cover the face without gaps
    or overlaps, and its weight is the covered fraction of its tile.  A pressure p that
    loads each particle in proportion to its tile then puts p × length on the members'
    weighted sum, whatever the lattice's phase under the panel; counting whole members
    instead reads up to a spacing's worth of length too much or too little (at Δx = 8 mm a
    20 mm panel held 2 or 3 columns: 0.8 or 1.2 of its length).

    Returns the member indices, their weights in (0, 1] and the panel's area (m per unit
    depth): its length covered by the first layer's tiles, ``length`` wherever it lies
    on the face.
    """
    local = np.asarray(local, dtype=float)
    rel = local - np.asarray(foot, dtype=float)
    u = rel @ np.asarray(tangent, dtype=float)
    depth = rel @ np.asarray(inward, dtype=float)
    cand = (depth >= 0.0) & (depth < layers * spacing)
    if eligible is not None:
        cand &= np.asarray(eligible, dtype=bool)
    lo_p, hi_p = -0.5 * length, 0.5 * length
    weight = np.zeros(len(local))
    area = 0.0
    layer = np.floor(depth / spacing).astype(int)
    for k in np.unique(layer[cand]):
        idx = np.flatnonzero(cand & (layer == k))
        idx = idx[np.argsort(u[idx], kind="stable")]
        uk = u[idx]
        gaps = np.diff(uk)
        half = np.minimum(0.5 * gaps, spacing)
        left = uk - np.concatenate([[half[0] if half.size else 0.5 * spacing], half])
        right = uk + np.concatenate([half, [half[-1] if half.size else 0.5 * spacing]])
        cover = np.clip(np.minimum(right, hi_p) - np.maximum(left, lo_p), 0.0, None)
        weight[idx] = cover / (right - left)
        if k == 0:
            area = float(np.sum(cover))
    members = np.flatnonzero(weight > 1e-9)
    return members, weight[members], area


def lattice_panel(local, foot, normal, inside, extent: float, spacing: float, layers: int,
                  samples: int = 48) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The lattice particles under a 3D contact panel, each with the share of its column's
    tile of the face that the panel's footprint covers.

    ``local`` is a body's cubic lattice of spacing Δx (:func:`~sphstudy.geometry.mesh_body_particles`),
    ``foot`` a point of the face and ``normal`` its outward unit normal (body frame);
    ``inside(q)`` says which points q of the tangent plane, given relative to ``foot`` as
    (n, 3) arrays, lie in the panel's footprint, and ``extent`` (m) bounds its distance
    from ``foot``.  The face is cut into the lattice's columns along the axis a nearest
    the normal: each column's Δx × Δx cross-section, projected along a onto the tangent
    plane, is its tile of the face (area Δx²/|n_a|), and these tiles cover the face
    without gaps or overlaps.  The water presses each column's particles (those less
    than ``layers`` Δx deep, which hold every particle within a kernel support of the
    face) with the pressure over its tile, so a particle's weight is the share of its
    column's tile inside the footprint, found on a ``samples``² grid of the
    cross-section.  Counting the particles whose centres lie under the footprint, as
    before, read 0.93–1.26 of such a uniform pressure on the V-hull example's 30 mm
    panel, depending on the spacing (10 to 4 mm): on a sloping face a column's particles
    fall partly inside, partly outside.  Returns the members, their weights in (0, 1], and the
    covered area Σ (weight × tile) over the columns, m².
    """
    local = np.asarray(local, dtype=float)
    normal = np.asarray(normal, dtype=float)
    a = int(np.argmax(np.abs(normal)))
    others = [d for d in range(3) if d != a]
    rel = local - np.asarray(foot, dtype=float)
    depth = -(rel @ normal)
    cand = (depth >= 0.0) & (depth < layers * spacing)
    # a column's index: its lattice position across a
    key = np.round(local[:, others] / spacing, 6)
    cols, inverse = np.unique(key[cand], axis=0, return_inverse=True)
    inverse = inverse.ravel()
    centre = np.zeros((len(cols), 3))
    centre[:, others] = cols * spacing
    # where each column's axis meets the tangent plane (relative to the foot)
    c_rel = centre - foot
    c_rel[:, a] = 0.0
    t = -(c_rel @ normal) / normal[a]
    hit = c_rel.copy()
    hit[:, a] = t
    near = np.linalg.norm(hit, axis=1) <= extent + spacing / abs(normal[a])
    g = ((np.arange(samples) + 0.5) / samples - 0.5) * spacing
    sub = np.zeros((samples * samples, 3))
    sub[:, others[0]] = np.repeat(g, samples)
    sub[:, others[1]] = np.tile(g, samples)
    # a sample of the cross-section, moved along a onto the tangent plane
    sub[:, a] = -(sub @ normal) / normal[a]
    share = np.zeros(len(cols))
    idx = np.flatnonzero(near)
    if idx.size:
        q = (hit[idx][:, None, :] + sub[None, :, :]).reshape(-1, 3)
        share[idx] = inside(q).reshape(idx.size, -1).mean(axis=1)
    tile = spacing ** 2 / abs(normal[a])
    weight = np.zeros(len(local))
    where = np.flatnonzero(cand)
    weight[where] = share[inverse]
    members = np.flatnonzero(weight > 0.0)
    return members, weight[members], float(np.sum(share) * tile)
