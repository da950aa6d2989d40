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

from . import budget, presets
from .files import atomic_write, read_limited, shown_name
from .model import (
    COLOR_CONTROLS,
    COLOR_MATERIAL_MODES,
    CULL_FACES,
    FACES,
    FORMAT_VERSION,
    FRAMES,
    FRONT_FACES,
    INT_ARGS,
    MAX_CLIP_PLANES,
    MAX_LIGHTS,
    MAX_TESSELLATION,
    MIN_TESSELLATION,
    SHADE_MODELS,
    SHAPE_ARGS,
    Camera,
    ColorMaterial,
    Light,
    LightModel,
    LookAt,
    Material,
    Object,
    Perspective,
    Scene,
    State,
    Transform,
)

# Bounded so that the largest file allowed is read, rendered and exported in
# seconds (`tutor bench limits` measures it): tomllib reads about a MiB a second.
MAX_FILE_BYTES = 4 * 1024 * 1024
MAX_OBJECTS = 1_000
MAX_TRIANGLE_VERTICES = 30_000  # all [[objects]] triangle lists together
MAX_TRANSFORM_STEPS = 10_000  # all objects' transform steps together
MAX_MATERIALS = 1_000
MAX_SIZE = 16384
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

    def __init__(self) -> None:
        self.problems: list[Problem] = []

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
        lo: float | None = None,
        hi: float | None = None,
        extra: tuple[float, ...] = (),
        range_text: str | None = None,
        lo_open: bool = False,
    ) -> float | None:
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
        if x in extra:
            return x
        bad_lo = lo is not None and (x <= lo if lo_open else x < lo)
        bad_hi = hi is not None and x > hi
        if bad_lo or bad_hi:
            if range_text is None:
                if lo is not None and hi is not None:
                    range_text = f"{_fmt(float(lo))}..{_fmt(float(hi))}"
                elif lo is not None:
                    range_text = f"{'> ' if lo_open else '>= '}{_fmt(float(lo))}"
                else:
                    range_text = f"<= {_fmt(float(hi))}"
            verb = "must be" if range_text[0] in "<>" else "is outside"
            self.problem(path, f"{_fmt(x)} {verb} {range_text}")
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

TOP_KEYS = (
    "format",
    "title",
    "notes",
    "size",
    "clear_color",
    "camera",
    "state",
    "light_model",
    "lights",
    "materials",
    "objects",
)
LIGHT_KEYS = (
    "id",
    "enabled",
    "frame",
    "position",
    "ambient",
    "diffuse",
    "specular",
    "spot_direction",
    "spot_exponent",
    "spot_cutoff",
    "constant_attenuation",
    "linear_attenuation",
    "quadratic_attenuation",
)
MATERIAL_KEYS = ("ambient", "diffuse", "specular", "emission", "shininess", "ambient_and_diffuse")
STATE_KEYS = (
    "lighting",
    "shade_model",
    "normalize",
    "rescale_normal",
    "depth_test",
    "cull_face",
    "color_material",
    "clip_planes",
    "per_pixel",
)
OBJECT_COMMON_KEYS = ("shape", "transform", "material", "back_material", "color", "front_face")


