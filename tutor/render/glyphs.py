"""The world view's camera and glyphs: Nate's teaching picture, as world-space geometry (numpy and pyrr, no GL).

The glyphs (:data:`GLYPHS`, each one can be turned off):

- ``lights``: a directional light is a ray coming in from afar, a positional
  light a star-shaped marker, a spot light its cone at the cutoff angle, each
  in its light's diffuse color;
- ``light_lines``: a line from each light to the origin, in its diffuse color;
- ``spot_direction``: an arrow along each positional light's GL_SPOT_DIRECTION
  (dimmed while the cutoff is 180, no spot);
- ``eye_vector``: the line from the look-at center to the eye, labelled ``e``;
- ``eye_axes``: the eye frame's x, y and z axes at the eye, labelled;
- ``frustum``: the view frustum's edges; ``near_plane``: the near plane,
  translucent; ``far_plane``: the far plane, solid (seen from the eye's side
  only, so it never hides the scene from behind);
- ``world_axes``: the world's red x, green y and blue z at the origin.

Markers, arrowheads, axes and labels are sized in screen pixels (see
:class:`PixelScale`), so they read the same at any distance and view size.
:func:`world_camera` frames all of it with a :class:`WorldCamera`, an orbit
about the scene; by default a side view, as Nate's, or the scene's
``[world_view]``.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, replace

import numpy as np
from pyrr import quaternion

from ..geometry import GeometryError, object_mesh
from ..lighting import transforms
from ..lighting.equation import light_eye
from ..scene import Camera, Object, Scene
from ..scene.fields import N_


@dataclass(frozen=True)
class WorldCamera:
    """The outside camera of the world view: an orbit about ``center``.

    The camera sits ``distance`` from ``center`` along +z turned by its
    :meth:`orientation` (``pitch`` above the horizon, then ``yaw`` about +y), and
    looks at ``center`` with the world's +y up.
    """

    center: tuple[float, float, float]
    distance: float
    yaw: float = 90.0  # degrees about +y: 90 looks from +x, a side view of the eye looking down -z
    pitch: float = 0.0  # degrees above the horizon
    fovy: float = 45.0

    def orientation(self) -> np.ndarray:
        """The orbit as a pyrr quaternion: ``pitch`` up about x, then ``yaw`` about y."""
        return quaternion.cross(quaternion.create_from_y_rotation(math.radians(self.yaw)),
                                quaternion.create_from_x_rotation(-math.radians(self.pitch)))

    def orbited(self, yaw: float, pitch: float) -> "WorldCamera":
        """This camera turned ``yaw`` degrees about +y and ``pitch`` up, the pitch held within
        -89..89 so the orbit never passes over a pole (the world's up stays up)."""
        return replace(self, yaw=self.yaw + yaw, pitch=max(-89.0, min(89.0, self.pitch + pitch)))

    def eye(self) -> np.ndarray:
        """``center`` plus ``distance`` along +z turned by :meth:`orientation`."""
        d = quaternion.apply_to_vector(self.orientation(), np.array([0.0, 0.0, 1.0]))
        return np.asarray(self.center) + self.distance * d

    def view(self) -> np.ndarray:
        return _orbit_view(self)

    def projection(self, width: int, height: int) -> np.ndarray:
        near = max(self.distance * 0.01, 1e-3)
        return transforms.perspective(self.fovy, width / height, near, self.distance * 20.0)


@transforms.frozen_cache
def _orbit_view(cam: WorldCamera) -> np.ndarray:
    """The world camera's viewing matrix (cached, read-only): its rows are the camera's right, up and
    back axes in the world (x, y and z turned by the orbit), after moving the eye to the origin."""
    q = cam.orientation()
    m = np.eye(4)
    for row, axis in enumerate(np.eye(3)):
        m[row, :3] = quaternion.apply_to_vector(q, axis)
    return m @ transforms.translate(*(-cam.eye()))


def _remember_last(fn):
    """Cache ``fn``'s last result, by its arguments' equality: a drag rebuilds the scene every frame
    from the same parts, which compare in no time (identical objects) but hash slowly (nothing keeps
    the hash of a tuple or a dataclass)."""
    last: list = []

    @functools.wraps(fn)
    def wrapper(*args):
        if not last or last[0] != args:
            last[:] = [args, fn(*args)]
        return last[1]

    return wrapper


@_remember_last
def _inv_view(camera: Camera) -> np.ndarray:
    """The inverse of the scene's viewing matrix (cached, read-only): eye space to the world."""
    m = np.linalg.inv(transforms.view_matrix(camera))
    m.flags.writeable = False
    return m


@_remember_last
def _object_points(objects: tuple[Object, ...], camera: Camera) -> tuple[np.ndarray, np.ndarray]:
    """The origin, each object's origin and the eye, (K + 2, 3); the corners of the objects' bounding
    boxes, (8M, 3) (cached, read-only)."""
    head = np.array([np.zeros(3), *(transforms.transform_matrix(o.transform)[:3, 3] for o in objects),
                     _inv_view(camera)[:3, 3]])
    boxes = np.concatenate([_object_box(o) for o in objects]) if objects else np.zeros((0, 3))
    head.flags.writeable = boxes.flags.writeable = False
    return head, boxes


def _light_world(scene: Scene, L, inv_view: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """A light's homogeneous world position (4,), its spot direction in the world (3,) and, for a
    positional light, the point it is at (3,) (None for a directional light)."""
    p_eye, s_eye = light_eye(scene, L)
    p_w = inv_view @ p_eye
    return p_w, inv_view[:3, :3] @ s_eye, p_w[:3] / p_w[3] if p_eye[3] != 0.0 else None


def _shown_points(scene: Scene, light_points: list[np.ndarray]) -> np.ndarray:
    """:func:`scene_points` given the points of the scene's positional lights (:func:`_light_points`,
    which :func:`glyph_geometry` has found already)."""
    head, boxes = _object_points(scene.objects, scene.camera)
    return np.concatenate((head, np.reshape(light_points, (-1, 3)), boxes))


def _light_points(scene: Scene) -> list[np.ndarray]:
    """The points of the scene's positional lights in the world (see :func:`_light_world`)."""
    inv_view = _inv_view(scene.camera)
    points = [_light_world(scene, L, inv_view)[2] for L in scene.lights]
    return [p for p in points if p is not None]


def scene_points(scene: Scene) -> np.ndarray:
    """World-space points the world view should show, (N, 3): the origin, each object's origin, the eye,
    the positional lights, then the corners of the objects' bounding boxes."""
    return _shown_points(scene, _light_points(scene))


def world_camera(scene: Scene) -> WorldCamera:
    """The scene's world view (``scene.world_view``): its yaw and pitch, about its center or the mean of
    :func:`scene_points`, at its distance or far enough (2.6 radii) to see them all."""
    wv = scene.world_view
    pts = scene_points(scene)
    center = np.asarray(wv.center, dtype=np.float64) if wv.center is not None else pts.mean(axis=0)
    radius = max(float(np.linalg.norm(pts - center, axis=1).max()), 1.0)
    distance = wv.distance if wv.distance is not None else radius * 2.6
    return WorldCamera(tuple(float(v) for v in center), float(distance), float(wv.yaw), float(wv.pitch))


def _visible(color) -> tuple[float, float, float, float]:
    """A light's color as drawn: clipped to 0..1 (as np.clip, which keeps -0.0 and NaN), and gray where
    every channel is darker than 0.25 (a black light would be invisible on black)."""
    c = [0.0 if x < 0.0 else 1.0 if x > 1.0 else float(x) for x in color[:3]]
    if all(x < 0.25 for x in c):
        c = [0.45, 0.45, 0.45]
    return (c[0], c[1], c[2], 1.0)


def _length(v) -> float:
    """|v| of a 3-vector, with np.linalg.norm's dot product (BLAS's, which may fuse its multiply-adds:
    a sum of squares in Python can differ in the last bit)."""
    a = np.array(v, np.float64)
    return math.sqrt(a.dot(a))


def _cross(a, b) -> list[float]:
    """a x b of two 3-vectors of Python floats (numpy costs more for one pair, with the same arithmetic)."""
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _circle_basis(d) -> tuple[list[float], list[float]]:
    """Two unit vectors u and v = d x u across the unit vector ``d``, as Python floats: u is d x (the x
    axis, or the y axis where d is within 26 degrees of the x axis), made unit length."""
    c = _cross(d, (1.0, 0.0, 0.0) if abs(d[0]) < 0.9 else (0.0, 1.0, 0.0))
    n = _length(c)
    u = [x / n for x in c]
    return u, _cross(d, u)


# name -> what the world view's menu calls it
GLYPHS: dict[str, str] = {
    "lights": N_("lights (marker, incoming ray, spot cone)"),
    "light_lines": N_("line from each light to the origin"),
    "spot_direction": N_("spot direction"),
    "eye_vector": N_("eye vector e"),
    "eye_axes": N_("eye-frame axes x, y, z"),
    "frustum": N_("view frustum"),
    "near_plane": N_("near plane (translucent)"),
    "far_plane": N_("far plane (solid)"),
    "world_axes": N_("world axes"),
}
ALL_GLYPHS = frozenset(GLYPHS)
_FRUSTUM_GLYPHS = frozenset({"frustum", "near_plane", "far_plane"})

# Sizes in screen pixels.
STAR_PX, ARROW_PX, AXIS_PX, WORLD_AXIS_PX, SPOT_PX, LABEL_PX = 9.0, 9.0, 42.0, 56.0, 64.0, 11.0
EYE_COLOR = (1.0, 1.0, 1.0, 1.0)
FRUSTUM_COLOR = (0.45, 0.85, 0.45, 1.0)
NEAR_COLOR = (0.35, 0.45, 1.0, 0.35)
FAR_COLOR = (0.32, 0.32, 0.34, 1.0)
AXIS_COLORS = ((1.0, 0.25, 0.25, 1.0), (0.3, 1.0, 0.3, 1.0), (0.35, 0.55, 1.0, 1.0))

# Stroke letters in a unit box (x right, y up): polylines.
_LETTERS = {
    "x": (((0.0, 0.0), (1.0, 1.0)), ((0.0, 1.0), (1.0, 0.0))),
    "y": (((0.0, 1.0), (0.5, 0.45)), ((1.0, 1.0), (0.15, -0.4))),
    "z": (((0.0, 1.0), (1.0, 1.0), (0.0, 0.0), (1.0, 0.0)),),
    "e": (((0.0, 0.5), (1.0, 0.5), (1.0, 0.75), (0.75, 1.0), (0.25, 1.0), (0.0, 0.75), (0.0, 0.25),
           (0.25, 0.0), (1.0, 0.0)),),
}
# Each letter's strokes as segment ends in pairs: their x (K, 1) and y (K, 1).
_LETTER_ENDS = {ch: tuple(np.array([end[i] for line in lines for ends in zip(line[:-1], line[1:]) for end in ends])
                          [:, None] for i in (0, 1))
                for ch, lines in _LETTERS.items()}
# A star marker's strokes: the three axes, then four diagonals 0.7 as long.
_STAR_DIRS = np.vstack([np.eye(3), np.array([(1, 1, 1), (1, -1, 1), (-1, 1, 1), (1, 1, -1)], float) / math.sqrt(3.0)])
_STAR_LENGTHS = np.array([1.0, 1.0, 1.0, 0.7, 0.7, 0.7, 0.7])[:, None]
# A spot cone's rim: 24 segments around, 25 points; math.cos and math.sin (numpy's may differ in the last bit).
_RIM_ANGLES = np.linspace(0, 2 * math.pi, 25)
_RIM_COS = np.array([math.cos(t) for t in _RIM_ANGLES])[:, None]
_RIM_SIN = np.array([math.sin(t) for t in _RIM_ANGLES])[:, None]
# The frustum's 12 edges as indices into its corners (near ring, then far ring): the two rings, then near to far.
_FRUSTUM_EDGES = np.array([0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7])
_RING_NDC = ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0))  # counter-clockwise seen from the eye
_QUAD = np.array([0, 1, 2, 0, 2, 3])


