"""The glutWire* shapes as freeglut 3.x draws them: line segments over the solids' own vertices.

Written from a reading of freeglut 3.4.0's ``src/fg_geometry.c`` and ``src/fg_teapot.c``
(the facts; no code is taken from them).  freeglut's wire shapes use the very vertices and
normals of the solid ones (the same generator), drawn with other index lists:

* the cube, the platonic solids and the rhombic dodecahedron: one GL_LINE_LOOP per face over
  its corners (the solids' face-major vertices, ``k`` per face);
* the sphere: ``slices`` GL_LINE_STRIPs from the north pole down one meridian to the south
  pole (``0, 1 + i, 1 + i + slices, ..., n - 1``), then ``stacks - 1`` GL_LINE_LOOPs, one per
  ring of latitude;
* the cone: one GL_LINES of ``slices`` segments from the first side ring to the last (the
  tip), then ``stacks`` GL_LINE_LOOPs, side rings 0 .. stacks - 1;
* the cylinder: the same GL_LINES (first to last side ring), then ``stacks + 1`` loops, side
  rings 0 .. stacks;
* the torus: ``rings`` GL_LINE_LOOPs around the tube (vertex ``ring * sides + side``, sides in
  order), then ``sides`` loops along the rings;
* the teapot: its patches evaluated on a 10 x 10 grid (``GLUT_WIRE_N_SUBDIV``; the solid's is
  8 x 8), each patch a GL_LINE_STRIP along each column, then each patch one along each row.

A strip or a loop is kept here as its segments in order (a loop's last segment goes back to
its first vertex): GL rasterizes a strip segment by segment, and the last vertex of each
segment is the one flat shading takes its color from, as for GL_LINES.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import glut, platonic
from .mesh import GeometryError
from .teapot_bezier import teapot_grid

#: glutWireTeapot's grid (GLUT_WIRE_N_SUBDIV in fg_teapot.c)
TEAPOT_WIRE_SUBDIV = 10


def _readonly(array: np.ndarray) -> np.ndarray:
    array = np.ascontiguousarray(array)
    array.setflags(write=False)
    return array


@dataclass(frozen=True, eq=False)
class LineMesh:
    """Indexed line segments, as they are handed to GL: ``indices`` (L, 2) uint32 in draw order."""

    positions: np.ndarray
    normals: np.ndarray
    indices: np.ndarray
    colors: np.ndarray | None = None
    primitive = "lines"

    def __post_init__(self) -> None:
        pos = np.asarray(self.positions, dtype=np.float32).reshape(-1, 3)
        nrm = np.asarray(self.normals, dtype=np.float32).reshape(-1, 3)
        idx = np.asarray(self.indices, dtype=np.uint32).reshape(-1, 2)
        if pos.shape != nrm.shape:
            raise GeometryError(f"positions {pos.shape} and normals {nrm.shape} differ in shape")
        if idx.size and int(idx.max()) >= len(pos):
            raise GeometryError(f"indices refer to vertex {int(idx.max())} of {len(pos)}")
        object.__setattr__(self, "positions", _readonly(pos))
        object.__setattr__(self, "normals", _readonly(nrm))
        object.__setattr__(self, "indices", _readonly(idx))
        if self.colors is not None:
            object.__setattr__(self, "colors", _readonly(np.asarray(self.colors, dtype=np.float32)))

    @property
    def segment_count(self) -> int:
        return int(self.indices.shape[0])

    @property
    def triangle_count(self) -> int:
        """Lines fill no triangles (what the speed/accuracy tools and `tutor fit` count)."""
        return 0


def strips(rows: np.ndarray) -> np.ndarray:
    """The segments of GL_LINE_STRIPs, one a row: (P, k) -> (P * (k - 1), 2)."""
    rows = np.asarray(rows).reshape(len(rows), -1)
    return np.stack([rows[:, :-1], rows[:, 1:]], axis=-1).reshape(-1, 2)


def loops(rows: np.ndarray) -> np.ndarray:
    """The segments of GL_LINE_LOOPs, one a row: (P, k) -> (P * k, 2), each loop closed."""
    rows = np.asarray(rows).reshape(len(rows), -1)
    return np.stack([rows, np.roll(rows, -1, axis=1)], axis=-1).reshape(-1, 2)


def _on(solid, segments: np.ndarray) -> LineMesh:
    return LineMesh(solid.positions, solid.normals, segments)


def wire_sphere(radius: float, slices: int, stacks: int) -> LineMesh:
    solid = glut.build_sphere(radius, slices, stacks)
    n = solid.vertex_count
    i, j = np.arange(slices)[:, None], np.arange(stacks - 1)[None, :]
    meridians = np.concatenate([np.zeros((slices, 1), int), 1 + i + j * slices, np.full((slices, 1), n - 1)], axis=1)
    rings = 1 + np.arange(stacks - 1)[:, None] * slices + np.arange(slices)[None, :]
    return _on(solid, np.concatenate([strips(meridians), loops(rings).reshape(-1, 2)]))


def _side_lines(slices: int, stacks: int) -> np.ndarray:
    """The cone's and the cylinder's GL_LINES: first side ring to the last (stacks + 1 rings up)."""
    i = np.arange(slices)
    return np.stack([1 + i + slices, 1 + i + (stacks + 1) * slices], axis=1)


def _side_rings(slices: int, count: int) -> np.ndarray:
    return 1 + (np.arange(count)[:, None] + 1) * slices + np.arange(slices)[None, :]


def wire_cone(base: float, height: float, slices: int, stacks: int) -> LineMesh:
    solid = glut.build_cone(base, height, slices, stacks)
    return _on(solid, np.concatenate([_side_lines(slices, stacks), loops(_side_rings(slices, stacks))]))


def wire_cylinder(radius: float, height: float, slices: int, stacks: int) -> LineMesh:
    solid = glut.build_cylinder(radius, height, slices, stacks)
    return _on(solid, np.concatenate([_side_lines(slices, stacks), loops(_side_rings(slices, stacks + 1))]))


def wire_torus(inner_radius: float, outer_radius: float, sides: int, rings: int) -> LineMesh:
    solid = glut.build_torus(inner_radius, outer_radius, sides, rings)
    grid = np.arange(rings)[:, None] * sides + np.arange(sides)[None, :]  # [ring, side]
    return _on(solid, np.concatenate([loops(grid), loops(grid.T)]))


def _faces(solid, corners: int) -> LineMesh:
    return _on(solid, loops(np.arange(solid.vertex_count).reshape(-1, corners)))


def wire_teapot(size: float) -> LineMesh:
    n = TEAPOT_WIRE_SUBDIV
    positions, normals = teapot_grid(size, n)
    patches = len(positions) // (n * n)
    grid = np.arange(patches * n * n).reshape(patches, n, n)  # [patch, row, column]
    columns = grid.transpose(0, 2, 1).reshape(-1, n)  # each patch: for each column, down its rows
    rows = grid.reshape(-1, n)
    return LineMesh(positions, normals, np.concatenate([strips(columns), strips(rows)]))


_WIRE = {
    "sphere": wire_sphere,
    "cone": wire_cone,
    "cylinder": wire_cylinder,
    "torus": wire_torus,
    "teapot": wire_teapot,
    "cube": lambda size: _faces(platonic.build_cube(size), 4),
    "tetrahedron": lambda: _faces(platonic.build_tetrahedron(), 3),
    "octahedron": lambda: _faces(platonic.build_octahedron(), 3),
    "dodecahedron": lambda: _faces(platonic.build_dodecahedron(), 5),
    "icosahedron": lambda: _faces(platonic.build_icosahedron(), 3),
    "rhombic_dodecahedron": lambda: _faces(platonic.build_rhombic_dodecahedron(), 4),
}
WIRE_SHAPES = tuple(_WIRE)


def wire_mesh(shape: str, args: tuple) -> LineMesh:
    """glutWire<Shape>(args...): ``args`` the checked GLUT arguments in GLUT's order."""
    if shape not in _WIRE:
        raise GeometryError(f"{shape} has no glutWire form; the wire shapes are {', '.join(WIRE_SHAPES)}")
    return _WIRE[shape](*args)


