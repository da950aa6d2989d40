"""The right-click menus of Nate's sub-windows: the screen view (models, shading), the world view
(materials, lights, which glyphs show) and the command panel (reset, sections, quit)."""

from __future__ import annotations

from imgui_bundle import imgui

from ...i18n import _
from ...render.glyphs import ALL_GLYPHS, GLYPHS
from ...scene import Scene, WorldView, presets
from ...scene.fields import info
from ...scene.model import State
from ..commands import key_label, selected_light
from ..models import model_edit, model_entries
from ..state import Edit, UiState

SCREEN, WORLD, CODE = "screen menu", "world menu", "code menu"


def _object_index(scene: Scene, ui: UiState) -> int:
    if scene.objects and not 0 <= ui.selected_object < len(scene.objects):
        ui.selected_object = 0
    return ui.selected_object


def screen_menu(scene: Scene, ui: UiState) -> list[Edit]:
    """Models (for the selected object), shading and the specular model; call right after the view's item."""
    edits: list[Edit] = []
    if not imgui.begin_popup_context_item(SCREEN):
        return edits
    i = _object_index(scene, ui)
    current = scene.objects[i].shape if scene.objects else None
    imgui.text_disabled(f"objects[{i}]" if scene.objects else _("no object yet"))
    if imgui.begin_menu(_("Models")):
        for entry in model_entries():
            if imgui.menu_item(entry.label, "", entry.shape == current)[0]:
                edits.append(model_edit(scene, i, entry))
        imgui.end_menu()
    if imgui.begin_menu(_("Shading")):
        for value in info(State, "shading").choice_values:
            if imgui.menu_item(_(value), "", scene.state.shading == value)[0]:
                edits.append(Edit("state.shading", scene.state.shading, value))
        imgui.end_menu()
    if imgui.begin_menu(_("specular model")):
        for value in info(State, "specular_model").choice_values:
            if imgui.menu_item(_(value), "", scene.state.specular_model == value)[0]:
                edits.append(Edit("state.specular_model", scene.state.specular_model, value))
        imgui.end_menu()
    imgui.end_popup()
    return edits


def _lights_menu(scene: Scene, ui: UiState, edits: list[Edit]) -> None:
    selected = selected_light(scene, ui)
    for i, light in enumerate(scene.lights):
        mark = " " + _("(selected)") if i == selected else ""
        if not imgui.begin_menu(f"GL_LIGHT{light.id}{mark}##light{i}"):
            continue
        if imgui.menu_item(_("on (glEnable)"), "", light.enabled)[0]:
            edits.append(Edit(f"lights[{i}].enabled", light.enabled, not light.enabled))
        if imgui.menu_item(_("select (for S)"), "", i == selected)[0]:
            ui.selected_light = i
        where = _("after gluLookAt (world)") if light.frame == "world" else _("before gluLookAt (eye)")
        key = key_label("swap_frame") if i == selected else ""
        if imgui.menu_item(_("swap: now {where}").format(where=where), key, False)[0]:
            ui.request("swap_frame", i)
        imgui.end_menu()
    if not scene.lights:
        imgui.text_disabled(_("no lights (add one in the editors)"))


def world_menu(scene: Scene, ui: UiState) -> list[Edit]:
    """Materials (for the selected object), lights and the glyphs; call right after the view's item."""
    edits: list[Edit] = []
    if not imgui.begin_popup_context_item(WORLD):
        return edits
    i = _object_index(scene, ui)
    if imgui.begin_menu(_("Materials"), bool(scene.objects)):
        ref = scene.objects[i].material
        for name in presets.material_names():
            if imgui.menu_item(name, "", ref in (name, presets.material(name)))[0]:
                edits.append(Edit(f"objects[{i}].material", ref, presets.material(name)))
        imgui.end_menu()
    if imgui.begin_menu(_("Lights")):
        _lights_menu(scene, ui, edits)
        imgui.end_menu()
    cam = ui.world_camera
    if imgui.menu_item(_("Keep this view in the scene ([world_view])"), "", False, cam is not None)[0]:
        edits.append(Edit("world_view", scene.world_view, world_view_of(cam)))
    if imgui.begin_menu(_("Show")):
        shown = ALL_GLYPHS if ui.world_glyphs is None else ui.world_glyphs
        for name, label in GLYPHS.items():
            if imgui.menu_item(_(label), "", name in shown)[0]:
                ui.world_glyphs = shown ^ {name}
        imgui.end_menu()
    imgui.end_popup()
    return edits


def world_view_of(cam) -> WorldView:
    """The scene's [world_view] for the world camera as it is now (its yaw within -180..180)."""
    yaw = (cam.yaw + 180.0) % 360.0 - 180.0
    return WorldView(yaw=float(yaw), pitch=float(cam.pitch), distance=float(cam.distance),
                     center=tuple(float(v) for v in cam.center))


def sections(lines) -> list[tuple[int, str]]:
    """(line index, title) of each section of the code: a comment that opens a block."""
    out = []
    for k, (is_comment, items) in enumerate(lines):
        if is_comment and (k == 0 or not lines[k - 1][1]):
            text = items[0][0].strip().removeprefix("/*").removesuffix("*/").strip()
            out.append((k, text if len(text) <= 60 else text[:57] + "..."))
    return out


def code_menu(ui: UiState, lines) -> int | None:
    """Reset, the code's sections and quit, over the code listing; the line to scroll to, or None."""
    goto = None
    if not imgui.begin_popup_context_window(CODE):
        return goto
    if imgui.menu_item(_("Reset to the scene as opened"), key_label("reset_opened"), False)[0]:
        ui.request("reset_opened")
    if imgui.begin_menu(_("Sections")):
        for k, title in sections(lines):
            if imgui.menu_item(f"{title}##section{k}", "", False)[0]:
                goto = k
        imgui.end_menu()
    imgui.separator()
    if imgui.menu_item(_("Quit"), key_label("quit"), False)[0]:
        ui.request("quit")
    imgui.end_popup()
    return goto
