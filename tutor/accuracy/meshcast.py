"""Rays against a big triangle mesh, vectorized: every hit of every ray, nearest first.

The ray-cast ground truth (:mod:`tutor.accuracy.groundtruth`) tests small
triangle lists one triangle at a time against all rays; a teapot's fine
tessellation (:mod:`tutor.accuracy.teapot_truth`) or an OBJ model has tens of
thousands to hundreds of thousands of triangles, so here each triangle is
tested only against the rays that can meet it.

The rays of one band are pixel rays of one camera: in eye space a
perspective camera's rays all pass through the eye (the origin), an
orthographic camera's are parallel to z.  So each ray is one point of a
plane -- ``(x / -z, y / -z)`` of any of its points (perspective) or its
``(x, y)`` (orthographic) -- and a triangle in front of the eye is the
triangle of its vertices' points there (a projective map keeps a
triangle in front of the eye a triangle).  The rays are sorted into a grid
of cells over that plane, each triangle is paired with the rays of the
cells its bounding box touches (a triangle reaching behind the eye: with
every ray), and each pair gets the exact Moller-Trumbore test in float64, in
object space.  The binning only chooses which pairs are tested; it changes
no result.

Work is bounded: the pairs are tested in chunks of at most
:data:`CHUNK_PAIRS`, and one band's pairs are at most :data:`MAX_BAND_PAIRS`
(:class:`MeshCastError` names the limit otherwise).  Every number comes from
elementwise float64 operations (no BLAS, no reduction whose order depends on
the CPU).  Nothing here needs GL.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

CHUNK_PAIRS = 1 << 18  # ray-triangle tests per vectorized step (about 60 MB of temporaries at most)
MAX_BAND_PAIRS = 2 << 20  # tests of one band of rays (a 749,088-triangle sphere filling 250x250 needs 315,392 at most)
RAYS_PER_CELL = 2
SEAM = 1e-9  # triangles are widened by this share of their size in the hit test: no crack between neighbours
BLOCK = 256  # consecutive triangles whose boxes are joined, to pass over a band's far triangles quickly


from .groundtruth import GroundTruthError as MeshCastError  # noqa: E402  (a mesh too deep for one band's budget)


def cross3(a, b):
    """Row-wise cross product of (..., 3) arrays, elementwise."""
    out = np.empty(np.broadcast(a, b).shape)
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def dot3(a, b):
    """Row-wise dot product of (..., 3) arrays, summed x + y + z in that order (the same on every CPU)."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def apply(m: np.ndarray, p: np.ndarray) -> np.ndarray:
    """The 4x4 affine ``m`` applied to (N, 3) points, elementwise (no BLAS)."""
    out = np.empty_like(p, dtype=np.float64)
    for r in range(3):
        out[:, r] = m[r, 0] * p[:, 0] + m[r, 1] * p[:, 1] + m[r, 2] * p[:, 2] + m[r, 3]
    return out


def plane_points(p_eye: np.ndarray, perspective: bool) -> tuple[np.ndarray, np.ndarray]:
    """Eye-space points on the plane of rays: (N, 2) and whether each is in front of the eye."""
    if not perspective:
        return p_eye[:, :2].copy(), np.ones(len(p_eye), dtype=bool)
    ahead = p_eye[:, 2] < 0.0
    depth = np.where(ahead, -p_eye[:, 2], 1.0)
    return p_eye[:, :2] / depth[:, None], ahead


@dataclass(frozen=True)
class PreparedMesh:
    """A mesh ready to be cast against bands of rays: its triangles' corners in object space and their
    bounding boxes on the plane of rays (``whole``: a triangle reaching behind the eye, paired with
    every ray)."""

    corners: np.ndarray  # (T, 3, 3) float64, object space
    box_lo: np.ndarray  # (T, 2)
    box_hi: np.ndarray  # (T, 2)
    whole: np.ndarray  # (T,) bool
    index: np.ndarray  # (T,) each triangle's index in the mesh
    lo: np.ndarray  # (2,) the boxes' union (-inf, inf where a triangle reaches behind the eye)
    hi: np.ndarray
    block_lo: np.ndarray  # (ceil(T / BLOCK), 2): the union of each BLOCK consecutive triangles' boxes
    block_hi: np.ndarray


