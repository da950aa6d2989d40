"""GLU's quadrics drawn with gluQuadricDrawStyle GLU_LINE or GLU_SILHOUETTE: the line strips libGLU sends.

Written from a reading of SGI's GLU (``src/libutil/quad.c``; the facts: which
strips, in which order, with which normals and float arithmetic); no code is
taken from it.  Every strip is a GL_LINE_STRIP, kept as its segments in order
(tutor.geometry.wire's LineMesh), each vertex with the normal GL holds when it
is given:

* gluSphere, GLU_LINE and GLU_SILHOUETTE alike: the rings of latitude
  ``j = 1 .. stacks - 1`` (``slices + 1`` vertices each, the first repeated
  last), then ``slices`` meridians from the north pole to the south one;
* gluCylinder, GLU_LINE: the rings ``j = 1 .. stacks - 1``, then the rings at
  ``z = 0`` and ``z = height``, then ``slices`` lines along the side, each with
  one normal ``(sin, cos, 0)`` set before it; GLU_SILHOUETTE: the same without
  the inner rings;
* gluDisk / gluPartialDisk, GLU_LINE: the ``loops + 1`` rings from the outer
  radius in, then the radial lines (``slices`` of them for a whole disk,
  ``slices + 1`` for a partial one); a disk whose inner radius is its outer one
  is one ring.  GLU_SILHOUETTE: a partial disk's two straight edges, then the
  outer and the inner ring.  The disk's normal is set once, ``(0, 0, +-1)``.

With GLU_NONE every vertex keeps the current normal (GL's initial (0, 0, 1)
here).  With GLU_FLAT a sphere's and a cylinder's GLU_SILHOUETTE reads normal
tables GLU never filled (``needCache2`` is only set for GLU_LINE): undefined,
so refused here (:func:`undefined`).  Orientation GLU_INSIDE only turns the
normals round: the strips are the same.
"""
from __future__ import annotations

import numpy as np

from .glu import CACHE_SIZE, INITIAL_NORMAL
from .mesh import GeometryError
from .wire import LineMesh

_f32 = np.float32
_PI = 3.14159265358979323846  # quad.c's PI


