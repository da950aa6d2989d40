"""Grading students' programs: `tutor exercise check NAME PROGRAM.c... | FOLDER [--csv FILE]` and the hw5 rubric.

The programs are ours, written as students write hw5 (tests/student_programs/README.md).  Each passes or
fails naming the right criterion; the CSV has one row per program; a program that does not import is a row
with its error; the rubric is data a teacher can change; and the pictures the rubric judged (too dark, an
object cut) are what the program's own window shows when gcc + freeglut build it and it runs under Xvfb.
"""

from __future__ import annotations

import contextlib
import csv
import io
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
STUDENTS = ROOT / "tests" / "student_programs"
sys.path.insert(0, str(ROOT / "tests"))


from tutor.grading import programs  # noqa: E402

LINE = re.compile(r"^(?P<file>[^:\s]+)(?::(?P<line>\d+))?: (?P<name>[\w-]+): (?P<verdict>pass|fail): (?P<what>.+)$")
SCORE = re.compile(r"^(?P<file>\S+): score (?P<score>\d\.\d{4}) \(pass (?P<pass>\d\.\d\d)\): (?P<verdict>\w+)$")
HINT = re.compile(r"^hint: (?P<name>[\w-]+): (?P<what>.+)$")
CRITERIA = ["table", "teapot", "sphere", "cube", "teapot-on-table", "sphere-on-table", "cube-on-table", "sizes",
            "lighting", "materials", "in-view", "visible", "exposure"]


def _gl_or_skip():
    from tutor.lessons.scoring import Painter
    from tutor.scene import load_scene

    try:
        p = Painter()
        p.picture(load_scene("light"), (8, 8))
        p.release()
    except Exception as e:  # no EGL
        pytest.skip(f"no headless GL: {e}")


def _check(name, args, csv_path=None):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = programs.check(name, [str(a) for a in args], csv_path=None if csv_path is None else str(csv_path))
    return rc, out.getvalue(), err.getvalue()


def _source_line(program: Path, text: str) -> int:
    return next(i for i, line in enumerate(program.read_text().splitlines(), 1) if text in line)


@pytest.fixture(scope="module")
def folder_graded(tmp_path_factory):
    """The students' folder graded in one run, with a hostile program beside them and the CSV."""
    _gl_or_skip()
    d = tmp_path_factory.mktemp("class")
    for p in [*STUDENTS.glob("*.c"), *STUDENTS.glob("*.cpp")]:
        shutil.copy(p, d / p.name)
    (d / "hw5_z_loops.c").write_text("#include <GL/glut.h>\nvoid display(void) { glutSolidTeapot(1.0); }\n"
                                     "int main(int argc, char **argv)\n{\n    glutInit(&argc, argv);\n    for (;;) { }\n"
                                     "    glutDisplayFunc(display);\n    glutMainLoop();\n    return 0;\n}\n")
    shutil.copy(STUDENTS / "hw5_complete.c", d / "hw5_complete_as.cpp")  # a .cpp that is C is read as C
    (d / "notes.txt").write_text("not a program")
    rc, out, err = _check("hw5", [d], d / "grades.csv")
    return d, rc, out, err


def _criteria(out: str, program: str) -> dict[str, re.Match]:
    found = {}
    for line in out.splitlines():
        m = LINE.match(line)
        if m and Path(m["file"]).name == program:
            found[m["name"]] = m
    return found


EXPECTED_FAILS = {
    "hw5_complete.c": set(),
    "hw5_no_teapot.c": {"teapot", "teapot-on-table"},
    "hw5_floating_sphere.c": {"sphere-on-table"},
    "hw5_too_dark.c": {"exposure"},
    "hw5_camera_cuts.c": {"in-view"},
    "hw5_quads_table.c": set(),
    # written as real students write hw5, in other styles (tests/student_programs/README.md)
    "hw5_s01_windows_dlist.cpp": set(),
    "hw5_s02_glu_quadrics.c": {"exposure"},          # glScalef'd top without GL_NORMALIZE: white, as in its window
    "hw5_s03_quads_box_rotate_camera.c": set(),      # was: no table (the camera's rotation tilted the world's up)
    "hw5_s04_sunk_on_purpose.c": set(),              # 0.01 into the top, within the tolerance
    "hw5_s05_idle_rotated_teapot.c": set(),
    "hw5_s06_ortho_wide.c": set(),
    "hw5_s07_nested_wire_teapot.c": set(),
    "hw5_s08_one_quads_table.c": set(),              # was: a top with 0 legs (top and legs in one glBegin)
    "hw5_s09_no_lighting.c": {"lighting"},
    "hw5_s10_one_material.c": {"materials"},         # was: a pass (one material set once counted for each)
    "hw5_s11_cube_on_floor.c": {"cube-on-table"},
}


