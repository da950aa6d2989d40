"""GL's answers to the queries a program uses: glGet*v, glIsEnabled, glGetString, glGetMaterialfv, glGetLightfv.

A program that reads GL's state (``glGetFloatv(GL_MODELVIEW_MATRIX, m)`` to keep a
matrix, ``glIsEnabled(GL_LIGHTING)`` to toggle it) gets the value GL would give at
that point of the first frame, from the state the importer keeps.  A query the
importer has no value for warns, naming the line, and leaves the program's array as
it was.  GL's implementation limits are Mesa's (src/mesa/main/config.h), as the
importer's own limits are (``gl.py``).
"""

from __future__ import annotations

import dataclasses

from ..scene.numtext import parse_int
from ..scene.fields import described
from ..scene.model import MAX_CLIP_PLANES, MAX_LIGHTS, Light, LightModel, Material, State
from .values import CArray, EvalError, Ptr, convert

#: Mesa's limits (config.h: MAX_LIGHTS 8, MAX_CLIP_PLANES 6, the stack depths, MAX_LIST_NESTING 64).
_LIMITS = {"GL_MAX_LIGHTS": MAX_LIGHTS, "GL_MAX_CLIP_PLANES": MAX_CLIP_PLANES, "GL_MAX_MODELVIEW_STACK_DEPTH": 32,
           "GL_MAX_PROJECTION_STACK_DEPTH": 32, "GL_MAX_ATTRIB_STACK_DEPTH": 16, "GL_MAX_LIST_NESTING": 64}
#: glGetString: what the tutor's GL is (a program printing it prints this).
STRINGS = {"GL_VENDOR": "tutor import-c", "GL_RENDERER": "tutor import-c (OpenGL 1.x fixed function)",
           "GL_VERSION": "1.5", "GL_EXTENSIONS": "", "GLU_VERSION": "1.3", "GLU_EXTENSIONS": ""}


def _matrix(frame) -> list[float]:
    return [float(x) for x in frame.m.T.ravel()]  # GL's column-major order


def _default(cls, name: str):
    return next(f.default for f in dataclasses.fields(cls) if f.name == name)


def state_value(gl, pname: str):
    """GL's value of ``pname`` (a list of numbers), or None when the importer keeps none."""
    from .gl import ENUMS  # the enum table is gl.py's
    if pname == "GL_MODELVIEW_MATRIX":
        return _matrix(gl.stacks["modelview"][-1])
    if pname == "GL_PROJECTION_MATRIX":
        return _matrix(gl.stacks["projection"][-1])
    if pname in ("GL_MODELVIEW_STACK_DEPTH", "GL_PROJECTION_STACK_DEPTH"):
        return [len(gl.stacks["modelview" if "MODELVIEW" in pname else "projection"])]
    if pname == "GL_MATRIX_MODE":
        return [ENUMS["GL_MODELVIEW" if gl.mode == "modelview" else "GL_PROJECTION"]]
    if pname == "GL_VIEWPORT":
        return list(gl.viewport) if gl.viewport else [0, 0, *(gl.window["size"] or (300, 300))]
    if pname == "GL_CURRENT_COLOR":
        return list(gl.color)
    if pname == "GL_CURRENT_NORMAL":
        return list(gl.normal)
    if pname == "GL_COLOR_CLEAR_VALUE":
        return list(gl.clear_color or (0.0, 0.0, 0.0, 0.0))
    if pname in _LIMITS:
        return [_LIMITS[pname]]
    if pname == "GL_SHADE_MODEL":
        return [ENUMS["GL_FLAT" if gl.state.get("shading", "smooth") == "flat" else "GL_SMOOTH"]]
    if pname == "GL_FRONT_FACE":
        return [ENUMS["GL_CW" if gl.front_face == "cw" else "GL_CCW"]]
    if pname == "GL_CULL_FACE_MODE":
        return [ENUMS[{"front": "GL_FRONT", "back": "GL_BACK"}.get(gl.cull_mode, "GL_FRONT_AND_BACK")]]
    for d in described(LightModel):
        if d.info.gl == pname:
            value = gl.light_model.get(d.name, _default(LightModel, d.name))
            return list(value) if isinstance(value, tuple) else [int(value)] if isinstance(value, bool) else None
    enabled = is_enabled(gl, pname)
    return None if enabled is None else [enabled]


