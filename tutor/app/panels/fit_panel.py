"""The "Fit to truth" button of the Speed vs accuracy window, its progress, and what the fit did.

A plain function of the state: it only requests ``fit_scene`` (applied by
:mod:`tutor.app.fit_window`, one undoable edit).
"""

from __future__ import annotations

from imgui_bundle import imgui

from ...i18n import _
from ..fit_window import progress
from ..state import UiState
from .widgets import DIM, ERROR


def controls(ui: UiState) -> None:
    running = ui.fit_progress is not None
    imgui.begin_disabled(running)
    if imgui.button(_("Fit to truth") + "###FitToTruth"):
        ui.request("fit_scene")
        ui.status = _("Fit to truth: measuring ...")
    imgui.end_disabled()
    ui.widget_ids["fit_to_truth"] = imgui.get_item_id()
    imgui.set_item_tooltip(_("tutor fit in the window: the fewest slices and stacks of each curved solid and the "
                             "cheaper shading for which the whole scene stays within 2/255 of the ray-cast truth on "
                             "98% of its pixels at the scene's size; the other shapes keep their meshes. One undoable "
                             "edit."))
    if running:
        imgui.same_line()
        fraction, label = progress(ui.fit_progress[0])
        fraction = max(fraction, ui.fit_progress[1]) if len(ui.fit_progress) > 1 else fraction
        imgui.progress_bar(fraction, imgui.ImVec2(-1, 0), label)
    note = ui.fit_note
    if note is not None:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(ERROR if note.get("error") else DIM, note["text"])
        imgui.pop_text_wrap_pos()
