"""The one matrix module (tutor.scene.matrices) against Mesa's GL and libGLU, on a compatibility context.

Each call is made on Mesa's matrix stack through PyOpenGL (glLoadIdentity, the call, glGetDoublev) and
compared with ours.  Mesa keeps its matrices in float32 and its gluLookAt computes in float (libGLU's
project.c), so the normal cases agree to float32's precision; the degenerate gluLookAt's (eye == center,
up parallel to the view, a zero up) must give what Mesa gives: the zero-length vector stays zero, the
matrix has zero rows and no NaN.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from tutor.cimport import matrices as cimport_matrices
from tutor.lighting import transforms
from tutor.scene import matrices


@pytest.fixture(scope="module")
def gl():
    from tutor.bench.compat_gl import CompatUnavailable, compat_context

    try:
        GL, GLU = compat_context()
    except CompatUnavailable as e:
        if os.environ.get("CI"):
            pytest.fail(f"the GL oracle must run in CI: {e}")
        pytest.skip(f"no GL oracle here: {e}")
    from tutor.bench.fixed_function import unbind_shader_state

    unbind_shader_state(GL)
    return GL, GLU


def mesa_matrix(gl, call) -> np.ndarray:
    """The modelview matrix after glLoadIdentity and ``call(GL, GLU)``, as a row-major 4 x 4 (column vectors)."""
    GL, GLU = gl
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    call(GL, GLU)
    m = np.asarray(GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX), dtype=np.float64).reshape(4, 4).T
    GL.glLoadIdentity()
    return m


def close_to_float32(ours: np.ndarray, mesa: np.ndarray) -> None:
    tol = 8 * np.finfo(np.float32).eps * max(1.0, float(np.abs(mesa).max()))
    np.testing.assert_allclose(ours, mesa, rtol=0, atol=tol)


LOOK_ATS = [  # (eye, center, up)
    ((0.0, 0.0, 5.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
    ((3.0, 2.5, -4.0), (0.5, -1.0, 0.25), (0.1, 1.0, -0.3)),
    ((-7.0, 1.0, 2.0), (1.0, 2.0, 3.0), (0.0, 0.0, 1.0)),
]
DEGENERATE_LOOK_ATS = {
    "eye == center": ((1.0, 2.0, 3.0), (1.0, 2.0, 3.0), (0.0, 1.0, 0.0)),
    "up along the view": ((0.0, 0.0, 5.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
    "up against the view": ((0.0, 5.0, 0.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
    "zero up": ((2.0, 1.0, 5.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
    "all zero": ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
}


@pytest.mark.parametrize("eye, center, up", LOOK_ATS)
def test_look_at_is_mesas_glulookat(gl, eye, center, up):
    close_to_float32(matrices.look_at(eye, center, up), mesa_matrix(gl, lambda GL, GLU: GLU.gluLookAt(*eye, *center, *up)))


@pytest.mark.parametrize("case", list(DEGENERATE_LOOK_ATS))
def test_degenerate_look_at_is_mesas(gl, case):
    eye, center, up = DEGENERATE_LOOK_ATS[case]
    mesa = mesa_matrix(gl, lambda GL, GLU: GLU.gluLookAt(*eye, *center, *up))
    ours = matrices.look_at(eye, center, up)
    assert np.isfinite(mesa).all() and np.isfinite(ours).all()
    np.testing.assert_array_equal(ours[:3, :3] == 0.0, mesa[:3, :3] == 0.0)  # the same rows came out zero
    close_to_float32(ours, mesa)


CALLS = [  # (our function, its arguments, the GL call)
    (matrices.translate, (1.5, -2.0, 0.25), lambda GL, GLU, a: GL.glTranslated(*a)),
    (matrices.scale, (2.0, 0.5, -3.0), lambda GL, GLU, a: GL.glScaled(*a)),
    (matrices.rotate, (33.0, 0.3, -1.0, 2.0), lambda GL, GLU, a: GL.glRotated(*a)),
    (matrices.rotate, (90.0, 0.0, 0.0, 0.0), lambda GL, GLU, a: GL.glRotated(*a)),  # a zero axis: the identity
    (matrices.ortho, (-1.5, 2.0, -1.0, 3.0, 0.5, 20.0), lambda GL, GLU, a: GL.glOrtho(*a)),
    (matrices.frustum, (-1.0, 1.5, -0.5, 1.0, 1.0, 30.0), lambda GL, GLU, a: GL.glFrustum(*a)),
    (matrices.perspective, (45.0, 1.6, 0.1, 100.0), lambda GL, GLU, a: GLU.gluPerspective(*a)),
]


@pytest.mark.parametrize("fn, args, call", CALLS, ids=lambda x: getattr(x, "__name__", None) if callable(x) else None)
def test_each_call_is_mesas(gl, fn, args, call):
    close_to_float32(fn(*args), mesa_matrix(gl, lambda GL, GLU: call(GL, GLU, args)))


def test_renderer_and_importer_use_the_one_module():
    """The scene's view matrix (the renderer's) and an imported gluLookAt op (the importer's) are the same
    float64 bits, also where the view is degenerate."""
    for eye, center, up in LOOK_ATS + list(DEGENERATE_LOOK_ATS.values()):
        want = matrices.look_at(eye, center, up)
        np.testing.assert_array_equal(transforms.look_at(eye, center, up), want)
        np.testing.assert_array_equal(cimport_matrices.of_op(("look_at", eye + center + up)), want)
