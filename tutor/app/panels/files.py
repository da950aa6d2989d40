"""Menus and modal dialogs: open, save, recent files, presets (by title), export C, screenshot, autosave;
the file dialogs themselves are tutor.app.dialogs."""

from __future__ import annotations

from imgui_bundle import imgui

from ...scene import Scene, presets
from .. import dialogs as file_dialogs
from ..state import Edit, UiState
from .widgets import ERROR

OPEN, SAVE_AS, EXPORT, PNG = (k.title for k in (file_dialogs.OPEN, file_dialogs.SAVE_AS, file_dialogs.EXPORT,
                                                 file_dialogs.PNG))
PROBLEMS, AUTOSAVE = "Cannot open", "Restore autosave?"


def menus(scene: Scene, ui: UiState, can_undo: bool, can_redo: bool) -> list[Edit]:
    if imgui.begin_menu("File"):
        if imgui.menu_item("Open...", "Ctrl+O", False)[0]:
            ui.popup = OPEN
        if imgui.begin_menu("Open preset"):
            for name in presets.scene_names():
                if imgui.menu_item(f"{presets.scene_title(name)}##{name}", name, False)[0]:
                    ui.request("open", name)
            imgui.end_menu()
        if imgui.begin_menu("Recent", bool(ui.recent)):
            for path in ui.recent:
                if imgui.menu_item(path, "", False)[0]:
                    ui.request("open", path)
            imgui.end_menu()
        imgui.separator()
        if imgui.menu_item("Save", "Ctrl+S", False)[0]:
            ui.request("save", None)
        if imgui.menu_item("Save as...", "", False)[0]:
            ui.popup = SAVE_AS
        if imgui.menu_item("Export C...", "", False)[0]:
            ui.popup = EXPORT
        if imgui.menu_item("Save screen view as PNG...", "", False)[0]:
            ui.popup = PNG
        imgui.separator()
        if imgui.menu_item("Reset lighting to GL defaults", "", False)[0]:
            ui.request("reset_defaults")
        imgui.end_menu()
    if imgui.begin_menu("Edit"):
        if imgui.menu_item("Undo", "Ctrl+Z", False, can_undo)[0]:
            ui.request("undo")
        if imgui.menu_item("Redo", "Ctrl+Shift+Z", False, can_redo)[0]:
            ui.request("redo")
        imgui.end_menu()
    return []


def dialogs(scene: Scene, ui: UiState) -> list[Edit]:
    if ui.popup:
        if ui.popup in file_dialogs.KINDS:
            file_dialogs.start(file_dialogs.KINDS[ui.popup], ui)
        else:
            imgui.open_popup(ui.popup)
        ui.popup = ""
    file_dialogs.poll(ui)
    for kind in file_dialogs.KINDS.values():
        file_dialogs.typed(kind, ui)
    if imgui.begin_popup_modal(PROBLEMS, None, imgui.WindowFlags_.always_auto_resize)[0]:
        imgui.text("The scene was not opened; the open scene is unchanged.")
        for p in ui.file_problems[:40]:
            imgui.text_colored(ERROR, p)
        if len(ui.file_problems) > 40:
            imgui.text(f"... and {len(ui.file_problems) - 40} more")
        if imgui.button("OK##problems") or imgui.is_key_pressed(imgui.Key.escape):
            ui.file_problems = []
            imgui.close_current_popup()
        imgui.end_popup()
    if imgui.begin_popup_modal(AUTOSAVE, None, imgui.WindowFlags_.always_auto_resize)[0]:
        imgui.text("The last session ended with unsaved changes, autosaved.")
        offer = ui.autosave_offer
        if offer is not None:
            imgui.text(f"Autosaved scene: {offer.title or '(untitled)'}")
        if imgui.button("Restore"):
            ui.request("restore_autosave")
            imgui.close_current_popup()
        imgui.same_line()
        if imgui.button("Discard"):
            ui.request("discard_autosave")
            imgui.close_current_popup()
        imgui.end_popup()
    return []