def _sin_cos(angle: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """SIN/COS of float angles, in double, stored as float (as GLU's caches)."""
    a = angle.astype(np.float64)
    return np.sin(a).astype(_f32), np.cos(a).astype(_f32)


def _xyz(x, y, z) -> np.ndarray:
    x, y, z = np.broadcast_arrays(np.asarray(x, dtype=_f32), np.asarray(y, dtype=_f32), np.asarray(z, dtype=_f32))
    return np.stack([x, y, z], axis=-1).reshape(-1, 3)

#: gluQuadricDrawStyle's styles drawn as lines (GLU_FILL is tutor.geometry.glu's).
LINE_STYLES = ("line", "silhouette")
#: The styles drawn by :func:`quadric_lines`: the lines, and GLU_POINT's points (tutor.geometry.glu_points).
STYLES = LINE_STYLES + ("points",)


class _Strips:
    """GL_LINE_STRIPs as GLU sends them: vertices with their normals, segments in order."""

    def __init__(self, current_normal) -> None:
        self.current = np.asarray(current_normal, dtype=_f32).reshape(3)
        self.positions: list[np.ndarray] = []
        self.normals: list[np.ndarray] = []
        self.segments: list[np.ndarray] = []
        self.count = 0

    def strip(self, pos: np.ndarray, nrm: np.ndarray | None) -> None:
        """One strip of (n, 3) positions; ``nrm`` one normal per vertex, or None: all keep the current one."""
        pos = np.asarray(pos, dtype=_f32).reshape(-1, 3)
        nrm = np.broadcast_to(self.current, pos.shape) if nrm is None else \
            np.broadcast_to(np.asarray(nrm, dtype=_f32).reshape(-1, 3), pos.shape)
        k = np.arange(len(pos) - 1)
        self.segments.append(self.count + np.stack([k, k + 1], axis=1))
        self.positions.append(pos)
        self.normals.append(np.array(nrm))
        self.count += len(pos)
        self.current = self.normals[-1][-1]

    def mesh(self) -> LineMesh:
        return LineMesh(np.concatenate(self.positions), np.concatenate(self.normals),
                        np.concatenate(self.segments).astype(np.uint32))


def undefined(shape: str, style: str, normals: str) -> str | None:
    """Why libGLU's drawing in this style is undefined (it reads normals it never computed), or None."""
    if style in ("silhouette", "points") and normals == "flat" and shape in ("glu_sphere", "glu_cylinder"):
        glu_name = {"silhouette": "GLU_SILHOUETTE", "points": "GLU_POINT"}[style]
        return (f"{shape} with {glu_name} and GLU_FLAT: GLU reads normal tables it never fills "
                "(undefined)")
    return None


def sphere_lines(radius: float, slices: int, stacks: int, normals: str = "smooth", orientation: str = "outside",
                 style: str = "line", current_normal=INITIAL_NORMAL) -> LineMesh:
    """gluSphere in GLU_LINE or GLU_SILHOUETTE (the same lines): rings of latitude, then meridians."""
    slices, stacks = min(slices, CACHE_SIZE - 1), min(stacks, CACHE_SIZE - 1)
    sign = _f32(1.0 if orientation == "outside" else -1.0)
    i = np.arange(slices + 1, dtype=np.float64)
    j = np.arange(stacks + 1, dtype=np.float64)
    sin1a, cos1a = _sin_cos((2 * _PI * i / slices).astype(_f32))
    sin1a[slices], cos1a[slices] = sin1a[0], cos1a[0]
    angle_b = (_PI * j / stacks).astype(_f32)
    sin_b, cos_b = _sin_cos(angle_b)
    sin2b, cos2b = sin_b * sign, cos_b * sign
    sin1b = (radius * np.sin(angle_b.astype(np.float64))).astype(_f32)
    cos1b = (radius * np.cos(angle_b.astype(np.float64))).astype(_f32)
    sin1b[0] = sin1b[stacks] = 0.0
    sin3a, cos3a = _sin_cos((2 * _PI * (i - 0.5) / slices).astype(_f32))
    sin3a[slices], cos3a[slices] = sin3a[0], cos3a[0]
    s3b, c3b = _sin_cos((_PI * (j - 0.5) / stacks).astype(_f32))
    sin3b, cos3b = s3b * sign, c3b * sign

    out = _Strips(current_normal)
    for row in range(1, stacks):
        pos = _xyz(sin1b[row] * sin1a, sin1b[row] * cos1a, cos1b[row])
        nrm = None
        if normals == "smooth":
            nrm = _xyz(sin1a * sin2b[row], cos1a * sin2b[row], cos2b[row])
        elif normals == "flat":
            nrm = _xyz(sin3a * sin2b[row], cos3a * sin2b[row], cos2b[row])
        out.strip(pos, nrm)
    for col in range(slices):
        pos = _xyz(sin1a[col] * sin1b, cos1a[col] * sin1b, cos1b)
        nrm = None
        if normals == "smooth":
            nrm = _xyz(sin1a[col] * sin2b, cos1a[col] * sin2b, cos2b)
        elif normals == "flat":
            nrm = _xyz(sin1a[col] * sin3b, cos1a[col] * sin3b, cos3b)
        out.strip(pos, nrm)
    return out.mesh()


def cylinder_lines(base_radius: float, top_radius: float, height: float, slices: int, stacks: int,
                   normals: str = "smooth", orientation: str = "outside", style: str = "line",
                   current_normal=INITIAL_NORMAL) -> LineMesh:
    """gluCylinder in GLU_LINE (inner rings, end rings, side lines) or GLU_SILHOUETTE (no inner rings)."""
    slices = min(slices, CACHE_SIZE - 1)
    delta = _f32(base_radius - top_radius)
    length = _f32(np.sqrt(np.float64(delta * delta) + height * height))
    z_normal = delta / length
    ratio = _f32(height / np.float64(length))
    signed = np.float64(ratio) * (1.0 if orientation == "outside" else -1.0)
    i = np.arange(slices + 1, dtype=np.float64)
    angle = (2 * _PI * i / slices).astype(_f32)
    sin_c, cos_c = _sin_cos(angle)
    a2 = angle.astype(np.float64)
    sin2, cos2 = (signed * np.sin(a2)).astype(_f32), (signed * np.cos(a2)).astype(_f32)
    a3 = (2 * _PI * (i - 0.5) / slices).astype(_f32).astype(np.float64)
    sin3, cos3 = (signed * np.sin(a3)).astype(_f32), (signed * np.cos(a3)).astype(_f32)
    for arr in (sin_c, cos_c, sin2, cos2, sin3, cos3):
        arr[slices] = arr[0]

    def z(row: int) -> np.float32:
        return _f32(row * height / stacks)

    def r(row: int) -> np.float32:
        return _f32(base_radius - np.float64(delta * (_f32(row) / _f32(stacks))))

    ring_n = {"smooth": (sin2, cos2), "flat": (sin3, cos3)}.get(normals)
    out = _Strips(current_normal)
    rows = (list(range(1, stacks)) if style == "line" else []) + [0, stacks]
    for row in rows:
        pos = _xyz(r(row) * sin_c, r(row) * cos_c, z(row))
        out.strip(pos, None if ring_n is None else _xyz(ring_n[0], ring_n[1], z_normal))
    js = range(stacks + 1)
    for col in range(slices):
        pos = _xyz([r(k) * sin_c[col] for k in js], [r(k) * cos_c[col] for k in js], [z(k) for k in js])
        out.strip(pos, None if normals == "none" else _xyz(sin2[col], cos2[col], 0.0))
    return out.mesh()


def partial_disk_lines(inner: float, outer: float, slices: int, loops: int, start: float, sweep: float,
                       normals: str = "smooth", orientation: str = "outside", style: str = "line",
                       current_normal=INITIAL_NORMAL) -> LineMesh:
    """gluPartialDisk in GLU_LINE (rings, then radial lines) or GLU_SILHOUETTE (the outline)."""
    slices = min(slices, CACHE_SIZE - 1)
    if sweep < -360.0 or sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start, sweep = start + sweep, -sweep
    slices2 = slices if sweep == 360.0 else slices + 1
    delta = _f32(outer - inner)
    offset = _f32(start / 180.0 * _PI)
    i = np.arange(slices + 1, dtype=np.float64)
    angle = (np.float64(offset) + ((_PI * sweep) / 180.0) * i / slices).astype(_f32)
    sin_c, cos_c = _sin_cos(angle)
    if sweep == 360.0:
        sin_c[slices], cos_c[slices] = sin_c[0], cos_c[0]
    out = _Strips(current_normal)
    if normals != "none":
        out.current = np.array([0.0, 0.0, 1.0 if orientation == "outside" else -1.0], dtype=_f32)

    def radius(k: int) -> np.float32:
        return _f32(outer - np.float64(delta * (_f32(k) / _f32(loops))))

    def ring(k: int) -> None:
        out.strip(_xyz(radius(k) * sin_c, radius(k) * cos_c, 0.0), None)

    def radial(col: int) -> None:
        rs = [radius(k) for k in range(loops + 1)]
        out.strip(_xyz([x * sin_c[col] for x in rs], [x * cos_c[col] for x in rs], 0.0), None)

    if style == "line":
        if inner == outer:  # one ring, at the (double) inner radius
            s64, c64 = sin_c.astype(np.float64), cos_c.astype(np.float64)
            out.strip(_xyz((inner * s64).astype(_f32), (inner * c64).astype(_f32), 0.0), None)
            return out.mesh()
        for k in range(loops + 1):
            ring(k)
        for col in range(slices2):
            radial(col)
        return out.mesh()
    if sweep < 360.0:
        radial(0)
        radial(slices)
    ring(0)
    if inner != outer:
        ring(loops)
    return out.mesh()


def disk_lines(inner: float, outer: float, slices: int, loops: int, normals: str = "smooth",
               orientation: str = "outside", style: str = "line", current_normal=INITIAL_NORMAL) -> LineMesh:
    """gluDisk in GLU_LINE or GLU_SILHOUETTE: gluPartialDisk from 0 through 360 degrees (as GLU)."""
    return partial_disk_lines(inner, outer, slices, loops, 0.0, 360.0, normals, orientation, style, current_normal)


_BUILD = {"glu_sphere": sphere_lines, "glu_cylinder": cylinder_lines, "glu_disk": disk_lines,
          "glu_partial_disk": partial_disk_lines}


def quadric_lines(shape: str, key: tuple, style: str):
    """The lines (a LineMesh) or, for ``"points"``, the points (a glu_points.PointMesh) of quadric ``shape``
    drawn in ``style``; ``key`` its checked arguments in the scene's order (tutor.geometry.glu.NORMALIZE's),
    the quadric's normals and orientation last."""
    from . import glu_points

    if style not in STYLES:
        raise GeometryError(f"draw_style must be one of {', '.join(STYLES)} to draw lines or points, got {style!r}")
    why = undefined(shape, style, key[-2])
    if why is not None:
        raise GeometryError(why)
    if shape in ("glu_disk", "glu_partial_disk") and key[0] > key[1]:
        raise GeometryError(f"{shape}: inner {key[0]:g} is more than outer {key[1]:g}: GLU draws nothing, and the "
                            f"tutor draws no {style} for it (take draw_style fill)")
    if style == "points":
        return glu_points.BUILD[shape](*key)
    return _BUILD[shape](*key, style=style)
