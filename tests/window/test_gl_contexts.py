"""The window on other systems' OpenGL, emulated with Mesa's version override (issue 23).

- macOS gives at most OpenGL 4.1 core, to a forward-compatible request: with
  MESA_GL_VERSION_OVERRIDE=4.1 MESA_GLSL_VERSION_OVERRIDE=410 and the window's macOS request,
  the frames and the views are the default context's, pixel for pixel.
- A driver below 3.3 (MESA_GL_VERSION_OVERRIDE=3.0: GLX fails with GLXBadFBConfig) gets one
  line naming OpenGL 3.3, what was found and what to do, and exit 2: no traceback, no glfw noise.
"""

from __future__ import annotations

import os
import subprocess
import sys

import shutil

import numpy as np
import pytest
from test_app_window import ROOT, xdisplay  # noqa: F401 (fixtures)

pytestmark = pytest.mark.skipif(shutil.which("Xvfb") is None, reason="needs Xvfb")
SCRIPT = os.path.join(ROOT, "tests", "gl_context_frames.py")
MACOS_GL = {"MESA_GL_VERSION_OVERRIDE": "4.1", "MESA_GLSL_VERSION_OVERRIDE": "410"}


def _env(tmp_path, **extra):
    env = {k: v for k, v in os.environ.items() if not k.startswith("MESA_")}
    env.pop("PYOPENGL_PLATFORM", None)
    env.update(GL_TUTOR_CONFIG_DIR=str(tmp_path / "config"), PYTHONPATH=ROOT, **extra)
    return env


def _frames(tmp_path, name, macos, **extra):
    out = tmp_path / f"{name}.npz"
    args = [sys.executable, SCRIPT, str(out)] + (["macos"] if macos else [])
    r = subprocess.run(args, env=_env(tmp_path, **extra), capture_output=True, text=True, timeout=240, cwd=ROOT)
    assert r.returncode == 0, r.stderr[-3000:]
    return dict(np.load(out))


def test_macos_gl_41_core_gives_the_default_contexts_frames_pixel_for_pixel(xdisplay, tmp_path):
    base = _frames(tmp_path, "default", macos=False)
    mac = _frames(tmp_path, "macos", macos=True, **MACOS_GL)
    assert str(mac["gl_version"]).startswith("4.1 (Core Profile)"), mac["gl_version"]
    assert int(mac["profile_mask"]) == 1  # GL_CONTEXT_CORE_PROFILE_BIT
    assert int(mac["context_flags"]) & 1  # GL_CONTEXT_FLAG_FORWARD_COMPATIBLE_BIT
    assert not str(base["gl_version"]).startswith("4.1"), "the default context must differ for this to test anything"
    for key in ("frame", "screen", "world"):
        assert base[key].shape == mac[key].shape and base[key].size > 0
        assert len(np.unique(base[key].reshape(-1, 3), axis=0)) > 10, f"{key}: a blank picture"
        assert np.array_equal(base[key], mac[key]), f"{key}: {int((base[key] != mac[key]).any(axis=-1).sum())} pixels differ"


@pytest.mark.parametrize("args", [["open", "light"], ["--frames", "2", "light"], ["lesson", "1"]])
def test_below_gl_33_is_one_line_naming_33_what_was_found_and_what_to_do(xdisplay, tmp_path, args):
    r = subprocess.run([sys.executable, "-m", "tutor", *args], env=_env(tmp_path, MESA_GL_VERSION_OVERRIDE="3.0"),
                       capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert r.returncode == 2 and r.stdout == "", (r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    line = lines[0]
    assert line.startswith("tutor: the window needs OpenGL 3.3;")
    assert "OpenGL 3.0 Mesa" in line and "GLXBadFBConfig" in line  # what was found, and glfw's reason
    assert "Update the graphics driver" in line
