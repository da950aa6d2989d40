"""GL's state as a program's calls leave it: the matrix stacks, lights, materials, enables, display lists.

Each call is decoded first (its pointer arguments read, its enums named) and
then applied, or recorded into the display list being compiled.  Which scene
field a call sets is found through the scene's field descriptions
(``FieldInfo.gl`` / ``call`` / ``choices``): ``glLightf(GL_LIGHT0,
GL_SPOT_CUTOFF, v)`` sets the Light field whose ``gl`` is ``GL_SPOT_CUTOFF``.
Every glutSolid* and every glBegin/glEnd records a :class:`Draw`: the shape and
everything GL would use to light it, copied at that moment.

GL's own limits are the importer's (a program over one stops the import,
naming it): the matrix stacks' and the attribute stack's depths, display lists
calling each other.  The scene's limits (objects, triangle-list vertices,
transform steps) stop it as soon as the program crosses them, before it builds
more than a scene can hold.  Work done in bulk (a display list replayed, the
state copied by glPushAttrib) is charged to the evaluator's steps
(:attr:`GL.charge`).
"""

from __future__ import annotations

import copy
import functools
import re
from dataclasses import dataclass, field

import numpy as np

from ..scene.fields import described, info
from ..scene.io import MAX_OBJECTS, MAX_TRANSFORM_STEPS, MAX_TRIANGLE_VERTICES
from ..scene.numtext import parse_c_uint
from ..scene.model import MAX_CLIP_PLANES, MAX_LIGHTS, SHAPE_ARGS, ColorMaterial, Light, LightModel, Material, Object, State
from . import matrices, queries
from .colormat_notice import ColorMaterialNotice
from .fog import FogCalls
from .preprocess import INCLUDE_DIR
from .arrays import ArrayCalls
from .plainc import padded_color
from .quadrics import QuadricCalls
from .rect import RectCalls
from .unmodelled import ANIMATING, Unmodelled
from .values import CArray, EvalError, Ptr, f32


def _read_enums() -> dict[str, int]:
    out: dict[str, int] = {}
    for header in ("GL/gl.h", "GL/glu.h", "GL/freeglut_std.h", "GL/freeglut_ext.h"):
        for m in re.finditer(r"^#define (\w+) (0x[0-9A-Fa-f]+|\d+)$", (INCLUDE_DIR / header).read_text(), re.M):
            out[m.group(1)] = parse_c_uint(m.group(2))
    return out


ENUMS = _read_enums()
NAMES: dict[int, set[str]] = {}
for _name, _value in ENUMS.items():
    NAMES.setdefault(_value, set()).add(_name)
_SIZES = {"color": 4, "vec4": 4, "vec3": 3, "number": 1}
_GLUT_SHAPE = {"Sphere": "sphere", "Cube": "cube", "Cone": "cone", "Torus": "torus", "Cylinder": "cylinder",
               "Teapot": "teapot", "Tetrahedron": "tetrahedron", "Octahedron": "octahedron",
               "Dodecahedron": "dodecahedron", "Icosahedron": "icosahedron",
               "RhombicDodecahedron": "rhombic_dodecahedron"}
#: Capabilities the tutor does not model: enabling one warns.
UNMODELLED = {"GL_TEXTURE_1D": "textures", "GL_TEXTURE_2D": "textures", "GL_BLEND": "blending",
              "GL_ALPHA_TEST": "the alpha test", "GL_STENCIL_TEST": "the stencil test", "GL_SCISSOR_TEST": "scissoring",
              "GL_LINE_SMOOTH": "antialiasing", "GL_POINT_SMOOTH": "antialiasing", "GL_POLYGON_SMOOTH": "antialiasing",
              "GL_POLYGON_STIPPLE": "stipples", "GL_LINE_STIPPLE": "stipples", "GL_TEXTURE_GEN_S": "textures",
              "GL_TEXTURE_GEN_T": "textures", "GL_AUTO_NORMAL": "evaluators", "GL_MAP2_VERTEX_3": "evaluators",
              "GL_MAP2_NORMAL": "evaluators", "GL_POLYGON_OFFSET_FILL": "polygon offset"}
_MODES = ("GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")
_HARMLESS_CAPS = {"GL_DITHER", "GL_MULTISAMPLE"}
_IGNORED = {"gluQuadricDrawStyle", "gluQuadricNormals", "gluQuadricOrientation", "gluQuadricTexture",
            "gluDeleteQuadric", "glClear", "glFlush", "glFinish", "glutSwapBuffers", "glutPostRedisplay", "glHint", "glClearDepth",
            "glPixelStorei", "glReadBuffer", "glDrawBuffer", "glPointSize", "glutInit",
            "glutInitWindowPosition", "glutSetWindowTitle", "glutSetIconTitle", "glutSetWindow", "glutReshapeWindow",
            "glutPositionWindow", "glutSetCursor", "glutIgnoreKeyRepeat", "glClearIndex", "glClearAccum",
            "glClearStencil", "glGetError", "glutDestroyWindow", "glutShowWindow"}
_CALLBACKS = re.compile(r"glut(Keyboard|KeyboardUp|Mouse|Motion|PassiveMotion|Special|SpecialUp|Idle|Timer|"
                        r"Visibility|Entry|Menu\w*|WindowStatus|Close|Wheel|MouseWheel)Func$")


#: GL's limits, as Mesa sets them (src/mesa/main/config.h: MAX_MODELVIEW_STACK_DEPTH,
#: MAX_PROJECTION_STACK_DEPTH, MAX_ATTRIB_STACK_DEPTH, MAX_LIST_NESTING).
MAX_MATRIX_STACK_DEPTH = 32
MAX_ATTRIB_STACK_DEPTH = 16
MAX_LIST_NESTING = 64
#: Operations one matrix may hold since its glLoadIdentity: the scene's transform steps and the view.
MAX_MATRIX_OPS = MAX_TRANSFORM_STEPS + 1
#: Steps charged for one glPushAttrib or glPopAttrib: it deep-copies all the state it saves (a pair with
#: 8 lights took 4.6 ms on a busy machine where a step took 6 us).
ATTRIB_COST = 500


