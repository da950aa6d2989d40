"""Scene -> C, as spans of text that know which scene field each number shows.

The program has the shape of the lecture's light.c (``init()``,
``display()``, ``reshape()``, ``main()``).  Every GLfloat array is a global,
named as the lecture and the redbook name them (``light_position``,
``light1_diffuse``, ``lmodel_ambient``, ``mat_specular``...), so that the
command panel (the snippet) and the program show the very same lines: the
snippet is the arrays and the state-setting calls, section by section; the
program puts the arrays at file scope and the calls in init(), reshape() and
display().

Field paths are those of :func:`tutor.scene.get_path` /
:func:`tutor.scene.set_path`.  Numbers with no field of their own carry
``field=None``: the numbers of a preset material (a comment names the preset;
the object's ``material`` field names it, but holds a name, not numbers), GL's
default material (an object without ``material``), the default ortho box, face
normals computed for a triangle list, and the numbers of a scene material whose
name is not a bare key (``[materials."my wood"]``: the path syntax has no
quoting).
"""

from __future__ import annotations

import os
import re
from functools import cache
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..scene import Material, Object, Scene, presets
from ..scene.fields import described, fmt_number, info
from ..scene.model import ColorMaterial, Light, LightModel, State
from . import cfmt, object_state
from .fog import Floats, Number, fog_and_depth_calls
from .quadrics import is_quadric, quadric_lines


class Span(NamedTuple):
    """A piece of C text; ``field`` is the scene field path a number shows, else None."""

    text: str
    field: str | None = None


Line = list  # list[Span], no newline

_BARE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_GLUT_NAME = {
    "sphere": "Sphere",
    "cube": "Cube",
    "cone": "Cone",
    "torus": "Torus",
    "cylinder": "Cylinder",
    "teapot": "Teapot",
    "tetrahedron": "Tetrahedron",
    "octahedron": "Octahedron",
    "dodecahedron": "Dodecahedron",
    "icosahedron": "Icosahedron",
    "rhombic_dodecahedron": "RhombicDodecahedron",
}
_FREEGLUT_ONLY = {"cylinder", "rhombic_dodecahedron"}  # declared in <GL/freeglut_ext.h>
# The glMaterialfv colors and the glLightf numbers, as the scene's descriptions name them.
_MAT_PARAMS = tuple((d.name, d.info.gl) for d in described(Material))
_LIGHT_VECTORS = tuple(d.name for d in described(Light) if d.info.call == "glLightfv")
_LIGHT_COLORS = tuple((d.name, d.info.gl) for d in described(Light) if d.info.call == "glLightfv" and not d.info.modelview)
_LIGHT_NUMBERS = tuple((d.name, d.info.gl) for d in described(Light) if d.info.call == "glLightf")
_ENABLES = tuple((d.name, d.info.gl) for d in described(State) if d.info.call == "glEnable")
#: Triangle lists longer than this are written as arrays and a loop, not one call per vertex.
TRIANGLE_ARRAY_THRESHOLD = 300


# -- small builders ---------------------------------------------------------------


def _f(x: float, field: str | None) -> Span:
    return Span(cfmt.c_float(x), field)


def _d(x: float, field: str | None) -> Span:
    return Span(cfmt.c_double(x), field)


def _i(n: int, field: str | None) -> Span:
    return Span(cfmt.c_int(n), field)


def _t(text: str) -> Span:
    return Span(text, None)


def _join(items: list[Span], sep: str = ", ") -> list[Span]:
    out: list[Span] = []
    for k, s in enumerate(items):
        if k:
            out.append(_t(sep))
        out.append(s)
    return out


def _fields(base: str | None, n: int) -> list[str | None]:
    return [None if base is None else f"{base}[{k}]" for k in range(n)]


def _array(ctype: str, name: str, values, base: str | None) -> Line:
    nums = [(_f if ctype == "GLfloat" else _d)(v, fld) for v, fld in zip(values, _fields(base, len(values)))]
    return [_t(f"{ctype} {name}[] = {{ ")] + _join(nums) + [_t(" };")]


def _comment(text: str) -> Line:
    return [_t(f"/* {cfmt.comment_text(text)} */")]


def _call(name: str, *args) -> Line:
    """``name(args);`` where each arg is a str (plain text) or a Span."""
    items = [a if isinstance(a, Span) else _t(a) for a in args]
    return [_t(f"{name}(")] + _join(items) + [_t(");")]


def _plain_call(name: str, args: tuple) -> Line:
    """A call of tutor/codegen/fog.py's plain data: a Floats argument declares its array in a block."""
    arrays = [a for a in args if isinstance(a, Floats)]
    items = [a.name if isinstance(a, Floats) else _f(a.value, a.field) if isinstance(a, Number) else a for a in args]
    if not arrays:
        return _call(name, *items)
    decls = [_t("{ ")] + [s for a in arrays for s in _array("GLfloat", a.name, a.values, a.field) + [_t(" ")]]
    return decls + _call(name, *items) + [_t(" }")]


