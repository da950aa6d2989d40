"""Scene files: TOML -> validated :class:`Scene`, and back (atomically).

Every problem in a file is reported, not only the first, as a
:class:`Problem` naming the field path (``lights[1].spot_cutoff``), the value
and what is allowed.  A failed load raises :class:`SceneError` and returns
nothing, so the scene already open is never touched.
"""

from __future__ import annotations

import json
import math
import os
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import tomli_w

from . import budget, fields, numbers, object_state, presets, progress
from .files import atomic_write, read_limited, shown_name
from .model import (
    FORMAT_VERSION,
    MAX_CLIP_PLANES,
    MAX_LIGHTS,
    MAX_SIZE,
    MAX_TESSELLATION,
    MIN_TESSELLATION,
    ORTHO_NAMES,
    SHAPE_ARG_INFO,
    SHAPE_ARGS,
    VERTEX_SHAPES,
    Camera,
    ColorMaterial,
    Fog,
    Light,
    LightModel,
    LookAt,
    Material,
    Object,
    Perspective,
    Scene,
    State,
    Transform,
    WorldView,
)

# Bounded so that the largest file allowed is read, rendered and exported in
# seconds (`tutor bench limits` measures it): tomllib reads about a MiB a second.
MAX_FILE_BYTES = 4 * 1024 * 1024
MAX_OBJECTS = 1_000
MAX_TRIANGLE_VERTICES = 30_000  # all [[objects]] triangle lists together
MAX_TRANSFORM_STEPS = 10_000  # all objects' transform steps together
MAX_MATERIALS = 1_000
MAX_IDS = 64  # the longest list of ids a field takes (an object's lights: 8)
MAX_PIXELS = 4096 * 4096  # width x height: a 16384 x 16384 render took 4 GB and 20 s


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a scene file: where, and what."""

    path: str
    message: str

    def __str__(self) -> str:
        return f"{self.path}: {self.message}" if self.path else self.message


class SceneError(ValueError):
    """A scene file that cannot be loaded; ``problems`` lists every reason."""

    def __init__(self, source: str, problems: list[Problem]):
        self.source = source
        self.problems = problems
        super().__init__("\n".join(f"{shown_name(source)}: {p}" for p in problems))


def _fmt(value: Any, depth: int = 0) -> str:
    """A value as the user wrote it (TOML-ish), for messages; lists nested deeper than 3 as ``[...]``."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value) if abs(value) < 10**30 else f"a {value.bit_length()}-bit integer"
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        if value.is_integer() and abs(value) < 1e16:
            return str(int(value))
        if numbers.to_float32(value) == value:  # a value as GL holds it: its shortest float32 decimal
            value = numbers.shortest_decimal(value)
        return repr(value)
    if isinstance(value, str):
        return repr(value) if len(value) < 60 else repr(value[:57] + "...")
    if isinstance(value, (list, tuple)):
        if depth >= 3:
            return "[...]" if value else "[]"
        inner = ", ".join(_fmt(v, depth + 1) for v in value[:8])
        return f"[{inner}{', ...' if len(value) > 8 else ''}]"
    if isinstance(value, dict):
        return "a table"
    if hasattr(value, "isoformat"):  # TOML dates and times
        return value.isoformat()
    return type(value).__name__


def _kind(value: Any) -> str:
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return "a number"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a table"
    return "a " + type(value).__name__


