"""Hostile files from grammars (hypothesis, tutor.bench.fuzz) held to the budget, in the ``ci`` profile.

The ``ci`` profile is fixed-seed (derandomize) and short; ``tutor bench fuzz [--seconds S]``
runs the same grammars and checks in the ``long`` profile.  Set TUTOR_FUZZ_PROFILE=long to
run this file with the long profile's settings instead.

- TOML: a valid scene with one to three of its fields (or new keys) replaced by a hostile value
  (nesting hundreds deep, numbers at and beyond float32's and float64's ranges, nan and inf,
  huge integers, wrong types, control characters, long strings, counts over the limits), and
  saved scenes with a few bytes damaged.  A scene that loads also renders (both views).
- OBJ/MTL: hostile numbers and indices, many faces, long lines, many ``mtllib`` lines.
- C: GLUT programs whose display callback makes hostile GL calls, loops, recursion, deep
  nesting, long expressions and macro chains.

Each case ends within the budget, raises only the tutor's own errors with one-line
messages, and loses nothing (tutor.bench.fuzz.check_case says how each is checked).
"""

from __future__ import annotations

import os

import pytest
from hypothesis import event, given, settings
from hypothesis import strategies as st

from tutor.bench import fuzz
from tutor.codegen import program_text
from tutor.scene import SceneError, dumps_scene, load_scene, parse_scene

PROFILE = os.environ.get("TUTOR_FUZZ_PROFILE", "ci")
GRAMMARS = fuzz.grammars(PROFILE)


def profile(ci_examples: int):
    """The profile's settings; in ``ci``, ``ci_examples`` cases (the whole file runs in well under 40 s)."""
    base = settings.get_profile(PROFILE)
    return settings(base, max_examples=ci_examples) if PROFILE == "ci" else base


@pytest.fixture(scope="module")
def offscreen():
    from tutor.render.headless import Offscreen

    off = Offscreen(24, 16)
    yield off
    off.release()


@profile(100)
@given(case=GRAMMARS["toml"])
def test_hostile_scene_files_keep_the_budget_and_render(offscreen, case):
    out = fuzz.check_case("toml", case)
    event(out.result)
    if out.result == "loaded":
        scene = parse_scene(case["scene.toml"], "fuzz.toml")
        for view in ("screen", "world"):
            offscreen.render(scene, view=view)


@profile(100)
@given(base=st.sampled_from(fuzz.BASES), edits=st.lists(st.tuples(st.floats(0, 1), st.binary(min_size=0, max_size=4)),
                                                        min_size=1, max_size=4))
def test_damaged_bytes_give_the_scene_or_one_line_problems(base, edits):
    """A saved scene with a few bytes replaced: not UTF-8, NULs, a cut string, a stray bracket."""
    data = bytearray(dumps_scene(load_scene(base)).encode("utf-8"))
    for where, new in edits:
        k = int(where * len(data))
        data[k:k + len(new)] = new
    try:
        scene = parse_scene(bytes(data), "damaged.toml")
    except SceneError as e:
        assert e.problems and all("\n" not in str(p) for p in e.problems)
        return
    assert parse_scene(dumps_scene(scene), "again.toml") == scene
    program_text(scene)


@profile(70)
@given(case=GRAMMARS["obj"])
def test_hostile_obj_and_mtl_files_keep_the_budget(case):
    event(fuzz.check_case("obj", case).result)


@profile(50)
@given(case=GRAMMARS["c"])
def test_hostile_c_programs_keep_the_budget(case):
    event(fuzz.check_case("c", case).result)


def test_the_check_fails_a_case_over_the_budget_or_with_a_foreign_exception(tmp_path, monkeypatch):
    """The property can fail: a load past its deadline, and an exception not the tutor's own."""
    # a loop the step limit (1,000,000) ends after seconds: glRotatef's 10,000-transform limit ends its
    # loop within 0.5 s now, since import-c starts faster
    loop = ("#include <GL/glut.h>\nstatic void display(void) { int i = 0; for (;;) i = i + 1; }\n"
            "int main(int argc, char **argv) { glutInit(&argc, argv); glutCreateWindow(\"x\"); "
            "glutDisplayFunc(display); glutMainLoop(); return 0; }\n")
    with pytest.raises(AssertionError, match="over the budget"):
        fuzz.check_case("c", {"prog.c": loop}, budget_s=0.5)
    import tutor.scene as scene_pkg

    def boom(path):
        raise KeyError("x")

    monkeypatch.setattr(scene_pkg, "load_scene", boom)
    with pytest.raises(KeyError):
        fuzz.check_case("toml", {"scene.toml": "format = 1\n"})


def test_the_ci_profile_is_fixed_and_leaves_out_only_the_known_gaps():
    ci = settings.get_profile("ci")
    assert ci.derandomize and ci.database is None
    assert fuzz.KNOWN_GAPS == {}  # ci holds the endless programs, macro bombs and numbers beyond float32 too
