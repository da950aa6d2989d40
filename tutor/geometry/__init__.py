"""GLUT's solids as plain numpy meshes, vertex for vertex as freeglut 3.x draws them.

Every shape function has GLUT's name (without ``glutSolid``) and arguments
and returns a :class:`Mesh`: float32 positions and normals (N x 3), uint32
triangles (M x 3) and the winding of the front faces. The vertex arrays are
freeglut's vertex arrays, and the triangles are the ones GL rasterizes from
freeglut's strips and triangle lists, in the same order and with the same
vertex order inside each triangle, so the last vertex of each triangle is
the provoking vertex GL_FLAT shading uses (``tests/test_geometry_freeglut.py``
checks all of this against freeglut itself, through GL feedback).

No OpenGL here: the meshes are data, uploaded by the renderer.

Meshes are cached by shape and arguments and shared: calling
``sphere(1, 20, 16)`` twice, or ``mesh_for("sphere")``, gives the same
(read-only) object, and nothing is built before it is asked for.

Defaults are the tutor's (GLUT has none): see :data:`DEFAULTS`.

A scene object's mesh, whatever its shape (a GLUT solid, its own
``triangles`` or an OBJ model, :mod:`tutor.geometry.obj`), is
:func:`object_mesh`.
"""
from __future__ import annotations

from functools import lru_cache
from typing import Any, Callable, Sequence

import numpy as np

from . import glu, glut, obj, platonic, teapot_bezier as _teapot, wire
from . import glu_lines
from ..scene.model import MIN_TESSELLATION, SHAPE_ARGS, Object, Scene
from .mesh import MAX_TRIANGLES, GeometryError, Mesh, check_float, check_int, check_triangle_budget
from .obj import ObjError, ObjGroup, ObjModel, shipped_models

__all__ = [
    "DEFAULTS",
    "MAX_TRIANGLES",
    "SHAPES",
    "GeometryError",
    "Mesh",
    "ObjError",
    "ObjGroup",
    "ObjModel",
    "cache_clear",
    "cache_info",
    "cone",
    "cube",
    "cylinder",
    "dodecahedron",
    "icosahedron",
    "mesh_for",
    "model_warnings",
    "obj",
    "object_mesh",
    "object_model",
    "octahedron",
    "rhombic_dodecahedron",
    "shipped_models",
    "sphere",
    "teapot",
    "tetrahedron",
    "torus",
    "triangles",
]

#: The tutor's default arguments per shape, in GLUT's argument order (the scene's own table).
DEFAULTS: dict[str, dict[str, float | int]] = {
    shape: dict(args) for shape, args in SHAPE_ARGS.items() if shape not in ("triangles", "obj", "lines")}


# --- argument normalization: (shape, args) -> canonical cache key ----------


def _sphere_args(radius, slices, stacks):
    radius = check_float("radius", radius)
    slices = check_int("slices", slices, MIN_TESSELLATION[("sphere", "slices")])
    stacks = check_int("stacks", stacks, MIN_TESSELLATION[("sphere", "stacks")])
    check_triangle_budget(2 * slices * stacks, f"sphere(slices={slices}, stacks={stacks})")
    return (radius, slices, stacks)


def _cone_args(base, height, slices, stacks):
    base = check_float("base", base)
    height = check_float("height", height)
    slices = check_int("slices", slices, MIN_TESSELLATION[("cone", "slices")])
    stacks = check_int("stacks", stacks, MIN_TESSELLATION[("cone", "stacks")])
    if base == 0.0 and height == 0.0:
        raise GeometryError("cone base and height cannot both be 0 (the side normals would be 0/0)")
    check_triangle_budget(2 * slices * (stacks + 1), f"cone(slices={slices}, stacks={stacks})")
    return (base, height, slices, stacks)


def _cylinder_args(radius, height, slices, stacks):
    radius = check_float("radius", radius)
    height = check_float("height", height)
    slices = check_int("slices", slices, MIN_TESSELLATION[("cylinder", "slices")])
    stacks = check_int("stacks", stacks, MIN_TESSELLATION[("cylinder", "stacks")])
    check_triangle_budget(2 * slices * (stacks + 2), f"cylinder(slices={slices}, stacks={stacks})")
    return (radius, height, slices, stacks)


def _torus_args(inner_radius, outer_radius, sides, rings):
    inner_radius = check_float("inner_radius", inner_radius)
    outer_radius = check_float("outer_radius", outer_radius)
    sides = check_int("sides", sides, MIN_TESSELLATION[("torus", "sides")])
    rings = check_int("rings", rings, MIN_TESSELLATION[("torus", "rings")])
    check_triangle_budget(2 * sides * rings, f"torus(sides={sides}, rings={rings})")
    return (inner_radius, outer_radius, sides, rings)


