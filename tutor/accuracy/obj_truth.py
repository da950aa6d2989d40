"""An OBJ model's ground truth: its mesh as given, lit per pixel.

An OBJ file has no surface but its triangles, so the truth is those
triangles exactly as the renderer's reader prepares them
(:func:`tutor.geometry.object_model`: glm's fan of each polygon, its
``glmUnitize``, and the normals it assigns -- the file's own ``vn``, facet
normals, or glm's smoothed vertex normals), every pixel's ray meeting its
nearest triangle in float64 (:mod:`tutor.accuracy.meshcast`), the three
corner normals interpolated barycentrically at the hit (in object space: the
perspective-correct interpolation per-pixel shading does), and the
equation (:func:`tutor.lighting.shade`) evaluated there with the material of
the hit triangle's ``.mtl`` group (``materials = "mtl"``; both faces, as
glmDraw sets GL_FRONT_AND_BACK) or the object's own.  Front and back are the
triangle's winding, as GL decides them.

Bounded: the model is at most the scene budget's OBJ triangles
(:data:`tutor.scene.budget.MAX_SCENE_OBJ_TRIANGLES`, checked when it is
read), its triangles are cast only against the rays near them, and a band
whose ray-triangle tests would pass :data:`tutor.accuracy.meshcast.MAX_BAND_PAIRS`
is refused with the count (a :class:`tutor.accuracy.groundtruth.GroundTruthError`).
Nothing here needs GL.
"""

from __future__ import annotations

import dataclasses
from collections import OrderedDict

import numpy as np

from ..lighting import shade
from ..scene import Object, Scene
from . import meshcast

_PREPARED: OrderedDict = OrderedDict()  # (id(mesh), modelview, perspective) -> (mesh, PreparedMesh)
_SOLID: OrderedDict = OrderedDict()  # id(mesh) -> (mesh, solid_triangles)
_KEEP = 4


def _remember(cache: OrderedDict, key, make):
    hit = cache.get(key)
    if hit is not None:
        cache.move_to_end(key)
        return hit[1]
    value = make()
    cache[key] = value
    while len(cache) > _KEEP:
        cache.popitem(last=False)
    return value[1]


def _prepared(mesh, modelview: np.ndarray, perspective: bool) -> meshcast.PreparedMesh:
    """The mesh cast-ready under ``modelview`` (the last few kept: the bands of one picture share it; an
    entry holds the mesh, so its id cannot be reused while it is kept; the object-space corners are
    shared by every view of one mesh)."""
    solid = _remember(_SOLID, id(mesh), lambda: (mesh, meshcast.solid_triangles(mesh.positions, mesh.indices)))
    return _remember(_PREPARED, (id(mesh), modelview.tobytes(), perspective),
                     lambda: (mesh, meshcast.prepare(mesh.positions, mesh.indices, modelview, perspective, solid)))


def triangle_parts(obj: Object, model) -> np.ndarray:
    """Per triangle of the model, the index of its ``.mtl`` group in ``model.groups`` when that group
    has a material and the object draws the file's materials; -1 where the object's own material is used."""
    count = len(model.mesh.indices)
    parts = np.full(count, -1, dtype=np.int64)
    if obj.arg("materials") != "mtl":
        return parts
    for k, g in enumerate(model.groups):
        if g.material is not None:
            parts[g.first:g.first + g.count] = k
    return parts


def blend_normals(scene: Scene, obj: Object, n0, n1, n2, w0, w1, w2) -> np.ndarray:
    """The object-space normal at barycentric (w0, w1, w2) of a triangle with corner normals n0, n1, n2,
    per pixel: in eye space (each corner's normal as GL transforms it: the inverse transpose, then
    GL_NORMALIZE or RESCALE_NORMAL), the direction of the corners' blend with the blend of their lengths
    (unit normals give a unit normal everywhere; too-long or too-short ones stay so between them), taken
    back to object space so that :func:`tutor.lighting.shade`'s transform gives exactly that."""
    from ..lighting import transforms
    from ..lighting.equation import eye_space

    m = transforms.modelview(scene, obj)
    zero = np.zeros_like(n0)
    e0, e1, e2 = (eye_space(scene, obj, zero, n)[1] for n in (n0, n1, n2))
    blend = w0[:, None] * e0 + w1[:, None] * e1 + w2[:, None] * e2
    length = (w0 * np.sqrt(meshcast.dot3(e0, e0)) + w1 * np.sqrt(meshcast.dot3(e1, e1))
              + w2 * np.sqrt(meshcast.dot3(e2, e2)))
    size = np.sqrt(meshcast.dot3(blend, blend))
    target = np.where(size[:, None] > 0.0, blend * (length / np.where(size > 0.0, size, 1.0))[:, None], blend)
    if scene.state.rescale_normal and not scene.state.normalize:
        from ..lighting.equation import normal_inverse

        row = normal_inverse(m)[2]
        factor = float(np.sqrt(row @ row))
        target = target * (factor if factor > 0.0 else 1.0)
    m3 = m[:3, :3]  # shade's n_eye = n_obj M3^-1, so n_obj = n_eye M3
    out = np.empty_like(target)
    for c in range(3):
        out[:, c] = target[:, 0] * m3[0, c] + target[:, 1] * m3[1, c] + target[:, 2] * m3[2, c]
    return out


