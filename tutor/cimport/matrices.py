"""The matrices of GL's and GLU's matrix calls (float64, column vectors), as the Red Book gives them.

The importer keeps every matrix call as an operation (so that a scene's
transforms come back exactly as written) and also multiplies them out here,
for what it must compute: a light or a clip plane set under a transform the
scene has no place for.
"""

from __future__ import annotations

import math

import numpy as np


def translate(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scale(x: float, y: float, z: float) -> np.ndarray:
    return np.diag([x, y, z, 1.0])


def rotate(angle: float, x: float, y: float, z: float) -> np.ndarray:
    n = math.sqrt(x * x + y * y + z * z)
    if n == 0.0:
        return np.eye(4)
    x, y, z = x / n, y / n, z / n
    c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))
    r = np.array([
        [x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
        [y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s],
        [x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c],
    ])
    m = np.eye(4)
    m[:3, :3] = r
    return m


def look_at(eye, center, up) -> np.ndarray:
    f = np.subtract(center, eye).astype(float)
    nf = np.linalg.norm(f)
    f = f / nf if nf else f
    s = np.cross(f, up)
    ns = np.linalg.norm(s)
    s = s / ns if ns else s
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    return m @ translate(*(-np.asarray(eye, dtype=float)))


def ortho(left, right, bottom, top, near, far) -> np.ndarray:
    m = np.eye(4)
    m[0, 0], m[1, 1], m[2, 2] = 2 / (right - left), 2 / (top - bottom), -2 / (far - near)
    m[:3, 3] = (-(right + left) / (right - left), -(top + bottom) / (top - bottom), -(far + near) / (far - near))
    return m


def frustum(left, right, bottom, top, near, far) -> np.ndarray:
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = 2 * near / (right - left), 2 * near / (top - bottom)
    m[0, 2], m[1, 2] = (right + left) / (right - left), (top + bottom) / (top - bottom)
    m[2, 2], m[2, 3], m[3, 2] = -(far + near) / (far - near), -2 * far * near / (far - near), -1.0
    return m


def perspective(fovy, aspect, near, far) -> np.ndarray:
    top = near * math.tan(math.radians(fovy) / 2)
    return frustum(-top * aspect, top * aspect, -top, top, near, far)


def of_op(op: tuple) -> np.ndarray:
    """The matrix of one recorded operation ``(kind, values)``."""
    kind, v = op
    if kind == "matrix":
        return np.asarray(v, dtype=float).reshape(4, 4).T  # GL's column-major order
    if kind == "look_at":
        return look_at(v[0:3], v[3:6], v[6:9])
    return {"translate": translate, "rotate": rotate, "scale": scale, "ortho": ortho, "frustum": frustum,
            "perspective": perspective}[kind](*v)


def safe_inverse(m: np.ndarray) -> np.ndarray | None:
    try:
        return np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return None
