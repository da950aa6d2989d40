"""GLU's quadrics drawn with gluQuadricDrawStyle GLU_POINT: the GL_POINTS libGLU sends.

Written from a reading of SGI's GLU (``src/libutil/quad.c``; the facts: which
points, in which order, with which normals); no code is taken from it.  One
glBegin(GL_POINTS) per call:

* gluSphere: for each stack ``j = 0 .. stacks`` (the poles included, each pole
  ``slices`` times), ``slices`` points around, each with its smooth normal;
* gluCylinder: for each slice, its ``stacks + 1`` points from z = 0 up, after
  one normal ``(sin, cos, z)`` for the slice;
* gluDisk / gluPartialDisk: for each of ``slices`` (a partial disk:
  ``slices + 1``) angles, ``loops + 1`` points from the outer radius in, with the
  disk's one normal ``(0, 0, +-1)``.

GLU_NONE keeps the current normal (GL's initial (0, 0, 1) here).  GLU_FLAT on a
sphere or a cylinder reads tables GLU never fills (undefined; refused by
tutor.geometry.glu_lines.undefined).  GL draws each point as the one pixel its
window position falls in (glPointSize 1).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .glu import CACHE_SIZE, INITIAL_NORMAL
from .mesh import GeometryError

_f32 = np.float32
_PI = 3.14159265358979323846  # quad.c's PI


def _readonly(array: np.ndarray) -> np.ndarray:
    array = np.ascontiguousarray(array)
    array.setflags(write=False)
    return array


@dataclass(frozen=True, eq=False)
class PointMesh:
    """Points, as they are handed to GL: ``indices`` (P,) uint32 in draw order."""

    positions: np.ndarray
    normals: np.ndarray
    indices: np.ndarray
    colors: np.ndarray | None = None
    primitive = "points"

    def __post_init__(self) -> None:
        pos = np.asarray(self.positions, dtype=np.float32).reshape(-1, 3)
        nrm = np.asarray(self.normals, dtype=np.float32).reshape(-1, 3)
        idx = np.asarray(self.indices, dtype=np.uint32).reshape(-1)
        if pos.shape != nrm.shape:
            raise GeometryError(f"positions {pos.shape} and normals {nrm.shape} differ in shape")
        object.__setattr__(self, "positions", _readonly(pos))
        object.__setattr__(self, "normals", _readonly(nrm))
        object.__setattr__(self, "indices", _readonly(idx))

    @property
    def point_count(self) -> int:
        return int(self.indices.shape[0])

    @property
    def triangle_count(self) -> int:
        """Points fill no triangles (what the speed/accuracy tools and `tutor fit` count)."""
        return 0


def _sin_cos(angle: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a = angle.astype(np.float64)
    return np.sin(a).astype(_f32), np.cos(a).astype(_f32)


def _xyz(x, y, z) -> np.ndarray:
    x, y, z = np.broadcast_arrays(np.asarray(x, dtype=_f32), np.asarray(y, dtype=_f32), np.asarray(z, dtype=_f32))
    return np.stack([x, y, z], axis=-1).reshape(-1, 3)


def _mesh(pos: np.ndarray, nrm: np.ndarray) -> PointMesh:
    return PointMesh(pos, nrm, np.arange(len(pos), dtype=np.uint32))


def sphere_points(radius: float, slices: int, stacks: int, normals: str = "smooth", orientation: str = "outside",
                  current_normal=INITIAL_NORMAL) -> PointMesh:
    slices, stacks = min(slices, CACHE_SIZE - 1), min(stacks, CACHE_SIZE - 1)
    sign = _f32(1.0 if orientation == "outside" else -1.0)
    sin1a, cos1a = _sin_cos((2 * _PI * np.arange(slices, dtype=np.float64) / slices).astype(_f32))
    angle_b = (_PI * np.arange(stacks + 1, dtype=np.float64) / stacks).astype(_f32)
    sin_b, cos_b = _sin_cos(angle_b)
    sin2b, cos2b = sin_b * sign, cos_b * sign
    sin1b = (radius * np.sin(angle_b.astype(np.float64))).astype(_f32)
    cos1b = (radius * np.cos(angle_b.astype(np.float64))).astype(_f32)
    sin1b[0] = sin1b[stacks] = 0.0
    pos = np.concatenate([_xyz(sin1b[j] * sin1a, sin1b[j] * cos1a, cos1b[j]) for j in range(stacks + 1)])
    if normals == "none":
        nrm = np.broadcast_to(np.asarray(current_normal, dtype=_f32), pos.shape)
    else:
        nrm = np.concatenate([_xyz(sin1a * sin2b[j], cos1a * sin2b[j], cos2b[j]) for j in range(stacks + 1)])
    return _mesh(pos, nrm)


def cylinder_points(base_radius: float, top_radius: float, height: float, slices: int, stacks: int,
                    normals: str = "smooth", orientation: str = "outside", current_normal=INITIAL_NORMAL) -> PointMesh:
    slices = min(slices, CACHE_SIZE - 1)
    delta = _f32(base_radius - top_radius)
    length = _f32(np.sqrt(np.float64(delta * delta) + height * height))
    z_normal = delta / length
    ratio = _f32(height / np.float64(length))
    signed = np.float64(ratio) * (1.0 if orientation == "outside" else -1.0)
    angle = (2 * _PI * np.arange(slices, dtype=np.float64) / slices).astype(_f32)
    sin_c, cos_c = _sin_cos(angle)
    a2 = angle.astype(np.float64)
    sin2, cos2 = (signed * np.sin(a2)).astype(_f32), (signed * np.cos(a2)).astype(_f32)
    js = range(stacks + 1)
    z = [_f32(k * height / stacks) for k in js]
    r = [_f32(base_radius - np.float64(delta * (_f32(k) / _f32(stacks)))) for k in js]
    pos = np.concatenate([_xyz([x * sin_c[i] for x in r], [x * cos_c[i] for x in r], z) for i in range(slices)])
    if normals == "none":
        nrm = np.broadcast_to(np.asarray(current_normal, dtype=_f32), pos.shape)
    else:
        nrm = np.repeat(_xyz(sin2, cos2, z_normal), stacks + 1, axis=0)
    return _mesh(pos, nrm)


def partial_disk_points(inner: float, outer: float, slices: int, loops: int, start: float, sweep: float,
                        normals: str = "smooth", orientation: str = "outside",
                        current_normal=INITIAL_NORMAL) -> PointMesh:
    slices = min(slices, CACHE_SIZE - 1)
    if sweep < -360.0 or sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start, sweep = start + sweep, -sweep
    slices2 = slices if sweep == 360.0 else slices + 1
    delta = _f32(outer - inner)
    offset = _f32(start / 180.0 * _PI)
    i = np.arange(slices + 1, dtype=np.float64)
    sin_c, cos_c = _sin_cos((np.float64(offset) + ((_PI * sweep) / 180.0) * i / slices).astype(_f32))
    r = [_f32(outer - np.float64(delta * (_f32(k) / _f32(loops)))) for k in range(loops + 1)]
    pos = np.concatenate([_xyz([x * sin_c[c] for x in r], [x * cos_c[c] for x in r], 0.0) for c in range(slices2)])
    n = current_normal if normals == "none" else (0.0, 0.0, 1.0 if orientation == "outside" else -1.0)
    return _mesh(pos, np.broadcast_to(np.asarray(n, dtype=_f32), pos.shape))


def disk_points(inner: float, outer: float, slices: int, loops: int, normals: str = "smooth",
                orientation: str = "outside", current_normal=INITIAL_NORMAL) -> PointMesh:
    return partial_disk_points(inner, outer, slices, loops, 0.0, 360.0, normals, orientation, current_normal)


BUILD = {"glu_sphere": sphere_points, "glu_cylinder": cylinder_points, "glu_disk": disk_points,
         "glu_partial_disk": partial_disk_points}
