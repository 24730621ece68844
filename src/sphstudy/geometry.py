"""Particle lattices: fluid blocks and wall shells on a cubic lattice of spacing Δx.

Particles sit at cell centres, lo + (k + ½)Δx, so a wall face at coordinate
x_w has its first fluid particle at x_w + Δx/2 and its first wall particle at
x_w − Δx/2 (the arrangement assumed by the Adami et al. 2012 wall boundary).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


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


def refine_cells(points, spacing: float, refine, ratio: int) -> tuple[np.ndarray, np.ndarray]:
    """Split the lattice cells of the particles marked ``refine`` into ``ratio``^dim finer ones.

    points : (n, dim) m cell-centre particles of spacing Δx; refine : (n,) bool; ratio : an
    integer ≥ 2.  Each marked particle's cell [c − Δx/2, c + Δx/2]^dim is filled with the
    cell-centre lattice of spacing Δx/ratio, so the fine particles cover exactly the
    volume of the coarse ones they replace (the mass, the free surface and the walls'
    distance are kept) and meet the coarse lattice at whole cells.  Returns (positions
    (m, dim) m, spacings (m,) m): the unmarked particles first, in their order, then the
    fine ones cell by cell.
    """
    points = np.asarray(points, dtype=float)
    refine = np.asarray(refine, dtype=bool)
    dim = points.shape[1]
    fine = spacing / ratio
    offsets = lattice_block(np.full(dim, -0.5 * spacing), np.full(dim, 0.5 * spacing), fine)
    split = (points[refine][:, None, :] + offsets[None, :, :]).reshape(-1, dim)
    keep = points[~refine]
    out = np.concatenate([keep, split])
    dx = np.concatenate([np.full(keep.shape[0], spacing), np.full(split.shape[0], fine)])
    return out, dx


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


def polygon_area(vertices) -> float:
    """Signed area (m²) of a closed 2D polygon: positive when counter-clockwise."""
    v = np.asarray(vertices, dtype=float)
    x, y = v[:, 0], v[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def polygon_is_simple(vertices) -> bool:
    """Whether a closed 2D polygon's edges meet only at shared end points (no crossings,
    no touching non-adjacent edges, no repeated vertices)."""
    v = np.asarray(vertices, dtype=float)
    n = len(v)
    if n < 3 or np.any(np.linalg.norm(v - np.roll(v, -1, axis=0), axis=1) == 0.0):
        return False
    a, b = v, np.roll(v, -1, axis=0)
    scale = np.ptp(v, axis=0).max()
    for i in range(n):
        for j in range(i + 1, n):
            if j == i + 1 or (i == 0 and j == n - 1):
                continue                              # neighbours share a vertex
            if segment_distance(a[j][None], a[i], b[i])[0] <= 1e-12 * scale or \
               segment_distance(b[j][None], a[i], b[i])[0] <= 1e-12 * scale or \
               _segments_cross(a[i], b[i], a[j], b[j]):
                return False
    return True


def _segments_cross(p1, p2, q1, q2) -> bool:
    def orient(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    d1, d2 = orient(q1, q2, p1), orient(q1, q2, p2)
    d3, d4 = orient(p1, p2, q1), orient(p1, p2, q2)
    return (d1 * d2 < 0.0) and (d3 * d4 < 0.0)


def segment_distance(points, a, b) -> np.ndarray:
    """Distance (m) of each of ``points`` (n, dim) to the segment from ``a`` to ``b``."""
    points = np.asarray(points, dtype=float)
    ab = np.asarray(b, float) - np.asarray(a, float)
    s = np.clip(((points - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(points - (a + s[:, None] * ab), axis=1)


def polygon_distance(points, vertices) -> np.ndarray:
    """Distance (m) of each of ``points`` (n, 2) to the boundary of a closed polygon."""
    v = np.asarray(vertices, dtype=float)
    pts = np.atleast_2d(np.asarray(points, dtype=float))
    a = v
    ab = np.roll(v, -1, axis=0) - v
    inv = 1.0 / np.einsum("ij,ij->i", ab, ab)
    out = np.empty(len(pts))
    chunk = max(1, 2_000_000 // len(v))              # points × edges per block
    for k in range(0, len(pts), chunk):
        p = pts[k:k + chunk, None, :] - a[None]                           # (n, m, 2)
        s = np.clip(np.einsum("nmj,mj->nm", p, ab) * inv, 0.0, 1.0)
        d = p - s[..., None] * ab[None]
        out[k:k + chunk] = np.sqrt(np.einsum("nmj,nmj->nm", d, d).min(axis=1))
    return out


def polygon_contains(points, vertices) -> np.ndarray:
    """Whether each of ``points`` (n, 2) lies inside a closed simple polygon (even–odd rule,
    through :class:`matplotlib.path.Path`)."""
    from matplotlib.path import Path
    return Path(np.asarray(vertices, dtype=float)).contains_points(np.asarray(points, float))


def _valid_runs(a, b, ok, n_fine: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """The stretches of the segment a→b where ``ok`` holds, their ends found by bisection."""
    s = np.linspace(0.0, 1.0, n_fine + 1)
    flags = ok(a + s[:, None] * (b - a))
    runs = []
    k = 0
    while k <= n_fine:
        if not flags[k]:
            k += 1
            continue
        start = k
        while k + 1 <= n_fine and flags[k + 1]:
            k += 1
        ends = []
        for inside, outside in ((start, start - 1), (k, k + 1)):
            if outside < 0 or outside > n_fine:
                ends.append(s[inside])
                continue
            lo, hi = s[inside], s[outside]        # ok at lo, not at hi
            for _ in range(50):
                mid = 0.5 * (lo + hi)
                if ok((a + mid * (b - a))[None])[0]:
                    lo = mid
                else:
                    hi = mid
            ends.append(lo)
        runs.append((a + ends[0] * (b - a), a + ends[1] * (b - a)))
        k += 1
    return runs


def _resample_open(p, q, spacing: float) -> np.ndarray:
    """Points every ≈ ``spacing`` along the segment p→q at (i + ½)/k of it; none when the
    segment is shorter than half a spacing."""
    length = float(np.linalg.norm(q - p))
    k = int(round(length / spacing))
    if k == 0:
        return np.empty((0, 2))
    s = (np.arange(k) + 0.5) / k
    return p + s[:, None] * (q - p)


def polygon_body_layers(vertices, spacing: float, layers: int) -> np.ndarray:
    """Boundary particles of any simple 2D polygon body (convex or not) in surface-parallel
    layers.

    vertices : (m, 2) m, either orientation, in the body frame.  Layer k is the set of
    points at distance d = (k + ½)Δx from the surface inside the body: the part of each
    edge moved inward by d that stays at least d from every other edge (its ends found by
    bisection, so at a convex corner it ends on the miter point), and at a reflex corner the arc of radius d round the vertex
    that joins the two moved edges.  Each piece carries particles every ≈ Δx.  Layers
    stop at ``layers`` or where nothing of the body is d deep.  Where a thin part of the body
    is less than 2d thick (a wedge's chine under a low top), its layer ends where the two
    faces' moved edges meet, so no particle lies closer than its depth to any face.
    """
    from matplotlib.path import Path

    v = np.asarray(vertices, dtype=float)
    if polygon_area(v) < 0.0:
        v = v[::-1]
    n = len(v)
    outline = Path(v)
    pts = []
    for k in range(layers):
        d = (k + 0.5) * spacing
        tol = 1e-9 * spacing

        def ok(p, d=d, tol=tol):
            return (polygon_distance(p, v) >= d - tol) & outline.contains_points(p)

        ring = []
        for i in range(n):
            a, b = v[i], v[(i + 1) % n]
            t = (b - a) / np.linalg.norm(b - a)
            inward = np.array([-t[1], t[0]])
            n_fine = max(int(np.ceil(20.0 * np.linalg.norm(b - a) / spacing)), 2)
            for p, q in _valid_runs(a + d * inward, b + d * inward, ok, n_fine):
                ring.append(_resample_open(p, q, spacing))
            # reflex corner at b: the moved edges leave a gap spanned by an arc round b
            c = v[(i + 2) % n]
            t2 = (c - b) / np.linalg.norm(c - b)
            cross = t[0] * t2[1] - t[1] * t2[0]
            if cross < -1e-12:
                phi0 = np.arctan2(inward[1], inward[0])
                n2 = np.array([-t2[1], t2[0]])
                phi1 = np.arctan2(n2[1], n2[0])
                while phi1 > phi0:
                    phi1 -= 2.0 * np.pi             # reflex: the arc turns clockwise
                m = int(round(d * (phi0 - phi1) / spacing))
                if m > 0:
                    phi = phi0 + (np.arange(m) + 0.5) / m * (phi1 - phi0)
                    arc = b + d * np.column_stack([np.cos(phi), np.sin(phi)])
                    ring.append(arc[ok(arc)])
        ring = [r for r in ring if len(r)]
        if not ring:
            break
        ring = np.vstack(ring)
        # where the body is just 2d thick, the layers of opposite faces coincide: keep one
        # particle of each pair closer than half a spacing
        drop = {j for _, j in cKDTree(ring).query_pairs(0.5 * spacing)}
        pts.append(np.delete(ring, sorted(drop), axis=0))
    if not pts:
        return np.empty((0, 2))
    return np.vstack(pts)


def _trimesh(vertices, faces):
    import trimesh
    return trimesh.Trimesh(vertices=np.asarray(vertices, float), faces=np.asarray(faces, int),
                           process=False)


def mesh_problem(vertices, faces) -> str | None:
    """Why a triangle mesh cannot bound a rigid body, or None if it can.

    It must be closed (every edge shared by exactly two faces, :attr:`trimesh.Trimesh.
    is_watertight`), consistently wound, of positive volume, and free of self-
    intersections: no edge of a face may pierce a face it does not touch (tested with
    trimesh's ray queries along every edge; two crossing triangles always have an edge of
    one through the other, except coplanar overlaps).
    """
    mesh = _trimesh(vertices, faces)
    if len(mesh.faces) < 4:
        return f"has {len(mesh.faces)} faces; a closed surface needs at least 4"
    if not mesh.is_watertight:
        return "is open (some edges do not join exactly two faces)"
    if not mesh.is_winding_consistent:
        return "has inconsistently wound faces"
    edges = mesh.edges_unique
    a, b = mesh.vertices[edges[:, 0]], mesh.vertices[edges[:, 1]]
    length = np.linalg.norm(b - a, axis=1)
    loc, ray, tri = mesh.ray.intersects_location(a, b - a, multiple_hits=True)
    if len(ray):
        along = np.einsum("ij,ij->i", loc - a[ray], (b - a)[ray]) / length[ray]
        faces_of = mesh.faces[tri]
        touches = ((faces_of == edges[ray, 0:1]) | (faces_of == edges[ray, 1:2])).any(axis=1)
        scale = length[ray]
        crossing = ~touches & (along > 1e-9 * scale) & (along < scale * (1.0 - 1e-9))
        if crossing.any():
            return "intersects itself"
    if abs(mesh.volume) <= 0.0:
        return "encloses no volume"
    return None


def mesh_body_particles(vertices, faces, spacing: float, layers: int) -> np.ndarray:
    """Boundary particles of a rigid body bounded by a closed triangle mesh (3D).

    vertices : (m, 3) m, faces : (k, 3) vertex indices, in the body frame.  The body is
    filled by an inside test on the cell-centre lattice of spacing Δx anchored at the mesh's
    lower bounding-box corner (so an axis-aligned face gets its first particles Δx/2
    inside, as walls do): one ray per lattice column along z (trimesh), a point being
    inside where an odd number of surface crossings lie below it.  It is then layered
    inward from the surface: a lattice point is kept while its distance to the nearest
    outside point (scipy's Euclidean distance transform), less the half spacing to the
    surface, is below ``layers`` Δx.
    """
    from scipy.ndimage import distance_transform_edt

    mesh = _trimesh(vertices, faces)
    lo, hi = mesh.bounds
    counts = np.maximum(np.ceil((hi - lo) / spacing - 1e-9).astype(int), 1)
    axes = [lo[d] + (np.arange(counts[d]) + 0.5) * spacing for d in range(3)]
    # rays start below the body, nudged off the lattice so that none runs along an edge
    nudge = spacing * np.array([1.234567e-6, 2.345678e-6])
    gx, gy = np.meshgrid(axes[0], axes[1], indexing="ij")
    origins = np.column_stack([gx.ravel() + nudge[0], gy.ravel() + nudge[1],
                               np.full(gx.size, lo[2] - spacing)])
    direction = np.tile([0.0, 0.0, 1.0], (len(origins), 1))
    loc, ray, _ = mesh.ray.intersects_location(origins, direction, multiple_hits=True)
    inside = np.zeros(counts, dtype=bool)
    z = axes[2]
    crossings = [[] for _ in range(len(origins))]
    for r, zc in zip(ray, loc[:, 2]):
        crossings[r].append(zc)
    for r, zs in enumerate(crossings):
        if not zs:
            continue
        below = np.searchsorted(np.sort(np.array(zs)), z)     # crossings below each point
        inside[r // counts[1], r % counts[1], :] = below % 2 == 1
    padded = np.pad(inside, 1)
    depth = distance_transform_edt(padded)[1:-1, 1:-1, 1:-1]
    keep = inside & (depth - 0.5 < layers)
    idx = np.argwhere(keep)
    return np.column_stack([axes[d][idx[:, d]] for d in range(3)])


def mesh_near(vertices, faces, points, reach: float) -> np.ndarray:
    """Whether each of ``points`` (n, 3) lies inside the closed mesh or closer than ``reach``
    (m) to its surface.

    Inside: the parity of the surface crossings of a ray from the point along +z (nudged
    off the lattice; one ray per point, trimesh).  Near: only points whose nearest vertex of
    the mesh subdivided to edges ≤ ``reach`` lies within 2 ``reach`` can be near the surface
    (the subdivided mesh's vertices are at most ``reach`` from any surface point), so the
    exact closest-point query (trimesh) runs on that band alone.
    """
    import trimesh

    mesh = _trimesh(vertices, faces)
    pts = np.asarray(points, dtype=float)
    out = np.zeros(len(pts), dtype=bool)
    if not len(pts):
        return out
    nudge = reach * np.array([1.234567e-6, 2.345678e-6, 0.0])
    direction = np.tile([0.0, 0.0, 1.0], (len(pts), 1))
    _, ray, _ = mesh.ray.intersects_location(pts + nudge, direction, multiple_hits=True)
    out |= np.bincount(ray, minlength=len(pts)) % 2 == 1
    fine_v, _ = trimesh.remesh.subdivide_to_size(mesh.vertices, mesh.faces, max_edge=reach)
    near_vertex = cKDTree(fine_v).query(pts, distance_upper_bound=2.0 * reach)[0] < np.inf
    band = np.flatnonzero(near_vertex & ~out)
    if band.size:
        _, dist, _ = trimesh.proximity.closest_point(mesh, pts[band])
        out[band] = dist < reach
    return out