@pytest.mark.parametrize("program", sorted(EXPECTED_FAILS))
def test_each_program_fails_exactly_the_right_criteria(folder_graded, program):
    _, _, out, _ = folder_graded
    found = _criteria(out, program)
    assert list(found) == CRITERIA, out  # every criterion named, in the rubric's order
    failed = {name for name, m in found.items() if m["verdict"] == "fail"}
    assert failed == EXPECTED_FAILS[program], out
    score = next(SCORE.match(line) for line in out.splitlines() if line.startswith(str(folder_graded[0] / program) + ": score"))
    assert (score["verdict"] == "pass") == (not failed)
    hints = {HINT.match(line)["name"] for line in out.splitlines() if HINT.match(line)}
    assert EXPECTED_FAILS[program] <= hints


def test_the_floating_sphere_is_named_at_its_line_with_the_gap(folder_graded):
    d, _, out, _ = folder_graded
    m = _criteria(out, "hw5_floating_sphere.c")["sphere-on-table"]
    assert int(m["line"]) == _source_line(STUDENTS / "hw5_floating_sphere.c", "glutSolidSphere")
    assert "floats 0.500 above the table top" in m["what"]
    assert "move the sphere down by 0.500" in out
    for kind in ("teapot", "cube"):  # the others rest on the top, to the tolerance stated
        assert "rests on the table top (0.000 off, tolerance 0.060)" in _criteria(out, "hw5_floating_sphere.c")[f"{kind}-on-table"]["what"]


def test_the_cut_objects_are_named_with_their_lines(folder_graded):
    _, _, out, _ = folder_graded
    m = _criteria(out, "hw5_camera_cuts.c")["in-view"]
    teapot = _source_line(STUDENTS / "hw5_camera_cuts.c", "glutSolidTeapot")
    assert f"(teapot, line {teapot})" in m["what"], m["what"]
    assert "(sphere" not in m["what"] and "objects[7]" not in m["what"]  # the sphere and the cube are whole


def _fail_line(out: str, program: str, name: str) -> tuple[int, str, str]:
    """(the line the criterion names, what it says, its hint)."""
    m = _criteria(out, program)[name]
    hint = next(HINT.match(x)["what"] for x in out.splitlines() if x.startswith(f"hint: {name}: ")
                and _after(out, program, x))
    return int(m["line"] or 0), m["what"], hint


def _after(out: str, program: str, hint_line: str) -> bool:
    """Whether ``hint_line`` is among ``program``'s lines (the hints follow the program's score line)."""
    lines = out.splitlines()
    start = next(i for i, x in enumerate(lines) if SCORE.match(x) and Path(SCORE.match(x)["file"]).name == program)
    end = next((i for i, x in enumerate(lines) if i > start and SCORE.match(x)), len(lines))
    return hint_line in lines[start:end]


def test_the_styles_that_were_misjudged_are_read_as_students_mean(folder_graded):
    _, _, out, _ = folder_graded
    # the camera as glTranslatef + glRotatef: the table stands up in the camera's tilted frame
    assert _criteria(out, "hw5_s03_quads_box_rotate_camera.c")["table"]["what"] == "a top and 4 legs"
    # top and legs in one glBegin(GL_QUADS): its five pieces
    assert _criteria(out, "hw5_s08_one_quads_table.c")["table"]["what"] == "a top and 4 legs"
    # sunk 0.01 on purpose: within the tolerance, and said so
    for kind in ("teapot", "sphere", "cube"):
        assert _criteria(out, "hw5_s04_sunk_on_purpose.c")[f"{kind}-on-table"]["what"] == (
            f"the {kind} rests on the table top (0.010 off, tolerance 0.040)")


