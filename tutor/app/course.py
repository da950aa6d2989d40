"""The window's lesson and exercise state, without any window: what the Lessons panel shows and asks for.

A :class:`Course` knows the lesson open (and its step), the exercise under way
(its target, what is locked, its last check) and the progress file in the
settings directory.  GL work (the target picture, the score) is done by the
app (:mod:`tutor.app.main`), which calls :meth:`Course.record` with the result.
No imgui, no GL here.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..i18n import _, field_list
from ..lessons.catalog import LESSONS, Lesson, lesson
from ..lessons.exercises import Exercise, exercise_names, load_exercise
from ..lessons.progress import Progress
from ..scene import Scene, load_scene


@dataclass
class Result:
    """The last check of the exercise: its score, whether it passed, and the hint (translated at display)."""

    score: float
    passed: bool
    hint: object | None  # a tutor.lessons.hints.Hint


class Course:
    def __init__(self, config: Path | None) -> None:
        self.progress = Progress(config)
        self.lesson: Lesson | None = None
        self.step = 0
        self.exercise: Exercise | None = None
        self.result: Result | None = None
        self.hint_progress: tuple[int, int] | None = None  # (fields tried, fields) while a hint is looked for
        self._names: list[str] | None = None

    @property
    def lessons(self) -> tuple[Lesson, ...]:
        return LESSONS

    def exercise_names(self) -> list[str]:
        if self._names is None:
            self._names = exercise_names()
        return self._names

    def exercises_of(self, number: int) -> list[Exercise]:
        return [e for e in (load_exercise(n) for n in self.exercise_names()) if e.lesson == number]

    def lesson_scene(self, number: int) -> tuple[Scene, str]:
        """The scene lesson ``number`` opens, and the name it is opened under."""
        item = lesson(number)
        if item.scene.startswith("exercise:"):
            ex = load_exercise(item.scene.split(":", 1)[1])
            return ex.start, f"{ex.name} (lesson {number})"
        return load_scene(item.scene), item.scene

    def open_lesson(self, number: int) -> None:
        self.lesson = lesson(number)
        self.step = 0

    def step_field(self) -> str | None:
        if self.lesson is None:
            return None
        return self.lesson.steps[min(self.step, len(self.lesson.steps) - 1)].field

    def start(self, name: str) -> Exercise:
        self.exercise = load_exercise(name)
        self.result = None
        self.hint_progress = None
        if self.lesson is None or self.lesson.number != self.exercise.lesson:
            self.open_lesson(self.exercise.lesson)
        return self.exercise

    def leave(self) -> None:
        self.exercise = None
        self.result = None
        self.hint_progress = None

    def lock(self, edit) -> str | None:
        """Why ``edit`` (a tutor.app.state.Edit) is refused (None: allowed); the Document's lock in an exercise."""
        if self.exercise is None:
            return None
        locked = self.exercise.locked(edit.path, edit.old, edit.new)
        if not locked:
            return None
        shown = field_list(locked[:3]) + (", ..." if len(locked) > 3 else "")
        return _("{path}: locked in this exercise; you may change: {fields}").format(
            path=shown, fields=field_list(self.exercise.editable))

    def record(self, score: float, hint) -> Result:
        ex = self.exercise
        assert ex is not None
        passed = score >= ex.pass_score
        self.progress.attempt(ex.name, score, passed)
        self.result = Result(score, passed, None if passed else hint)
        self.hint_progress = None
        return self.result

    def set_hint(self, hint) -> None:
        """The hint for the last check, found after it (None: no single change helps)."""
        self.hint_progress = None
        if self.result is not None and not self.result.passed:
            self.result = Result(self.result.score, False, hint)

    def solved_count(self) -> tuple[int, int]:
        names = self.exercise_names()
        return sum(self.progress.get(n).solved for n in names), len(names)
