"""How many triangles a scene will draw, counted from its fields before any mesh is built.

The counts are freeglut's (``tutor.geometry`` builds exactly these; a test
checks every shape against it).  Loading refuses an object over
:data:`MAX_OBJECT_TRIANGLES` and a scene over :data:`MAX_SCENE_TRIANGLES`,
so that nothing the tutor reads can make it build gigabytes of meshes.
"""

from __future__ import annotations

from .model import Object

#: One object's limit: the same as ``tutor.geometry.MAX_TRIANGLES`` (a test checks).
MAX_OBJECT_TRIANGLES = 2_000_000
#: The whole scene's limit, all objects together.
MAX_SCENE_TRIANGLES = 4_000_000

#: Triangles of the shapes whose count does not depend on their arguments.
FIXED_TRIANGLES = {
    "cube": 12,
    "teapot": 3136,
    "tetrahedron": 4,
    "octahedron": 8,
    "dodecahedron": 36,
    "icosahedron": 20,
    "rhombic_dodecahedron": 24,
}


def triangles_of(shape: str, args: dict, vertices: int = 0) -> int:
    """The triangles ``mesh_for(shape, **args)`` builds (``vertices``: a triangle list's count)."""
    if shape == "triangles":
        return vertices // 3
    if shape == "obj":  # known only once tutor.geometry reads the file, which refuses one over MAX_OBJECT_TRIANGLES
        return 0
    if shape in FIXED_TRIANGLES:
        return FIXED_TRIANGLES[shape]
    if shape == "sphere":
        return 2 * args["slices"] * args["stacks"]
    if shape == "cone":
        return 2 * args["slices"] * (args["stacks"] + 1)
    if shape == "cylinder":
        return 2 * args["slices"] * (args["stacks"] + 2)
    if shape == "torus":
        return 2 * args["sides"] * args["rings"]
    raise KeyError(f"no triangle count for shape {shape!r}")


def object_triangles(obj: Object) -> int:
    return triangles_of(obj.shape, obj.arg_dict, len(obj.vertices or ()))


def over_budget(counts: list[tuple[int, int]]) -> str | None:
    """Why a scene with these ``(object index, triangles)`` is too large, or None.

    The reason names the total and the largest objects (``objects[3] 1,900,000``).
    """
    total = sum(n for _, n in counts)
    if total <= MAX_SCENE_TRIANGLES:
        return None
    largest = sorted(counts, key=lambda c: -c[1])[:3]
    named = ", ".join(f"objects[{i}] {n:,}" for i, n in largest)
    return (
        f"{total:,} triangles in all is more than the limit of {MAX_SCENE_TRIANGLES:,} "
        f"(largest: {named}); lower slices/stacks/sides/rings or remove objects"
    )


__all__ = ["FIXED_TRIANGLES", "MAX_OBJECT_TRIANGLES", "MAX_SCENE_TRIANGLES", "object_triangles", "over_budget", "triangles_of"]