def test_each_fail_names_its_line_and_a_fix(folder_graded):
    _, _, out, _ = folder_graded
    s02 = STUDENTS / "hw5_s02_glu_quadrics.c"
    line, what, hint = _fail_line(out, s02.name, "exposure")
    assert line == _source_line(s02, "glutSolidCube(1.0)") and what.startswith("blown out: ")
    assert hint.startswith("call glEnable(GL_NORMALIZE): glScalef also scales the normals of objects[0] (cube)")
    s10 = STUDENTS / "hw5_s10_one_material.c"
    line, what, hint = _fail_line(out, s10.name, "materials")
    assert line == _source_line(s10, "glutSolidTeapot")
    assert what == "the 8 objects have 1 material or color among them, fewer than 2"
    assert hint.startswith("give each object its own material")
    cuts = STUDENTS / "hw5_camera_cuts.c"
    line, _, hint = _fail_line(out, cuts.name, "in-view")
    assert line == _source_line(cuts, "gluLookAt") and "gluLookAt's eye" in hint
    dark = STUDENTS / "hw5_too_dark.c"
    assert _fail_line(out, dark.name, "exposure")[0] == _source_line(dark, "GL_LIGHT0, GL_DIFFUSE")
    s09 = STUDENTS / "hw5_s09_no_lighting.c"
    assert _fail_line(out, s09.name, "lighting")[2] == "call glEnable(GL_LIGHTING)"
    s11 = STUDENTS / "hw5_s11_cube_on_floor.c"
    line, what, _ = _fail_line(out, s11.name, "cube-on-table")
    assert line == _source_line(s11, "glutSolidCube(0.4)") and what == "the cube is not over the table top"


def test_a_program_that_does_not_import_is_a_row_with_its_error(folder_graded):
    d, rc, out, err = folder_graded
    line = _source_line(STUDENTS / "hw5_syntax_error.c", "glutSolidSphere") + 1  # pycparser stops at the next token
    assert f"{d / 'hw5_syntax_error.c'}:{line}: syntax error before 'glPopMatrix'" in err
    assert f"{d / 'hw5_z_loops.c'}:6: stopped after 1,000,000 evaluation steps (the limit)" in err
    assert rc == 1