def _read_camera(r: _Reader, value: Any) -> Camera:
    t = r.table(value, "camera", ("look_at", "perspective", "ortho"))
    if t is None:
        return Camera()
    look_at = None
    if "look_at" in t:
        la = r.table(t["look_at"], "camera.look_at", ("eye", "center", "up"))
        if la is not None:
            parts = {}
            for key, default in (("eye", (0.0, 0.0, 0.0)), ("center", (0.0, 0.0, -1.0)), ("up", (0.0, 1.0, 0.0))):
                parts[key] = r.vector(la[key], f"camera.look_at.{key}", (3,)) if key in la else default
            if all(v is not None for v in parts.values()):
                eye, center, up = parts["eye"], parts["center"], parts["up"]
                f = [c - e for c, e in zip(center, eye)]
                if math.sqrt(sum(x * x for x in f)) < 1e-12:
                    r.problem("camera.look_at", "eye and center are the same point; gluLookAt needs a direction")
                else:
                    cross = (f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0])
                    if math.sqrt(sum(x * x for x in cross)) < 1e-12:
                        r.problem("camera.look_at.up", f"{_fmt(list(up))} is parallel to the view direction (or zero)")
                    else:
                        look_at = LookAt(eye, center, up)  # type: ignore[arg-type]
    perspective = None
    if "perspective" in t:
        p = r.table(t["perspective"], "camera.perspective", ("fovy", "near", "far"))
        if p is not None:
            fovy = r.number(
                p.get("fovy", 60.0), "camera.perspective.fovy", 0.0, 180.0, lo_open=True, range_text="0..180 (exclusive)"
            )
            if fovy is not None and fovy >= 180.0:
                r.problem("camera.perspective.fovy", f"{_fmt(fovy)} is outside 0..180 (exclusive)")
                fovy = None
            near = r.number(p.get("near", 0.5), "camera.perspective.near", 0.0, lo_open=True)
            far = r.number(p.get("far", 50.0), "camera.perspective.far", 0.0, lo_open=True)
            if near is not None and far is not None and far <= near:
                r.problem("camera.perspective.far", f"{_fmt(far)} must be greater than near ({_fmt(near)})")
            elif None not in (fovy, near, far):
                perspective = Perspective(fovy, near, far)  # type: ignore[arg-type]
    ortho = None
    if "ortho" in t:
        o = r.vector(t["ortho"], "camera.ortho", (6,))
        if o is not None:
            names = ("left", "right", "bottom", "top", "near", "far")
            ok = True
            for i in (0, 2, 4):
                if o[i] == o[i + 1]:
                    r.problem("camera.ortho", f"{names[i]} and {names[i + 1]} are both {_fmt(o[i])}; glOrtho needs them to differ")
                    ok = False
            if ok:
                ortho = o
    if "perspective" in t and "ortho" in t:
        r.problem("camera", "has both perspective and ortho; give one")
    return Camera(look_at, perspective, ortho)  # type: ignore[arg-type]


def _read_state(r: _Reader, value: Any) -> State:
    t = r.table(value, "state", STATE_KEYS)
    if t is None:
        return State()
    kw: dict[str, Any] = {}
    for key in ("lighting", "normalize", "rescale_normal", "depth_test", "per_pixel"):
        if key in t:
            kw[key] = r.boolean(t[key], f"state.{key}")
    if "shade_model" in t:
        kw["shade_model"] = r.choice(t["shade_model"], "state.shade_model", SHADE_MODELS)
    if "cull_face" in t:
        kw["cull_face"] = r.choice(t["cull_face"], "state.cull_face", CULL_FACES)
    if "color_material" in t:
        cm = r.table(t["color_material"], "state.color_material", ("face", "mode"))
        if cm is not None:
            face = r.choice(cm.get("face", "front_and_back"), "state.color_material.face", FACES)
            mode = r.choice(cm.get("mode", "ambient_and_diffuse"), "state.color_material.mode", COLOR_MATERIAL_MODES)
            kw["color_material"] = ColorMaterial(face, mode) if face and mode else None  # type: ignore[arg-type]
    if "clip_planes" in t:
        planes = t["clip_planes"]
        if not isinstance(planes, list):
            r.problem("state.clip_planes", f"{_fmt(planes)} is {_kind(planes)}; expected a list of [a, b, c, d] planes")
        elif len(planes) > MAX_CLIP_PLANES:
            r.problem("state.clip_planes", f"{len(planes)} planes; OpenGL has at most {MAX_CLIP_PLANES}")
        else:
            kw["clip_planes"] = tuple(r.vector(p, f"state.clip_planes[{i}]", (4,)) for i, p in enumerate(planes))
    return State(**{k: v for k, v in kw.items() if v is not None or k == "color_material"})


