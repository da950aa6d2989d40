"""The cube, the platonic solids and the rhombic dodecahedron, as freeglut 3.x draws them.

The vertex, face-normal and face tables below are data transcribed from
freeglut 3.4.0, ``src/fg_geometry.c`` (https://github.com/freeglut/freeglut,
tag v3.4.0; the values are unchanged up to 3.8). freeglut stores them in
single precision, so they are kept as float32 here too.

How freeglut draws them (and so how the meshes are laid out): every face gets
its own copy of its corner vertices, all carrying the face normal; faces are
emitted in table order with their corners in table order. Triangular faces
are drawn with ``glDrawArrays(GL_TRIANGLES)``; quads and pentagons are split
by an index list, quad ``(0, 1, 2, 3)`` into ``(0, 1, 2), (0, 2, 3)`` and
pentagon ``(0, 1, 2, 3, 4)`` into ``(0, 1, 2), (0, 2, 4), (4, 2, 3)``, and
drawn with ``glDrawElements(GL_TRIANGLES)``. All faces wind counter-clockwise.

A quirk kept for parity: two of freeglut's normal tables are not
normalized, the icosahedron's (every normal has length 0.9575) and the
rhombic dodecahedron's 8 slanted faces (length sqrt(1/2)); GL lights with
them as given unless GL_NORMALIZE is on, so those faces are drawn darker
than their orientation alone would give. The other tables are unit.
"""
from __future__ import annotations

import numpy as np

from .mesh import Mesh

_f32 = np.float32

# --- cube (freeglut cube_v, cube_n, cube_vi) -------------------------------
CUBE_VERTICES = np.array(
    [
        [0.5, 0.5, 0.5], [-0.5, 0.5, 0.5], [-0.5, -0.5, 0.5], [0.5, -0.5, 0.5],
        [0.5, -0.5, -0.5], [0.5, 0.5, -0.5], [-0.5, 0.5, -0.5], [-0.5, -0.5, -0.5],
    ],
    dtype=_f32,
)
CUBE_NORMALS = np.array(
    [[0, 0, 1], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, -1]], dtype=_f32
)
CUBE_FACES = np.array(
    [[0, 1, 2, 3], [0, 3, 4, 5], [0, 5, 6, 1], [1, 6, 7, 2], [7, 4, 3, 2], [4, 7, 6, 5]]
)

# --- dodecahedron (freeglut dodecahedron_v, _n, _vi) -----------------------
_X = 0.61803398875  # (sqrt(5) - 1) / 2
_Z = 1.61803398875  # (sqrt(5) + 1) / 2
DODECAHEDRON_VERTICES = np.array(
    [
        [0.0, _Z, _X], [-1.0, 1.0, 1.0], [-_X, 0.0, _Z], [_X, 0.0, _Z], [1.0, 1.0, 1.0],
        [0.0, _Z, -_X], [1.0, 1.0, -1.0], [_X, 0.0, -_Z], [-_X, 0.0, -_Z], [-1.0, 1.0, -1.0],
        [0.0, -_Z, _X], [1.0, -1.0, 1.0], [-1.0, -1.0, 1.0], [0.0, -_Z, -_X], [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0], [_Z, -_X, 0.0], [_Z, _X, 0.0], [-_Z, _X, 0.0], [-_Z, -_X, 0.0],
    ],
    dtype=_f32,
)
_A = 0.525731112119
_B = 0.850650808354
DODECAHEDRON_NORMALS = np.array(
    [
        [0.0, _A, _B], [0.0, _A, -_B], [0.0, -_A, _B], [0.0, -_A, -_B],
        [_B, 0.0, _A], [-_B, 0.0, _A], [_B, 0.0, -_A], [-_B, 0.0, -_A],
        [_A, _B, 0.0], [_A, -_B, 0.0], [-_A, _B, 0.0], [-_A, -_B, 0.0],
    ],
    dtype=_f32,
)
DODECAHEDRON_FACES = np.array(
    [
        [0, 1, 2, 3, 4], [5, 6, 7, 8, 9], [10, 11, 3, 2, 12], [13, 14, 8, 7, 15],
        [3, 11, 16, 17, 4], [2, 1, 18, 19, 12], [7, 6, 17, 16, 15], [8, 14, 19, 18, 9],
        [17, 6, 5, 0, 4], [16, 11, 10, 13, 15], [18, 1, 0, 5, 9], [19, 14, 13, 10, 12],
    ]
)

