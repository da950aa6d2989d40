"""Grabbing a light's glyph in the world view and dragging it: the hit test and the drag math (numpy only).

Pixel coordinates are the world view's own: x right, y down, (0, 0) its top
left corner, ``size`` = (width, height) as the view's texture.  The glyphs
are where :func:`tutor.render.glyphs.glyph_geometry` draws them for the world
camera ``cam`` (a :class:`tutor.render.WorldCamera`):

* a positional light: a star at its world position; dragging moves it in
  the plane through the light facing the world camera (the grab offset kept,
  so it does not jump to the cursor);
* a directional light: a ray from ``1.4 s`` to ``0.5 s`` along its
  direction from the world origin (``s`` = the camera distance / 2.6);
  dragging turns the grabbed point of the ray about the origin on the
  sphere through it, so the ray follows the cursor and the direction turns
  with it (its length, the vector's norm, is kept).

The new value is the light's ``position`` in its own frame ("world": after
gluLookAt, "eye": before it), with its ``w`` kept.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pyrr import geometric_tests, plane, quaternion

from ..lighting import transforms
from ..scene import Scene
from .picking import ndc_ray

HIT_PIXELS = 8.0


@dataclass(frozen=True)
class Grab:
    """A light's glyph grabbed at a press: what the drag needs."""

    light: int  # index into scene.lights
    directional: bool
    anchor: tuple[float, float, float]  # positional: the light's world position at the press
    offset: tuple[float, float, float]  # positional: light - the press's point on the drag plane
    radius: float  # directional: distance of the grabbed point of the ray from the origin
    grabbed: tuple[float, float, float]  # directional: the grabbed point (world)
    front: bool = True  # directional: the grabbed point is on the sphere's side facing the camera

    @property
    def path(self) -> str:
        return f"lights[{self.light}].position"


def glyph_scale(cam) -> float:
    return cam.distance / 2.6  # the world scale of the light glyphs in glyph_geometry


def _mvp(cam, size) -> np.ndarray:
    w, h = size
    return cam.projection(w, h) @ cam.view()


def project(cam, size, p) -> tuple[float, float] | None:
    """The pixel of world point ``p`` in the world view, None behind the camera."""
    w, h = size
    c = _mvp(cam, size) @ np.append(np.asarray(p, dtype=np.float64), 1.0)
    if c[3] <= 1e-12:
        return None
    x, y = c[0] / c[3], c[1] / c[3]
    return float((x + 1.0) * 0.5 * w), float((1.0 - y) * 0.5 * h)


def mouse_ray(cam, size, xy) -> np.ndarray:
    """The world-space pyrr ray (origin on the near plane, unit direction) under pixel ``xy``."""
    w, h = size
    x = 2.0 * xy[0] / w - 1.0
    y = 1.0 - 2.0 * xy[1] / h
    return ndc_ray(np.linalg.inv(_mvp(cam, size)), x, y)  # the world camera's w is never 0 there


def light_world(scene: Scene, index: int) -> tuple[np.ndarray, bool]:
    """(world position, False) of a positional light, or (unit direction towards it, True) of a directional one."""
    from ..lighting.equation import light_eye

    L = scene.lights[index]
    inv_view = np.linalg.inv(transforms.view_matrix(scene.camera))
    p_w = inv_view @ light_eye(scene, L)[0]
    if p_w[3] == 0.0:
        n = np.linalg.norm(p_w[:3])
        return (p_w[:3] / n if n > 0 else np.array([0.0, 0.0, 1.0])), True
    return p_w[:3] / p_w[3], False


def _segment_distance(m, a, b) -> tuple[float, float]:
    """Distance from pixel ``m`` to segment a-b and the parameter (0 at a) of the nearest point."""
    m, a, b = (np.asarray(v, dtype=np.float64) for v in (m, a, b))
    ab = b - a
    L2 = float(ab @ ab)
    t = 0.0 if L2 == 0.0 else float(np.clip((m - a) @ ab / L2, 0.0, 1.0))
    return float(np.linalg.norm(m - (a + t * ab))), t