class MainLoop(Exception):
    """glutMainLoop: main() hands over to GLUT here."""


class Frame:
    """One matrix: the operations since the last glLoadIdentity, and their product."""

    __slots__ = ("ops", "m")

    def __init__(self, ops: tuple = (), m: np.ndarray | None = None):
        self.ops, self.m = ops, np.eye(4) if m is None else m

    def then(self, op: tuple) -> "Frame":
        if len(self.ops) >= MAX_MATRIX_OPS:
            raise EvalError(f"the matrix holds {MAX_MATRIX_OPS - 1:,} transforms since its glLoadIdentity (the "
                            "limit, the scene's transform steps): a loop of transforms that does not end?")
        with np.errstate(all="ignore"):  # a product past float64 is the program's; the scene's check names it
            return Frame(self.ops + (op,), self.m @ matrices.of_op(op))


@dataclass
class LightState:
    fields: dict = field(default_factory=dict)   # Light field name -> value, as set
    position_frame: Frame = field(default_factory=Frame)
    spot_frame: Frame = field(default_factory=Frame)


@dataclass
class Draw:
    """One glutSolid* call or one glBegin/glEnd, with the GL state it is drawn with."""

    line: int
    shape: str
    args: tuple
    frame: Frame
    material: dict        # face -> {field: value}
    sources: dict         # face -> {field: (array name or None, set by a GL_BACK call)}
    color: tuple
    front_face: str
    vertices: tuple = ()
    normals: tuple = ()
    colors: tuple = ()
    world: dict = field(default_factory=dict)  # lights, light model, state, projection... (shared snapshot)
    wire: bool = False  # glutWire*
    polygon_mode: dict = field(default_factory=dict)  # face -> "fill" | "line" | "point" (glPolygonMode)
    draw_style: str = "fill"  # a GLU quadric's gluQuadricDrawStyle (tutor.cimport.quadrics)


def _field(cls: type, enum: int, calls: tuple[str, ...]):
    names = NAMES.get(enum, set())
    for d in described(cls):
        if d.info.gl in names and (not calls or d.info.call in calls):
            return d
    return None


def _choice(cls: type, name: str, enum: int) -> str | None:
    names = NAMES.get(enum, set())
    for value, gl in info(cls, name).choices:
        if gl in names:
            return value
    return None


def enum_name(enum) -> str:
    names = sorted(NAMES.get(enum, ()), key=lambda n: (not n.startswith("GL_"), n))
    return names[0] if names else str(enum)


def _empty_box(gl: "GL", name: str, values: list, line: int) -> bool:
    """GL's GL_INVALID_VALUE of glOrtho/glFrustum (left = right, bottom = top or near = far): warned, and the
    call is ignored, as GL ignores it (the GL 1.5 spec, 2.11.1)."""
    if len(values) != 6:
        return False
    v = [gl.number(x, name) for x in values]
    if v[0] != v[1] and v[2] != v[3] and v[4] != v[5]:
        return False
    gl.warn(line, f"{name}: left = right, bottom = top or near = far ({', '.join(f'{x:g}' for x in v)}) "
                  "(GL_INVALID_VALUE); ignored")
    return True