def test_the_csv_has_one_row_per_program_in_sorted_order(folder_graded):
    d, _, _, _ = folder_graded
    with open(d / "grades.csv", encoding="utf-8-sig", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [Path(r["file"]).name for r in rows] == sorted(p.name for p in [*d.glob("*.c"), *d.glob("*.cpp")])
    assert set(rows[0]) == {"file", "exercise", "score", "result", "problems"}
    by = {Path(r["file"]).name: r for r in rows}
    assert by["hw5_complete.c"]["result"] == "pass" and by["hw5_complete.c"]["score"] == "1.0000"
    assert by["hw5_complete.c"]["problems"] == ""
    assert by["hw5_complete_as.cpp"]["result"] == "pass"
    sphere = _source_line(STUDENTS / "hw5_floating_sphere.c", "glutSolidSphere")
    assert by["hw5_floating_sphere.c"]["problems"].startswith(f"sphere-on-table: {d / 'hw5_floating_sphere.c'}:{sphere}: ")
    assert by["hw5_syntax_error.c"]["result"] == "fail" and "syntax error" in by["hw5_syntax_error.c"]["problems"]
    assert by["hw5_z_loops.c"]["result"] == "fail" and "evaluation steps" in by["hw5_z_loops.c"]["problems"]
    for name in ("hw5_no_teapot.c", "hw5_too_dark.c", "hw5_camera_cuts.c"):
        assert by[name]["result"] == "fail" and 0.0 < float(by[name]["score"]) < 1.0


HW5 = (ROOT / "presets" / "scenes" / "hw5.toml").read_text(encoding="utf-8")
SCENE_CASES = {  # the shipped hw5 answer with one thing changed: (from, to), what fails and what it says
    "cube-sunk": ((("translate = [0.64, 1.25, -0.56]", "translate = [0.64, 1.15, -0.56]"),), {"cube-on-table"},
                  "the cube sinks 0.100 into the table top (tolerance 0.060)"),
    "sphere-off-the-table": ((("translate = [0.45, 1.3, 0.13]", "translate = [1.75, 1.3, 0.13]"),), {"sphere-on-table"},
                             "the sphere is not over the table top"),
    "teapot-bare": ((('material = "gold"', ""),), {"materials"},
                    "objects[5] (teapot) has no material or color of its own (1 objects without)"),
    "too-bright": ((("diffuse = [1.0, 0.88, 0.7, 1.0]", "diffuse = [9.0, 9.0, 9.0, 1.0]"),), {"exposure"},
                   "too bright: the objects' mean luma is 0.93, above 0.85"),
    "lighting-off": ((("lighting = true", "lighting = false"),), {"lighting", "materials", "exposure"},
                     "GL_LIGHTING is not enabled"),
    "teapot-too-big": ((("size = 0.35", "size = 0.8"), ("translate = [-0.52, 1.325625, 0.42]", "translate = [-0.52, 1.68, 0.42]")),
                       {"sizes"}, "the teapot is 1.21 of the table's depth wide, larger than 0.75"),
    "sphere-hidden": ((("radius = 0.25", "radius = 0.1"), ("translate = [0.45, 1.3, 0.13]", "translate = [0.39, 1.15, -0.96]")),
                      {"visible"}, "only 0% of the sphere is seen, less than 50%: other objects hide the rest"),
}


@pytest.mark.parametrize("case", sorted(SCENE_CASES))
def test_saved_scenes_fail_the_criterion_they_break(case, tmp_path):
    _gl_or_skip()
    changes, fails, says = SCENE_CASES[case]
    text = HW5
    for old, new in changes:
        assert text.count(old) == 1
        text = text.replace(old, new)
    scene = tmp_path / f"{case}.toml"
    scene.write_text(text, encoding="utf-8")
    rc, out, err = _check("hw5", [scene])
    found = _criteria(out, scene.name)
    assert rc == 1 and {n for n, m in found.items() if m["verdict"] == "fail"} == fails, out + err
    assert any(found[f]["what"].startswith(says) for f in fails), out


def test_a_round_table_top_is_a_flat_cylinder(tmp_path):
    _gl_or_skip()
    old = 'shape = "cube"\nsize = 1.0\ntransform = [{ translate = [0.0, 1.0, 0.0] }, { scale = [3.0, 0.1, 2.0] }]'
    new = ('shape = "cylinder"\nradius = 0.5\nheight = 1.0\nslices = 48\nstacks = 1\ntransform = [{ translate = [0.0, 0.95, 0.0] }, '
           '{ scale = [3.0, 0.1, 2.0] }, { rotate = [-90.0, 1.0, 0.0, 0.0] }]')
    assert HW5.count(old) == 1
    scene = tmp_path / "round.toml"
    scene.write_text(HW5.replace(old, new), encoding="utf-8")
    rc, out, _ = _check("hw5", [scene])
    assert _criteria(out, "round.toml")["table"]["what"] == "a top and 4 legs", out
    assert rc == 0, out


def test_a_blown_out_picture_is_named_so():
    """fails-normalize (scaled normals not renormalized): the mean is under the limit, the white pixels not."""
    _gl_or_skip()
    _, out, _ = _check("hw5", [ROOT / "presets" / "scenes" / "fails-normalize.toml"])
    what = _criteria(out, "fails-normalize.toml")["exposure"]["what"]
    assert re.fullmatch(r"blown out: (\d+)% of the objects' pixels are white, over 20%", what), what
    assert int(re.match(r"blown out: (\d+)%", what)[1]) > 50


def test_the_shipped_hw5_answer_passes_its_rubric():
    _gl_or_skip()
    rc, out, _ = _check("hw5", [ROOT / "presets" / "scenes" / "hw5.toml"])
    assert rc == 0 and out.splitlines()[0].endswith("score 1.0000 (pass 1.00): pass"), out


def test_import_warnings_go_to_stderr_and_beside_a_fail_in_the_csv(tmp_path):
    _gl_or_skip()
    text = (STUDENTS / "hw5_no_teapot.c").read_text()
    program = tmp_path / "textured.c"
    program.write_text(text.replace("    glEnable(GL_DEPTH_TEST);\n", "    glEnable(GL_DEPTH_TEST);\n    glEnable(GL_TEXTURE_2D);\n", 1))
    line = _source_line(program, "GL_TEXTURE_2D")
    rc, _, err = _check("hw5", [program], tmp_path / "g.csv")
    warning = f"{program}:{line}: warning: glEnable(GL_TEXTURE_2D): the tutor does not model textures; ignored"
    assert rc == 1 and warning in err.splitlines()
    with open(tmp_path / "g.csv", encoding="utf-8-sig", newline="") as f:
        (row,) = csv.DictReader(f)
    assert row["problems"].split(" | ")[-1] == warning


def test_import_c_keeps_each_object_s_and_light_s_source_line():
    from tutor.cimport import import_c

    program = STUDENTS / "hw5_complete.c"
    done = import_c(program)
    at = lambda text: _source_line(program, text)  # noqa: E731
    assert [o.shape for o in done.scene.objects] == ["cube"] * 5 + ["teapot", "sphere", "cube"]
    lines = done.lines
    cube_calls = [i for i, t in enumerate(program.read_text().splitlines(), 1) if "glutSolidCube(1.0)" in t]
    assert [lines.object(i) for i in range(5)] == [cube_calls[0]] + [cube_calls[1]] * 4  # the legs' loop: one line
    assert lines.object(5) == at("glutSolidTeapot") and lines.object(6) == at("glutSolidSphere")
    assert lines.object(7) == at("glutSolidCube(0.4)") and lines.object(8) == 0
    assert lines.light(0, "diffuse") == at("GL_LIGHT0, GL_DIFFUSE") and lines.light(0, "enabled") == at("glEnable(GL_LIGHT0)")
    assert lines.light(0, "position") == at("GL_LIGHT0, GL_POSITION") and lines.light(0) == lines.light(0, "position")
    assert lines.state["lighting"] == at("glEnable(GL_LIGHTING)") and lines.light(1) == 0


def test_all_passing_is_rc_0():
    _gl_or_skip()
    rc, out, _ = _check("hw5", [STUDENTS / "hw5_complete.c"])
    assert rc == 0 and out.splitlines()[0].endswith("score 1.0000 (pass 1.00): pass")


def test_an_exercise_grades_a_c_program_like_its_saved_scene(tmp_path):
    """export-c of the exercise's target, read back through import-c, scores as the target does."""
    _gl_or_skip()
    from tutor.codegen import program_text
    from tutor.lessons.exercises import load_exercise

    ex = load_exercise("hw5-lights")
    good = tmp_path / "good.c"
    good.write_text(program_text(ex.target), encoding="utf-8")
    rc, out, err = _check("hw5-lights", [good], tmp_path / "g.csv")
    assert rc == 0, out + err
    assert re.match(rf"^{re.escape(str(good))}: score 1\.0000 \(pass \d\.\d\d\): pass$", out.splitlines()[0])
    bad = tmp_path / "bad.c"
    bad.write_text(program_text(ex.start), encoding="utf-8")
    rc, out, err = _check("hw5-lights", [bad])
    assert rc == 1 and any(line.startswith("hint: ") for line in out.splitlines()), out


def test_the_rubric_is_data_a_teacher_changes(tmp_path):
    _gl_or_skip()
    text = (ROOT / "presets" / "rubrics" / "hw5.toml").read_text(encoding="utf-8")
    # the teacher forgives floating: the sphere's criterion weighs nothing, and a pass is 90%
    lenient = text.replace('name = "sphere-on-table"\nkind = "on-table"\nweight = 1.0',
                           'name = "sphere-on-table"\nkind = "on-table"\nweight = 0.0').replace("pass = 1.0", "pass = 0.9")
    assert lenient != text
    (tmp_path / "lenient.toml").write_text(lenient, encoding="utf-8")
    rc, out, _ = _check(str(tmp_path / "lenient.toml"), [STUDENTS / "hw5_floating_sphere.c"])
    assert rc == 0 and "score 1.0000 (pass 0.90): pass" in out.splitlines()[0]
    # ... and adds a criterion of a known kind: two lights
    strict = text + '\n[[criteria]]\nname = "two-lights"\nkind = "lighting"\nmin_lights = 2\n'
    (tmp_path / "strict.toml").write_text(strict, encoding="utf-8")
    rc, out, _ = _check(str(tmp_path / "strict.toml"), [STUDENTS / "hw5_complete.c"])
    assert rc == 1 and _criteria(out, "hw5_complete.c")["two-lights"]["what"] == "1 lights enabled, fewer than 2"


def test_an_unknown_name_lists_the_rubrics_and_the_exercises():
    rc, out, err = _check("hw6", [STUDENTS / "hw5_complete.c"])
    assert rc == 1 and out == ""
    assert err.startswith("hw6: no such exercise (exercises: ") and "hw5-lights" in err
    assert err.splitlines()[-1] == "hw6: no such rubric either (rubrics: hw5)"


def test_a_wrong_rubric_names_the_file_the_field_and_what_is_allowed(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[rubric]\npass = 2.0\n[[criteria]]\nname = "x"\nkind = "glow"\n[[criteria]]\nname = "y"\n'
                   'kind = "lighting"\nlights = 2\n', encoding="utf-8")
    rc, out, err = _check(str(bad), [STUDENTS / "hw5_complete.c"])
    assert rc == 1 and out == ""
    assert f"{bad}: rubric.pass: 2.0 is outside 0..1" in err
    assert f"{bad}: criteria[0].kind: 'glow' is not a criterion kind (kinds: table, present, on-table" in err
    assert f"{bad}: criteria[1].lights: not a parameter of kind 'lighting' (allowed: name, kind, weight, min_lights)" in err


def test_shapes_count_by_kind_from_the_rubric_s_data(tmp_path):
    """Legs drawn with glutSolidCylinder stand the table up (hw5_no_teapot.c) because the rubric lists
    "cylinder" as a leg kind; take it out of the kinds and the same table has no legs."""
    _gl_or_skip()
    text = (ROOT / "presets" / "rubrics" / "hw5.toml").read_text(encoding="utf-8")
    no_cyl = text.replace('cylinder = ["cylinder", "cone", "glu_cylinder"]', 'cylinder = ["cone"]')
    assert no_cyl != text
    (tmp_path / "r.toml").write_text(no_cyl, encoding="utf-8")
    _, out, _ = _check(str(tmp_path / "r.toml"), [STUDENTS / "hw5_no_teapot.c"])
    assert _criteria(out, "hw5_no_teapot.c")["table"]["verdict"] == "fail"
    _, out, _ = _check("hw5", [STUDENTS / "hw5_no_teapot.c"])
    assert _criteria(out, "hw5_no_teapot.c")["table"]["what"] == "a top and 4 legs"


def test_zh_cn_output_keeps_the_ascii_starts():
    _gl_or_skip()
    program = STUDENTS / "hw5_floating_sphere.c"
    r = subprocess.run([sys.executable, "-m", "tutor", "exercise", "check", "--lang", "zh_CN", "hw5", str(program)],
                       cwd=ROOT, capture_output=True, timeout=300, env={"PYTHONIOENCODING": "utf-8", "PATH": ""})
    out = r.stdout.decode("utf-8")
    assert r.returncode == 1, r.stderr.decode("utf-8")
    lines = out.splitlines()
    assert lines[0].startswith(f"{program}: score 0.9286 (pass 1.00): ") and not lines[0].endswith("fail")
    sphere = _source_line(program, "glutSolidSphere")
    line = next(x for x in lines if x.startswith(f"{program}:{sphere}: sphere-on-table: "))
    assert re.search(r"[\u4e00-\u9fff]", line) and "0.500" in line, line
    hint = next(x for x in lines if x.startswith("hint: sphere-on-table: "))
    assert re.search(r"[\u4e00-\u9fff]", hint) and "0.500" in hint, hint


# -- the real window: what the rubric judged is what gcc + freeglut show ----------------------------------


def _window_and_ours(program: Path, display, tmp_path):
    import c_grab

    from tutor.cimport import import_c
    from tutor.render.headless import render_scene

    window = c_grab.grab(c_grab.build(program, tmp_path), display)
    scene = import_c(program).scene
    mine = render_scene(scene)
    assert mine.shape == window.shape
    close = (np.abs(window.astype(int) - mine.astype(int)).max(axis=2) <= 1).mean()
    assert close >= 0.999, f"{program.name}: {close:.4%} of pixels within 1/255"
    return window, scene


def test_the_real_window_is_as_dark_as_judged(display, tmp_path):
    from tutor.grading.criteria import exposure
    from tutor.lessons.scoring import Painter
    from tutor.grading.rubric import load_rubric, rubric_path

    window, scene = _window_and_ours(STUDENTS / "hw5_too_dark.c", display, tmp_path)
    limit = dict(next(c for c in load_rubric(rubric_path("hw5")).criteria if c.kind == "exposure").params)["min_mean"]
    mean, _, count = exposure(Painter(), scene)
    # the window's own pixels where objects are (it clears black: anything not black is an object's)
    drawn = window.max(axis=2) > 0
    luma = (window[drawn].astype(np.float64) @ np.array([0.2126, 0.7152, 0.0722])) / 255.0
    assert drawn.sum() > 0.05 * drawn.size
    assert mean < limit and luma.mean() < limit, (mean, luma.mean(), limit)


def test_the_real_window_cuts_what_was_judged_cut(display, tmp_path):
    for program, cut in (("hw5_camera_cuts.c", True), ("hw5_complete.c", False), ("hw5_s03_quads_box_rotate_camera.c", False),
                         ("hw5_s06_ortho_wide.c", False), ("hw5_s05_idle_rotated_teapot.c", False)):
        window, scene = _window_and_ours(STUDENTS / program, display, tmp_path)
        bg = np.round(np.array(scene.clear_color[:3]) * 255).astype(int)
        drawn = np.abs(window.astype(int) - bg).max(axis=2) > 2
        edges = np.concatenate([drawn[0], drawn[-1], drawn[:, 0], drawn[:, -1]])
        assert bool(edges.any()) == cut, f"{program}: {edges.sum()} edge pixels drawn"


def test_bench_grade_prints_programs_per_second():
    _gl_or_skip()
    r = subprocess.run([sys.executable, "-m", "tutor", "bench", "grade", "--programs", "4"], cwd=ROOT,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert re.search(r"^  \d+\.\d\d programs graded per second \(\d+\.\d\d s for the folder\)$", r.stdout, re.M), r.stdout
    assert re.search(r"^  \d+ passed, \d+ failed a criterion, \d+ did not import$", r.stdout, re.M)


def test_the_real_window_is_as_blown_out_as_judged(display, tmp_path):
    """hw5_s02: the table top scaled 0.1 high without GL_NORMALIZE is white in the program's own window too."""
    from tutor.grading.criteria import exposure
    from tutor.lessons.scoring import Painter

    window, scene = _window_and_ours(STUDENTS / "hw5_s02_glu_quadrics.c", display, tmp_path)
    _, clipped, _ = exposure(Painter(), scene)
    drawn = window.max(axis=2) > 0  # it clears black
    white = (window[drawn].min(axis=1) >= 250).mean()
    assert clipped > 0.2 and white > 0.2, (clipped, white)


def test_a_table_in_one_glbegin_splits_into_its_pieces():
    from tutor.grading.pieces import piece_labels

    quad = np.array([[0, 1, 2], [0, 2, 3]])
    p = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [5, 0, 0], [6, 0, 0], [6, 1, 0], [5, 1, 0]], dtype=np.float32)
    labels = piece_labels(np.concatenate([quad, quad + 4]), p)
    assert labels.tolist() == [0, 0, 1, 1]
    p[4] = p[2]  # the second quad now touches the first at a corner: one piece
    assert piece_labels(np.concatenate([quad, quad + 4]), p).tolist() == [0, 0, 0, 0]