class _Reader:
    """Walks a parsed TOML document, converting and collecting problems."""

    def __init__(self, base_dir: str | None = None) -> None:
        self.problems: list[Problem] = []
        self.base_dir = base_dir  # the scene file's folder: OBJ paths are relative to it

    def problem(self, path: str, message: str) -> None:
        self.problems.append(Problem(path, message))

    # -- tables -------------------------------------------------------------
    def table(self, value: Any, path: str, allowed: tuple[str, ...]) -> dict | None:
        if not isinstance(value, dict):
            self.problem(path, f"{_fmt(value)} is {_kind(value)}; expected a table")
            return None
        for key in value:
            if key not in allowed:
                self.problem(_join(path, key), f"unknown key (allowed: {', '.join(allowed)})")
        return value

    # -- scalars ------------------------------------------------------------
    def number(
        self,
        value: Any,
        path: str,
        rng: fields.Range | None = None,
    ) -> float | None:
        """A finite number, as the float32 GL holds, inside ``rng`` (None, with a problem, if not)."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.problem(path, f"{_fmt(value)} is {_kind(value)}; expected a number")
            return None
        try:
            x = float(value)
        except OverflowError:
            self.problem(path, f"{_fmt(value)} is too large a number")
            return None
        if not math.isfinite(x):
            self.problem(path, f"{_fmt(x)} is not a finite number")
            return None
        written, x = x, numbers.to_float32(x)
        if x is None:
            self.problem(path, f"{_fmt(written)} is outside float32's range {numbers.FLOAT32_RANGE} (GL stores it as a GLfloat)")
            return None
        if rng is not None and not rng.contains(x):
            as32 = "" if numbers.shortest_decimal(x) == written else f" (as a float32, {_fmt(x)})"
            self.problem(path, rng.problem(x, shown=f"{_fmt(written)}{as32}"))
            return None
        return x

    def integer(self, value: Any, path: str, lo: int | None = None, hi: int | None = None) -> int | None:
        if isinstance(value, bool) or not isinstance(value, int):
            if isinstance(value, float) and math.isfinite(value) and value.is_integer():
                value = int(value)
            else:
                self.problem(path, f"{_fmt(value)} is {_kind(value)}; expected a whole number")
                return None
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            if hi is None:
                rng = f">= {lo}"
            elif lo is None:
                rng = f"<= {hi}"
            else:
                rng = f"{lo}..{hi}"
            verb = "must be" if rng[0] in "<>" else "is outside"
            self.problem(path, f"{_fmt(value)} {verb} {rng}")
            return None
        return value

    def boolean(self, value: Any, path: str) -> bool | None:
        if not isinstance(value, bool):
            self.problem(path, f"{_fmt(value)} is {_kind(value)}; expected true or false")
            return None
        return value

    def string(self, value: Any, path: str, max_len: int = 100_000) -> str | None:
        if not isinstance(value, str):
            self.problem(path, f"{_fmt(value)} is {_kind(value)}; expected a string")
            return None
        if len(value) > max_len:
            self.problem(path, f"a string of {len(value)} characters is longer than {max_len}")
            return None
        return value

    def choice(self, value: Any, path: str, choices: tuple[str, ...]) -> str | None:
        if not isinstance(value, str) or value not in choices:
            self.problem(path, f"{_fmt(value)} is not one of {', '.join(repr(c) for c in choices)}")
            return None
        return value

    def vector(self, value: Any, path: str, sizes: tuple[int, ...]) -> tuple[float, ...] | None:
        want = " or ".join(str(n) for n in sizes)
        if not isinstance(value, list):
            self.problem(path, f"{_fmt(value)} is {_kind(value)}; expected a list of {want} numbers")
            return None
        if len(value) not in sizes:
            self.problem(path, f"{_fmt(value)} has {len(value)} numbers; expected {want}")
            return None
        out = []
        ok = True
        for i, v in enumerate(value):
            x = self.number(v, f"{path}[{i}]")
            ok = ok and x is not None
            out.append(x)
        return tuple(out) if ok else None  # type: ignore[return-value]

    def ids(self, value: Any, path: str, rng: fields.Range | None) -> tuple[int, ...] | None:
        """A list of distinct whole numbers inside ``rng`` (light ids), sorted."""
        if not isinstance(value, list):
            self.problem(path, f"{_fmt(value)} is {_kind(value)}; expected a list of whole numbers")
            return None
        lo, hi = (None, None) if rng is None else (rng.lo, rng.hi)
        out = [self.integer(v, f"{path}[{i}]", None if lo is None else int(lo), None if hi is None else int(hi))
               for i, v in enumerate(value[:MAX_IDS + 1])]
        if len(value) > MAX_IDS:
            self.problem(path, f"a list of {len(value):,} is longer than {MAX_IDS}")
            return None
        if any(v is None for v in out):
            return None
        if len(set(out)) != len(out):
            self.problem(path, f"{_fmt(value)} names an id twice")
            return None
        return tuple(sorted(out))  # type: ignore[arg-type]

    def color(self, value: Any, path: str) -> tuple[float, float, float, float] | None:
        v = self.vector(value, path, (3, 4))
        if v is None:
            return None
        return v + (1.0,) if len(v) == 3 else v  # type: ignore[return-value]


_BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")


def _join(path: str, key: str) -> str:
    if not _BARE_KEY.fullmatch(key):
        key = json.dumps(key)  # a TOML basic string: quotes, and escapes for newlines
    return f"{path}.{key}" if path else key


# -- the sections ------------------------------------------------------------
# Each section's plain fields are read by their description (tutor.scene.fields);
# the code below adds only what one description cannot say: defaults that depend
# on another field, checks across fields, and the tables inside tables.

TOP_KEYS = (
    "format",
    "title",
    "notes",
    "size",
    *fields.names(Scene),
    "camera",
    "state",
    "light_model",
    "lights",
    "materials",
    "objects",
    "world_view",
    "fog",
)
# Old files said the shading as two fields; they still load (docs/scene-format.md).
LEGACY_SHADING_KEYS = ("shade_model", "per_pixel")
LEGACY_SHADE_MODELS = ("smooth", "flat")
OBJECT_COMMON_KEYS = ("shape", "transform", "material", "back_material", *fields.names(Object))


def _read_value(r: _Reader, info: fields.FieldInfo, value: Any, path: str) -> Any:
    """One value of a described field, converted and checked (None, with a problem, if bad)."""
    kind = info.kind
    if kind == "bool":
        return r.boolean(value, path)
    if kind == "choice":
        return r.choice(value, path, info.choice_values)
    if kind == "text":
        return r.string(value, path)
    if kind == "int":
        rng = info.range
        return r.integer(value, path, None if rng is None else rng.lo, None if rng is None else rng.hi)
    if kind in fields.VECTOR_SIZES:
        return r.color(value, path) if kind == "color" else r.vector(value, path, fields.VECTOR_SIZES[kind])
    if kind == "number":
        return r.number(value, path, info.range)
    if kind == "ids":
        return r.ids(value, path, info.range)
    raise AssertionError(f"no reader for the kind {kind!r} ({path})")


def _read_fields(r: _Reader, cls: type, t: dict, path: str, skip: tuple[str, ...] = ()) -> dict[str, Any]:
    """The described fields of ``cls`` that the table ``t`` gives (bad ones left out)."""
    kw: dict[str, Any] = {}
    for d in fields.described(cls):
        if d.name in t and d.name not in skip and d.info.kind != "planes":
            value = _read_value(r, d.info, t[d.name], _join(path, d.name))
            if value is not None:
                kw[d.name] = value
    return kw


def _read_look_at(r: _Reader, value: Any) -> LookAt | None:
    la = r.table(value, "camera.look_at", fields.names(LookAt))
    if la is None:
        return None
    before = len(r.problems)
    parts = {d.name: d.default for d in fields.described(LookAt)}
    parts.update(_read_fields(r, LookAt, la, "camera.look_at"))
    if len(r.problems) != before:
        return None
    eye, center, up = parts["eye"], parts["center"], parts["up"]
    f = [c - e for c, e in zip(center, eye)]
    if math.sqrt(sum(x * x for x in f)) < 1e-12:
        r.problem("camera.look_at", "eye and center are the same point; gluLookAt needs a direction")
        return None
    cross = (f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0])
    if math.sqrt(sum(x * x for x in cross)) < 1e-12:
        r.problem("camera.look_at.up", f"{_fmt(list(up))} is parallel to the view direction (or zero)")
        return None
    return LookAt(**parts)


def _read_perspective(r: _Reader, value: Any) -> Perspective | None:
    p = r.table(value, "camera.perspective", fields.names(Perspective))
    if p is None:
        return None
    before = len(r.problems)
    kw = _read_fields(r, Perspective, p, "camera.perspective")
    if len(r.problems) != before:
        return None
    made = Perspective(**kw)
    if made.far <= made.near:
        r.problem("camera.perspective.far", f"{_fmt(made.far)} must be greater than near ({_fmt(made.near)})")
        return None
    return made


def _read_ortho(r: _Reader, value: Any) -> tuple[float, ...] | None:
    o = _read_value(r, fields.info(Camera, "ortho"), value, "camera.ortho")
    if o is None:
        return None
    ok = True
    for i in (0, 2, 4):
        if o[i] == o[i + 1]:
            r.problem("camera.ortho", f"{ORTHO_NAMES[i]} and {ORTHO_NAMES[i + 1]} are both {_fmt(o[i])}; "
                                      "glOrtho needs them to differ")
            ok = False
    return o if ok else None


def _read_camera(r: _Reader, value: Any) -> Camera:
    t = r.table(value, "camera", ("look_at", "perspective", "ortho"))
    if t is None:
        return Camera()
    look_at = _read_look_at(r, t["look_at"]) if "look_at" in t else None
    perspective = _read_perspective(r, t["perspective"]) if "perspective" in t else None
    ortho = _read_ortho(r, t["ortho"]) if "ortho" in t else None
    if "perspective" in t and "ortho" in t:
        r.problem("camera", "has both perspective and ortho; give one")
    return Camera(look_at, perspective, ortho)  # type: ignore[arg-type]


def _read_legacy_shading(r: _Reader, t: dict) -> str | None:
    """``shade_model`` + ``per_pixel`` (format 1 before the one shading field) as a shading."""
    if "shading" in t:
        r.problem("state.shading", "given together with shade_model or per_pixel (its old form); give shading alone")
        return None
    model = r.choice(t.get("shade_model", "smooth"), "state.shade_model", LEGACY_SHADE_MODELS)
    per_pixel = r.boolean(t.get("per_pixel", False), "state.per_pixel")
    if model is None or per_pixel is None:
        return None
    return "per-pixel" if per_pixel else model


def _read_clip_planes(r: _Reader, planes: Any) -> tuple | None:
    if not isinstance(planes, list):
        r.problem("state.clip_planes", f"{_fmt(planes)} is {_kind(planes)}; expected a list of [a, b, c, d] planes")
        return None
    if len(planes) > MAX_CLIP_PLANES:
        r.problem("state.clip_planes", f"{len(planes)} planes; OpenGL has at most {MAX_CLIP_PLANES}")
        return None
    return tuple(r.vector(p, f"state.clip_planes[{i}]", (4,)) for i, p in enumerate(planes))


def _read_state(r: _Reader, value: Any) -> State:
    t = r.table(value, "state", (*fields.names(State), "color_material", *LEGACY_SHADING_KEYS))
    if t is None:
        return State()
    kw = _read_fields(r, State, t, "state")
    if any(key in t for key in LEGACY_SHADING_KEYS):
        shading = _read_legacy_shading(r, t)
        if shading is not None:
            kw["shading"] = shading
    if "color_material" in t:
        cm = r.table(t["color_material"], "state.color_material", fields.names(ColorMaterial))
        if cm is not None:
            kw["color_material"] = ColorMaterial(**_read_fields(r, ColorMaterial, cm, "state.color_material"))
    if "clip_planes" in t:
        planes = _read_clip_planes(r, t["clip_planes"])
        if planes is not None:
            kw["clip_planes"] = planes
    return State(**kw)


def _read_light_model(r: _Reader, value: Any) -> LightModel:
    t = r.table(value, "light_model", fields.names(LightModel))
    if t is None:
        return LightModel()
    return LightModel(**_read_fields(r, LightModel, t, "light_model"))


def _read_fog(r: _Reader, value: Any) -> Fog:
    t = r.table(value, "fog", fields.names(Fog))
    return Fog() if t is None else Fog(**_read_fields(r, Fog, t, "fog"))


def _read_lights(r: _Reader, value: Any) -> tuple[Light, ...]:
    if not isinstance(value, list):
        r.problem("lights", f"{_fmt(value)} is {_kind(value)}; expected [[lights]] tables")
        return ()
    if len(value) > MAX_LIGHTS:
        r.problem("lights", f"{len(value)} lights; OpenGL has {MAX_LIGHTS} (GL_LIGHT0..GL_LIGHT7)")
        return ()
    lights = []
    seen: dict[int, int] = {}
    for i, item in enumerate(value):
        path = f"lights[{i}]"
        t = r.table(item, path, fields.names(Light))
        if t is None:
            continue
        kw = _read_fields(r, Light, t, path, skip=("id",))
        # a light without an id is GL_LIGHT0 + its place in the list
        light_id = _read_value(r, fields.info(Light, "id"), t.get("id", i), f"{path}.id")
        if light_id is not None:
            if light_id in seen:
                r.problem(f"{path}.id", f"{light_id} is already used by lights[{seen[light_id]}]")
            seen[light_id] = i
            kw["id"] = light_id
        lights.append(Light(**kw))
    return tuple(lights)


def _read_material(r: _Reader, value: Any, path: str) -> Material | None:
    t = r.table(value, path, (*fields.names(Material), "ambient_and_diffuse"))
    if t is None:
        return None
    kw: dict[str, Any] = {}
    if "ambient_and_diffuse" in t:  # glMaterialfv(GL_AMBIENT_AND_DIFFUSE): one color for both
        c = r.color(t["ambient_and_diffuse"], f"{path}.ambient_and_diffuse")
        if c is not None:
            kw["ambient"] = kw["diffuse"] = c
        for key in ("ambient", "diffuse"):
            if key in t:
                r.problem(f"{path}.{key}", "given together with ambient_and_diffuse; give one or the other")
    kw.update(_read_fields(r, Material, t, path, skip=tuple(kw)))
    return Material(**kw)


def read_material(value: Any, path: str) -> tuple[Material | None, list[Problem]]:
    """A material table (a preset's, or a scene's), checked: (material, []) or (None, problems)."""
    r = _Reader()
    m = _read_material(r, value, path)
    return (None, r.problems) if r.problems else (m, [])


def _read_materials(r: _Reader, value: Any) -> tuple[tuple[str, Material], ...]:
    if not isinstance(value, dict):
        r.problem("materials", f"{_fmt(value)} is {_kind(value)}; expected [materials.NAME] tables")
        return ()
    out = []
    for name, item in value.items():
        m = _read_material(r, item, _join("materials", name))
        if m is not None:
            out.append((name, m))
    return tuple(out)


def _read_material_ref(
    r: _Reader, value: Any, path: str, scene_materials: dict[str, Material]
) -> str | Material | None:
    if isinstance(value, str):
        if value not in scene_materials and value not in presets.material_names():
            r.problem(path, f"{_fmt(value)} is not a material of this scene ([materials]) nor a preset (see `tutor presets`)")
            return None
        return value
    if isinstance(value, dict):
        return _read_material(r, value, path)
    r.problem(path, f"{_fmt(value)} is {_kind(value)}; expected a material name or an inline table")
    return None


def _read_transform(r: _Reader, value: Any, path: str) -> tuple[Transform, ...]:
    if not isinstance(value, list):
        r.problem(path, f"{_fmt(value)} is {_kind(value)}; expected a list of {{ translate | rotate | scale = [...] }}")
        return ()
    out = []
    for i, step in enumerate(value):
        p = f"{path}[{i}]"
        if not isinstance(step, dict) or len(step) != 1:
            r.problem(p, f"{_fmt(step)} must be a table with exactly one of translate, rotate, scale")
            continue
        (kind, v), = step.items()
        if kind not in ("translate", "rotate", "scale"):
            r.problem(_join(p, kind), "unknown key (allowed: translate, rotate, scale)")
            continue
        vec = r.vector(v, f"{p}.{kind}", (4,) if kind == "rotate" else (3,))
        if vec is not None:
            out.append(Transform(kind, vec))
    return tuple(out)


def _read_shape_arg(r: _Reader, shape: str, name: str, value: Any, path: str) -> float | int | None:
    """One GLUT argument: a tessellation count from GLUT's minimum for the shape, or a size > 0."""
    info = SHAPE_ARG_INFO[name]
    if info.kind == "int":
        return r.integer(value, path, MIN_TESSELLATION.get((shape, name), 1), MAX_TESSELLATION)
    if name == "path":
        return _read_obj_path(r, value, path)
    return _read_value(r, info, value, path)


