"""`tutor exercise check NAME FILE... [--csv FILE]`: students' programs (and saved scenes) graded.

Each argument is a scene file, a C program (``.c``; ``.cpp``, ``.cc``, ``.cxx`` too, which import-c reads
when they are C) or a folder, whose ``.c`` and ``.cpp`` files are graded in sorted order.  A program is read
through import-c (:func:`tutor.cimport.import_c`) and graded like a saved scene: against the exercise's
target (tutor.lessons.commands.check), or against the rubric ``NAME`` (presets/rubrics/NAME.toml).  A
program that does not import is a failed row with its ``FILE:LINE:`` error; whatever one program does, the
others are still graded.  What it prints is in the current language, each line's start kept ASCII:
``FILE: score N (pass P): ...``, ``FILE:LINE: CRITERION: ...``, ``hint: CRITERION: ...``.
"""

from __future__ import annotations

import csv
import dataclasses
import sys
from pathlib import Path

from ..cimport import CImportError, import_c
from ..i18n import N_, _
from ..lessons import commands
from ..lessons.commands import VERDICT, Graded
from ..lessons.scoring import Painter
from ..scene import SceneError
from ..scene.io import Problem
from . import criteria
from ..lessons.exercises import exercise_path
from .rubric import Rubric, load_rubric, rubric_names, rubric_path

C_SUFFIXES = (".c", ".cpp", ".cc", ".cxx")
FOLDER_SUFFIXES = (".c", ".cpp")
CSV_COLUMNS = ("file", "exercise", "score", "result", "problems")
NO_PROGRAMS = N_("{folder}: no .c or .cpp files in this folder")
CANNOT_GRADE = N_("the grader cannot measure this ({error})")
CSV_WRITTEN = N_("{csv}: {n} rows")
NO_SUCH = N_("{name}: no such rubric either (rubrics: {rubrics})")
RUBRIC_LINE = N_("{name} rubric    pass {score}  {title}  (criteria: {criteria})")


def list_rubrics() -> int:
    """`tutor exercise list`'s rubric lines, after the exercises': name, pass score, title, criteria."""
    for name in rubric_names():
        r = load_rubric(rubric_path(name))
        print(_(RUBRIC_LINE).format(name=f"{name:16s}", score=f"{r.pass_score:.2f}", title=r.title,
                                    criteria=", ".join(c.name for c in r.criteria)))
    return 0


def expand(args: list[str]) -> list[str]:
    """The files to grade: each folder's .c and .cpp files (sorted by name), the other arguments as given."""
    out: list[str] = []
    for a in args:
        p = Path(a)
        if p.is_dir():
            found = sorted(str(q) for q in p.iterdir() if q.suffix.lower() in FOLDER_SUFFIXES and q.is_file())
            if not found:
                print(_(NO_PROGRAMS).format(folder=a), file=sys.stderr)
            out += found
        else:
            out.append(a)
    return out


def read(path: str, warnings: list | None = None):
    """(the scene, its source lines or None): a C program through import-c, anything else as a saved scene;
    :class:`SceneError` (its source ``FILE:LINE``) for a program that does not import.  import-c's warnings
    (``FILE:LINE: warning: ...``: what the tutor does not model) go to ``warnings`` if given."""
    if Path(path).suffix.lower() not in C_SUFFIXES:
        return commands.read_student_scene(path), None
    try:
        done = import_c(path)
    except CImportError as e:
        where = f"{e.program}:{e.line}" if e.line else e.program
        raise SceneError(where, [Problem("", e.what)]) from None
    except Exception as e:  # noqa: BLE001 - one program never stops the others: its row says what happened
        raise SceneError(path, [Problem("", f"import-c failed ({type(e).__name__}: {e})")]) from None
    if warnings is not None:
        warnings += done.warnings
    return done.scene, done.lines


def _read_warning(path: str):
    """A scene for commands.check, import-c's warnings printed to stderr."""
    said: list[str] = []
    scene = read(path, said)[0]
    for w in said:
        print(w, file=sys.stderr)
    return scene


