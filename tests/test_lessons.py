"""Lessons and exercises: the catalog against the lecture, each exercise's target, start and perturbations,
the hint's rate of naming the perturbed field, the lock, progress and `tutor exercise check`."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tutor.lessons.catalog import LESSONS
from tutor.lessons.exercises import exercise_names, load_exercise
from tutor.scene import SceneError, get_path, load_scene, set_path

ROOT = Path(__file__).resolve().parent.parent
LECTURE = sorted((ROOT.parent / "shared" / "seed").glob("*.txt"))
NAMES = exercise_names()


@pytest.fixture(scope="module")
def painter():
    from tutor.lessons.scoring import Painter

    try:
        p = Painter()
        p.picture(load_scene("light"), (8, 8))
    except Exception as e:  # no EGL
        pytest.skip(f"no headless GL: {e}")
    yield p
    p.release()


def test_at_least_15_exercises_across_the_lessons():
    assert len(NAMES) >= 15
    lessons = {load_exercise(n).lesson for n in NAMES}
    assert lessons <= {item.number for item in LESSONS}
    assert len(lessons) >= 10


def test_at_least_10_lessons_in_the_lecture_order_each_with_2_to_4_steps():
    assert len(LESSONS) >= 10
    assert [item.number for item in LESSONS] == list(range(1, len(LESSONS) + 1))
    for item in LESSONS:
        assert 2 <= len(item.steps) <= 4, item.title
        assert item.text and item.observe and item.slide


@pytest.mark.skipif(not LECTURE, reason="the course lecture (../shared/seed) is not beside the repository")
def test_each_lesson_cites_a_heading_of_the_lecture():
    text = "".join(p.read_text(encoding="utf-8") for p in LECTURE)
    squash = re.sub(r"\s+", "", text)
    for item in LESSONS:
        for part in re.split(r" / |：(?=.)", item.slide):
            assert re.sub(r"\s+", "", part) in squash, f"lesson {item.number}: {part!r} is no heading of the lecture"


@pytest.mark.parametrize("item", LESSONS, ids=lambda item: str(item.number))
def test_each_lesson_opens_its_scene_and_its_steps_name_its_fields(item):
    from tutor.app.course import Course
    from tutor.app.picking import pick

    scene, _ = Course(None).lesson_scene(item.number)
    for step in item.steps:
        get_path(scene, step.field)  # KeyError: a step pointing at nothing
    assert pick(scene, item.pick, scene.size) is not None, "the inspector's point misses every object"


@pytest.mark.parametrize("name", NAMES)
def test_target_passes_and_start_fails(name, painter):
    from tutor.lessons.scoring import score

    ex = load_exercise(name)
    assert score(painter, ex.target, ex.target).score == 1.0
    start = score(painter, ex.start, ex.target)
    assert start.score < ex.pass_score, f"{name}: the start already passes ({start.score:.3f})"


@pytest.fixture(scope="module")
def trials(painter):
    from tutor.lessons.perturb import trials

    return trials(painter, [load_exercise(n) for n in NAMES], per_field=1, seed=2026)


def test_a_random_perturbation_of_any_editable_field_fails(trials):
    passing = [t for t in trials if t.score >= load_exercise(t.exercise).pass_score]
    assert not passing, "\n".join(f"{t.exercise}: {t.path} = {t.value} still scores {t.score:.3f}" for t in passing)
    fields = {(t.exercise, t.path) for t in trials}
    assert fields == {(n, p) for n in NAMES for p in load_exercise(n).scalar_fields()}


def test_the_hint_names_the_perturbed_field_in_at_least_90_percent(trials):
    hits = sum(t.hit for t in trials)
    rate = hits / len(trials)
    print(f"\nthe hint names the perturbed field in {hits} of {len(trials)} single-field perturbations "
          f"({rate:.1%}) across {len(NAMES)} exercises")
    for t in trials:
        if not t.hit:
            print(f"  missed: {t.exercise}: {t.path} = {t.value}, hint named {t.named}")
    assert rate >= 0.9


def test_the_hint_says_which_way_and_never_the_value(painter):
    from tutor.lessons.hints import hint

    ex = load_exercise("shininess")
    path = "objects[0].material.shininess"
    goal = get_path(ex.target, path)
    low = hint(painter, set_path(ex.target, path, goal / 4), ex.target, ex.scalar_fields())
    high = hint(painter, set_path(ex.target, path, min(128.0, goal * 2)), ex.target, ex.scalar_fields())
    assert (low.path, low.direction, high.path, high.direction) == (path, "too low", path, "too high")
    assert low.sentence().startswith("GL_SHININESS is too low: the highlight is wider")
    for h in (low, high):
        assert f"{goal:g}" not in h.line() and f"{goal:g}" not in h.sentence()
    assert hint(painter, ex.target, ex.target, ex.scalar_fields()) is None


def test_the_hint_follows_the_pictures_not_the_field_names(painter):
    """Two exercises whose editable fields are the same kinds of color: the hint names the one perturbed."""
    from tutor.lessons.hints import hint

    ex = load_exercise("equation-terms")
    for path, term in (("objects[0].material.ambient[0]", "ambient"), ("objects[0].material.specular[2]", "specular"),
                       ("objects[0].material.diffuse[1]", "diffuse")):
        h = hint(painter, set_path(ex.target, path, 0.95 - get_path(ex.target, path)), ex.target, ex.scalar_fields())
        assert (h.path, h.term) == (path, term)


def test_the_lock_refuses_other_fields_with_the_reason():
    from tutor.app.course import Course
    from tutor.app.state import Document, Edit

    course = Course(None)
    ex = course.start("shininess")
    doc = Document(ex.start)
    doc.lock = course.lock
    old = get_path(doc.scene, "lights[0].diffuse[0]")
    assert not doc.apply([Edit("lights[0].diffuse[0]", old, 0.5)])
    assert "lights[0].diffuse[0]: locked" in doc.error and "objects[0].material.shininess" in doc.error
    assert doc.scene is ex.start
    assert doc.apply([Edit("objects[0].material.shininess", 8.0, 20.0)])
    assert get_path(doc.scene, "objects[0].material.shininess") == 20.0
    gold = course.start("gold-teapot")
    doc = Document(gold.start)
    doc.lock = course.lock
    old = get_path(doc.scene, "objects[0].material.diffuse")
    assert doc.apply([Edit("objects[0].material.diffuse", old, (0.7, 0.6, 0.2, old[3]))])  # a color picker's edit
    assert not doc.apply([Edit("objects[0].material.diffuse", doc.scene.objects[0].material.diffuse, (0.7, 0.6, 0.2, 0.5))])
    assert "objects[0].material.diffuse[3]: locked" in doc.error  # alpha is never seen: never editable
    other = set_path(set_path(doc.scene, "lights[0].ambient", (0.3, 0.3, 0.3, 1.0)), "objects[0].material.shininess", 9.0)
    assert not doc.apply([Edit("", doc.scene, other)])  # a whole-scene edit is checked value by value
    assert "lights[0].ambient[0], lights[0].ambient[1], lights[0].ambient[2]: locked" in doc.error
    assert doc.apply([Edit("", doc.scene, gold.start)])  # back to the start changes only editable values


def test_progress_is_kept_in_the_settings_directory(tmp_path):
    from tutor.lessons.progress import Progress

    p = Progress(tmp_path)
    p.attempt("shininess", 0.4, False)
    p.attempt("shininess", 0.995, True)
    p.attempt("shininess", 0.5, False)
    again = Progress(tmp_path).get("shininess")
    assert (again.attempts, again.solved, again.best) == (3, True, 0.995)
    assert json.loads((tmp_path / "progress.json").read_text())["shininess"]["attempts"] == 3
    (tmp_path / "progress.json").write_text("[1, 2")
    assert Progress(tmp_path).get("shininess").attempts == 0


def test_an_exercise_file_with_a_bad_field_names_it(tmp_path):
    src = (ROOT / "presets" / "exercises" / "shininess.toml").read_text()
    (tmp_path / "shininess.target.toml").write_text((ROOT / "presets" / "exercises" / "shininess.target.toml").read_text())
    bad = tmp_path / "bad.toml"
    bad.write_text(src.replace('editable = ["objects[0].material.shininess"]', 'editable = ["objects[0].material.shine"]')
                   .replace('target = "shininess.target.toml"', 'target = "shininess.target.toml"'))
    with pytest.raises(SceneError) as e:
        load_exercise(str(bad))
    assert str(e.value.problems[0]) == "exercise.editable[0]: 'objects[0].material.shine' names no field of the scene"


def _tutor(*args):
    return subprocess.run([sys.executable, "-m", "tutor", *args], cwd=ROOT, capture_output=True, text=True, timeout=300)


def test_cli_lists_lessons_and_exercises():
    r = _tutor("lesson", "list")
    assert r.returncode == 0 and len(r.stdout.splitlines()) == len(LESSONS)
    r = _tutor("exercise", "list")
    rubrics = sorted(p.stem for p in (ROOT / "presets" / "rubrics").glob("*.toml"))
    assert rubrics == ["hw5"]  # the exercises, then the rubrics `exercise check` also grades against
    assert r.returncode == 0 and [line.split()[0] for line in r.stdout.splitlines()] == NAMES + rubrics
    assert r.stdout.splitlines()[-1].split()[1:4] == ["rubric", "pass", "1.00"]
    r = _tutor("lesson", "99")
    assert r.returncode == 1 and "lesson number 1.." in r.stderr
    import os

    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    r = subprocess.run([sys.executable, "-m", "tutor", "lesson", "3"], cwd=ROOT, capture_output=True, text=True,
                       timeout=60, env=env)
    assert r.returncode == 2 and "no display" in r.stderr  # the window's own message, not a traceback


def test_cli_check_grades_saved_scenes(tmp_path, painter):
    from tutor.scene import save_scene

    ex = load_exercise("gold-teapot")
    good, bad = tmp_path / "good.toml", tmp_path / "bad.toml"
    save_scene(ex.target, good)
    save_scene(set_path(ex.target, "objects[0].material.shininess", 10.0), bad)
    r = _tutor("exercise", "check", "gold-teapot", str(good))
    assert r.returncode == 0 and "score 1.0000" in r.stdout and "pass" in r.stdout and "hint:" not in r.stdout
    r = _tutor("exercise", "check", "gold-teapot", str(good), str(bad))
    assert r.returncode == 1
    hints = [line for line in r.stdout.splitlines() if line.startswith("hint: ")]
    assert hints == [h for h in hints if re.fullmatch(r"hint: [\w.\[\]]+: (too low|too high|wrong); .+", h)]
    assert hints and hints[0].startswith("hint: objects[0].material.shininess: too low")
    r = _tutor("exercise", "check", "no-such", str(good))
    assert r.returncode == 1 and "no such exercise" in r.stderr
    r = _tutor("exercise", "check", "gold-teapot", "presets/scenes/hw5.toml")  # objects[0].material is a name there
    assert r.returncode == 1 and r.stderr.strip() == ("presets/scenes/hw5.toml: objects[0].material.ambient[0]: no such "
                                                      "field here; this is not a scene of exercise gold-teapot")


def _marked_strings() -> set[str]:
    """Every string the lessons' code marks with _() or N_(), and each exercise's title and task."""
    import ast
    import tomllib

    out = set()
    for rel in ("tutor/lessons/catalog.py", "tutor/lessons/hints.py", "tutor/app/course.py",
                "tutor/app/panels/lessons.py", "tutor/app/panels/views.py"):
        for node in ast.walk(ast.parse((ROOT / rel).read_text(encoding="utf-8"))):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("_", "N_")
                    and node.args and isinstance(node.args[0], ast.Constant)):
                out.add(node.args[0].value)
    for name in NAMES:
        table = tomllib.loads(load_exercise(name).path.read_text(encoding="utf-8"))["exercise"]
        out |= {table["title"], table["task"]}
    return out


def test_every_lesson_and_exercise_text_has_its_chinese_translation():
    babel = pytest.importorskip("babel.messages.pofile")
    with open(ROOT / "tutor" / "locale" / "zh_CN" / "LC_MESSAGES" / "tutor.po", "rb") as f:
        catalog = babel.read_po(f)
    zh = {m.id: m.string for m in catalog if m.id}
    wanted = _marked_strings()
    assert wanted - set(zh) == set()
    for msgid in wanted:
        assert zh[msgid] and sorted(re.findall(r"\{[^}]*\}", msgid)) == sorted(re.findall(r"\{[^}]*\}", zh[msgid])), msgid
    assert all(item.title in zh and item.text in zh and all(s.text in zh for s in item.steps) for item in LESSONS)