def _read_obj_path(r: _Reader, value: Any, path: str) -> str | None:
    """An OBJ model's path, made absolute against the scene file's folder (when there is one)."""
    text = r.string(value, path, max_len=4096)
    if text is None:
        return None
    if not text.strip():
        r.problem(path, "empty; the .obj file, relative to the scene file")
        return None
    if r.base_dir is not None and not os.path.isabs(text):
        text = os.path.normpath(os.path.join(r.base_dir, text))
    return text


def _read_object(r: _Reader, item: Any, path: str, scene_materials: dict[str, Material]) -> Object | None:
    if not isinstance(item, dict):
        r.problem(path, f"{_fmt(item)} is {_kind(item)}; expected an [[objects]] table")
        return None
    shape = item.get("shape")
    if shape is None:
        r.problem(f"{path}.shape", f"missing; one of {', '.join(SHAPE_ARGS)}")
        return None
    if not isinstance(shape, str) or shape not in SHAPE_ARGS:
        r.problem(f"{path}.shape", f"{_fmt(shape)} is not one of {', '.join(SHAPE_ARGS)}")
        return None
    arg_names = tuple(name for name, _ in SHAPE_ARGS[shape])
    extra = ("vertices", "normals", "colors") if shape in VERTEX_SHAPES else ()
    t = r.table(item, path, OBJECT_COMMON_KEYS + arg_names + extra)
    if t is None:
        return None
    before = len(r.problems)
    kw: dict[str, Any] = {"shape": shape}
    args = []
    for name, default in SHAPE_ARGS[shape]:
        if name in t:
            v = _read_shape_arg(r, shape, name, t[name], f"{path}.{name}")
            if v is not None:
                args.append((name, v))
    kw["args"] = tuple(args)
    if shape == "obj" and "path" not in t:
        r.problem(f"{path}.path", "missing; an obj object needs the .obj file, relative to the scene file")
    if "transform" in t:
        kw["transform"] = _read_transform(r, t["transform"], f"{path}.transform")
    for key in ("material", "back_material"):
        if key in t:
            kw[key] = _read_material_ref(r, t[key], f"{path}.{key}", scene_materials)
    kw.update(_read_fields(r, Object, t, path))
    if shape in VERTEX_SHAPES:
        _read_triangles(r, t, path, kw, 2 if shape == "lines" else 3)
    if len(r.problems) != before:
        return None
    return Object(**kw)


