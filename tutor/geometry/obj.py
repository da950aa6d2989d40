"""Wavefront OBJ models, read and prepared as Nate Robins' glm.c prepares them.

Written from a reading of glm.c (Nate Robins, 1997, the OBJ reader his
lightposition and lightmaterial tutors use; copies of it are on GitHub with
his name in the header). The facts taken from it, no code:

- ``glmReadOBJ``: a polygon ``f a b c d ...`` becomes the fan
  ``(a, b, c), (a, c, d), ...``; ``v``, ``v/t``, ``v//n`` and ``v/t/n``
  references; ``usemtl`` picks the material, ``mtllib`` reads a .mtl file
  beside the .obj.
- ``glmReadMTL``: a material starts as ambient 0.2, diffuse 0.8, specular 0,
  shininess 65; ``Ka`` / ``Kd`` / ``Ks`` set the colors and ``Ns`` (0..1000)
  becomes ``GL_SHININESS = Ns / 1000 * 128``. glm reads no ``Ke`` or ``d``;
  here ``Ke`` is GL_EMISSION and ``d`` (or ``Tr = 1 - d``) the alpha of
  every color (GL's lit alpha is the diffuse alpha).
- ``glmUnitize``: center the bounding box on the origin and scale by
  ``2 / max(w, h, d)``, where glm's width is ``|max x| + |min x|`` (not
  ``max - min``; kept, so a model lands where Nate's does).
- ``glmFacetNormals``: ``normalize((v1 - v0) x (v2 - v0))`` per triangle.
- ``glmVertexNormals(model, angle)``: each vertex takes its triangles in the
  order glm lists them (last triangle first); the first is the reference,
  and the facet normals whose dot product with the reference's is greater
  than ``cos(angle)`` are summed and normalized into one normal for those
  corners; every other corner keeps its triangle's facet normal.

- Groups: glm's parser takes any word starting with ``g`` as a group; a
  group takes the material current when it starts and then that of each
  ``usemtl`` in it, and glm draws all its faces with the last one. Here a face
  takes the material of the ``usemtl`` before it, and a face before any
  ``usemtl`` its group's last material (so Nate's al.obj, which names its
  groups' materials after all the faces, is colored as glm colors it).

Everything is float32 as glm's GLfloat. Differences from glm, chosen: a
group with two ``usemtl`` keeps both (glm: the last for all its faces);
faces are drawn grouped by material in the order the materials are first
used (glm draws its groups newest first); faces with no material, or naming
one the .mtl lacks, take the object's own material (glm: its default
material, GL's default colors); a zero-area triangle gets the facet normal
(0, 0, 0) (glm: 0/0); a face may name vertices written after it, as glm's
first pass counts them all.

Reading is bounded: only a regular file is read (a FIFO, a device or a folder
is refused without waiting on it), streamed a block at a time, twice: the
first pass counts the ``v`` lines and the triangles
(:func:`tutor.scene.budget.count_obj_blocks`) and refuses a file over the
limits before anything is built; the second fills flat arrays (no Python
object per number).  Each ``mtllib`` file is read once; groups, ``usemtl``
names, ``mtllib`` files and materials are capped (the ``MAX_`` constants).
Every number must be a finite float32 (GL's GLfloat).

Bad input raises :class:`ObjError` with one line ``FILE:LINE: what``.
"""
from __future__ import annotations

import math
import os
from array import array
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..scene import Material, budget, numtext, presets, progress
from ..scene.files import TextError, describe, shown_name, text_blocks, text_lines
from ..scene.numbers import FLOAT32_MAX, FLOAT32_RANGE, to_float32
from .mesh import MAX_TRIANGLES, GeometryError, Mesh

#: Largest .obj or .mtl file read, in bytes, and its longest line (tutor.scene.budget says them).
MAX_OBJ_BYTES = budget.MAX_OBJ_BYTES
MAX_LINE_BYTES = budget.MAX_OBJ_LINE_BYTES
#: Most materials one .mtl file defines, distinct ``usemtl`` names and groups one .obj names, and
#: distinct ``mtllib`` files it reads.
MAX_MATERIALS = 1_000
MAX_GROUPS = 10_000
MAX_MTLLIBS = 100
#: Warnings of one model shown; the rest are counted in one more line.
MAX_WARNINGS = 4

