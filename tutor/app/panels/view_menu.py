"""The View menu and the status bar's frame rate, in the window's language.

They stand in for hello_imgui's own View menu and status-bar items (which are
English only, and are turned off in ``App._runner_params``): the default
layout, the panels (a click brings one to the front), the status bar, the
frame rate and idling, and the language.  Themes are left out: the tutor's
colors are its style's (tutor.app.style).
"""

from __future__ import annotations

from imgui_bundle import hello_imgui, imgui

from ... import i18n
from ...i18n import _
from ..state import UiState

VIEW = "###View"  #: the menu's imgui id, whatever its label's language


def _language_menu(ui: UiState) -> None:
    """View > Language: switches the window's language now (remembered for the next window)."""
    # "语言 (Language)": the way back is readable whatever the language is now
    label = _("Language") if i18n.language() == i18n.ENGLISH else f"{_('Language')} (Language)"
    if imgui.begin_menu(label + "###Language"):
        for code, name in i18n.LANGUAGES:
            if imgui.menu_item(name, "", i18n.language() == code)[0] and i18n.language() != code:
                ui.request("language", code)
        imgui.end_menu()


def show(ui: UiState, rp: hello_imgui.RunnerParams) -> None:
    """The View menu, acting on hello_imgui's runner parameters ``rp`` (the layout, the status bar,
    idling) and on ``ui`` (the frame rate shown, the language)."""
    if not imgui.begin_menu(_("View") + VIEW):
        return
    if imgui.menu_item(_("Restore the default layout"), "", False)[0]:
        rp.docking_params.layout_reset = True
    imgui.separator_text(_("Panels"))
    for w in rp.docking_params.dockable_windows:
        if imgui.menu_item(w.label, "", False)[0]:  # "title###id": the title in the current language
            rp.docking_params.focus_dockable_window(w.label)
    imgui.separator_text(_("Status bar"))
    params = rp.imgui_window_params
    if imgui.menu_item(_("Show the status bar") + "###status-bar", "", params.show_status_bar)[0]:
        params.show_status_bar = not params.show_status_bar
    if imgui.menu_item(_("Frame rate in the status bar") + "###status-fps", "", ui.show_fps)[0]:
        ui.show_fps = not ui.show_fps
    if imgui.menu_item(_("Idle when nothing changes") + "###idling", "", rp.fps_idling.enable_idling)[0]:
        rp.fps_idling.enable_idling = not rp.fps_idling.enable_idling
    imgui.separator()
    _language_menu(ui)
    imgui.end_menu()


def status_fps(ui: UiState, rp: hello_imgui.RunnerParams) -> None:
    """The status bar's right end: idling on or off, and the frame rate (where ``ui.show_fps``)."""
    if not ui.show_fps:
        return
    fps = rp.fps_idling
    idle_label = _("Idle when nothing changes") + "###status-idling"
    rate = _("{fps:.1f} frames/s").format(fps=hello_imgui.frame_rate())
    if fps.is_idling:
        rate += " " + _("(idling)")
    style = imgui.get_style()
    width = (imgui.get_frame_height() + style.item_inner_spacing.x + imgui.calc_text_size(idle_label.split("###")[0]).x
             + style.item_spacing.x + imgui.calc_text_size(rate).x)
    right = imgui.get_window_pos().x + imgui.get_window_size().x - style.window_padding.x
    imgui.same_line()
    x = right - width
    if x > imgui.get_cursor_screen_pos().x:  # right-aligned where the status text leaves room
        imgui.set_cursor_screen_pos(imgui.ImVec2(x, imgui.get_cursor_screen_pos().y))
    dy = imgui.get_font_size() * 0.15  # the checkbox's frame is taller than the bar's text line: raised a little
    imgui.set_cursor_pos_y(imgui.get_cursor_pos_y() - dy)
    changed, on = imgui.checkbox(idle_label, fps.enable_idling)
    if changed:
        fps.enable_idling = on
    imgui.same_line()
    imgui.set_cursor_pos_y(imgui.get_cursor_pos_y() - dy)
    imgui.text(rate)
