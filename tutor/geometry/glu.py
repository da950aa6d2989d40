"""GLU's quadrics (gluSphere, gluCylinder, gluDisk, gluPartialDisk), vertex for vertex as GLU draws them.

Written from a reading of SGI's GLU as Mesa ships it (libGLU 9.x,
``src/libutil/quad.c``; the facts: which primitives, the vertex order, the
normals and the float arithmetic); no code is taken from it.  GLU draws
with immediate-mode calls:

* gluSphere: a GL_TRIANGLE_FAN around each pole and one GL_QUAD_STRIP per
  stack in between;
* gluCylinder: one GL_QUAD_STRIP per stack;
* gluDisk / gluPartialDisk: a GL_TRIANGLE_FAN in the middle when the inner
  radius is 0, and one GL_QUAD_STRIP per loop outside it.

Each function below replays those calls: the vertices in GLU's order, each
with the normal GL holds when the vertex is given (``glNormal3f`` sets it
for the vertices that follow; with GLU_FLAT some vertices keep the normal of
the one before, with GLU_NONE all keep the normal current before the call,
``current_normal``), and the primitives become triangles as GL assembles
them, the provoking vertex (the one GL_FLAT takes) last:

* a fan ``c, v1, v2, ...``: triangles ``(c, v_k, v_k+1)``;
* a quad strip ``v0, v1, v2, v3, ...``: per quad ``(v2, v0, v3)`` then
  ``(v0, v1, v3)``, the triangles and the order Mesa's feedback reports
  (tests/test_glu_shapes.py).

GLU computes in C ``float`` from ``double`` arguments, and so does the code
here, in the same order: an expression mixing a float and a double is
evaluated in double and rounded to float where GLU stores it.

GLU keeps at most 239 slices (and, for the sphere, 239 stacks): its caches
hold 240 entries and larger counts are clamped (``CACHE_SIZE``).  One
oddity is kept: with GLU_SMOOTH the south pole's normal is computed from the
slice table at index ``stacks``; for ``stacks <= slices`` that is a value of
the table (a term of about 1e-7 in x and y), past it GLU reads memory it never
set; here that term is 0.

Orientation GLU_INSIDE flips the normals and the winding; every mesh here
is front face ``"ccw"``, as GL's default.
"""
from __future__ import annotations

import numpy as np

from ..scene.quadrics import GLU_MIN_TESSELLATION, quadric_triangles
from .mesh import GeometryError, Mesh, check_float, check_int, check_triangle_budget

_f32 = np.float32
_PI = 3.14159265358979323846
#: GLU's cache size: slices (and a sphere's stacks) above CACHE_SIZE - 1 are clamped to it.
CACHE_SIZE = 240
#: GL's initial current normal.
INITIAL_NORMAL = (0.0, 0.0, 1.0)

NORMALS = ("smooth", "flat", "none")
ORIENTATIONS = ("outside", "inside")


class _Stream:
    """The vertices GLU sends, with the normal current at each, assembled into triangles."""

    def __init__(self, current_normal) -> None:
        self.current = np.asarray(current_normal, dtype=_f32).reshape(3)
        self.positions: list[np.ndarray] = []
        self.normals: list[np.ndarray] = []
        self.triangles: list[np.ndarray] = []
        self.count = 0

    def _add(self, pos: np.ndarray, nrm: np.ndarray) -> int:
        first = self.count
        self.positions.append(np.asarray(pos, dtype=_f32).reshape(-1, 3))
        self.normals.append(np.asarray(nrm, dtype=_f32).reshape(-1, 3))
        self.count += len(self.positions[-1])
        self.current = self.normals[-1][-1]
        return first

    def fan(self, pos: np.ndarray, nrm: np.ndarray) -> None:
        """GL_TRIANGLE_FAN of (n, 3) positions with their normals."""
        first = self._add(pos, nrm)
        k = np.arange(1, len(pos) - 1)
        self.triangles.append(first + np.stack([np.zeros_like(k), k, k + 1], axis=1))

    def quad_strip(self, pos: np.ndarray, nrm: np.ndarray) -> None:
        """GL_QUAD_STRIP of (2m, 3) positions with their normals."""
        first = self._add(pos, nrm)
        k = np.arange(0, len(pos) - 3, 2)
        tris = np.stack([np.stack([k + 2, k, k + 3], 1), np.stack([k, k + 1, k + 3], 1)], axis=1)
        self.triangles.append(first + tris.reshape(-1, 3))

    def mesh(self) -> Mesh:
        if not self.positions:
            empty = np.zeros((0, 3), dtype=_f32)
            return Mesh(empty, empty, np.zeros((0, 3), dtype=np.uint32), "ccw")
        return Mesh(np.concatenate(self.positions), np.concatenate(self.normals),
                    np.concatenate(self.triangles).astype(np.uint32), "ccw")


