"""The window and `render` on every system (issue 23): the no-display check, the context request,
the line for a driver below OpenGL 3.3, and renders on macOS's OpenGL 4.1 core, emulated.

sys.platform and the environment are faked; the GL facts are Mesa's (MESA_GL_VERSION_OVERRIDE).
The window's own frames on 4.1 are compared in tests/window/test_gl_contexts.py.
"""

from __future__ import annotations

import os
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tutor.app import glcheck
from tutor.scene.presets import scene_names

ROOT = Path(__file__).resolve().parent.parent
MACOS_GL = {"MESA_GL_VERSION_OVERRIDE": "4.1", "MESA_GLSL_VERSION_OVERRIDE": "410"}


# -- the no-display check: only where X11/Wayland is the display ------------------------------


@pytest.mark.parametrize("platform", ["win32", "darwin", "cygwin"])
def test_no_display_check_is_not_made_on_windows_or_macos(platform):
    from tutor.app.main import no_display_message

    assert no_display_message([], platform=platform, environ={}) is None


@pytest.mark.parametrize("platform", ["linux", "freebsd14", "openbsd7", "netbsd10"])
def test_no_display_check_on_linux_and_bsd_is_one_line_with_a_command(platform):
    from tutor.app.main import no_display_message

    line = no_display_message(["open", "my scene.toml"], platform=platform, environ={})
    assert line is not None and "\n" not in line and "no display" in line
    command = shlex.split(line.rsplit("`", 2)[1])
    assert command[:2] == ["xvfb-run", "-a"] and command[-5:] == [sys.executable, "-m", "tutor", "open", "my scene.toml"]
    for env in ({"DISPLAY": ":0"}, {"WAYLAND_DISPLAY": "wayland-0"}):
        assert no_display_message([], platform=platform, environ=env) is None


def test_the_cli_on_a_faked_macos_with_no_display_goes_past_the_check(monkeypatch, capsys):
    """`tutor open` with no DISPLAY: Linux stops at the no-display line; a faked macOS goes on to the
    OpenGL check (faked here: it finds a 3.0 driver) and gives that line instead."""
    import tutor.app.main as main

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    seen = []

    def fake_probe(request):
        seen.append(request)
        return glcheck.ProbeResult(ok=False, error="NSGL: Failed to find a suitable pixel format",
                                   version="2.1 APPLE-18.0", renderer="Apple Software Renderer")

    monkeypatch.setattr(glcheck, "probe", fake_probe)
    from tutor.cli import main as cli

    monkeypatch.setattr(sys, "platform", "linux")
    assert cli(["open", "light"]) == 2
    assert "no display" in capsys.readouterr().err and seen == []
    monkeypatch.setattr(sys, "platform", "darwin")
    assert main.run("light") == 2
    err = capsys.readouterr().err.splitlines()
    assert seen == [glcheck.MACOS_REQUEST] and len(err) == 1
    assert "OpenGL 3.3 (on macOS: 4.1 core)" in err[0] and "2.1 APPLE-18.0" in err[0]


# -- the context request ------------------------------------------------------------------


def test_macos_asks_for_41_core_forward_compatible_elsewhere_hello_imgui_default():
    req = glcheck.context_request("darwin")
    assert (req.major, req.minor, req.core, req.forward_compat) == (4, 1, True, True)
    assert glcheck.context_request("win32") is None and glcheck.context_request("linux") is None


def test_the_window_asks_for_it_on_a_faked_macos(monkeypatch, tmp_path):
    from tutor.app.main import App
    from tutor.scene import load_scene

    def gl_options(platform):
        monkeypatch.setattr(sys, "platform", platform)
        app = App(load_scene("light"), "light", config=tmp_path / platform, use_ini=False, offer_autosave=False)
        app.slot.release()
        o = app.runner_params.renderer_backend_options.open_gl_options
        return o.major_version, o.minor_version, o.use_core_profile, o.use_forward_compat, o.anti_aliasing_samples

    assert gl_options("darwin") == (4, 1, True, True, 0)
    assert gl_options("win32") == (None, None, None, None, 0)  # hello_imgui's own 3.3 core


