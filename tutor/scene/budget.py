"""How many triangles a scene will draw, counted from its fields before any mesh is built.

The counts are freeglut's (``tutor.geometry`` builds exactly these; a test
checks every shape against it).  Loading refuses an object over
:data:`MAX_OBJECT_TRIANGLES` and a scene over :data:`MAX_SCENE_TRIANGLES`,
so that nothing the tutor reads can make it build gigabytes of meshes.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache

from . import progress
from .files import TextError, text_blocks
from .model import Object
from .quadrics import GLU_SHAPE_ARGS, quadric_triangles

#: One object's limit: the same as ``tutor.geometry.MAX_TRIANGLES`` (a test checks).
MAX_OBJECT_TRIANGLES = 2_000_000
#: The whole scene's limit, all objects together.
MAX_SCENE_TRIANGLES = 4_000_000
#: The OBJ models' triangles in one scene, all together: what the OBJ reader (Python a line) reads within
#: the 10 s budget of a command, with a margin.  A 980,000-triangle model took 9.0 to 10.5 s and 450 MB
#: for `tutor check` on this project's 2-core machine (under load); 1.5M took 16.4 s and 685 MB.  The
#: GLUT solids are built with numpy and take the scene's whole budget (4M triangles: 1.6 s, 410 MB, `render`).
MAX_SCENE_OBJ_TRIANGLES = 750_000

#: Largest .obj or .mtl file read, in bytes, and its longest line.
MAX_OBJ_BYTES = 256 * 1024 * 1024
MAX_OBJ_LINE_BYTES = 1024 * 1024
#: Most ``v`` (and, apart, ``vn`` and ``vt``) lines of one OBJ file: three a triangle of the largest mesh.
MAX_OBJ_VERTICES = 3 * MAX_OBJECT_TRIANGLES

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
    if shape == "lines":  # a segment costs about what a triangle does
        return vertices // 2
    if shape == "obj":  # counted from the file: see object_triangles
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
    if shape in GLU_SHAPE_ARGS:
        return quadric_triangles(shape, args)
    raise KeyError(f"no triangle count for shape {shape!r}")


@dataclass(frozen=True)
class ObjCounts:
    """What an OBJ file holds, counted line by line: its ``v``, ``vn`` and ``vt`` lines and the
    triangles its ``f`` lines make (a polygon of n corners: n - 2).  ``over`` names what passed
    its limit (``"triangles"``, ``"v"``...), and ``line`` where; counting stopped there."""

    v: int = 0
    vn: int = 0
    vt: int = 0
    triangles: int = 0
    over: str = ""
    line: int = 0


def count_obj_lines(lines, max_triangles: int = MAX_OBJECT_TRIANGLES, max_vertices: int = MAX_OBJ_VERTICES,
                    start: ObjCounts = ObjCounts()) -> ObjCounts:
    """:class:`ObjCounts` of ``(number, line)`` pairs (added to ``start``), stopping at the first
    count over its limit.  Lines as the reader splits them: ``#`` starts a comment, the first word
    is the statement."""
    v, vn, vt, triangles = start.v, start.vn, start.vt, start.triangles
    for number, raw in lines:
        head = raw[:3]
        if head[:1] == "f" and head[1:2] in (" ", "\t"):  # the common forms first: no Python object per word
            words = (raw.split("#", 1)[0] if "#" in raw else raw).split()
        elif head[:1] == "v" and head[1:2] in (" ", "\t"):
            words = ("v",)
        else:
            words = raw.split("#", 1)[0].split()[:1]
            if not words:
                continue
        key = words[0]
        if key == "f":
            triangles += max(len(words) - 3, 0)
            if triangles > max_triangles:
                return ObjCounts(v, vn, vt, triangles, "triangles", number)
        elif key == "v":
            v += 1
            if v > max_vertices:
                return ObjCounts(v, vn, vt, triangles, "v", number)
        elif key == "vn":
            vn += 1
            if vn > max_vertices:
                return ObjCounts(v, vn, vt, triangles, "vn", number)
        elif key == "vt":
            vt += 1
            if vt > max_vertices:
                return ObjCounts(v, vn, vt, triangles, "vt", number)
    return ObjCounts(v, vn, vt, triangles)


_SPACE, _TAB, _CR, _LF, _HASH = 32, 9, 13, 10, 35


def _count_block(text: str) -> tuple[int, int, int, int] | None:
    """``(v, vn, vt, triangles)`` of a block of whole lines, counted with numpy a byte at a time
    (no Python object per line); None where the block is not plain: not ASCII, a line break other
    than "\n" and "\r\n", a control character, a line starting with white space, or a ``#``
    after the start of a line.  Then :func:`count_obj_lines` counts it."""
    import numpy as np

    try:
        data = text.encode("ascii") + b"\n\n"  # two: every line has a second and third byte to look at
    except UnicodeEncodeError:
        return None
    a = np.frombuffer(data, dtype=np.uint8)
    if data.count(b"\r") != data.count(b"\r\n") or bool(((a < 32) & (a != _TAB) & (a != _CR) & (a != _LF)).any()):
        return None
    ends = np.flatnonzero(a == _LF)
    starts = np.concatenate(([0], ends[:-1] + 1))
    starts = starts[starts < len(a) - 2]  # the padding's empty lines
    first, second, third = a[starts], a[starts + 1], a[starts + 2]
    if bool(((first == _SPACE) | (first == _TAB)).any()):
        return None
    if data.count(b"#") != int((first == _HASH).sum()):
        return None
    sep = lambda c: (c == _SPACE) | (c == _TAB) | (c == _CR) | (c == _LF)  # noqa: E731
    is_v = (first == ord("v")) & sep(second)
    is_vn = (first == ord("v")) & (second == ord("n")) & sep(third)
    is_vt = (first == ord("v")) & (second == ord("t")) & sep(third)
    is_f = (first == ord("f")) & sep(second)
    triangles = 0
    if is_f.any():
        ws = sep(a)
        word_start = ~ws & np.concatenate(([True], ws[:-1]))
        words = np.add.reduceat(word_start.astype(np.int64), starts)  # the first word ("f") included
        triangles = int(np.maximum(words[is_f] - 3, 0).sum())
    return int(is_v.sum()), int(is_vn.sum()), int(is_vt.sum()), triangles


def count_obj_blocks(blocks, max_triangles: int = MAX_OBJECT_TRIANGLES,
                     max_vertices: int = MAX_OBJ_VERTICES) -> ObjCounts:
    """:func:`count_obj_lines` of ``(lines before, text)`` blocks (``tutor.scene.files.text_blocks``):
    a plain block (see :func:`_count_block`) counted at once, and one where a limit is passed
    again line by line, to name the line."""
    total = ObjCounts()
    for before, text in blocks:
        progress.check("counting the model's faces", before, 0)  # a block is 1 MiB: the window's Cancel
        fast = _count_block(text)
        if fast is not None:
            v, vn, vt, triangles = total.v + fast[0], total.vn + fast[1], total.vt + fast[2], total.triangles + fast[3]
            if triangles <= max_triangles and max(v, vn, vt) <= max_vertices:
                total = ObjCounts(v, vn, vt, triangles)
                continue
        total = count_obj_lines(enumerate(text.splitlines(), before + 1), max_triangles, max_vertices, total)
        if total.over:
            break
    return total


@lru_cache(maxsize=64)
def _count_file(path: str, stamp: tuple) -> ObjCounts:
    return count_obj_blocks(text_blocks(path, MAX_OBJ_BYTES, MAX_OBJ_LINE_BYTES))


def count_obj(path: str | os.PathLike) -> ObjCounts | None:
    """The :class:`ObjCounts` of the OBJ file ``path`` (streamed, nothing built; cached until the
    file changes), or None if it cannot be read as one (the model's reader then says why)."""
    try:
        st = os.stat(path)
        return _count_file(os.path.abspath(path), (st.st_mtime_ns, st.st_size, st.st_ino))
    except (OSError, ValueError, TextError):  # missing, not a regular file, not UTF-8, too large...
        return None


def object_triangles(obj: Object) -> int:
    """The triangles ``obj`` draws; an OBJ model's counted from its file (0 if it cannot be read)."""
    if obj.shape == "obj":
        counts = count_obj(obj.arg_dict["path"])
        return 0 if counts is None else counts.triangles
    return triangles_of(obj.shape, obj.arg_dict, len(obj.vertices or ()))


def over_budget(counts: list[tuple[int, int]], names: dict[int, str] | None = None) -> str | None:
    """Why a scene with these ``(object index, triangles)`` is too large, or None.

    The reason names the total and the largest objects (``objects[3] 1,900,000``; with
    ``names``, an OBJ object's file too: ``objects[3] (car.obj) 1,900,000``).  ``names`` holds exactly
    the OBJ objects: their triangles together are bounded by :data:`MAX_SCENE_OBJ_TRIANGLES` as well.
    """
    names = names or {}
    models = [(i, n) for i, n in counts if i in names]
    in_models = sum(n for _, n in models)
    if in_models > MAX_SCENE_OBJ_TRIANGLES:
        named = ", ".join(f"objects[{i}] ({names[i]}) {n:,}" for i, n in sorted(models, key=lambda c: -c[1])[:3])
        return (f"the OBJ models hold {in_models:,} triangles in all, more than the limit of "
                f"{MAX_SCENE_OBJ_TRIANGLES:,} for models ({named}); decimate the model or use fewer")
    total = sum(n for _, n in counts)
    if total <= MAX_SCENE_TRIANGLES:
        return None
    largest = sorted(counts, key=lambda c: -c[1])[:3]
    named = ", ".join(f"objects[{i}]{f' ({names[i]})' if i in names else ''} {n:,}" for i, n in largest)
    return (
        f"{total:,} triangles in all is more than the limit of {MAX_SCENE_TRIANGLES:,} "
        f"(largest: {named}); lower slices/stacks/sides/rings or remove objects"
    )


__all__ = ["FIXED_TRIANGLES", "MAX_OBJECT_TRIANGLES", "MAX_OBJ_BYTES", "MAX_OBJ_LINE_BYTES", "MAX_OBJ_VERTICES",
           "MAX_SCENE_OBJ_TRIANGLES", "MAX_SCENE_TRIANGLES", "ObjCounts", "count_obj", "count_obj_blocks", "count_obj_lines", "object_triangles", "over_budget",
           "triangles_of"]