def _size_args(size):
    return (check_float("size", size),)


_NORMALIZE: dict[str, Callable[..., tuple]] = {
    "sphere": _sphere_args,
    "cube": _size_args,
    "cone": _cone_args,
    "torus": _torus_args,
    "cylinder": _cylinder_args,
    "teapot": _size_args,
    "tetrahedron": lambda: (),
    "octahedron": lambda: (),
    "dodecahedron": lambda: (),
    "icosahedron": lambda: (),
    "rhombic_dodecahedron": lambda: (),
}

_BUILD: dict[str, Callable[..., Mesh]] = {
    "sphere": glut.build_sphere,
    "cube": platonic.build_cube,
    "cone": glut.build_cone,
    "torus": glut.build_torus,
    "cylinder": glut.build_cylinder,
    "teapot": _teapot.build_teapot,
    "tetrahedron": platonic.build_tetrahedron,
    "octahedron": platonic.build_octahedron,
    "dodecahedron": platonic.build_dodecahedron,
    "icosahedron": platonic.build_icosahedron,
    "rhombic_dodecahedron": platonic.build_rhombic_dodecahedron,
}

_NORMALIZE.update(glu.NORMALIZE)  # GLU's quadrics (tutor.geometry.glu)
_BUILD.update(glu.BUILD)

#: Names accepted by :func:`mesh_for` (besides ``"triangles"``).
SHAPES: tuple[str, ...] = tuple(DEFAULTS)


@lru_cache(maxsize=256)
def _cached(shape: str, key: tuple) -> Mesh:
    return _BUILD[shape](*key)


def _solid(shape: str, args: tuple) -> Mesh:
    return _cached(shape, _NORMALIZE[shape](*args))


def mesh_for(shape: str, **args: Any) -> Mesh:
    """The cached mesh of ``shape`` built with ``args`` (missing ones take :data:`DEFAULTS`).

    Parameters
    ----------
    shape : str
        One of :data:`SHAPES` (``"sphere"``, ``"rhombic_dodecahedron"``, ...)
        or ``"triangles"``.
    **args
        The shape's keyword arguments, named as in the shape functions.

    Returns
    -------
    Mesh
        Shared with every other caller asking for the same shape and
        arguments (``mesh_for("sphere")`` is ``sphere(1, 20, 16)``).
        ``"triangles"`` meshes are built afresh on each call.

    Raises
    ------
    GeometryError
        Unknown shape or argument, or an argument out of range.
    """
    if shape == "triangles":
        return triangles(**args)
    if shape not in DEFAULTS:
        raise GeometryError(f"unknown shape {shape!r}; expected one of {', '.join(SHAPES)} or 'triangles'")
    unknown = set(args) - set(DEFAULTS[shape])
    if unknown:
        raise GeometryError(
            f"{shape} has no argument {', '.join(sorted(unknown))}; its arguments are "
            f"{', '.join(DEFAULTS[shape]) or 'none'}"
        )
    merged = {**DEFAULTS[shape], **args}
    return _solid(shape, tuple(merged[name] for name in DEFAULTS[shape]))


def object_model(o: Object) -> ObjModel:
    """The prepared OBJ model of a ``shape = "obj"`` object (cached until its file changes).

    Its triangle count, ``len(model.mesh.indices)``, is checked against
    :data:`MAX_TRIANGLES` while the file is read.
    """
    a = o.arg_dict
    return obj.load_obj(a["path"], a["normals"], a["smoothing_angle"], a["unitize"], a["materials"])


def model_warnings(scene: Scene) -> list[str]:
    """The warnings of the scene's OBJ models (a missing .mtl, an unknown usemtl), each model read.

    Raises
    ------
    GeometryError
        A model cannot be read (``FILE:LINE: what``).
    """
    return [w for o in scene.objects if o.shape == "obj" for w in object_model(o).warnings]


def object_mesh(o: Object) -> Mesh:
    """The mesh a scene object draws: its GLUT solid, its own triangles or its OBJ model."""
    if o.shape == "triangles":
        return triangles(vertices=o.vertices, normals=o.normals, colors=o.colors)
    if o.shape == "lines":
        return wire.lines(o.vertices, o.normals, o.colors)
    if o.shape == "obj":
        return object_model(o).mesh
    if o.draw_style in glu_lines.STYLES and o.shape in glu.NORMALIZE:  # gluQuadricDrawStyle (glu_lines)
        return _glu_lines_cached(o.shape, glu.NORMALIZE[o.shape](*(o.arg_dict[n] for n in DEFAULTS[o.shape])),
                                 o.draw_style)
    if o.wire:  # glutWire*: freeglut's lines over the solid's vertices (tutor.geometry.wire)
        return _wire_cached(o.shape, _NORMALIZE[o.shape](*(o.arg_dict[name] for name in DEFAULTS[o.shape])))
    return mesh_for(o.shape, **o.arg_dict)