def _read_triangles(r: _Reader, t: dict, path: str, kw: dict[str, Any], per: int = 3) -> None:
    """A triangles object's vertices, normals and colors (``per`` = 2: a lines object's)."""
    verts = t.get("vertices")
    what = "triangles" if per == 3 else "lines"
    if verts is None:
        r.problem(f"{path}.vertices", f"missing; a {what} object needs a list of [x, y, z] or [x, y]")
        return
    if not isinstance(verts, list):
        r.problem(f"{path}.vertices", f"{_fmt(verts)} is {_kind(verts)}; expected a list of [x, y, z] or [x, y]")
        return
    if len(verts) % per != 0 or len(verts) == 0:
        r.problem(f"{path}.vertices", f"{len(verts)} vertices; a {'triangle' if per == 3 else 'line'} list needs "
                                      f"a positive multiple of {per}")
        return
    if len(verts) > MAX_TRIANGLE_VERTICES:
        r.problem(f"{path}.vertices", f"{len(verts):,} vertices is more than the limit of {MAX_TRIANGLE_VERTICES:,}")
        return
    out = []
    for i, v in enumerate(verts):
        vec = r.vector(v, f"{path}.vertices[{i}]", (2, 3))
        if vec is None:
            return
        out.append(vec + (0.0,) if len(vec) == 2 else vec)
    kw["vertices"] = tuple(out)
    for key, sizes in (("normals", (3,)), ("colors", (3, 4))):
        if key not in t:
            continue
        items = t[key]
        if not isinstance(items, list) or len(items) != len(out):
            n = len(items) if isinstance(items, list) else _kind(items)
            r.problem(f"{path}.{key}", f"{n} given; expected one per vertex ({len(out)})")
            continue
        vals = []
        for i, v in enumerate(items):
            vec = r.color(v, f"{path}.{key}[{i}]") if key == "colors" else r.vector(v, f"{path}.{key}[{i}]", sizes)
            if vec is None:
                return
            vals.append(vec)
        kw[key] = tuple(vals)


