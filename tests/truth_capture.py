"""Draw a teapot scene with Mesa and freeglut, for the teapot truth's tests (test oracle).

Run as a subprocess under an X server (freeglut exits the whole process on misuse)::

    DISPLAY=:N python tests/truth_capture.py SCENE.toml OUT.npz GRID [GRID ...]

The scene's one teapot is drawn, in a GLUT window's fixed-function context, into a
framebuffer object of the scene's size, lit by Mesa with the scene's lights, material
and projection (tutor.bench.fixed_function issues the GL calls a GLUT program makes):

``glut``      ``glutSolidTeapot(size)``: freeglut's own teapot (its 8 x 8 grid a patch).
``eval<N>``   the same 32 Bezier patches evaluated by Mesa: ``glMap2d(GL_MAP2_VERTEX_3)``
              with ``GL_AUTO_NORMAL`` (Mesa's own points and normals, from the patch
              derivatives), ``glMapGrid2d(N, ...)``, ``glEvalMesh2(GL_FILL)``: an N x N grid
              a patch.  GL's u runs along the second control-point index, so that the
              automatic normal ``dS/du x dS/dv`` points outward (freeglut's ``dS/dv x dS/du``).

Each is an (H, W, 3) uint8 image, top row first.  The control points are the tutor's
(tutor.accuracy.teapot_truth.patches: freeglut's data as transcribed); what is computed from
them here (points, normals, lighting, rasterization) is Mesa's.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import sys

import numpy as np
from OpenGL import GL, GLU


def _glut():
    for name in (ctypes.util.find_library("glut"), "libglut.so.3", "libglut.so"):
        if name:
            try:
                return ctypes.CDLL(name)
            except OSError:
                continue
    raise SystemExit("freeglut library not found")


def main(argv: list[str]) -> int:
    from tutor.accuracy.teapot_truth import patches
    from tutor.bench.fixed_function import set_lighting, set_object
    from tutor.lighting import transforms
    from tutor.scene import load_scene

    scene = load_scene(argv[1])
    grids = [int(g) for g in argv[3:]]
    w, h = scene.size
    glut = _glut()
    argc = ctypes.c_int(1)
    args = (ctypes.c_char_p * 2)(b"truth_capture", None)
    glut.glutInit(ctypes.byref(argc), args)
    glut.glutInitDisplayMode(0x0002 | 0x0010)  # GLUT_DOUBLE | GLUT_DEPTH (RGBA)
    glut.glutInitWindowSize(64, 64)
    glut.glutCreateWindow(b"truth")
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    for fmt, attach in ((GL.GL_RGBA8, GL.GL_COLOR_ATTACHMENT0), (GL.GL_DEPTH_COMPONENT24, GL.GL_DEPTH_ATTACHMENT)):
        rb = GL.glGenRenderbuffers(1)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, fmt, w, h)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, attach, GL.GL_RENDERBUFFER, rb)
    obj = scene.objects[0]
    size = float(obj.arg_dict["size"])
    cps = np.ascontiguousarray(patches(size), dtype=np.float64)
    teapot = glut.glutSolidTeapot
    teapot.argtypes, teapot.restype = [ctypes.c_double], None

    def evaluators(n):
        GL.glEnable(GL.GL_MAP2_VERTEX_3)
        GL.glEnable(GL.GL_AUTO_NORMAL)
        for cp in cps:
            # PyOpenGL's glMap2d takes points[u][v][xyz] and works out the orders and strides
            GL.glMap2d(GL.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, np.ascontiguousarray(cp.transpose(1, 0, 2)))
            GL.glMapGrid2d(n, 0.0, 1.0, n, 0.0, 1.0)
            GL.glEvalMesh2(GL.GL_FILL, 0, n, 0, n)
        GL.glDisable(GL.GL_AUTO_NORMAL)
        GL.glDisable(GL.GL_MAP2_VERTEX_3)

    draws = {"glut": lambda: teapot(size)}
    for n in grids:
        draws[f"eval{n}"] = lambda n=n: evaluators(n)
    out = {"info/renderer": np.array(GL.glGetString(GL.GL_RENDERER).decode())}
    for key, draw in draws.items():
        GL.glViewport(0, 0, w, h)
        GL.glClearColor(*scene.clear_color)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixd(np.ascontiguousarray(transforms.projection(scene.camera, w, h).T))
        set_lighting(GL, GLU, scene)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glPushMatrix()
        set_object(GL, scene, obj)
        draw()
        GL.glPopMatrix()
        GL.glFinish()
        pixels = GL.glReadPixels(0, 0, w, h, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
        out[key] = np.frombuffer(pixels, dtype=np.uint8).reshape(h, w, 3)[::-1].copy()
    np.savez(argv[2], **out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