def _read_light_model(r: _Reader, value: Any) -> LightModel:
    t = r.table(value, "light_model", ("ambient", "local_viewer", "two_side", "color_control"))
    if t is None:
        return LightModel()
    kw: dict[str, Any] = {}
    if "ambient" in t:
        kw["ambient"] = r.color(t["ambient"], "light_model.ambient")
    for key in ("local_viewer", "two_side"):
        if key in t:
            kw[key] = r.boolean(t[key], f"light_model.{key}")
    if "color_control" in t:
        kw["color_control"] = r.choice(t["color_control"], "light_model.color_control", COLOR_CONTROLS)
    return LightModel(**{k: v for k, v in kw.items() if v is not None})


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
        t = r.table(item, path, LIGHT_KEYS)
        if t is None:
            continue
        kw: dict[str, Any] = {}
        light_id = r.integer(t.get("id", i), f"{path}.id", 0, MAX_LIGHTS - 1)
        if light_id is not None:
            if light_id in seen:
                r.problem(f"{path}.id", f"{light_id} is already used by lights[{seen[light_id]}]")
            seen[light_id] = i
            kw["id"] = light_id
        if "enabled" in t:
            kw["enabled"] = r.boolean(t["enabled"], f"{path}.enabled")
        if "frame" in t:
            kw["frame"] = r.choice(t["frame"], f"{path}.frame", FRAMES)
        if "position" in t:
            kw["position"] = r.vector(t["position"], f"{path}.position", (4,))
        for key in ("ambient", "diffuse", "specular"):
            if key in t:
                kw[key] = r.color(t[key], f"{path}.{key}")
        if "spot_direction" in t:
            kw["spot_direction"] = r.vector(t["spot_direction"], f"{path}.spot_direction", (3,))
        if "spot_exponent" in t:
            kw["spot_exponent"] = r.number(t["spot_exponent"], f"{path}.spot_exponent", 0.0, 128.0)
        if "spot_cutoff" in t:
            kw["spot_cutoff"] = r.number(
                t["spot_cutoff"], f"{path}.spot_cutoff", 0.0, 90.0, extra=(180.0,), range_text="0..90 (or 180)"
            )
        for key in ("constant_attenuation", "linear_attenuation", "quadratic_attenuation"):
            if key in t:
                kw[key] = r.number(t[key], f"{path}.{key}", 0.0, range_text=">= 0")
        lights.append(Light(**{k: v for k, v in kw.items() if v is not None}))
    return tuple(lights)


def _read_material(r: _Reader, value: Any, path: str) -> Material | None:
    t = r.table(value, path, MATERIAL_KEYS)
    if t is None:
        return None
    kw: dict[str, Any] = {}
    if "ambient_and_diffuse" in t:
        c = r.color(t["ambient_and_diffuse"], f"{path}.ambient_and_diffuse")
        if c is not None:
            kw["ambient"] = kw["diffuse"] = c
        for key in ("ambient", "diffuse"):
            if key in t:
                r.problem(f"{path}.{key}", "given together with ambient_and_diffuse; give one or the other")
    for key in ("ambient", "diffuse", "specular", "emission"):
        if key in t and key not in kw:
            kw[key] = r.color(t[key], f"{path}.{key}")
    if "shininess" in t:
        kw["shininess"] = r.number(t["shininess"], f"{path}.shininess", 0.0, 128.0)
    return Material(**{k: v for k, v in kw.items() if v is not None})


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
    extra = ("vertices", "normals", "colors") if shape == "triangles" else ()
    t = r.table(item, path, OBJECT_COMMON_KEYS + arg_names + extra)
    if t is None:
        return None
    before = len(r.problems)
    kw: dict[str, Any] = {"shape": shape}
    args = []
    for name, default in SHAPE_ARGS[shape]:
        if name not in t:
            continue
        p = f"{path}.{name}"
        if name in INT_ARGS:
            lo = MIN_TESSELLATION.get((shape, name), 1)
            v = r.integer(t[name], p, lo, MAX_TESSELLATION)
        else:
            v = r.number(t[name], p, 0.0, lo_open=True, range_text="> 0")
        if v is not None:
            args.append((name, v))
    kw["args"] = tuple(args)
    if "transform" in t:
        kw["transform"] = _read_transform(r, t["transform"], f"{path}.transform")
    for key in ("material", "back_material"):
        if key in t:
            kw[key] = _read_material_ref(r, t[key], f"{path}.{key}", scene_materials)
    if "color" in t:
        kw["color"] = r.color(t["color"], f"{path}.color")
    if "front_face" in t:
        kw["front_face"] = r.choice(t["front_face"], f"{path}.front_face", FRONT_FACES)
    if shape == "triangles":
        _read_triangles(r, t, path, kw)
    if len(r.problems) != before:
        return None
    return Object(**kw)