@lru_cache(maxsize=64)
def _wire_cached(shape: str, key: tuple) -> wire.LineMesh:
    return wire.wire_mesh(shape, key)


@lru_cache(maxsize=64)
def _glu_lines_cached(shape: str, key: tuple, style: str):
    return glu_lines.quadric_lines(shape, key, style)


def cache_info():
    """Hit/miss statistics of the mesh cache (``functools.lru_cache`` info)."""
    return _cached.cache_info()


def cache_clear() -> None:
    """Forget every cached mesh."""
    _cached.cache_clear()


# --- the GLUT solids ---------------------------------------------------------


def sphere(radius: float = 1.0, slices: int = 20, stacks: int = 16) -> Mesh:
    """glutSolidSphere(radius, slices, stacks), centered on the origin, poles on z.

    Returns
    -------
    Mesh
        ``slices * (stacks - 1) + 2`` vertices; ``2 * slices * stacks``
        triangles (the ``2 * slices`` pole triangles with a repeated vertex
        included, as GL draws them); front face ``"ccw"``.

    Raises
    ------
    GeometryError
        ``slices < 1``, ``stacks < 2`` (freeglut draws nothing), a non-finite
        radius, or more than :data:`MAX_TRIANGLES` triangles.
    """
    return _solid("sphere", (radius, slices, stacks))


def cube(size: float = 1.0) -> Mesh:
    """glutSolidCube(size): edge ``size``, centered on the origin.

    Returns
    -------
    Mesh
        24 vertices (4 per face, face normals), 12 triangles, ``"ccw"``.
    """
    return _solid("cube", (size,))


def cone(base: float = 1.0, height: float = 1.0, slices: int = 20, stacks: int = 16) -> Mesh:
    """glutSolidCone(base, height, slices, stacks): base disc at z = 0, tip at z = height.

    Returns
    -------
    Mesh
        ``slices * (stacks + 2) + 1`` vertices; ``2 * slices * (stacks + 1)``
        triangles (the base cap is a strip around its center, every other
        triangle of it degenerate, as GL draws it); ``"ccw"``.

    Raises
    ------
    GeometryError
        ``slices < 1``, ``stacks < 1``, base and height both 0, or more than
        :data:`MAX_TRIANGLES` triangles.
    """
    return _solid("cone", (base, height, slices, stacks))


def torus(inner_radius: float = 0.25, outer_radius: float = 0.75, sides: int = 28, rings: int = 28) -> Mesh:
    """glutSolidTorus(inner_radius, outer_radius, sides, rings) about the z axis.

    ``inner_radius`` is the tube's radius, ``outer_radius`` the distance of
    the tube's center from the axis (GLUT's naming).

    Returns
    -------
    Mesh
        ``sides * rings`` vertices, ``2 * sides * rings`` triangles, ``"ccw"``.

    Raises
    ------
    GeometryError
        ``sides < 2`` or ``rings < 2`` (freeglut draws nothing), or more than
        :data:`MAX_TRIANGLES` triangles.
    """
    return _solid("torus", (inner_radius, outer_radius, sides, rings))


def cylinder(radius: float = 1.0, height: float = 1.0, slices: int = 20, stacks: int = 16) -> Mesh:
    """glutSolidCylinder(radius, height, slices, stacks): z from 0 to height, both ends capped.

    Returns
    -------
    Mesh
        ``slices * (stacks + 3) + 2`` vertices; ``2 * slices * (stacks + 2)``
        triangles (cap strips with their degenerate triangles); ``"ccw"``.

    Raises
    ------
    GeometryError
        ``slices < 1``, ``stacks < 1``, or more than :data:`MAX_TRIANGLES`
        triangles.
    """
    return _solid("cylinder", (radius, height, slices, stacks))


def teapot(size: float = 1.0) -> Mesh:
    """glutSolidTeapot(size): Newell's teapot from its 32 Bezier patches, y up.

    Returns
    -------
    Mesh
        2048 vertices (8 x 8 per patch), 3136 triangles, front face ``"cw"``
        (freeglut's teapot winds clockwise). Not closed: the lid and body
        are separate surfaces.
    """
    return _solid("teapot", (size,))


