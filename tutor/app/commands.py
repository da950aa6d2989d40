"""Nate's keys and the commands behind them (and behind the menus that show the same keys).

- ``r``: reset to the scene as it was opened (one undoable step);
- ``s``: swap the selected light's frame, which moves its ``glLightfv(GL_POSITION)``
  line before or after ``gluLookAt``;
- Esc: quit, asking first when there are unsaved edits;
- F1: help (tutor.app.panels.help_pages: the keys and the gestures, the lecture's topics).

:data:`KEYS` is the one table of which key does what; the menus show its
labels beside their items.  A key acts only while nothing takes typing, no
item is being dragged and no popup is open (Esc then closes the popup, as
imgui does).  Panels ask for a command with ``ui.request(name, ...)``;
:func:`run` does it, through :func:`table`, the one table from a command's name to its handler
(tutor.app.command_table).
"""

from __future__ import annotations

import os

from imgui_bundle import hello_imgui, imgui

from ..i18n import N_, _
from ..scene import Scene
from .state import Edit, UiState

# command -> (the key's label in menus, the imgui key)
KEYS = {
    "reset_opened": ("R", imgui.Key.r),
    "swap_frame": ("S", imgui.Key.s),
    "quit": ("Esc", imgui.Key.escape),
}
QUIT = N_("Quit with unsaved changes?")

def key_label(command: str) -> str:
    """The key of ``command`` as the menus show it."""
    return KEYS[command][0]


def selected_light(scene: Scene, ui: UiState) -> int | None:
    """The index in ``scene.lights`` of the selected light (the first if the selection is gone), None with none."""
    if not scene.lights:
        return None
    if not 0 <= ui.selected_light < len(scene.lights):
        ui.selected_light = 0
    return ui.selected_light


def swap_frame_edit(scene: Scene, index: int) -> Edit:
    """Move light ``index``'s GL_POSITION call to the other side of gluLookAt."""
    light = scene.lights[index]
    return Edit(f"lights[{index}].frame", light.frame, "eye" if light.frame == "world" else "world")


def handle_keys(app) -> None:
    """Nate's keys, for this frame."""
    io = imgui.get_io()
    if io.want_text_input or io.key_ctrl or io.key_alt or imgui.is_any_item_active():
        return
    if imgui.is_popup_open("", imgui.PopupFlags_.any_popup_id):
        return
    for command, (_label, key) in KEYS.items():
        if imgui.is_key_pressed(key, False):
            run(app, command)


def reset_opened(app, *args) -> None:
    doc, ui = app.doc, app.ui
    ui.status = (_("reset to the scene as it was opened (Ctrl+Z undoes it)") if doc.reset()
                 else _("the scene is as it was opened"))
    ui.error = doc.error


def swap_frame(app, *args) -> None:
    doc, ui = app.doc, app.ui
    index = args[0] if args else selected_light(doc.scene, ui)
    if index is None or index >= len(doc.scene.lights):
        ui.status = _("no light to swap")
        return
    ui.selected_light = index
    app.apply([swap_frame_edit(doc.scene, index)])
    light = doc.scene.lights[index]
    where = (_("after gluLookAt (fixed in the world)") if light.frame == "world"
             else _("before gluLookAt (moves with the eye)"))
    ui.status = _("GL_LIGHT{n}: glLightfv(GL_POSITION) is now {where}").format(n=light.id, where=where)


def quit_asking(app, *args) -> None:
    if app.doc.dirty:
        app.ui.popup = QUIT
    else:
        exit_now()


def run(app, command: str, *args) -> bool:
    """Do ``command`` (a key's, a menu's or a panel's ``ui.request``); False if it is none of :func:`table`'s."""
    handler = table().get(command)
    if handler is None:
        return False
    handler(app, *args)
    return True


def exit_now() -> None:
    hello_imgui.get_runner_params().app_shall_exit = True


def answer_quit(app, choice: str, path: str = "") -> None:
    """The answer to :data:`QUIT`: "save" (then quit once saved), "discard" (quit) or "cancel"."""
    if choice == "discard" or (choice == "save" and app.save(path or None, ask=False)):
        exit_now()
    elif choice == "save":
        app.ui.popup = QUIT  # not saved (the status says why): ask again


def table() -> dict:
    """Every command by name: the keys', the menus' and the panels' (built once, on first use)."""
    from .command_table import commands

    return commands()


def dialogs(app) -> None:
    """The question before quitting over unsaved edits (F1's help is tutor.app.panels.help_pages)."""
    ui = app.ui
    if imgui.begin_popup_modal(f"{_(QUIT)}###{QUIT}", None, imgui.WindowFlags_.always_auto_resize)[0]:
        has_file = bool(app.doc.path) and os.path.isfile(app.doc.path)
        imgui.text(_("The scene has unsaved changes. Save them before quitting?"))
        if not has_file:
            imgui.text(_("Save to file:"))
            imgui.set_next_item_width(imgui.get_font_size() * 28)
            ui.save_path = imgui.input_text("##quit_path", ui.save_path)[1]
        if imgui.button(_("Save and quit") + "##quit"):
            run(app, "quit_answer", "save", app.doc.path if has_file else ui.save_path.strip())
            imgui.close_current_popup()
        imgui.same_line()
        if imgui.button(_("Quit without saving") + "##quit"):
            run(app, "quit_answer", "discard")
            imgui.close_current_popup()
        imgui.same_line()
        # the Esc that asked must not also answer: Esc cancels from the next frame on
        escape = imgui.is_key_pressed(imgui.Key.escape, False) and not imgui.is_window_appearing()
        if imgui.button(_("Cancel") + "##quit") or escape:
            imgui.close_current_popup()
        imgui.end_popup()
