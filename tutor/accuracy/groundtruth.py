"""Ground truth: the lighting equation evaluated per pixel on the exact surfaces.

Each pixel's center ``(i + 0.5, j + 0.5)`` is cast as a ray through the
scene's own projection (the one the renderer uses for a W x H viewport:
NDC -> eye space through the inverse projection, the ray running from the
near plane to the far plane), then into each object's coordinates through
the inverse modelview.  The ray meets the *exact* surface the GLUT call
approximates -- the sphere, the cube, the cone and its base, the cylinder
and its caps, the torus (a quartic, solved per pixel through the eigenvalues
of its companion matrix and polished by Newton steps), the teapot (its
bicubic Bezier patches: a fine tessellation's hit refined by Newton's method
on the patch, :mod:`tutor.accuracy.teapot_truth`) -- or, for a
``triangles`` object and the platonic solids, their own flat triangles, and
for an OBJ model its own triangles as the reader prepares them
(:mod:`tutor.accuracy.obj_truth`).  At
the hit the analytic normal (what GLUT's vertex normals sample) goes into
:func:`tutor.lighting.shade` with the object-space point: that *is* the
equation per pixel on the exact surface, with every state the scene sets
(normalize / rescale, two-sided lighting with the back material on back
faces, color material, separate specular, attenuation, spots, local viewer).

What the renderer does that is honored here: the depth test (nearest hit;
without it the objects in draw order, the last one on top, each object's own
nearest hit), face culling (the window-space winding, including mirrors in
the modelview and in the projection, and ``front_face``), user clip planes,
near and far clipping, the clear color, GL's float -> 8-bit rounding.  What
is not: a shape it would not know (:func:`cannot_trace` says so, and
:func:`ground_truth` raises it as :class:`GroundTruthError`; every shape the
scene format has is known),
``triangles`` objects with more than ``MAX_TRIANGLES`` triangles, and the
order of triangles inside one object without a depth test.

Nothing here needs GL.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..i18n import _
from ..lighting import shade, transforms
from ..scene import Scene
from ..scene.object_state import has_own_state
from ..steps import finish
from . import drawn_truth

MAX_TRIANGLES = 4096
BAND_RAYS = 4096  # rays cast per step of ground_truth_steps (a few ms to a few tens)
EXACT_SHAPES = ("sphere", "cube", "cone", "cylinder", "torus")
FLAT_SHAPES = ("triangles", "tetrahedron", "octahedron", "dodecahedron", "icosahedron", "rhombic_dodecahedron")
MESH_SHAPES = ("teapot", "obj")  # cast against a fine mesh, then exact (teapot_truth.py); the model's mesh (obj_truth.py)
TRACED_SHAPES = EXACT_SHAPES + FLAT_SHAPES + MESH_SHAPES


class GroundTruthError(ValueError):
    """A scene the ray caster cannot trace (a huge triangle list, a mesh too deep for a band, a shape it
    would not know)."""


def cannot_trace(scene: Scene) -> str | None:
    """Why the ray caster cannot draw ``scene``: its first object of a shape with no surface here
    (none is left: every shape has a truth now), in one sentence; None when every shape is one it knows.

    The one check behind the app's Speed vs accuracy tab (which says so and
    measures nothing) and ``tutor bench accuracy`` (which skips the scene);
    :func:`ground_truth` raises the same sentence.
    """
    for index, obj in enumerate(scene.objects):
        if obj.shape not in TRACED_SHAPES:
            return _('objects[{index}] has shape = "{shape}", which the ray-cast ground truth cannot draw '
                     '(it knows: {known})').format(index=index, shape=obj.shape, known=", ".join(TRACED_SHAPES))
        # its own shading alone is no matter: the truth is the exact surface shaded exactly, whatever the shading
        if has_own_state(replace(obj, shading=None)) or obj.wire or "line" in (obj.polygon_mode, obj.polygon_mode_back) or \
                obj.draw_style not in (None, "fill"):
            return _("objects[{index}] has GL state of its own or is drawn as lines, which the ray-cast ground "
                     "truth does not draw").format(index=index)
    return None


@dataclass
class GroundTruth:
    """The reference picture and what each pixel shows.

    ``image``: (H, W, 3) uint8, top row first (as ``Offscreen.render``).
    ``color``: (H, W, 3) float64 in [0, 1] before rounding.
    ``object_id``: (H, W) int, the object index hit, -1 for background.
    ``edge``: (H, W) bool, pixels within 1 px of a silhouette (an object's
    outline against another object or the background, or a jump in depth
    where an object hides part of itself).
    """

    image: np.ndarray
    color: np.ndarray
    object_id: np.ndarray
    edge: np.ndarray
    point_eye: np.ndarray  # (H, W, 3), NaN where nothing was hit

    @property
    def covered(self) -> np.ndarray:
        return self.object_id >= 0


def to_uint8(color: np.ndarray) -> np.ndarray:
    """GL's conversion of a [0, 1] color to an 8-bit channel: round to nearest."""
    return np.floor(np.clip(color, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


# --- rays ---------------------------------------------------------------------


def eye_rays(scene: Scene, width: int, height: int, rows: slice = slice(None)) -> tuple[np.ndarray, np.ndarray]:
    """Per pixel (top row first; of ``rows`` only) an eye-space origin on the near plane and the step
    to the far plane.

    A point ``o + t d`` with t in [0, 1] lies between the near and far clip planes.
    """
    proj = transforms.projection(scene.camera, width, height)
    inv = np.linalg.inv(proj)
    x = (np.arange(width) + 0.5) / width * 2.0 - 1.0
    y = (height - np.arange(height)[rows] - 0.5) / height * 2.0 - 1.0  # row 0 is the top
    xx, yy = np.meshgrid(x, y)
    n = xx.size
    near = np.stack([xx.ravel(), yy.ravel(), -np.ones(n), np.ones(n)], axis=1) @ inv.T
    far = np.stack([xx.ravel(), yy.ravel(), np.ones(n), np.ones(n)], axis=1) @ inv.T
    near = near[:, :3] / near[:, 3:]
    far = far[:, :3] / far[:, 3:]
    return near, far - near


def _projection_mirrors(scene: Scene) -> bool:
    """Whether the projection flips the window-space winding (glOrtho with left > right xor bottom > top)."""
    p = transforms.projection(scene.camera, 2, 2)
    return p[0, 0] * p[1, 1] < 0.0


# --- exact surfaces, in object space ------------------------------------------
# Each returns a list of candidate hits (t, n): t (N,) with inf where the ray
# misses, n (N, 3) the outward unit normal GLUT's vertex normals sample.


def _quadratic(a, b, c):
    """Both real roots of a t^2 + b t + c (inf where none), numerically stable."""
    disc = b * b - 4.0 * a * c
    ok = (disc >= 0.0) & (a != 0.0)
    sq = np.sqrt(np.where(ok, disc, 0.0))
    q = -0.5 * (b + np.where(b >= 0.0, sq, -sq))
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = np.where(ok, q / np.where(a != 0.0, a, 1.0), np.inf)
        t2 = np.where(ok & (q != 0.0), c / np.where(q != 0.0, q, 1.0), np.where(ok, t1, np.inf))
    return np.minimum(t1, t2), np.maximum(t1, t2)


def _dot(a, b):
    return np.einsum("ij,ij->i", a, b)


def _sphere(o, d, radius):
    a = _dot(d, d)
    b = 2.0 * _dot(o, d)
    c = _dot(o, o) - radius * radius
    out = []
    for t in _quadratic(a, b, c):
        p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
        n = p / np.maximum(np.linalg.norm(p, axis=1), 1e-300)[:, None]
        out.append((t, n))
    return out


def _cube(o, d, size):
    h = size / 2.0
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d
        t0 = (-h - o) * inv
        t1 = (h - o) * inv
    t0 = np.where(d == 0.0, np.where(np.abs(o) <= h, -np.inf, np.inf), t0)
    t1 = np.where(d == 0.0, np.where(np.abs(o) <= h, np.inf, -np.inf), t1)
    tn = np.minimum(t0, t1)
    tf = np.maximum(t0, t1)
    t_in = tn.max(axis=1)
    t_out = tf.min(axis=1)
    hit = (t_in <= t_out) & np.isfinite(t_in) & np.isfinite(t_out)
    rows = np.arange(len(o))
    ax_in = tn.argmax(axis=1)
    ax_out = tf.argmin(axis=1)
    n_in = np.zeros_like(o)
    n_in[rows, ax_in] = -np.sign(d[rows, ax_in])
    n_out = np.zeros_like(o)
    n_out[rows, ax_out] = np.sign(d[rows, ax_out])
    return [(np.where(hit, t_in, np.inf), n_in), (np.where(hit, t_out, np.inf), n_out)]


def _disk(o, d, z0, radius, nz):
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (z0 - o[:, 2]) / d[:, 2]
    t = np.where(np.isfinite(t), t, np.inf)
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    inside = p[:, 0] ** 2 + p[:, 1] ** 2 <= radius * radius
    n = np.zeros_like(o)
    n[:, 2] = nz
    return (np.where(inside, t, np.inf), n)


def _cylinder(o, d, radius, height):
    a = d[:, 0] ** 2 + d[:, 1] ** 2
    b = 2.0 * (o[:, 0] * d[:, 0] + o[:, 1] * d[:, 1])
    c = o[:, 0] ** 2 + o[:, 1] ** 2 - radius * radius
    out = []
    for t in _quadratic(a, b, c):
        p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
        t = np.where((p[:, 2] >= 0.0) & (p[:, 2] <= height), t, np.inf)
        n = np.zeros_like(o)
        rho = np.maximum(np.hypot(p[:, 0], p[:, 1]), 1e-300)
        n[:, 0], n[:, 1] = p[:, 0] / rho, p[:, 1] / rho
        out.append((t, n))
    out.append(_disk(o, d, 0.0, radius, -1.0))
    out.append(_disk(o, d, height, radius, 1.0))
    return out


def _cone(o, d, base, height):
    k = base / height  # radius b - k z
    ox, oy, oz = o.T
    dx, dy, dz = d.T
    a = dx * dx + dy * dy - k * k * dz * dz
    b = 2.0 * (ox * dx + oy * dy + k * dz * (base - k * oz))
    c = ox * ox + oy * oy - (base - k * oz) ** 2
    hyp = math.hypot(height, base)
    out = []
    for t in _quadratic(a, b, c):
        p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
        t = np.where((p[:, 2] >= 0.0) & (p[:, 2] <= height), t, np.inf)
        rho = np.hypot(p[:, 0], p[:, 1])
        safe = np.where(rho > 0.0, rho, 1.0)
        n = np.empty_like(o)
        n[:, 0] = np.where(rho > 0.0, p[:, 0] / safe, 1.0) * (height / hyp)
        n[:, 1] = np.where(rho > 0.0, p[:, 1] / safe, 0.0) * (height / hyp)
        n[:, 2] = base / hyp
        out.append((t, n))
    out.append(_disk(o, d, 0.0, base, -1.0))
    return out


def _torus(o, d, inner, outer):
    """The ray against the torus (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + y^2): up to four hits."""
    n_rays = len(o)
    big, small = outer, inner
    out_t = np.full((n_rays, 4), np.inf)
    # rays that meet the bounding sphere only
    dl = np.linalg.norm(d, axis=1)
    u = d / dl[:, None]
    t0 = -_dot(o, u)
    c0 = o + t0[:, None] * u  # closest approach to the center
    bound = big + small
    near = _dot(c0, c0) <= bound * bound * (1.0 + 1e-9)
    idx = np.nonzero(near)[0]
    if len(idx):
        q, v = c0[idx], u[idx]
        a3 = 4.0 * _dot(q, v)  # coefficients of s^4 + a3 s^3 + a2 s^2 + a1 s + a0 (unit v)
        kk = _dot(q, q) + big * big - small * small
        qz_vz = q[:, 2] * v[:, 2]
        a2 = 2.0 * kk + 4.0 * _dot(q, v) ** 2 - 4.0 * big * big * (1.0 - v[:, 2] ** 2)
        a1 = 4.0 * kk * _dot(q, v) - 8.0 * big * big * (_dot(q, v) - qz_vz)
        a0 = kk * kk - 4.0 * big * big * (q[:, 0] ** 2 + q[:, 1] ** 2)
        comp = np.zeros((len(idx), 4, 4))
        comp[:, 0, :] = -np.stack([a3, a2, a1, a0], axis=1)
        comp[:, 1, 0] = comp[:, 2, 1] = comp[:, 3, 2] = 1.0
        roots = np.linalg.eigvals(comp)
        scale = bound
        real = np.abs(roots.imag) <= 1e-3 * scale
        s = np.where(real, roots.real, np.nan)

        def f(s):
            return (((s + a3[:, None]) * s + a2[:, None]) * s + a1[:, None]) * s + a0[:, None]

        def fp(s):
            return ((4.0 * s + 3.0 * a3[:, None]) * s + 2.0 * a2[:, None]) * s + a1[:, None]

        for _ in range(4):  # Newton polish in float64
            der = fp(s)
            step = np.divide(f(s), der, out=np.zeros_like(s), where=np.abs(der) > 1e-300)
            s = s - np.clip(step, -0.1 * scale, 0.1 * scale)
        p = q[:, None, :] + s[..., None] * v[:, None, :]
        rho = np.hypot(p[..., 0], p[..., 1])
        resid = np.abs(np.hypot(rho - big, p[..., 2]) - small)
        good = np.isfinite(s) & (resid <= 1e-7 * scale)
        t = np.where(good, (s + t0[idx, None]) / dl[idx, None], np.inf)
        t.sort(axis=1)
        out_t[idx] = t
    hits = []
    for k in range(4):
        t = out_t[:, k]
        p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
        rho = np.hypot(p[:, 0], p[:, 1])
        safe = np.where(rho > 0.0, rho, 1.0)
        center = np.zeros_like(p)
        center[:, 0] = big * np.where(rho > 0.0, p[:, 0] / safe, 1.0)
        center[:, 1] = big * np.where(rho > 0.0, p[:, 1] / safe, 0.0)
        n = p - center
        n /= np.maximum(np.linalg.norm(n, axis=1), 1e-300)[:, None]
        hits.append((t, n))
    return hits


def _triangle_hits(o, d, verts):
    """Per triangle (index, t, barycentric u, v, winding normal); t inf where the ray misses it."""
    hits = []
    for k in range(0, len(verts), 3):
        v0, v1, v2 = verts[k], verts[k + 1], verts[k + 2]
        e1, e2 = v1 - v0, v2 - v0
        cross = np.cross(e1, e2)
        if not np.any(cross):
            continue  # degenerate: covers no pixel
        pvec = np.cross(d, e2)
        det = pvec @ e1
        ok = np.abs(det) > 1e-300
        inv = np.divide(1.0, det, out=np.zeros_like(det), where=ok)
        tvec = o - v0
        bu = _dot(tvec, pvec) * inv
        qvec = np.cross(tvec, e1)
        bv = _dot(d, qvec) * inv
        t = (qvec @ e2) * inv
        inside = ok & (bu >= 0.0) & (bv >= 0.0) & (bu + bv <= 1.0)
        hits.append((k // 3, np.where(inside, t, np.inf), bu, bv, cross))
    return hits


# --- one object ---------------------------------------------------------------


def _object_candidates(scene: Scene, index: int, o_obj: np.ndarray, d_obj: np.ndarray):
    """(t, normal_obj, winding_normal_obj, color or None) candidates for one object (of a shape in
    :data:`TRACED_SHAPES`: :func:`ground_truth` checks that first)."""
    from ..geometry import mesh_for

    obj = scene.objects[index]
    a = obj.arg_dict
    shape = obj.shape
    if drawn_truth.DRAWN.get():  # the meshes as drawn, not the exact surfaces: drawn_truth.py
        return drawn_truth.candidates(scene, index, o_obj, d_obj)
    if shape == "sphere":
        cands = _sphere(o_obj, d_obj, float(a["radius"]))
    elif shape == "cube":
        cands = _cube(o_obj, d_obj, float(a["size"]))
    elif shape == "cylinder":
        cands = _cylinder(o_obj, d_obj, float(a["radius"]), float(a["height"]))
    elif shape == "cone":
        cands = _cone(o_obj, d_obj, float(a["base"]), float(a["height"]))
    elif shape == "torus":
        cands = _torus(o_obj, d_obj, float(a["inner_radius"]), float(a["outer_radius"]))
    elif shape in MESH_SHAPES:
        return _mesh_candidates(scene, index, o_obj, d_obj)
    else:  # FLAT_SHAPES
        if shape == "triangles":
            mesh = mesh_for("triangles", vertices=obj.vertices, normals=obj.normals, colors=obj.colors)
        else:
            mesh = mesh_for(shape)
        tri = np.asarray(mesh.indices, dtype=np.int64).reshape(-1, 3)
        if len(tri) > MAX_TRIANGLES:
            raise GroundTruthError(f"objects[{index}] has {len(tri)} triangles; the ray-cast ground truth "
                                   f"draws at most {MAX_TRIANGLES}")
        pos = np.asarray(mesh.positions, dtype=np.float64)
        nor = np.asarray(mesh.normals, dtype=np.float64)
        col = None if mesh.colors is None else np.asarray(mesh.colors, dtype=np.float64)
        verts = pos[tri.ravel()]
        out = []
        for k, t, bu, bv, cross in _triangle_hits(o_obj, d_obj, verts):
            i0, i1, i2 = tri[k]
            w0 = (1.0 - bu - bv)[:, None]
            n = w0 * nor[i0] + bu[:, None] * nor[i1] + bv[:, None] * nor[i2]
            c = None
            if col is not None:
                c = w0 * col[i0] + bu[:, None] * col[i1] + bv[:, None] * col[i2]
            out.append((t, n, np.broadcast_to(cross, n.shape), c))
        return out
    return [(t, n, n, None) for t, n in cands]


def _mesh_candidates(scene: Scene, index: int, o_obj: np.ndarray, d_obj: np.ndarray):
    """The candidates of a shape in :data:`MESH_SHAPES`, as depth layers (a generator)."""
    from . import obj_truth, teapot_truth

    obj = scene.objects[index]
    mv = np.ascontiguousarray(transforms.modelview(scene, obj), dtype=np.float64)
    perspective = scene.camera.perspective is not None
    if obj.shape == "obj":
        return obj_truth.candidates(obj, mv, perspective, o_obj, d_obj, scene)
    return teapot_truth.candidates(float(obj.arg_dict["size"]), mv, perspective, o_obj, d_obj)


def _nearest_hit(scene: Scene, index: int, o_eye: np.ndarray, d_eye: np.ndarray):
    """The object's visible hit per ray: (t, point_obj, normal_obj, front_facing, color or None, part or
    None); ``part``: an OBJ model's material group hit (-1: the object's own material), from candidates
    that name it as a fifth value."""
    obj = scene.objects[index]
    mv = transforms.modelview(scene, obj)
    if abs(np.linalg.det(mv[:3, :3])) < 1e-300:
        raise GroundTruthError(f"objects[{index}]: singular modelview (a flattening glScale)")
    inv = np.linalg.inv(mv)
    o_obj = o_eye @ inv[:3, :3].T + inv[:3, 3]
    d_obj = d_eye @ inv[:3, :3].T
    mirror = (np.linalg.det(mv[:3, :3]) < 0.0) != _projection_mirrors(scene)
    ccw_front = obj.front_face == "ccw"
    planes = []
    if scene.state.clip_planes:
        inv_view = np.linalg.inv(transforms.view_matrix(scene.camera))
        planes = [np.asarray(p, dtype=np.float64) @ inv_view for p in scene.state.clip_planes]
    cull = scene.state.cull_face
    n = len(o_eye)
    best_t = np.full(n, np.inf)
    best_n = np.zeros((n, 3))
    best_front = np.ones(n, dtype=bool)
    best_col = best_part = None
    for t, normal, winding, color, *part in _object_candidates(scene, index, o_obj, d_obj):
        valid = np.isfinite(t) & (t >= 0.0) & (t <= 1.0) & (t < best_t)
        if not valid.any():
            continue
        ccw = (_dot(np.broadcast_to(winding, d_obj.shape), d_obj) < 0.0) != mirror
        front = ccw == ccw_front
        if cull in ("back", "front_and_back"):
            valid &= front
        if cull in ("front", "front_and_back"):
            valid &= ~front
        if planes:
            tt = np.where(valid, t, 0.0)
            p_eye = o_eye + tt[:, None] * d_eye
            for pl in planes:
                valid &= p_eye @ pl[:3] + pl[3] >= 0.0
        best_t = np.where(valid, t, best_t)
        best_n = np.where(valid[:, None], normal, best_n)
        best_front = np.where(valid, front, best_front)
        if color is not None:
            if best_col is None:
                best_col = np.zeros((n, 4))
            best_col = np.where(valid[:, None], color, best_col)
        if part:
            best_part = np.where(valid, part[0], -1 if best_part is None else best_part)
    hit = np.isfinite(best_t)
    p_obj = o_obj + np.where(hit, best_t, 0.0)[:, None] * d_obj
    return best_t, p_obj, best_n, best_front, best_col, best_part


EDGE_STEPS = ((0, 1), (1, 0), (1, 1), (1, -1))  # each pixel against its right, lower and two diagonal neighbours


def _edges_steps(object_id: np.ndarray, point: np.ndarray, footprint: np.ndarray):
    """Pixels within 1 px of a silhouette: an id change, or a depth jump within an object.  A generator
    that yields after each neighbour of :data:`EDGE_STEPS` is compared, and returns the (H, W) bools."""
    h, w = object_id.shape
    jump = np.zeros((h, w), dtype=bool)
    filled = np.where(np.isnan(point), 0.0, point)
    for dy, dx in EDGE_STEPS:
        ys_a = slice(dy, h)
        ys_b = slice(0, h - dy)
        xs_a = slice(max(dx, 0), w + min(dx, 0))
        xs_b = slice(max(-dx, 0), w - max(dx, 0))
        ida, idb = object_id[ys_a, xs_a], object_id[ys_b, xs_b]
        dist = np.linalg.norm(filled[ys_a, xs_a] - filled[ys_b, xs_b], axis=-1)
        fp = np.maximum(footprint[ys_a, xs_a], footprint[ys_b, xs_b])
        e = (ida != idb) | ((ida >= 0) & (dist > 6.0 * fp))
        jump[ys_a, xs_a] |= e
        jump[ys_b, xs_b] |= e
        yield
    return jump


def ground_truth(scene: Scene, size: tuple[int, int] | None = None) -> GroundTruth:
    """The reference picture of ``scene`` at ``size`` (default: the scene's size).

    Raises :class:`GroundTruthError` for a scene it cannot trace (:func:`cannot_trace`'s sentence, or
    a triangle list over ``MAX_TRIANGLES``, or a modelview that flattens an object).
    """
    return finish(ground_truth_steps(scene, size))


def ground_truth_steps(scene: Scene, size: tuple[int, int] | None = None, band_rays: int = BAND_RAYS):
    """:func:`ground_truth` in steps, for a window that must not freeze while it casts: a generator
    that yields ``(rows cast, rows)`` after each band of about ``band_rays`` rays (whole rows: a
    pixel's result does not depend on the band it is cast in) and after each pass of the
    silhouettes (``(rows, rows)``), and returns the :class:`GroundTruth`."""
    why = cannot_trace(scene)
    if why:
        raise GroundTruthError(why)
    width, height = size or scene.size
    n = width * height
    o_eye, d_eye = np.empty((n, 3)), np.empty((n, 3))
    best_t = np.full(n, np.inf)
    object_id = np.full(n, -1)
    color = np.broadcast_to(np.asarray(scene.clear_color[:3], dtype=np.float64), (n, 3)).copy()
    footprint = np.zeros((height, width))
    step = max(1, band_rays // max(width, 1))
    for top in range(0, height, step):
        rows = slice(top, min(height, top + step))
        band = slice(rows.start * width, rows.stop * width)
        o_eye[band], d_eye[band] = eye_rays(scene, width, height, rows)
        _cast_band(scene, o_eye, d_eye, band, best_t, object_id, color)
        if width > 1:
            footprint[rows] = _footprint(o_eye, d_eye, best_t, object_id, width, rows)
        yield rows.stop, height
    hit = object_id >= 0
    point = np.full((n, 3), np.nan)
    point[hit] = o_eye[hit] + best_t[hit, None] * d_eye[hit]
    oid = object_id.reshape(height, width)
    pt = point.reshape(height, width, 3)
    edges = _edges_steps(oid, pt, footprint)
    while True:
        try:
            next(edges)
        except StopIteration as done:
            edge = done.value
            break
        yield height, height
    col = color.reshape(height, width, 3)
    return GroundTruth(to_uint8(col), col, oid, edge, pt)


def _footprint(o_eye, d_eye, best_t, object_id, width: int, rows: slice) -> np.ndarray:
    """Per pixel of ``rows``: the distance between its ray and the next column's at the hit's t (0: none)."""
    o2 = o_eye.reshape(-1, width, 3)[rows]
    d2 = d_eye.reshape(-1, width, 3)[rows]
    tt = np.where(object_id.reshape(-1, width)[rows] >= 0, best_t.reshape(-1, width)[rows], 0.0)[..., None]
    do = np.diff(o2, axis=1)
    dd = np.diff(d2, axis=1)
    do = np.concatenate([do, do[:, -1:]], axis=1)
    dd = np.concatenate([dd, dd[:, -1:]], axis=1)
    return np.linalg.norm(do + tt * dd, axis=-1)


def _cast_band(scene: Scene, o_eye, d_eye, band: slice, best_t, object_id, color) -> None:
    """Cast the rays ``band`` of every object; the nearest hit's t, index and color into the arrays."""
    o, d = o_eye[band], d_eye[band]
    for index in range(len(scene.objects)):
        t, p_obj, n_obj, front, col, part = _nearest_hit(scene, index, o, d)
        win = np.isfinite(t) & ((t < best_t[band]) if scene.state.depth_test else True)
        if not win.any():
            continue
        rows = np.nonzero(win)[0]
        colors = None if col is None else col[rows]
        if part is None:
            s = shade(scene, index, p_obj[rows], n_obj[rows], colors=colors)
        else:  # an OBJ model's .mtl groups, each lit with its material
            from .obj_truth import shade_parts

            s = shade_parts(scene, index, p_obj[rows], n_obj[rows], part[rows], colors)
        f = front[rows]
        prim = np.where(f[:, None], s.front, s.back)
        sec = np.where(f[:, None], s.front_secondary, s.back_secondary)
        c = np.clip(prim + sec, 0.0, 1.0)[:, :3]
        at = band.start + rows
        color[at] = c
        best_t[at] = t[rows]
        object_id[at] = index


# --- errors -------------------------------------------------------------------

OFF_BY = 2  # "off by more than 2/255"


def errors(truth: GroundTruth, image: np.ndarray, covered: np.ndarray) -> dict[str, float]:
    """Per-channel error of ``image`` against the ground truth, in 0..255.

    Over the pixels an object covers in either picture (``covered``: the
    render's coverage).  ``mean``: the mean over those pixels and the three
    channels; ``max``: the largest; ``over2``: the share of those pixels with
    any channel off by more than 2/255.  The same three as ``*_interior``
    without the pixels within 1 px of the ground truth's silhouettes (a
    tessellated outline differs from the exact one by up to a pixel even when
    the shading is perfect).  ``p999_interior``: the 99.9th percentile of the
    per-pixel worst channel, interior pixels.
    """
    diff = np.abs(truth.image.astype(np.int16) - image.astype(np.int16))
    mask = truth.covered | covered
    out: dict[str, float] = {"pixels": int(mask.sum())}
    for suffix, m in (("", mask), ("_interior", mask & ~truth.edge)):
        dm = diff[m]
        if dm.size == 0:
            out.update({"mean" + suffix: 0.0, "max" + suffix: 0.0, "over2" + suffix: 0.0})
            continue
        worst = dm.max(axis=1)
        out["mean" + suffix] = float(dm.mean())
        out["max" + suffix] = float(worst.max())
        out["over2" + suffix] = float((worst > OFF_BY).mean())
        if suffix:
            out["p999" + suffix] = float(np.percentile(worst, 99.9))
    out["interior_pixels"] = int((mask & ~truth.edge).sum())
    return out
