"""GL's and GLU's matrix calls as numpy 4 x 4 matrices (float64, column vectors), written once.

Each function returns the matrix that the GL call of the same name multiplies
onto the current matrix, as the OpenGL 2.1 specification (section 2.11.2) and
GLU 1.3 define them: ``M @ [x, y, z, 1]`` transforms a point.  The renderer
(tutor.lighting.transforms) and the C importer (tutor.cimport.matrices) both
take them from here; this module imports nothing of the tutor (numpy only).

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

import math

import numpy as np


def translate(x: float, y: float, z: float) -> np.ndarray:
    """glTranslate."""
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scale(x: float, y: float, z: float) -> np.ndarray:
    """glScale."""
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


def _normalized(v: np.ndarray) -> np.ndarray:
    """``v`` over its length; a zero vector stays as it is (Mesa's libGLU, project.c: normalize())."""
    r = np.linalg.norm(v)
    return v / r if r != 0.0 else v


def look_at(eye, center, up) -> np.ndarray:
    """gluLookAt, as Mesa's libGLU (project.c) computes it, in float64.

    forward = center - eye and side = forward x up are normalized, except that a
    zero-length one stays zero (eye == center, or up parallel to the view), as
    Mesa's normalize() leaves it: then the rotation's rows are zero, no NaN.
    """
    eye = np.asarray(eye, dtype=np.float64)
    f = _normalized(np.asarray(center, dtype=np.float64) - eye)
    s = _normalized(np.cross(f, np.asarray(up, dtype=np.float64)))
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


def frustum(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    """glFrustum."""
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = 2 * near / (right - left), 2 * near / (top - bottom)
    m[0, 2], m[1, 2] = (right + left) / (right - left), (top + bottom) / (top - bottom)
    m[2, 2], m[2, 3], m[3, 2] = -(far + near) / (far - near), -2 * far * near / (far - near), -1.0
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
