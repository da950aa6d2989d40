"""Run the tutor's window for a few frames and save what it drew (for tests/window/test_gl_contexts.py).

    DISPLAY=:N python tests/gl_context_frames.py OUT.npz [macos]

``macos``: ask for the context the window asks for on macOS (OpenGL 4.1 core, forward-compatible),
as if sys.platform were "darwin" for that one decision. OUT.npz gets the screen and world views'
pictures, the window's last frame, and the context's GL_VERSION, profile mask and flags.
The status bar's FPS is hidden (it differs run to run); everything else is the window as it is.
"""

from __future__ import annotations

import ctypes
import os
import sys

import numpy as np
from imgui_bundle import hello_imgui  # first (pitfalls.md)

FRAMES = 12


def main() -> int:
    out, macos = sys.argv[1], sys.argv[2:] == ["macos"]
    from tutor.app import glcheck
    from tutor.app.main import App
    from tutor.scene import load_scene

    if macos:
        real = glcheck.context_request
        glcheck.context_request = lambda platform=None: real("darwin")
    app = App(load_scene("lightmaterial"), "lightmaterial", use_ini=False, offer_autosave=False, lang="en")
    app.ui.show_fps = False  # the status bar's frame rate (panels/view_menu.py)
    app.runner_params.fps_idling.enable_idling = False
    got: dict = {}

    def hook(a):
        if a.frame_count == 2:
            got.update(context_facts())
        if a.frame_count == FRAMES:
            for name in ("screen", "world"):
                got[name] = a.views.targets[name].read()
            hello_imgui.get_runner_params().app_shall_exit = True

    app.frame_hooks.append(hook)
    app.run()
    np.savez(out, frame=hello_imgui.final_app_window_screenshot(), **got)
    return 0


def context_facts() -> dict:
    """GL_VERSION, GL_CONTEXT_PROFILE_MASK and GL_CONTEXT_FLAGS of the window's current context."""
    import glfw

    get_string = ctypes.CFUNCTYPE(ctypes.c_char_p, ctypes.c_uint)(glfw.get_proc_address("glGetString"))
    get_integer = ctypes.CFUNCTYPE(None, ctypes.c_uint, ctypes.POINTER(ctypes.c_int))(glfw.get_proc_address("glGetIntegerv"))
    mask, flags = ctypes.c_int(0), ctypes.c_int(0)
    get_integer(0x9126, ctypes.byref(mask))  # GL_CONTEXT_PROFILE_MASK
    get_integer(0x821E, ctypes.byref(flags))  # GL_CONTEXT_FLAGS
    return {"gl_version": np.array(get_string(0x1F02).decode()), "profile_mask": np.array(mask.value),
            "context_flags": np.array(flags.value)}


if __name__ == "__main__":
    os.environ.setdefault("TUTOR_CJK_FONT", "")
    raise SystemExit(main())
