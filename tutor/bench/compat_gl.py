"""A headless OpenGL *compatibility* context (fixed function), through PyOpenGL and EGL.

Mesa's fixed-function pipeline is the reference the tutor is measured
against: the test suite's oracle (tests/gl_oracle.py) and ``tutor bench
speed`` both draw through it.  Mesa's surfaceless EGL platform needs no
display; binding EGL_OPENGL_API before creating the context gives a
compatibility profile.  moderngl can share the same context
(:func:`moderngl_on_current`), so the tutor's renderer and the fixed-function
pipeline are timed side by side in one process.

PyOpenGL is the `test` extra's, not a runtime dependency of the tutor.
"""

from __future__ import annotations

import ctypes
import os

EGL_PLATFORM_SURFACELESS_MESA = 0x31DD


class CompatUnavailable(RuntimeError):
    pass


_CURRENT = None


def compat_context():
    """Create (once per process) and make current a compatibility context; return (GL, GLU). A later call
    makes it current again where another context has become current."""
    global _CURRENT
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    try:
        from OpenGL import EGL, GL, GLU
    except Exception as e:  # ImportError, or PyOpenGL failing to load libEGL
        raise CompatUnavailable(
            f"PyOpenGL with EGL is needed for this ({e}); install the test extra: pip install '.[test]'"
        ) from e
    if _CURRENT is not None:
        dpy, surface, ctx = _CURRENT
        if EGL.eglGetCurrentContext() != ctx:  # another context (moderngl's standalone one) was made current since
            EGL.eglMakeCurrent(dpy, surface, surface, ctx)
        return GL, GLU
    dpy = EGL.eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL.EGL_DEFAULT_DISPLAY, None)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not dpy or not EGL.eglInitialize(dpy, ctypes.pointer(major), ctypes.pointer(minor)):
        raise CompatUnavailable("eglInitialize failed on Mesa's surfaceless platform")
    attribs = (EGL.EGLint * 13)(
        EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT,
        EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
        EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8,
        EGL.EGL_DEPTH_SIZE, 24,
        EGL.EGL_NONE,
    )
    config = EGL.EGLConfig()
    count = EGL.EGLint()
    if not EGL.eglChooseConfig(dpy, attribs, ctypes.pointer(config), 1, ctypes.pointer(count)) or count.value < 1:
        raise CompatUnavailable("no EGL config with a pbuffer and desktop OpenGL")
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    surface = EGL.eglCreatePbufferSurface(dpy, config, (EGL.EGLint * 5)(EGL.EGL_WIDTH, 64, EGL.EGL_HEIGHT, 64, EGL.EGL_NONE))
    ctx = EGL.eglCreateContext(dpy, config, EGL.EGL_NO_CONTEXT, None)
    if not ctx or not EGL.eglMakeCurrent(dpy, surface, surface, ctx):
        raise CompatUnavailable("cannot make an EGL compatibility context current")
    _CURRENT = (dpy, surface, ctx)
    return GL, GLU


class _CurrentEGL:
    """What moderngl needs to use an EGL context someone else made current."""

    def __init__(self) -> None:
        from OpenGL import EGL

        self._egl = EGL

    def load_opengl_function(self, name: str) -> int:
        ptr = self._egl.eglGetProcAddress(name.encode() if isinstance(name, str) else name)
        return ctypes.cast(ptr, ctypes.c_void_p).value or 0

    def load(self, name: str) -> int:  # older glcontext spelling
        return self.load_opengl_function(name)

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        return None

    def release(self) -> None:
        return None


def moderngl_on_current():
    """A moderngl context on the current compatibility context (shares its objects)."""
    import moderngl

    compat_context()
    return moderngl.create_context(context=_CurrentEGL(), require=330)
