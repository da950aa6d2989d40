"""The Lessons panel: the lecture's order, each lesson's steps, its exercises, the score and the hint.

Every text a student reads goes through ``_`` (the lessons' own texts are
marked in tutor.lessons.catalog and the exercise files; see tutor/lessons/zh_CN.po).
The panel only asks: opening a lesson, a step, an exercise, a check are
requests the app carries out (tutor.app.course_view).
"""

from __future__ import annotations

from imgui_bundle import imgui

from ...i18n import _, field_list
from ...scene import Scene
from ..state import Edit, UiState
from .widgets import DIM, ERROR, NUMBER, same_line_if_fits

PASS = imgui.ImVec4(0.45, 0.95, 0.55, 1.0)


def _progress(course, number: int) -> str:
    """"  (1/3)": the lesson's exercises solved, of all; "" for a lesson without exercises."""
    names = [e.name for e in course.exercises_of(number)]
    return f"  ({sum(course.progress.get(n).solved for n in names)}/{len(names)})" if names else ""


def _lesson_picker(ui: UiState) -> None:
    course = ui.course
    solved, total = course.solved_count()
    current = course.lesson.number if course.lesson is not None else 0
    labels = [f"{item.number}. {_(item.title)}{_progress(course, item.number)}" for item in course.lessons]
    open_label = _("Open")
    style = imgui.get_style()
    room = imgui.get_content_region_avail().x  # the combo narrows to leave room for "Open" in a narrow panel
    if current == 0:
        room -= imgui.calc_text_size(open_label).x + style.frame_padding.x * 2 + style.item_spacing.x
    imgui.set_next_item_width(max(min(imgui.get_font_size() * 16, room), imgui.get_font_size() * 6))
    changed, new = imgui.combo("##lesson", max(current - 1, 0), labels)
    ui.widget_ids["lesson:combo"] = imgui.get_item_id()
    if changed:
        ui.request("lesson", new + 1)
    if current == 0:
        same_line_if_fits(imgui.calc_text_size(open_label).x + style.frame_padding.x * 2)
        if imgui.small_button(open_label):
            ui.request("lesson", new + 1)
    count = _("exercises solved: {solved} of {total}").format(solved=solved, total=total)
    same_line_if_fits(imgui.calc_text_size(count).x)
    imgui.text_colored(DIM, count)


def _steps(ui: UiState) -> None:
    course = ui.course
    item = course.lesson
    imgui.text_colored(DIM, _("Slide: {heading}").format(heading=item.slide))
    imgui.push_text_wrap_pos(0.0)
    imgui.text_unformatted(_(item.text))
    imgui.pop_text_wrap_pos()
    imgui.separator()
    imgui.text(_("Try this:"))
    for i, step in enumerate(item.steps):
        here = i == course.step
        if imgui.radio_button(f"{i + 1}##step{i}", here):
            ui.request("lesson_step", i)
        ui.widget_ids[f"lesson:step{i}"] = imgui.get_item_id()
        imgui.same_line()
        imgui.push_text_wrap_pos(0.0)
        if here:
            imgui.text_colored(NUMBER, _(step.text))
        else:
            imgui.text_unformatted(_(step.text))
        imgui.pop_text_wrap_pos()
    imgui.text_colored(DIM, _("Observe:"))
    imgui.same_line()
    imgui.push_text_wrap_pos(0.0)
    imgui.text_unformatted(_(item.observe))
    imgui.pop_text_wrap_pos()
    if imgui.small_button(_("Point the inspector there")):
        ui.request("inspect_lesson")


def _exercise_list(ui: UiState) -> None:
    course = ui.course
    exercises = course.exercises_of(course.lesson.number)
    if not exercises:
        return
    imgui.separator()
    imgui.text(_("Exercises: match the target"))
    for ex in exercises:
        rec = course.progress.get(ex.name)
        if imgui.small_button(_("Start") + f"##ex-{ex.name}"):
            ui.request("exercise", ex.name)
        ui.widget_ids[f"exercise:{ex.name}"] = imgui.get_item_id()
        mark = _("solved") if rec.solved else (_("{n} attempts").format(n=rec.attempts) if rec.attempts else _("new"))
        same_line_if_fits(imgui.calc_text_size(f"[{mark}]").x)
        imgui.text_colored(PASS if rec.solved else DIM, f"[{mark}]")
        imgui.same_line()
        imgui.push_text_wrap_pos(0.0)
        imgui.text_unformatted(_(ex.title))
        imgui.pop_text_wrap_pos()


def _exercise(ui: UiState) -> None:
    course = ui.course
    ex = course.exercise
    imgui.text_colored(NUMBER, _("Exercise: {title}").format(title=_(ex.title)))
    imgui.push_text_wrap_pos(0.0)
    imgui.text_unformatted(_(ex.task))
    imgui.text_colored(DIM, _("You may change: {fields}. The target is drawn beside your screen view.").format(
        fields=field_list(ex.editable)))
    imgui.pop_text_wrap_pos()
    if imgui.button(_("Check my match")):
        ui.request("check")
    ui.widget_ids["exercise:check"] = imgui.get_item_id()
    leave = _("Leave the exercise")
    same_line_if_fits(imgui.calc_text_size(leave).x + imgui.get_style().frame_padding.x * 2)
    if imgui.small_button(leave):
        ui.request("leave_exercise")
    rec = course.progress.get(ex.name)
    attempts = _("attempts {n}, best {best:.1%}").format(n=rec.attempts, best=rec.best)
    same_line_if_fits(imgui.calc_text_size(attempts).x)
    imgui.text_colored(DIM, attempts)
    r = course.result
    if r is not None:
        text = _("score {score:.1%} of the pixels within 2/255 (pass: {need:.0%})").format(score=r.score, need=ex.pass_score)
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(PASS if r.passed else ERROR, (_("Solved!") + " " if r.passed else "") + text)
        imgui.pop_text_wrap_pos()
        if r.hint is not None:
            imgui.push_text_wrap_pos(0.0)
            imgui.text_unformatted(_("Hint: ") + r.hint.sentence(_))
            imgui.pop_text_wrap_pos()
        elif course.hint_progress is not None:
            done, total = course.hint_progress
            imgui.progress_bar(done / max(total, 1), imgui.ImVec2(imgui.get_font_size() * 12, 0),
                               _("looking for a hint: field {n} of {total}").format(n=done + 1, total=total))
    if course.progress.error:
        imgui.text_colored(ERROR, course.progress.error)


def show(scene: Scene, ui: UiState) -> list[Edit]:
    course = ui.course
    if course is None:
        return []
    _lesson_picker(ui)
    if course.lesson is None:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_unformatted(_("The lecture, one lesson at a time: pick a lesson to open its scene, follow its "
                                 "steps, then match the targets of its exercises."))
        imgui.pop_text_wrap_pos()
        return []
    if course.exercise is not None:
        _exercise(ui)
        imgui.separator()
    _steps(ui)
    _exercise_list(ui)
    return []