def _bool(b: bool) -> str:
    return "GL_TRUE" if b else "GL_FALSE"


def _enable(cap: str, on: bool) -> Line:
    return _call("glEnable" if on else "glDisable", cap)


class _Names:
    """Unique C identifiers for the arrays, by prefix."""

    def __init__(self) -> None:
        self.used: set[str] = {"init", "display", "reshape", "keyboard", "main", "dump_path", "dump_frame", "finish_frame"}

    def prefix(self, want: str, suffixes: tuple[str, ...]) -> str:
        p, k = want, 1
        while any(f"{p}_{s}" in self.used for s in suffixes) or p in self.used:
            k += 1
            p = f"{want}{k}"
        self.used.add(p)
        self.used.update(f"{p}_{s}" for s in suffixes)
        return p


# -- sections ------------------------------------------------------------------------


class Section(NamedTuple):
    """A block of the snippet: a heading, the arrays it declares and the calls that use them."""

    heading: str
    decls: list  # list[Line]
    calls: list  # list[Line]


_LIGHT_SUFFIXES = _LIGHT_VECTORS
_MAT_SUFFIXES = tuple(name for name, _ in _MAT_PARAMS)


class _Gen:
    def __init__(self, scene: Scene):
        self.scene = scene
        self.names = _Names()
        self.lmodel = self.names.prefix("lmodel", ("ambient",))
        self.light_prefix: dict[int, str] = {}
        for light in scene.lights:
            self.light_prefix[light.id] = self.names.prefix("light" if light.id == 0 else f"light{light.id}", _LIGHT_SUFFIXES)
        self.clip_names = [self.names.prefix(f"clip_plane{k}", ("eq",)) for k in range(len(scene.state.clip_planes))]
        self._plan_materials()

    # -- materials ------------------------------------------------------------------
    def _mat_key(self, i: int, which: str, ref):
        if ref is None:
            return ("default",)
        if isinstance(ref, Material):
            return ("inline", i, which)
        if ref in self.scene.material_dict:
            return ("scene", ref)
        return ("preset", ref)

    def _plan_materials(self) -> None:
        """Decide each distinct material's array prefix, fields and heading."""
        keys: list = []
        self.obj_mats: list[tuple] = []  # per object: (front key, back key or None)
        for i, obj in enumerate(self.scene.objects):
            front = self._mat_key(i, "material", obj.material)
            back = None if obj.back_material is None else self._mat_key(i, "back_material", obj.back_material)
            self.obj_mats.append((front, back))
            for k in (front, back):
                if k is not None and k not in keys:
                    keys.append(k)
        self.mat_info: dict = {}
        single = len(keys) == 1
        for key in keys:
            kind = key[0]
            if kind == "default":
                want, base, heading = "default_mat", None, "GL's default material (the object names none): no scene field"
                mat = Material()
            elif kind == "inline":
                i, which = key[1], key[2]
                obj = self.scene.objects[i]
                mat = getattr(obj, which)
                if single:
                    want = "mat"
                else:
                    want = f"mat{i}" if which == "material" else f"back_mat{i}"
                base = f"objects[{i}].{which}"
                heading = f"objects[{i}].{which}"
            elif kind == "scene":
                name = key[1]
                mat = self.scene.material_dict[name]
                want = cfmt.identifier(name, "mat")
                base = f"materials.{name}" if _BARE.fullmatch(name) else None
                heading = f"material {name!r} of this scene ([materials])"
            else:
                name = key[1]
                mat = presets.material(name)
                want = cfmt.identifier(name, "mat")
                base = None
                heading = f"preset material {name!r} (presets/materials.toml): pick another preset to change it"
            prefix = self.names.prefix(want, _MAT_SUFFIXES)
            self.mat_info[key] = (prefix, mat, base, heading)

    def _mat_decls(self, key) -> list:
        prefix, mat, base, heading = self.mat_info[key]
        lines = [_comment(heading)]
        for param, _ in _MAT_PARAMS:
            field = None if base is None else f"{base}.{param}"
            value = getattr(mat, param)
            if isinstance(value, tuple):
                lines.append(_array("GLfloat", f"{prefix}_{param}", value, field))
            else:  # a number: an array of one, as the redbook writes GL_SHININESS
                lines.append([_t(f"GLfloat {prefix}_{param}[] = {{ "), _f(value, field), _t(" };")])
        return lines

    def _mat_calls(self, key, face: str) -> list:
        prefix = self.mat_info[key][0]
        return [_call("glMaterialfv", face, gl, f"{prefix}_{param}") for param, gl in _MAT_PARAMS]

    def object_material_calls(self, i: int) -> list:
        front, back = self.obj_mats[i]
        if back is None:
            return self._mat_calls(front, "GL_FRONT_AND_BACK")
        return self._mat_calls(front, "GL_FRONT") + self._mat_calls(back, "GL_BACK")

    # -- sections -------------------------------------------------------------------
    def light_model_section(self) -> Section:
        lm = self.scene.light_model
        decls = [_array("GLfloat", f"{self.lmodel}_ambient", lm.ambient, "light_model.ambient")]
        calls = []
        for d in described(LightModel):
            value = getattr(lm, d.name)
            if d.info.kind == "color":
                calls.append(_call(d.info.call, d.info.gl, f"{self.lmodel}_{d.name}"))
            else:
                arg = _bool(value) if d.info.kind == "bool" else d.info.gl_choice(value)
                calls.append(_call(d.info.call, d.info.gl, arg))
        return Section("light model", decls, calls)

    def light_sections(self) -> list[Section]:
        out = []
        for n, light in enumerate(self.scene.lights):
            p = self.light_prefix[light.id]
            gl = f"GL_LIGHT{light.id}"
            base = f"lights[{n}]"
            decls = [
                _array("GLfloat", f"{p}_{param}", getattr(light, param), f"{base}.{param}") for param in _LIGHT_VECTORS
            ]
            calls = [_call("glLightfv", gl, glname, f"{p}_{param}") for param, glname in _LIGHT_COLORS]
            for param, glname in _LIGHT_NUMBERS:
                calls.append(_call("glLightf", gl, glname, _f(getattr(light, param), f"{base}.{param}")))
            calls.append(_enable(gl, light.enabled))
            kind = "directional" if light.directional else "positional"
            where = "before gluLookAt: moves with the eye" if light.frame == "eye" else "after gluLookAt: fixed in the world"
            heading = f"{gl}: {kind}, {light.frame} frame (GL_POSITION {where})"
            out.append(Section(heading, decls, calls))
        return out

    def projection_lines(self) -> list:
        cam = self.scene.camera
        lines = [_call("glMatrixMode", "GL_PROJECTION"), _call("glLoadIdentity")]
        if cam.perspective is not None:
            p = cam.perspective
            lines.append(
                _call(
                    "gluPerspective",
                    _d(p.fovy, "camera.perspective.fovy"),
                    "(GLdouble) w / h",
                    _d(p.near, "camera.perspective.near"),
                    _d(p.far, "camera.perspective.far"),
                )
            )
        else:
            box = cam.ortho_box()
            fld = _fields("camera.ortho" if cam.ortho is not None else None, 6)
            if cam.ortho is None:
                lines.append(_comment("no projection in the scene: the default box, GL's identity for a square window"))

            def arg(k: int, scale: str | None) -> Span | list:
                s = _d(box[k], fld[k])
                return s if scale is None else [s, _t(f" * {scale}")]

            def ortho(scale_lr: str | None, scale_bt: str | None) -> Line:
                args = [arg(0, scale_lr), arg(1, scale_lr), arg(2, scale_bt), arg(3, scale_bt), arg(4, None), arg(5, None)]
                out: Line = [_t("    glOrtho(")]
                for k, a in enumerate(args):
                    if k:
                        out.append(_t(", "))
                    out.extend(a if isinstance(a, list) else [a])
                out.append(_t(");"))
                return out

            lines.append([_t("if (w <= h)")])
            lines.append(ortho(None, "((GLdouble) h / w)"))
            lines.append([_t("else")])
            lines.append(ortho("((GLdouble) w / h)", None))
        lines.append(_call("glMatrixMode", "GL_MODELVIEW"))
        return lines

    def _light_position_calls(self, frame: str) -> list:
        lines = []
        for light in self.scene.lights:
            if light.frame != frame:
                continue
            p, gl = self.light_prefix[light.id], f"GL_LIGHT{light.id}"
            lines.append(_call("glLightfv", gl, "GL_POSITION", f"{p}_position"))
            lines.append(_call("glLightfv", gl, "GL_SPOT_DIRECTION", f"{p}_spot_direction"))
        return lines

    def view_lines(self) -> list:
        """display()'s viewing transform, with each light's position before or after it by frame."""
        lines = [_call("glLoadIdentity")]
        eye = self._light_position_calls("eye")
        if eye:
            lines.append(_comment("eye-frame lights: identity modelview, so they move with the viewer"))
            lines += eye
        la = self.scene.camera.look_at
        if la is None:
            lines.append(_comment("no gluLookAt: the viewing transform is the identity"))
        else:
            def row(name: str, vec, end: str, first: bool) -> Line:
                nums = [_d(v, f"camera.look_at.{name}[{k}]") for k, v in enumerate(vec)]
                return [_t("gluLookAt(" if first else "          ")] + _join(nums) + [_t(end + f"   /* {name} */")]

            lines.append(row("eye", la.eye, ",", True))
            lines.append(row("center", la.center, ",", False))
            lines.append(row("up", la.up, ");", False))
        world = self._light_position_calls("world")
        if world:
            lines.append(_comment("world-frame lights: after the viewing transform, so they stay put in the scene"))
            lines += world
        for k, _ in enumerate(self.scene.state.clip_planes):
            if k == 0:
                lines.append(_comment("clip planes, in world coordinates (after the viewing transform)"))
            lines.append(_call("glClipPlane", f"GL_CLIP_PLANE{k}", f"{self.clip_names[k]}_eq"))
            lines.append(_enable(f"GL_CLIP_PLANE{k}", True))
        return lines

    def clip_decls(self) -> list:
        return [
            _array("GLdouble", f"{self.clip_names[k]}_eq", plane, f"state.clip_planes[{k}]")
            for k, plane in enumerate(self.scene.state.clip_planes)
        ]

    def object_heading(self, i: int, obj: Object) -> str:
        front, back = self.obj_mats[i]

        def describe(key) -> str:
            if key[0] == "default":
                return "GL's default material"
            if key[0] == "inline":
                return "inline material"
            if key[0] == "scene":
                return f"material {key[1]!r}"
            return f"preset {key[1]!r}"

        what = obj.shape if obj.shape != "obj" else f"the OBJ model {os.path.basename(str(obj.arg('path')))}"
        text = f"objects[{i}]: {what}, {describe(front)}"
        if back is not None:
            text += f" in front, {describe(back)} at the back"
        if obj.shape == "obj" and obj.arg("materials") == "mtl":
            text += " where its .mtl gives none"
        return text

    def material_sections(self) -> list[Section]:
        out = []
        declared: set = set()
        for i, obj in enumerate(self.scene.objects):
            decls = []
            for key in self.obj_mats[i]:
                if key is not None and key not in declared:
                    declared.add(key)
                    decls += self._mat_decls(key)
            out.append(Section(self.object_heading(i, obj), decls, self.object_material_calls(i)))
        return out

    # -- objects in display() -----------------------------------------------------------
    def object_lines(self, i: int, obj: Object) -> tuple[list, list]:
        """(global declarations, display() lines) of one object."""
        base = f"objects[{i}]"
        decls: list = []
        lines: list = [_comment(self.object_heading(i, obj)), _call("glPushMatrix")]
        for j, t in enumerate(obj.transform):
            fn = {"translate": "glTranslatef", "rotate": "glRotatef", "scale": "glScalef"}[t.kind]
            lines.append(_call(fn, *[_f(v, f"{base}.transform[{j}].values[{k}]") for k, v in enumerate(t.values)]))
        lines += self.object_material_calls(i)
        lines.append(_call("glColor4f", *[_f(v, f"{base}.color[{k}]") for k, v in enumerate(obj.color)]))
        lines.append(_call("glFrontFace", info(Object, "front_face").gl_choice(obj.front_face)))
        own_state, scene_state = object_state.calls(self.scene, obj)  # the object's own GL state, then the scene's
        lines += [_call(*c) for c in own_state]
        if object_state.own_per_pixel(self.scene, obj):  # its own shading = "per-pixel", drawn smooth
            lines.append(_comment(_PER_PIXEL_COMMENT.replace("in the scene", f"in {base}", 1)))
        if obj.shape == "triangles":
            d, body = self._triangles(i, obj)
            decls += d
            lines += body
        elif obj.shape == "lines":
            lines += self._lines(i, obj)
        elif obj.shape == "obj":
            d, body = self._obj(i, obj)
            decls += d
            lines += body
        elif is_quadric(obj):  # GLU's (tutor.codegen.quadrics)
            d, body = quadric_lines(self, i, obj)
            decls += d
            lines += body
        else:
            args = []
            for name, value in obj.args:
                fld = f"{base}.{name}"
                args.append(_i(value, fld) if isinstance(value, int) and not isinstance(value, bool) else _d(value, fld))
            lines.append(_call(f"glut{'Wire' if obj.wire else 'Solid'}{_GLUT_NAME[obj.shape]}", *args))
        if obj.front_face == "cw":
            lines.append(_call("glFrontFace", "GL_CCW"))
        lines += [_call(*c) for c in scene_state]
        lines.append(_call("glPopMatrix"))
        return decls, lines

    def _triangles(self, i: int, obj: Object) -> tuple[list, list]:
        from .. import geometry  # the face-normal rule of tutor.geometry.triangles

        base = f"objects[{i}]"
        mesh = geometry.triangles(obj.vertices, obj.normals, obj.colors)
        n = len(obj.vertices)
        given_normals = obj.normals is not None
        if given_normals:
            normals, nbase = obj.normals, f"{base}.normals"
        else:
            normals, nbase = [tuple(float(x) for x in row) for row in np.asarray(mesh.normals)], None
        colors = obj.colors
        if n <= TRIANGLE_ARRAY_THRESHOLD:
            lines = [_call("glBegin", "GL_TRIANGLES")]
            for k in range(n):
                nf = [None] * 3 if nbase is None else [f"{nbase}[{k}][{c}]" for c in range(3)]
                lines.append(_call("glNormal3f", *[_f(v, f) for v, f in zip(normals[k], nf)]) + ([] if given_normals else [_t("   /* face normal */")]))
                if colors is not None:
                    lines.append(_call("glColor4f", *[_f(v, f"{base}.colors[{k}][{c}]") for c, v in enumerate(colors[k])]))
                lines.append(_call("glVertex3f", *[_f(v, f"{base}.vertices[{k}][{c}]") for c, v in enumerate(obj.vertices[k])]))
            lines.append(_call("glEnd"))
            return [], lines
        p = self.names.prefix(f"obj{i}", ("vertices", "normals", "colors"))

        def table(name: str, rows, width: int, fbase: str | None) -> list:
            out = [[_t(f"GLfloat {p}_{name}[{n}][{width}] = {{")]]
            for k, row in enumerate(rows):
                nums = [_f(v, None if fbase is None else f"{fbase}[{k}][{c}]") for c, v in enumerate(row)]
                out.append([_t("    { ")] + _join(nums) + [_t(" },")])
            out.append([_t("};")])
            return out

        decls = [_comment(f"objects[{i}]: {n} vertices" + ("" if given_normals else "; normals: the face normal of each triangle"))]
        decls += table("vertices", obj.vertices, 3, f"{base}.vertices")
        decls += table("normals", normals, 3, nbase)
        if colors is not None:
            decls += table("colors", colors, 4, f"{base}.colors")
        body = [
            [_t("{")],
            [_t("    int k;")],
            [_t("    glBegin(GL_TRIANGLES);")],
            [_t(f"    for (k = 0; k < {n}; k++) {{")],
            [_t(f"        glNormal3fv({p}_normals[k]);")],
        ]
        if colors is not None:
            body.append([_t(f"        glColor4fv({p}_colors[k]);")])
        body += [[_t(f"        glVertex3fv({p}_vertices[k]);")], [_t("    }")], [_t("    glEnd();")], [_t("}")]]
        return decls, body

    def _lines(self, i: int, obj: Object) -> list:
        """A lines object as glBegin(GL_LINES): each vertex's normal (none given: GL's initial
        (0, 0, 1), set once), color where it has its own, and position."""
        base = f"objects[{i}]"
        out = [] if obj.normals is not None else [_call("glNormal3f", "0.0f", "0.0f", "1.0f")]
        out.append(_call("glBegin", "GL_LINES"))
        for k, v in enumerate(obj.vertices):
            if obj.normals is not None:
                out.append(_call("glNormal3f", *[_f(x, f"{base}.normals[{k}][{c}]") for c, x in enumerate(obj.normals[k])]))
            if obj.colors is not None:
                out.append(_call("glColor4f", *[_f(x, f"{base}.colors[{k}][{c}]") for c, x in enumerate(obj.colors[k])]))
            out.append(_call("glVertex3f", *[_f(x, f"{base}.vertices[{k}][{c}]") for c, x in enumerate(v)]))
        out.append(_call("glEnd"))
        return out

    def _obj(self, i: int, obj: Object) -> tuple[list, list]:
        """An OBJ model as static arrays (the corners as glm prepares them, shared where
        position and normal agree) and one glBegin/glEnd per material group, so the
        program needs no file beside it."""
        from .. import geometry

        model = geometry.object_model(obj)
        mesh = model.mesh
        rows = np.hstack([mesh.positions, mesh.normals])
        table, index = np.unique(rows, axis=0, return_inverse=True)
        index = index.reshape(-1)
        p = self.names.prefix(f"obj{i}", ("vertices", "normals", "index"))
        a = obj.arg_dict
        name = os.path.basename(str(a["path"]))
        decls = [_comment(f"objects[{i}]: {name}, {mesh.triangle_count} triangles, {len(table)} vertices, read as "
                          f"glm reads it (normals {a['normals']}, smoothing angle {fmt_number(a['smoothing_angle'])}, "
                          f"unitize {'on' if a['unitize'] else 'off'}, materials {a['materials']})")]
        for label, cols in (("vertices", slice(0, 3)), ("normals", slice(3, 6))):
            decls.append([_t(f"static const GLfloat {p}_{label}[{len(table)}][3] = {{")])
            decls += [[_t("    { " + ", ".join(cfmt.c_float(x) for x in row[cols]) + " },")] for row in table]
            decls.append([_t("};")])
        decls.append([_t(f"static const unsigned int {p}_index[{len(index)}] = {{")])
        decls += [[_t("    " + ", ".join(str(int(k)) for k in index[j:j + 16]) + ",")] for j in range(0, len(index), 16)]
        decls.append([_t("};")])
        body = [[_t("{")], [_t("    int k;")]]
        for n, g in enumerate(model.groups):
            if g.material is not None or n > 0:  # a group after another sets its material again
                body.append([_t("    ")] + _comment(f"usemtl {g.name}: {g.count} triangles" if g.name else
                                                   f"no usemtl: {g.count} triangles, the object's material"))
                body += [[_t("    ")] + line for line in self._obj_group_material(p, n, g, i, decls)]
            first, last = 3 * g.first, 3 * (g.first + g.count)
            body += [[_t("    glBegin(GL_TRIANGLES);")],
                     [_t(f"    for (k = {first}; k < {last}; k++) {{")],
                     [_t(f"        glNormal3fv({p}_normals[{p}_index[k]]);")],
                     [_t(f"        glVertex3fv({p}_vertices[{p}_index[k]]);")],
                     [_t("    }")], [_t("    glEnd();")]]
        body.append([_t("}")])
        return decls, body

    def _obj_group_material(self, p: str, n: int, g, i: int, decls: list) -> list:
        """The glMaterialfv calls of one OBJ group (glmDraw: GL_FRONT_AND_BACK), declaring its arrays."""
        if g.material is None:
            return self.object_material_calls(i)
        q = self.names.prefix(f"{p}_mtl{n}", tuple(param for param, _ in _MAT_PARAMS))
        for param, _ in _MAT_PARAMS:
            value = getattr(g.material, param)
            if isinstance(value, tuple):
                decls.append(_array("GLfloat", f"{q}_{param}", value, None))
            else:  # a number: an array of one, as the redbook writes GL_SHININESS
                decls.append([_t(f"GLfloat {q}_{param}[] = {{ "), _f(value, None), _t(" };")])
        return [_call("glMaterialfv", "GL_FRONT_AND_BACK", gl, f"{q}_{param}") for param, gl in _MAT_PARAMS]

    # -- init() state ---------------------------------------------------------------------
    def state_lines(self) -> list:
        s = self.scene.state
        lines = [
            _call("glClearColor", *[_f(v, f"clear_color[{k}]") for k, v in enumerate(self.scene.clear_color)]),
            _call("glShadeModel", info(State, "shading").gl_choice(s.shading)),
        ]
        if s.shading == "per-pixel":
            lines.append(
                _comment(_PER_PIXEL_COMMENT)
            )
        if s.specular_model == "phong":
            lines.append(
                _comment(
                    'specular_model = "phong" in the scene: the lecture\'s (V.R)^n is a teaching option; '
                    "OpenGL computes Blinn's (N.H)^shininess, and so does this program"
                )
            )
        lines += [_enable(gl, getattr(s, name)) for name, gl in _ENABLES]
        cull = info(State, "cull_face")
        if s.cull_face == "none":
            lines.append(_enable(cull.gl, False))
        else:
            lines.append(_call("glCullFace", cull.gl_choice(s.cull_face)))
            lines.append(_enable(cull.gl, True))
        if s.color_material is None:
            lines.append(_enable("GL_COLOR_MATERIAL", False))
        else:
            cm = s.color_material
            lines.append(_call("glColorMaterial", info(ColorMaterial, "face").gl_choice(cm.face),
                               info(ColorMaterial, "mode").gl_choice(cm.mode)))
            lines.append(_enable("GL_COLOR_MATERIAL", True))
        lines += [_plain_call(name, args) for name, args in fog_and_depth_calls(self.scene)]
        return lines


