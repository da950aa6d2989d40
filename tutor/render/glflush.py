"""glFlush, which moderngl does not expose: start rasterizing what was sent so far.

llvmpipe bins a whole scene of triangles on the calling thread and only then
rasterizes it on its worker threads.  Flushing every few thousand triangles
lets the workers rasterize the first objects while the next ones are binned:
24 teapots' two views went from about 15 to 12 ms (tutor/bench notes).  On a
GPU a flush only submits work early.  Without a GL library to call, it does
nothing.
"""

from __future__ import annotations

import ctypes
import ctypes.util


def _load():
    for name in ("libOpenGL.so.0", "libGL.so.1", ctypes.util.find_library("GL")):
        if not name:
            continue
        try:
            fn = ctypes.CDLL(name).glFlush
        except (OSError, AttributeError):
            continue
        fn.restype = None
        fn.argtypes = []
        return fn
    return lambda: None


#: glFlush() of the context current on this thread (glvnd dispatches it to GLX or EGL).
gl_flush = _load()
