"""What ``tutor lesson list``, ``tutor exercise list``, ``check`` and ``measure`` print (the CLI calls these).

``check NAME SCENE...`` grades students' saved scenes: for each, one line with
the score, then one ``hint: FIELD_PATH: what is wrong`` line when it fails;
exit status 0 when every scene passes, 1 otherwise.  What they print is in the
current language (``tutor.i18n``, set by the CLI from ``--lang`` or the locale),
but each line's start stays ASCII for scripts and graders: ``SCENE: score N``,
``hint: FIELD_PATH:``, ``FILE: FIELD_PATH:``, ``SCENE: warning:``.
"""

from __future__ import annotations

import dataclasses
import sys
import tomllib

from ..i18n import N_, _, field_list, field_text
from ..scene import Scene, SceneError, get_path, scene_from_dict
from ..scene.fields import fmt_number
from ..scene.io import Problem
from .catalog import LESSONS
from .exercises import MAX_EXERCISE_BYTES, Exercise, changed_values, exercise_names, load_exercise

LESSON_LINE = N_("{number}  {title}  [{slide}]  scene: {scene}")
EXERCISE_LINE = N_("{name} lesson {lesson}  pass {score}  {title}  (editable: {fields})")
NOT_THIS_EXERCISE = N_("{path}: {field}: no such field here; this is not a scene of exercise {name}")
VERDICT = {True: N_("pass"), False: N_("fail")}
LOCKED = N_("{field} is {value}, but this exercise locks it at {locked}")
MORE_LOCKED = N_("... and {n} more locked fields changed")
MAX_LOCKED_LINES = 10


def list_lessons() -> int:
    for item in LESSONS:
        print(_(LESSON_LINE).format(number=f"{item.number:2d}", title=_(item.title), slide=item.slide,
                                    scene=item.scene))
    return 0


def list_exercises() -> int:
    for name in exercise_names():
        ex = load_exercise(name)
        print(_(EXERCISE_LINE).format(name=f"{name:16s}", lesson=f"{ex.lesson:2d}", score=f"{ex.pass_score:.2f}",
                                      title=_(ex.title), fields=field_list(ex.editable)))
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


def locked_changes(ex: Exercise, scene: Scene) -> list[tuple[str, object, object]]:
    """(field path, the scene's value, the locked value) for each field outside the exercise's editable
    ones that ``scene`` changed from its start; a vector (a color, a position) is one field."""
    kept = dataclasses.replace(ex.with_editable_from(scene), title=scene.title, notes=scene.notes)
    out: dict[str, tuple[object, object]] = {}
    for p in changed_values("", kept, scene):
        whole = p.rsplit("[", 1)[0] if p.endswith("]") else p
        try:
            vector = get_path(scene, whole) if whole != p else None
        except (KeyError, IndexError, TypeError):
            vector = None
        if isinstance(vector, tuple) and all(isinstance(v, (int, float)) for v in vector):
            p = whole
        if p not in out:
            out[p] = (get_path(scene, p), get_path(kept, p))
    return [(p, new, old) for p, (new, old) in out.items()]


def _value_text(value) -> str:
    """A field's value as the file writes it, cut at 60 characters (a whole light or object can be long)."""
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, (int, float)):
        text = fmt_number(value)
    elif isinstance(value, tuple) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        text = "(" + ", ".join(fmt_number(v) for v in value) + ")"
    else:
        text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _print_problems(source: str, problems, problem, file=None) -> None:
    for p in problems:
        print(problem(f"{source}: {p}"), file=file)


def check(name: str, files: list[str], problem=lambda line: line, read=None, rows=None) -> int:
    """Grade ``files`` against exercise ``name``; ``problem`` words a ``FILE: problem`` line of the
    loader in the current language (the CLI passes tutor.app.messages.problem).  ``read`` reads one
    file into a scene (default: a saved scene; tutor.grading passes one that imports C programs too);
    ``rows``, a list, gets one :class:`Graded` per file."""
    from .hints import hint
    from .scoring import Painter, score

    try:
        ex = load_exercise(name)
    except SceneError as e:
        _print_problems(e.source, e.problems, problem, sys.stderr)
        return 1
    painter = Painter()
    failed = 0
    rows = [] if rows is None else rows
    for path in files:
        try:
            scene = (read or read_student_scene)(path)
        except SceneError as e:
            failed += 1
            _print_problems(e.source, e.problems, problem, sys.stderr)
            rows.append(Graded(path, ex.name, 0.0, False, tuple(problem(f"{e.source}: {p}") for p in e.problems)))
            continue
        missing = _missing_fields(ex, scene)
        if missing:
            failed += 1
            print(_(NOT_THIS_EXERCISE).format(path=path, field=missing, name=ex.name), file=sys.stderr)
            rows.append(Graded(path, ex.name, 0.0, False, (_(NOT_THIS_EXERCISE).format(path=path, field=missing,
                                                                                        name=ex.name),)))
            continue
        m = score(painter, scene, ex.target)
        ok = m.score >= ex.pass_score
        print(f"{path}: score {m.score:.4f} (pass {ex.pass_score:.2f}): {_(VERDICT[ok])}")
        changes = locked_changes(ex, scene)
        for p, value, locked in changes[:MAX_LOCKED_LINES]:
            print(f"{path}: warning: " + _(LOCKED).format(field=field_text(p), value=_value_text(value),
                                                         locked=_value_text(locked)))
        if len(changes) > MAX_LOCKED_LINES:
            print(f"{path}: warning: " + _(MORE_LOCKED).format(n=len(changes) - MAX_LOCKED_LINES))
        said = []
        if not ok:
            failed += 1
            h = hint(painter, scene, ex.target, ex.scalar_fields())
            if h is not None:
                print(h.line(_))
                said.append(h.line(_))
        rows.append(Graded(path, ex.name, m.score, ok, tuple(said)))
    return 1 if failed else 0


@dataclasses.dataclass(frozen=True)
class Graded:
    """One graded file, as `exercise check --csv` writes it: what is missing or wrong, one text a problem."""

    file: str
    exercise: str
    score: float
    ok: bool
    problems: tuple[str, ...]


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
