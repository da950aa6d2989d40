"""The reference nobody here wrote: Mesa's own fixed-function pipeline.

A headless EGL compatibility context (Mesa's surfaceless platform, a
pbuffer), driven through PyOpenGL with the GL 1.x calls a student's program
makes: gluLookAt, glLightfv, glMaterialfv, glLightModel, glColorMaterial,
glTranslate/glRotate/glScale, glBegin(GL_TRIANGLES).  GL feedback mode
returns every vertex's lit color as floats, after Mesa has lit it.

Only the test suite imports this module (PyOpenGL is a test dependency).
"""

from __future__ import annotations

import os

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")

import numpy as np  # noqa: E402

from tutor.scene import Scene  # noqa: E402

from tutor.bench.compat_gl import CompatUnavailable as OracleUnavailable  # noqa: E402
from tutor.bench.compat_gl import compat_context as context  # noqa: E402
from tutor.bench.fixed_function import set_lighting, set_object  # noqa: E402

def setup_state(scene: Scene, object_index: int) -> None:
    """Issue the scene's lighting state as a GLUT program's init()/display() would."""
    GL, GLU = context()
    set_lighting(GL, GLU, scene)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glDisable(GL.GL_CULL_FACE)
    set_object(GL, scene, scene.objects[object_index])


def feedback_colors(
    scene: Scene,
    object_index: int,
    positions: np.ndarray,
    normals: np.ndarray,
    colors: np.ndarray,
    p_eye: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Mesa's lit (front, back) colors for each vertex, from GL feedback mode.

    Vertices are drawn as GL_TRIANGLES, three consecutive vertices each (N must
    be a multiple of 3), twice: once with glFrontFace(GL_CCW), once with
    GL_CW, so that every triangle is seen front-facing in one pass and
    back-facing in the other.  ``p_eye`` (the eye-space points) only sizes the
    orthographic box so that nothing is clipped; the projection does not
    affect lighting.  Returns two (N, 4) float arrays (NaN where GL returned
    no vertex).
    """
    GL, GLU = context()
    n = positions.shape[0]
    assert n % 3 == 0
    lo, hi = p_eye.min(axis=0) - 1.0, p_eye.max(axis=0) + 1.0
    GL.glViewport(0, 0, 64, 64)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(lo[0], hi[0], lo[1], hi[1], -hi[2], -lo[2])
    setup_state(scene, object_index)
    front = np.full((n, 4), np.nan)
    back = np.full((n, 4), np.nan)
    for winding in (GL.GL_CCW, GL.GL_CW):
        GL.glFrontFace(winding)
        GL.glFeedbackBuffer(n * 40 + 64, GL.GL_3D_COLOR)
        GL.glRenderMode(GL.GL_FEEDBACK)
        for t in range(n // 3):
            GL.glPassThrough(float(t))
            GL.glBegin(GL.GL_TRIANGLES)
            for k in range(3 * t, 3 * t + 3):
                GL.glColor4dv(colors[k])
                GL.glNormal3dv(normals[k])
                GL.glVertex3dv(positions[k])
            GL.glEnd()
        records = GL.glRenderMode(GL.GL_RENDER)
        tri = None
        for rec in records:
            token = rec[0]
            if token == GL.GL_PASS_THROUGH_TOKEN:
                tri = int(round(rec[1]))
                continue
            if token != GL.GL_POLYGON_TOKEN or tri is None:
                continue
            verts = rec[1:]
            if len(verts) != 3:
                continue  # clipped (should not happen): leave NaN
            win = np.array([v.vertex[:2] for v in verts], dtype=np.float64)
            area = (win[1, 0] - win[0, 0]) * (win[2, 1] - win[0, 1]) - (win[2, 0] - win[0, 0]) * (win[1, 1] - win[0, 1])
            if area == 0.0:
                continue
            is_front = (area > 0) == (winding == GL.GL_CCW)
            # Feedback returns the vertices in the order given; match them by
            # window position all the same, to be sure.
            expect = _window_xy(GL, positions[3 * tri : 3 * tri + 3])
            for v, w in zip(verts, win):
                k = 3 * tri + int(np.argmin(np.sum((expect - w) ** 2, axis=1)))
                (front if is_front else back)[k] = v.color
            tri = None
    return front, back


def _window_xy(GL, pts: np.ndarray) -> np.ndarray:
    mv = np.array(GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX)).reshape(4, 4).T
    pr = np.array(GL.glGetDoublev(GL.GL_PROJECTION_MATRIX)).reshape(4, 4).T
    vp = np.array(GL.glGetIntegerv(GL.GL_VIEWPORT), dtype=np.float64)
    h = np.c_[pts, np.ones(len(pts))] @ (pr @ mv).T
    ndc = h[:, :2] / h[:, 3:4]
    return np.c_[vp[0] + (ndc[:, 0] + 1) * vp[2] / 2, vp[1] + (ndc[:, 1] + 1) * vp[3] / 2]


_FBO = None


def _float_framebuffer(GL):
    """A 1 x 1 GL_RGBA32F framebuffer (unclamped colors), made once."""
    global _FBO
    if _FBO is None:
        fbo = GL.glGenFramebuffers(1)
        rb = GL.glGenRenderbuffers(1)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA32F, 1, 1)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, rb)
        status = GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER)
        if status != GL.GL_FRAMEBUFFER_COMPLETE:
            raise OracleUnavailable(f"float framebuffer incomplete: 0x{status:x}")
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        _FBO = fbo
    return _FBO


def point_colors(
    scene: Scene,
    object_index: int,
    positions: np.ndarray,
    normals: np.ndarray,
    colors: np.ndarray,
    p_eye: np.ndarray,
) -> np.ndarray:
    """The color Mesa's rasterizer writes for each vertex drawn as a point.

    That is primary + secondary (the color sum of separate specular), read
    from a 1 x 1 float framebuffer; each point is drawn alone with an
    orthographic box centred on its eye-space position, so that it covers the
    one pixel.  Points are always front-facing.  Returns (N, 4).
    """
    GL, GLU = context()
    fbo = _float_framebuffer(GL)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    GL.glViewport(0, 0, 1, 1)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glPointSize(1.0)
    out = np.zeros((positions.shape[0], 4))
    try:
        for k in range(positions.shape[0]):
            x, y, z = p_eye[k]
            GL.glMatrixMode(GL.GL_PROJECTION)
            GL.glLoadIdentity()
            GL.glOrtho(x - 1.0, x + 1.0, y - 1.0, y + 1.0, -z - 1.0, -z + 1.0)
            setup_state(scene, object_index)
            GL.glClearColor(0.0, 0.0, 0.0, 0.0)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            GL.glBegin(GL.GL_POINTS)
            GL.glColor4dv(colors[k])
            GL.glNormal3dv(normals[k])
            GL.glVertex3dv(positions[k])
            GL.glEnd()
            px = GL.glReadPixels(0, 0, 1, 1, GL.GL_RGBA, GL.GL_FLOAT)
            out[k] = np.frombuffer(px, dtype=np.float32)[:4] if isinstance(px, bytes) else np.asarray(px).reshape(-1)[:4]
    finally:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    return out