# -- assembly ---------------------------------------------------------------------------


def _emit(out: list[Span], lines: list, indent: str = "") -> None:
    for line in lines:
        if indent:
            out.append(_t(indent))
        out.extend(line)
        out.append(_t("\n"))


def _merge(spans: list[Span]) -> list[Span]:
    """Adjacent plain-text spans joined into one."""
    out: list[Span] = []
    run: list[str] = []  # the plain text since the last number, joined once
    for s in spans:
        if s.field is None:
            run.append(s.text)
        else:
            text = "".join(run)
            if text:
                out.append(Span(text, None))
            run = []
            if s.text:
                out.append(s)
    text = "".join(run)
    if text:
        out.append(Span(text, None))
    return out


def snippet_spans(scene: Scene) -> list[Span]:
    """What the command panel shows: light model, lights, projection, view, materials."""
    g = _Gen(scene)
    out: list[Span] = []
    sections = [g.light_model_section()] + g.light_sections()
    for sec in sections:
        _emit(out, [_comment(sec.heading)] + sec.decls + sec.calls)
        out.append(_t("\n"))
    _emit(out, [_comment("reshape(w, h): the projection")] + g.projection_lines())
    out.append(_t("\n"))
    clip = g.clip_decls()
    _emit(out, [_comment("display(): the viewing transform and the light positions")] + clip + g.view_lines())
    for sec in g.material_sections():
        out.append(_t("\n"))
        _emit(out, [_comment(sec.heading)] + sec.decls + sec.calls)
    return _merge(out)


