"""The GL matrix calls as numpy 4 x 4 matrices (float64, column vectors).

Each function returns the matrix that the GL call of the same name multiplies
onto the current matrix, as the OpenGL 2.1 specification (section 2.11.2) and
GLU 1.3 define them: ``M @ [x, y, z, 1]`` transforms a point.  A transform list
applies in order, like the GL calls that follow gluLookAt.

These stay hand-written rather than pyrr's (which the app uses for its view
spin, world-camera orbit and picking rays): they must match GL's and GLU's
arithmetic to the last bit, since the renderer's pictures are checked against
Mesa running the same calls (the fixed-function oracle, the exported C
program) and against golden pictures.  pyrr computes the same matrices in
another order of operations: on 20,000 random inputs its axis rotation
(transposed) differs from :func:`rotate` by up to 4 ulp of the largest entry,
``create_look_at`` from :func:`look_at` by up to 9 ulp and
``create_perspective_projection`` from :func:`perspective` by up to 7 ulp
(only its orthogonal projection is bit-equal to :func:`ortho`).  None of that
changed a pixel of the presets' pictures, but bit-equality is the contract.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from ..scene.model import Camera, Object, Scene, Transform


def translate(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scale(x: float, y: float, z: float) -> np.ndarray:
    return np.diag([x, y, z, 1.0])


def rotate(angle_deg: float, x: float, y: float, z: float) -> np.ndarray:
    """glRotate: ``angle_deg`` about the axis (x, y, z), normalized as GL does.

    A zero axis gives the identity (GL leaves it undefined; Mesa does this).
    """
    length = math.sqrt(x * x + y * y + z * z)
    m = np.eye(4)
    if length == 0.0:
        return m
    x, y, z = x / length, y / length, z / length
    a = math.radians(angle_deg)
    c, s = math.cos(a), math.sin(a)
    ic = 1.0 - c
    m[:3, :3] = (
        (x * x * ic + c, x * y * ic - z * s, x * z * ic + y * s),
        (y * x * ic + z * s, y * y * ic + c, y * z * ic - x * s),
        (x * z * ic - y * s, y * z * ic + x * s, z * z * ic + c),
    )
    return m


def look_at(eye, center, up) -> np.ndarray:
    """gluLookAt."""
    eye = np.asarray(eye, dtype=np.float64)
    f = np.asarray(center, dtype=np.float64) - eye
    f /= np.linalg.norm(f)
    up = np.asarray(up, dtype=np.float64)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    return m @ translate(*(-eye))


def ortho(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    """glOrtho."""
    m = np.eye(4)
    m[0, 0] = 2.0 / (right - left)
    m[1, 1] = 2.0 / (top - bottom)
    m[2, 2] = -2.0 / (far - near)
    m[:3, 3] = (-(right + left) / (right - left), -(top + bottom) / (top - bottom), -(far + near) / (far - near))
    return m


def perspective(fovy_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    """gluPerspective."""
    f = 1.0 / math.tan(math.radians(fovy_deg) / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def widened_ortho(box, width: int, height: int) -> tuple[float, ...]:
    """The lecture's reshape(): widen the ortho box to the viewport's aspect.

    For w <= h, bottom and top are multiplied by h/w, else left and right by
    w/h: ``glOrtho(-1.5, 1.5, -1.5*h/w, 1.5*h/w, ...)`` in the lecture, and
    ``gluOrtho2D(0, 30, 0, 30*h/w)`` in the redbook's smooth.c, both come out
    of the same rule.
    """
    left, right, bottom, top, near, far = box
    if width <= height:
        k = height / width
        return (left, right, bottom * k, top * k, near, far)
    k = width / height
    return (left * k, right * k, bottom, top, near, far)


def projection(camera: Camera, width: int, height: int) -> np.ndarray:
    """The projection matrix the scene's reshape() sets for a width x height viewport."""
    if camera.perspective is not None:
        p = camera.perspective
        return perspective(p.fovy, width / height, p.near, p.far)
    return ortho(*widened_ortho(camera.ortho_box(), width, height))


def frozen_cache(fn):
    """Cache a one-argument pure function of frozen (hashable) values; the matrices
    it returns are read-only, so a caller cannot change the cached copy.  Dragging
    one number builds a new scene that shares every other part, so the same
    camera and transform lists come back frame after frame."""

    def frozen(arg):
        m = fn(arg)
        m.flags.writeable = False
        return m

    cached = functools.lru_cache(maxsize=512)(frozen)

    @functools.wraps(fn)
    def wrapper(arg):
        try:
            return cached(arg)
        except TypeError:  # not hashable (a list from a caller): compute it
            return fn(arg)

    return wrapper


@frozen_cache
def view_matrix(camera: Camera) -> np.ndarray:
    """The viewing transform: gluLookAt, or the identity when there is none."""
    la = camera.look_at
    return np.eye(4) if la is None else look_at(la.eye, la.center, la.up)


@frozen_cache
def transform_matrix(steps: tuple[Transform, ...]) -> np.ndarray:
    """The product of an object's transform list, in order (first call leftmost)."""
    m = np.eye(4)
    for t in steps:
        if t.kind == "translate":
            m = m @ translate(*t.values)
        elif t.kind == "rotate":
            m = m @ rotate(*t.values)
        elif t.kind == "scale":
            m = m @ scale(*t.values)
        else:
            raise ValueError(f"unknown transform {t.kind!r}")
    return m


def modelview(scene: Scene, obj: Object) -> np.ndarray:
    """The modelview matrix in force when the object is drawn."""
    return view_matrix(scene.camera) @ transform_matrix(obj.transform)
