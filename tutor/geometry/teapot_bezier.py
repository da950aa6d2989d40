"""The teapot, evaluated from its Bezier patches as freeglut 3.x's glutSolidTeapot does.

Written from a reading of freeglut 3.4.0's ``src/fg_teapot.c`` (the facts;
no code is taken from it). The control points are in
:mod:`tutor.geometry.teapot_data`.

What freeglut does, and so what this module reproduces in float32 with the
same order of operations:

* Each of the 10 input patches is turned to y-up, scaled by ``size / 2`` and
  centered (``x, y, z = x, z - 1.575, -y``, times ``size / 2``) at the
  control-point level.
* Each patch is evaluated on an 8 x 8 grid (``GLUT_SOLID_N_SUBDIV``;
  parameters ``k / 7``), rows along the first control-point index. The
  normal at a grid point is the normalized cross product of the two partial
  derivatives (the derivative along the row first).
* The first row of the lid's top patch (input patch 3, the knob's tip) gets
  the forced normal (0, 1, 0); the first row of the bottom patch (input
  patch 5, the bottom's center) gets (0, -1, 0).
* Patches 0-5 are then copied to the other three quadrants by rotations
  about y, ``(z, y, -x)``, ``(-x, y, -z)``, ``(-z, y, x)``; patches 6-9 are
  mirrored (z negated) with their rows reversed. Vertex order: for each
  input patch, the original and then its copies, 64 vertices each: 32
  patches, 2048 vertices.
* Each patch's 7 x 7 cells become triangles ``(A, B, C), (A, C, D)`` with A
  the cell's corner in row r, B below it in row r + 1, C next to B and D
  next to A: 3136 triangles in one ``glDrawElements(GL_TRIANGLES)``.

The triangles wind clockwise seen from outside (``front_face = "cw"``),
except 12 tiny ones at the lid's tip (its control points there are
(0, 0, 3.15), (0, -0.002, 3.15), (0.002, 0, 3.15): freeglut's own data), which
wind the other way under their forced normals; 8 slivers at the bottom's
center are edge-on;
freeglut does not call glFrontFace for the teapot, so with GL's default
(counter-clockwise) front faces its outside counts as the back.

freeglut computes the normals only on the first glutSolidTeapot call of a
process, at that call's size, and reuses them for every later size. Here
the normals are computed at the requested size, which is what a program
that draws one teapot size gets (the normals of any two sizes differ only
by float rounding, and not at all between sizes that differ by a power of
two). For ``size == 0`` freeglut's normals would be 0/0; here they are
those of size 1.
"""
from __future__ import annotations

import numpy as np

from .mesh import Mesh
from .teapot_data import CONTROL_POINTS, PATCHES

_f32 = np.float32
N_SUBDIV = 8  # GLUT_SOLID_N_SUBDIV
Z_OFFSET = _f32(1.575)
N_ROTATED = 6  # the first six input patches go to all four quadrants

_CP = np.array(CONTROL_POINTS, dtype=_f32)[np.array(PATCHES)].reshape(len(PATCHES), 4, 4, 3)