def check(name: str, args: list[str], problem=lambda line: line, csv_path: str | None = None) -> int:
    """Grade every program of ``args`` against the rubric or the exercise ``name``; rc 0 when all pass."""
    files = expand(args)
    rows: list[Graded] = []
    found = rubric_path(name)
    if found is None:
        rc = commands.check(name, files, problem, read=_read_warning, rows=rows)
        if not exercise_path(name).is_file():  # the exercise loader said "no such exercise": nor a rubric
            print(_(NO_SUCH).format(name=name, rubrics=", ".join(rubric_names())), file=sys.stderr)
            return 1
    else:
        try:
            rubric = load_rubric(found)
        except SceneError as e:
            for p in e.problems:
                print(problem(f"{e.source}: {p}"), file=sys.stderr)
            return 1
        rc = grade_rubric(rubric, files, problem, rows)
    if csv_path is not None:
        write_csv(csv_path, rows)
        print(_(CSV_WRITTEN).format(csv=csv_path, n=len(rows)), file=sys.stderr)
    return rc if files else 1


def grade_rubric(rubric: Rubric, files: list[str], problem, rows: list[Graded]) -> int:
    painter = Painter()
    failed = 0
    for path in files:
        warned: list[str] = []
        try:
            scene, lines = read(path, warned)
        except SceneError as e:
            failed += 1
            said = tuple(problem(f"{e.source}: {p}") for p in e.problems)
            for line in said:
                print(line, file=sys.stderr)
            rows.append(Graded(path, rubric.name, 0.0, False, said))
            continue
        for w in warned:
            print(w, file=sys.stderr)
        row = grade_scene(rubric, painter, path, scene, lines)
        if not row.ok and warned:  # what the tutor did not model may be why: the teacher reads it beside the fails
            row = dataclasses.replace(row, problems=row.problems + tuple(warned))
        failed += not row.ok
        rows.append(row)
    return 1 if failed else 0


def verdicts(rubric: Rubric, painter, scene, lines) -> list[criteria.Verdict]:
    """Every criterion's verdict; a criterion that cannot be measured on this scene fails, saying why."""
    try:
        ctx = criteria.Context(scene, lines, rubric, painter)
    except Exception as e:  # noqa: BLE001 - a scene the geometry refuses is this program's fail, not the run's
        return [criteria.Verdict(c.name, False, (CANNOT_GRADE, {"error": f"{type(e).__name__}: {e}"}), None)
                for c in rubric.criteria]
    out = []
    for c in rubric.criteria:
        try:
            out.append(criteria.judge(ctx, c))
        except Exception as e:  # noqa: BLE001 - as above
            out.append(criteria.Verdict(c.name, False, (CANNOT_GRADE, {"error": f"{type(e).__name__}: {e}"}), None))
    return out


def grade_scene(rubric: Rubric, painter, path: str, scene, lines) -> Graded:
    """One program's lines printed (its score, each criterion, a hint for each failed one) and its row."""
    found = verdicts(rubric, painter, scene, lines)
    total = sum(c.weight for c in rubric.criteria)
    got = sum(c.weight for c, v in zip(rubric.criteria, found) if v.ok)
    score = got / total if total > 0 else 1.0
    ok = score >= rubric.pass_score - 1e-9
    print(f"{path}: score {score:.4f} (pass {rubric.pass_score:.2f}): {_(VERDICT[ok])}")
    problems = []
    for v in found:
        where = f"{path}:{v.line}" if v.line else path
        print(f"{where}: {v.name}: {_(VERDICT[v.ok])}: {v.text(_)}")
        if not v.ok:
            problems.append(f"{v.name}: {where}: {v.text(_)}")
    for v in found:
        if not v.ok and v.todo is not None:
            print(f"hint: {v.name}: {v.hint(_)}")
    return Graded(path, rubric.name, score, ok, tuple(problems))


def write_csv(path: str, rows: list[Graded]) -> None:
    """One row per program: file, exercise, score, result (pass | fail: ASCII for scripts), problems (each
    ``CRITERION: FILE:LINE: what``, then for a failed program import-c's ``FILE:LINE: warning: ...`` lines,
    joined by `` | ``).  UTF-8 with a byte-order mark, which spreadsheets
    take as UTF-8 (Chinese text and names stay readable)."""
    with open(path, "w", encoding="utf-8-sig", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for r in rows:
            w.writerow([r.file, r.exercise, f"{r.score:.4f}", "pass" if r.ok else "fail", " | ".join(r.problems)])
