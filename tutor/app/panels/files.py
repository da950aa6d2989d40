"""Menus and modal dialogs: open, save, recent files, presets (by title), export C, screenshot, autosave,
the unsaved-changes question before an Open, and notices (autosave off, an autosave moved aside); the
file dialogs themselves are tutor.app.dialogs."""

from __future__ import annotations

from imgui_bundle import imgui

from ...i18n import N_, _
from ...scene import Scene, presets
from .. import dialogs as file_dialogs
from .. import messages
from ..commands import key_label
from ..state import Edit, UiState
from .widgets import ERROR

OPEN, SAVE_AS, EXPORT, PNG = (k.title for k in (file_dialogs.OPEN, file_dialogs.SAVE_AS, file_dialogs.EXPORT,
                                                 file_dialogs.PNG))
PROBLEMS, AUTOSAVE = N_("Cannot open"), N_("Restore autosave?")
IMPORT = file_dialogs.IMPORT.title
UNSAVED, NOTICE = N_("Unsaved changes"), N_("Notice")
LOADING = N_("Opening")


def title(name: str) -> str:
    """A modal's title in the current language; its imgui id stays the English ``name``."""
    return f"{_(name)}###{name}"


def menus(scene: Scene, ui: UiState, can_undo: bool, can_redo: bool) -> list[Edit]:
    if imgui.begin_menu(_("File")):
        if imgui.menu_item(_("Open..."), "Ctrl+O", False)[0]:
            ui.popup = OPEN
        if imgui.begin_menu(_("Open preset")):
            for name in presets.scene_names():
                if imgui.menu_item(f"{_(presets.scene_title(name))}##{name}", name, False)[0]:
                    ui.request("open", name)
            imgui.end_menu()
        if imgui.begin_menu(_("Recent"), bool(ui.recent)):
            for path in ui.recent:
                if imgui.menu_item(path, "", False)[0]:
                    ui.request("open", path)
            imgui.end_menu()
        if imgui.menu_item(_("Import model..."), "", False)[0]:  # an .obj as the selected object
            ui.popup = IMPORT
        imgui.separator()
        if imgui.menu_item(_("Save"), "Ctrl+S", False)[0]:
            ui.request("save", None)
        if imgui.menu_item(_("Save as..."), "", False)[0]:
            ui.popup = SAVE_AS
        if imgui.menu_item(_("Export C..."), "", False)[0]:
            ui.popup = EXPORT
        if imgui.menu_item(_("Save screen view as PNG..."), "", False)[0]:
            ui.popup = PNG
        imgui.separator()
        if imgui.menu_item(_("Reset lighting to GL defaults"), "", False)[0]:
            ui.request("reset_defaults")
        if imgui.menu_item(_("Reset to the scene as opened"), key_label("reset_opened"), False)[0]:
            ui.request("reset_opened")
        imgui.separator()
        if imgui.menu_item(_("Quit"), key_label("quit"), False)[0]:
            ui.request("quit")
        imgui.end_menu()
    if imgui.begin_menu(_("Edit")):
        if imgui.menu_item(_("Undo"), "Ctrl+Z", False, can_undo)[0]:
            ui.request("undo")
        if imgui.menu_item(_("Redo"), "Ctrl+Shift+Z", False, can_redo)[0]:
            ui.request("redo")
        imgui.separator()
        if imgui.menu_item(_("Swap the selected light before/after gluLookAt"), key_label("swap_frame"), False,
                           bool(scene.lights))[0]:
            ui.request("swap_frame")
        imgui.end_menu()
    return []


def _unsaved_dialog(ui: UiState) -> None:
    """Save / Discard / Cancel before an Open replaces a scene with unsaved edits."""
    if not imgui.begin_popup_modal(title(UNSAVED), None, imgui.WindowFlags_.always_auto_resize)[0]:
        return
    pending = ui.pending_open or {"path": "", "save_to": ""}
    imgui.text(_("The scene has unsaved changes. Save them before opening {path}?").format(path=pending['path']))
    imgui.text(_("(Discarded changes come back with Edit > Undo.)"))
    if pending["save_to"]:
        imgui.text(_("Save to: {path}").format(path=pending['save_to']))
    else:
        imgui.text(_("Save to file:"))
        imgui.set_next_item_width(imgui.get_font_size() * 28)
        ui.save_path = imgui.input_text("##unsaved_path", ui.save_path)[1]
    if imgui.button(_("Save") + "##unsaved"):
        ui.request("unsaved", "save", pending["save_to"] or ui.save_path.strip())
        imgui.close_current_popup()
    imgui.same_line()
    if imgui.button(_("Discard") + "##unsaved"):
        ui.request("unsaved", "discard")
        imgui.close_current_popup()
    imgui.same_line()
    if imgui.button(_("Cancel") + "##unsaved") or imgui.is_key_pressed(imgui.Key.escape):
        ui.request("unsaved", "cancel")
        imgui.close_current_popup()
    imgui.end_popup()