def _too_large(o: Object, n: int) -> str | None:
    """Why one object is over its limits (an OBJ file: the line where its count passed the limit), or None."""
    if o.shape == "obj":
        counts = budget.count_obj(o.arg_dict["path"])
        if counts is None or not counts.over:
            return None
        what, limit = ("triangles", budget.MAX_OBJECT_TRIANGLES) if counts.over == "triangles" else \
            (f"{counts.over} lines", budget.MAX_OBJ_VERTICES)
        return f"{shown_name(o.arg_dict['path'])}:{counts.line}: more than {limit:,} {what} by this line, one model's limit"
    if n > budget.MAX_OBJECT_TRIANGLES:
        return f"{n:,} triangles is more than one object's limit of {budget.MAX_OBJECT_TRIANGLES:,}"
    return None


def _read_objects(r: _Reader, objs: list, scene_materials: dict[str, Material]) -> tuple[Object, ...]:
    """The [[objects]], each within one object's triangle limit and all within the scene's."""
    out = []
    counts = []
    names: dict[int, str] = {}  # the OBJ objects' file names, for the budget's message
    listed = 0  # vertices of all triangle lists
    steps = 0  # transform steps of all objects
    for i, item in enumerate(objs):
        progress.check("checking the objects", i, len(objs))
        o = _read_object(r, item, f"objects[{i}]", scene_materials)
        if o is None:
            continue
        n = budget.object_triangles(o)
        reason = _too_large(o, n)
        if reason is not None:
            r.problem(f"objects[{i}]", reason)
        out.append(o)
        counts.append((i, n))
        if o.shape == "obj":
            names[i] = shown_name(os.path.basename(o.arg_dict["path"]))
        listed += len(o.vertices or ())
        steps += len(o.transform)
    if steps > MAX_TRANSFORM_STEPS:
        r.problem("objects", f"the objects have {steps:,} transform steps in all, more than the limit of {MAX_TRANSFORM_STEPS:,}")
    if listed > MAX_TRIANGLE_VERTICES:
        r.problem("objects", f"the triangle lists hold {listed:,} vertices in all, more than the limit of {MAX_TRIANGLE_VERTICES:,}")
    reason = budget.over_budget(counts, names)
    if reason is not None:
        r.problem("objects", reason)
    return tuple(out)


