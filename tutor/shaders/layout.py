"""The per-object uniform array ``u_object``: its layout, declared once.

Everything that changes from object to object travels in ONE ``vec4`` array,
written with one call per object.  :data:`OBJECT_FIELDS` says, in order, what
lies in it; from it come the array's length (:func:`object_slots`), the GLSL
declaration with one ``#define`` per field (:func:`glsl_declaration`, put in
front of uniforms.glsl by :func:`tutor.shaders.variants.sources`) and where
tutor/render/uniforms.py writes each value (:func:`object_layout`).

No GL and no numpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from types import MappingProxyType


@dataclass(frozen=True)
class Field:
    """One value in ``u_object``.

    ``kind``: "mat4" (4 slots, the columns), "mat3" (3 slots, the columns in
    .xyz), "vec4" (1 slot) or "float" (1 component; consecutive floats share a
    slot).  ``count``: how many, for a float or vec4 field indexed in GLSL
    (``u_color`` has 1; the per-face ``u_shininess(f)`` has 2; 4 floats at
    most); ``per_light``: ``count`` times NUM_LIGHTS (the products, front face
    at [i], back at [NUM_LIGHTS + i]); ``lit``: present only in programs with
    lighting on.
    """

    name: str
    kind: str
    count: int = 1
    per_light: bool = False
    lit: bool = False
    index: str = ""  # the GLSL macro's argument name when indexed ("f" or "j")
    comment: str = ""


_WIDTH = {"mat4": 4, "mat3": 3, "vec4": 1}

#: u_object, in order.  u_mvp comes first: it depends on the view, so the
#: renderer puts it in front of the rest (which is cached per object).
OBJECT_FIELDS: tuple[Field, ...] = (
    Field("u_mvp", "mat4", comment="projection * modelview"),
    Field("u_modelview", "mat4"),
    Field("u_normal_matrix", "mat3", comment="transpose(inverse(3 x 3))"),
    Field("u_rescale", "float", comment="GL_RESCALE_NORMAL factor (1.0 when off)"),
    Field("u_shininess", "float", 2, lit=True, index="f"),
    Field("u_color", "vec4", comment="glColor (when the mesh has no per-vertex colors)"),
    Field("u_scene_color", "vec4", 2, lit=True, index="f",
          comment="e_cm + a_cm * a_cs (terms not tracked by color material)"),
    Field("u_mat_ambient", "vec4", 2, lit=True, index="f"),
    Field("u_mat_diffuse", "vec4", 2, lit=True, index="f"),
    Field("u_mat_specular", "vec4", 2, lit=True, index="f"),
    Field("u_mat_emission", "vec4", 2, lit=True, index="f"),
    Field("u_ambient_product", "vec4", 2, per_light=True, lit=True, index="j", comment="a_cm * a_cl"),
    Field("u_diffuse_product", "vec4", 2, per_light=True, lit=True, index="j", comment="d_cm * d_cl"),
    Field("u_specular_product", "vec4", 2, per_light=True, lit=True, index="j", comment="s_cm * s_cl"),
)


@dataclass(frozen=True)
class Place:
    """Where one field lies: from slot ``slot``, component ``component`` (floats),
    ``count`` values of ``kind``."""

    slot: int
    component: int
    kind: str
    count: int
    index: str


def _fields(num_lights: int | None) -> list[tuple[Field, int]]:
    """The fields present (lit ones only when ``num_lights`` is not None) and their counts."""
    lit = num_lights is not None
    n = max(num_lights or 0, 1)
    return [(f, f.count * n if f.per_light else f.count) for f in OBJECT_FIELDS if lit or not f.lit]


@cache
def object_layout(num_lights: int | None) -> Mapping[str, Place]:
    """Each field's place in ``u_object`` for a program with ``num_lights`` enabled
    lights (None: lighting off, so no lit field; 0 lights lit: slots for one)."""
    out: dict[str, Place] = {}
    slot, comp = 0, 0  # the next free position
    for f, count in _fields(num_lights):
        if f.kind == "float":
            if comp + count > 4:
                slot, comp = slot + 1, 0
            out[f.name] = Place(slot, comp, f.kind, count, f.index)
            comp += count
            continue
        if comp:
            slot, comp = slot + 1, 0
        out[f.name] = Place(slot, 0, f.kind, count, f.index)
        slot += _WIDTH[f.kind] * count
    return MappingProxyType(out)  # cached: read-only


@cache
def object_slots(num_lights: int | None) -> int:
    """Length of the ``u_object`` vec4 array (``num_lights``: as for :func:`object_layout`)."""
    return max(p.slot + (1 if p.kind == "float" else _WIDTH[p.kind] * p.count)
               for p in object_layout(num_lights).values())


def _expression(p: Place) -> str:
    """The GLSL expression of one field (indexed by ``p.index`` when it has one)."""
    if p.kind == "mat4":
        return "mat4(" + ", ".join(f"u_object[{p.slot + k}]" for k in range(4)) + ")"
    if p.kind == "mat3":
        return "mat3(" + ", ".join(f"u_object[{p.slot + k}].xyz" for k in range(3)) + ")"
    if p.kind == "float":
        return f"u_object[{p.slot}][{p.component} + ({p.index})]" if p.index else f"u_object[{p.slot}][{p.component}]"
    return f"u_object[{p.slot} + ({p.index})]" if p.index else f"u_object[{p.slot}]"


@cache
def glsl_declaration(num_lights: int | None) -> str:
    """``uniform vec4 u_object[N];`` and one ``#define`` per field, e.g.
    ``#define u_shininess(f) u_object[11][1 + (f)]``."""
    layout = object_layout(num_lights)
    lines = [f"uniform vec4 u_object[{object_slots(num_lights)}];"]
    comments = {f.name: f.comment for f in OBJECT_FIELDS}
    for name, p in layout.items():
        head = f"#define {name}({p.index})" if p.index else f"#define {name}"
        note = f"  // {comments[name]}" if comments[name] else ""
        lines.append(f"{head} {_expression(p)}{note}")
    return "\n".join(lines) + "\n"
