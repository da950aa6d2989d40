"""Numbers as GL holds them: float32 fields, and the divisions GL makes with them.

GL stores every lighting parameter, matrix entry and vertex as a 32-bit float,
so the loader turns each float field into the nearest float32
(:func:`to_float32`) and refuses one beyond float32's range.  A saved file and
the exported C write each value back as the shortest decimal that gives the
same float32 (:func:`shortest_decimal`): ``0.1`` stays ``0.1``.

:func:`check_numbers` refuses the scenes in which GL would divide by zero or
by infinity in single precision, where the result is not defined (OpenGL 2.1
section 2.1.1: "a division by zero produces an unspecified result"), so that
the tutor, its exported program and GL never disagree about them:

* a positional light with all three attenuation coefficients 0
  (the attenuation is 1 / (kc + kl d + kq d^2));
* a projection whose float32 matrix has an infinite entry or a zero scale
  (``ortho = [-3e38, 3e38, ...]``, a subnormal box, a fovy of 1e-40);
* an object whose modelview matrix GL cannot invert in float32 for its normals
  (``scale = [1, 0, 1]``; Mesa gives up on a 3 x 3 determinant below 1e-25);
* a rotation axis GL cannot normalize in float32 (its squared length
  overflows, or Mesa finds it shorter than 1e-4 and skips the rotation).

Imports nothing of the tutor but the scene's model.
"""

from __future__ import annotations

import math
import struct
from typing import Iterator

from .fields import FLOAT32_MIN_NORMAL, shortest_decimal, to_float32
from .model import MAX_SIZE, Camera, Scene, Transform

__all__ = ["FLOAT32_MIN_NORMAL", "shortest_decimal", "to_float32"]  # the float32 facts live in fields

FLOAT32_MAX = struct.unpack("<f", b"\xff\xff\x7f\x7f")[0]  # 3.4028234663852886e38
FLOAT32_RANGE = "-3.4028235e38..3.4028235e38"
#: Mesa's invert_matrix_3d_general: a 3 x 3 determinant below this is singular.
MESA_MIN_DET = 1e-25
#: Mesa's _math_matrix_rotate: an axis this short (not along x, y or z) is no rotation.
MESA_MIN_AXIS = 1e-4


def as_float32(value):
    """An edited value as GL holds it: a float (or each float of a tuple) rounded to float32.

    A float beyond float32's range is kept as it is, so that validation refuses it with the range.
    """
    if isinstance(value, float):
        y = to_float32(value)
        return value if y is None else y
    if isinstance(value, tuple):
        return tuple(as_float32(v) for v in value)
    return value


def _f32(x: float) -> float:
    """``x`` in float32, with infinity beyond its range (what a C float expression gives)."""
    y = to_float32(x)
    return math.copysign(math.inf, x) if y is None else y


def _fmt(x: float) -> str:
    return f"{x:.8g}"


# -- the projection --------------------------------------------------------------


def _ortho_problems(box: tuple[float, ...]) -> Iterator[str]:
    """Mesa's _math_float_ortho in float32, for the box widened 1 to MAX_SIZE times."""
    names = (("left", "right"), ("bottom", "top"), ("near", "far"))
    for axis, (lo_name, hi_name) in enumerate(names):
        lo, hi = box[2 * axis], box[2 * axis + 1]
        for k in ((1.0, float(MAX_SIZE)) if axis < 2 else (1.0,)):
            a, b = _f32(k * lo), _f32(k * hi)
            span, total = _f32(b - a), _f32(b + a)
            scale = _f32(2.0 / span) if math.isfinite(span) else 0.0
            widened = "" if k == 1.0 else f" (widened {MAX_SIZE} times to a window's aspect)"
            if not math.isfinite(span) or not math.isfinite(total) or scale == 0.0:
                yield (f"{hi_name} - {lo_name} = {_fmt(b - a)}{widened} overflows float32: glOrtho's "
                       f"2/({hi_name} - {lo_name}) is then 0, a singular projection; keep the box within "
                       f"+-{_fmt(FLOAT32_MAX / 2 / MAX_SIZE)}")
                break
            if not math.isfinite(scale):
                yield (f"{hi_name} - {lo_name} = {_fmt(span)} is too small for float32: glOrtho's "
                       f"2/({hi_name} - {lo_name}) overflows to infinity; make it at least {_fmt(2 / FLOAT32_MAX)}")
                break


def _perspective_problems(camera: Camera) -> Iterator[tuple[str, str]]:
    """gluPerspective's matrix (double) as Mesa holds it (float32), for every aspect a window can have."""
    p = camera.perspective
    assert p is not None
    half = math.radians(p.fovy) / 2.0
    cot = math.cos(half) / math.sin(half)
    depth = p.far - p.near
    entries = {
        "fovy": [cot / aspect for aspect in (1.0 / MAX_SIZE, 1.0, float(MAX_SIZE))],
        "near": [-(p.far + p.near) / depth, -2.0 * p.near * p.far / depth],
    }
    for name, values in entries.items():
        for v in values:
            v32 = _f32(v)
            if not math.isfinite(v32) or v32 == 0.0:
                what = "overflows float32" if not math.isfinite(v32) else "is 0 in float32 (a singular projection)"
                yield f"camera.perspective.{name}", f"gluPerspective's matrix entry {_fmt(v)} {what}; GL holds the matrix as floats"
                return