def snippet_text(scene: Scene) -> str:
    return "".join(s.text for s in snippet_spans(scene))


def _about(scene: Scene) -> list:
    """The comment lines of the program's top that say what the scene is: its title and notes."""
    title = cfmt.comment_lines(scene.title) if scene.title else ["(untitled scene)"]
    lines = [[_t((" * " + t).rstrip())] for t in title]
    if scene.notes:
        lines.append([_t(" *")])
        lines += [[_t((" * " + t).rstrip())] for t in cfmt.comment_lines(scene.notes)]
    return lines


_PER_PIXEL_COMMENT = ('shading = "per-pixel" in the scene: GL 1.x cannot light per pixel (Phong shading); '
                      "this program lights per vertex (Gouraud), the per-vertex equivalent")
_PER_PIXEL_NOTE = (
    " *",
    ' * The scene asks for per-pixel lighting (shading = "per-pixel"), which OpenGL 1.x cannot do:',
    " * this program lights per vertex instead (the fixed-function equivalent).",
)
_PHONG_NOTE = (
    " *",
    ' * The scene shows the lecture\'s Phong highlight (specular_model = "phong"), (V.R)^n,',
    " * a teaching option: OpenGL computes Blinn's (N.H)^shininess, and so does this program.",
)
_FREEGLUT_NOTE = (
    " * This scene draws a shape only freeglut has (glutSolidCylinder, glutSolidRhombicDodecahedron):",
    " * macOS's own GLUT lacks it; there, build with Homebrew's freeglut (brew install freeglut):",
    " *     clang -std=c99 -Wall -Wextra scene.c -o scene -I$(brew --prefix)/include -L$(brew --prefix)/lib -lglut -lGL",
)
# Apple's GLUT is <GLUT/glut.h>; macOS marks its OpenGL deprecated (it works), and
# GL_SILENCE_DEPRECATION keeps clang from saying so at every call. freeglut's header
# includes <windows.h> itself under _WIN32 (lean, no min/max), so no #include of it is needed.
_GLUT_INCLUDE = (
    "#if defined(__APPLE__)",
    "#define GL_SILENCE_DEPRECATION  /* macOS calls OpenGL deprecated: it works, and clang need not say so */",
    "#include <GLUT/glut.h>",
    "#else",
    "#include <GL/glut.h>",
    "#endif",
)
_FREEGLUT_INCLUDE = (
    "#if defined(__APPLE__)",
    "#define GL_SILENCE_DEPRECATION  /* macOS calls OpenGL deprecated: it works, and clang need not say so */",
    "#endif",
    "#include <GL/freeglut.h>   /* glutSolidCylinder, glutSolidRhombicDodecahedron */",
)


