"""The teapot's ground truth: the exact bicubic Bezier surface of its patches, ray-cast.

The surface is the one glutSolidTeapot samples: freeglut's 10 input patches
(:mod:`tutor.geometry.teapot_data`) turned y-up, centered and scaled by
``size / 2``, copied to the other quadrants (patches 0-5 rotated about y,
6-9 mirrored across z with their rows reversed), 32 patches in freeglut's
order -- the same facts :mod:`tutor.geometry.teapot_bezier` draws from, here
on the control points, in float64.  Each patch is ``S(u, v) = sum_ij
B_i(u) B_j(v) P_ij`` (u along the first control-point index, as freeglut's
rows), and its normal is ``dS/dv x dS/du`` normalized: the normal freeglut's
vertex normals sample.

A ray meets it in two steps:

1. The ray against a fine tessellation of the patches (:data:`SEED_GRID`
   points a side, freeglut's cell split and winding), cast by
   :mod:`tutor.accuracy.meshcast`: which patch, and a (u, v) from the hit
   triangle's barycentric coordinates.
2. Newton's method on that patch from that (u, v): ``S(u, v) = o + t d``,
   three unknowns, each step a 3 x 3 solve by Cramer's rule.  The exact
   point, t, and the normal from the patch's derivatives there.  A hit whose
   Newton iterate leaves the patch (a ray through a patch's border meets its
   neighbour) or does not converge keeps the triangle's point and takes the
   normal at its (u, v) clamped to the patch.

Where a patch's edge collapses to a point (the bottom's center, where all
four control points of the first row are one; the lid's tip nearly so) the
two derivatives' cross product vanishes; the normal there is the limit,
taken from the derivatives a step of :data:`POLE_STEP` inside the patch.

Front and back are the exact surface's: a triangle of freeglut's teapot
winds clockwise seen from the side its normal points to, so the winding
normal here is ``-n``.  :func:`convergence` measures how much the truth
changes from a seed grid of N to 2N (``tutor bench accuracy --truth-convergence``).

Every number comes from elementwise float64 operations in a fixed order (no
BLAS).  Nothing here needs GL.
"""

from __future__ import annotations

from contextlib import contextmanager
from functools import lru_cache

import numpy as np

from ..geometry.teapot_data import CONTROL_POINTS, PATCHES
from . import meshcast

SEED_GRID = 33  # points a side of each patch in the seed tessellation (32 x 32 cells)
NEWTON_STEPS = 8
POLE_STEP = 1e-6  # the limit normal is off by about this much (radians): below float32
Z_OFFSET = 1.575
N_ROTATED = 6


@lru_cache(maxsize=16)
def patches(size: float) -> np.ndarray:
    """The 32 drawn patches' control points, (32, 4, 4, 3) float64, in freeglut's order (read-only)."""
    cp0 = np.array(CONTROL_POINTS, dtype=np.float64)[np.array(PATCHES)].reshape(len(PATCHES), 4, 4, 3)
    half = size / 2.0
    cp = np.empty_like(cp0)
    cp[..., 0] = cp0[..., 0] * half
    cp[..., 1] = (cp0[..., 2] - Z_OFFSET) * half
    cp[..., 2] = -cp0[..., 1] * half
    out = []
    for p in range(len(PATCHES)):
        c = cp[p]
        x, y, z = c[..., 0], c[..., 1], c[..., 2]
        if p < N_ROTATED:
            out += [c, np.stack([z, y, -x], -1), np.stack([-x, y, -z], -1), np.stack([-z, y, x], -1)]
        else:
            out += [c, c[::-1] * np.array([1.0, 1.0, -1.0])]
    cps = np.stack(out)
    cps.setflags(write=False)
    return cps


def _bernstein(t: np.ndarray):
    """Cubic Bernstein values and first derivatives at t: two (N, 4) arrays."""
    s = 1.0 - t
    b = np.stack([s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t], axis=1)
    db = np.stack([-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t], axis=1)
    return b, db


def evaluate(cp: np.ndarray, u: np.ndarray, v: np.ndarray):
    """Point, dS/du and dS/dv of the patches ``cp`` (N, 4, 4, 3) at (u, v) (N,): three (N, 3).

    The 16 terms are added one after another in a fixed order (elementwise: the same sums on every
    CPU)."""
    bu, dbu = _bernstein(u)
    bv, dbv = _bernstein(v)
    coef = np.empty((len(u), 4, 4, 3, 1))
    coef[:, :, :, 0, 0] = bu[:, :, None] * bv[:, None, :]
    coef[:, :, :, 1, 0] = dbu[:, :, None] * bv[:, None, :]
    coef[:, :, :, 2, 0] = bu[:, :, None] * dbv[:, None, :]
    terms = (coef * cp[:, :, :, None, :]).reshape(len(u), 16, 3, 3)
    acc = terms[:, 0].copy()  # [ray, point / d_u / d_v, xyz]
    for k in range(1, 16):
        acc += terms[:, k]
    return acc[:, 0], acc[:, 1], acc[:, 2]


