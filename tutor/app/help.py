"""What each number in the command panel means, its OpenGL default, its range and how it drags.

Plain text, no imgui.  Every fact comes from the field's one description
(``tutor.scene.fields``, declared in ``tutor.scene.model``); this module only
finds the description of a field path and words it, in the window's language
(``tutor.i18n``: the descriptions' texts are marked for the catalog there).
"""

from __future__ import annotations

import functools
import re

from ..i18n import N_, _
from ..scene import fields
from ..scene.numtext import parse_int
from ..scene.model import SHAPE_ARG_INFO, Scene, Transform, default_light_color

_COMPONENT = (N_("red"), N_("green"), N_("blue"), N_("alpha"))
_XYZW = ("x", "y", "z", "w")
# Paths that no described field holds: a triangle list's numbers and the transform steps.
_OTHER_HELP = {
    "vertices": (N_("glVertex3f: one corner of a triangle, in object coordinates."), N_("(the program's)")),
    "normals": (N_("glNormal3f: the normal given with the vertex (used as is; GL_NORMALIZE rescales it)."),
                N_("(the program's)")),
    "colors": (N_("glColor4f: the color given with the vertex."), N_("(the program's)")),
    "values": (N_("glTranslatef(x, y, z), glRotatef(angle, x, y, z) or glScalef(x, y, z): applied to the "
                  "modelview matrix before the object is drawn."), N_("(the program's)")),
}


@functools.lru_cache(maxsize=4096)
def describe(path: str) -> tuple[fields.FieldInfo | None, object, int | None]:
    """(the field's description or None, its GL default, the component index) for a path."""
    try:
        cls, name, info, comp = fields.resolve(Scene, path, SHAPE_ARG_INFO)
    except KeyError:
        return None, None, None
    default = None
    if info is not None and cls is not Transform and name not in SHAPE_ARG_INFO:
        default = fields.default_of(cls, name)
    return info, default, comp


def _value_text(value) -> str:
    if isinstance(value, bool):
        return "GL_TRUE" if value else "GL_FALSE"
    if isinstance(value, (int, float)):
        return fields.fmt_number(value)
    if isinstance(value, tuple):
        return "(" + ", ".join(_value_text(v) for v in value) + ")"
    return str(value)


def _light_id(path: str) -> int | None:
    m = re.match(r"^lights\[(\d+)\]", path)
    return parse_int(m.group(1)) if m else None


def default_text(info: fields.FieldInfo, default, comp: int | None = None) -> str:
    """The GL default as the help shows it."""
    if info.no_default:
        return _(info.no_default)
    if info.per_light_default:
        return _("{white} for GL_LIGHT0, {black} for the others").format(
            white=_value_text(default_light_color(0)), black=_value_text(default_light_color(1)))
    text = _value_text(default)
    return f"{text} ({_(info.default_note)})" if info.default_note else text


def help_text(path: str) -> tuple[str, str]:
    """(what this field means, its GL default) for a field path; ("", "") if unknown."""
    info, default, comp = describe(path)
    if info is None:
        leaf = re.sub(r"(\[\d+\])+$", "", path.rsplit(".", 1)[-1])
        what, default_note = _OTHER_HELP.get(leaf, ("", ""))
        return _(what), _(default_note)
    for index, what, default_note in info.component_help:
        if comp == index:
            return _(what), _(default_note)
    what = _(info.help)
    if info.range is not None:
        what += " " + _("Range: {range}.").format(range=_(info.range.describe()))
    return what, default_text(info, default, comp)


def component_name(path: str) -> str:
    """'red' for a color's [0], 'x' for a position's [0], '' otherwise."""
    info, _, comp = describe(path)
    if info is None or comp is None or comp > 3:
        return ""
    return _COMPONENT[comp] if info.kind == "color" else _XYZW[comp] if info.kind in ("vec3", "vec4") else ""


def drag_rule(path: str) -> fields.Drag:
    """How a press-and-drag moves the number at ``path`` (its description's :meth:`~fields.FieldInfo.drag`)."""
    info, _, comp = describe(path)
    if info is None:
        return fields.Drag(0.02)
    return info.drag(comp)


def drag_speed(path: str) -> float:
    """How much one pixel of drag changes the value."""
    return drag_rule(path).speed


def value_range(path: str) -> tuple[float, float]:
    """The drag's soft range, (0, 0) for none (typing can still give any value; validation decides)."""
    info, _, _ = describe(path)
    if info is None or info.range is None:
        return 0.0, 0.0
    return info.range.soft_bounds()


def display_format(path: str) -> str:
    """The printf format an editor shows the field's value with."""
    info, _, _ = describe(path)
    return info.fmt if info is not None else "%.3f"