def _notice_dialog(ui: UiState) -> None:
    """The oldest notice, in a modal of its own once no other modal is open."""
    if ui.notices and not imgui.is_popup_open("", imgui.PopupFlags_.any_popup_id):
        imgui.open_popup(title(NOTICE))
    if imgui.begin_popup_modal(title(NOTICE), None, imgui.WindowFlags_.always_auto_resize)[0]:
        imgui.push_text_wrap_pos(imgui.get_font_size() * 40)
        imgui.text_wrapped(ui.notices[0] if ui.notices else "")
        imgui.pop_text_wrap_pos()
        if imgui.button(_("OK") + "##notice") or imgui.is_key_pressed(imgui.Key.escape):
            if ui.notices:
                ui.notices.pop(0)
            imgui.close_current_popup()
        imgui.end_popup()


def _loading_dialog(ui: UiState) -> None:
    """A slow Open (tutor.app.loading): what it reads, how far it is, and Cancel; closed when it ends."""
    if ui.loading is not None and not imgui.is_popup_open(title(LOADING)):
        imgui.open_popup(title(LOADING))
    if not imgui.begin_popup_modal(title(LOADING), None, imgui.WindowFlags_.always_auto_resize)[0]:
        return
    if ui.loading is None:  # done (opened, refused or cancelled)
        imgui.close_current_popup()
        imgui.end_popup()
        return
    from ..loading import stage_text

    path, stage, fraction = ui.loading
    imgui.text(_("Opening {path}").format(path=path))
    imgui.text(stage_text(stage) if stage else _("starting"))
    size = imgui.ImVec2(imgui.get_font_size() * 28, 0)
    if fraction is None:  # how far is not known: imgui's moving bar
        imgui.progress_bar(-1.0 * imgui.get_time(), size, _("working"))
    else:
        imgui.progress_bar(fraction, size)
    if imgui.button(_("Cancel") + "##loading") or imgui.is_key_pressed(imgui.Key.escape):
        ui.request("open_cancel")
    imgui.end_popup()


def dialogs(scene: Scene, ui: UiState) -> list[Edit]:
    if ui.popup:
        if ui.popup in file_dialogs.KINDS:
            file_dialogs.start(file_dialogs.KINDS[ui.popup], ui)
        else:
            imgui.open_popup(title(ui.popup))
        ui.popup = ""
    _unsaved_dialog(ui)
    _loading_dialog(ui)
    file_dialogs.poll(ui)
    for kind in file_dialogs.KINDS.values():
        file_dialogs.typed(kind, ui)
    if imgui.begin_popup_modal(title(PROBLEMS), None, imgui.WindowFlags_.always_auto_resize)[0]:
        imgui.text(_("The scene was not opened; the open scene is unchanged."))
        for p in ui.file_problems[:40]:
            imgui.text_colored(ERROR, messages.problem(p))
        if len(ui.file_problems) > 40:
            imgui.text(_("... and {n} more").format(n=len(ui.file_problems) - 40))
        if imgui.button(_("OK") + "##problems") or imgui.is_key_pressed(imgui.Key.escape):
            ui.file_problems = []
            imgui.close_current_popup()
        imgui.end_popup()
    if imgui.begin_popup_modal(title(AUTOSAVE), None, imgui.WindowFlags_.always_auto_resize)[0]:
        imgui.text(_("The last session ended with unsaved changes, autosaved."))
        offer = ui.autosave_offer
        if offer is not None:
            imgui.text(_("Autosaved scene: {title}").format(title=_(offer.title) if offer.title else _("(untitled)")))
        if imgui.button(_("Restore")):
            ui.request("restore_autosave")
            imgui.close_current_popup()
        imgui.same_line()
        if imgui.button(_("Discard")):
            ui.request("discard_autosave")
            imgui.close_current_popup()
        imgui.end_popup()
    _notice_dialog(ui)
    return []