def scene_from_dict(doc: Any, require_format: bool = False,
                    base_dir: str | os.PathLike | None = None) -> tuple[Scene | None, list[Problem]]:
    """Validate a parsed TOML document and build the scene.

    ``base_dir``: the scene file's folder; an OBJ object's relative ``path`` is
    made absolute against it (None: paths are kept as written).
    Returns ``(scene, [])`` or ``(None, problems)``.
    """
    r = _Reader(None if base_dir is None else os.path.abspath(base_dir))
    t = r.table(doc, "", TOP_KEYS)
    if t is None:
        return None, r.problems
    kw: dict[str, Any] = {}
    if "format" in t:
        f = r.integer(t["format"], "format", 1)
        if f is not None and f > FORMAT_VERSION:
            r.problem("format", f"{f} is newer than this tutor reads (format {FORMAT_VERSION}); update the tutor")
    elif require_format:
        r.problem("format", f"missing; a saved scene starts with format = {FORMAT_VERSION}")
    for key in ("title", "notes"):
        if key in t:
            kw[key] = r.string(t[key], key)
    if "size" in t:
        s = t["size"]
        if not isinstance(s, list) or len(s) != 2:
            r.problem("size", f"{_fmt(s)} is not [width, height]")
        else:
            w = r.integer(s[0], "size[0]", 1, MAX_SIZE)
            h = r.integer(s[1], "size[1]", 1, MAX_SIZE)
            if w is not None and h is not None and w * h > MAX_PIXELS:
                r.problem("size", f"{w} x {h} is {w * h:,} pixels, more than the limit of {MAX_PIXELS:,} (4096 x 4096)")
            elif w is not None and h is not None:
                kw["size"] = (w, h)
    kw.update(_read_fields(r, Scene, t, ""))
    if "camera" in t:
        kw["camera"] = _read_camera(r, t["camera"])
    if "state" in t:
        kw["state"] = _read_state(r, t["state"])
    if "light_model" in t:
        kw["light_model"] = _read_light_model(r, t["light_model"])
    if "lights" in t:
        kw["lights"] = _read_lights(r, t["lights"])
    scene_materials: dict[str, Material] = {}
    if isinstance(t.get("materials"), dict) and len(t["materials"]) > MAX_MATERIALS:
        r.problem("materials", f"{len(t['materials']):,} materials is more than the limit of {MAX_MATERIALS:,}")
        scene_materials = {name: Material() for name in t["materials"]}  # the objects' names still resolve
    elif "materials" in t:
        kw["materials"] = _read_materials(r, t["materials"])
        scene_materials = dict(kw["materials"])
        if isinstance(t["materials"], dict):
            # Names the file defines but whose tables were bad still count as defined.
            scene_materials.update({name: Material() for name in t["materials"] if name not in scene_materials})
    if "world_view" in t:
        wv = r.table(t["world_view"], "world_view", fields.names(WorldView))
        kw["world_view"] = WorldView(**_read_fields(r, WorldView, wv, "world_view")) if wv is not None else None
    if "fog" in t:
        kw["fog"] = _read_fog(r, t["fog"])
    if "objects" in t:
        objs = t["objects"]
        if not isinstance(objs, list):
            r.problem("objects", f"{_fmt(objs)} is {_kind(objs)}; expected [[objects]] tables")
        elif len(objs) > MAX_OBJECTS:
            r.problem("objects", f"{len(objs)} objects is more than {MAX_OBJECTS}")
        else:
            kw["objects"] = _read_objects(r, objs, scene_materials)
    if r.problems:
        return None, r.problems
    scene = Scene(**{k: v for k, v in kw.items() if v is not None})
    problems = [Problem(path, reason) for path, reason in numbers.check_numbers(scene)]
    problems += [Problem(path, reason) for path, reason in object_state.check(scene)]
    return (None, problems) if problems else (scene, [])