class GL(QuadricCalls, RectCalls, ArrayCalls, FogCalls, ColorMaterialNotice):
    """The GL/GLU/GLUT state machine one program drives."""

    def __init__(self, warn, array_name):
        self.warn, self.array_name = warn, array_name
        self.mode = "modelview"
        self.stacks = {"modelview": [Frame()], "projection": [Frame()]}
        self.lights: dict[int, LightState] = {}
        self.light_model: dict = {}
        self.state: dict = {}
        self.enabled: set[str] = set()
        self.cull_mode = "back"
        self.cm = {"face": ColorMaterial().face, "mode": ColorMaterial().mode}
        self.clip: dict[int, tuple] = {}
        self.fog: dict = {}  # the [fog] fields glFog set (glEnable(GL_FOG) is in self.enabled)
        self.material = {"front": {}, "back": {}}
        self.sources = {"front": {}, "back": {}}
        self.color = tuple(f32(c) for c in Object().color)
        self.normal = (f32(0.0), f32(0.0), f32(1.0))
        self.front_face = "ccw"
        self.polygon_mode = {"front": "fill", "back": "fill"}
        self.clear_color = None
        self.viewport = None
        self.attrib_stack: list = []
        self.lists: dict[int, list] = {}
        self.compiling: tuple[int, bool] | None = None
        self.replaying = 0  # display lists being replayed (GL_QUADS splits as Mesa's lists do: triangulate)
        self.per_vertex_materials: set[int] = set()  # glBegin lines with a glMaterial between their vertices
        self.next_list = 1
        self.begin: tuple | None = None
        self.draws: list[Draw] = []
        self.window = {"size": None, "title": None, "mode": None, "display": None, "reshape": None}
        self.line = 0
        self.charge = lambda n: None  # the evaluator's: work of n steps (display lists, copies)
        self.triangle_vertices = 0  # of all glBegin/glEnd objects drawn
        self.lines: dict[tuple, int] = {}  # ("light", k, field) / ("state", field) -> the line that last set it
        self.unmodelled = Unmodelled(self.warn)  # what the picture leaves out, for the import's summary

    # -- applying or recording -------------------------------------------------------------
    def do(self, fn, *values) -> None:
        if self.compiling is not None:
            self.lists[self.compiling[0]].append((fn, values, self.line))
            if not self.compiling[1]:
                return
        fn(*values)

    # -- reading arguments -----------------------------------------------------------------
    @staticmethod
    def vector(p, n: int, what: str) -> list:
        if isinstance(p, CArray):
            p = Ptr(p, 0)
        if not isinstance(p, Ptr):
            raise EvalError(f"{what} needs an array of {n} numbers")
        items = p.arr.items[p.idx : p.idx + n]
        if p.idx < 0 or len(items) < n or any(not isinstance(x, (int, float)) for x in items):
            raise EvalError(f"{what} reads {n} numbers past the end of the array")
        return list(items)

    @staticmethod
    def number(x, what: str):
        if not isinstance(x, (int, float)):
            raise EvalError(f"{what} needs a number")
        return x

    def top(self) -> Frame:
        return self.stacks[self.mode][-1]

    def set_top(self, frame: Frame) -> None:
        self.stacks[self.mode][-1] = frame

    # -- matrices ---------------------------------------------------------------------------
    def c_glMatrixMode(self, mode, line):
        names = NAMES.get(mode, set())
        if "GL_MODELVIEW" in names or "GL_PROJECTION" in names:
            self.do(self._matrix_mode, "modelview" if "GL_MODELVIEW" in names else "projection")
        else:
            self.warn(line, f"glMatrixMode({enum_name(mode)}) is not modelled; ignored")

    def _matrix_mode(self, mode):
        self.mode = mode

    def c_glLoadIdentity(self, line):
        self.do(lambda: self.set_top(Frame()))

    def c_glPushMatrix(self, line):
        self.do(self._push)

    def _push(self):
        stack = self.stacks[self.mode]
        if len(stack) >= MAX_MATRIX_STACK_DEPTH:
            raise EvalError(f"the {self.mode} matrix stack is {MAX_MATRIX_STACK_DEPTH} deep (GL's limit, "
                            "GL_STACK_OVERFLOW): a glPushMatrix without its glPopMatrix?")
        stack.append(stack[-1])

    def c_glPopMatrix(self, line):
        self.do(self._pop)

    def _pop(self):
        stack = self.stacks[self.mode]
        if len(stack) == 1:
            self.warn(self.line, "glPopMatrix with nothing pushed (GL_STACK_UNDERFLOW); ignored")
            return
        stack.pop()

    def op(self, kind: str, values, n: int, what: str):
        values = [self.number(v, what) for v in values]
        if len(values) != n:
            raise EvalError(f"takes {n} arguments")
        self.do(self._then, (kind, tuple(values)))

    def _then(self, op: tuple):
        top = self.top()
        self.charge(len(top.ops) // 512)  # the tuple of operations is copied (10,000 of them: about 20 steps)
        self.set_top(top.then(op))

    def matrix_call(self, name: str, args: list, line: int):
        kind, suffix = name[2:-1].lower(), name[-1]
        conv = f32 if suffix == "f" else float
        n = {"translate": 3, "rotate": 4, "scale": 3}[kind]
        self.op(kind, [conv(self.number(a, name)) for a in args], n, name)

    def c_gluLookAt(self, *args):
        *values, line = args
        self.op("look_at", values, 9, "gluLookAt")
        self.lines[("camera", "view")] = line

    def c_gluPerspective(self, *args):
        *values, line = args
        self.op("perspective", values, 4, "gluPerspective")
        self.lines[("camera", "projection")] = line

    def c_glOrtho(self, *args):
        *values, line = args
        if _empty_box(self, "glOrtho", values, line):
            return
        self.op("ortho", values, 6, "glOrtho")
        self.lines[("camera", "projection")] = line

    def c_gluOrtho2D(self, *args):
        *values, line = args
        if _empty_box(self, "gluOrtho2D", list(values) + [-1.0, 1.0], line):
            return
        self.op("ortho", list(values) + [-1.0, 1.0], 6, "gluOrtho2D")

    def c_glFrustum(self, *args):
        *values, line = args
        if _empty_box(self, "glFrustum", values, line):
            return
        self.op("frustum", values, 6, "glFrustum")
        self.lines[("camera", "projection")] = line

    def load_or_mult(self, name: str, args: list, line: int):
        values = tuple(float(v) for v in self.vector(args[0], 16, name))
        if name.startswith("glLoad"):
            self.do(lambda: self.set_top(Frame().then(("matrix", values))))
        else:
            self.do(self._then, ("matrix", values))

    def c_glViewport(self, x, y, w, h, line):
        self.do(lambda: setattr(self, "viewport", (x, y, w, h)))

    # -- attribute stack ---------------------------------------------------------------------
    #: What each glPushAttrib bit saves, as GL attributes of this state machine.
    _ATTRIB_GROUPS = {
        "GL_CURRENT_BIT": ("color", "normal"),
        "GL_LIGHTING_BIT": ("lights", "light_model", "material", "sources", "cm", "state:shading", "state:lighting",
                            "enabled:GL_COLOR_MATERIAL"),
        "GL_ENABLE_BIT": ("state:*", "enabled:*", "lights:enabled"),
        "GL_POLYGON_BIT": ("cull_mode", "front_face", "enabled:GL_CULL_FACE", "polygon_mode"),
        "GL_TRANSFORM_BIT": ("mode", "clip", "state:normalize", "state:rescale_normal"),
    }

    def c_glPushAttrib(self, mask, line):
        self.do(self._push_attrib, int(self.number(mask, "glPushAttrib")))

    def _push_attrib(self, mask):
        if len(self.attrib_stack) >= MAX_ATTRIB_STACK_DEPTH:
            raise EvalError(f"the attribute stack is {MAX_ATTRIB_STACK_DEPTH} deep (GL's limit, GL_STACK_OVERFLOW): "
                            "a glPushAttrib without its glPopAttrib?")
        self.charge(ATTRIB_COST)
        saved = {k: copy.deepcopy(getattr(self, k)) for k in ("color", "normal", "lights", "light_model", "material",
                                                               "sources", "cm", "state", "enabled", "cull_mode",
                                                               "front_face", "mode", "clip", "polygon_mode")}
        self.attrib_stack.append((mask, saved))

    def c_glPopAttrib(self, line):
        self.do(self._pop_attrib, line)

    def _pop_attrib(self, line):
        if not self.attrib_stack:
            self.warn(line, "glPopAttrib with nothing pushed (GL_STACK_UNDERFLOW); ignored")
            return
        mask, saved = self.attrib_stack.pop()
        self.charge(ATTRIB_COST)
        for bit, parts in self._ATTRIB_GROUPS.items():
            if mask & ENUMS[bit]:
                for part in parts:
                    self._restore(part, saved)

    def _restore(self, part: str, saved: dict) -> None:
        name, _, key = part.partition(":")
        if not key:
            setattr(self, name, copy.deepcopy(saved[name]))
        elif name == "state":
            keys = set(saved["state"]) | set(self.state) if key == "*" else {key}
            for k in keys:
                if k in saved["state"]:
                    self.state[k] = saved["state"][k]
                else:
                    self.state.pop(k, None)
        elif name == "enabled":
            keys = saved["enabled"] | self.enabled if key == "*" else {key}
            for k in keys:
                (self.enabled.add if k in saved["enabled"] else self.enabled.discard)(k)
        else:  # the lights' glEnable(GL_LIGHTi)
            for k, light in self.lights.items():
                was = saved["lights"].get(k)
                if was is not None and "enabled" in was.fields:
                    light.fields["enabled"] = was.fields["enabled"]
                else:
                    light.fields.pop("enabled", None)

    # -- lights -----------------------------------------------------------------------------
    def light(self, light_enum, line) -> LightState | None:
        k = light_enum - ENUMS["GL_LIGHT0"] if isinstance(light_enum, int) else -1
        if not 0 <= k < MAX_LIGHTS:
            self.warn(line, f"{enum_name(light_enum)} is not a light (GL_LIGHT0..GL_LIGHT{MAX_LIGHTS - 1}); ignored")
            return None
        return self.lights.setdefault(k, LightState())

    def light_call(self, name: str, args: list, line: int):
        light_enum, pname, value = args
        d = _field(Light, pname, ("glLightf", "glLightfv"))
        if d is None:
            self.warn(line, f"{name}: {enum_name(pname)} is not a light parameter; ignored")
            return
        n = _SIZES[d.info.kind]
        if name.endswith("v"):
            shown = f"{name}({enum_name(pname)})"
            values = self.vector(padded_color(self, value, n if d.info.kind == "color" else 0, shown, line), n, shown)
        elif n == 1:
            values = [self.number(value, name)]
        else:
            self.warn(line, f"{name} cannot set the vector {d.info.gl} (GL_INVALID_ENUM); ignored")
            return
        values = [f32(v) for v in values]
        if d.info.range is not None and d.info.range.problem(values[0]) is not None:
            self.warn(line, f"{name} {d.info.gl}: {d.info.range.problem(values[0])} (GL_INVALID_VALUE); ignored")
            return
        self.do(self._set_light, light_enum, d.name, tuple(values) if n > 1 else values[0], line)

    def _set_light(self, light_enum, name, value, line):
        light = self.light(light_enum, line)
        if light is None:
            return
        light.fields[name] = value
        self.lines[("light", light_enum - ENUMS["GL_LIGHT0"], name)] = line
        if name == "position":
            light.position_frame = self.stacks["modelview"][-1]
        elif name == "spot_direction":
            light.spot_frame = self.stacks["modelview"][-1]

    def light_model_call(self, name: str, args: list, line: int):
        pname, value = args
        d = _field(LightModel, pname, ())
        if d is None:
            self.warn(line, f"{name}: {enum_name(pname)} is not a light-model parameter; ignored")
            return
        if d.info.kind == "color":
            if not name.endswith("v"):
                self.warn(line, f"{name} cannot set the color {d.info.gl} (GL_INVALID_ENUM); ignored")
                return
            v = tuple(f32(x) for x in self.vector(value, 4, name))
        else:
            x = self.vector(value, 1, name)[0] if name.endswith("v") else self.number(value, name)
            if d.info.kind == "bool":
                v = x != 0
            else:
                v = _choice(LightModel, d.name, int(x))
                if v is None:
                    self.warn(line, f"{name} {d.info.gl}: {enum_name(x)} is not one of its values; ignored")
                    return
        self.do(self.light_model.__setitem__, d.name, v)

    # -- materials --------------------------------------------------------------------------
    def material_call(self, name: str, args: list, line: int):
        face_enum, pname, value = args
        face = _choice(ColorMaterial, "face", face_enum)
        if face is None:
            self.warn(line, f"{name}: {enum_name(face_enum)} is not a face; ignored")
            return
        names = NAMES.get(pname, set())
        if "GL_AMBIENT_AND_DIFFUSE" in names:
            targets = ["ambient", "diffuse"]
        else:
            d = _field(Material, pname, ())
            if d is None:
                self.warn(line, f"{name}: {enum_name(pname)} is not a material parameter; ignored")
                return
            targets = [d.name]
        n = _SIZES[info(Material, targets[0]).kind]
        if name.endswith("v"):
            shown = f"{name}({enum_name(pname)})"
            values = tuple(f32(v) for v in self.vector(padded_color(self, value, n, shown, line), n, shown))
        elif n == 1:
            values = (f32(self.number(value, name)),)
        else:
            self.warn(line, f"{name} cannot set a color (GL_INVALID_ENUM); ignored")
            return
        rng = info(Material, targets[0]).range
        if rng is not None and rng.problem(values[0]) is not None:
            self.warn(line, f"{name} GL_SHININESS: {rng.problem(values[0])} (GL_INVALID_VALUE); ignored")
            return
        source = self.array_name(value) if name.endswith("v") else None
        self.do(self._set_material, face, targets, values if n > 1 else values[0], source)

    def _set_material(self, face, targets, value, source):
        if self.begin is not None and self.begin[1] and self.begin[2] not in self.per_vertex_materials:
            self.per_vertex_materials.add(self.begin[2])  # once a glBegin: its line
            self.unmodelled.note("materials changed between vertices", self.line)
            self.warn(self.line, "glMaterial between two vertices of a glBegin/glEnd: GL lights each vertex with the "
                                 "material set before it; the tutor draws the whole primitive with the last one")
        faces = ["front", "back"] if face == "front_and_back" else [face]
        for f in faces:
            for t in targets:
                self.material[f][t] = value
                self.sources[f][t] = (source, face == "back")

    def c_glColorMaterial(self, face_enum, mode_enum, line):
        face, mode = _choice(ColorMaterial, "face", face_enum), _choice(ColorMaterial, "mode", mode_enum)
        if face is None or mode is None:
            self.warn(line, "glColorMaterial: not a face and a material color; ignored")
            return
        self.do(self.set_color_material, {"face": face, "mode": mode})

    # -- enables and state -------------------------------------------------------------------
    def c_glEnable(self, cap, line):
        self.do(self._enable, cap, True, line)

    def c_glDisable(self, cap, line):
        self.do(self._enable, cap, False, line)

    def _enable(self, cap, on: bool, line):
        names = NAMES.get(cap, set())
        light = next((n for n in names if re.fullmatch(r"GL_LIGHT\d", n)), None)
        if light is not None:
            self.light(cap, line).fields["enabled"] = on
            self.lines[("light", cap - ENUMS["GL_LIGHT0"], "enabled")] = line
            return
        d = next((d for d in described(State) if d.info.call == "glEnable" and d.info.gl in names), None)
        if d is not None:
            self.state[d.name] = on
            self.lines[("state", d.name)] = line
            return
        modelled = {"GL_COLOR_MATERIAL", "GL_CULL_FACE", "GL_FOG"} | {f"GL_CLIP_PLANE{k}" for k in range(MAX_CLIP_PLANES)}
        hit = names & modelled
        if hit:
            if "GL_COLOR_MATERIAL" in hit:
                self.color_material_enabled(on, line)
            (self.enabled.add if on else self.enabled.discard)(hit.pop())
            return
        what = next((UNMODELLED[n] for n in names if n in UNMODELLED), None)
        if what is not None:
            if on:
                self.unmodelled.note(what, line)
                self.warn(line, f"glEnable({enum_name(cap)}): the tutor does not model {what}; ignored")
            return
        if not names & _HARMLESS_CAPS and on:
            self.warn(line, f"glEnable({enum_name(cap)}) is not modelled by the tutor; ignored")

    def c_glDepthFunc(self, func, line):
        value = _choice(State, "depth_func", func)
        if value is None:
            self.warn(line, f"glDepthFunc({enum_name(func)}) is not a depth function (GL_INVALID_ENUM); ignored")
            return
        self.do(self.state.__setitem__, "depth_func", value)

    def c_glPolygonMode(self, face, mode, line):
        faces = {"GL_FRONT": ("front",), "GL_BACK": ("back",), "GL_FRONT_AND_BACK": ("front", "back")}
        face_names = next((faces[n] for n in NAMES.get(face, set()) if n in faces), None)
        value = next((m for m in ("fill", "line", "point") if f"GL_{m.upper()}" in NAMES.get(mode, set())), None)
        if face_names is None or value is None:
            self.warn(line, f"glPolygonMode({enum_name(face)}, {enum_name(mode)}): not a face and a mode; ignored")
            return
        self.do(self.polygon_mode.update, {f: value for f in face_names})

    def c_glShadeModel(self, mode, line):
        value = _choice(State, "shading", mode)
        if value is None:
            self.warn(line, f"glShadeModel({enum_name(mode)}) is not GL_FLAT or GL_SMOOTH; ignored")
            return
        self.do(self.state.__setitem__, "shading", value)

    def c_glCullFace(self, mode, line):
        value = _choice(State, "cull_face", mode)
        if value is None or value == "none":
            self.warn(line, f"glCullFace({enum_name(mode)}) is not a face; ignored")
            return
        self.do(setattr, self, "cull_mode", value)

    def c_glFrontFace(self, mode, line):
        value = _choice(Object, "front_face", mode)
        if value is None:
            self.warn(line, f"glFrontFace({enum_name(mode)}) is not GL_CW or GL_CCW; ignored")
            return
        self.do(setattr, self, "front_face", value)

    def c_glClearColor(self, r, g, b, a, line):
        values = tuple(f32(self.number(v, "glClearColor")) for v in (r, g, b, a))
        self.do(setattr, self, "clear_color", values)

    def c_glClipPlane(self, plane, eq, line):
        k = plane - ENUMS["GL_CLIP_PLANE0"] if isinstance(plane, int) else -1
        if not 0 <= k < MAX_CLIP_PLANES:
            self.warn(line, f"glClipPlane: {enum_name(plane)} is not a clip plane; ignored")
            return
        values = tuple(float(v) for v in self.vector(eq, 4, "glClipPlane"))
        self.do(lambda: self.clip.__setitem__(k, (values, self.stacks["modelview"][-1])))

    # -- current color and normal ------------------------------------------------------------
    def vertex_attribute(self, name: str, args: list, line: int):
        what, n, t, v = _attribute_form(name)
        values = self.vector(args[0], n, name) if v else [self.number(a, name) for a in args]
        if len(values) != n:
            raise EvalError(f"takes {n} arguments")
        if what == "Color":
            scale = {"ub": 255.0, "us": 65535.0, "ui": 4294967295.0, "b": 127.0, "s": 32767.0, "i": 2147483647.0}
            values = [f32(x / scale[t]) if t in scale else f32(x) for x in values] + ([f32(1.0)] if n == 3 else [])
            self.do(self.set_color, tuple(values))
        elif what == "Normal":
            self.do(setattr, self, "normal", tuple(f32(x) for x in values))
        else:
            if n == 4 and values[3] == 0:
                raise EvalError("a vertex with w = 0 (a point at infinity) is not followed")
            values = [f32(x) for x in values] + [f32(0.0)] * (3 - n) if n < 4 else [f32(x / values[3]) for x in values[:3]]
            self.do(self._vertex, tuple(values[:3]), line)

    def _vertex(self, xyz, line):
        if self.begin is None:
            self.warn(line, "glVertex outside glBegin/glEnd; ignored")
            return
        names = NAMES.get(self.begin[0], set())
        if triangulate(names, 0) is None and line_segments(names, 0) is None:
            return  # points are not drawn: their vertices are not kept
        verts = self.begin[1]
        if len(verts) >= MAX_TRIANGLE_VERTICES:
            raise EvalError(f"a glBegin of over {MAX_TRIANGLE_VERTICES:,} vertices (the limit of a scene's "
                            "triangle lists)")
        verts.append((xyz, self.normal, self.color))

    # -- geometry -----------------------------------------------------------------------------
    def c_glBegin(self, mode, line):
        self.do(self._begin, mode, line)

    def _begin(self, mode, line):
        if self.begin is not None:
            self.warn(line, "glBegin inside glBegin (GL_INVALID_OPERATION); ignored")
            return
        self.begin = (mode, [], line, self.color)

    def c_glEnd(self, line):
        self.do(self._end, line)

    def _end(self, line, from_arrays: bool = False):
        if self.begin is None:
            self.warn(line, "glEnd without glBegin (GL_INVALID_OPERATION); ignored")
            return
        mode, verts, start, color = self.begin
        self.begin = None
        immediate = not (from_arrays or self.replaying)  # glBegin/glEnd drawn at once, not from arrays or a list
        tris = triangulate(NAMES.get(mode, set()), len(verts),
                           quads_on_ac=immediate and self.state.get("shading", "smooth") != "flat")
        if tris is None and line_segments(NAMES.get(mode, set()), 0) is not None:
            self._end_lines(mode, verts, start, color)
            return
        if tris is None:
            self.unmodelled.note("points", start, draws=True)
            self.warn(start, f"glBegin({enum_name(mode)}): points are not modelled; not drawn")
            return
        if not tris:
            return
        if self.polygon_mode["front"] == self.polygon_mode["back"] == "line" and \
                NAMES.get(mode, set()) & {"GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"}:
            if self._outlines_are_lines():  # GL draws their outlines (edge flags): as a lines object
                self._end_lines(mode, verts, start, color, polygon_edges(NAMES.get(mode, set()), len(verts)))
                return
            self.warn(start, f"glBegin({enum_name(mode)}) under glPolygonMode(GL_LINE) with flat shading, culling "
                             "or two-sided lighting: the tutor draws the edges of its triangles, the diagonals GL "
                             "leaves out (edge flags) included")
        self.triangle_vertices += 3 * len(tris)
        if self.triangle_vertices > MAX_TRIANGLE_VERTICES:
            raise EvalError(f"the triangle lists drawn have {self.triangle_vertices:,} vertices, over the scene's "
                            f"limit of {MAX_TRIANGLE_VERTICES:,}")
        self.charge(3 * len(tris))
        chosen = [verts[k] for t in tris for k in t]
        self.draw(start, "triangles", (), tuple(v[0] for v in chosen), tuple(v[1] for v in chosen),
                  tuple(v[2] for v in chosen), color)

    def _outlines_are_lines(self) -> bool:
        """Whether polygons drawn with GL_LINE look as their edges drawn as lines do: smooth shading
        (flat takes the polygon's color, not each edge's), no culling, one-sided lighting (lines are
        lit as front faces)."""
        return self.state.get("shading", "smooth") == "smooth" and "GL_CULL_FACE" not in self.enabled and \
            not self.light_model.get("two_side", False)

    def _end_lines(self, mode, verts, start, color, pairs=None):
        """A glBegin of GL_LINES, GL_LINE_STRIP or GL_LINE_LOOP (or ``pairs``: polygons' edges): a
        lines object of its segments."""
        pairs = line_segments(NAMES.get(mode, set()), len(verts)) if pairs is None else pairs
        if not pairs:
            return
        self.triangle_vertices += 2 * len(pairs)
        if self.triangle_vertices > MAX_TRIANGLE_VERTICES:
            raise EvalError(f"the triangle and line lists drawn have {self.triangle_vertices:,} vertices, over the "
                            f"scene's limit of {MAX_TRIANGLE_VERTICES:,}")
        self.charge(2 * len(pairs))
        chosen = [verts[k] for p in pairs for k in p]
        self.draw(start, "lines", (), tuple(v[0] for v in chosen), tuple(v[1] for v in chosen),
                  tuple(v[2] for v in chosen), color)

    def c_glLineWidth(self, width, line):
        width = self.number(width, "glLineWidth")
        if width != 1.0:
            self.warn(line, f"glLineWidth({width:g}): the tutor draws lines 1 pixel wide (GL's default)")

    def glut_shape(self, name: str, args: list, line: int):
        wire = name.startswith("glutWire")
        shape = _GLUT_SHAPE[name[len("glutWire" if wire else "glutSolid"):]]
        spec = SHAPE_ARGS[shape]
        if len(args) != len(spec):
            raise EvalError(f"takes {len(spec)} arguments")
        values = []
        for (arg, default), value in zip(spec, args):
            value = self.number(value, name)
            values.append((arg, int(value) if isinstance(default, int) else float(value)))
        self.do(self.draw, line, shape, tuple(values), (), (), (), None, wire)

    def draw(self, line, shape, args, vertices=(), normals=(), colors=(), color=None, wire=False):
        if len(self.draws) >= MAX_OBJECTS:
            raise EvalError(f"over {MAX_OBJECTS:,} objects drawn (the limit of a scene's objects)")
        self.notice_color_material(line)
        self.draws.append(Draw(
            line=line, shape=shape, args=args, frame=self.stacks["modelview"][-1],
            material=copy.deepcopy(self.material), sources=copy.deepcopy(self.sources),
            color=self.color if color is None else color, front_face=self.front_face, vertices=vertices, normals=normals, colors=colors,
            world=self.world_snapshot(), wire=wire, polygon_mode=dict(self.polygon_mode)))

    def world_snapshot(self) -> dict:
        return {
            "lights": copy.deepcopy(self.lights), "light_model": dict(self.light_model), "state": dict(self.state),
            "enabled": set(self.enabled), "cull_mode": self.cull_mode, "cm": dict(self.cm), "clip": dict(self.clip),
            "projection": self.stacks["projection"][-1], "clear_color": self.clear_color, "viewport": self.viewport,
            "fog": dict(self.fog),
        }

    # -- display lists ------------------------------------------------------------------------
    def c_glGenLists(self, n, line):
        first = self.next_list
        self.next_list += max(int(n), 0)
        return first

    def c_glNewList(self, n, mode, line):
        if self.compiling is not None:
            self.warn(line, "glNewList inside glNewList (GL_INVALID_OPERATION); ignored")
            return
        self.lists[n] = []
        self.next_list = max(self.next_list, n + 1)
        self.compiling = (n, "GL_COMPILE_AND_EXECUTE" in NAMES.get(mode, set()))

    def c_glEndList(self, line):
        self.compiling = None

    def c_glCallList(self, n, line):
        self.do(self._call_list, n, 0)

    def _call_list(self, n, depth):
        if depth >= MAX_LIST_NESTING:
            raise EvalError(f"display lists call each other {MAX_LIST_NESTING} deep (GL's limit, "
                            "GL_MAX_LIST_NESTING): a list that calls itself?")
        self.replaying += 1
        try:
            for fn, values, line in self.lists.get(n, []):
                self.charge(1)
                self.line = line
                if fn == self._call_list:
                    self._call_list(values[0], depth + 1)
                else:
                    fn(*values)
        finally:
            self.replaying -= 1

    def c_glIsList(self, n, line):
        return int(n in self.lists)

    def c_glDeleteLists(self, n, count, line):
        first = int(self.number(n, "glDeleteLists"))
        last = first + int(self.number(count, "glDeleteLists"))
        for k in [k for k in self.lists if isinstance(k, int) and first <= k < last]:  # not range(count): 10^9
            self.lists.pop(k, None)

    # -- GLUT ---------------------------------------------------------------------------------
    def c_glutInitWindowSize(self, w, h, line):
        self.window["size"] = (int(self.number(w, "glutInitWindowSize")), int(self.number(h, "glutInitWindowSize")))

    def c_glutInitDisplayMode(self, mode, line):
        self.window["mode"] = int(self.number(mode, "glutInitDisplayMode"))

    def c_glutCreateWindow(self, title, line):
        self.window["title"] = title if isinstance(title, str) else ""
        return 1

    def c_glutDisplayFunc(self, fn, line):
        self.window["display"] = fn

    def c_glutReshapeFunc(self, fn, line):
        self.window["reshape"] = fn

    def c_glutGet(self, what, line):
        names = NAMES.get(what, set())
        w, h = self.window["size"] or (300, 300)
        if "GLUT_WINDOW_WIDTH" in names:
            return w
        if "GLUT_WINDOW_HEIGHT" in names:
            return h
        if names & {"GLUT_SCREEN_WIDTH", "GLUT_SCREEN_HEIGHT"}:
            raise EvalError("the screen's size is known only at run time")
        if "GLUT_ELAPSED_TIME" in names:
            self.unmodelled.taken_at_zero(line, "glutGet(GLUT_ELAPSED_TIME) is 0")
        return 0

    def c_glutGetWindow(self, line):
        return 1

    # -- GLU quadrics: tutor.cimport.quadrics ------------------------------------------------

    def c_glutMainLoop(self, line):
        raise MainLoop()

    def c_glutFullScreen(self, line):
        self.warn(line, "glutFullScreen: the scene keeps the glutInitWindowSize size")


@functools.lru_cache(maxsize=None)
def _attribute_form(name: str) -> tuple[str, int, str, str]:
    """glColor3f -> ("Color", 3, "f", ""); glVertex3fv -> ("Vertex", 3, "f", "v")."""
    m = re.fullmatch(r"gl(Color|Normal|Vertex)([234])(b|s|i|f|d|ub|us|ui)(v?)", name)
    return m.group(1), "234".index(m.group(2)) + 2, m.group(3), m.group(4)


def triangulate(names: set[str], n: int, quads_on_ac: bool = False) -> list[tuple[int, ...]] | None:
    """The triangles GL draws for ``n`` vertices of a glBegin mode (``names``: the mode's enum names;
    None: points or lines), each ending on the vertex whose color flat shading takes.

    A quad ``(a, b, c, d)`` of GL_QUADS is split as Mesa 22.3's llvmpipe splits it in its window,
    measured: smoothly shaded in immediate mode (glBegin/glEnd drawn at once), on the diagonal a-c,
    ``(a, b, c), (a, c, d)`` (``quads_on_ac``); flat shaded, or drawn from vertex arrays
    (glDrawArrays, glDrawElements) or a display list, on b-d, ``(a, b, d), (b, c, d)``, both
    ending on d, whose color GL takes.  The other diagonal is off by up to 3/255 on a large lit
    quad (tests/test_cimport.py: quads_style.c, quads_flat_style.c, quads_list_style.c and
    tests/test_glu_shapes.py's vertex_arrays.c against their windows)."""
    mode = next((m for m in _MODES if m in names), "")
    if mode == "GL_TRIANGLES":
        return [(k, k + 1, k + 2) for k in range(0, n - 2, 3)]
    if mode == "GL_TRIANGLE_STRIP":
        return [(k, k + 1, k + 2) if k % 2 == 0 else (k + 1, k, k + 2) for k in range(n - 2)]
    if mode == "GL_TRIANGLE_FAN":
        return [(0, k, k + 1) for k in range(1, n - 1)]
    if mode == "GL_QUADS":
        if quads_on_ac:
            return [t for k in range(0, n - 3, 4) for t in ((k, k + 1, k + 2), (k, k + 2, k + 3))]
        return [t for k in range(0, n - 3, 4) for t in ((k, k + 1, k + 3), (k + 1, k + 2, k + 3))]
    if mode == "GL_QUAD_STRIP":
        return [t for k in range(0, n - 3, 2) for t in ((k, k + 1, k + 3), (k + 2, k, k + 3))]
    if mode == "GL_POLYGON":
        return [(k, k + 1, 0) for k in range(1, n - 1)]
    return None


def line_segments(names: set[str], n: int) -> list[tuple[int, int]] | None:
    """The segments GL draws for ``n`` vertices of a glBegin line mode, each ending on the vertex
    whose color flat shading takes (a loop's last segment ends on its first vertex); None: not a
    line mode."""
    if "GL_LINES" in names:
        return [(k, k + 1) for k in range(0, n - 1, 2)]
    if "GL_LINE_STRIP" in names:
        return [(k, k + 1) for k in range(n - 1)]
    if "GL_LINE_LOOP" in names:
        return [(k, k + 1) for k in range(n - 1)] + ([(n - 1, 0)] if n >= 2 else [])
    return None


def polygon_edges(names: set[str], n: int) -> list[tuple[int, int]]:
    """The edges GL draws of ``n`` vertices of GL_QUADS, GL_QUAD_STRIP or GL_POLYGON under
    glPolygonMode(GL_LINE): each polygon's outline, the diagonals that split it left out."""
    if "GL_QUADS" in names:
        return [e for k in range(0, n - 3, 4) for e in ((k, k + 1), (k + 1, k + 2), (k + 2, k + 3), (k + 3, k))]
    if "GL_QUAD_STRIP" in names:  # quad j is 2j, 2j + 1, 2j + 3, 2j + 2
        return [e for k in range(0, n - 3, 2) for e in ((k, k + 1), (k + 1, k + 3), (k + 3, k + 2), (k + 2, k))]
    if "GL_POLYGON" in names and n >= 3:
        return [(k, k + 1) for k in range(n - 1)] + [(n - 1, 0)]
    return []


def _checked(method, args: list, line: int):
    expected = method.__code__.co_argcount - 2  # self and line
    if method.__code__.co_flags & 0x04 == 0 and len(args) != expected:  # no *args
        raise EvalError(f"takes {expected} arguments, not {len(args)}")
    return method(*args, line)


def library(gl: GL) -> dict:
    """Every GL, GLU and GLUT function the importer knows, as name -> function(args, line)."""
    out: dict = {}
    for name in dir(gl):
        if name.startswith("c_"):
            method = getattr(gl, name)
            out[name[2:]] = lambda args, line, m=method: _checked(m, args, line)
    families = [
        (r"gl(Translate|Rotate|Scale)[fd]", gl.matrix_call),
        (r"gl(Load|Mult)Matrix[fd]", gl.load_or_mult),
        (r"glLight[fi]v?", gl.light_call),
        (r"glLightModel[fi]v?", gl.light_model_call),
        (r"glMaterial[fi]v?", gl.material_call),
        (r"glFog[fi]v?", gl.fog_call),
        (r"gl(Color|Normal|Vertex)[234](b|s|i|f|d|ub|us|ui)v?", gl.vertex_attribute),
        (r"glut(Solid|Wire)(" + "|".join(_GLUT_SHAPE) + ")", gl.glut_shape),
    ]
    out.update({k: v for k, v in queries.library(gl).items() if k not in out})  # glGet*, glIsEnabled (queries.py)
    return _Library(out, families, gl)


class _Library(dict):
    """The named functions, the families matched by pattern, and the ones the tutor ignores or warns of."""

    def __init__(self, named: dict, families: list, gl: GL):
        super().__init__(named)
        self.families = [(re.compile(p), fn) for p, fn in families]
        self.gl = gl

    def get(self, name: str, default=None):
        if name in self:
            return self[name]
        for pattern, fn in self.families:
            if pattern.fullmatch(name):
                return lambda args, line, fn=fn: fn(name, args, line)
        if (name in _IGNORED or _CALLBACKS.fullmatch(name)) and not ANIMATING.fullmatch(name):
            return lambda args, line: 0
        if re.match(r"(gl|glu|glut)[A-Z]", name):  # declared and not modelled: one table (unmodelled.py)
            return lambda args, line: self.gl.unmodelled.call(name, args, line)
        return default
