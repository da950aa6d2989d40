"""From the GL state a program left (``gl.GL``) to a scene.

The scene holds one camera, one set of lights and GL state, and objects with
their transforms, materials and colors; a program's GL state at its first
draw gives the camera, lights and state, and each draw gives an object, with
the GL state it was drawn under where an object can hold its own
(tutor.cimport.object_state: lighting, the lights on, shading, culling).  The
viewing transform is the ``gluLookAt`` that starts the first object's
modelview matrix (none: the identity).  Every value the program wrote comes
back as written; a light or clip plane set under a matrix the scene has no
place for is multiplied out into the scene's world frame.
"""

from __future__ import annotations

import dataclasses
import math
import re

import numpy as np

from ..scene import presets
from ..scene.fields import described
from ..scene.model import (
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
from . import matrices, object_state
from .gl import ENUMS, GL, Draw, Frame
from .values import F32, f32

_DEFAULT_BOX = Camera().ortho_box()
_IDENTITY_BOX = (-1.0, 1.0, -1.0, 1.0, 1.0, -1.0)  # glOrtho with this box is the identity
_INLINE = re.compile(r"(back_)?mat\d*")
#: The tutor's own export says so in its header when the scene is per-pixel (GL 1.x draws it smooth).
PER_PIXEL_MARK = 'The scene asks for per-pixel lighting (shading = "per-pixel"), which OpenGL 1.x cannot do:'


def num(x):
    """A number for the scene: a C float as the shortest decimal that is that float (``0.1f`` -> 0.1)."""
    if isinstance(x, F32):
        return float(str(np.float32(x)))  # own text: numpy's shortest decimal of a float32
    return float(x)


def _nums(v) -> tuple:
    return tuple(num(x) for x in v)


#: ... and marks the normals it computed for a triangle list that had none.
FACE_NORMAL_MARKS = ("/* face normal */", "; normals: the face normal of each triangle */")


class View:
    """The viewing transform: the gluLookAt op that starts the modelview matrix, or none."""

    def __init__(self, op: tuple | None):
        self.op = op
        self.m = np.eye(4) if op is None else matrices.of_op(op)
        self.inverse = matrices.safe_inverse(self.m)

    def relative(self, frame: Frame) -> tuple[tuple, np.ndarray | None]:
        """(the ops after the view, the matrix from world to this frame); None when not a product."""
        if self.op is None:
            return frame.ops, frame.m
        if frame.ops[:1] == (self.op,):
            return frame.ops[1:], None if self.inverse is None else self.inverse @ frame.m
        return frame.ops, None if self.inverse is None else self.inverse @ frame.m


def build(gl: GL, program: str, source_text: str, warn) -> Scene:
    size = gl.window["size"] or (300, 300)
    draws = gl.draws
    if not draws:
        warn(0, "the display callback draws nothing the tutor models (no glutSolid*, no glBegin/glEnd triangles)")
    # the scene's one GL state is the first lit object's (a light's marker drawn unlit comes first in
    # movelight.c), else the first object's
    chosen = next((d for d in draws if _lit(d.world)), draws[0]) if draws else None
    world = chosen.world if chosen else gl.world_snapshot()
    world = object_state.scene_world(world, gl.world_snapshot())  # shading, culling, lights on: between draws
    first = draws[0].frame if draws else Frame()
    view = View(first.ops[0] if first.ops and first.ops[0][0] == "look_at" else None)
    materials: dict[str, Material] = {}
    face_marked = any(mark in source_text for mark in FACE_NORMAL_MARKS)
    scene_lights = object_state.union_lights(draws, world)  # every light on at some draw
    # each object's own lights are against the scene's lights on, the later draws' included: a light first
    # enabled after an object is drawn is not on for it (own_state)
    objects = tuple(_object(d, view, dict(world, lights=scene_lights), materials, face_marked, warn) for d in draws)
    _warn_changes(draws, world, warn)
    if world["viewport"] is not None and tuple(world["viewport"]) != (0, 0, *size):
        warn(0, f"glViewport{tuple(world['viewport'])} is not the whole {size[0]} x {size[1]} window; the scene "
                "draws into the whole window")
    shading = world["state"].get("shading", State().shading)
    if shading == "smooth" and PER_PIXEL_MARK in source_text:
        shading = "per-pixel"
    camera = _camera(world["projection"], view, size, warn)
    lights = tuple(_light(k, ls, view) for k, ls in sorted(scene_lights.items(), key=lambda kv: _order(gl, kv[0])))
    if view.op is None and camera.look_at is not None:  # the projection's gluLookAt: GL lit without it
        lights = tuple(dataclasses.replace(light, frame="eye") for light in lights)
    return Scene(
        title=gl.window["title"] or "",
        notes=f"Imported from {program.replace(chr(92), '/').rsplit('/', 1)[-1]} by tutor import-c.",
        size=size,
        clear_color=_nums(world["clear_color"]) if world["clear_color"] else Scene().clear_color,
        camera=camera,
        state=_state(world, view, gl.window["mode"], shading, warn),
        light_model=LightModel(**{k: _nums(v) if isinstance(v, tuple) else v for k, v in world["light_model"].items()}),
        lights=lights,
        materials=tuple(materials.items()),
        objects=objects,
        fog=gl.fog_fields(world),
    )


def _order(gl: GL, light_id: int) -> int:
    return list(gl.lights).index(light_id) if light_id in gl.lights else light_id


def _lit(world: dict) -> bool:
    return bool(world["state"].get("lighting", False))


def _warn_changes(draws: list[Draw], chosen: dict, warn) -> None:
    """One warning at the first object drawn under other GL state than the scene keeps, of the state an
    object cannot hold of its own (tutor.cimport.object_state: lighting, the lights on, shading and
    culling are each object's)."""
    for d in draws:
        w = d.world
        changed = [k for k in ("light_model", "cm", "clear_color", "fog") if w[k] != chosen[k]]
        if {k: v for k, v in w["state"].items() if k not in object_state.OWN_STATE_KEYS} != \
                {k: v for k, v in chosen["state"].items() if k not in object_state.OWN_STATE_KEYS}:
            changed.append("state")
        if w["enabled"] - set(object_state.OWN_ENABLES) != chosen["enabled"] - set(object_state.OWN_ENABLES) or \
                _lit(w) and _lights_key(w, chosen) != _lights_key(chosen, w):
            changed.append("lights or enables")
        if changed:
            warn(d.line, f"the GL state ({', '.join(changed)}) differs from the scene's (the first lit object's); "
                         "the scene keeps one such state for every object")
            return


def _lights_key(world: dict, other: dict):
    """The lights' parameters but whether they are on (each object says which are), of the lights
    ``other`` knows too."""
    return {k: ({f: v for f, v in ls.fields.items() if f != "enabled"}, ls.position_frame.ops, ls.spot_frame.ops)
            for k, ls in world["lights"].items() if k in other["lights"]}


# -- the camera ----------------------------------------------------------------------------


def _camera(projection: Frame, view: View, size, warn) -> Camera:
    look_at = None
    if view.op is not None:
        v = view.op[1]
        look_at = LookAt(eye=_nums(v[0:3]), center=_nums(v[3:6]), up=_nums(v[6:9]))
    ops = [op for op in projection.ops]
    kinds = [op[0] for op in ops]
    if "look_at" in kinds:
        warn(0, "gluLookAt on the GL_PROJECTION matrix: GL lights in eye space without it, so the lighting "
                "is not what the camera suggests; the scene moves it to the modelview matrix")
        if look_at is None:
            v = next(op for op in ops if op[0] == "look_at")[1]
            look_at = LookAt(eye=_nums(v[0:3]), center=_nums(v[3:6]), up=_nums(v[6:9]))
        ops = [op for op in ops if op[0] != "look_at"]
    if not ops:
        return Camera(look_at=look_at, ortho=_unwiden(_IDENTITY_BOX, size))
    if len(ops) > 1 or ops[0][0] not in ("ortho", "perspective", "frustum"):
        warn(0, "the projection is not one glOrtho, gluPerspective or glFrustum after glLoadIdentity; "
                "the scene keeps the first of them")
        ops = [op for op in ops if op[0] in ("ortho", "perspective", "frustum")][:1] or [("ortho", _DEFAULT_BOX)]
    kind, v = ops[0]
    w, h = size
    if kind == "ortho":
        box = _unwiden(v, size)
        return Camera(look_at=look_at, ortho=None if box == _DEFAULT_BOX else box)
    if kind == "frustum":
        left, right, bottom, top, near, far = v
        if left != -right or bottom != -top:
            warn(0, "glFrustum is not symmetric; the scene's gluPerspective keeps its height and depth")
        v = (math.degrees(2 * math.atan2((top - bottom) / 2, near)), (right - left) / (top - bottom), near, far)
    fovy, aspect, near, far = v
    if not math.isclose(aspect, w / h, rel_tol=1e-6):
        warn(0, f"the projection's aspect {aspect:g} is not the window's {w}/{h}; the scene uses the window's")
    return Camera(look_at=look_at, perspective=Perspective(fovy=num(fovy), near=num(near), far=num(far)))


def _unwiden(box, size) -> tuple[float, ...]:
    """The box the lecture's reshape() widens into ``box`` for this window (the scene keeps that one)."""
    left, right, bottom, top, near, far = (num(x) for x in box)
    w, h = size
    if w <= h:
        k = h / w
        return (left, right, bottom / k, top / k, near, far)
    k = w / h
    return (left / k, right / k, bottom, top, near, far)


# -- lights and state ------------------------------------------------------------------------


def _light(light_id: int, ls, view: View) -> Light:
    fields = dict(ls.fields)
    fields.setdefault("enabled", False)  # GL's lights start disabled
    # GL's default position and spot direction are in eye coordinates
    frame_name = "world" if ls.position_frame.ops or view.op is None else "eye"
    position = _in_frame(fields.get("position", Light().position), ls.position_frame, view, frame_name)
    if "spot_direction" in fields or fields.get("spot_cutoff", Light().spot_cutoff) != 180.0:
        d = tuple(fields.get("spot_direction", Light().spot_direction)) + (0.0,)
        fields["spot_direction"] = _in_frame(d, ls.spot_frame, view, frame_name)[:3]
    fields.update(id=light_id, frame=frame_name, position=position)
    return Light(**{k: _nums(v) if isinstance(v, tuple) else (num(v) if isinstance(v, float) else v)
                    for k, v in fields.items()})


def _in_frame(vec, frame: Frame, view: View, frame_name: str) -> tuple:
    """A vector GL transformed by ``frame``'s matrix, in the scene's ``frame_name`` frame
    (as written when the call's matrix is that frame's own)."""
    own = () if frame_name == "eye" or view.op is None else (view.op,)
    if frame.ops == own:
        return _nums(vec)
    eye = frame.m @ np.asarray(vec, dtype=float)
    if frame_name == "eye" or view.op is None or view.inverse is None:
        return tuple(float(x) for x in eye)
    return tuple(float(x) for x in view.inverse @ eye)


def _state(world: dict, view: View, mode, shading: str, warn) -> State:
    values = {k: v for k, v in world["state"].items() if k != "shading"}
    enabled = world["enabled"]
    if values.get("depth_test") and mode is not None and not mode & ENUMS["GLUT_DEPTH"]:
        warn(0, "GL_DEPTH_TEST is on but glutInitDisplayMode asks for no GLUT_DEPTH buffer: GL tests nothing")
        values["depth_test"] = False
    planes = []
    for k in range(6):
        if f"GL_CLIP_PLANE{k}" not in enabled:
            continue
        plane, frame = world["clip"].get(k, ((0.0, 0.0, 0.0, 0.0), Frame()))
        planes.append(_plane(plane, frame, view))
    return State(
        shading=shading,
        cull_face=world["cull_mode"] if "GL_CULL_FACE" in enabled else "none",
        color_material=ColorMaterial(**world["cm"]) if "GL_COLOR_MATERIAL" in enabled else None,
        clip_planes=tuple(planes),
        **values,
    )


def _plane(plane, frame: Frame, view: View) -> tuple:
    """A clip plane in the scene's world frame (GL keeps it as plane x inverse(modelview at the call))."""
    if frame.ops == (() if view.op is None else (view.op,)):
        return _nums(plane)
    inverse = matrices.safe_inverse(frame.m)
    eye = np.asarray(plane, dtype=float) @ (inverse if inverse is not None else np.eye(4))
    return tuple(float(x) for x in (eye @ view.m))


# -- objects -----------------------------------------------------------------------------------


def _object(d: Draw, view: View, world: dict, materials: dict, face_marked: bool, warn) -> Object:
    ops, rel = view.relative(d.frame)
    transform = _transforms(ops, rel, d, warn)
    two_side = world["light_model"].get("two_side", False)
    front = _material_ref(d, "front", materials)
    back = None
    if _back_separate(d, two_side):
        back = _material_ref(d, "back", materials)
    kw = dict(shape=d.shape, args=d.args, transform=transform, material=front, back_material=back,
              color=_nums(d.color), front_face=d.front_face, **object_state.own_state(d, world),
              **object_state.drawing(d, warn))
    if d.shape == "triangles":
        kw.update(_triangle_fields(d, face_marked))
    if d.shape == "lines":
        kw.update(_line_fields(d))
    return Object(**kw)


def _line_fields(d: Draw) -> dict:
    """vertices, normals and colors of a line list: normals None where every one is GL's initial
    normal (0, 0, 1); one color for all its vertices is the object's color."""
    vertices = tuple(_nums(v) for v in d.vertices)
    normals = tuple(_nums(n) for n in d.normals)
    colors = tuple(_nums(c) for c in d.colors)
    out = {"vertices": vertices, "normals": None if set(normals) == {(0.0, 0.0, 1.0)} else normals}
    if len(set(colors)) == 1:
        out["color"], out["colors"] = colors[0], None
    else:
        out["colors"] = colors
    return out


def _transforms(ops, rel, d: Draw, warn) -> tuple[Transform, ...]:
    if all(op[0] in ("translate", "rotate", "scale") for op in ops):
        return tuple(Transform(op[0], _nums(op[1])) for op in ops)
    if rel is None or not np.allclose(rel[3], (0, 0, 0, 1)):
        warn(d.line, "the modelview matrix here is not a translate/rotate/scale product; the object is left "
                     "untransformed")
        return ()
    return decompose(rel)


def decompose(m: np.ndarray) -> tuple[Transform, ...]:
    """An affine matrix as translate, rotate, scale, rotate (its singular value decomposition)."""
    u, s, vt = np.linalg.svd(m[:3, :3])
    if np.linalg.det(u) < 0:
        u[:, 2], s[2] = -u[:, 2], -s[2]
    if np.linalg.det(vt) < 0:
        vt[2], s[2] = -vt[2], -s[2]
    out = []
    if np.any(m[:3, 3] != 0):
        out.append(Transform("translate", tuple(float(x) for x in m[:3, 3])))
    out += [_rotation(u), Transform("scale", tuple(float(x) for x in s)), _rotation(vt)]
    return tuple(t for t in out if t is not None)


def _rotation(r: np.ndarray) -> Transform | None:
    angle = math.degrees(math.acos(max(-1.0, min(1.0, (np.trace(r) - 1) / 2))))
    if angle < 1e-9:
        return None
    axis = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    if np.linalg.norm(axis) < 1e-9:  # 180 degrees: the axis is an eigenvector of r
        w, v = np.linalg.eigh((r + r.T) / 2)
        axis = v[:, int(np.argmax(w))]
    return Transform("rotate", (angle,) + tuple(float(x) for x in axis / np.linalg.norm(axis)))


def _back_separate(d: Draw, two_side: bool) -> bool:
    if any(alone for _, alone in d.sources["back"].values()):
        return True
    return two_side and d.material["front"] != d.material["back"]


def _material_ref(d: Draw, face: str, materials: dict):
    values, sources = d.material[face], d.sources[face]
    mat = Material(**{k: (_nums(v) if isinstance(v, tuple) else num(v)) for k, v in values.items()})
    names = {name for name, _ in sources.values()}
    prefix = None
    if len(sources) == len(described(Material)) and all(
            n is not None and n.endswith("_" + field) for field, (n, _) in sources.items()):
        prefixes = {n[: -len(field) - 1] for field, (n, _) in sources.items()}
        prefix = prefixes.pop() if len(prefixes) == 1 else None
    default = _rounded(mat) == _rounded(Material())
    if not sources or (prefix == "default_mat" and default):
        return None if default else mat
    if prefix is None or _INLINE.fullmatch(prefix) or not names:
        return mat
    if prefix in presets.material_names() and mat == _rounded(presets.material(prefix)):
        return prefix
    if materials.setdefault(prefix, mat) == mat:
        return prefix
    return mat


def _rounded(m: Material) -> Material:
    """``m`` as GLfloat numbers, each the shortest decimal of its float32 (for comparing a program's
    material with a preset's or GL's default, however those hold their numbers)."""
    return Material(**{d.name: (tuple(num(f32(x)) for x in getattr(m, d.name)) if d.info.kind == "color"
                                else num(f32(getattr(m, d.name)))) for d in described(Material)})


def _triangle_fields(d: Draw, face_marked: bool) -> dict:
    """vertices, normals and colors of a triangle list: normals None where the tutor's export wrote
    the face normals of a list that had none; one color for all its vertices is the object's color."""
    vertices = tuple(_nums(v) for v in d.vertices)
    normals = tuple(_nums(n) for n in d.normals)
    colors = tuple(_nums(c) for c in d.colors)
    from .. import geometry  # here: a program without triangle lists loads no geometry

    face = geometry.triangles(vertices).normals
    face32 = tuple(tuple(num(f32(x)) for x in row) for row in np.asarray(face))
    out = {"vertices": vertices, "normals": None if face_marked and normals == face32 else normals}
    if len(set(colors)) == 1:  # one color for every vertex: the object's color
        out["color"], out["colors"] = colors[0], None
    else:
        out["colors"] = colors
    return out
