"""import-c: the plain-C and header gaps real homework hit (issue 22's follow-up).

- ``struct B;`` alone (a forward declaration) names the tag; memset/memcpy/memmove into arrays;
  NULL passed where GLU/GLUT take a pointer, and NULL stored into a number (C++'s NULL is 0):
  the programs in tests/c_programs/gaps/ are built with gcc/g++ and freeglut, run under Xvfb and
  grabbed, against `tutor render` of their import (99.9% of pixels within 1/255).
- Two slips of the held-out homework: ``glOrtho`` with left = right (GL_INVALID_VALUE: GL ignores the
  call; the importer divided by zero) and ``strlen`` of a ``char`` array (tests/c_programs/gaps/empty_ortho.c).
- ``<windows.h>``'s types and macros and ``<conio.h>``: no such headers on Linux, so the Windows
  program is built with gcc against import-c's own two stand-ins (copied to a folder of their own, so
  the system's C headers stay the system's) -- which also checks that the stand-ins are C that gcc
  takes -- and its window compared with the import.
- What stays refused, with one line: memset of a float array to a byte other than 0, memcpy between
  arrays of different types or past an array's end, structures copied byte by byte, rand() (a random
  number: glibc's and MSVC's sequences differ), getch() reached before the main loop.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import c_grab
import codegen_harness as harness
from tutor.cimport import CImportError, import_c

ROOT = Path(__file__).resolve().parent.parent
GAPS = ROOT / "tests" / "c_programs" / "gaps"
INCLUDE = ROOT / "tutor" / "cimport" / "include"


def _build_with_windows_standins(program: Path, workdir: Path) -> Path:
    headers = workdir / "windows-standins"
    headers.mkdir()
    for name in ("windows.h", "conio.h"):
        shutil.copy(INCLUDE / name, headers / name)
    # conio's functions have no library on Linux: getch() after glutMainLoop() is never reached, but it links
    console = workdir / "conio_for_linking.c"
    console.write_text("int getch(void) { return 0; }\n", encoding="utf-8")
    exe = workdir / program.stem
    proc = subprocess.run(
        ["gcc", "-std=gnu99", "-I", str(headers), str(program), str(console), str(c_grab.PROGRAMS / "grab.c"),
         "-o", str(exe),
         *c_grab.WRAP, *harness.LIBS],
        capture_output=True, text=True, timeout=120, env={**os.environ, "LC_ALL": "C"})
    if proc.returncode != 0:
        raise harness.CompileError(f"gcc {program} (rc {proc.returncode}):\n{proc.stdout}{proc.stderr}")
    return exe


def _window_equals_render(window: np.ndarray, program: Path) -> None:
    from tutor.render.headless import render_scene

    scene = import_c(program).scene
    mine = render_scene(scene)
    assert mine.shape == window.shape
    background = np.round(np.array(scene.clear_color[:3]) * 255)
    drawn = np.any(np.abs(window.astype(int) - background) > 8, axis=2).mean()
    assert drawn > 0.05, f"{program.name}: the window shows almost nothing ({drawn:.1%} drawn)"
    close = (np.abs(window.astype(int) - mine.astype(int)).max(axis=2) <= 1).mean()
    assert close >= 0.999, f"{program.name}: {close:.4%} of pixels within 1/255"


@pytest.mark.parametrize("name", ["plainc_gaps.c", "null_number.cpp", "windows_conio.c", "empty_ortho.c"])
def test_gap_program_window_equals_tutor_render(name, display, tmp_path):
    program = GAPS / name
    if name.endswith(".cpp"):
        exe = c_grab.build_cpp(program, tmp_path)
    elif name == "windows_conio.c":
        exe = _build_with_windows_standins(program, tmp_path)
    else:
        exe = c_grab.build(program, tmp_path)
    _window_equals_render(c_grab.grab(exe, display), program)


def test_memcpy_and_memset_reach_the_material(tmp_path):
    """Without a window: the values the arrays hold after the calls are the scene's."""
    scene = import_c(GAPS / "plainc_gaps.c").scene
    first, second = scene.objects[0].material, scene.objects[1].material
    assert first.ambient == (0.0, 0.0, 0.0, 0.0)
    assert first.diffuse == pytest.approx((0.8, 0.2, 0.15, 1.0)) and first.specular == (0.0, 0.0, 0.0, 0.0)
    assert second.diffuse == pytest.approx((0.1, 0.1, 0.3, 1.0)) and second.specular == pytest.approx((0.9,) * 3 + (1.0,))


