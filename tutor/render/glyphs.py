"""The world view's camera and glyphs, the glyphs as line segments in world coordinates (numpy and pyrr, no GL).

A directional light is a ray coming in from afar, a positional light a
star-shaped marker, a spot light its cone at the cutoff angle, each in its
light's diffuse color; the eye is a small camera with its view frustum; the
axes are red x, green y, blue z.  :func:`world_camera` frames all of it
with a :class:`WorldCamera`, an orbit about the scene.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from pyrr import quaternion

from ..lighting import transforms
from ..lighting.equation import light_eye
from ..scene import Object, Scene


@dataclass(frozen=True)
class WorldCamera:
    """The outside camera of the world view: an orbit about ``center``.

    The camera sits ``distance`` from ``center`` along +z turned by its
    :meth:`orientation` (``pitch`` above the horizon, then ``yaw`` about +y), and
    looks at ``center`` with the world's +y up.
    """

    center: tuple[float, float, float]
    distance: float
    yaw: float = 35.0  # degrees about +y
    pitch: float = 25.0  # degrees above the horizon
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
    """The default orbit: about the mean of :func:`scene_points`, far enough (2.6 radii) to see them all."""
    pts = scene_points(scene)
    center = pts.mean(axis=0)
    radius = max(float(np.linalg.norm(pts - center, axis=1).max()), 1.0)
    return WorldCamera(tuple(center), radius * 2.6)


def _visible(color) -> tuple[float, float, float, float]:
    c = np.clip(np.asarray(color[:3], dtype=np.float64), 0.0, 1.0)
    if c.max() < 0.25:  # a black light would be invisible on black
        c = np.array([0.45, 0.45, 0.45])
    return (float(c[0]), float(c[1]), float(c[2]), 1.0)


def _circle_basis(d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a = np.array([1.0, 0.0, 0.0]) if abs(d[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(d, a)
    u /= np.linalg.norm(u)
    return u, np.cross(d, u)


class _Lines:
    def __init__(self) -> None:
        self.pts: list = []
        self.cols: list = []

    def add(self, a, b, color) -> None:
        self.pts += [a, b]
        self.cols += [color, color]

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        if not self.pts:
            return np.zeros((0, 3), np.float32), np.zeros((0, 4), np.float32)
        return np.asarray(self.pts, np.float32), np.asarray(self.cols, np.float32)


def glyph_inputs(scene: Scene) -> tuple:
    """The part of ``scene`` the glyphs show: (window size, camera, lights, the
    objects' transforms).  The renderer caches the glyphs by it and draws them
    from :func:`glyph_scene` of it, so the key is all that :func:`glyph_lines`
    is given (a drag of a material number leaves the glyphs as they were)."""
    return scene.size, scene.camera, scene.lights, tuple(o.transform for o in scene.objects)


def glyph_scene(inputs: tuple) -> Scene:
    """:func:`glyph_inputs` as a scene of its own, everything else at its default."""
    size, camera, lights, steps = inputs
    return Scene(size=size, camera=camera, lights=lights, objects=tuple(Object(transform=t) for t in steps))


def glyph_lines(scene: Scene, size: float) -> tuple[np.ndarray, np.ndarray]:
    """(positions (2K, 3), colors (2K, 4)) float32: K line segments in world space.

    ``size`` scales the glyphs (the world camera's distance / 2.6 is a good one).
    """
    out = _Lines()
    s = size
    # axes
    for axis, color in ((0, (1, 0.2, 0.2, 1)), (1, (0.2, 1, 0.2, 1)), (2, (0.3, 0.5, 1, 1))):
        e = np.zeros(3)
        e[axis] = 0.35 * s
        out.add(np.zeros(3), e, color)
    view = transforms.view_matrix(scene.camera)
    inv_view = np.linalg.inv(view)
    for L in scene.lights:
        color = _visible(L.diffuse) if L.enabled else (0.3, 0.3, 0.3, 1.0)
        p_eye, s_eye = light_eye(scene, L)
        p_w = inv_view @ p_eye
        s_w = inv_view[:3, :3] @ s_eye
        if p_w[3] == 0.0:
            d = p_w[:3] / (np.linalg.norm(p_w[:3]) or 1.0)  # towards the light
            tip = d * 0.5 * s
            tail = d * 1.4 * s
            out.add(tail, tip, color)
            u, v = _circle_basis(d)
            for w in (u, -u, v, -v):
                out.add(tip, tip + 0.08 * s * (d + 0.6 * w), color)
        else:
            p = p_w[:3] / p_w[3]
            r = 0.06 * s
            for axis in np.eye(3):
                out.add(p - r * axis, p + r * axis, color)
            for diag in ((1, 1, 1), (1, -1, 1), (-1, 1, 1), (1, 1, -1)):
                dv = np.asarray(diag, float) / math.sqrt(3.0)
                out.add(p - 0.7 * r * dv, p + 0.7 * r * dv, color)
            if L.spot and np.linalg.norm(s_w) > 0:
                d = s_w / np.linalg.norm(s_w)
                u, v = _circle_basis(d)
                length = 0.8 * s
                ang = math.radians(min(L.spot_cutoff, 89.0))
                radius = length * math.tan(ang) if L.spot_cutoff < 90 else length * 4.0
                radius = min(radius, 4.0 * length)
                base = p + d * length
                ring = [base + radius * (math.cos(t) * u + math.sin(t) * v) for t in np.linspace(0, 2 * math.pi, 25)]
                for a, b in zip(ring[:-1], ring[1:]):
                    out.add(a, b, color)
                for a in ring[:-1:3]:
                    out.add(p, a, color)
    _eye_glyph(out, scene, inv_view, s)
    return out.arrays()


def _eye_glyph(out: _Lines, scene: Scene, inv_view: np.ndarray, s: float) -> None:
    """The eye as a small camera, and its view frustum out to the scene."""
    eye_color = (1.0, 1.0, 1.0, 1.0)
    frustum_color = (0.55, 0.55, 0.6, 1.0)
    w, h = scene.size
    proj = transforms.projection(scene.camera, w, h)
    inv = inv_view @ np.linalg.inv(proj)
    eye = inv_view[:3, 3]
    # depth of the far rectangle: the far plane, or a little past the scene if that is nearer
    pts = scene_points(scene)
    reach = float(np.linalg.norm(pts - eye, axis=1).max()) * 1.1
    corners = {}
    for zn in (-1.0, 1.0):
        for xn in (-1.0, 1.0):
            for yn in (-1.0, 1.0):
                c = inv @ np.array([xn, yn, zn, 1.0])
                corners[(xn, yn, zn)] = c[:3] / c[3]
    for xn in (-1.0, 1.0):
        for yn in (-1.0, 1.0):
            a, b = corners[(xn, yn, -1.0)], corners[(xn, yn, 1.0)]
            seg = b - a
            if np.linalg.norm(seg) > reach:
                corners[(xn, yn, 1.0)] = a + seg / np.linalg.norm(seg) * reach
    for zn in (-1.0, 1.0):
        ring = [corners[(-1.0, -1.0, zn)], corners[(1.0, -1.0, zn)], corners[(1.0, 1.0, zn)], corners[(-1.0, 1.0, zn)]]
        for k in range(4):
            out.add(ring[k], ring[(k + 1) % 4], frustum_color)
    for xn in (-1.0, 1.0):
        for yn in (-1.0, 1.0):
            out.add(corners[(xn, yn, -1.0)], corners[(xn, yn, 1.0)], frustum_color)
    # the camera body: a small box behind the eye, and a lens pyramid in front
    r = inv_view[:3, :3]
    k = 0.06 * s
    body = [eye + r @ np.array([x * k, y * k * 0.75, z]) for x, y, z in
            ((-1, -1, k * 1.5), (1, -1, k * 1.5), (1, 1, k * 1.5), (-1, 1, k * 1.5))]
    for i in range(4):
        out.add(body[i], body[(i + 1) % 4], eye_color)
        out.add(body[i], eye, eye_color)
    out.add(eye, eye + r @ np.array([0.0, 1.6 * k, 0.0]), eye_color)  # which way is up
