"""export-c's program on Linux, macOS and Windows (issue 23).

Ran here: the Linux build line the program's own comment gives, typed as written (gcc, freeglut).
Emulated: macOS's branch of the includes, compiled by gcc with ``-D__APPLE__`` and shim headers
(GLUT/glut.h and OpenGL/*.h forwarding to this machine's GL/ headers; the shim for Apple's GLUT
fails unless GL_SILENCE_DEPRECATION is defined before it). Only read: Apple's and vcpkg's
headers and libraries themselves (none are here).
"""

from __future__ import annotations

import dataclasses
import re
import shlex
import shutil
import subprocess
from pathlib import Path

import pytest

from tutor.codegen import program_text
from tutor.codegen.emit import skeleton
from tutor.scene import Object, load_scene

needs_gcc = pytest.mark.skipif(shutil.which("gcc") is None or not Path("/usr/include/GL/glut.h").is_file(),
                               reason="needs gcc and freeglut's headers")


def _build_lines(text: str) -> dict[str, str]:
    """The comment's build lines by system: the line after each ``*   System ...:`` heading."""
    lines = text.split(" */", 1)[0].splitlines()
    out = {}
    for k, line in enumerate(lines):
        m = re.match(r" \*   (Linux|macOS|Windows, MinGW-w64|Windows, Visual Studio)\b", line)
        if m:
            out[m[1]] = lines[k + 1].removeprefix(" *").strip()
    return out


def _cylinder_scene():
    scene = load_scene("light")
    return dataclasses.replace(scene, objects=(Object(shape="cylinder", args=(("radius", 0.5), ("height", 1.0))),))


def test_the_comment_gives_a_build_line_for_each_system():
    lines = _build_lines(program_text(load_scene("light")))
    assert lines["Linux"] == "gcc -std=c99 -Wall -Wextra scene.c -o scene -lglut -lGLU -lGL -lm"
    assert lines["macOS"] == "clang -std=c99 -Wall -Wextra scene.c -o scene -framework OpenGL -framework GLUT"
    mingw = lines["Windows, MinGW-w64"].split()
    assert mingw[0] == "gcc" and {"-lfreeglut", "-lopengl32", "-lglu32"} <= set(mingw)
    assert lines["Windows, Visual Studio"].startswith("cl scene.c ") and "vcpkg" in program_text(load_scene("light"))


def test_apple_gets_apples_glut_with_the_deprecation_silenced_others_gl_glut():
    text = program_text(load_scene("light"))
    includes = text[text.index("#include <string.h>\n"):text.index("#define WIDTH")]
    assert includes.split("\n")[1:7] == [
        "#if defined(__APPLE__)",
        "#define GL_SILENCE_DEPRECATION  /* macOS calls OpenGL deprecated: it works, and clang need not say so */",
        "#include <GLUT/glut.h>", "#else", "#include <GL/glut.h>", "#endif"]
    cyl = program_text(_cylinder_scene())
    assert "#include <GL/freeglut.h>" in cyl and "#include <GLUT/glut.h>" not in cyl
    assert "brew install freeglut" in cyl and "brew install freeglut" not in text


def test_the_skeleton_is_a_c_file_with_named_holes():
    holes = sorted(text for text, hole in skeleton() if hole)
    assert holes == sorted(["ABOUT", "FREEGLUT_NOTE", "SHADING_NOTE", "GLUT_INCLUDE", "MATH_INCLUDE", "WIDTH",
                            "HEIGHT", "GLOBALS", "INIT", "PROJECTION", "DISPLAY", "TITLE"])
    # a scene's text that looks like a hole is never filled in: holes are cut from the skeleton once
    scene = dataclasses.replace(load_scene("light"), title="@WIDTH@ @GLOBALS@")
    assert "@WIDTH@ @GLOBALS@" in program_text(scene)


@needs_gcc
@pytest.mark.parametrize("make", [lambda: load_scene("light"), _cylinder_scene], ids=["glut", "freeglut"])
def test_the_linux_line_of_the_comment_builds_it_with_no_warning(tmp_path, make):
    text = program_text(make())
    (tmp_path / "scene.c").write_text(text, encoding="utf-8")
    r = subprocess.run(shlex.split(_build_lines(text)["Linux"]), cwd=tmp_path, capture_output=True, text=True,
                       timeout=120, env={"PATH": "/usr/bin:/bin", "LC_ALL": "C"})
    assert r.returncode == 0 and r.stdout == "" and r.stderr == "", r.stderr
    assert (tmp_path / "scene").is_file()


_APPLE_SHIMS = {
    # Apple's GLUT: refuses to be included unless the deprecation warnings were silenced first
    "GLUT/glut.h": "#ifndef GL_SILENCE_DEPRECATION\n#error GL_SILENCE_DEPRECATION not defined\n#endif\n"
                   "#include <GL/glut.h>\n",
    "OpenGL/gl.h": "#include <GL/gl.h>\n",  # freeglut's header takes these on __APPLE__
    "OpenGL/glu.h": "#include <GL/glu.h>\n",
}


@needs_gcc
@pytest.mark.parametrize("make", [lambda: load_scene("lightmaterial"), _cylinder_scene], ids=["glut", "freeglut"])
def test_the_apple_branch_compiles_with_no_warning(tmp_path, make):
    """Emulated: gcc with __APPLE__ defined reads the macOS branch; the shims stand in for Apple's headers."""
    for name, text in _APPLE_SHIMS.items():
        (tmp_path / "shim" / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / "shim" / name).write_text(text)
    (tmp_path / "scene.c").write_text(program_text(make()), encoding="utf-8")
    cmd = ["gcc", "-std=c99", "-Wall", "-Wextra", "-fsyntax-only", "-D__APPLE__", "-Ishim", "scene.c"]
    r = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=120, env={"PATH": "/usr/bin:/bin", "LC_ALL": "C"})
    assert r.returncode == 0 and r.stderr == "", r.stderr
    # and the shim is really taken: without GL_SILENCE_DEPRECATION it fails
    text = (tmp_path / "scene.c").read_text(encoding="utf-8").replace("#define GL_SILENCE_DEPRECATION", "#define X_UNUSED")
    (tmp_path / "scene.c").write_text(text, encoding="utf-8")
    r = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=120, env={"PATH": "/usr/bin:/bin", "LC_ALL": "C"})
    if "GLUT/glut.h" in text:
        assert r.returncode != 0 and "GL_SILENCE_DEPRECATION not defined" in r.stderr