def is_enabled(gl, cap: str) -> int | None:
    """glIsEnabled(cap) as 0/1, or None for a capability the importer does not keep."""
    if cap.startswith("GL_LIGHT") and cap[len("GL_LIGHT"):].isdigit():
        light = gl.lights.get(parse_int(cap[len("GL_LIGHT"):], 0))
        return int(bool(light is not None and light.fields.get("enabled", False)))
    for d in described(State):
        if d.info.call == "glEnable" and d.info.gl == cap:
            return int(bool(gl.state.get(d.name, _default(State, d.name))))
    if cap in ("GL_COLOR_MATERIAL", "GL_CULL_FACE") or cap.startswith("GL_CLIP_PLANE"):
        return int(cap in gl.enabled)
    return None


def _write(p, values: list, kind_cast, what: str) -> None:
    if isinstance(p, CArray):
        p = Ptr(p, 0)
    if not isinstance(p, Ptr) or p.idx < 0 or len(p.arr.items) < p.idx + len(values):
        raise EvalError(f"{what} writes {len(values)} numbers: the array is too short")
    for k, v in enumerate(values):
        p.arr.items[p.idx + k] = convert(kind_cast(v), p.arr.kind)


def _first(gl_names: dict, value, fn):
    """``fn`` of the first of ``value``'s enum names that it answers (GL's enums share values); None if none."""
    for name in sorted(gl_names.get(value, ())):
        out = fn(name)
        if out is not None:
            return out
    return None


def library(gl) -> dict:
    """The query functions, as name -> function(args, line)."""
    from .gl import ENUMS, NAMES, enum_name

    def get(name: str, cast):
        def call(args, line):
            if len(args) != 2:
                raise EvalError("takes 2 arguments")
            pname = enum_name(args[0])
            values = _first(NAMES, args[0], lambda n: state_value(gl, n))
            if values is None:
                gl.warn(line, f"{name}({pname}): the importer does not keep this value; the array is left as it was")
                return None
            _write(args[1], values, cast, f"{name}({pname})")
            return None
        return call

    def get_material(name: str):
        def call(args, line):
            face, pname = enum_name(args[0]), enum_name(args[1])
            field = next((d.name for d in described(Material) if d.info.gl == pname), None)
            if field is None or face not in ("GL_FRONT", "GL_BACK"):
                gl.warn(line, f"{name}({face}, {pname}): not a material value; the array is left as it was")
                return None
            value = gl.material["front" if face == "GL_FRONT" else "back"].get(field, _default(Material, field))
            _write(args[2], list(value) if isinstance(value, tuple) else [value], float, name)
            return None
        return call

    def get_light(name: str):
        def call(args, line):
            pname = enum_name(args[1])
            field = next((d.name for d in described(Light) if d.info.gl == pname), None)
            k = args[0] - ENUMS["GL_LIGHT0"] if isinstance(args[0], int) else -1
            if field is None or not 0 <= k < MAX_LIGHTS:
                gl.warn(line, f"{name}({enum_name(args[0])}, {pname}): not a light value; the array is left as it was")
                return None
            light = gl.lights.get(k)
            value = light.fields.get(field) if light is not None else None
            if value is None:  # GL's defaults: GL_LIGHT0's diffuse and specular are white, the others' black
                value = _default(Light, field)
                if field in ("diffuse", "specular") and k > 0:
                    value = (0.0, 0.0, 0.0, 1.0)
            _write(args[2], list(value) if isinstance(value, tuple) else [value], float, name)
            return None
        return call

    def is_enabled_call(args, line):
        cap = enum_name(args[0])
        value = _first(NAMES, args[0], lambda n: is_enabled(gl, n))
        if value is None:
            value = 0
            gl.warn(line, f"glIsEnabled({cap}): the importer does not keep this capability; 0 (GL_FALSE) taken")
        return value

    def get_string(name: str):
        def call(args, line):
            return _first(NAMES, args[0], STRINGS.get) or ""
        return call

    out = {"glIsEnabled": is_enabled_call, "glGetString": get_string("glGetString"),
           "gluGetString": get_string("gluGetString")}
    for name, cast in (("glGetFloatv", float), ("glGetDoublev", float), ("glGetIntegerv", _int),
                       ("glGetBooleanv", lambda v: int(v != 0))):
        out[name] = get(name, cast)
    for name in ("glGetMaterialfv", "glGetMaterialiv"):
        out[name] = get_material(name)
    for name in ("glGetLightfv", "glGetLightiv"):
        out[name] = get_light(name)
    return out


def _int(v) -> int:
    return int(round(v)) if isinstance(v, float) else int(v)
