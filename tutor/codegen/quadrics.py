"""export-c's lines for GLU's quadrics: one GLUquadric, made once, and GLU's own calls.

The program declares ``static GLUquadric *quadric`` (made by gluNewQuadric at the
first object that draws with it), sets the quadric's normals and orientation before
each call, and calls gluSphere / gluCylinder / gluDisk / gluPartialDisk with the
scene's numbers.  Where GLU leaves vertices on the current normal (GLU_NONE, and a
sphere's poles with GLU_FLAT) the program first sets GL's initial normal (0, 0, 1),
the one the tutor draws with (tutor.geometry.glu).
"""
from __future__ import annotations

from ..scene.model import SHAPE_ARG_INFO, Object
from ..scene.quadrics import GLU_CALLS, GLU_SHAPE_ARGS
from . import cfmt

_STATE = ("quadric_normals", "orientation")


def is_quadric(obj: Object) -> bool:
    return obj.shape in GLU_SHAPE_ARGS


def quadric_lines(gen, i: int, obj: Object) -> tuple[list, list]:
    """(global declarations, display() lines) of the quadric object ``i``; ``gen`` is emit's _Gen."""
    from .emit import Span  # emit imports this module

    def _t(text: str) -> Span:
        return Span(text, None)

    def _call(fn: str, *args) -> list:
        out = [_t(f"{fn}(")]
        for k, a in enumerate(args):
            out += ([_t(", ")] if k else []) + [a if isinstance(a, Span) else _t(a)]
        return out + [_t(");")]

    decls: list = []
    name = getattr(gen, "quadric_name", None)
    if name is None:
        name = gen.names.prefix("quadric", ())
        gen.quadric_name = name
        decls.append([_t(f"static GLUquadric *{name} = NULL;  /* GLU's quadric: made once, in display() */")])
    base = f"objects[{i}]"
    lines: list = [[_t(f"if ({name} == NULL)")], [_t(f"    {name} = gluNewQuadric();")]]
    normals, orientation = obj.arg("quadric_normals"), obj.arg("orientation")
    lines.append(_call("gluQuadricNormals", name, SHAPE_ARG_INFO["quadric_normals"].gl_choice(normals)))
    lines.append(_call("gluQuadricOrientation", name, SHAPE_ARG_INFO["orientation"].gl_choice(orientation)))
    if normals == "none" or (normals == "flat" and obj.shape == "glu_sphere"):
        lines.append(_call("glNormal3f", "0.0f", "0.0f", "1.0f") + [_t("  /* GL's initial normal */")])
    args = [name]
    for arg, value in obj.args:
        if arg in _STATE:
            continue
        fld = f"{base}.{arg}"
        is_int = isinstance(value, int) and not isinstance(value, bool)
        args.append(Span(cfmt.c_int(value) if is_int else cfmt.c_double(value), fld))
    style = obj.draw_style if obj.draw_style not in (None, "fill") else None
    if style is not None:  # gluQuadricDrawStyle, then GLU_FILL again for the objects after it
        lines.append(_call("gluQuadricDrawStyle", name, Span(Object.__dataclass_fields__["draw_style"]
                                                            .metadata["gl"].gl_choice(style), f"{base}.draw_style")))
    lines.append(_call(GLU_CALLS[obj.shape], *args))
    if style is not None:
        lines.append(_call("gluQuadricDrawStyle", name, "GLU_FILL"))
    return decls, lines