# --- icosahedron (freeglut icosahedron_v, _n, _vi) -------------------------
ICOSAHEDRON_VERTICES = np.array(
    [
        [1.0, 0.0, 0.0],
        [0.447213595500, 0.894427191000, 0.0],
        [0.447213595500, 0.276393202252, 0.850650808354],
        [0.447213595500, -0.723606797748, 0.525731112119],
        [0.447213595500, -0.723606797748, -0.525731112119],
        [0.447213595500, 0.276393202252, -0.850650808354],
        [-0.447213595500, -0.894427191000, 0.0],
        [-0.447213595500, -0.276393202252, 0.850650808354],
        [-0.447213595500, 0.723606797748, 0.525731112119],
        [-0.447213595500, 0.723606797748, -0.525731112119],
        [-0.447213595500, -0.276393202252, -0.850650808354],
        [-1.0, 0.0, 0.0],
    ],
    dtype=_f32,
)
ICOSAHEDRON_NORMALS = np.array(
    [
        [0.760845213037948, 0.470228201835026, 0.341640786498800],
        [0.760845213036861, -0.179611190632978, 0.552786404500000],
        [0.760845213033849, -0.581234022404097, 0.0],
        [0.760845213036861, -0.179611190632978, -0.552786404500000],
        [0.760845213037948, 0.470228201835026, -0.341640786498800],
        [0.179611190628666, 0.760845213037948, 0.552786404498399],
        [0.179611190634277, -0.290617011204044, 0.894427191000000],
        [0.179611190633958, -0.940456403667806, 0.0],
        [0.179611190634278, -0.290617011204044, -0.894427191000000],
        [0.179611190628666, 0.760845213037948, -0.552786404498399],
        [-0.179611190633958, 0.940456403667806, 0.0],
        [-0.179611190634277, 0.290617011204044, 0.894427191000000],
        [-0.179611190628666, -0.760845213037948, 0.552786404498399],
        [-0.179611190628666, -0.760845213037948, -0.552786404498399],
        [-0.179611190634277, 0.290617011204044, -0.894427191000000],
        [-0.760845213036861, 0.179611190632978, -0.552786404500000],
        [-0.760845213033849, 0.581234022404097, 0.0],
        [-0.760845213036861, 0.179611190632978, 0.552786404500000],
        [-0.760845213037948, -0.470228201835026, 0.341640786498800],
        [-0.760845213037948, -0.470228201835026, -0.341640786498800],
    ],
    dtype=_f32,
)
ICOSAHEDRON_FACES = np.array(
    [
        [0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 1],
        [1, 8, 2], [2, 7, 3], [3, 6, 4], [4, 10, 5], [5, 9, 1],
        [1, 9, 8], [2, 8, 7], [3, 7, 6], [4, 6, 10], [5, 10, 9],
        [11, 9, 10], [11, 8, 9], [11, 7, 8], [11, 6, 7], [11, 10, 6],
    ]
)

# --- octahedron (freeglut octahedron_v, _n, _vi) ---------------------------
OCTAHEDRON_VERTICES = np.array(
    [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]], dtype=_f32
)
_S = 0.577350269189  # sqrt(1/3)
OCTAHEDRON_NORMALS = np.array(
    [
        [_S, _S, _S], [_S, _S, -_S], [_S, -_S, _S], [_S, -_S, -_S],
        [-_S, _S, _S], [-_S, _S, -_S], [-_S, -_S, _S], [-_S, -_S, -_S],
    ],
    dtype=_f32,
)
OCTAHEDRON_FACES = np.array(
    [[0, 1, 2], [0, 5, 1], [0, 2, 4], [0, 4, 5], [3, 2, 1], [3, 1, 5], [3, 4, 2], [3, 5, 4]]
)

# --- rhombic dodecahedron (freeglut rhombicdodecahedron_v, _n, _vi) --------
_R = 0.707106781187  # sqrt(1/2)
RHOMBIC_DODECAHEDRON_VERTICES = np.array(
    [
        [0.0, 0.0, 1.0], [_R, 0.0, 0.5], [0.0, _R, 0.5], [-_R, 0.0, 0.5], [0.0, -_R, 0.5],
        [_R, _R, 0.0], [-_R, _R, 0.0], [-_R, -_R, 0.0], [_R, -_R, 0.0],
        [_R, 0.0, -0.5], [0.0, _R, -0.5], [-_R, 0.0, -0.5], [0.0, -_R, -0.5], [0.0, 0.0, -1.0],
    ],
    dtype=_f32,
)
_Q = 0.353553390594
RHOMBIC_DODECAHEDRON_NORMALS = np.array(
    [
        [_Q, _Q, 0.5], [-_Q, _Q, 0.5], [-_Q, -_Q, 0.5], [_Q, -_Q, 0.5],
        [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0],
        [_Q, _Q, -0.5], [-_Q, _Q, -0.5], [-_Q, -_Q, -0.5], [_Q, -_Q, -0.5],
    ],
    dtype=_f32,
)
RHOMBIC_DODECAHEDRON_FACES = np.array(
    [
        [0, 1, 5, 2], [0, 2, 6, 3], [0, 3, 7, 4], [0, 4, 8, 1],
        [5, 10, 6, 2], [6, 11, 7, 3], [7, 12, 8, 4], [8, 9, 5, 1],
        [5, 9, 13, 10], [6, 10, 13, 11], [7, 11, 13, 12], [8, 12, 13, 9],
    ]
)