def solid_triangles(positions: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A mesh's non-degenerate triangles (a degenerate one covers no pixel): their corners (T, 3, 3)
    float64 and their indices in the mesh; the part of :func:`prepare` that no view changes."""
    pos = np.asarray(positions, dtype=np.float64)
    tri = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    corners = pos[tri]
    area = cross3(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    keep = np.nonzero(np.any(area != 0.0, axis=1))[0]
    return corners[keep], keep


def prepare(positions: np.ndarray, triangles: np.ndarray, modelview: np.ndarray, perspective: bool,
            solid: tuple[np.ndarray, np.ndarray] | None = None) -> PreparedMesh:
    """The non-degenerate triangles of a mesh (``positions`` (N, 3), ``triangles`` (T, 3) indices) for
    :func:`hits`, under ``modelview`` (the triangle numbers :func:`hits` returns are the mesh's).
    ``solid``: :func:`solid_triangles` of the mesh, when the caller keeps it."""
    corners, keep = solid if solid is not None else solid_triangles(positions, triangles)
    pos = np.asarray(positions, dtype=np.float64)
    flat, ahead = plane_points(apply(modelview, pos), perspective)
    idx = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)[keep]
    pts = flat[idx]  # (T, 3, 2)
    whole = ~np.all(ahead[idx], axis=1)
    box_lo = np.minimum(np.minimum(pts[:, 0], pts[:, 1]), pts[:, 2])
    box_hi = np.maximum(np.maximum(pts[:, 0], pts[:, 1]), pts[:, 2])
    if whole.any():
        lo, hi = np.full(2, -np.inf), np.full(2, np.inf)
    elif len(box_lo):
        lo, hi = box_lo.min(axis=0), box_hi.max(axis=0)
    else:
        lo, hi = np.full(2, np.inf), np.full(2, -np.inf)
    pad = (-len(box_lo)) % BLOCK
    grow_lo = np.where(whole[:, None], -np.inf, box_lo)
    grow_hi = np.where(whole[:, None], np.inf, box_hi)
    block_lo = np.concatenate([grow_lo, np.full((pad, 2), np.inf)]).reshape(-1, BLOCK, 2).min(axis=1)
    block_hi = np.concatenate([grow_hi, np.full((pad, 2), -np.inf)]).reshape(-1, BLOCK, 2).max(axis=1)
    return PreparedMesh(corners, box_lo, box_hi, whole, keep, lo, hi, block_lo, block_hi)


def _grid(points: np.ndarray):
    """Cells over the rays' points: (origin, cell size (2,), shape (nx, ny), each ray's cell)."""
    lo = points.min(axis=0)
    hi = points.max(axis=0)
    span = hi - lo
    scale = float(max(span.max(), np.abs(points).max(), 1e-300))
    span = np.maximum(span, 1e-9 * scale)
    cells = max(1, len(points) // RAYS_PER_CELL)
    nx = int(np.clip(round(np.sqrt(cells * span[0] / span[1])), 1, cells))
    ny = int(np.clip(cells // nx, 1, cells))
    size = span / np.array([nx, ny]) * (1.0 + 1e-9)
    cell = np.floor((points - lo) / size).astype(np.int64)
    cell = np.minimum(np.maximum(cell, 0), [nx - 1, ny - 1])
    return lo, size, (nx, ny), cell[:, 0] * ny + cell[:, 1]


def _ranges(counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For groups of ``counts`` items: each item's group and its place in the group."""
    group = np.repeat(np.arange(len(counts)), counts)
    starts = np.cumsum(counts) - counts
    return group, np.arange(int(counts.sum())) - starts[group]


def hits(mesh: PreparedMesh, o: np.ndarray, d: np.ndarray, ray_points: np.ndarray):
    """Every hit with t in [0, 1] of the rays ``o + t d`` (object space; ``ray_points`` their points on
    the plane of rays) on the mesh's triangles: (ray, t, triangle, barycentric u, v), sorted by ray,
    then t, then triangle."""
    empty = (np.zeros(0, np.int64), np.zeros(0), np.zeros(0, np.int64), np.zeros(0), np.zeros(0))
    if len(o) == 0 or len(mesh.corners) == 0:
        return empty
    r_lo, r_hi = ray_points.min(axis=0), ray_points.max(axis=0)
    if np.any(mesh.hi < r_lo) or np.any(mesh.lo > r_hi):
        return empty  # the mesh is outside this band
    blocks = np.nonzero(np.all((mesh.block_hi >= r_lo) & (mesh.block_lo <= r_hi), axis=1))[0]
    tris = (blocks[:, None] * BLOCK + np.arange(BLOCK)).ravel()
    tris = tris[tris < len(mesh.corners)]
    near = mesh.whole[tris] | np.all((mesh.box_hi[tris] >= r_lo) & (mesh.box_lo[tris] <= r_hi), axis=1)
    tris = tris[near]
    if len(tris) == 0:
        return empty
    lo, size, (nx, ny), ray_cell = _grid(ray_points)
    order = np.argsort(ray_cell, kind="stable")
    per_cell = np.bincount(ray_cell, minlength=nx * ny)
    cell_start = np.cumsum(per_cell) - per_cell
    # each triangle's cell range; a tiny margin so that a ray on a box's edge is not lost to rounding
    margin = 1e-9 * size
    c0 = np.floor((mesh.box_lo[tris] - margin - lo) / size).astype(np.int64)
    c1 = np.floor((mesh.box_hi[tris] + margin - lo) / size).astype(np.int64)
    c0[mesh.whole[tris]] = 0
    c1[mesh.whole[tris]] = (nx - 1, ny - 1)
    c0 = np.maximum(c0, 0)
    c1 = np.minimum(c1, [nx - 1, ny - 1])
    # rays in each triangle's cell range, from a summed-area table of the cells' counts
    table = np.zeros((nx + 1, ny + 1), dtype=np.int64)
    table[1:, 1:] = per_cell.reshape(nx, ny).cumsum(axis=0).cumsum(axis=1)
    rays_of = (table[c1[:, 0] + 1, c1[:, 1] + 1] - table[c0[:, 0], c1[:, 1] + 1]
               - table[c1[:, 0] + 1, c0[:, 1]] + table[c0[:, 0], c0[:, 1]])
    total = int(rays_of.sum())
    if total > MAX_BAND_PAIRS:
        raise MeshCastError(f"{total:,} ray-triangle tests for one band of {len(o)} rays; "
                            f"the ground truth tests at most {MAX_BAND_PAIRS:,}")
    keep = rays_of > 0
    tris, c0, c1, rays_of = tris[keep], c0[keep], c1[keep], rays_of[keep]
    cum = np.cumsum(rays_of)
    window = (cum - rays_of) // CHUNK_PAIRS  # chunks of about CHUNK_PAIRS tests, whole triangles
    edges = np.concatenate([[0], np.flatnonzero(np.diff(window)) + 1, [len(tris)]])
    out = [_chunk(mesh, o, d, order, per_cell, cell_start, ny, tris[a:b], c0[a:b], c1[a:b])
           for a, b in zip(edges[:-1], edges[1:]) if b > a]
    if not out:
        return empty
    ray = np.concatenate([c[0] for c in out])
    if len(ray) == 0:
        return empty
    t = np.concatenate([c[1] for c in out])
    tri = np.concatenate([c[2] for c in out])
    bu = np.concatenate([c[3] for c in out])
    bv = np.concatenate([c[4] for c in out])
    sort = np.lexsort((tri, t, ray))
    return ray[sort], t[sort], tri[sort], bu[sort], bv[sort]


def _chunk(mesh, o, d, order, per_cell, cell_start, ny, tris, c0, c1):
    """The hits of the pairs of ``tris`` (a chunk) with the rays of their cells."""
    extent = c1 - c0 + 1
    group, place = _ranges(extent[:, 0] * extent[:, 1])
    cx = c0[group, 0] + place // extent[group, 1]
    cy = c0[group, 1] + place % extent[group, 1]
    cell = cx * ny + cy
    pair_tri, slot = _ranges(per_cell[cell])
    ray = order[cell_start[cell[pair_tri]] + slot]
    tri = tris[group[pair_tri]]
    v0, v1, v2 = mesh.corners[tri, 0], mesh.corners[tri, 1], mesh.corners[tri, 2]
    oo, dd = o[ray], d[ray]
    e1, e2 = v1 - v0, v2 - v0
    pvec = cross3(dd, e2)
    det = dot3(pvec, e1)
    ok = det != 0.0
    inv = np.divide(1.0, det, out=np.zeros_like(det), where=ok)
    tvec = oo - v0
    bu = dot3(tvec, pvec) * inv
    qvec = cross3(tvec, e1)
    bv = dot3(dd, qvec) * inv
    t = dot3(qvec, e2) * inv
    # SEAM: a ray along the edge two triangles share must not slip between them through rounding
    hit = ok & (bu >= -SEAM) & (bv >= -SEAM) & (bu + bv <= 1.0 + SEAM) & (t >= 0.0) & (t <= 1.0)
    return ray[hit], t[hit], mesh.index[tri[hit]], bu[hit], bv[hit]


def layers(n_rays: int, ray: np.ndarray, t: np.ndarray):
    """The hits of :func:`hits` as depth layers: for each k, the indices (into the hits) of every
    ray's k-th nearest hit and those rays, nearest layer first."""
    if len(ray) == 0:
        return
    first = np.searchsorted(ray, ray, "left")
    rank = np.arange(len(ray)) - first
    by_rank = np.argsort(rank, kind="stable")
    counts = np.bincount(rank)
    start = 0
    for count in counts:
        sel = by_rank[start:start + count]
        start += count
        yield sel, ray[sel]
