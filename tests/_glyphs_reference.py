"""A frozen copy of tutor.render.glyphs's glyph building as it was before it was vectorized
(commit ffa7a71): the reference that tests/test_world_glyphs.py holds the new
:func:`tutor.render.glyphs.glyph_geometry`, :func:`~tutor.render.glyphs.glyph_scene` and
:func:`~tutor.render.glyphs.world_camera` to, array for array and bit for bit.

Do not edit it to follow tutor/render/glyphs.py: it is the old behaviour, kept to compare with.
Only the camera and the public constants (pixel sizes, colors) come from tutor.render.glyphs.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from tutor.geometry import GeometryError, object_mesh
from tutor.lighting import transforms
from tutor.lighting.equation import light_eye
from tutor.render.glyphs import (ALL_GLYPHS, ARROW_PX, AXIS_COLORS, AXIS_PX, EYE_COLOR, FAR_COLOR, FRUSTUM_COLOR,
                                 LABEL_PX, NEAR_COLOR, SPOT_PX, STAR_PX, WORLD_AXIS_PX, WorldCamera)
from tutor.scene import Object, Scene


def scene_points(scene: Scene) -> np.ndarray:
    """World-space points the world view should show: objects, the eye, positional lights."""
    pts = [np.zeros(3)]
    for obj in scene.objects:
        pts.append(transforms.transform_matrix(obj.transform)[:3, 3])
    inv_view = np.linalg.inv(transforms.view_matrix(scene.camera))
    pts.append(inv_view[:3, 3])  # the eye
    for L in scene.lights:
        p_eye, _ = light_eye(scene, L)
        if p_eye[3] != 0.0:
            pts.append((inv_view @ p_eye)[:3] / ((inv_view @ p_eye)[3]))
    return np.array(pts)


def world_camera(scene: Scene) -> WorldCamera:
    """The scene's world view (``scene.world_view``): its yaw and pitch, about its center or the mean of
    :func:`scene_points` and the objects' bounding boxes, at its distance or far enough (2.6 radii) to
    see them all."""
    wv = scene.world_view
    pts = np.vstack([scene_points(scene), *(_object_box(o) for o in scene.objects)])
    center = np.asarray(wv.center, dtype=np.float64) if wv.center is not None else pts.mean(axis=0)
    radius = max(float(np.linalg.norm(pts - center, axis=1).max()), 1.0)
    distance = wv.distance if wv.distance is not None else radius * 2.6
    return WorldCamera(tuple(float(v) for v in center), float(distance), float(wv.yaw), float(wv.pitch))


def _visible(color) -> tuple[float, float, float, float]:
    c = np.clip(np.asarray(color[:3], dtype=np.float64), 0.0, 1.0)
    if c.max() < 0.25:  # a black light would be invisible on black
        c = np.array([0.45, 0.45, 0.45])
    return (float(c[0]), float(c[1]), float(c[2]), 1.0)


def _cross(a, b) -> np.ndarray:
    """a x b of two 3-vectors (np.cross costs ten times more for one pair)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _circle_basis(d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a = np.array([1.0, 0.0, 0.0]) if abs(d[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = _cross(d, a)
    u /= np.linalg.norm(u)
    return u, _cross(d, u)


# Stroke letters in a unit box (x right, y up): polylines.
_LETTERS = {
    "x": (((0.0, 0.0), (1.0, 1.0)), ((0.0, 1.0), (1.0, 0.0))),
    "y": (((0.0, 1.0), (0.5, 0.45)), ((1.0, 1.0), (0.15, -0.4))),
    "z": (((0.0, 1.0), (1.0, 1.0), (0.0, 0.0), (1.0, 0.0)),),
    "e": (((0.0, 0.5), (1.0, 0.5), (1.0, 0.75), (0.75, 1.0), (0.25, 1.0), (0.0, 0.75), (0.0, 0.25),
           (0.25, 0.0), (1.0, 0.0)),),
}


class PixelScale:
    """World lengths of screen pixels in the world view: ``at(p)`` is one pixel's length at the depth of
    ``p``; ``right``/``up`` are the world camera's screen axes in the world."""

    def __init__(self, cam: WorldCamera, size: tuple[int, int]) -> None:
        self.view = cam.view()
        self.right, self.up = self.view[0, :3].copy(), self.view[1, :3].copy()
        self.per_depth = 2.0 * math.tan(math.radians(cam.fovy) / 2.0) / max(int(size[1]), 1)
        self.near = max(cam.distance * 0.01, 1e-3)

    def at(self, p) -> float:
        depth = -float(self.view[2, :3] @ np.asarray(p, dtype=np.float64) + self.view[2, 3])
        return max(depth, self.near) * self.per_depth


class _Geometry:
    """Line segments, opaque triangles and translucent triangles, each as points and colors."""

    def __init__(self) -> None:
        self.lines: tuple[list, list] = ([], [])
        self.solid: tuple[list, list] = ([], [])
        self.clear: tuple[list, list] = ([], [])

    def add(self, a, b, color) -> None:
        self.lines[0].extend((a, b))
        self.lines[1].extend((color, color))

    def quad(self, corners, color) -> None:
        """Two triangles a-b-c, a-c-d (counter-clockwise as given), solid or translucent by alpha."""
        pts, cols = self.solid if color[3] >= 1.0 else self.clear
        a, b, c, d = corners
        pts.extend((a, b, c, a, c, d))
        cols.extend([color] * 6)

    def arrow(self, a, b, color, px: PixelScale) -> None:
        """A line a -> b with a head ARROW_PX long at b."""
        a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
        self.add(a, b, color)
        d = b - a
        n = np.linalg.norm(d)
        if n == 0.0:
            return
        d /= n
        u, v = _circle_basis(d)
        k = ARROW_PX * px.at(b)
        for w in (u, -u, v, -v):
            self.add(b, b - k * d + 0.45 * k * w, color)

    def label(self, text: str, at, color, px: PixelScale, offset=(4.0, 4.0)) -> None:
        """``text`` in stroke letters LABEL_PX high, facing the world camera, ``offset`` pixels
        right and up of the world point ``at``."""
        at = np.asarray(at, np.float64)
        k = px.at(at)
        h = LABEL_PX * k
        origin = at + offset[0] * k * px.right + offset[1] * k * px.up
        for i, ch in enumerate(text):
            base = origin + i * 0.9 * h * px.right
            for line in _LETTERS[ch]:
                pts = [base + 0.6 * h * x * px.right + 0.7 * h * y * px.up for x, y in line]
                for p, q in zip(pts[:-1], pts[1:]):
                    self.add(p, q, color)

    def arrays(self) -> tuple[np.ndarray, ...]:
        out = []
        for pts, cols in (self.lines, self.solid, self.clear):
            out.append(np.asarray(pts, np.float32).reshape(-1, 3))
            out.append(np.asarray(cols, np.float32).reshape(-1, 4))
        return tuple(out)


def glyph_scene(inputs: tuple) -> Scene:
    """:func:`glyph_inputs` as a scene of its own, everything else at its default."""
    size, camera, lights, objects = inputs
    return Scene(size=size, camera=camera, lights=lights,
                 objects=tuple(Object(shape=s, args=a, transform=t, vertices=v) for s, a, t, v in objects))


def glyph_geometry(scene: Scene, cam: WorldCamera, size: tuple[int, int],
                   show: frozenset = ALL_GLYPHS) -> tuple[np.ndarray, ...]:
    """The glyphs of ``show`` for the world camera ``cam`` and a view of ``size`` pixels:
    (line points (2K, 3), line colors (2K, 4), solid triangle points (3M, 3), their colors,
    translucent triangle points (3N, 3), their colors), float32, world coordinates."""
    out = _Geometry()
    px = PixelScale(cam, size)
    if "world_axes" in show:
        for axis, color in enumerate(AXIS_COLORS):
            e = np.zeros(3)
            e[axis] = WORLD_AXIS_PX * px.at(np.zeros(3))
            out.add(np.zeros(3), e, color)
    inv_view = np.linalg.inv(transforms.view_matrix(scene.camera))
    for L in scene.lights:
        _light_glyphs(out, scene, L, inv_view, cam.distance / 2.6, px, show)
    _eye_glyphs(out, scene, inv_view, px, show)
    return out.arrays()


def _light_glyphs(out: _Geometry, scene: Scene, L, inv_view: np.ndarray, s: float, px: PixelScale, show) -> None:
    """One light: its marker or incoming ray and spot cone (world scale ``s``, where
    tutor.app.glyph_drag finds them), its line to the origin and its spot direction."""
    color = _visible(L.diffuse) if L.enabled else (0.3, 0.3, 0.3, 1.0)
    p_eye, s_eye = light_eye(scene, L)
    p_w = inv_view @ p_eye
    s_w = inv_view[:3, :3] @ s_eye
    if p_w[3] == 0.0:
        d = p_w[:3] / (np.linalg.norm(p_w[:3]) or 1.0)  # towards the light
        if "light_lines" in show:
            out.add(np.zeros(3), d * 1.4 * s, color)
        if "lights" in show:
            out.arrow(d * 1.4 * s, d * 0.5 * s, color, px)
        return
    p = p_w[:3] / p_w[3]
    if "light_lines" in show:
        out.add(p, np.zeros(3), color)
    if "lights" in show:
        r = STAR_PX * px.at(p)
        for axis in np.eye(3):
            out.add(p - r * axis, p + r * axis, color)
        for diag in ((1, 1, 1), (1, -1, 1), (-1, 1, 1), (1, 1, -1)):
            dv = np.asarray(diag, float) / math.sqrt(3.0)
            out.add(p - 0.7 * r * dv, p + 0.7 * r * dv, color)
    n = np.linalg.norm(s_w)
    if n == 0.0:
        return
    d = s_w / n
    if "spot_direction" in show:
        c = color if L.spot else tuple(0.5 * x for x in color[:3]) + (1.0,)
        out.arrow(p, p + d * SPOT_PX * px.at(p), c, px)
    if "lights" in show and L.spot:
        _spot_cone(out, p, d, L.spot_cutoff, 0.8 * s, color)


def _spot_cone(out: _Geometry, p, d, cutoff: float, length: float, color) -> None:
    u, v = _circle_basis(d)
    ang = math.radians(min(cutoff, 89.0))
    radius = min(length * math.tan(ang) if cutoff < 90 else length * 4.0, 4.0 * length)
    base = p + d * length
    ring = [base + radius * (math.cos(t) * u + math.sin(t) * v) for t in np.linspace(0, 2 * math.pi, 25)]
    for a, b in zip(ring[:-1], ring[1:]):
        out.add(a, b, color)
    for a in ring[:-1:3]:
        out.add(p, a, color)


@functools.lru_cache(maxsize=64)
def _object_box(obj) -> np.ndarray:
    """The 8 corners of the object's bounding box in the world (none for a shape that builds no mesh)."""
    try:
        if obj.shape == "triangles":
            pos = np.asarray(obj.vertices, dtype=np.float64).reshape(-1, 3)
        else:
            pos = object_mesh(obj).positions
    except (GeometryError, ValueError, TypeError):
        return np.zeros((0, 3))
    if not len(pos):
        return np.zeros((0, 3))
    lo, hi = pos.min(axis=0), pos.max(axis=0)
    box = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    world = box @ transforms.transform_matrix(obj.transform).T
    return world[:, :3] / world[:, 3:]


def frustum_corners(scene: Scene, inv_view: np.ndarray) -> dict[tuple[float, float, float], np.ndarray]:
    """The view frustum's corners in the world by NDC corner (x, y, z = -1 near, 1 far); where the far
    plane is deeper than a little past the scene (1.1 times the deepest point of the scene and its
    objects' boxes in front of the eye), the far corners are pulled in along the frustum's edges to
    that depth."""
    w, h = scene.size
    inv = inv_view @ np.linalg.inv(transforms.projection(scene.camera, w, h))
    back = np.linalg.inv(inv_view)[2]  # eye-space z of a world point: back[:3] @ p + back[3]

    def depth(p) -> float:
        return -float(back[:3] @ p + back[3])

    pts = np.vstack([scene_points(scene), *(_object_box(o) for o in scene.objects)])
    reach = float((-(pts @ back[:3] + back[3])).max()) * 1.1  # the deepest point in front of the eye
    corners = {}
    for xn in (-1.0, 1.0):
        for yn in (-1.0, 1.0):
            for zn in (-1.0, 1.0):
                c = inv @ np.array([xn, yn, zn, 1.0])
                corners[(xn, yn, zn)] = c[:3] / c[3]
            a, b = corners[(xn, yn, -1.0)], corners[(xn, yn, 1.0)]
            da, db = depth(a), depth(b)
            if db > reach and db > da:
                corners[(xn, yn, 1.0)] = a + max((reach - da) / (db - da), 0.0) * (b - a)
    return corners


def _eye_glyphs(out: _Geometry, scene: Scene, inv_view: np.ndarray, px: PixelScale, show) -> None:
    """The frustum with its near and far planes, the eye vector e and the eye frame's axes."""
    corners = frustum_corners(scene, inv_view)
    rings = {zn: [corners[(-1.0, -1.0, zn)], corners[(1.0, -1.0, zn)], corners[(1.0, 1.0, zn)],
                  corners[(-1.0, 1.0, zn)]] for zn in (-1.0, 1.0)}
    if "far_plane" in show:
        out.quad(rings[1.0], FAR_COLOR)  # counter-clockwise seen from the eye
    if "near_plane" in show:
        out.quad(rings[-1.0], NEAR_COLOR)
    if "frustum" in show:
        for ring in rings.values():
            for k in range(4):
                out.add(ring[k], ring[(k + 1) % 4], FRUSTUM_COLOR)
        for k in range(4):
            out.add(rings[-1.0][k], rings[1.0][k], FRUSTUM_COLOR)
    eye = inv_view[:3, 3]
    if "eye_vector" in show:
        la = scene.camera.look_at
        center = np.asarray(la.center if la is not None else (0.0, 0.0, -1.0), dtype=np.float64)
        out.arrow(center, eye, EYE_COLOR, px)
        out.label("e", center + 0.85 * (eye - center), EYE_COLOR, px)
    if "eye_axes" in show:
        k = AXIS_PX * px.at(eye)
        for axis, (name, color) in enumerate(zip("xyz", AXIS_COLORS)):
            tip = eye + inv_view[:3, axis] * k
            out.arrow(eye, tip, color, px)
            out.label(name, tip, color, px, offset=(2.0, 2.0))