# --- tetrahedron (freeglut tetrahedron_v, _n, _vi) -------------------------
TETRAHEDRON_VERTICES = np.array(
    [
        [1.0, 0.0, 0.0],
        [-0.333333333333, 0.942809041582, 0.0],
        [-0.333333333333, -0.471404520791, 0.816496580928],
        [-0.333333333333, -0.471404520791, -0.816496580928],
    ],
    dtype=_f32,
)
TETRAHEDRON_NORMALS = np.array(
    [
        [-1.0, 0.0, 0.0],
        [0.333333333333, -0.942809041582, 0.0],
        [0.333333333333, 0.471404520791, -0.816496580928],
        [0.333333333333, 0.471404520791, 0.816496580928],
    ],
    dtype=_f32,
)
TETRAHEDRON_FACES = np.array([[1, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]])

# Split of one face's corners into triangles (freeglut's decomposition rule).
_FACE_SPLIT = {
    3: np.array([[0, 1, 2]]),
    4: np.array([[0, 1, 2], [0, 2, 3]]),
    5: np.array([[0, 1, 2], [0, 2, 4], [4, 2, 3]]),
}


def faceted(vertices: np.ndarray, faces: np.ndarray, face_normals: np.ndarray, scale: float = 1.0) -> Mesh:
    """Flat-faced mesh laid out as freeglut's polyhedra.

    Parameters
    ----------
    vertices : (V, 3) float32
        Corner table.
    faces : (F, K) int
        Corners of each face, counter-clockwise; K is 3, 4 or 5.
    face_normals : (F, 3) float32
        One normal per face.
    scale : float
        Multiplies the positions in single precision (freeglut does this for
        glutSolidCube(size) only).

    Returns
    -------
    Mesh
        ``F * K`` vertices (face-major, corner order), ``F * (K - 2)``
        triangles, front face ``"ccw"``.
    """
    n_faces, k = faces.shape
    positions = vertices[faces.reshape(-1)]
    if scale != 1.0:
        positions = np.float32(scale) * positions
    normals = np.repeat(face_normals, k, axis=0)
    split = _FACE_SPLIT[k]
    indices = (np.arange(n_faces)[:, None, None] * k + split[None]).reshape(-1, 3)
    return Mesh(positions, normals, indices, "ccw")


def build_cube(size: float) -> Mesh:
    """glutSolidCube(size): 24 vertices, 12 triangles."""
    return faceted(CUBE_VERTICES, CUBE_FACES, CUBE_NORMALS, size)


def build_tetrahedron() -> Mesh:
    """glutSolidTetrahedron(): 12 vertices, 4 triangles, circumradius 1."""
    return faceted(TETRAHEDRON_VERTICES, TETRAHEDRON_FACES, TETRAHEDRON_NORMALS)


def build_octahedron() -> Mesh:
    """glutSolidOctahedron(): 24 vertices, 8 triangles, circumradius 1."""
    return faceted(OCTAHEDRON_VERTICES, OCTAHEDRON_FACES, OCTAHEDRON_NORMALS)


def build_dodecahedron() -> Mesh:
    """glutSolidDodecahedron(): 60 vertices, 36 triangles, circumradius sqrt(3)."""
    return faceted(DODECAHEDRON_VERTICES, DODECAHEDRON_FACES, DODECAHEDRON_NORMALS)


def build_icosahedron() -> Mesh:
    """glutSolidIcosahedron(): 60 vertices, 20 triangles, circumradius 1 (normals of length 0.9575)."""
    return faceted(ICOSAHEDRON_VERTICES, ICOSAHEDRON_FACES, ICOSAHEDRON_NORMALS)


def build_rhombic_dodecahedron() -> Mesh:
    """glutSolidRhombicDodecahedron(): 48 vertices, 24 triangles, tips at z = +-1.

    The normals of the 8 slanted faces have length sqrt(1/2) (freeglut's table).
    """
    return faceted(RHOMBIC_DODECAHEDRON_VERTICES, RHOMBIC_DODECAHEDRON_FACES, RHOMBIC_DODECAHEDRON_NORMALS)
