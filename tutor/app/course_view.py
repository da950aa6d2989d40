"""The app's side of lessons and exercises: opening them, the target picture, checking a match.

The Lessons panel asks for these by request (``ui.request("lesson", 3)``);
:func:`do` carries them out on the app.  The target picture is drawn with the
views' renderer into a framebuffer of its own, at the screen view's size and
with the screen view's spin and zoom, so the two pictures stay side by side
and comparable; the score and the hint are computed at the scoring size
(:mod:`tutor.lessons.scoring`), whatever the window.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..i18n import _
from ..lessons.hints import hint_steps
from ..lessons.scoring import Painter, score
from ..scene import Scene
from ..steps import SLICE_S, run_for
from .state import display_scene
from .view_targets import Target

COMMANDS = ("lesson", "lesson_step", "exercise", "leave_exercise", "check", "check_now", "inspect_lesson")


def do(app, cmd: str, *args) -> None:
    course = app.course
    if cmd == "lesson":
        start_lesson(app, args[0])
    elif cmd == "lesson_step" and course.lesson is not None:
        course.step = max(0, min(args[0], len(course.lesson.steps) - 1))
        highlight(app)
    elif cmd == "exercise":
        start_exercise(app, args[0])
    elif cmd == "leave_exercise":
        course.leave()
        app.doc.lock = None
        app.ui.status = _("left the exercise: every field can be edited again")
    elif cmd == "check":  # the status shows for a frame first
        app.ui.status = _("checking your match against the target...")
        app.ui.request("check_now")
    elif cmd == "check_now":
        check(app)
    elif cmd == "inspect_lesson":
        inspect(app)


def start_lesson(app, number: int) -> None:
    course = app.course
    course.leave()
    app.doc.lock = None
    scene, name = course.lesson_scene(number)
    course.open_lesson(number)
    app.open_scene(scene, name)
    highlight(app)
    inspect(app)


def start_exercise(app, name: str) -> None:
    course = app.course
    ex = course.start(name)
    app.open_scene(ex.start, f"{ex.name} (exercise)")
    app.doc.lock = course.lock
    app.ui.highlight = ex.scalar_fields()
    app.ui.scroll_to = ex.editable[0]


def highlight(app) -> None:
    field = app.course.step_field()
    app.ui.highlight = () if field is None else (field,)
    app.ui.scroll_to = field


def inspect(app) -> None:
    """Point the inspector at the lesson's chosen pixel."""
    from .picking import pick

    item = app.course.lesson
    if item is None:
        return
    size = app.ui.view_sizes.get("screen", (400, 400))
    app.ui.pick = pick(app.display_scene(), item.pick, size)


@dataclass
class HintJob:
    """A hint being looked for, a slice of each frame (:func:`step_hint`)."""

    steps: object  # the generator of tutor.lessons.hints.hint_steps
    scene: Scene  # the student's scene it is for: any edit makes it moot
    exercise: str


def check(app) -> None:
    """Score the student's scene against the target and record it; when it fails, start looking for
    a hint (found over the next frames, see :func:`step_hint`)."""
    course = app.course
    ex = course.exercise
    if ex is None or app.ctx is None:
        return
    if getattr(app, "painter", None) is None:
        app.painter = Painter(app.ctx)
    try:
        m = score(app.painter, app.doc.scene, ex.target)
    finally:
        app.restore_gl()
    r = course.record(m.score, None)
    app.hint_job = None
    if not r.passed:
        fields = ex.scalar_fields()
        app.hint_job = HintJob(hint_steps(app.painter, app.doc.scene, ex.target, fields), app.doc.scene, ex.name)
        course.hint_progress = (0, len(fields))
    app.ui.status = _("{name}: score {score} ({verdict})").format(
        name=ex.name, score=f"{r.score:.3f}", verdict=_("pass") if r.passed else _("not yet"))


def step_hint(app, budget: float = SLICE_S) -> None:
    """Go on looking for the hint for up to ``budget`` seconds; record it when found.  An edit of the
    scene, or leaving the exercise, drops the search (its hint would be about another scene)."""
    job = getattr(app, "hint_job", None)
    if job is None:
        return
    course = app.course
    if course.exercise is None or course.exercise.name != job.exercise or app.doc.scene is not job.scene:
        app.hint_job = None
        course.hint_progress = None
        if course.exercise is not None and course.exercise.name == job.exercise:
            app.ui.status = _("the scene changed before a hint was found: check again for one")
        return
    try:
        done, value = run_for(job.steps, budget)
    except Exception as e:  # a GL failure while drawing the trials: said, and the search dropped
        app.hint_job = None
        course.hint_progress = None
        app.ui.status = _("no hint: {error}").format(error=f"{type(e).__name__}: {e}")
        return
    finally:
        app.restore_gl()
    if done:
        app.hint_job = None
        course.set_hint(value)
    elif value is not None:
        course.hint_progress = value


def target_texture(app) -> int | None:
    """The target picture's texture (drawn when its inputs change), or None outside an exercise."""
    ex = app.course.exercise
    size = app.view_pixels().get("screen")  # as the student's picture beside it: framebuffer pixels
    if ex is None or size is None or app.views is None or size[0] < 2 or size[1] < 2:
        return None
    scene = display_scene(ex.target, app.ui.spin, app.ui.zoom)
    key = (ex.name, size, app.ui.spin, app.ui.zoom)
    t = getattr(app, "target_view", None)
    if t is None or t.size != tuple(size):
        if t is not None:
            app.ctx.screen.use()
            t.release()
        t = app.target_view = Target(app.ctx, tuple(size))
        app.target_key = None
    if app.target_key != key:
        app.views.renderer.draw(scene, t.fbo)
        app.target_key = key
        app.restore_gl()
    return t.texture.glo


def release(app) -> None:
    t = getattr(app, "target_view", None)
    if t is not None:
        app.ctx.screen.use()
        t.release()
        app.target_view = None
    if getattr(app, "painter", None) is not None:
        app.painter.release()
        app.painter = None