@cache
def skeleton() -> tuple[tuple[str, bool], ...]:
    """tutor/codegen/skeleton.c cut at its holes: (text, False) pieces and (NAME, True) holes.

    A hole is ``@NAME@``, alone on its line (filled with whole lines, or dropped with its line
    when empty) or inside one (filled with a piece of a line)."""
    text = (Path(__file__).resolve().parent / "skeleton.c").read_text(encoding="utf-8")
    pieces = []
    for k, part in enumerate(_HOLE.split(text)):
        if k % 2:
            pieces.append((part.strip().strip("@"), True))
        elif part:
            pieces.append((part, False))
    return tuple(pieces)


_HOLE = re.compile(r"(^@[A-Z_]+@\n|@[A-Z_]+@)", re.M)


def _fill(holes: dict[str, list[Span]]) -> list[Span]:
    """The skeleton with each hole replaced by its spans; a hole the skeleton has and ``holes``
    lacks (or the other way round) is a KeyError."""
    out: list[Span] = []
    names = set()
    for text, is_hole in skeleton():
        if is_hole:
            names.add(text)
            out.extend(holes[text])
        else:
            out.append(_t(text))
    if names != set(holes):
        raise KeyError(f"skeleton.c holes {sorted(names)} != filled {sorted(holes)}")
    return out


