"""The plain mesh container, the geometry error and argument checks.

Nothing here touches OpenGL: a :class:`Mesh` is numpy arrays only, ready to
be uploaded by whichever renderer draws it.
"""
from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Literal

import numpy as np

#: Most triangles any single mesh may have; larger requests raise GeometryError.
MAX_TRIANGLES = 2_000_000

FrontFace = Literal["ccw", "cw"]


class GeometryError(ValueError):
    """An argument a shape cannot be built from (the message names it and the limit)."""


def _readonly(array: np.ndarray) -> np.ndarray:
    array = np.ascontiguousarray(array)
    array.setflags(write=False)
    return array


@dataclass(frozen=True, eq=False)
class Mesh:
    """An indexed triangle mesh, exactly as it is handed to GL.

    Attributes
    ----------
    positions : (N, 3) float32
        Vertex positions, in the vertex-array order freeglut uses.
    normals : (N, 3) float32
        One normal per vertex; unit length for the GLUT solids except the
        icosahedron and 8 faces of the rhombic dodecahedron (freeglut's
        tables: lengths 0.9575 and sqrt(1/2)); as given for ``triangles``.
    indices : (M, 3) uint32
        Triangles as GL rasterizes them, in draw order; within each triangle
        the vertices are in GL's order, so the last one is the provoking
        vertex that GL_FLAT shading takes its color from.
    front_face : "ccw" or "cw"
        Winding of the front faces seen from outside; ``"cw"`` only for the
        teapot, whose patches freeglut draws clockwise (without calling
        glFrontFace).
    colors : (N, 4) float32 or None
        Per-vertex RGBA, only for meshes made by :func:`triangles`; None for
        the GLUT solids.

    The arrays are read-only: meshes are cached and shared between the
    objects that draw them.
    """

    positions: np.ndarray
    normals: np.ndarray
    indices: np.ndarray
    front_face: FrontFace = "ccw"
    colors: np.ndarray | None = None

    def __post_init__(self) -> None:
        pos = np.asarray(self.positions, dtype=np.float32).reshape(-1, 3)
        nrm = np.asarray(self.normals, dtype=np.float32).reshape(-1, 3)
        idx = np.asarray(self.indices, dtype=np.uint32).reshape(-1, 3)
        if pos.shape != nrm.shape:
            raise GeometryError(f"positions {pos.shape} and normals {nrm.shape} differ in shape")
        if idx.size and int(idx.max()) >= len(pos):
            raise GeometryError(f"indices refer to vertex {int(idx.max())} of {len(pos)}")
        if self.front_face not in ("ccw", "cw"):
            raise GeometryError(f"front_face must be 'ccw' or 'cw', not {self.front_face!r}")
        object.__setattr__(self, "positions", _readonly(pos))
        object.__setattr__(self, "normals", _readonly(nrm))
        object.__setattr__(self, "indices", _readonly(idx))
        if self.colors is not None:
            col = np.asarray(self.colors, dtype=np.float32)
            if col.shape != (len(pos), 4):
                raise GeometryError(f"colors must be ({len(pos)}, 4) RGBA, not {col.shape}")
            object.__setattr__(self, "colors", _readonly(col))

    @property
    def vertex_count(self) -> int:
        """Number of vertices N (int)."""
        return int(self.positions.shape[0])

    @property
    def triangle_count(self) -> int:
        """Number of triangles M (int), degenerate ones included."""
        return int(self.indices.shape[0])

    def triangle_vertices(self) -> np.ndarray:
        """Positions of every triangle's corners, (M, 3, 3) float32, in draw order."""
        return self.positions[self.indices]

    def triangle_normals(self) -> np.ndarray:
        """Normals of every triangle's corners, (M, 3, 3) float32, in draw order."""
        return self.normals[self.indices]


# --- argument checks -------------------------------------------------------


def check_int(name: str, value: object, minimum: int) -> int:
    """Return ``value`` as int; GeometryError unless it is an integer >= ``minimum``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        if isinstance(value, numbers.Real) and float(value).is_integer():
            value = int(value)
        else:
            raise GeometryError(f"{name} must be an integer, got {value!r}")
    value = int(value)
    if value < minimum:
        raise GeometryError(f"{name} must be >= {minimum} (freeglut draws nothing otherwise), got {value}")
    return value


def check_float(name: str, value: object) -> float:
    """Return ``value`` as a finite float; GeometryError otherwise."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise GeometryError(f"{name} must be a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise GeometryError(f"{name} must be finite, got {value}")
    return value


def check_triangle_budget(count: int, what: str) -> None:
    """GeometryError if ``count`` triangles exceed :data:`MAX_TRIANGLES`."""
    if count > MAX_TRIANGLES:
        raise GeometryError(
            f"{what} would build {count:,} triangles, more than the limit of {MAX_TRIANGLES:,}"
        )


# --- GL primitive assembly ---------------------------------------------------


def strips_to_triangles(strips: np.ndarray) -> np.ndarray:
    """Triangles GL assembles from triangle strips, in GL's order.

    Parameters
    ----------
    strips : (P, L) integer
        P strips of L indices each, drawn one after the other.

    Returns
    -------
    (P * (L - 2), 3) uint32
        Strip triangle k is ``(s[k], s[k+1], s[k+2])`` for even k and
        ``(s[k+1], s[k], s[k+2])`` for odd k (the GL rule that keeps the
        winding; the provoking vertex ``s[k+2]`` stays last). Degenerate
        triangles (repeated indices) are kept: GL draws them too.
    """
    strips = np.asarray(strips)
    n_strips, length = strips.shape
    out = np.empty((n_strips, length - 2, 3), dtype=np.uint32)
    out[:, :, 0] = strips[:, :-2]
    out[:, :, 1] = strips[:, 1:-1]
    out[:, :, 2] = strips[:, 2:]
    odd = np.arange(1, length - 2, 2)
    out[:, 1::2, 0] = strips[:, odd + 1]
    out[:, 1::2, 1] = strips[:, odd]
    return out.reshape(-1, 3)
