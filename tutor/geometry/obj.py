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

Bad input raises :class:`ObjError` with one line ``FILE:LINE: what``.
"""
from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..scene import Material, presets, progress
from .mesh import MAX_TRIANGLES, GeometryError, Mesh

#: Largest .obj or .mtl file read, in bytes.
MAX_OBJ_BYTES = 256 * 1024 * 1024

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
    positions: list
    normals: list
    tri_v: list  # 3 per triangle: the corners' vertex indices, 0-based
    tri_n: list  # 3 per triangle: the corners' normal indices, 0-based, -1 if none
    tri_material: list  # per triangle: material name or None
    tri_group: list  # per triangle: its group's name
    tri_line: list
    mtllibs: list  # (the words after mtllib, line)
    usemtl: dict  # material name -> the line of its first usemtl
    totals: dict  # "v", "vn", "vt" -> how many the whole file has
    texcoords: int = 0


def _decode(data: bytes, source: str) -> str:
    if len(data) > MAX_OBJ_BYTES:
        raise ObjError(f"{source}: the file is more than {MAX_OBJ_BYTES:,} bytes, the limit")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        raise ObjError(f"{source}:{line}: not UTF-8 text (byte {e.start}); OBJ files are text") from None


def _numbers(words: list[str], count: tuple[int, int], source: str, line: int, what: str) -> list[float]:
    lo, hi = count
    if not lo <= len(words) <= hi:
        want = f"{lo}" if lo == hi else f"{lo} to {hi}"
        raise ObjError(f"{source}:{line}: {what} needs {want} numbers, got {len(words)}")
    out = []
    for w in words:
        try:
            x = float(w)
        except ValueError:
            raise ObjError(f"{source}:{line}: {w!r} is not a number") from None
        if not math.isfinite(x):
            raise ObjError(f"{source}:{line}: {w} is not a finite number")
        out.append(x)
    return out


_PLURAL = {"vertex": "vertices", "normal": "normals", "texture coordinate": "texture coordinates"}


def _index(text: str, counts: tuple[int, int], source: str, line: int, what: str) -> int:
    """A 1-based OBJ index (up to ``counts[1]``, the file's total, as glm counts them in a first
    pass) or a negative one (counted back from the ``counts[0]`` read so far) -> 0-based."""
    so_far, total = counts
    try:
        k = int(text)
    except ValueError:
        raise ObjError(f"{source}:{line}: {what} index {text!r} is not an integer") from None
    i = k - 1 if k > 0 else so_far + k
    if k == 0 or not 0 <= i < (total if k > 0 else so_far):
        raise ObjError(f"{source}:{line}: {what} index {k} is out of range (1..{total}, or -1..-{so_far} "
                       f"counted back: the file has {total} {_PLURAL[what]}, {so_far} before this line)")
    return i


def _fast_indices(words: list[str], so_far: int, total: int) -> list[int] | None:
    """Plain vertex indices (``f 1 2 3``), 0-based, when every one is a valid integer; else None
    (the careful path then says what is wrong)."""
    try:
        ks = [int(w) for w in words]
    except ValueError:
        return None
    out = [k - 1 if k > 0 else so_far + k for k in ks]
    if min(ks) < 0 and any(k < 0 and not 0 <= i < so_far for k, i in zip(ks, out)):
        return None
    return out if 0 not in ks and max(out) < total else None


def _face(words: list[str], p: _Parsed, material: str | None, group: str, source: str, line: int) -> None:
    if len(words) < 3:
        raise ObjError(f"{source}:{line}: a face needs at least 3 vertices, got {len(words)}")
    vs = _fast_indices(words, len(p.positions), p.totals["v"])
    ns = [-1] * len(words)
    if vs is None:
        vs = []
        for k, w in enumerate(words):
            parts = w.split("/")
            if len(parts) > 3 or parts[0] == "":
                raise ObjError(f"{source}:{line}: {w!r} is not v, v/t, v//n or v/t/n")
            vs.append(_index(parts[0], (len(p.positions), p.totals["v"]), source, line, "vertex"))
            if len(parts) > 1 and parts[1] != "":
                _index(parts[1], (p.texcoords, p.totals["vt"]), source, line, "texture coordinate")
            if len(parts) == 3 and parts[2] != "":
                ns[k] = _index(parts[2], (len(p.normals), p.totals["vn"]), source, line, "normal")
    count = len(words) - 2
    if len(p.tri_line) + count > MAX_TRIANGLES:
        raise ObjError(f"{source}:{line}: more than {MAX_TRIANGLES:,} triangles, the limit for one mesh")
    for k in range(1, len(words) - 1):  # glm's fan
        p.tri_v += (vs[0], vs[k], vs[k + 1])
        p.tri_n += (ns[0], ns[k], ns[k + 1])
    p.tri_material += [material] * count
    p.tri_group += [group] * count
    p.tri_line += [line] * count


_STATEMENT = re.compile(r"^[ \t]*(vn|vt|v)[ \t]", re.M)
#: Characters split or counted at a time: a whole 10 MB file at once held the interpreter's lock
#: for half a second, and the window that waits on a worker reading it stopped drawing as long.
_CHUNK = 1 << 18


def _lines_and_totals(text: str, stage: str) -> tuple[list[str], dict[str, int]]:
    """``text.splitlines()``, and how many ``v``, ``vn`` and ``vt`` lines the text has (glm's first
    pass), a chunk at a time (each cut after a newline, so the result is the same)."""
    lines: list[str] = []
    totals = {"v": 0, "vn": 0, "vt": 0}
    start = 0
    while start < len(text):
        cut = text.find("\n", start + _CHUNK)
        end = len(text) if cut < 0 else cut + 1
        chunk = text[start:end]
        lines += chunk.splitlines()
        for key in _STATEMENT.findall(chunk):
            totals[key] += 1
        progress.check(stage, 0, 0)
        start = end
    return lines, totals


def parse_obj(text: str, source: str) -> _Parsed:
    """The statements of an OBJ file (``source`` names it in messages)."""
    lines, totals = _lines_and_totals(text, f"reading {Path(source).name}")
    p = _Parsed([], [], [], [], [], [], [], [], {}, totals)
    material: str | None = None
    group, group_material = "default", {"default": None}  # glm's groups, each with its own material
    stage = f"reading {Path(source).name}"
    for number, raw in enumerate(lines, 1):
        if number & 4095 == 0:
            progress.check(stage, number, len(lines))
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
        key, rest = words[0], words[1:]
        if key == "v":
            p.positions.append(_numbers(rest, (3, 7), source, number, "v")[:3])
        elif key == "vn":
            p.normals.append(_numbers(rest, (3, 3), source, number, "vn"))
        elif key == "vt":
            _numbers(rest, (1, 3), source, number, "vt")
            p.texcoords += 1
        elif key == "f":
            _face(rest, p, material, group, source, number)
        elif key == "usemtl":
            material = group_material[group] = " ".join(rest) or None
            p.usemtl.setdefault(material, number)
        elif key in ("g", "group"):  # glm: the group takes the material current now, until a usemtl in it
            group = " ".join(rest)
            group_material[group] = material
        elif key == "mtllib" and rest:
            p.mtllibs.append((tuple(rest), number))
    if not p.tri_line:
        raise ObjError(f"{source}: no faces (f lines); nothing to draw")
    # a face read before any usemtl takes its group's last material, as glm gives a whole group
    # the material of its last usemtl (files such as Nate's al.obj name them after the faces)
    p.tri_material = [m if m is not None else group_material[g] for m, g in zip(p.tri_material, p.tri_group)]
    return p


def _read_text(path: Path) -> str:
    try:
        size = path.stat().st_size
        if size > MAX_OBJ_BYTES:
            raise ObjError(f"{path}: the file is {size:,} bytes; the limit is {MAX_OBJ_BYTES:,}")
        with open(path, "rb") as f:  # bounded: a pipe or a device has no size to check first
            data = f.read(MAX_OBJ_BYTES + 1)
    except OSError as e:
        raise ObjError(f"{path}: cannot be read: {e.strerror or e}") from None
    return _decode(data, str(path))


def parse_mtl(text: str, source: str) -> dict[str, Material]:
    """The materials of an MTL file, mapped as glm maps them (see the module's docstring)."""
    out: dict[str, Material] = {}
    name, values = None, {}

    def finish():
        if name is not None:
            out[name] = _material(values)

    for number, raw in enumerate(text.splitlines(), 1):
        if number & 4095 == 0:
            progress.check(f"reading {Path(source).name}")
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
        key, rest = words[0], words[1:]
        if key == "newmtl":
            finish()
            name, values = " ".join(rest), {}
        elif key in ("Ka", "Kd", "Ks", "Ke"):
            values[key] = _numbers(rest[:3], (3, 3), source, number, key)
        elif key in ("Ns", "d", "Tr"):
            values[key] = _numbers(rest[-1:] if key == "d" else rest, (1, 1), source, number, key)[0]
    finish()
    return out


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
    vids = np.array(p.tri_v, dtype=np.int64).reshape(-1, 3)
    facets = facet_normals(positions[vids])
    if mode == "file":
        nids = np.array(p.tri_n, dtype=np.int64).reshape(-1, 3)
        missing = (nids < 0).any(axis=1)
        out = np.repeat(facets[:, None, :], 3, axis=1)
        if p.normals:
            table = np.asarray(p.normals, dtype=_f32)
            out[~missing] = table[nids[~missing]]
        if missing.any():
            line = p.tri_line[int(np.flatnonzero(missing)[0])]
            warnings.append(f"{source}:{line}: {int(missing.sum())} triangles have no normals (v//n) although "
                            "normals = \"file\"; they take their facet normals")
        return out
    if mode == "facet":
        return np.repeat(facets[:, None, :], 3, axis=1)
    return vertex_normals(vids, facets, angle)


def _mtl_materials(p: _Parsed, path: Path, warnings: list[str]) -> dict[str, Material]:
    out: dict[str, Material] = {}
    read = False
    names = []
    for words, line in p.mtllibs:  # file names separated by spaces, or one name with spaces in it
        whole = " ".join(words)
        names += [(whole, line)] if (path.parent / whole).is_file() else [(w, line) for w in words]
    for name, line in names:
        progress.check(f"reading the materials of {path.name}")
        mtl = path.parent / name
        if not mtl.is_file():
            warnings.append(f"{path}:{line}: mtllib {name}: no such file beside the model; "
                            "its faces take the object's material")
            continue
        out.update(parse_mtl(_read_text(mtl), str(mtl)))
        read = True
    if read:
        for name in sorted({m for m in p.tri_material if m is not None} - set(out)):
            line = p.usemtl[name]
            warnings.append(f"{path}:{line}: usemtl {name}: no such material in the .mtl files; "
                            "its faces take the object's material")
    return out


def _groups(p: _Parsed, materials: dict[str, Material] | None) -> tuple[np.ndarray, tuple[ObjGroup, ...]]:
    """The draw order (triangles grouped by material, first use first) and the runs."""
    names = [m if materials is not None and m in materials else None for m in p.tri_material]
    first_use: dict[str | None, int] = {}
    for name in names:
        first_use.setdefault(name, len(first_use))
    rank = np.array([first_use[n] for n in names])
    order = np.argsort(rank, kind="stable")
    groups, start = [], 0
    for name, _ in sorted(first_use.items(), key=lambda kv: kv[1]):
        count = int((rank == first_use[name]).sum())
        groups.append(ObjGroup(name or "", None if name is None else materials[name], start, count))
        start += count
    return order, tuple(groups)


def build_obj(path: str | os.PathLike, normals: str = "smooth", smoothing_angle: float = 90.0,
              unitize_model: bool = True, materials: str = "mtl") -> ObjModel:
    """Read ``path`` and prepare it as glm does (see the module's docstring).

    Raises
    ------
    ObjError
        The file cannot be read, or a line is bad (``FILE:LINE: what``).
    """
    if normals not in NORMALS:
        raise GeometryError(f"normals must be one of {', '.join(NORMALS)}, not {normals!r}")
    if materials not in MATERIALS:
        raise GeometryError(f"materials must be one of {', '.join(MATERIALS)}, not {materials!r}")
    path = Path(path)
    source = str(path)
    p = parse_obj(_read_text(path), source)
    positions = np.asarray(p.positions, dtype=_f32)
    if unitize_model:
        positions = unitize(positions)
    warnings: list[str] = []
    progress.check(f"preparing {path.name}")
    corner_normals = _normals(p, positions, normals, smoothing_angle, source, warnings)
    progress.check(f"preparing {path.name}")
    mats = _mtl_materials(p, path, warnings) if materials == "mtl" else None
    order, groups = _groups(p, mats)
    vids = np.array(p.tri_v, dtype=np.int64).reshape(-1, 3)[order]
    pos = positions[vids].reshape(-1, 3)
    nrm = corner_normals[order].reshape(-1, 3)
    indices = np.arange(len(pos), dtype=np.uint32).reshape(-1, 3)
    return ObjModel(Mesh(pos, nrm, indices, "ccw"), groups, tuple(warnings))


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
