"""The window's OpenGL on each system: the context it asks for, and the one line when there is none.

The views' shaders are GLSL 3.30 core (tutor/shaders): the window needs an
OpenGL 3.3 core context.  macOS has no 3.3 as such: it gives 4.1 core, and
only to a program that asks for a core, forward-compatible context; so there
the window asks for exactly that.  Elsewhere hello_imgui's own request
(3.3 core) stands.

Before hello_imgui makes its window, :func:`probe` makes a hidden one with the
same request through pyGLFW (imgui_bundle points pyGLFW at the libglfw it uses
itself, see pitfalls.md).  When the driver cannot give it (an old driver; Windows over
Remote Desktop or in some virtual machines, whose "GDI Generic" OpenGL is 1.1;
Mesa with ``MESA_GL_VERSION_OVERRIDE=3.0``, where GLX fails with GLXBadFBConfig
before any GL call), the probe reads what a context with no request gives, and
:func:`too_old_line` says it in one line, instead of hello_imgui's assertion.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

#: Where the display is an X11 or Wayland server, named by $DISPLAY / $WAYLAND_DISPLAY
#: (sys.platform's prefixes); Windows and macOS have their own window systems, always there.
X11_PLATFORMS = ("linux", "freebsd", "openbsd", "netbsd", "dragonfly", "sunos")


@dataclass(frozen=True)
class ContextRequest:
    """What the window asks glfw for: OpenGL major.minor, core profile, forward-compatible."""

    major: int
    minor: int
    core: bool = True
    forward_compat: bool = True

    def __str__(self) -> str:
        return f"OpenGL {self.major}.{self.minor} core" + (", forward-compatible" if self.forward_compat else "")


#: macOS: OpenGL 4.1 core is the most it has, and it gives a core context only when asked for a
#: forward-compatible one (https://developer.apple.com/opengl/ and glfw's "Context creation hints").
MACOS_REQUEST = ContextRequest(4, 1, core=True, forward_compat=True)
#: elsewhere: hello_imgui's default request, written out (3.3 core, forward-compatible)
DEFAULT_REQUEST = ContextRequest(3, 3, core=True, forward_compat=True)


def context_request(platform: str | None = None) -> ContextRequest | None:
    """The request for ``platform`` (``sys.platform``); None: leave hello_imgui's default."""
    platform = sys.platform if platform is None else platform
    return MACOS_REQUEST if platform == "darwin" else None


def apply(request: ContextRequest | None, gl_options) -> None:
    """Write ``request`` into hello_imgui's ``OpenGlOptions`` (None: leave its defaults)."""
    if request is None:
        return
    gl_options.major_version = request.major
    gl_options.minor_version = request.minor
    gl_options.use_core_profile = request.core
    gl_options.use_forward_compat = request.forward_compat


@dataclass
class ProbeResult:
    """What the hidden windows found: ``ok`` when the request was met; else glfw's error and the
    version string (and renderer) of a context made with no request, if even that could be made."""

    ok: bool
    error: str = ""
    version: str = ""
    renderer: str = ""


def probe(request: ContextRequest | None) -> ProbeResult | None:
    """Make a hidden window with ``request`` (None: 3.3 core, forward-compatible, as hello_imgui
    asks); None when glfw itself cannot start (no display: the caller's no-display line covers it,
    or hello_imgui reports it)."""
    import imgui_bundle  # noqa: F401  (first: it points pyGLFW at its own libglfw)
    import glfw

    errors: list[str] = []
    glfw.set_error_callback(lambda code, text: errors.append(f"{text.decode(errors='replace') if isinstance(text, bytes) else text}"))
    try:
        if not glfw.init():
            return None
        req = request or DEFAULT_REQUEST
        try:
            if _window(glfw, req):
                return ProbeResult(ok=True)
            error = errors[-1] if errors else "no OpenGL context"
            version, renderer = _unrequested_context(glfw)
            return ProbeResult(ok=False, error=error, version=version, renderer=renderer)
        finally:
            glfw.terminate()
    finally:
        glfw.set_error_callback(None)


def _window(glfw, req: ContextRequest) -> bool:
    glfw.default_window_hints()
    glfw.window_hint(glfw.VISIBLE, glfw.FALSE)
    glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, req.major)
    glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, req.minor)
    if req.core:
        glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
    glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, glfw.TRUE if req.forward_compat else glfw.FALSE)
    window = glfw.create_window(16, 16, "tutor: OpenGL check", None, None)
    if not window:
        return False
    glfw.destroy_window(window)
    return True


def _unrequested_context(glfw) -> tuple[str, str]:
    """GL_VERSION and GL_RENDERER of a context made with no version asked for ("", "" if none)."""
    import ctypes

    glfw.default_window_hints()
    glfw.window_hint(glfw.VISIBLE, glfw.FALSE)
    window = glfw.create_window(16, 16, "tutor: OpenGL check", None, None)
    if not window:
        return "", ""
    try:
        glfw.make_context_current(window)
        address = glfw.get_proc_address("glGetString")
        if not address:
            return "", ""
        get_string = ctypes.CFUNCTYPE(ctypes.c_char_p, ctypes.c_uint)(address)
        GL_RENDERER, GL_VERSION = 0x1F01, 0x1F02
        return tuple((get_string(name) or b"").decode("ascii", "replace") for name in (GL_VERSION, GL_RENDERER))
    finally:
        glfw.make_context_current(None)
        glfw.destroy_window(window)


def too_old_line(result: ProbeResult, request: ContextRequest | None, platform: str | None = None) -> str:
    """The one line for a driver that cannot give the window's context: what is needed, what was
    found, and what to do on ``platform``."""
    platform = sys.platform if platform is None else platform
    need = "OpenGL 3.3" + (" (on macOS: 4.1 core)" if platform == "darwin" else "")
    if result.version:
        found = f"this computer's OpenGL driver gives OpenGL {result.version}"
        if result.renderer:
            found += f" ({result.renderer})"
    else:
        found = "this computer's OpenGL driver gives no OpenGL context at all"
    line = f"tutor: the window needs {need}; {found}; glfw said: {' '.join(result.error.split())}. "
    if platform.startswith("win"):
        line += ("Install the graphics driver from Intel, AMD or NVIDIA (Windows Update's may lack OpenGL); "
                 "over Remote Desktop and in some virtual machines Windows gives only OpenGL 1.1 "
                 "(GDI Generic): run the tutor on the computer itself")
    elif platform == "darwin":
        line += "Update macOS (OpenGL 4.1 core came with OS X 10.9)"
    else:
        line += ("Update the graphics driver (Mesa, or the GPU maker's own); some virtual machines give "
                 "only OpenGL 1.1 or 2.1: turn on their 3D acceleration, or run the tutor on the computer itself")
    return line + "."
