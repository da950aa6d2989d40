"""Collected programs against their own windows (issue 22, Deliver 6): tests/corpus_harness.py and
scripts/corpus_report.py.

A few representative programs of tests/c_corpus are built with gcc/g++ and freeglut as found, run
under Xvfb, and their first frame is compared with `tutor render` of their import; and the report
stays a table whatever a program does: one that hangs or crashes, or a comparison that itself
fails, is a row.  The whole set is `scripts/corpus_report.py` (docs/import-c-corpus.md).
"""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

import codegen_harness as harness
import corpus_harness as corpus

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "c_corpus"

#: fast ones of the kept set that match: C single-buffered (glFlush), C double-buffered
#: (glutSwapBuffers), and C++ built with g++
REPRESENTATIVE = [CORPUS / "redbook_light.c", ROOT / "tests" / "c_programs" / "movelight_style.c",
                  CORPUS / "cuhksz_csc4005_opengl.cpp"]


def _script():
    spec = importlib.util.spec_from_file_location("corpus_report", ROOT / "scripts" / "corpus_report.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("program", REPRESENTATIVE, ids=lambda p: p.name)
def test_a_collected_program_draws_what_its_own_window_draws(program, display, tmp_path):
    row = corpus.compare(program, program.parent, tmp_path, display)
    assert row.imports, row.why
    assert row.matches and row.why == "", f"{program.name}: {row.match:.4%} within 1/255; {row.why}"


WINDOWS_SPELLED = """#include "stdafx.h"
#include <Windows.h>
#include <GL\\glut.h>
void CALLBACK display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glutSolidTeapot(0.5);
  glFlush(); }
int main(int argc, char **argv) {
  glutInit(&argc, argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH); glutInitWindowSize(120, 90);
  glutCreateWindow("vs"); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display); glutMainLoop(); return 0; }
"""


def test_a_program_spelled_for_visual_studio_builds_here_with_stand_ins(display, tmp_path):
    """gcc has no <Windows.h>, "stdafx.h" or <GL\\glut.h>: stand-ins under those exact names let it build as found."""
    folder = tmp_path / "set"
    folder.mkdir()
    (folder / "vs.c").write_text(WINDOWS_SPELLED, encoding="utf-8")
    row = corpus.compare(folder / "vs.c", folder, tmp_path / "work", display)
    shims = sorted(p.relative_to(tmp_path / "work" / "standins").as_posix() for p in (tmp_path / "work" / "standins").rglob("*")
                   if p.is_file())
    assert shims == ["GL\\glut.h", "Windows.h", "stdafx.h"]
    assert row.match is not None, row.why  # built, ran, imported and compared
    assert row.matches, f"{row.match:.4%}: {row.why}"


HANGS = """#include <GL/glut.h>
#include <unistd.h>
void display(void) { for (;;) sleep(1); }
int main(int argc, char **argv) {
  glutInit(&argc, argv); glutCreateWindow("hang"); glutDisplayFunc(display); glutMainLoop(); return 0; }
"""
CRASHES = """#include <GL/glut.h>
void display(void) { volatile int *p = 0; *p = 1; glFlush(); }
int main(int argc, char **argv) {
  glutInit(&argc, argv); glutCreateWindow("crash"); glutDisplayFunc(display); glutMainLoop(); return 0; }
"""
NO_BUILD = "int main(void) { return undeclared; }\n"


def test_a_program_that_hangs_crashes_or_does_not_build_is_a_row(display, tmp_path, monkeypatch):
    monkeypatch.setitem(corpus.TIMEOUTS, "run", 2)
    folder = tmp_path / "set"
    folder.mkdir()
    for name, text in (("hangs.c", HANGS), ("crashes.c", CRASHES), ("nobuild.c", NO_BUILD)):
        (folder / name).write_text(text, encoding="utf-8")
    rows = {p.name: corpus.compare(p, folder, tmp_path / p.stem, display) for p in corpus.programs(folder)}
    assert "draws no frame in 2 s" in rows["hangs.c"].why
    assert "exits (status -11) before its first frame" in rows["crashes.c"].why
    assert "does not build with gcc: nobuild.c:1:" in rows["nobuild.c"].why and "undeclared" in rows["nobuild.c"].why
    assert all(r.match is None for r in rows.values())


def test_the_report_makes_a_stopped_or_failed_comparison_a_row(display, tmp_path, monkeypatch):
    script = _script()
    folder = tmp_path / "set"
    folder.mkdir()
    (folder / "hangs.c").write_text(HANGS, encoding="utf-8")
    monkeypatch.setattr(script, "PER_PROGRAM", 2)  # the child's own run limit (20 s) is longer: the report stops it
    stopped = script.row_of(folder / "hangs.c", folder, display, "hangs.c")
    assert stopped.why == "the comparison ran over 2 s and was stopped" and stopped.imports is None
    failed = script.row_of(folder / "gone.c", folder, display, "gone.c")  # the child itself fails
    assert failed.why.startswith("the comparison crashed (status 1): ") and failed.match is None
    text = script.table([stopped, failed, corpus.Row("a.c", "C", True, 1.0)], ["set"])
    assert "**1 import, 1 match of 3.**" in text
    body = [line for line in text.splitlines() if line.startswith("| `")]
    assert [line.split("`")[1] for line in body] == ["a.c", "gone.c", "hangs.c"]
    assert "| `a.c` | C | yes | 100.00 (match) |  |" in body


def test_the_table_rounds_down_and_says_no_timings():
    script = _script()
    text = script.table([corpus.Row("x.c", "C", True, 0.99895, "differs"), corpus.Row("y.cpp", "C++", False, None, "no")],
                        ["set"])
    assert "| `x.c` | C | yes | 99.89 | differs |" in text  # 99.895% is not a match, and never printed as 99.90
    assert "| `y.cpp` | C++ | no | - | no |" in text
    assert " ms" not in text and " s " not in text


def test_bench_import_prints_the_import_beside_gcc_and_their_ratio():
    program = ROOT / "tests" / "c_programs" / "light_style.c"
    done = subprocess.run([sys.executable, "-m", "tutor", "bench", "import", str(program), "--repeat", "1"], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert "import-c on light_style.c" in out and "import_c in-process" in out and "tutor import-c (new process)" in out
    if harness.missing_tools() and "gcc" in harness.missing_tools():
        assert "gcc not found" in out
    else:
        assert "gcc -fsyntax-only" in out and out.count("x gcc") == 2
    assert "goal (issue 22): the import at most 1 s median:" in out