def test_every_shader_is_glsl_330_core():
    """GLSL 3.30 core compiles on 3.3 and on macOS's 4.1 core; no compatibility-only names."""
    from tutor.shaders import variants

    assert variants.GLSL_VERSION == "#version 330 core"
    texts = [p.read_text(encoding="utf-8") for p in sorted(variants.SHADER_DIR.iterdir())
             if p.suffix in (".glsl", ".vert", ".frag")]
    assert texts
    for text in texts:
        assert "#version" not in text  # one version line, the one variants.py puts first
        for name in ("gl_FragColor", "gl_ModelViewMatrix", "gl_LightSource", "ftransform", "texture2D",
                     "attribute ", "varying ", "gl_FrontMaterial", "gl_Vertex"):
            assert name not in text, name


# -- the line below OpenGL 3.3 ---------------------------------------------------------------


def test_remote_desktops_gl_11_line_names_33_what_was_found_and_what_to_do():
    result = glcheck.ProbeResult(ok=False, error="WGL: OpenGL profile requested but WGL_ARB_create_context_profile is unavailable",
                                 version="1.1.0", renderer="GDI Generic")
    line = glcheck.too_old_line(result, None, platform="win32")
    assert "\n" not in line and line.startswith("tutor: the window needs OpenGL 3.3;")
    assert "OpenGL 1.1.0 (GDI Generic)" in line and "WGL_ARB_create_context_profile" in line
    assert "graphics driver" in line and "Remote Desktop" in line and "virtual machines" in line
    line = glcheck.too_old_line(glcheck.ProbeResult(ok=False, error="x"), None, platform="linux")
    assert "no OpenGL context at all" in line and "Update the graphics driver" in line


# -- `render` on macOS's OpenGL 4.1 core, emulated ------------------------------------------

_RENDER_ALL = """
import sys
import numpy as np
from tutor.render.headless import render_scene, standalone_context
from tutor.scene import load_scene, presets
ctx = standalone_context()
out = {"version_code": np.array(ctx.version_code)}
for name in sorted(presets.scene_names()):
    scene = load_scene(name)
    for view in ("screen", "world"):
        out[f"{name}:{view}"] = render_scene(scene, size=(160, 120), view=view)
np.savez(sys.argv[1], **out)
"""


def _env(**extra):
    env = {k: v for k, v in os.environ.items() if not k.startswith("MESA_")}
    env.pop("PYOPENGL_PLATFORM", None)
    env.update(extra)
    return env


def test_every_preset_renders_on_gl_41_core_as_on_the_default_context(tmp_path):
    got = {}
    for name, extra in (("default", {}), ("gl41", MACOS_GL)):
        r = subprocess.run([sys.executable, "-c", _RENDER_ALL, str(tmp_path / f"{name}.npz")], env=_env(**extra),
                           capture_output=True, text=True, timeout=300, cwd=ROOT)
        assert r.returncode == 0, r.stderr[-3000:]
        got[name] = dict(np.load(tmp_path / f"{name}.npz"))
    assert int(got["gl41"].pop("version_code")) == 410
    assert int(got["default"].pop("version_code")) > 410, "the default context must differ for this to test anything"
    assert sorted(got["default"]) == sorted(got["gl41"]) and len(got["default"]) == 2 * len(scene_names())
    for key, image in got["default"].items():
        assert np.array_equal(image, got["gl41"][key]), key


def test_tutor_render_on_gl_41_core_writes_the_same_png(tmp_path):
    pngs = []
    for name, extra in (("default", {}), ("gl41", MACOS_GL)):
        out = tmp_path / f"{name}.png"
        r = subprocess.run([sys.executable, "-m", "tutor", "render", "spotlight", "-o", str(out)], env=_env(**extra),
                           capture_output=True, text=True, timeout=120, cwd=ROOT)
        assert r.returncode == 0, r.stderr
        pngs.append(out.read_bytes())
    assert pngs[0] == pngs[1]