def _read_triangles(r: _Reader, t: dict, path: str, kw: dict[str, Any]) -> None:
    verts = t.get("vertices")
    if verts is None:
        r.problem(f"{path}.vertices", "missing; a triangles object needs a list of [x, y, z] or [x, y]")
        return
    if not isinstance(verts, list):
        r.problem(f"{path}.vertices", f"{_fmt(verts)} is {_kind(verts)}; expected a list of [x, y, z] or [x, y]")
        return
    if len(verts) % 3 != 0 or len(verts) == 0:
        r.problem(f"{path}.vertices", f"{len(verts)} vertices; a triangle list needs a positive multiple of 3")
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


def _read_objects(r: _Reader, objs: list, scene_materials: dict[str, Material]) -> tuple[Object, ...]:
    """The [[objects]], each within one object's triangle limit and all within the scene's."""
    out = []
    counts = []
    listed = 0  # vertices of all triangle lists
    steps = 0  # transform steps of all objects
    for i, item in enumerate(objs):
        o = _read_object(r, item, f"objects[{i}]", scene_materials)
        if o is None:
            continue
        n = budget.object_triangles(o)
        if n > budget.MAX_OBJECT_TRIANGLES:
            r.problem(f"objects[{i}]", f"{n:,} triangles is more than one object's limit of {budget.MAX_OBJECT_TRIANGLES:,}")
        out.append(o)
        counts.append((i, n))
        listed += len(o.vertices or ())
        steps += len(o.transform)
    if steps > MAX_TRANSFORM_STEPS:
        r.problem("objects", f"the objects have {steps:,} transform steps in all, more than the limit of {MAX_TRANSFORM_STEPS:,}")
    if listed > MAX_TRIANGLE_VERTICES:
        r.problem("objects", f"the triangle lists hold {listed:,} vertices in all, more than the limit of {MAX_TRIANGLE_VERTICES:,}")
    reason = budget.over_budget(counts)
    if reason is not None:
        r.problem("objects", reason)
    return tuple(out)


def scene_from_dict(doc: Any, require_format: bool = False) -> tuple[Scene | None, list[Problem]]:
    """Validate a parsed TOML document and build the scene.

    Returns ``(scene, [])`` or ``(None, problems)``.
    """
    r = _Reader()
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
    if "clear_color" in t:
        kw["clear_color"] = r.color(t["clear_color"], "clear_color")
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
    return Scene(**{k: v for k, v in kw.items() if v is not None}), []


def parse_scene(text: str | bytes, source: str = "<scene>") -> Scene:
    """Parse TOML text into a scene, or raise :class:`SceneError`."""
    if isinstance(text, bytes):
        if len(text) > MAX_FILE_BYTES:
            raise SceneError(source, [Problem("", f"file is {len(text)} bytes; the limit is {MAX_FILE_BYTES}")])
        try:
            text = text.decode("utf-8-sig")  # a byte-order mark (Windows editors) is fine
        except UnicodeDecodeError as e:
            raise SceneError(source, [Problem("", f"not UTF-8 text (byte {e.start}): scene files are TOML")]) from None
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise SceneError(source, [Problem("", f"not valid TOML: {e}")]) from None
    except ValueError:  # not a TOMLDecodeError: an integer literal too long for int()
        raise SceneError(source, [Problem("", "not valid TOML: an integer with too many digits")]) from None
    except RecursionError:
        raise SceneError(source, [Problem("", "not valid TOML: nested too deeply")]) from None
    scene, problems = scene_from_dict(doc)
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
    return parse_scene(data, source)


