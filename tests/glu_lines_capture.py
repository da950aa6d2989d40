"""Capture the lines the installed libGLU draws for its quadrics in GLU_LINE / GLU_SILHOUETTE (test oracle).

Run as a subprocess under an X display::

    DISPLAY=:N python tests/glu_lines_capture.py cases.json out.npz

``cases.json`` is a list of ``{"key", "shape", "args": [numbers..., normals, orientation], "style"}``
(``style``: ``"line"``, ``"silhouette"`` or ``"points"``).  Each case is drawn by libGLU in GL feedback mode
(``GL_3D_COLOR``) on freeglut_capture.py's setup (an FBO, window coordinates equal to NDC, an
exact power-of-two ortho box); the output holds, per case, ``<key>/pos`` and ``<key>/nrm``
float64 (S, 2, 3): each line segment GL emitted (GL_LINE_TOKEN or GL_LINE_RESET_TOKEN; for points
(S, 1, 3), each GL_POINT_TOKEN), in order,
its two vertices' object positions and the normals recovered by lighting (freeglut_capture's two
passes), and ``<key>/reset`` (S,) bool: the segment starts a new strip.
"""
from __future__ import annotations

import ctypes
import json
import sys

import numpy as np
from OpenGL import GL
from OpenGL.raw.GL.VERSION import GL_1_0 as rawgl

import freeglut_capture as fc
import glu_capture as gc

_STYLES = {"line": 100011, "silhouette": 100013, "points": 100010}  # GLU_LINE, _SILHOUETTE, _POINT (GL/glu.h)
_N = fc._FLOATS_PER_VERTEX


def _feedback(case: dict, scale: float, capacity: int):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-scale, scale, -scale, scale, -scale, scale)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    while True:
        buf = np.zeros(capacity, dtype=np.float32)
        rawgl.glFeedbackBuffer(capacity, GL.GL_3D_COLOR, buf.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
        rawgl.glRenderMode(GL.GL_FEEDBACK)
        rawgl.glPassThrough(1.0)  # the fill drawing (gc.draw) goes before this mark
        _draw_marked(case)
        used = rawgl.glRenderMode(GL.GL_RENDER)
        if used >= 0:
            break
        capacity *= 4
    segs, resets, i, seen_mark = [], [], 0, 0
    while i < used:
        token = int(buf[i])
        if token == GL.GL_PASS_THROUGH_TOKEN:
            seen_mark = int(buf[i + 1])
            i += 2
        elif token == GL.GL_POLYGON_TOKEN:
            i += 2 + int(buf[i + 1]) * _N
        elif token == GL.GL_POINT_TOKEN:
            if seen_mark == 2:
                segs.append(buf[i + 1: i + 1 + _N].reshape(1, _N).copy())
                resets.append(True)
            i += 1 + _N
        elif token in (GL.GL_LINE_TOKEN, GL.GL_LINE_RESET_TOKEN):
            if seen_mark == 2:
                segs.append(buf[i + 1: i + 1 + 2 * _N].reshape(2, _N).copy())
                resets.append(token == GL.GL_LINE_RESET_TOKEN)
            i += 1 + 2 * _N
        else:
            raise SystemExit(f"unexpected feedback token {token:#x} for {case['key']}")
    k = 1 if case["style"] == "points" else 2
    return np.array(segs, dtype=np.float32).reshape(-1, k, _N), np.array(resets, bool), capacity


def _draw_marked(case: dict) -> None:
    q = gc._QUADRIC[0] if gc._QUADRIC else None
    if q is None:
        gc._QUADRIC.append(ctypes.c_void_p(gc._GLU.gluNewQuadric()))
    q = gc._QUADRIC[0]
    name, types = gc._SIGNATURES[case["shape"]]
    numbers, normals, orientation = case["args"][: len(types)], case["args"][len(types)], case["args"][len(types) + 1]
    gc._GLU.gluQuadricNormals(q, gc._NORMALS[normals])
    gc._GLU.gluQuadricOrientation(q, gc._ORIENTATIONS[orientation])
    gc._GLU.gluQuadricDrawStyle(q, _STYLES[case["style"]])
    fn = getattr(gc._GLU, name)
    fn.restype = None
    fn.argtypes = [ctypes.c_void_p, *types]
    GL.glNormal3f(0.0, 0.0, 1.0)
    rawgl.glPassThrough(2.0)
    fn(q, *[t(a) for t, a in zip(types, numbers)])


def main(argv: list[str]) -> int:
    with open(argv[1]) as fh:
        cases = json.load(fh)
    fc._init_window()
    size = 16
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    rbo = GL.glGenRenderbuffers(1)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rbo)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, size, size)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, rbo)
    GL.glViewport(-1, -1, 2, 2)  # window coordinate == NDC, exactly
    GL.glDepthRange(0.0, 1.0)
    GL.glShadeModel(GL.GL_SMOOTH)
    out: dict[str, np.ndarray] = {}
    capacity = 1 << 16
    for case in cases:
        key = case["key"]
        fc._setup_lights(1.0)
        probe, _, capacity = _feedback(case, 1024.0, capacity)
        p = probe[..., :3].astype(np.float64).reshape(-1, 3)
        p[:, 2] = (p[:, 2] - 0.5) * 2.0
        extent = float(np.abs(p).max()) * 1024.0 if len(p) else 1.0
        scale = 2.0 ** np.ceil(np.log2(max(extent, 1e-3) * 1.25))
        vpos, resets, capacity = _feedback(case, scale, capacity)
        fc._setup_lights(-1.0)
        vneg, resets2, capacity = _feedback(case, scale, capacity)
        if not np.array_equal(vpos[..., :3], vneg[..., :3]) or not np.array_equal(resets, resets2):
            raise SystemExit(f"feedback not reproducible for {key}")
        ndc = vpos[..., :3].astype(np.float64)
        ndc[..., 2] = (ndc[..., 2] - 0.5) * 2.0
        obj = ndc * scale
        obj[..., 2] = -obj[..., 2]  # glOrtho maps z_eye -> -z_eye/S (identity modelview)
        out[f"{key}/pos"] = obj
        out[f"{key}/nrm"] = vpos[..., 3:6].astype(np.float64) - vneg[..., 3:6].astype(np.float64)
        out[f"{key}/reset"] = resets
    np.savez(argv[2], **out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