def hit_light(scene: Scene, cam, size, xy, pixels: float = HIT_PIXELS) -> Grab | None:
    """The light glyph within ``pixels`` of pixel ``xy`` (the nearest on screen), or None."""
    s = glyph_scale(cam)
    best = None
    for i in range(len(scene.lights)):
        p, directional = light_world(scene, i)
        if directional:
            tail, tip = p * 1.4 * s, p * 0.5 * s
            a, b = project(cam, size, tail), project(cam, size, tip)
            if a is None or b is None:
                continue
            dist, _ = _segment_distance(xy, a, b)
            if dist > pixels:
                continue
            q = _nearest_on_segment(cam, size, xy, tail, tip)  # the grabbed point of the ray (world)
            radius = float(np.linalg.norm(q))
            front = float(q @ (cam.eye() - q)) >= 0.0
            g = Grab(i, True, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), float(radius), tuple(float(v) for v in q), front)
        else:
            c = project(cam, size, p)
            if c is None:
                continue
            # the star's own size on screen, or HIT_PIXELS, whichever is larger
            edge = project(cam, size, p + 0.06 * s * _camera_right(cam))
            reach = max(pixels, math.dist(c, edge) if edge is not None else 0.0)
            dist = math.dist(c, xy)
            if dist > reach:
                continue
            q = _plane_point(cam, size, xy, p)
            off = p - q if q is not None else np.zeros(3)
            g = Grab(i, False, tuple(float(v) for v in p), tuple(float(v) for v in off), 0.0, tuple(float(v) for v in p))
        if best is None or dist < best[0]:
            best = (dist, g)
    return None if best is None else best[1]


def _nearest_on_segment(cam, size, xy, a, b) -> np.ndarray:
    """The point of world segment a-b nearest the ray under pixel ``xy``."""
    o, d = mouse_ray(cam, size, xy)
    u = np.asarray(b, dtype=np.float64) - a
    w0 = np.asarray(a, dtype=np.float64) - o
    uu, ud, dd = float(u @ u), float(u @ d), float(d @ d)
    den = uu * dd - ud * ud
    t = 0.0 if den < 1e-12 else (ud * float(d @ w0) - dd * float(u @ w0)) / den
    return np.asarray(a) + float(np.clip(t, 0.0, 1.0)) * u


def _camera_forward(cam) -> np.ndarray:
    """The world camera's viewing direction (its -z turned by the orbit), unit length."""
    return -quaternion.apply_to_vector(cam.orientation(), np.array([0.0, 0.0, 1.0]))


def _camera_right(cam) -> np.ndarray:
    """The world camera's right (its x turned by the orbit), unit length."""
    return quaternion.apply_to_vector(cam.orientation(), np.array([1.0, 0.0, 0.0]))


def _plane_point(cam, size, xy, through) -> np.ndarray | None:
    """Where the ray under ``xy`` meets the plane through ``through`` facing the world camera."""
    r = mouse_ray(cam, size, xy)
    n = _camera_forward(cam)
    if abs(float(r[1] @ n)) < 1e-9:  # (pyrr refuses only an exactly parallel ray)
        return None
    return geometric_tests.ray_intersect_plane(r, plane.create_from_position(np.asarray(through, dtype=np.float64), n))


def _sphere_point(cam, size, xy, radius: float, front: bool = True) -> np.ndarray:
    """The point of the sphere of ``radius`` about the origin under ``xy``: on its near side if ``front``.

    A ray that misses the sphere gives the sphere's point nearest the ray
    (the outline as seen from the camera), so the drag never stops.  (Not
    pyrr's ray_intersect_sphere: it returns nothing for a miss, drops a hit
    behind the ray's origin, and calls ``np.math``, which numpy 2 removed.)
    """
    o, d = mouse_ray(cam, size, xy)
    b = float(o @ d)
    c = float(o @ o) - radius * radius
    disc = b * b - c
    if disc >= 0.0:
        r = math.sqrt(disc)
        return o + (-b - r if front else -b + r) * d
    q = o - b * d  # the ray's point nearest the origin
    return q / np.linalg.norm(q) * radius


def drag_light(scene: Scene, cam, size, grab: Grab, xy) -> tuple[float, float, float, float]:
    """The light's new ``position`` (its own frame, its ``w`` kept) with the cursor at pixel ``xy``."""
    L = scene.lights[grab.light]
    old = np.asarray(L.position, dtype=np.float64)
    # world -> the frame the position is given in: the viewing transform for "eye", none for "world"
    to_frame = transforms.view_matrix(scene.camera) if L.frame == "eye" else np.eye(4)
    if grab.directional:
        q = _sphere_point(cam, size, xy, grab.radius, grab.front)
        d_world = q / np.linalg.norm(q)
        d = to_frame[:3, :3] @ d_world
        n = float(np.linalg.norm(old[:3])) or 1.0
        new = np.append(d / np.linalg.norm(d) * n, 0.0)
    else:
        q = _plane_point(cam, size, xy, np.asarray(grab.anchor))
        if q is None:
            return tuple(float(v) for v in old)
        p_world = q + np.asarray(grab.offset)
        p = to_frame @ np.append(p_world, 1.0)
        w = old[3]
        new = np.append(p[:3] / p[3] * w, w)
    return tuple(float(v) for v in new)