class PixelScale:
    """World lengths of screen pixels in the world view: ``at(p)`` is one pixel's length at the depth of
    ``p``; ``right``/``up`` are the world camera's screen axes in the world."""

    def __init__(self, cam: WorldCamera, size: tuple[int, int]) -> None:
        self.view = cam.view()
        self.right, self.up = self.view[0, :3].copy(), self.view[1, :3].copy()
        self.per_depth = 2.0 * math.tan(math.radians(cam.fovy) / 2.0) / max(int(size[1]), 1)
        self.near = max(cam.distance * 0.01, 1e-3)
        self._back, self._back_w = self.view[2, :3], float(self.view[2, 3])

    def at(self, p) -> float:
        depth = -(float(self._back.dot(np.asarray(p, dtype=np.float64))) + self._back_w)
        return max(depth, self.near) * self.per_depth


def _pairs(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Segments a[i]-b[i] as their ends in pairs, (2K, 3); ``a`` or ``b`` may be one point for all."""
    out = np.empty((2 * len(a if a.ndim == 2 else b), 3))
    out[0::2], out[1::2] = a, b
    return out


class _Geometry:
    """Line segments (their ends in pairs), opaque triangles and translucent triangles, each a list of
    float64 point arrays and a list of their colors."""

    def __init__(self) -> None:
        self.lines: tuple[list, list] = ([], [])
        self.solid: tuple[list, list] = ([], [])
        self.clear: tuple[list, list] = ([], [])

    def segments(self, ends, color) -> None:
        """Line segments ends[0]-ends[1], ends[2]-ends[3], ... in one color."""
        self.lines[0].append(np.asarray(ends, np.float64))
        self.lines[1].append(color)

    def add(self, a, b, color) -> None:
        self.segments((a, b), color)

    def extend(self, lines: tuple[list, list]) -> None:
        """Another geometry's line segments (its ``lines``), after these."""
        self.lines[0].extend(lines[0])
        self.lines[1].extend(lines[1])

    def quad(self, corners: np.ndarray, color) -> None:
        """Two triangles a-b-c, a-c-d (counter-clockwise as given), solid or translucent by alpha."""
        pts, cols = self.solid if color[3] >= 1.0 else self.clear
        pts.append(corners[_QUAD])
        cols.append(color)

    def arrow(self, a, b, color, px: PixelScale) -> None:
        """A line a -> b with a head ARROW_PX long at b: four strokes back from b, out along u, -u, v
        and -v of :func:`_circle_basis` (in Python floats, where numpy would cost more for so few)."""
        a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
        d = b - a
        n = math.sqrt(d.dot(d))  # np.linalg.norm's dot product
        if n == 0.0:
            self.add(a, b, color)
            return
        d = (d / n).tolist()
        (u0, u1, u2), (v0, v1, v2) = _circle_basis(d)
        k = ARROW_PX * px.at(b)
        c = 0.45 * k
        tip = b.tolist()
        x, y, z = (q - k * e for q, e in zip(tip, d))  # back from the tip along the arrow
        # the line a-b, then a stroke from the tip to each of the four ends
        self.segments(np.array([*a.tolist(), *tip,
                                *tip, x + c * u0, y + c * u1, z + c * u2, *tip, x + c * -u0, y + c * -u1, z + c * -u2,
                                *tip, x + c * v0, y + c * v1, z + c * v2, *tip, x + c * -v0, y + c * -v1, z + c * -v2,
                                ]).reshape(10, 3), color)

    def label(self, text: str, at, color, px: PixelScale, offset=(4.0, 4.0)) -> None:
        """``text`` in stroke letters LABEL_PX high, facing the world camera, ``offset`` pixels
        right and up of the world point ``at``."""
        at = np.asarray(at, np.float64)
        k = px.at(at)
        h = LABEL_PX * k
        origin = at + offset[0] * k * px.right + offset[1] * k * px.up
        for i, ch in enumerate(text):
            base = origin + i * 0.9 * h * px.right
            x, y = _LETTER_ENDS[ch]
            self.segments(base + 0.6 * h * x * px.right + 0.7 * h * y * px.up, color)

    def arrays(self) -> tuple[np.ndarray, ...]:
        out = []
        for pts, cols in (self.lines, self.solid, self.clear):
            if not pts:
                out += [np.zeros((0, 3), np.float32), np.zeros((0, 4), np.float32)]
                continue
            out.append(np.concatenate(pts).astype(np.float32))
            out.append(np.repeat(np.array(cols, np.float32), [len(p) for p in pts], axis=0))
        return tuple(out)


def glyph_inputs(scene: Scene) -> tuple:
    """The part of ``scene`` the glyphs show: (window size, camera, lights, each object's shape,
    arguments, transforms and vertices: its box sets how deep the far plane is drawn).  The
    renderer caches the glyphs by it and draws them from :func:`glyph_scene` of it, so the key is
    all that :func:`glyph_geometry` is given (a drag of a material number leaves the glyphs as they were)."""
    return (scene.size, scene.camera, scene.lights,
            tuple((o.shape, o.args, o.transform, o.vertices) for o in scene.objects))


def glyph_scene(inputs: tuple) -> Scene:
    """:func:`glyph_inputs` as a scene of its own, everything else at its default."""
    size, camera, lights, objects = inputs
    return Scene(size=size, camera=camera, lights=lights, objects=_glyph_objects(objects))


@_remember_last
def _glyph_objects(objects: tuple) -> tuple[Object, ...]:
    """:func:`glyph_inputs`' objects as objects (the same ones again while a drag leaves them as they were)."""
    return tuple(Object(shape=s, args=a, transform=t, vertices=v) for s, a, t, v in objects)


def glyph_geometry(scene: Scene, cam: WorldCamera, size: tuple[int, int],
                   show: frozenset = ALL_GLYPHS) -> tuple[np.ndarray, ...]:
    """The glyphs of ``show`` for the world camera ``cam`` and a view of ``size`` pixels:
    (line points (2K, 3), line colors (2K, 4), solid triangle points (3M, 3), their colors,
    translucent triangle points (3N, 3), their colors), float32, world coordinates.

    What does not change while a light is dragged (the world axes, the eye vector and axes, the
    frustum before its far plane is pulled in, the objects' points) is kept from the last call."""
    out = _Geometry()
    if "world_axes" in show:
        out.extend(_world_axes(cam, tuple(size)))
    px = PixelScale(cam, size)
    inv_view = _inv_view(scene.camera)
    light_points = []
    for L in scene.lights:
        p_w, s_w, shown = _light_world(scene, L, inv_view)
        _light_glyphs(out, L, p_w, s_w, cam.distance / 2.6, px, show)
        if shown is not None:
            light_points.append(shown)
    _frustum_glyphs(out, scene, light_points, show)
    out.extend(_eye_frame(scene.camera, cam, tuple(size), "eye_vector" in show, "eye_axes" in show))
    return out.arrays()


@_remember_last
def _world_axes(cam: WorldCamera, size: tuple[int, int]) -> tuple[list, list]:
    """The world's x, y and z axes at the origin, WORLD_AXIS_PX long: :class:`_Geometry` lines (cached:
    a drag of a light leaves them as they were)."""
    out = _Geometry()
    tips = np.zeros((3, 3))
    np.fill_diagonal(tips, WORLD_AXIS_PX * PixelScale(cam, size).at(np.zeros(3)))
    for tip, color in zip(tips, AXIS_COLORS):
        out.add(np.zeros(3), tip, color)
    return out.lines


def _light_glyphs(out: _Geometry, L, p_w: np.ndarray, s_w: np.ndarray, s: float, px: PixelScale, show) -> None:
    """One light (at ``p_w``, its spot direction ``s_w``, in the world): its marker or incoming ray and
    spot cone (world scale ``s``, where tutor.app.glyph_drag finds them), its line to the origin and
    its spot direction."""
    color = _visible(L.diffuse) if L.enabled else (0.3, 0.3, 0.3, 1.0)
    if p_w[3] == 0.0:
        q = p_w[:3]
        d = q / (math.sqrt(q.dot(q)) or 1.0)  # towards the light (np.linalg.norm's dot product)
        if "light_lines" in show:
            out.add(np.zeros(3), d * 1.4 * s, color)
        if "lights" in show:
            out.arrow(d * 1.4 * s, d * 0.5 * s, color, px)
        return
    p = p_w[:3] / p_w[3]
    if "light_lines" in show:
        out.add(p, np.zeros(3), color)
    pixel = px.at(p)
    if "lights" in show:
        offsets = STAR_PX * pixel * _STAR_LENGTHS * _STAR_DIRS
        out.segments(_pairs(p - offsets, p + offsets), color)
    n = math.sqrt(s_w.dot(s_w))  # np.linalg.norm's dot product
    if n == 0.0:
        return
    d = s_w / n
    if "spot_direction" in show:
        c = color if L.spot else tuple(0.5 * x for x in color[:3]) + (1.0,)
        out.arrow(p, p + d * SPOT_PX * pixel, c, px)
    if "lights" in show and L.spot:
        _spot_cone(out, p, d, L.spot_cutoff, 0.8 * s, color)


def _spot_cone(out: _Geometry, p, d, cutoff: float, length: float, color) -> None:
    """A spot light's cone at its cutoff angle: a rim of 24 segments ``length`` along ``d`` from ``p``,
    and every third of its points joined to ``p``."""
    u, v = (np.array(w) for w in _circle_basis(d.tolist()))
    ang = math.radians(min(cutoff, 89.0))
    radius = min(length * math.tan(ang) if cutoff < 90 else length * 4.0, 4.0 * length)
    base = p + d * length
    rim = base + radius * (_RIM_COS * u + _RIM_SIN * v)
    out.segments(np.concatenate((_pairs(rim[:-1], rim[1:]), _pairs(p, rim[:-1:3]))), color)


@functools.lru_cache(maxsize=64)
def _object_box(obj) -> np.ndarray:
    """The 8 corners of the object's bounding box in the world (none for a shape that builds no mesh)."""
    try:
        if obj.shape in ("triangles", "lines"):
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


@_remember_last
def _whole_frustum(camera: Camera, size: tuple[int, int]) -> tuple[np.ndarray, tuple[float, ...], np.ndarray]:
    """The view frustum as the projection leaves it: its 8 corners in the world, (8, 3), the near ring
    then the far ring (each as :data:`_RING_NDC`); their depths in front of the eye; and ``back``, the
    z row of the inverse of :func:`_inv_view` (a world point's eye-space z is ``back[:3] @ p + back[3]``)."""
    inv_view = _inv_view(camera)
    inv = inv_view @ np.linalg.inv(transforms.projection(camera, *size))
    back = np.linalg.inv(inv_view)[2]
    corners = np.empty((8, 3))
    for i, (zn, (xn, yn)) in enumerate((zn, xy) for zn in (-1.0, 1.0) for xy in _RING_NDC):
        c = inv @ np.array([xn, yn, zn, 1.0])
        corners[i] = c[:3] / c[3]
    corners.flags.writeable = back.flags.writeable = False
    return corners, tuple(-float(back[:3] @ c + back[3]) for c in corners), back


def _frustum(scene: Scene, light_points: list[np.ndarray]) -> np.ndarray:
    """The view frustum's corners in the world, (8, 3), as :func:`_whole_frustum`; where the far plane
    is deeper than a little past the scene (1.1 times the deepest point of :func:`_shown_points` in
    front of the eye), the far corners pulled in along the frustum's edges to that depth."""
    whole, depth, back = _whole_frustum(scene.camera, scene.size)
    pts = _shown_points(scene, light_points)
    reach = float((-(pts @ back[:3] + back[3])).max()) * 1.1  # the deepest point in front of the eye
    corners = whole.copy()
    for k in range(4):
        a, b = whole[k], whole[k + 4]
        da, db = depth[k], depth[k + 4]
        if db > reach and db > da:
            corners[k + 4] = a + max((reach - da) / (db - da), 0.0) * (b - a)
    return corners


def frustum_corners(scene: Scene) -> dict[tuple[float, float, float], np.ndarray]:
    """The view frustum's corners in the world (see :func:`_frustum`) by NDC corner (x, y, z = -1 near,
    1 far)."""
    corners = _frustum(scene, _light_points(scene))
    return {(xn, yn, zn): corners[4 * (zn > 0) + _RING_NDC.index((xn, yn))]
            for xn in (-1.0, 1.0) for yn in (-1.0, 1.0) for zn in (-1.0, 1.0)}


def _frustum_glyphs(out: _Geometry, scene: Scene, light_points: list[np.ndarray], show) -> None:
    """The frustum's edges, its near plane and its far plane (see :func:`_frustum`)."""
    if _FRUSTUM_GLYPHS.isdisjoint(show):
        return
    corners = _frustum(scene, light_points)
    if "far_plane" in show:
        out.quad(corners[4:], FAR_COLOR)  # counter-clockwise seen from the eye
    if "near_plane" in show:
        out.quad(corners[:4], NEAR_COLOR)
    if "frustum" in show:
        out.segments(corners[_FRUSTUM_EDGES], FRUSTUM_COLOR)


@_remember_last
def _eye_frame(camera: Camera, cam: WorldCamera, size: tuple[int, int], vector: bool, axes: bool) -> tuple[list, list]:
    """The eye ``vector`` e and the eye frame's ``axes``, labelled: :class:`_Geometry` lines (cached: a
    drag of a light leaves them as they were)."""
    out = _Geometry()
    px = PixelScale(cam, size)
    inv_view = _inv_view(camera)
    eye = inv_view[:3, 3]
    if vector:
        la = camera.look_at
        center = np.asarray(la.center if la is not None else (0.0, 0.0, -1.0), dtype=np.float64)
        out.arrow(center, eye, EYE_COLOR, px)
        out.label("e", center + 0.85 * (eye - center), EYE_COLOR, px)
    if axes:
        k = AXIS_PX * px.at(eye)
        for axis, (name, color) in enumerate(zip("xyz", AXIS_COLORS)):
            tip = eye + inv_view[:3, axis] * k
            out.arrow(eye, tip, color, px)
            out.label(name, tip, color, px, offset=(2.0, 2.0))
    return out.lines