def lines(vertices, normals=None, colors=None) -> LineMesh:
    """A scene's own line segments, as ``glBegin(GL_LINES)`` draws them: vertices two a segment,
    ``[x, y]`` meaning ``z = 0``; normals as given (none: GL's initial current normal, (0, 0, 1));
    colors RGBA per vertex (RGB gets alpha 1)."""
    pos = np.asarray(vertices, dtype=np.float64)
    if pos.ndim != 2 or pos.shape[1] not in (2, 3) or len(pos) == 0 or len(pos) % 2:
        raise GeometryError(f"line vertices must be [x, y, z] or [x, y] and come in twos, got {pos.shape}")
    if not np.all(np.isfinite(pos)):
        raise GeometryError("line vertices must be finite")
    if pos.shape[1] == 2:
        pos = np.concatenate([pos, np.zeros((len(pos), 1))], axis=1)
    n = len(pos)
    nrm = np.tile((0.0, 0.0, 1.0), (n, 1)) if normals is None else np.asarray(normals, dtype=np.float64)
    if nrm.shape != (n, 3):
        raise GeometryError(f"normals must be one [x, y, z] per vertex ({n}), got {nrm.shape}")
    col = None
    if colors is not None:
        col = np.asarray(colors, dtype=np.float64)
        if col.ndim != 2 or col.shape[0] != n or col.shape[1] not in (3, 4):
            raise GeometryError(f"colors must be one RGB or RGBA per vertex ({n}), got {col.shape}")
        if col.shape[1] == 3:
            col = np.concatenate([col, np.ones((n, 1))], axis=1)
    return LineMesh(pos, nrm, np.arange(n).reshape(-1, 2), col)