# -- writing -------------------------------------------------------------------


def _vec(v) -> list:
    return [float(x) for x in v]


def material_to_dict(m: Material) -> dict[str, Any]:
    return {
        "ambient": _vec(m.ambient),
        "diffuse": _vec(m.diffuse),
        "specular": _vec(m.specular),
        "emission": _vec(m.emission),
        "shininess": float(m.shininess),
    }


def scene_to_dict(scene: Scene) -> dict[str, Any]:
    """The scene as a TOML-ready dict; every field written, so files are explicit."""
    doc: dict[str, Any] = {"format": FORMAT_VERSION}
    if scene.title:
        doc["title"] = scene.title
    if scene.notes:
        doc["notes"] = scene.notes
    doc["size"] = list(scene.size)
    doc["clear_color"] = _vec(scene.clear_color)
    cam: dict[str, Any] = {}
    if scene.camera.look_at is not None:
        la = scene.camera.look_at
        cam["look_at"] = {"eye": _vec(la.eye), "center": _vec(la.center), "up": _vec(la.up)}
    if scene.camera.perspective is not None:
        p = scene.camera.perspective
        cam["perspective"] = {"fovy": float(p.fovy), "near": float(p.near), "far": float(p.far)}
    if scene.camera.ortho is not None:
        cam["ortho"] = _vec(scene.camera.ortho)
    if cam:
        doc["camera"] = cam
    st = scene.state
    state: dict[str, Any] = {
        "lighting": st.lighting,
        "shade_model": st.shade_model,
        "normalize": st.normalize,
        "rescale_normal": st.rescale_normal,
        "depth_test": st.depth_test,
        "cull_face": st.cull_face,
        "per_pixel": st.per_pixel,
    }
    if st.color_material is not None:
        state["color_material"] = {"face": st.color_material.face, "mode": st.color_material.mode}
    if st.clip_planes:
        state["clip_planes"] = [_vec(p) for p in st.clip_planes]
    doc["state"] = state
    lm = scene.light_model
    doc["light_model"] = {
        "ambient": _vec(lm.ambient),
        "local_viewer": lm.local_viewer,
        "two_side": lm.two_side,
        "color_control": lm.color_control,
    }
    if scene.lights:
        doc["lights"] = [
            {
                "id": L.id,
                "enabled": L.enabled,
                "frame": L.frame,
                "position": _vec(L.position),
                "ambient": _vec(L.ambient),
                "diffuse": _vec(L.diffuse),
                "specular": _vec(L.specular),
                "spot_direction": _vec(L.spot_direction),
                "spot_exponent": float(L.spot_exponent),
                "spot_cutoff": float(L.spot_cutoff),
                "constant_attenuation": float(L.constant_attenuation),
                "linear_attenuation": float(L.linear_attenuation),
                "quadratic_attenuation": float(L.quadratic_attenuation),
            }
            for L in scene.lights
        ]
    if scene.materials:
        doc["materials"] = {name: material_to_dict(m) for name, m in scene.materials}
    if scene.objects:
        objs = []
        for o in scene.objects:
            d: dict[str, Any] = {"shape": o.shape}
            for name, value in o.args:
                d[name] = int(value) if name in INT_ARGS else float(value)
            if o.shape == "triangles":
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
                    d[key] = ref if isinstance(ref, str) else material_to_dict(ref)
            d["color"] = _vec(o.color)
            d["front_face"] = o.front_face
            objs.append(d)
        doc["objects"] = objs
    return doc


def dumps_scene(scene: Scene) -> str:
    return tomli_w.dumps(scene_to_dict(scene))


def save_scene(scene: Scene, path: str | os.PathLike) -> None:
    """Write the scene atomically (see :func:`atomic_write`)."""
    atomic_write(path, dumps_scene(scene).encode("utf-8"))
