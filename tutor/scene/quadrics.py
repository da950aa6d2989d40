"""GLU's quadrics as scene shapes: their arguments, defaults, ranges and triangle counts.

``glu_sphere``, ``glu_cylinder``, ``glu_disk`` and ``glu_partial_disk`` take
GLU's arguments in GLU's order (the GLU 1.3 man pages' names, ``base`` and
``top`` of gluCylinder spelled ``base_radius`` and ``top_radius`` as in
Mesa's libGLU source, since GLUT's cone already has a ``base``), then the
quadric's state the drawing depends on: ``quadric_normals``
(gluQuadricNormals: smooth, flat, none) and ``orientation``
(gluQuadricOrientation: outside, inside).  GLU's draw styles other than
GLU_FILL and its texture coordinates are not modelled.

GLU's conditions on one argument (``src/libutil/quad.c``: slices >= 2,
stacks >= 1, loops >= 1, radii >= 0, a disk's outer radius > 0) are the
readers' ranges.  A disk's inner radius above its outer one is held, and
drawn as GLU draws it: not at all (:func:`nothing_drawn`).

This module imports nothing of the tutor but the field descriptions (the model imports it).
"""
from __future__ import annotations

from .fields import NON_NEGATIVE, POSITIVE, FieldInfo, N_, Range

#: Shape -> ordered (argument, default): GLU's arguments, then the quadric's normals and orientation.
_QUADRIC_STATE = (("quadric_normals", "smooth"), ("orientation", "outside"))
GLU_SHAPE_ARGS: dict[str, tuple] = {
    "glu_sphere": (("radius", 1.0), ("slices", 20), ("stacks", 16), *_QUADRIC_STATE),
    "glu_cylinder": (("base_radius", 1.0), ("top_radius", 1.0), ("height", 1.0), ("slices", 20), ("stacks", 1),
                     *_QUADRIC_STATE),
    "glu_disk": (("inner", 0.0), ("outer", 1.0), ("slices", 20), ("loops", 1), *_QUADRIC_STATE),
    "glu_partial_disk": (("inner", 0.0), ("outer", 1.0), ("slices", 20), ("loops", 1), ("start", 0.0),
                         ("sweep", 90.0), *_QUADRIC_STATE),
}

#: Each shape's GLU call.
GLU_CALLS = {"glu_sphere": "gluSphere", "glu_cylinder": "gluCylinder", "glu_disk": "gluDisk",
             "glu_partial_disk": "gluPartialDisk"}

#: GLU's smallest counts (gluSphere/gluCylinder: slices >= 2, stacks >= 1; the disks: loops >= 1).
GLU_MIN_TESSELLATION: dict[tuple[str, str], int] = {
    **{(shape, "slices"): 2 for shape in GLU_SHAPE_ARGS},
    ("glu_sphere", "stacks"): 1,
    ("glu_cylinder", "stacks"): 1,
    ("glu_disk", "loops"): 1,
    ("glu_partial_disk", "loops"): 1,
}

#: GLU's caches hold 240 entries: slices (and a sphere's stacks) above 239 are drawn as 239.
GLU_MAX_SLICES = 239

#: The descriptions of the arguments GLUT's shapes do not have (radius, height, slices and stacks are GLUT's).
GLU_ARG_INFO: dict[str, FieldInfo] = {
    "base_radius": FieldInfo(kind="number", gl="gluCylinder base", label=N_("base radius"), range=NON_NEGATIVE,
                             no_default=N_("(the program's)"),
                             help=N_("gluCylinder base: the radius at z = 0.")),
    "top_radius": FieldInfo(kind="number", gl="gluCylinder top", label=N_("top radius"), range=NON_NEGATIVE,
                            no_default=N_("(the program's)"),
                            help=N_("gluCylinder top: the radius at z = height; 0 makes a cone.")),
    "inner": FieldInfo(kind="number", gl="gluDisk inner", label=N_("inner radius"), range=NON_NEGATIVE,
                       no_default=N_("(the program's)"),
                       help=N_("gluDisk inner: the radius of the hole; 0 for none.")),
    "outer": FieldInfo(kind="number", gl="gluDisk outer", label=N_("outer radius"), range=POSITIVE,
                       no_default=N_("(the program's)"), help=N_("gluDisk outer: the disk's radius.")),
    "loops": FieldInfo(kind="int", gl="gluDisk loops", label="loops", speed=0.2, no_default=N_("(the program's)"),
                       help=N_("gluDisk loops: the rings the disk is cut into, from the center out.")),
    "start": FieldInfo(kind="number", gl="gluPartialDisk start", label=N_("start angle"),
                       range=Range(lo=-3600.0, hi=3600.0), speed=0.5, no_default=N_("(the program's)"),
                       help=N_("gluPartialDisk start: where the slice begins, in degrees clockwise from +y.")),
    "sweep": FieldInfo(kind="number", gl="gluPartialDisk sweep", label=N_("sweep angle"),
                       range=Range(lo=-360.0, hi=360.0), speed=0.5, no_default=N_("(the program's)"),
                       help=N_("gluPartialDisk sweep: how many degrees the slice covers (360: the whole disk).")),
    "quadric_normals": FieldInfo(
        kind="choice", gl="gluQuadricNormals", label=N_("quadric normals"),
        choices=(("smooth", "GLU_SMOOTH"), ("flat", "GLU_FLAT"), ("none", "GLU_NONE")),  # the window shows the enums
        help=N_("gluQuadricNormals: smooth gives each vertex the surface's own normal, flat one normal per "
                "face, none no normal at all (every vertex keeps the current normal, (0, 0, 1) here).")),
    "orientation": FieldInfo(
        kind="choice", gl="gluQuadricOrientation", label=N_("orientation"),
        choices=(("outside", "GLU_OUTSIDE"), ("inside", "GLU_INSIDE")),
        help=N_("gluQuadricOrientation: which way the normals point and the front faces look, out of the "
                "quadric or into it.")),
}


def quadric_triangles(shape: str, args: dict) -> int:
    """The triangles GL assembles from GLU's drawing of one quadric (GLU_FILL)."""
    slices = min(int(args["slices"]), GLU_MAX_SLICES)
    if shape == "glu_sphere":
        stacks = min(int(args["stacks"]), GLU_MAX_SLICES)
        return 2 * slices * max(stacks - 1, 1)
    if shape == "glu_cylinder":
        return 2 * slices * int(args["stacks"])
    if nothing_drawn(shape, args) is not None:
        return 1  # tutor.geometry.glu's stand-in: one zero-area triangle
    loops = int(args["loops"])
    return slices + 2 * slices * (loops - 1) if float(args["inner"]) == 0.0 else 2 * slices * loops



def nothing_drawn(shape: str, args: dict) -> str | None:
    """Why GLU draws nothing for these arguments, each in its range (a disk's inner radius above
    its outer one: GLU_INVALID_VALUE), or None.  The scene holds such an object and draws nothing,
    as GL does; import-c leaves the call out with a warning."""
    if shape in ("glu_disk", "glu_partial_disk"):
        defaults = dict(GLU_SHAPE_ARGS[shape])
        inner, outer = args.get("inner", defaults["inner"]), args.get("outer", defaults["outer"])
        if inner > outer:
            return f"inner {inner:g} is more than outer {outer:g} (GLU_INVALID_VALUE: GLU draws nothing)"
    return None