def tetrahedron() -> Mesh:
    """glutSolidTetrahedron(): circumradius 1; 12 vertices, 4 triangles, ``"ccw"``."""
    return _solid("tetrahedron", ())


def octahedron() -> Mesh:
    """glutSolidOctahedron(): circumradius 1; 24 vertices, 8 triangles, ``"ccw"``."""
    return _solid("octahedron", ())


def dodecahedron() -> Mesh:
    """glutSolidDodecahedron(): circumradius sqrt(3); 60 vertices, 36 triangles, ``"ccw"``."""
    return _solid("dodecahedron", ())


def icosahedron() -> Mesh:
    """glutSolidIcosahedron(): circumradius 1; 60 vertices, 20 triangles, ``"ccw"``.

    Its normals have length 0.9575, not 1: freeglut's normal table is not
    normalized, and parity keeps it.
    """
    return _solid("icosahedron", ())


def rhombic_dodecahedron() -> Mesh:
    """glutSolidRhombicDodecahedron(): tips at z = +-1; 48 vertices, 24 triangles, ``"ccw"``.

    The normals of its 8 slanted faces have length sqrt(1/2), not 1:
    freeglut's normal table, kept for parity.
    """
    return _solid("rhombic_dodecahedron", ())


# --- a scene's own triangles ------------------------------------------------------


def _as_array(name: str, values: Any, widths: Sequence[int], count: int | None) -> np.ndarray:
    try:
        array = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise GeometryError(f"{name} must be a list of numbers per vertex: {exc}") from None
    if array.ndim != 2 or array.shape[1] not in widths:
        raise GeometryError(
            f"{name} must be a list of [{' or '.join(str(w) for w in widths)}] numbers per vertex, "
            f"got shape {array.shape}"
        )
    if count is not None and array.shape[0] != count:
        raise GeometryError(f"{name} has {array.shape[0]} entries but there are {count} vertices")
    if not np.all(np.isfinite(array)):
        raise GeometryError(f"{name} must be finite")
    return array


def triangles(
    vertices: Sequence[Sequence[float]],
    normals: Sequence[Sequence[float]] | None = None,
    colors: Sequence[Sequence[float]] | None = None,
) -> Mesh:
    """A scene's own triangles, as ``glBegin(GL_TRIANGLES)`` would draw them.

    Parameters
    ----------
    vertices : (3K, 3) or (3K, 2) numbers
        Corners, three per triangle, counter-clockwise for front faces;
        ``[x, y]`` means ``z = 0``.
    normals : (3K, 3) numbers, optional
        One normal per vertex, used as given (like glNormal; not
        normalized). If omitted, each triangle gets its face normal,
        ``normalize((v1 - v0) x (v2 - v0))``, copied to its three vertices
        (flat shading whatever the shade model); a triangle with zero area
        gets GL's initial current normal (0, 0, 1).
    colors : (3K, 4) or (3K, 3) numbers, optional
        RGBA per vertex (RGB gets alpha 1).

    Returns
    -------
    Mesh
        3K vertices, K triangles ``(3k, 3k + 1, 3k + 2)``, front face
        ``"ccw"``, float32 ``colors`` (3K, 4) or None.

    Raises
    ------
    GeometryError
        Malformed or non-finite input, a vertex count that is not a multiple
        of 3, or more than :data:`MAX_TRIANGLES` triangles.
    """
    pos = _as_array("vertices", vertices, (2, 3), None)
    n = pos.shape[0]
    if n == 0 or n % 3:
        raise GeometryError(f"vertices must come in threes (one triangle each), got {n}")
    check_triangle_budget(n // 3, "triangles()")
    if pos.shape[1] == 2:
        pos = np.concatenate([pos, np.zeros((n, 1))], axis=1)
    if normals is None:
        corners = pos.reshape(-1, 3, 3)
        face = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        length = np.linalg.norm(face, axis=1)
        flat = np.zeros_like(face)
        flat[:, 2] = 1.0
        ok = length > 0
        flat[ok] = face[ok] / length[ok, None]
        nrm = np.repeat(flat, 3, axis=0)
    else:
        nrm = _as_array("normals", normals, (3,), n)
    col = None
    if colors is not None:
        col = _as_array("colors", colors, (3, 4), n)
        if col.shape[1] == 3:
            col = np.concatenate([col, np.ones((n, 1))], axis=1)
    indices = np.arange(n, dtype=np.uint32).reshape(-1, 3)
    return Mesh(pos, nrm, indices, "ccw", col)