def _held(nrm: np.ndarray | None, current: np.ndarray, n: int) -> np.ndarray:
    """Normals of n vertices: the given ones, or the current normal for all (no glNormal)."""
    return np.broadcast_to(current, (n, 3)) if nrm is None else nrm


def _sin_cos(angle: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """SIN/COS of float angles, in double, stored as float."""
    a = angle.astype(np.float64)
    return np.sin(a).astype(_f32), np.cos(a).astype(_f32)


def _pairs(first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """(n, 3) and (n, 3) -> (2n, 3) interleaved first[0], second[0], first[1], ..."""
    return np.stack([first, second], axis=1).reshape(-1, 3)


def _xyz(x, y, z) -> np.ndarray:
    x, y, z = np.broadcast_arrays(np.asarray(x, dtype=_f32), np.asarray(y, dtype=_f32), np.asarray(z, dtype=_f32))
    return np.stack([x, y, z], axis=-1).reshape(-1, 3)


# --- gluSphere ---------------------------------------------------------------------------


def _fan_normals(tables, normals: str, north: bool, reverse: bool, idx, slices: int, stacks: int, current):
    """(pole normal (1, 3), ring normals) of a gluSphere pole fan, or (None, None) for GLU_NONE."""
    sin2a, cos2a, sin2b, cos2b, sin3a, cos3a, sin3b, cos3b = tables
    if normals == "smooth":
        s3, c3 = (sin2b[1], cos2b[1]) if north else (sin2b[stacks - 1], cos2b[stacks - 1])
        if north:
            pole_n = _xyz(sin2a[0] * sin2b[0], cos2a[0] * sin2b[0], cos2b[0])
        else:
            k = stacks if stacks <= slices else None  # GLU indexes the slice table with stacks
            tx = sin2a[k] * sin2b[stacks] if k is not None else _f32(0.0)
            ty = cos2a[k] * sin2b[stacks] if k is not None else _f32(0.0)
            pole_n = _xyz(tx, ty, cos2b[stacks])
        return pole_n, _xyz(sin2a[idx] * s3, cos2a[idx] * s3, c3)
    if normals == "flat":
        s3, c3 = (sin3b[1], cos3b[1]) if north else (sin3b[stacks], cos3b[stacks])
        pole_n = np.asarray(current).reshape(1, 3)
        if reverse:  # i == slices sets no normal: it keeps the pole's
            given = _xyz(sin3a[idx[1:] + 1] * s3, cos3a[idx[1:] + 1] * s3, c3)
            return pole_n, np.concatenate([pole_n, given])
        return pole_n, _xyz(sin3a[idx] * s3, cos3a[idx] * s3, c3)
    return None, None


def build_sphere(radius: float, slices: int, stacks: int, normals: str = "smooth",
                 orientation: str = "outside", current_normal=INITIAL_NORMAL) -> Mesh:
    """gluSphere(quadric, radius, slices, stacks) with the quadric's normals and orientation (GLU_FILL).

    Poles on z (north +z first); slice 0 on +y, the slices going toward +x
    (GLU puts sin in x and cos in y).  Two pole fans of ``slices``
    triangles each, then ``stacks - 2`` quad strips of ``2 * slices``
    triangles: ``2 * slices * (stacks - 1)`` triangles in all (``stacks >=
    2``; GLU's triangles at the poles with two coincident vertices included).
    """
    slices = min(slices, CACHE_SIZE - 1)
    stacks = min(stacks, CACHE_SIZE - 1)
    outside = orientation == "outside"
    sign = 1.0 if outside else -1.0
    i = np.arange(slices + 1, dtype=np.float64)
    j = np.arange(stacks + 1, dtype=np.float64)
    sin1a, cos1a = _sin_cos((2 * _PI * i / slices).astype(_f32))
    sin1a[slices], cos1a[slices] = sin1a[0], cos1a[0]
    angle_b = (_PI * j / stacks).astype(_f32)
    sin_b, cos_b = _sin_cos(angle_b)
    sin2b, cos2b = sin_b * _f32(sign), cos_b * _f32(sign)
    sin1b = (radius * np.sin(angle_b.astype(np.float64))).astype(_f32)
    cos1b = (radius * np.cos(angle_b.astype(np.float64))).astype(_f32)
    sin1b[0] = sin1b[stacks] = 0.0
    sin3a, cos3a = _sin_cos((2 * _PI * (i - 0.5) / slices).astype(_f32))
    sin3a[slices], cos3a[slices] = sin3a[0], cos3a[0]
    s3b, c3b = _sin_cos((_PI * (j - 0.5) / stacks).astype(_f32))
    sin3b, cos3b = s3b * _f32(sign), c3b * _f32(sign)
    sin2a, cos2a = sin1a, cos1a

    out = _Stream(current_normal)
    r32 = _f32(radius)

    def ring(st, z, idx):
        return _xyz(st * sin1a[idx], st * cos1a[idx], z)

    # the fans: north (j = 0) then south (j = stacks - 1)
    for north in (True, False):
        row = 1 if north else stacks - 1
        st2, z = sin1b[row], cos1b[row]
        pole = _xyz(0.0, 0.0, r32 if north else -r32)
        reverse = north == outside  # i = slices .. 0
        idx = np.arange(slices, -1, -1) if reverse else np.arange(slices + 1)
        t = (sin2a, cos2a, sin2b, cos2b, sin3a, cos3a, sin3b, cos3b)
        pole_n, ring_n = _fan_normals(t, normals, north, reverse, idx, slices, stacks, out.current)
        nrm = None if pole_n is None else np.concatenate([pole_n, ring_n])
        pos = np.concatenate([pole, ring(st2, z, idx)])
        out.fan(pos, _held(nrm, out.current, len(pos)))

    idx = np.arange(slices + 1)
    for row in range(1, stacks - 1):
        z_low, z_high = cos1b[row], cos1b[row + 1]
        st1, st2 = sin1b[row], sin1b[row + 1]
        low, high = ring(st1, z_low, idx), ring(st2, z_high, idx)
        first_p, second_p = (high, low) if outside else (low, high)
        if normals == "smooth":
            a, b = (row + 1, row) if outside else (row, row + 1)
            first_n = _xyz(sin2a * sin2b[a], cos2a * sin2b[a], cos2b[a])
            second_n = _xyz(sin2a * sin2b[b], cos2a * sin2b[b], cos2b[b])
        elif normals == "flat":
            s4, c4 = sin3b[row + 1], cos3b[row + 1]
            second_n = _xyz(sin3a * s4, cos3a * s4, c4)
            first_n = np.concatenate([out.current.reshape(1, 3), second_n[:-1]])
        else:
            first_n = second_n = np.broadcast_to(out.current, (slices + 1, 3))
        out.quad_strip(_pairs(first_p, second_p), _pairs(first_n, second_n))
    return out.mesh()


# --- gluCylinder --------------------------------------------------------------------------


def build_cylinder(base_radius: float, top_radius: float, height: float, slices: int, stacks: int,
                   normals: str = "smooth", orientation: str = "outside", current_normal=INITIAL_NORMAL) -> Mesh:
    """gluCylinder(quadric, base, top, height, slices, stacks) (GLU_FILL): z from 0 to height, no caps.

    Slice 0 on +y, toward +x; ``stacks`` quad strips of ``2 * slices``
    triangles (a cone's tip: triangles with two coincident vertices, as GL
    gets them).  Raises nothing: the caller checks GLU's conditions
    (``slices >= 2``, ``stacks >= 1``, radii and height >= 0, not all 0).
    """
    slices = min(slices, CACHE_SIZE - 1)
    outside = orientation == "outside"
    delta = _f32(base_radius - top_radius)
    length = _f32(np.sqrt(np.float64(delta * delta) + height * height))
    z_normal = delta / length
    ratio = _f32(height / np.float64(length))
    signed = np.float64(ratio) * (1.0 if outside else -1.0)
    i = np.arange(slices + 1, dtype=np.float64)
    angle = (2 * _PI * i / slices).astype(_f32)
    sin_c, cos_c = _sin_cos(angle)
    a2 = angle.astype(np.float64)
    sin2, cos2 = (signed * np.sin(a2)).astype(_f32), (signed * np.cos(a2)).astype(_f32)
    a3 = (2 * _PI * (i - 0.5) / slices).astype(_f32).astype(np.float64)
    sin3, cos3 = (signed * np.sin(a3)).astype(_f32), (signed * np.cos(a3)).astype(_f32)
    for arr in (sin_c, cos_c, sin2, cos2, sin3, cos3):
        arr[slices] = arr[0]

    out = _Stream(current_normal)
    if normals == "smooth":
        nrm = _xyz(sin2, cos2, z_normal)
    elif normals == "flat":
        nrm = _xyz(sin3, cos3, z_normal)
    else:
        nrm = None
    for row in range(stacks):
        z_low = _f32(row * height / stacks)
        z_high = _f32((row + 1) * height / stacks)
        r_low = _f32(base_radius - np.float64(delta * (_f32(row) / _f32(stacks))))
        r_high = _f32(base_radius - np.float64(delta * (_f32(row + 1) / _f32(stacks))))
        low, high = _xyz(r_low * sin_c, r_low * cos_c, z_low), _xyz(r_high * sin_c, r_high * cos_c, z_high)
        pos = _pairs(low, high) if outside else _pairs(high, low)
        n = _held(None if nrm is None else _pairs(nrm, nrm), out.current, len(pos))
        out.quad_strip(pos, n)
    return out.mesh()


# --- gluDisk and gluPartialDisk -------------------------------------------------------------


def build_partial_disk(inner: float, outer: float, slices: int, loops: int, start: float, sweep: float,
                       normals: str = "smooth", orientation: str = "outside",
                       current_normal=INITIAL_NORMAL) -> Mesh:
    """gluPartialDisk(quadric, inner, outer, slices, loops, start, sweep) (GLU_FILL), in z = 0.

    Angles in degrees clockwise from +y (GLU's sin in x, cos in y); a sweep
    past +-360 is 360, a negative one is turned around.  A fan of
    ``slices`` triangles when ``inner == 0``, then one quad strip of ``2 *
    slices`` triangles per remaining loop, outermost first.  Normal ``(0,
    0, 1)`` (``(0, 0, -1)`` inside) unless GLU_NONE.  When ``inner > outer`` GLU draws nothing:
    the mesh is one zero-area triangle at the origin, which covers no pixel (a mesh is never empty).
    """
    slices = min(slices, CACHE_SIZE - 1)
    outside = orientation == "outside"
    out = _Stream(current_normal)
    if inner > outer:  # GLU_INVALID_VALUE: GLU draws nothing; a mesh is never empty: one zero-area triangle
        out.fan(np.zeros((3, 3), dtype=_f32), np.broadcast_to(out.current, (3, 3)))
        return out.mesh()
    if sweep < -360.0 or sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start, sweep = start + sweep, -sweep
    delta = _f32(outer - inner)
    offset = _f32(start / 180.0 * _PI)
    i = np.arange(slices + 1, dtype=np.float64)
    angle = (np.float64(offset) + ((_PI * sweep) / 180.0) * i / slices).astype(_f32)
    sin_c, cos_c = _sin_cos(angle)
    if sweep == 360.0:
        sin_c[slices], cos_c[slices] = sin_c[0], cos_c[0]
    if normals != "none":
        out.current = np.array([0.0, 0.0, 1.0 if outside else -1.0], dtype=_f32)

    def radius(k: int) -> np.float32:
        return _f32(outer - np.float64(delta * (_f32(k) / _f32(loops))))

    finish = loops
    if inner == 0.0:
        finish = loops - 1
        r = radius(loops - 1)
        idx = np.arange(slices, -1, -1) if outside else np.arange(slices + 1)
        pos = np.concatenate([_xyz(0.0, 0.0, 0.0), _xyz(r * sin_c[idx], r * cos_c[idx], 0.0)])
        out.fan(pos, _held(None, out.current, len(pos)))
    for row in range(finish):
        r_low, r_high = radius(row), radius(row + 1)
        low = _xyz(r_low * sin_c, r_low * cos_c, 0.0)
        high = _xyz(r_high * sin_c, r_high * cos_c, 0.0)
        pos = _pairs(low, high) if outside else _pairs(high, low)
        out.quad_strip(pos, _held(None, out.current, len(pos)))
    return out.mesh()


def build_disk(inner: float, outer: float, slices: int, loops: int, normals: str = "smooth",
               orientation: str = "outside", current_normal=INITIAL_NORMAL) -> Mesh:
    """gluDisk(quadric, inner, outer, slices, loops): gluPartialDisk from 0 through 360 degrees (as GLU)."""
    return build_partial_disk(inner, outer, slices, loops, 0.0, 360.0, normals, orientation, current_normal)


# --- argument checks: (args in SHAPE_ARGS order) -> the cache key ---------------------------------


def _choice(name: str, value: object, allowed: tuple[str, ...]) -> str:
    if value not in allowed:
        raise GeometryError(f"{name} must be one of {', '.join(allowed)}, got {value!r}")
    return str(value)


def _count(name: str, value: object, shape: str) -> int:
    minimum = GLU_MIN_TESSELLATION[(shape, name)]
    value = check_int(name, value, -(2**63))
    if value < minimum:
        raise GeometryError(f"{name} must be >= {minimum} (GLU draws nothing otherwise), got {value}")
    return value


def _non_negative(name: str, value: object) -> float:
    value = check_float(name, value)
    if value < 0.0:
        raise GeometryError(f"{name} must be >= 0 (GLU draws nothing otherwise), got {value}")
    return value


def _state(normals, orientation) -> tuple[str, str]:
    return _choice("quadric_normals", normals, NORMALS), _choice("orientation", orientation, ORIENTATIONS)


def _sphere_args(radius, slices, stacks, normals, orientation):
    key = (_non_negative("radius", radius), _count("slices", slices, "glu_sphere"),
           _count("stacks", stacks, "glu_sphere"), *_state(normals, orientation))
    check_triangle_budget(quadric_triangles("glu_sphere", {"slices": key[1], "stacks": key[2]}),
                          f"glu_sphere(slices={key[1]}, stacks={key[2]})")
    return key


def _cylinder_args(base_radius, top_radius, height, slices, stacks, normals, orientation):
    base, top, h = (_non_negative(n, v) for n, v in (("base_radius", base_radius), ("top_radius", top_radius),
                                                     ("height", height)))
    if base == top and h == 0.0:
        raise GeometryError("glu_cylinder: base_radius == top_radius with height 0 has no side (GLU draws nothing)")
    slices, stacks = _count("slices", slices, "glu_cylinder"), _count("stacks", stacks, "glu_cylinder")
    check_triangle_budget(quadric_triangles("glu_cylinder", {"slices": slices, "stacks": stacks}),
                          f"glu_cylinder(slices={slices}, stacks={stacks})")
    return (base, top, h, slices, stacks, *_state(normals, orientation))


def _disk_numbers(shape, inner, outer, slices, loops):
    inner, outer = _non_negative("inner", inner), check_float("outer", outer)
    if not 0.0 < outer:
        raise GeometryError(f"{shape}: outer must be > 0 (GLU draws nothing otherwise), got {outer}")
    slices, loops = _count("slices", slices, shape), _count("loops", loops, shape)
    check_triangle_budget(quadric_triangles(shape, {"slices": slices, "loops": loops, "inner": inner}),
                          f"{shape}(slices={slices}, loops={loops})")
    return inner, outer, slices, loops


def _disk_args(inner, outer, slices, loops, normals, orientation):
    return (*_disk_numbers("glu_disk", inner, outer, slices, loops), *_state(normals, orientation))


def _partial_disk_args(inner, outer, slices, loops, start, sweep, normals, orientation):
    return (*_disk_numbers("glu_partial_disk", inner, outer, slices, loops), check_float("start", start),
            check_float("sweep", sweep), *_state(normals, orientation))


#: Shape -> its argument check and its builder (tutor.geometry's tables take these).
NORMALIZE = {"glu_sphere": _sphere_args, "glu_cylinder": _cylinder_args, "glu_disk": _disk_args,
             "glu_partial_disk": _partial_disk_args}
BUILD = {"glu_sphere": build_sphere, "glu_cylinder": build_cylinder, "glu_disk": build_disk,
         "glu_partial_disk": build_partial_disk}