def _float_checked():
    """tomllib's ``parse_float`` that also checks for a Cancel (:mod:`.progress`) every 4,096
    numbers: the one hook into tomllib's reading of a file (of up to :data:`MAX_FILE_BYTES`)."""
    count = 0

    def parse(s: str) -> float:
        nonlocal count
        count += 1
        if count & 4095 == 0:
            progress.check("reading the scene file")
        return float(s)  # own text: a float tomllib has read as TOML's syntax (underscores, inf, nan)

    progress.check("reading the scene file")
    return parse


def parse_scene(text: str | bytes, source: str = "<scene>", base_dir: str | os.PathLike | None = None) -> Scene:
    """Parse TOML text into a scene, or raise :class:`SceneError` (``base_dir``: see
    :func:`scene_from_dict`)."""
    if isinstance(text, bytes):
        if len(text) > MAX_FILE_BYTES:
            raise SceneError(source, [Problem("", f"file is {len(text)} bytes; the limit is {MAX_FILE_BYTES}")])
        try:
            text = text.decode("utf-8-sig")  # a byte-order mark (Windows editors) is fine
        except UnicodeDecodeError as e:
            raise SceneError(source, [Problem("", f"not UTF-8 text (byte {e.start}): scene files are TOML")]) from None
    try:
        doc = tomllib.loads(text, parse_float=_float_checked())
    except tomllib.TOMLDecodeError as e:
        raise SceneError(source, [Problem("", f"not valid TOML: {e}")]) from None
    except ValueError:  # not a TOMLDecodeError: an integer literal too long for int()
        raise SceneError(source, [Problem("", "not valid TOML: an integer with too many digits")]) from None
    except RecursionError:
        raise SceneError(source, [Problem("", "not valid TOML: nested too deeply")]) from None
    scene, problems = scene_from_dict(doc, base_dir=base_dir)
    if problems:
        raise SceneError(source, problems)
    assert scene is not None
    return scene


def load_scene(path_or_preset: str | os.PathLike) -> Scene:
    """Load a scene file, or a preset by name (``"light"``, ``"hw5"``...).

    A name that is not an existing file and has no path separator or ``.toml``
    suffix is looked up among the presets.  Raises :class:`SceneError` for
    every problem (missing file included); never returns a partial scene.
    """
    path = Path(path_or_preset)
    source = str(path_or_preset)
    try:
        exists = path.exists()
    except (OSError, ValueError) as e:  # a name too long, a NUL byte
        raise SceneError(source, [Problem("", f"cannot be read: {getattr(e, 'strerror', None) or e}")]) from None
    if not exists:
        name = str(path_or_preset)
        if os.sep not in name and "/" not in name and not name.endswith(".toml"):
            preset = presets.scene_path(name)
            if preset is None:
                known = ", ".join(presets.scene_names())
                raise SceneError(source, [Problem("", f"no such file, and no preset of that name (presets: {known})")])
            path = preset
        else:
            raise SceneError(source, [Problem("", "no such file")])
    if path.is_dir():
        raise SceneError(source, [Problem("", "is a folder, not a scene file")])
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise SceneError(source, [Problem("", f"file is {size} bytes; the limit is {MAX_FILE_BYTES}")])
        data = read_limited(path, MAX_FILE_BYTES)  # bounded, and never blocks on a FIFO or a device
        if len(data) > MAX_FILE_BYTES:
            raise SceneError(source, [Problem("", f"file is more than {MAX_FILE_BYTES} bytes; the limit is {MAX_FILE_BYTES}")])
    except OSError as e:
        raise SceneError(source, [Problem("", f"cannot be read: {e.strerror or e}")]) from None
    return parse_scene(data, source, base_dir=path.parent)


# -- writing -------------------------------------------------------------------


def _vec(v) -> list:
    return [float(x) for x in v]


def _write_value(info: fields.FieldInfo, value: Any) -> Any:
    kind = info.kind
    if kind == "int":
        return int(value)
    if kind == "number":
        return float(value)
    if kind in fields.VECTOR_SIZES:
        return _vec(value)
    if kind == "planes":
        return [_vec(p) for p in value]
    if kind == "ids":
        return [int(v) for v in value]
    return value  # bool, choice, text


def _write_fields(obj: Any) -> dict[str, Any]:
    """The described fields of a scene dataclass, TOML-ready (a None or empty list left out)."""
    out: dict[str, Any] = {}
    for d in fields.described(type(obj)):
        value = getattr(obj, d.name)
        if value is None or (d.info.kind == "planes" and not value):
            continue
        out[d.name] = _write_value(d.info, value)
    return out


def _write_camera(cam: Camera) -> dict[str, Any]:
    out: dict[str, Any] = {}
    if cam.look_at is not None:
        out["look_at"] = _write_fields(cam.look_at)
    if cam.perspective is not None:
        out["perspective"] = _write_fields(cam.perspective)
    out.update(_write_fields(cam))
    return out


def _write_state(st: State) -> dict[str, Any]:
    out = _write_fields(st)
    if st.color_material is not None:
        out["color_material"] = _write_fields(st.color_material)
    return out