def normals(cp: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Unit ``dS/dv x dS/du`` at (u, v); at a collapsed edge, the limit from :data:`POLE_STEP` inside."""
    _, d_u, d_v = evaluate(cp, u, v)
    n = meshcast.cross3(d_v, d_u)
    length = np.sqrt(meshcast.dot3(n, n))
    scale = meshcast.dot3(d_u, d_u) + meshcast.dot3(d_v, d_v)
    pole = length <= 1e-12 * scale
    if pole.any():
        uu = np.clip(u[pole], POLE_STEP, 1.0 - POLE_STEP)
        vv = np.clip(v[pole], POLE_STEP, 1.0 - POLE_STEP)
        _, pu, pv = evaluate(cp[pole], uu, vv)
        n[pole] = meshcast.cross3(pv, pu)
        length[pole] = np.sqrt(meshcast.dot3(n[pole], n[pole]))
    return n / np.maximum(length, 1e-300)[:, None]


@lru_cache(maxsize=8)
def seed_mesh(size: float, grid: int = SEED_GRID):
    """The seed tessellation: positions (V, 3), triangles (T, 3), each vertex's (patch, u, v)."""
    cp = patches(size)
    k = np.arange(grid) / (grid - 1)
    uu, vv = np.meshgrid(k, k, indexing="ij")
    n_p = len(cp)
    patch = np.repeat(np.arange(n_p), grid * grid)
    u = np.tile(uu.ravel(), n_p)
    v = np.tile(vv.ravel(), n_p)
    pos, _, _ = evaluate(cp[patch], u, v)
    r, c = np.meshgrid(np.arange(grid - 1), np.arange(grid - 1), indexing="ij")
    a = (r * grid + c).ravel()
    b = a + grid
    cell = np.stack([a, b, b + 1, a, b + 1, a + 1], axis=1).reshape(-1, 2, 3)
    base = (np.arange(n_p) * grid * grid)[:, None, None, None]
    tri = (base + cell[None]).reshape(-1, 3)
    for arr in (pos, tri, patch, u, v):
        arr.setflags(write=False)
    return pos, tri, patch, u, v


def _newton(cp, u, v, t, o, d):
    """Newton's method on S(u, v) - (o + t d) = 0 from (u, v, t); the iterate and its residual."""
    for _ in range(NEWTON_STEPS):
        p, su, sv = evaluate(cp, u, v)
        f = p - o - t[:, None] * d
        nd = -d
        det = meshcast.dot3(su, meshcast.cross3(sv, nd))
        ok = np.abs(det) > 0.0
        inv = np.divide(1.0, det, out=np.zeros_like(det), where=ok)
        rhs = -f
        du = meshcast.dot3(rhs, meshcast.cross3(sv, nd)) * inv
        dv = meshcast.dot3(su, meshcast.cross3(rhs, nd)) * inv
        dt = meshcast.dot3(su, meshcast.cross3(sv, rhs)) * inv
        u, v, t = u + du, v + dv, t + dt
        moving = (np.abs(du) > 1e-13) | (np.abs(dv) > 1e-13)
        if not moving.any():
            break  # converged everywhere (quadratically: 3 or 4 steps from the seed)
    p, _, _ = evaluate(cp, u, v)
    resid = p - o - t[:, None] * d
    return u, v, t, np.sqrt(meshcast.dot3(resid, resid))


def refine(size: float, grid: int, o, d, tri_hit, bu, bv, t_seed):
    """The exact hits behind seed hits (rays ``o``, ``d``; triangle, barycentrics, t of the seed mesh):
    (t, normal, winding normal), each (N, ...)."""
    pos, tri, patch, pu, pv = seed_mesh(size, grid)
    corners = tri[tri_hit]
    w0 = 1.0 - bu - bv
    u0 = w0 * pu[corners[:, 0]] + bu * pu[corners[:, 1]] + bv * pu[corners[:, 2]]
    v0 = w0 * pv[corners[:, 0]] + bu * pv[corners[:, 1]] + bv * pv[corners[:, 2]]
    cp = patches(size)[patch[corners[:, 0]]]
    u, v, t, resid = _newton(cp, u0, v0, t_seed, o, d)
    step = 1.0 / (grid - 1)
    edge = np.sqrt(meshcast.dot3(pos[corners[:, 1]] - pos[corners[:, 0]], pos[corners[:, 1]] - pos[corners[:, 0]]))
    edge = np.maximum(edge, np.sqrt(meshcast.dot3(pos[corners[:, 2]] - pos[corners[:, 0]],
                                                  pos[corners[:, 2]] - pos[corners[:, 0]])))
    dlen = np.sqrt(meshcast.dot3(d, d))
    good = ((u >= 0.0) & (u <= 1.0) & (v >= 0.0) & (v <= 1.0) & np.isfinite(t)
            & (resid <= 1e-9 * max(abs(size), 1e-300)) & (np.abs(t - t_seed) * dlen <= 2.0 * edge + 1e-12)
            & (np.abs(u - u0) <= 2.0 * step) & (np.abs(v - v0) <= 2.0 * step))
    u = np.where(good, u, np.clip(u0, 0.0, 1.0))
    v = np.where(good, v, np.clip(v0, 0.0, 1.0))
    t = np.where(good, t, t_seed)
    n = normals(cp, u, v)
    return t, n, -n


def candidates(size: float, modelview: np.ndarray, perspective: bool, o_obj, d_obj, grid: int | None = None):
    """The teapot's hits of the rays ``o_obj + t d_obj`` as depth layers, nearest first: each a tuple
    (t, normal, winding normal, None) of (N,) and (N, 3) arrays, t inf where a ray has no hit at that
    depth -- the candidates :mod:`tutor.accuracy.groundtruth` takes for an object.  ``grid``: the seed
    grid, :data:`SEED_GRID` (as it is when called) by default."""
    grid = SEED_GRID if grid is None else int(grid)
    pos, tri, _, _, _ = seed_mesh(size, grid)
    mesh = _prepared(size, grid, modelview.tobytes(), perspective)
    points, _ = meshcast.plane_points(meshcast.apply(modelview, o_obj), perspective)
    ray, t, hit_tri, bu, bv = meshcast.hits(mesh, o_obj, d_obj, points)
    n = len(o_obj)
    if len(ray) == 0:
        return
    t_hit, n_hit, w_hit = refine(size, grid, o_obj[ray], d_obj[ray], hit_tri, bu, bv, t)  # all layers at once
    for sel, rays in meshcast.layers(n, ray, t):
        t_out = np.full(n, np.inf)
        n_out = np.zeros((n, 3))
        w_out = np.zeros((n, 3))
        t_out[rays], n_out[rays], w_out[rays] = t_hit[sel], n_hit[sel], w_hit[sel]
        yield t_out, n_out, w_out, None


@lru_cache(maxsize=32)
def _prepared(size: float, grid: int, modelview: bytes, perspective: bool) -> meshcast.PreparedMesh:
    pos, tri, _, _, _ = seed_mesh(size, grid)
    mv = np.frombuffer(modelview, dtype=np.float64).reshape(4, 4)
    return meshcast.prepare(pos, tri, mv, perspective, _solid(size, grid))


@lru_cache(maxsize=8)
def _solid(size: float, grid: int):
    pos, tri, _, _, _ = seed_mesh(size, grid)
    return meshcast.solid_triangles(pos, tri)


@contextmanager
def seed_grid(grid: int):
    """Within the block, the teapot's truth is seeded from a ``grid`` x ``grid`` tessellation of each patch."""
    global SEED_GRID
    old, SEED_GRID = SEED_GRID, int(grid)
    try:
        yield
    finally:
        SEED_GRID = old


CONVERGENCE_GRIDS = (5, 9, 17, 33, 65)


def convergence(scene, size=None, grids=CONVERGENCE_GRIDS) -> list[dict]:
    """How much the truth of ``scene`` (with a teapot) changes when the seed grid doubles: per step
    N -> 2N - 1, the share of the pixels (and of the interior pixels, those within 1 px of a
    silhouette left out) whose color changes at all, by more than 2/255, and the largest change, in
    1/255.  Converged: the interior changes go to zero (Newton finds the same exact point from
    either seed) and the silhouettes' to a few pixels."""
    from .groundtruth import ground_truth

    rows, prev = [], None
    for g in grids:
        with seed_grid(g):
            truth = ground_truth(scene, size)
        _prepared.cache_clear()  # a fine grid's views are big (65: 8.6 MB a teapot): keep none of them
        if prev is not None:
            diff = np.abs(truth.image.astype(np.int16) - prev.image.astype(np.int16)).max(axis=2)
            covered = truth.covered | prev.covered
            inner = covered & ~truth.edge & ~prev.edge
            rows.append({
                "from": prev_grid, "to": g, "pixels": int(covered.sum()),
                "changed": int((diff[covered] > 0).sum()), "over2": int((diff[covered] > 2).sum()),
                "interior_changed": int((diff[inner] > 0).sum()), "interior_max": int(diff[inner].max(initial=0)),
                "max": int(diff[covered].max(initial=0)),
            })
        prev, prev_grid = truth, g
    return rows