def _bernstein(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Bernstein values and first derivatives at ``k / (n - 1)``: two (n, 4) float32."""
    x = np.arange(n, dtype=_f32) / _f32(n - 1)
    inv = _f32(1.0) - x
    three, six = _f32(3.0), _f32(6.0)
    inv2 = inv * inv
    x2 = x * x
    b0 = np.stack([inv * inv2, three * x * inv2, three * x2 * inv, x * x2], axis=1)
    b1 = np.stack(
        [
            _f32(-3.0) * inv2,
            three * inv2 - six * x * inv,
            six * x * inv - three * x2,
            three * x2,
        ],
        axis=1,
    )
    return b0.astype(_f32), b1.astype(_f32)


_B0_SOLID, _B1_SOLID = _bernstein(N_SUBDIV)


def _control_points(size: float) -> np.ndarray:
    """The 10 input patches turned y-up, centered and scaled: (10, 4, 4, 3) float32."""
    s = _f32(size)
    two = _f32(2.0)
    cp = np.empty_like(_CP)
    cp[..., 0] = _CP[..., 0] * s / two
    cp[..., 1] = (_CP[..., 2] - Z_OFFSET) * s / two
    cp[..., 2] = -_CP[..., 1] * s / two
    return cp


def _evaluate(cp: np.ndarray, n: int = N_SUBDIV) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points and the two tangents on each patch's ``n`` x ``n`` grid (glutWireTeapot's is 10 x 10).

    cp : (P, 4, 4, 3) float32 -> three (P, n, n, 3) float32 arrays indexed
    [patch, u (row), v (column)]: point, d/dv, d/du.
    """
    _B0, _B1 = _bernstein(n) if n != N_SUBDIV else (_B0_SOLID, _B1_SOLID)
    shape = (cp.shape[0], n, n, 3)
    point = np.zeros(shape, dtype=_f32)
    tan_v = np.zeros(shape, dtype=_f32)
    tan_u = np.zeros(shape, dtype=_f32)
    for i in range(4):
        row = np.zeros((cp.shape[0], n, 3), dtype=_f32)  # [patch, v]
        row_d = np.zeros_like(row)
        for j in range(4):
            c = cp[:, None, i, j, :]  # (P, 1, 3)
            row += _B0[None, :, j, None] * c
            row_d += _B1[None, :, j, None] * c
        bu = _B0[None, :, i, None, None]  # (1, n_u, 1, 1)
        du = _B1[None, :, i, None, None]
        point += bu * row[:, None]
        tan_v += bu * row_d[:, None]
        tan_u += du * row[:, None]
    return point, tan_v, tan_u


def _normals(tan_v: np.ndarray, tan_u: np.ndarray) -> np.ndarray:
    """Unit ``tan_v x tan_u`` in float32 (float32 sum of squares, sqrt in double)."""
    a, b = tan_v, tan_u
    n = np.empty_like(a)
    n[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    n[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    n[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    sq = n[..., 0] * n[..., 0] + n[..., 1] * n[..., 1] + n[..., 2] * n[..., 2]
    length = np.sqrt(sq.astype(np.float64)).astype(_f32)
    with np.errstate(invalid="ignore", divide="ignore"):
        return n / length[..., None]


def _copies(values: np.ndarray) -> np.ndarray:
    """Expand (10, n, n, 3) per-input-patch values to the 32 drawn patches, in freeglut's order."""
    x, y, z = values[..., 0], values[..., 1], values[..., 2]
    rot = values[:N_ROTATED]
    rx, ry, rz = x[:N_ROTATED], y[:N_ROTATED], z[:N_ROTATED]
    rotated = np.stack(
        [
            rot,
            np.stack([rz, ry, -rx], axis=-1),
            np.stack([-rx, ry, -rz], axis=-1),
            np.stack([-rz, ry, rx], axis=-1),
        ],
        axis=1,
    )  # (6, 4, n, n, 3)
    mir = values[N_ROTATED:]
    flipped = mir[:, ::-1] * np.array([1, 1, -1], dtype=_f32)  # rows reversed, z negated
    mirrored = np.stack([mir, flipped], axis=1)  # (4, 2, n, n, 3)
    return np.concatenate(
        [rotated.reshape(-1, 3), mirrored.reshape(-1, 3)]
    ).astype(_f32)


def _patch_triangles(n_patches: int) -> np.ndarray:
    """(n_patches * 2 * (n-1)^2, 3) uint32: cells split as (A, B, C), (A, C, D)."""
    n = N_SUBDIV
    r, c = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    a = (r * n + c).reshape(-1)
    b = a + n
    cell = np.stack([a, b, b + 1, a, b + 1, a + 1], axis=1).reshape(-1, 2, 3)
    base = (np.arange(n_patches) * n * n)[:, None, None, None]
    return (base + cell[None]).reshape(-1, 3).astype(np.uint32)


_INDICES = _patch_triangles(N_ROTATED * 4 + (len(PATCHES) - N_ROTATED) * 2)


def build_teapot(size: float) -> Mesh:
    """glutSolidTeapot(size): 2048 vertices, 3136 triangles, front face ``"cw"``.

    Parameters
    ----------
    size : float
        freeglut's size: x from -1.5 to about 1.76 times ``size`` (handle to
        spout), y from -0.79 to 0.79 times ``size`` (y up, centered).
    """
    point, _, _ = _evaluate(_control_points(size))
    _, tan_v, tan_u = _evaluate(_control_points(size if size != 0.0 else 1.0))
    normals = _normals(tan_v, tan_u)
    normals[3, 0] = (0.0, 1.0, 0.0)  # top of the lid
    normals[5, 0] = (0.0, -1.0, 0.0)  # center of the bottom
    return Mesh(_copies(point), _copies(normals), _INDICES, "cw")


def teapot_grid(size: float, n: int = N_SUBDIV) -> tuple[np.ndarray, np.ndarray]:
    """The 32 drawn patches evaluated on an ``n`` x ``n`` grid as :func:`build_teapot` evaluates its
    8 x 8 one (glutWireTeapot's is 10 x 10): (positions, normals), each (32 * n * n, 3) float32,
    patch after patch, row after row (the forced normals of the lid's top and the bottom's center
    included)."""
    point, _, _ = _evaluate(_control_points(size), n)
    _, tan_v, tan_u = _evaluate(_control_points(size if size != 0.0 else 1.0), n)
    normals = _normals(tan_v, tan_u)
    normals[3, 0] = (0.0, 1.0, 0.0)  # top of the lid
    normals[5, 0] = (0.0, -1.0, 0.0)  # center of the bottom
    return _copies(point), _copies(normals)