def _relative_path(text: str, base_dir: str | None) -> str:
    """An OBJ path as the file at ``base_dir`` writes it: relative to it where it can be (a
    relative path not read from a file is taken from the working folder)."""
    if base_dir is None:
        return text
    try:
        return Path(os.path.relpath(os.path.abspath(text), base_dir)).as_posix()
    except ValueError:  # another drive (Windows)
        return text


def _write_object(o: Object, base_dir: str | None = None) -> dict[str, Any]:
    d: dict[str, Any] = {"shape": o.shape}
    for name, value in o.args:
        d[name] = _relative_path(value, base_dir) if name == "path" else _write_value(SHAPE_ARG_INFO[name], value)
    if o.shape in VERTEX_SHAPES:
        d["vertices"] = [_vec(v) for v in o.vertices]
        if o.normals is not None:
            d["normals"] = [_vec(v) for v in o.normals]
        if o.colors is not None:
            d["colors"] = [_vec(v) for v in o.colors]
    if o.transform:
        d["transform"] = [{t.kind: _vec(t.values)} for t in o.transform]
    for key in ("material", "back_material"):
        ref = getattr(o, key)
        if ref is not None:
            d[key] = ref if isinstance(ref, str) else _write_fields(ref)
    d.update(_write_fields(o))
    return d


def scene_to_dict(scene: Scene, base_dir: str | os.PathLike | None = None) -> dict[str, Any]:
    """The scene as a TOML-ready dict; every field written, so files are explicit.

    ``base_dir``: the folder of the file it goes to; OBJ paths are written
    relative to it (None: as they are)."""
    base = None if base_dir is None else os.path.abspath(base_dir)
    doc: dict[str, Any] = {"format": FORMAT_VERSION}
    for key in ("title", "notes"):
        if getattr(scene, key):
            doc[key] = getattr(scene, key)
    doc["size"] = list(scene.size)
    doc.update(_write_fields(scene))
    cam = _write_camera(scene.camera)
    if cam:
        doc["camera"] = cam
    doc["state"] = _write_state(scene.state)
    doc["light_model"] = _write_fields(scene.light_model)
    if scene.lights:
        doc["lights"] = [_write_fields(L) for L in scene.lights]
    if scene.materials:
        doc["materials"] = {name: _write_fields(m) for name, m in scene.materials}
    if scene.objects:
        doc["objects"] = [_write_object(o, base) for o in scene.objects]
    if scene.world_view != WorldView():  # the tutor's view, not GL state: written only when set
        doc["world_view"] = _write_fields(scene.world_view)
    if scene.fog != Fog():  # written only when set, so a scene without fog keeps its file as it was
        doc["fog"] = _write_fields(scene.fog)
    return doc


def _shortest(node: Any) -> Any:
    """``node`` with every float written as the shortest decimal of its float32 (0.1, not 0.10000000149011612)."""
    if isinstance(node, float):
        return numbers.shortest_decimal(node)
    if isinstance(node, list):
        return [_shortest(v) for v in node]
    if isinstance(node, dict):
        return {k: _shortest(v) for k, v in node.items()}
    return node


def dumps_scene(scene: Scene, base_dir: str | os.PathLike | None = None) -> str:
    """The scene as TOML; each float reads back as the same float32 (see :func:`_shortest`); OBJ
    paths relative to ``base_dir`` (see :func:`scene_to_dict`)."""
    return _numbers_on_one_line(tomli_w.dumps(_shortest(scene_to_dict(scene, base_dir))))


_NUMBER_ITEM = re.compile(r"\s*[-+]?(?:inf|nan|[0-9][0-9_]*(?:\.[0-9_]+)?(?:[eE][-+]?[0-9_]+)?),")


def _numbers_on_one_line(text: str) -> str:
    """tomli_w's TOML with every array of plain numbers on one line, ``[1.0, 2.5, 3.0]``, as the
    presets write them: a triangle list then takes about a third of the bytes (a vertex and its normal
    were 147 bytes over 10 lines), so what import-c writes at its 30,000-vertex limit stays under the
    reader's 4 MiB (``MAX_FILE_BYTES``).  Only lines tomli_w wrote are joined: an array opened at a line's
    end whose items are one number a line, closed at the opener's indent (tomli_w writes strings with
    their newlines escaped, so no string spans lines)."""
    lines = text.split("\n")
    out: list[str] = []
    k = 0
    while k < len(lines):
        line = lines[k]
        if line.endswith("["):
            indent = len(line) - len(line.lstrip(" "))
            j = k + 1
            while j < len(lines) and _NUMBER_ITEM.fullmatch(lines[j]):
                j += 1
            closing = lines[j] if j < len(lines) else ""
            if j > k + 1 and closing.strip() in ("]", "],") and len(closing) - len(closing.lstrip(" ")) == indent:
                items = ", ".join(lines[m].strip()[:-1] for m in range(k + 1, j))
                out.append(f"{line}{items}{closing.strip()}")
                k = j + 1
                continue
        out.append(line)
        k += 1
    return "\n".join(out)


def save_scene(scene: Scene, path: str | os.PathLike) -> None:
    """Write the scene atomically (see :func:`atomic_write`); OBJ paths relative to its folder."""
    atomic_write(path, dumps_scene(scene, os.path.dirname(os.path.abspath(path))).encode("utf-8"))