def _lines_text(lines) -> list[Span]:
    return [_t(line + "\n") for line in lines]


def program_spans(scene: Scene) -> list[Span]:
    """The whole GLUT program, as spans (numbers keep their fields): tutor/codegen/skeleton.c
    with its holes filled."""
    problem = export_problem(scene)
    if problem is not None:
        raise ExportError(problem)
    g = _Gen(scene)
    holes: dict[str, list[Span]] = {}
    about: list[Span] = []
    _emit(about, _about(scene))
    holes["ABOUT"] = about
    freeglut = any(o.shape in _FREEGLUT_ONLY for o in scene.objects)
    holes["FREEGLUT_NOTE"] = _lines_text(_FREEGLUT_NOTE if freeglut else ())
    holes["SHADING_NOTE"] = _lines_text((_PER_PIXEL_NOTE if scene.state.shading == "per-pixel" else ())
                                        + (_PHONG_NOTE if scene.state.specular_model == "phong" else ()))
    holes["GLUT_INCLUDE"] = _lines_text(_FREEGLUT_INCLUDE if freeglut else _GLUT_INCLUDE)
    w, h = scene.size
    holes["WIDTH"], holes["HEIGHT"] = [_t(str(int(w)))], [_t(str(int(h)))]
    holes["TITLE"] = [_t(cfmt.string_literal(scene.title or "scene"))]

    # file scope: every array the state-setting code uses (the command panel's lines)
    out: list[Span] = []
    lm = g.light_model_section()
    lights = g.light_sections()
    mats = g.material_sections()
    for sec in [lm] + lights:
        _emit(out, [_comment(sec.heading)] + sec.decls)
        out.append(_t("\n"))
    for sec in mats:
        if sec.decls:
            _emit(out, sec.decls)
            out.append(_t("\n"))
    clip = g.clip_decls()
    if clip:
        _emit(out, [_comment("clip planes: a x + b y + c z + d >= 0 is kept, in world coordinates")] + clip)
        out.append(_t("\n"))
    object_blocks = [g.object_lines(i, obj) for i, obj in enumerate(scene.objects)]
    for decls, _ in object_blocks:
        if decls:
            _emit(out, decls)
            out.append(_t("\n"))
    holes["GLOBALS"] = out

    # init(): the state, then the light model and each light
    out = []
    _emit(out, g.state_lines(), "    ")
    out.append(_t("\n"))
    for k, sec in enumerate([lm] + lights):
        if k:
            out.append(_t("\n"))
        _emit(out, [_comment(sec.heading)] + sec.calls, "    ")
    holes["INIT"] = out

    out = []  # reshape(): the projection
    _emit(out, g.projection_lines(), "    ")
    holes["PROJECTION"] = out

    out = []  # display(): the viewing transform, then each object
    _emit(out, g.view_lines(), "    ")
    for _, lines in object_blocks:
        out.append(_t("\n"))
        _emit(out, lines, "    ")
    holes["DISPLAY"] = out

    holes["MATH_INCLUDE"] = []
    text_so_far = "".join(s.text for s in _fill(holes))
    if cfmt.needs_math_h(text_so_far):
        holes["MATH_INCLUDE"] = _lines_text(["#include <math.h>   /* INFINITY: a number beyond the float32 range */"])
    return _merge(_fill(holes))