def candidates(obj: Object, modelview: np.ndarray, perspective: bool, o_obj, d_obj, scene: Scene):
    """The model's hits of the rays ``o_obj + t d_obj`` as depth layers, nearest first: each (t, normal,
    winding normal, color or None, part) with t inf where a ray has no hit at that depth -- the
    candidates :mod:`tutor.accuracy.groundtruth` takes for an object, ``part`` as
    :func:`triangle_parts`."""
    from ..geometry import object_model

    model = object_model(obj)
    return mesh_candidates(scene, obj, model.mesh, triangle_parts(obj, model), modelview, perspective, o_obj, d_obj)


def mesh_candidates(scene: Scene, obj: Object, mesh, parts, modelview: np.ndarray, perspective: bool, o_obj, d_obj):
    """:func:`candidates` of any mesh (``parts``: per triangle, or None)."""
    prepared = _prepared(mesh, modelview, perspective)
    points, _ = meshcast.plane_points(meshcast.apply(modelview, o_obj), perspective)
    ray, t, tri, bu, bv = meshcast.hits(prepared, o_obj, d_obj, points)
    if len(ray) == 0:
        return
    idx = np.asarray(mesh.indices, dtype=np.int64)[tri]
    nor = np.asarray(mesh.normals, dtype=np.float64)
    pos = np.asarray(mesh.positions, dtype=np.float64)
    w0 = 1.0 - bu - bv
    normal = blend_normals(scene, obj, nor[idx[:, 0]], nor[idx[:, 1]], nor[idx[:, 2]], w0, bu, bv)
    winding = meshcast.cross3(pos[idx[:, 1]] - pos[idx[:, 0]], pos[idx[:, 2]] - pos[idx[:, 0]])
    color = None
    if mesh.colors is not None:
        col = np.asarray(mesh.colors, dtype=np.float64)
        color = w0[:, None] * col[idx[:, 0]] + bu[:, None] * col[idx[:, 1]] + bv[:, None] * col[idx[:, 2]]
    part = None if parts is None else parts[tri]
    n = len(o_obj)
    for sel, rays in meshcast.layers(n, ray, t):
        t_out = np.full(n, np.inf)
        n_out = np.zeros((n, 3))
        w_out = np.zeros((n, 3))
        t_out[rays], n_out[rays], w_out[rays] = t[sel], normal[sel], winding[sel]
        c_out = None
        if color is not None:
            c_out = np.zeros((n, 4))
            c_out[rays] = color[sel]
        if part is None:
            yield t_out, n_out, w_out, c_out
            continue
        p_out = np.full(n, -1, dtype=np.int64)
        p_out[rays] = part[sel]
        yield t_out, n_out, w_out, c_out, p_out


def shade_parts(scene: Scene, index: int, p_obj, n_obj, part, colors=None):
    """:func:`tutor.lighting.shade` of hits on an OBJ model, each with its part's material (``part`` as
    :func:`triangle_parts`): one :class:`tutor.lighting.Shading`-like result, its four colors filled."""
    from ..geometry import object_model

    obj = scene.objects[index]
    groups = object_model(obj).groups
    whole = shade(scene, index, p_obj, n_obj, colors=colors)
    front, back = whole.front.copy(), whole.back.copy()
    front2, back2 = whole.front_secondary.copy(), whole.back_secondary.copy()
    for k in np.unique(part[part >= 0]):
        at = part == k
        mat = groups[int(k)].material
        objs = list(scene.objects)
        objs[index] = dataclasses.replace(obj, material=mat, back_material=mat)
        s = shade(dataclasses.replace(scene, objects=tuple(objs)), index, p_obj[at], n_obj[at],
                  colors=None if colors is None else colors[at])
        front[at], back[at], front2[at], back2[at] = s.front, s.back, s.front_secondary, s.back_secondary
    return dataclasses.replace(whole, front=front, back=back, front_secondary=front2, back_secondary=back2)
