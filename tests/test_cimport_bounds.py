"""`tutor import-c` of hostile programs ends within the budget with one line naming the limit (issue 24).

Each case runs `python -m tutor import-c` in a process of its own and checks
the budget every command has: exit 1, at most 6 lines on stderr that name the
program, the line and the limit, no traceback, within 10 s of wall time and
500 MB of resident memory.  The child's peak resident memory is read with
os.wait4 where the system has it (Linux, macOS); elsewhere only the time is
checked.  A case the importer would not stop runs into the 60 s watchdog and
fails.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import pytest
from measured import run_measured

ROOT = Path(__file__).resolve().parent.parent
BUDGET_S = 10.0
BUDGET_BYTES = 500 * 1024 * 1024
WATCHDOG_S = 60.0

# The hostile line goes on line 5 (DISPLAY), 10 (MAIN) or 3 (TOP) of this program.
TEMPLATE = """#include <GL/glut.h>
#include <stdio.h>
{top}
void display(void) {{
    {display}
    glutSolidTeapot(1.0);
}}
int main(int argc, char **argv) {{
    glutInit(&argc, argv); glutCreateWindow("x"); glutDisplayFunc(display);
    {main}
    glutMainLoop();
    return 0;
}}
"""
TOP, DISPLAY, MAIN = 3, 5, 10


def program(top: str = "", display: str = "", main: str = "") -> str:
    return TEMPLATE.format(top=top, display=display, main=main)


def parens(n: int) -> str:
    return "(" * n + "1" + ")" * n


#: name -> (program, the line the message names, what it says)
CASES = {
    # the cases
    "endless-glRotatef": (program(main="for (;;) glRotatef(1.0f, 0.0f, 1.0f, 0.0f);"), MAIN,
                          "the matrix holds 10,000 transforms since its glLoadIdentity (the limit"),
    "int-loop-2e9": (program(main="{ int i, n = 0; for (i = 0; i < 2000000000; i++) n += i; }"), MAIN,
                     "stopped after 1,000,000 evaluation steps (the limit)"),
    "glPushAttrib-1e8": (program(display="{ int i; for (i = 0; i < 100000000; i++) glPushAttrib(GL_ALL_ATTRIB_BITS); }"),
                         DISPLAY, "the attribute stack is 16 deep (GL's limit"),
    "deep-recursion": (program(top="int f(int n) { return f(n + 1) + 1; }", display="f(0);"), TOP,
                       "recursion deeper than 100 calls (the limit)"),
    "list-calls-itself": (program(display="glNewList(1, GL_COMPILE); glCallList(1); glCallList(1); glEndList(); "
                                          "glCallList(1);"), DISPLAY,
                          "display lists call each other 64 deep (GL's limit"),
    "parens-5000": (program(main=f"{{ int x = {parens(5000)}; }}"), MAIN,
                    "nested too deeply to parse (over 20,000 Python frames, the limit)"),
    "sum-of-10^4-terms": (program(main="{ int x = " + "+".join(["1"] * 10_000) + "; }"), MAIN,
                          "statements and expressions nested over 256 deep (the limit)"),
    "sum-of-10^5-terms": (program(main="{ int x = " + "+".join(["1"] * 100_000) + "; }"), MAIN,
                          "the program is over 60,000 tokens (the limit"),
    "parens-10^5": (program(main=f"{{ int x = {parens(100_000)}; }}"), MAIN, "the program is over 60,000 tokens (the limit"),
    "minus-30000": (program(main="{ int x = " + "- " * 30_000 + "1; }"), MAIN,
                    "nested too deeply to parse (over 20,000 Python frames, the limit)"),
    # more of the same kind
    "glPushAttrib-glPopAttrib-1e8": (program(display="{ int i; for (i = 0; i < 100000000; i++) { "
                                                     "glPushAttrib(GL_ALL_ATTRIB_BITS); glPopAttrib(); } }"), DISPLAY,
                                     "evaluation steps (the limit)"),
    "glPushMatrix-1e8": (program(display="{ int i; for (i = 0; i < 100000000; i++) glPushMatrix(); }"), DISPLAY,
                         "the modelview matrix stack is 32 deep (GL's limit"),
    "glMultMatrixf-forever": (program(top="GLfloat m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };",
                                      display="for (;;) glMultMatrixf(m);"), DISPLAY, "10,000 transforms"),
    "lists-fan-out": (program(display="{ int k, j; glNewList(1, GL_COMPILE); glColor3f(1, 1, 1); glEndList(); "
                                      "for (k = 2; k < 14; k++) { glNewList(k, GL_COMPILE); "
                                      "for (j = 0; j < 10; j++) glCallList(k - 1); glEndList(); } glCallList(13); }"),
                      DISPLAY, "evaluation steps (the limit)"),
    "recursion-through-deep-expressions": (
        program(top="int f(int n) { return n > 1000 ? 0 : " + "(1 + " * 200 + "f(n + 1)" + ")" * 200 + "; }",
                display="f(0);"), TOP, "nest over 4,000 levels in all (the limit)"),
    "if-nested-300": (program(main="if (1) " * 300 + ";"), MAIN, "nested over 256 deep (the limit)"),
    "integer-squared-forever": (program(main="{ long x = 3; int i; for (i = 0; i < 100; i++) x = x * x; }"), MAIN,
                                "beyond C's 64 (the limit)"),
    "integer-constant-of-30-digits": (program(main="{ long x = 123456789012345678901234567890; }"), MAIN,
                                      "does not fit 64 bits"),
    "integer-incremented-past-64-bits": (program(main="{ long x = 9223372036854775807; x++; x++; x = x * 4; }"), MAIN,
                                         "beyond C's 64 (the limit)"),
    # s++ of a string is followed since issue 22 (its characters: tests/test_cimport_decl.py); s * 2 is not C
    "string-multiplied": (program(main='{ char *s = "abc"; long x = s * 2; }'), MAIN, "a number was expected, not a string"),
    "translate-past-float64": (program(main="{ glTranslated(1e308, 1e308, 1e308); glTranslated(1e308, 1e308, 1e308); }"),
                               DISPLAY + 1, "is outside float32's range"),
    "structure-copied-in-a-loop": (program(top="struct Big { float a[900000]; }; struct Big b, c;",
                                           main="{ int i; for (i = 0; i < 1000000; i++) c = b; }"), MAIN,
                                   "evaluation steps (the limit)"),
    "local-array-in-a-loop": (program(main="{ int i; for (i = 0; i < 1000000; i++) { int a[1000][1000]; } }"),
                              MAIN, "over 10,000,000 array elements at start-up (the limit)"),
    "local-array-initialized-in-a-loop": (
        program(main="{ int i; for (i = 0; i < 1000000; i++) { int a[1000][1000] = { 1 }; } }"), MAIN,
        "evaluation steps (the limit)"),
    "empty-rows-in-a-loop": (program(main="{ int i; for (i = 0; i < 1000000; i++) { int a[1000][1000][0]; } }"),
                             MAIN, "evaluation steps (the limit)"),
    "array-of-structures": (program(top="struct P { float x, y, z; }; struct P ps[300000];"), TOP,
                            "20,000 structures at start-up (the limit)"),
    "sizeof-in-a-loop": (program(top="float big[1000][1000];",
                                 main="{ int i, n = 0; for (i = 0; i < 100000000; i++) n += sizeof(big); }"), MAIN,
                         "evaluation steps (the limit)"),
    "points-forever": (program(display="{ glBegin(GL_POINTS); for (;;) glVertex3f(0, 0, 0); glEnd(); }"), DISPLAY,
                       "evaluation steps (the limit)"),
    "triangles-forever": (program(display="{ glBegin(GL_TRIANGLES); for (;;) glVertex3f(0, 0, 0); glEnd(); }"), DISPLAY,
                          "a glBegin of over 30,000 vertices (the limit"),
    "spheres-forever": (program(display="for (;;) glutSolidSphere(1.0, 8, 8);"), DISPLAY,
                        "over 1,000 objects drawn (the limit"),
    "string-of-70000": (program(main='printf("' + "x" * 70_000 + '");'), MAIN,
                        "a string constant of over 65,536 characters (the limit)"),
}


def run_import(path: Path) -> tuple[int, str, str, float, int | None]:
    """(exit status, stdout, stderr, wall seconds, peak resident bytes or None) of `tutor import-c PATH`."""
    m = run_measured([sys.executable, "-m", "tutor", "import-c", str(path)], cwd=ROOT, timeout=WATCHDOG_S)
    return m.rc, m.stdout, m.stderr, m.wall_s, m.peak_bytes


def assert_refused(path: Path, line: int | None, what: str) -> str:
    rc, out, err, wall, peak = run_import(path)
    assert "Traceback" not in err, err[-2000:]
    assert rc == 1, (rc, err[-2000:])
    assert out == ""
    lines = err.splitlines()
    assert len(lines) == 1, err[-2000:]  # the budget allows 6; the importer says one line (no stray warning)
    where = f"{path}:{line}: " if line else f"{path}: "
    assert lines[0].startswith(where) and what in lines[0], lines[0][:500]
    assert wall <= BUDGET_S, f"{wall:.1f} s, over the budget of {BUDGET_S} s"
    assert peak is None or peak <= BUDGET_BYTES, f"{peak / 2**20:.0f} MB, over the budget of 500 MB"
    return lines[0]


@pytest.mark.parametrize("name", list(CASES))
def test_hostile_program_ends_within_the_budget_naming_the_limit(name, tmp_path):
    source, line, what = CASES[name]
    path = tmp_path / f"{name}.c"
    path.write_text(source, encoding="utf-8")
    assert_refused(path, line, what)


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs on this system")
def test_a_fifo_as_the_program_is_refused_without_reading_it(tmp_path):
    fifo = tmp_path / "x.c"
    os.mkfifo(fifo)
    assert_refused(fifo, None, "not a regular file (a FIFO)")


def test_a_directory_as_the_program_is_refused(tmp_path):
    folder = tmp_path / "x.c"
    folder.mkdir()
    assert_refused(folder, None, "not a regular file (a directory)")


@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="no /dev/zero on this system")
def test_dev_zero_as_the_program_is_refused(tmp_path):
    assert_refused(Path("/dev/zero"), None, "not a regular file (a device)")
    link = tmp_path / "zero.c"
    link.symlink_to("/dev/zero")  # the type of what the name leads to is checked
    assert_refused(link, None, "not a regular file (a device)")


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs on this system")
def test_a_fifo_or_a_directory_as_an_include_is_refused(tmp_path):
    os.mkfifo(tmp_path / "fifo.h")
    (tmp_path / "dir.h").mkdir()
    for header in ("fifo.h", "dir.h"):
        path = tmp_path / f"with-{header}.c"
        path.write_text(f'#include "{header}"\n' + program(), encoding="utf-8")
        assert_refused(path, 1, header)


def test_a_program_over_the_size_limit_is_refused_before_it_is_read(tmp_path):
    path = tmp_path / "big.c"
    path.write_text(program() + ("/*" + "x" * 98 + "*/\n") * 41_000, encoding="utf-8")  # 4.2 MB of comments
    assert_refused(path, None, "over the limit of 4,000,000 bytes")


def test_a_warning_in_every_pass_of_a_loop_is_shown_50_times(tmp_path):
    path = tmp_path / "warns.c"
    path.write_text(program(display="{ int i; for (i = 0; i < 20000; i++) glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100 + i); }"),
                    encoding="utf-8")
    rc, out, err, wall, peak = run_import(path)
    assert rc == 0, err[-2000:]
    lines = err.splitlines()  # 50 warnings, the line saying more were left out, the import's summary
    assert len(lines) == 52 and lines[-2] == f"{path}: warning: more warnings left out (50 shown, the limit)", lines[-3:]
    assert lines[-1] == f"{path}: modelled: 1 of 1 draw"
    assert wall <= BUDGET_S and (peak is None or peak <= BUDGET_BYTES), (wall, peak)


def test_deleting_10_9_display_lists_is_quick(tmp_path):
    path = tmp_path / "delete.c"
    path.write_text(program(display="glDeleteLists(1, 1000000000);"), encoding="utf-8")
    rc, out, err, wall, peak = run_import(path)
    assert rc == 0, err[-2000:]
    assert wall <= BUDGET_S, wall


def test_the_largest_program_the_token_limit_lets_in_imports_within_the_budget(tmp_path):
    """An exported triangle list of 1,950 vertices with normals and colors, just under 60,000 tokens."""
    import numpy as np

    from tutor.cimport import bounds
    from tutor.cimport.preprocess import preprocess
    from tutor.codegen import program_text
    from tutor.scene import parse_scene

    n = 1_950
    rng = np.random.default_rng(13)

    def rows(a) -> str:
        return ",".join("[" + ",".join(repr(float(x)) for x in row) + "]" for row in a)

    scene = parse_scene(
        'format = 1\n[[lights]]\nid = 0\nposition = [1, 1, 1, 0]\n[[objects]]\nshape = "triangles"\n'
        f"vertices = [{rows(rng.uniform(-1.5, 1.5, (n, 3)).round(3))}]\n"
        f"normals = [{rows(rng.uniform(-1, 1, (n, 3)).round(3))}]\n"
        f"colors = [{rows(rng.uniform(0, 1, (n, 4)).round(3))}]\n")
    path = tmp_path / "soup.c"
    path.write_text(program_text(scene), encoding="utf-8")
    tokens = sum(1 for _ in bounds._TOKEN.finditer(preprocess(path, "soup.c").text))
    assert 0.9 * bounds.MAX_TOKENS < tokens <= bounds.MAX_TOKENS
    rc, out, err, wall, peak = run_import(path)
    assert rc == 0, err[-2000:]
    assert "vertices" in out
    assert wall <= BUDGET_S, f"{wall:.1f} s, over the budget of {BUDGET_S} s"
    assert peak is None or peak <= BUDGET_BYTES, peak


if __name__ == "__main__":  # python tests/test_cimport_bounds.py: each case's time, peak memory and message
    with tempfile.TemporaryDirectory() as folder:
        for case, (text, _, _) in CASES.items():
            source = Path(folder) / f"{case}.c"
            source.write_text(text, encoding="utf-8")
            status, _, message, seconds, rss = run_import(source)
            first = message.splitlines()[0].split(": ", 1)[-1] if message else ""
            mb = "?" if rss is None else f"{rss / 2**20:.0f} MB"
            print(f"{case:36} rc {status}  {seconds:5.1f} s  {mb:>7}  {first[:110]}")
