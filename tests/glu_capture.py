"""Capture what the installed libGLU's quadrics really draw (test oracle), as freeglut_capture.py does for GLUT.

Run as a subprocess under an X display::

    DISPLAY=:N python tests/glu_capture.py cases.json out.npz [meshes.npz]

``cases.json`` is a list of ``{"key": str, "shape": "glu_sphere" | "glu_cylinder" | "glu_disk" |
"glu_partial_disk", "args": [numbers..., normals, orientation]}``: GLU's arguments after the
quadric, then ``"smooth" | "flat" | "none"`` (gluQuadricNormals) and ``"outside" | "inside"``
(gluQuadricOrientation).  Before each draw the current normal is set to GL's initial (0, 0, 1),
which GLU_NONE (and GLU_FLAT at a sphere's poles) leaves on the vertices.

The output is freeglut_capture.py's (same keys: per-triangle positions and normals from GL
feedback, flat-shaded pictures of GLU's drawing and of the mesh), made by its own functions with
its drawing call replaced by GLU's.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import json
import sys

import numpy as np

import freeglut_capture as fc
from OpenGL import GL

_GLU = ctypes.CDLL(ctypes.util.find_library("GLU") or "libGLU.so.1")
_GLU.gluNewQuadric.restype = ctypes.c_void_p
for _name in ("gluQuadricNormals", "gluQuadricOrientation", "gluQuadricDrawStyle"):
    getattr(_GLU, _name).argtypes = [ctypes.c_void_p, ctypes.c_uint]
_D, _I = ctypes.c_double, ctypes.c_int
_SIGNATURES = {
    "glu_sphere": ("gluSphere", (_D, _I, _I)),
    "glu_cylinder": ("gluCylinder", (_D, _D, _D, _I, _I)),
    "glu_disk": ("gluDisk", (_D, _D, _I, _I)),
    "glu_partial_disk": ("gluPartialDisk", (_D, _D, _I, _I, _D, _D)),
}
# GLU 1.3's enums (Mesa's GL/glu.h)
_NORMALS = {"smooth": 100000, "flat": 100001, "none": 100002}
_ORIENTATIONS = {"outside": 100020, "inside": 100021}
_GLU_FILL = 100012
_QUADRIC: list = []


def draw(shape: str, args: list) -> None:
    """The GLU call of one case, on a fresh quadric's state set as the case says."""
    if not _QUADRIC:
        _QUADRIC.append(ctypes.c_void_p(_GLU.gluNewQuadric()))
    q = _QUADRIC[0]
    name, types = _SIGNATURES[shape]
    numbers, normals, orientation = args[: len(types)], args[len(types)], args[len(types) + 1]
    _GLU.gluQuadricDrawStyle(q, _GLU_FILL)
    _GLU.gluQuadricNormals(q, _NORMALS[normals])
    _GLU.gluQuadricOrientation(q, _ORIENTATIONS[orientation])
    fn = getattr(_GLU, name)
    fn.restype = None
    fn.argtypes = [ctypes.c_void_p, *types]
    GL.glNormal3f(0.0, 0.0, 1.0)
    fn(q, *[t(a) for t, a in zip(types, numbers)])


def main(argv: list[str]) -> int:
    if len(argv) not in (3, 4):
        print(__doc__)
        return 2
    with open(argv[1]) as fh:
        cases = json.load(fh)
    meshes = dict(np.load(argv[3])) if len(argv) == 4 else None
    fc._draw = draw  # freeglut_capture's feedback and pictures draw through this name
    result = fc.capture(cases, meshes)
    np.savez(argv[2], **result)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