def projection_problems(camera: Camera) -> list[tuple[str, str]]:
    """(field path, reason) for a projection GL cannot hold in float32."""
    if camera.perspective is not None:
        return list(_perspective_problems(camera))
    if camera.ortho is not None:
        return [("camera.ortho", reason) for reason in _ortho_problems(camera.ortho)]
    return []


# -- the modelview ---------------------------------------------------------------


def _matmul(a: list[list[float]], b: list[list[float]]) -> list[list[float]]:
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def _rotation(angle: float, x: float, y: float, z: float) -> list[list[float]]:
    length = math.sqrt(x * x + y * y + z * z)
    if length == 0.0:
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    x, y, z = x / length, y / length, z / length
    a = math.radians(angle)
    c, s = math.cos(a), math.sin(a)
    ic = 1.0 - c
    return [
        [x * x * ic + c, x * y * ic - z * s, x * z * ic + y * s],
        [y * x * ic + z * s, y * y * ic + c, y * z * ic - x * s],
        [x * z * ic - y * s, y * z * ic + x * s, z * z * ic + c],
    ]


def axis_problem(values: tuple[float, ...]) -> str | None:
    """Why glRotatef cannot normalize this axis in float32 as the specification does, or None.

    Mesa rotates about an axis along x, y or z without normalizing it; any
    other axis it normalizes in float32, and it skips the rotation when the
    length is at most 1e-4.  A zero axis is left to :mod:`.warnings`.
    """
    axis = values[1:]
    if sum(1 for v in axis if v != 0.0) < 2:
        return None
    squared = _f32(sum(_f32(v * v) for v in axis))
    if not math.isfinite(squared):
        return f"the axis's squared length {_fmt(sum(v * v for v in axis))} overflows float32, where GL normalizes it"
    if math.sqrt(squared) <= MESA_MIN_AXIS:
        return (f"the axis is {_fmt(math.sqrt(squared))} long; GL normalizes it in float32 and Mesa skips a "
                f"rotation about an axis no longer than {MESA_MIN_AXIS:g}; give a longer axis")
    return None


def _view_3x3(camera: Camera) -> list[list[float]]:
    la = camera.look_at
    if la is None:
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    f = [c - e for c, e in zip(la.center, la.eye)]
    n = math.sqrt(sum(v * v for v in f))
    f = [v / n for v in f]
    up = la.up
    s = [f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]]
    n = math.sqrt(sum(v * v for v in s))
    s = [v / n for v in s]
    u = [s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]]
    return [s, u, [-v for v in f]]


def _mesa_det(m: list[list[float]]) -> float:
    """Mesa's invert_matrix_3d_general determinant, in float32 (infinity where it overflows)."""
    terms = (
        m[0][0] * m[1][1] * m[2][2], m[1][0] * m[2][1] * m[0][2], m[2][0] * m[0][1] * m[1][2],
        -m[2][0] * m[1][1] * m[0][2], -m[1][0] * m[0][1] * m[2][2], -m[0][0] * m[2][1] * m[1][2],
    )
    pos = neg = 0.0
    for t in terms:
        t = _f32(t)
        if t >= 0.0:
            pos = _f32(pos + t)
        else:
            neg = _f32(neg + t)
    return _f32(pos + neg)


def modelview_problem(camera: Camera, steps: tuple[Transform, ...]) -> str | None:
    """Why GL cannot invert this object's modelview in float32 (for its normals), or None."""
    m = _view_3x3(camera)
    for t in steps:
        if t.kind == "scale":
            x, y, z = t.values
            m = _matmul(m, [[x, 0.0, 0.0], [0.0, y, 0.0], [0.0, 0.0, z]])
        elif t.kind == "rotate":
            m = _matmul(m, _rotation(*t.values))
    m = [[_f32(v) for v in row] for row in m]
    det = _mesa_det(m)
    if math.isfinite(det) and not math.isnan(det) and abs(det) >= MESA_MIN_DET:
        return None
    zero = next((t for t in steps if t.kind == "scale" and 0.0 in t.values), None)
    if zero is not None:
        return (f"glScalef({', '.join(_fmt(v) for v in zero.values)}) makes the modelview matrix singular; "
                f"GL transforms normals by its inverse, which does not exist; give a small nonzero scale")
    return (f"the modelview's 3 x 3 determinant is {_fmt(det)} in float32; GL inverts it for the normals "
            f"and Mesa treats one outside {MESA_MIN_DET:g}..{_fmt(FLOAT32_MAX)} as singular")


# -- the whole scene --------------------------------------------------------------


def check_numbers(scene: Scene) -> list[tuple[str, str]]:
    """(field path, reason) for each division by zero or infinity GL would make in float32."""
    out = projection_problems(scene.camera)
    for i, light in enumerate(scene.lights):
        coefficients = (light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation)
        if light.position[3] != 0.0 and coefficients == (0.0, 0.0, 0.0):
            out.append((f"lights[{i}]", "constant, linear and quadratic attenuation are all 0: GL divides by "
                        "zero (the attenuation is 1/(kc + kl d + kq d^2)); make one of them positive"))
    for i, obj in enumerate(scene.objects):
        for j, t in enumerate(obj.transform):
            reason = axis_problem(t.values) if t.kind == "rotate" else None
            if reason:
                out.append((f"objects[{i}].transform[{j}].rotate", reason))
        reason = modelview_problem(scene.camera, obj.transform)
        if reason:
            out.append((f"objects[{i}].transform", reason))
    return out