NORMALS = ("file", "facet", "smooth")
MATERIALS = ("mtl", "object")

_f32 = np.float32


class ObjError(GeometryError):
    """An OBJ or MTL file that cannot be read; the message is ``FILE:LINE: what``."""


@dataclass(frozen=True)
class ObjGroup:
    """A run of triangles drawn with one material.

    ``material`` None means the object's own material (no ``usemtl``, an
    unknown name, ``materials = "object"`` or a missing .mtl).
    """

    name: str
    material: Material | None
    first: int
    count: int


@dataclass(frozen=True, eq=False)
class ObjModel:
    """An OBJ file made ready to draw: one mesh, its material runs, and warnings.

    The mesh has three vertices per triangle (each corner its own normal, as
    glm gives each corner its own normal index), triangles ``(3k, 3k+1, 3k+2)``
    in draw order, front faces counter-clockwise.
    """

    mesh: Mesh
    groups: tuple[ObjGroup, ...]
    warnings: tuple[str, ...]

    def material_at(self, triangle: int) -> Material | None:
        """The .mtl material triangle ``triangle`` (in draw order) is drawn with; None: the object's."""
        for g in self.groups:
            if g.first <= triangle < g.first + g.count:
                return g.material
        return None


@dataclass
class _Parsed:
    """An OBJ file's statements in flat arrays (never a Python object per number): filled as
    ``array.array`` while reading, numpy arrays once :func:`parse_obj` returns them."""

    positions: array  # "d", 3 per v line; then (N, 3) float64
    normals: array  # "d", 3 per vn line; then (N, 3) float64
    tri_v: array  # "q", 3 per triangle: the corners' vertex indices, 0-based
    tri_n: array  # "q", 3 per triangle: the corners' normal indices, 0-based, -1 if none
    tri_material: array  # "i" per triangle: an index into material_names, -1 for none
    tri_group: array  # "i" per triangle: an index into group_names
    tri_line: array  # "i" per triangle
    material_names: list  # the usemtl names, in the order first used
    group_names: list
    mtllibs: list  # (the words after mtllib, line)
    usemtl: dict  # material name -> the line of its first usemtl
    totals: budget.ObjCounts  # how many v, vn, vt the whole file has
    texcoords: int = 0


def _where(source: str, line: int) -> str:
    return f"{shown_name(source)}:{line}" if line else shown_name(source)


def _numbers(words: list[str], count: tuple[int, int], source: str, line: int, what: str) -> list[float]:
    """The numbers of a ``v``/``vn``/``Kd``... line, each a finite float32 (GL's GLfloat)."""
    lo, hi = count
    if not lo <= len(words) <= hi:
        want = f"{lo}" if lo == hi else f"{lo} to {hi}"
        raise ObjError(f"{_where(source, line)}: {what} needs {want} numbers, got {len(words)}")
    out = numtext.plain_floats(words)
    if out is not None and all(-_SAFE < x < _SAFE for x in out):  # the common case, at once
        return out
    out = []
    for w in words:
        try:
            x = numtext.fast_float(w)
        except numtext.NumberTextError:
            raise ObjError(f"{_where(source, line)}: {numtext.shown(w)} is not a number") from None
        if not math.isfinite(x):
            raise ObjError(f"{_where(source, line)}: {_word(w)} is not a finite number (GL stores {what} as float32)")
        if not -FLOAT32_MAX <= _f32_exact(x) <= FLOAT32_MAX:
            raise ObjError(f"{_where(source, line)}: {what} {_word(w)} is outside float32's range "
                           f"{FLOAT32_RANGE} (GL stores it as a GLfloat)")
        out.append(x)
    return out


#: Numbers well inside float32's range need no closer look (nan is not inside it).
_SAFE = 3.4e38


def _word(w: str) -> str:
    """A number's word as written (a long one shortened)."""
    return w if len(w) <= 24 else numtext.shown(w)


def _f32_exact(x: float) -> float:
    """``x`` rounded to float32 (infinity when it rounds beyond float32's range)."""
    y = to_float32(x)
    return math.copysign(math.inf, x) if y is None else y


_PLURAL = {"vertex": "vertices", "normal": "normals", "texture coordinate": "texture coordinates"}


