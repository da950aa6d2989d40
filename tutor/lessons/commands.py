"""What ``tutor lesson list``, ``tutor exercise list``, ``check`` and ``measure`` print (the CLI calls these).

``check NAME SCENE...`` grades students' saved scenes: for each, one line with
the score, then one ``hint: FIELD_PATH: what is wrong`` line when it fails;
exit status 0 when every scene passes, 1 otherwise.  Command-line output
stays English (it is for scripts).
"""

from __future__ import annotations

import dataclasses
import sys
import tomllib

from ..scene import Scene, SceneError, get_path, scene_from_dict
from ..scene.io import Problem
from .catalog import LESSONS
from .exercises import MAX_EXERCISE_BYTES, Exercise, exercise_names, load_exercise


def list_lessons() -> int:
    for item in LESSONS:
        print(f"{item.number:2d}  {item.title}  [{item.slide}]  scene: {item.scene}")
    return 0


def list_exercises() -> int:
    for name in exercise_names():
        ex = load_exercise(name)
        print(f"{name:16s} lesson {ex.lesson:2d}  pass {ex.pass_score:.2f}  {ex.title}  "
              f"(editable: {', '.join(ex.editable)})")
    return 0


def read_student_scene(path: str) -> Scene:
    """A student's saved scene (an exercise file's own [exercise] table is ignored); SceneError otherwise."""
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_EXERCISE_BYTES + 1)
        if len(data) > MAX_EXERCISE_BYTES:
            raise SceneError(path, [Problem("", f"file is more than {MAX_EXERCISE_BYTES} bytes")])
        doc = tomllib.loads(data.decode("utf-8-sig"))
    except OSError as e:
        raise SceneError(path, [Problem("", f"cannot be read: {e.strerror or e}")]) from None
    except (UnicodeDecodeError, tomllib.TOMLDecodeError, ValueError, RecursionError) as e:
        raise SceneError(path, [Problem("", f"not a scene file (TOML): {e}")]) from None
    doc.pop("exercise", None)
    scene, problems = scene_from_dict(doc)
    if problems:
        raise SceneError(path, problems)
    return scene


def _missing_fields(ex: Exercise, scene: Scene) -> str:
    """The first editable field the scene does not have ("" if it has them all)."""
    for p in ex.scalar_fields():
        try:
            get_path(scene, p)
        except (KeyError, IndexError, TypeError):
            return p
    return ""


def _locked_changed(ex: Exercise, scene: Scene) -> bool:
    kept = dataclasses.replace(ex.with_editable_from(scene), title=scene.title, notes=scene.notes)
    return kept != scene


def check(name: str, files: list[str]) -> int:
    from .hints import hint
    from .scoring import Painter, score

    try:
        ex = load_exercise(name)
    except SceneError as e:
        for p in e.problems:
            print(f"{e.source}: {p}", file=sys.stderr)
        return 1
    painter = Painter()
    failed = 0
    for path in files:
        try:
            scene = read_student_scene(path)
        except SceneError as e:
            failed += 1
            for p in e.problems:
                print(f"{path}: {p}", file=sys.stderr)
            continue
        missing = _missing_fields(ex, scene)
        if missing:
            failed += 1
            print(f"{path}: {missing}: no such field here; this is not a scene of exercise {ex.name}", file=sys.stderr)
            continue
        m = score(painter, scene, ex.target)
        ok = m.score >= ex.pass_score
        print(f"{path}: score {m.score:.4f} (pass {ex.pass_score:.2f}): {'pass' if ok else 'fail'}")
        if _locked_changed(ex, scene):
            print(f"{path}: warning: fields outside the exercise's editable ones ({', '.join(ex.editable)}) "
                  "differ from its start")
        if not ok:
            failed += 1
            h = hint(painter, scene, ex.target, ex.scalar_fields())
            if h is not None:
                print(h.line())
    return 1 if failed else 0


def measure(per_field: int, seed: int) -> int:
    """Random single-field perturbations of every exercise's target: how often the hint names the field."""
    from .perturb import trials
    from .scoring import Painter

    painter = Painter()
    results = trials(painter, [load_exercise(n) for n in exercise_names()], per_field, seed)
    for r in results:
        print(f"{r.exercise:16s} {r.path:40s} score {r.score:.3f}  hint: {r.named}{'' if r.hit else '   (missed)'}")
    hits = sum(r.hit for r in results)
    fails = sum(r.score < load_exercise(r.exercise).pass_score for r in results)
    print(f"the hint names the perturbed field in {hits} of {len(results)} perturbations "
          f"({hits / len(results):.1%}); {fails} of them fail the exercise's pass score")
    return 0