_PROGRAM = """#include <GL/glut.h>
#include <string.h>
#include <stdlib.h>
{globals}
void display(void) {{ glClear(GL_COLOR_BUFFER_BIT); glutSolidSphere(0.5, 16, 8); glFlush(); }}
int main(int argc, char **argv) {{
  glutInit(&argc, argv);
  glutCreateWindow("refused");
{body}
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}}
"""

REFUSED = {
    "memset-float-byte": ("float a[4];", "memset(a, 1, sizeof(a));", "only 0 is followed"),
    "memcpy-types": ("float a[4]; int b[4];", "memcpy(a, b, sizeof(a));", "between a int and a float array"),
    "memcpy-past-end": ("float a[4]; float b[2];", "memcpy(b, a, sizeof(a));", "run past the end of the destination"),
    "memset-part": ("float a[4];", "memset(a, 0, 6);", "not a whole number of float elements"),
    "memset-struct": ("struct S { float x; } s;", "memset(&s, 0, sizeof(s));", "copying structures byte by byte"),
    "memset-not-array": ("int n;", "memset(n, 0, 4);", "must be an array"),
    "rand": ("", "srand(1); glutInitWindowSize(rand() % 300 + 100, 300);", "glibc's and MSVC's differ"),
    "struct-never-defined": ("struct B;\nstruct B b;", "", "struct B is used before it is defined"),
}


@pytest.mark.parametrize("case", sorted(REFUSED))
def test_what_stays_refused_is_one_line_naming_it(case, tmp_path):
    globals_, body, words = REFUSED[case]
    path = tmp_path / "p.c"
    path.write_text(_PROGRAM.format(globals=globals_, body="  " + body), encoding="utf-8")
    with pytest.raises(CImportError) as err:
        import_c(path)
    message = str(err.value)
    assert "\n" not in message and message.startswith(f"{path}:"), message
    assert words in message


def test_getch_after_the_main_loop_is_never_reached_and_before_it_stops(tmp_path):
    text = ("#include <conio.h>\n#include <GL/glut.h>\nvoid display(void) { glutSolidCube(1.0); glFlush(); }\n"
            "int main(int argc, char **argv) {\n  glutInit(&argc, argv);\n  glutCreateWindow(\"c\");\n"
            "  %s\n  glutDisplayFunc(display);\n  glutMainLoop();\n  _getch();\n  return 0;\n}\n")
    path = tmp_path / "k.c"
    path.write_text(text % "cprintf(\"press a key\\n\");", encoding="utf-8")
    assert len(import_c(path).scene.objects) == 1
    path.write_text(text % "if (kbhit()) glEnable(GL_LIGHTING);", encoding="utf-8")
    with pytest.raises(CImportError, match=r"k\.c:7: kbhit: input read at run time"):
        import_c(path)


def test_forward_declared_struct_is_defined_later_and_used(tmp_path):
    path = tmp_path / "f.c"
    path.write_text("#include <GL/glut.h>\nstruct B;\nstruct B *first;\nstruct B { double r; };\n"
                    "struct B ball = {0.75};\nvoid display(void) { glutSolidSphere(ball.r, 16, 8); glFlush(); }\n"
                    "int main(int argc, char **argv) {\n  glutInit(&argc, argv);\n  glutCreateWindow(\"f\");\n"
                    "  first = &ball;\n  glutDisplayFunc(display);\n  glutMainLoop();\n  return 0;\n}\n",
                    encoding="utf-8")
    (sphere,) = import_c(path).scene.objects
    assert dict(sphere.args)["radius"] == 0.75


def test_an_empty_ortho_box_warns_with_its_line_and_is_ignored():
    result = import_c(GAPS / "empty_ortho.c")
    (warning,) = [w for w in result.warnings if "glOrtho" in w]
    assert "empty_ortho.c:16: warning: glOrtho: left = right" in warning and "GL_INVALID_VALUE); ignored" in warning