def _index(text: str, counts: tuple[int, int], source: str, line: int, what: str) -> int:
    """A 1-based OBJ index (up to ``counts[1]``, the file's total, as glm counts them in a first
    pass) or a negative one (counted back from the ``counts[0]`` read so far) -> 0-based."""
    so_far, total = counts
    try:
        k = numtext.parse_int(text)
    except numtext.NumberTextError:
        raise ObjError(f"{_where(source, line)}: {what} index {numtext.shown(text)} is not an integer") from None
    i = k - 1 if k > 0 else so_far + k
    if k == 0 or not 0 <= i < (total if k > 0 else so_far):
        raise ObjError(f"{_where(source, line)}: {what} index {k} is out of range (1..{total}, or -1..-{so_far} "
                       f"counted back: the file has {total} {_PLURAL[what]}, {so_far} before this line)")
    return i


def _fast_indices(words: list[str], so_far: int, total: int) -> list[int] | None:
    """Plain vertex indices (``f 1 2 3``), 0-based, when every one is a valid index; else None
    (the careful path then says what is wrong)."""
    ks = numtext.plain_ints(words)
    if ks is None:
        return None
    out = [k - 1 for k in ks]
    return out if 0 not in ks and max(out) < total else None


def _face(words: list[str], p: _Parsed, material: int, group: int, source: str, line: int) -> None:
    if len(words) < 3:
        raise ObjError(f"{_where(source, line)}: a face needs at least 3 vertices, got {len(words)}")
    n_positions = len(p.positions) // 3
    vs = _fast_indices(words, n_positions, p.totals.v)
    ns = [-1] * len(words)
    if vs is None:
        vs = []
        for k, w in enumerate(words):
            parts = w.split("/")
            if len(parts) > 3 or parts[0] == "":
                raise ObjError(f"{_where(source, line)}: {numtext.shown(w)} is not v, v/t, v//n or v/t/n")
            vs.append(_index(parts[0], (n_positions, p.totals.v), source, line, "vertex"))
            if len(parts) > 1 and parts[1] != "":
                _index(parts[1], (p.texcoords, p.totals.vt), source, line, "texture coordinate")
            if len(parts) == 3 and parts[2] != "":
                ns[k] = _index(parts[2], (len(p.normals) // 3, p.totals.vn), source, line, "normal")
    count = len(words) - 2
    if len(p.tri_line) + count > MAX_TRIANGLES:  # the first pass stops sooner; the file may have changed since
        raise ObjError(f"{_where(source, line)}: more than {MAX_TRIANGLES:,} triangles, the limit for one mesh")
    if count == 1:
        p.tri_v.extend(vs)
        p.tri_n.extend(ns)
    else:
        for k in range(1, len(words) - 1):  # glm's fan
            p.tri_v.extend((vs[0], vs[k], vs[k + 1]))
            p.tri_n.extend((ns[0], ns[k], ns[k + 1]))
    p.tri_material.extend([material] * count)
    p.tri_group.extend([group] * count)
    p.tri_line.extend([line] * count)


def _name_index(names: list, index: dict, name: str, limit: int, what: str, source: str, line: int) -> int:
    k = index.get(name)
    if k is None:
        if len(names) >= limit:
            raise ObjError(f"{_where(source, line)}: more than {limit:,} {what}, the limit for one model")
        k = index[name] = len(names)
        names.append(name)
    return k


def _text_lines(lines):
    """``(number, line)`` pairs of a text (its lines as ``str.splitlines`` cuts them)."""
    return enumerate(lines.splitlines(), 1) if isinstance(lines, str) else lines


def _totals(counts: budget.ObjCounts, source: str) -> budget.ObjCounts:
    if counts.over == "triangles":
        raise ObjError(f"{_where(source, counts.line)}: more than {MAX_TRIANGLES:,} triangles by this line, "
                       "the limit for one mesh")
    if counts.over:
        raise ObjError(f"{_where(source, counts.line)}: more than {budget.MAX_OBJ_VERTICES:,} {counts.over} lines "
                       "by this line, the limit for one model")
    return counts


def parse_obj(text, source: str, totals: budget.ObjCounts | None = None) -> _Parsed:
    """The statements of an OBJ file (``source`` names it in messages).

    ``text``: the file's text, or its ``(number, line)`` pairs streamed (then ``totals``, the
    first pass's counts of the same lines, must be given: a face may name a vertex written after it).
    """
    if totals is None:
        totals = budget.count_obj_lines(_text_lines(text), MAX_TRIANGLES)
    p = _Parsed(array("d"), array("d"), array("q"), array("q"), array("i"), array("i"), array("i"),
                [], [], [], {}, _totals(totals, source))
    material_index: dict[str, int] = {}
    group_index: dict[str, int] = {"default": 0}
    p.group_names.append("default")
    mtllibs: set[tuple[str, ...]] = set()
    material = -1
    group, group_material = 0, [-1]  # glm's groups, each with its own material
    stage = f"reading {Path(source).name}"
    for number, raw in _text_lines(text):
        if number & 4095 == 0:
            progress.check(stage, number, 0)
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
        key, rest = words[0], words[1:]
        if key == "v":
            p.positions.extend(_numbers(rest, (3, 7), source, number, "v")[:3])
        elif key == "vn":
            p.normals.extend(_numbers(rest, (3, 3), source, number, "vn"))
        elif key == "vt":
            _numbers(rest, (1, 3), source, number, "vt")
            p.texcoords += 1
        elif key == "f":
            _face(rest, p, material, group, source, number)
        elif key == "usemtl":
            name = " ".join(rest)
            material = -1 if not name else _name_index(p.material_names, material_index, name, MAX_MATERIALS,
                                                       "material names (usemtl)", source, number)
            group_material[group] = material
            if name:
                p.usemtl.setdefault(name, number)
        elif key in ("g", "group"):  # glm: the group takes the material current now, until a usemtl in it
            group = _name_index(p.group_names, group_index, " ".join(rest), MAX_GROUPS, "groups", source, number)
            if group == len(group_material):
                group_material.append(material)
            else:
                group_material[group] = material
        elif key == "mtllib" and rest and tuple(rest) not in mtllibs:  # each file read once
            if len(mtllibs) >= MAX_MTLLIBS:
                raise ObjError(f"{_where(source, number)}: more than {MAX_MTLLIBS} different mtllib lines, "
                               "the limit for one model")
            mtllibs.add(tuple(rest))
            p.mtllibs.append((tuple(rest), number))
    if not p.tri_line:
        raise ObjError(f"{shown_name(source)}: no faces (f lines); nothing to draw")
    # a face read before any usemtl takes its group's last material, as glm gives a whole group
    # the material of its last usemtl (files such as Nate's al.obj name them after the faces)
    p.positions = np.frombuffer(p.positions, dtype=np.float64).reshape(-1, 3)
    p.normals = np.frombuffer(p.normals, dtype=np.float64).reshape(-1, 3)
    p.tri_v, p.tri_n = np.frombuffer(p.tri_v, dtype=np.int64), np.frombuffer(p.tri_n, dtype=np.int64)
    p.tri_group, p.tri_line = np.frombuffer(p.tri_group, dtype=np.int32), np.frombuffer(p.tri_line, dtype=np.int32)
    mats = np.frombuffer(p.tri_material, dtype=np.int32)
    fill = np.asarray(group_material, dtype=np.int32)[p.tri_group]
    p.tri_material = np.where(mats < 0, fill, mats).astype(np.int32)
    return p


def _read_obj(path: Path) -> _Parsed:
    """Two passes over the streamed file: count (stopping at the limits), then parse."""
    try:
        totals = budget.count_obj_blocks(text_blocks(path, MAX_OBJ_BYTES, MAX_LINE_BYTES), MAX_TRIANGLES)
        return parse_obj(text_lines(path, MAX_OBJ_BYTES, MAX_LINE_BYTES), str(path), _totals(totals, str(path)))
    except TextError as e:
        raise ObjError(f"{_where(str(path), e.line)}: {e}") from None
    except OSError as e:
        raise ObjError(f"{shown_name(path)}: cannot be read: {e.strerror or e}") from None


def parse_mtl(text, source: str) -> dict[str, Material]:
    """The materials of an MTL file, mapped as glm maps them (see the module's docstring);
    ``text`` as :func:`parse_obj` takes it."""
    out: dict[str, Material] = {}
    name, values = None, {}

    def finish():
        if name is not None:
            out[name] = _material(values)

    stage = f"reading {Path(source).name}"
    for number, raw in _text_lines(text):
        if number & 4095 == 0:
            progress.check(stage, number, 0)
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
        key, rest = words[0], words[1:]
        if key == "newmtl":
            finish()
            name, values = " ".join(rest), {}
            if name not in out and len(out) >= MAX_MATERIALS:
                raise ObjError(f"{_where(source, number)}: more than {MAX_MATERIALS:,} materials, the limit for one .mtl file")
        elif key in ("Ka", "Kd", "Ks", "Ke"):
            values[key] = _numbers(rest[:3], (3, 3), source, number, key)
        elif key in ("Ns", "d", "Tr"):
            values[key] = _numbers(rest[-1:] if key == "d" else rest, (1, 1), source, number, key)[0]
    finish()
    return out


def _read_mtl(path: Path) -> dict[str, Material]:
    try:
        return parse_mtl(text_lines(path, MAX_OBJ_BYTES, MAX_LINE_BYTES), str(path))
    except TextError as e:
        raise ObjError(f"{_where(str(path), e.line)}: {e}") from None
    except OSError as e:
        raise ObjError(f"{shown_name(path)}: cannot be read: {e.strerror or e}") from None


def _material(values: dict) -> Material:
    alpha = values.get("d", 1.0 - values.get("Tr", 0.0))
    alpha = min(max(alpha, 0.0), 1.0)

    def color(key, default):
        rgb = values.get(key, (default,) * 3)
        return tuple(float(_f32(c)) for c in rgb) + (float(_f32(alpha)),)

    shininess = float(_f32(values["Ns"]) / _f32(1000.0) * _f32(128.0)) if "Ns" in values else 65.0
    return Material(ambient=color("Ka", 0.2), diffuse=color("Kd", 0.8), specular=color("Ks", 0.0),
                    emission=color("Ke", 0.0), shininess=min(max(shininess, 0.0), 128.0))


def unitize(positions: np.ndarray) -> np.ndarray:
    """glmUnitize: centered on the bounding box's center, scaled by 2 / glm's largest extent."""
    v = np.asarray(positions, dtype=_f32)
    hi, lo = v.max(axis=0), v.min(axis=0)
    extent = np.abs(hi) + np.abs(lo)  # glm's width: |max| + |min|
    center = ((hi.astype(np.float64) + lo) / 2.0).astype(_f32)
    largest = float(extent.max())
    scale = _f32(2.0 / largest) if largest > 0 else _f32(1.0)
    return (v - center) * scale


def facet_normals(corners: np.ndarray) -> np.ndarray:
    """glmFacetNormals: (M, 3, 3) triangle corners -> (M, 3) unit normals, float32 (0 for zero area)."""
    c = np.asarray(corners, dtype=_f32)
    with np.errstate(over="ignore", invalid="ignore"):  # a face too large for float32: inf, refused by the caller
        n = np.cross(c[:, 1] - c[:, 0], c[:, 2] - c[:, 0]).astype(_f32)
        length = np.sqrt((n * n).sum(axis=1, dtype=_f32).astype(np.float64)).astype(_f32)
        out = np.zeros_like(n)
        ok = length > 0
        out[ok] = n[ok] / length[ok, None]
    return out


def vertex_normals(vertex_ids: np.ndarray, facets: np.ndarray, angle: float) -> np.ndarray:
    """glmVertexNormals: a normal for each corner, (M, 3) vertex ids -> (M, 3, 3) float32."""
    ids = np.asarray(vertex_ids).reshape(-1)
    m = len(facets)
    tri = np.repeat(np.arange(m), 3)
    cos_angle = _f32(math.cos(angle * math.pi / 180.0))
    # glm's list for a vertex: its triangles, newest first; the first one is the reference
    order = np.lexsort((-tri, ids))
    sid, stri = ids[order], tri[order]
    starts = np.flatnonzero(np.r_[True, sid[1:] != sid[:-1]])
    ref = np.repeat(stri[starts], np.diff(np.r_[starts, len(sid)]))
    dots = (facets[stri] * facets[ref]).sum(axis=1, dtype=_f32)
    averaged = dots > cos_angle
    contrib = np.where(averaged[:, None], facets[stri], _f32(0.0)).astype(_f32)
    sums = np.add.reduceat(contrib, starts, axis=0, dtype=_f32)
    length = np.sqrt((sums * sums).sum(axis=1, dtype=_f32).astype(np.float64)).astype(_f32)
    safe = np.where(length > 0, length, _f32(1.0))
    avg = sums / safe[:, None]
    group = np.repeat(np.arange(len(starts)), np.diff(np.r_[starts, len(sid)]))
    out_sorted = np.where(averaged[:, None], avg[group], facets[stri])
    out = np.empty((len(ids), 3), dtype=_f32)
    out[order] = out_sorted
    return out.reshape(m, 3, 3)


def _normals(p: _Parsed, positions: np.ndarray, mode: str, angle: float, source: str,
             warnings: list[str]) -> np.ndarray:
    """Each corner's normal, (M, 3, 3) float32: the file's (a face without them takes its
    facet normal, with a warning), the facet normals, or glm's smooth normals."""
    vids = p.tri_v.reshape(-1, 3)
    facets = facet_normals(positions[vids])
    bad = ~np.isfinite(facets).all(axis=1)
    if bad.any():  # float32 as glm computes it: an edge's cross product past 3.4e38 (coordinates over ~1e19)
        line = int(p.tri_line[int(np.flatnonzero(bad)[0])])
        raise ObjError(f"{shown_name(source)}:{line}: this face is too large for float32: its facet normal "
                       "overflows (coordinates over about 1e19; set unitize = true or scale the model down)")
    if mode == "file":
        nids = p.tri_n.reshape(-1, 3)
        missing = (nids < 0).any(axis=1)
        out = np.repeat(facets[:, None, :], 3, axis=1)
        if len(p.normals):
            table = p.normals.astype(_f32)
            out[~missing] = table[nids[~missing]]
        if missing.any():
            line = int(p.tri_line[int(np.flatnonzero(missing)[0])])
            warnings.append(f"{shown_name(source)}:{line}: {int(missing.sum())} triangles have no normals (v//n) "
                            "although normals = \"file\"; they take their facet normals")
        return out
    if mode == "facet":
        return np.repeat(facets[:, None, :], 3, axis=1)
    return vertex_normals(vids, facets, angle)


def _mtl_file(folder: Path, name: str) -> tuple[Path, str | None]:
    """The .mtl ``name`` beside the model, and why it is not read (None: it is a regular file)."""
    mtl = folder / name
    try:
        what = describe(mtl)
    except (OSError, ValueError):
        return mtl, "no such file beside the model"
    return mtl, None if what is None else f"is {what}, not a regular file"


def _mtl_materials(p: _Parsed, path: Path, warnings: list[str]) -> dict[str, Material]:
    out: dict[str, Material] = {}
    read = False
    names = []
    for words, line in p.mtllibs:  # file names separated by spaces, or one name with spaces in it
        whole = " ".join(words)
        names += [(whole, line)] if _mtl_file(path.parent, whole)[1] is None else [(w, line) for w in words]
    seen = set()
    for name, line in names:
        if name in seen:  # each file read once
            continue
        seen.add(name)
        progress.check(f"reading the materials of {path.name}")
        mtl, why = _mtl_file(path.parent, name)
        if why is not None:
            warnings.append(f"{shown_name(path)}:{line}: mtllib {shown_name(name)}: {why}; "
                            "its faces take the object's material")
            continue
        out.update(_read_mtl(mtl))
        if len(out) > MAX_MATERIALS:
            raise ObjError(f"{shown_name(path)}:{line}: the .mtl files define more than {MAX_MATERIALS:,} materials, "
                           "the limit for one model")
        read = True
    if read:
        used = {p.material_names[k] for k in np.unique(p.tri_material).tolist() if k >= 0}
        for name in sorted(used - set(out)):
            line = p.usemtl[name]
            warnings.append(f"{shown_name(path)}:{line}: usemtl {shown_name(name)}: no such material in the .mtl "
                            "files; its faces take the object's material")
    return out


def _few(warnings: list[str]) -> tuple[str, ...]:
    """The first :data:`MAX_WARNINGS` warnings, and how many more there are."""
    if len(warnings) <= MAX_WARNINGS:
        return tuple(warnings)
    return (*warnings[:MAX_WARNINGS - 1], f"... and {len(warnings) - MAX_WARNINGS + 1:,} more warnings like these")


def _groups(p: _Parsed, materials: dict[str, Material] | None) -> tuple[np.ndarray, tuple[ObjGroup, ...]]:
    """The draw order (triangles grouped by material, first use first) and the runs."""
    known = np.array([materials is not None and name in materials for name in p.material_names] + [False])
    ids = p.tri_material.astype(np.int64)
    ids = np.where(known[ids], ids, -1)  # -1 (also known[-1], False): the object's own material
    uniq, first = np.unique(ids, return_index=True)
    by_use = uniq[np.argsort(first, kind="stable")]  # the material ids, in the order first used
    rank_of = np.empty(len(p.material_names) + 1, dtype=np.int64)
    rank_of[by_use] = np.arange(len(by_use))  # index -1 is the last slot
    rank = rank_of[ids]
    order = np.argsort(rank, kind="stable")
    counts = np.bincount(rank, minlength=len(by_use))
    groups, start = [], 0
    for k, count in zip(by_use.tolist(), counts.tolist()):
        name = None if k < 0 else p.material_names[k]
        groups.append(ObjGroup(name or "", None if name is None else materials[name], start, count))
        start += count
    return order, tuple(groups)


def build_obj(path: str | os.PathLike, normals: str = "smooth", smoothing_angle: float = 90.0,
              unitize_model: bool = True, materials: str = "mtl") -> ObjModel:
    """Read ``path`` and prepare it as glm does (see the module's docstring).

    The file is streamed twice: once to count its lines and triangles (refused at the limits
    before anything is built), once to read them into flat arrays.

    Raises
    ------
    ObjError
        The file cannot be read (not a regular file, too large), or a line is bad
        (``FILE:LINE: what``).
    """
    if normals not in NORMALS:
        raise GeometryError(f"normals must be one of {', '.join(NORMALS)}, not {normals!r}")
    if materials not in MATERIALS:
        raise GeometryError(f"materials must be one of {', '.join(MATERIALS)}, not {materials!r}")
    path = Path(path)
    source = str(path)
    p = _read_obj(path)
    positions = p.positions.astype(_f32)
    if unitize_model:
        positions = unitize(positions)
    warnings: list[str] = []
    progress.check(f"preparing {path.name}")
    corner_normals = _normals(p, positions, normals, smoothing_angle, source, warnings)
    progress.check(f"preparing {path.name}")
    mats = _mtl_materials(p, path, warnings) if materials == "mtl" else None
    order, groups = _groups(p, mats)
    vids = p.tri_v.reshape(-1, 3)[order]
    pos = positions[vids].reshape(-1, 3)
    nrm = corner_normals[order].reshape(-1, 3)
    indices = np.arange(len(pos), dtype=np.uint32).reshape(-1, 3)
    return ObjModel(Mesh(pos, nrm, indices, "ccw"), groups, _few(warnings))


@lru_cache(maxsize=32)
def _cached(path: str, stamp: tuple, normals: str, angle: float, unitize_model: bool, materials: str) -> ObjModel:
    return build_obj(path, normals, angle, unitize_model, materials)


def file_stamp(path: str | os.PathLike) -> tuple | None:
    """What tells a changed file: (modification time, size); None if it cannot be read."""
    try:
        st = os.stat(path)
    except (OSError, ValueError):
        return None
    return (st.st_mtime_ns, st.st_size)


def load_obj(path: str | os.PathLike, normals: str = "smooth", smoothing_angle: float = 90.0,
             unitize: bool = True, materials: str = "mtl") -> ObjModel:
    """:func:`build_obj`, cached until the file (its size or modification time) changes."""
    stamp = file_stamp(path)
    if stamp is None:
        return build_obj(path, normals, smoothing_angle, unitize, materials)  # raises the reason
    return _cached(os.path.abspath(path), stamp, normals, float(smoothing_angle), bool(unitize), materials)


def models_dir() -> Path:
    """Where the shipped models are: presets/models (package data tutor/presets/models)."""
    return presets.presets_dir() / "models"


def shipped_models() -> list[tuple[str, Path]]:
    """The models the tutor ships, as (name, path to the .obj), by name."""
    return [(p.stem, p) for p in sorted(models_dir().glob("*.obj"))]