#: The OBJ models' triangles one program holds as static arrays, all models together.  249,218 took
#: 4.7 s and 208 MB for `tutor export-c` on the project's 2-core machine and wrote 13.8 MB of C, which
#: gcc -Wall -Wextra builds cleanly in 3.6 s; 741,762 took 15.9 s and 556 MB (over a command's 10 s /
#: 500 MB budget) and wrote 41 MB.
MAX_EXPORT_OBJ_TRIANGLES = 250_000


class ExportError(ValueError):
    """A scene that export-c does not write as a program; the message is one line: what, and the limit."""


def export_problem(scene: Scene) -> str | None:
    """Why ``scene`` cannot be written as a whole program, or None (the models counted from their
    files, streamed, before any is read)."""
    from ..scene import budget

    models = [(i, budget.object_triangles(o)) for i, o in enumerate(scene.objects) if o.shape == "obj"]
    total = sum(n for _, n in models)
    if total <= MAX_EXPORT_OBJ_TRIANGLES:
        return None
    named = ", ".join(f"objects[{i}] ({os.path.basename(str(scene.objects[i].arg_dict['path']))}) {n:,}"
                      for i, n in sorted(models, key=lambda c: -c[1])[:3])
    return (f"the OBJ models hold {total:,} triangles ({named}); a program holds at most "
            f"{MAX_EXPORT_OBJ_TRIANGLES:,} as C arrays (about 14 MB of C); --snippet writes the state alone")


def program_text(scene: Scene) -> str:
    return "".join(s.text for s in program_spans(scene))
