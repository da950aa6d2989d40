"""The screen-space and world-space view panels: show the view's texture, turn mouse input into view changes."""

from __future__ import annotations

import dataclasses
import math

from imgui_bundle import imgui

from ...i18n import N_, _
from ...scene import Scene
from ..hidpi import view_uv
from ..state import NO_SPIN, Edit, UiState, spin_by
from .menus import screen_menu, world_menu
from .widgets import hint

TERM_LABELS = {
    "all": N_("everything"),
    "emission": N_("emission only"),
    "ambient": N_("ambient only"),
    "diffuse": N_("diffuse only"),
    "specular": N_("specular only"),
    "attenuation": N_("attenuation factor"),
    "spot": N_("spot factor"),
}

_press: dict[str, float] = {}


def _image_area(name: str, ui: UiState, height_reserved: float = 0.0, share: float = 1.0):
    avail = imgui.get_content_region_avail()
    w, h = int(max(avail.x * share, 16)), int(max(avail.y - height_reserved, 16))
    ui.view_sizes[name] = (w, h)
    pos = imgui.get_cursor_screen_pos()
    ui.view_rects[name] = (pos.x, pos.y, w, h)
    imgui.invisible_button(f"##{name}view", imgui.ImVec2(w, h),
                           imgui.ButtonFlags_.mouse_button_left | imgui.ButtonFlags_.mouse_button_right)
    ui.widget_ids[f"view:{name}"] = imgui.get_item_id()
    tex = ui.textures.get(name)
    if tex:
        dl = imgui.get_window_draw_list()
        dl.add_image(imgui.ImTextureRef(tex), pos, imgui.ImVec2(pos.x + w, pos.y + h), imgui.ImVec2(0, 1), imgui.ImVec2(1, 0))
    return pos, w, h


def _travel(name: str) -> float:
    """How far the mouse moved since this press began (pixels)."""
    io = imgui.get_io()
    if imgui.is_item_activated():
        _press[name] = 0.0
    if imgui.is_item_active():
        _press[name] = _press.get(name, 0.0) + abs(io.mouse_delta.x) + abs(io.mouse_delta.y)
    return _press.get(name, 0.0)


def screen(scene: Scene, ui: UiState) -> list[Edit]:
    if len(ui.terms_available) > 1:
        imgui.set_next_item_width(imgui.get_font_size() * 10)
        cur = ui.terms_available.index(ui.term) if ui.term in ui.terms_available else 0
        changed, new = imgui.combo(_("show") + "###term", cur, [_(TERM_LABELS.get(t, t)) for t in ui.terms_available])
        if changed:
            ui.term = ui.terms_available[new]
        imgui.same_line()
    if imgui.small_button(_("reset spin/zoom") + "###resetspin"):
        ui.spin, ui.zoom = NO_SPIN, 1.0
    imgui.same_line()
    hint(_("drag: spin  wheel: zoom  click: why this color  right-click: models"))
    course = ui.course
    beside = course is not None and course.exercise is not None
    pos, w, h = _image_area("screen", ui, share=0.5 if beside else 1.0)
    if beside:
        _target_beside(ui, pos, w, h)
    edits = screen_menu(scene, ui)
    io = imgui.get_io()
    travel = _travel("screen")
    if imgui.is_item_active() and imgui.is_mouse_dragging(0, 2.0):
        d = io.mouse_delta
        if d.x or d.y:
            ui.spin = spin_by(ui.spin, d.x, d.y)
    if imgui.is_item_deactivated() and imgui.is_mouse_released(0) and travel < 3.0:
        m = io.mouse_pos  # window coordinates; the same fraction of the picture at any resolution
        ui.request("pick", view_uv((m.x, m.y), (pos.x, pos.y), (w, h)), (w, h))
    if imgui.is_item_hovered() and io.mouse_wheel:
        ui.zoom = min(4.0, max(0.05, ui.zoom * math.pow(0.9, io.mouse_wheel)))
    if ui.pick is not None:
        # a cross where the picked point is
        dl = imgui.get_window_draw_list()
        x, y = pos.x + ui.pick.uv[0] * w, pos.y + ui.pick.uv[1] * h
        col = imgui.get_color_u32(imgui.ImVec4(1.0, 1.0, 0.2, 1.0))
        dl.add_line(imgui.ImVec2(x - 6, y), imgui.ImVec2(x + 6, y), col, 1.5)
        dl.add_line(imgui.ImVec2(x, y - 6), imgui.ImVec2(x, y + 6), col, 1.5)
    return edits


def _target_beside(ui: UiState, pos, w: int, h: int) -> None:
    """The exercise's target picture to the right of the student's view (same size, spin and zoom)."""
    from ...i18n import _

    dl = imgui.get_window_draw_list()
    x0 = pos.x + w + 4
    tex = ui.textures.get("target")
    if tex:
        dl.add_image(imgui.ImTextureRef(tex), imgui.ImVec2(x0, pos.y), imgui.ImVec2(x0 + w, pos.y + h),
                     imgui.ImVec2(0, 1), imgui.ImVec2(1, 0))
    white = imgui.get_color_u32(imgui.ImVec4(1.0, 1.0, 1.0, 0.9))
    dl.add_text(imgui.ImVec2(pos.x + 4, pos.y + 2), white, _("yours"))
    dl.add_text(imgui.ImVec2(x0 + 4, pos.y + 2), white, _("target"))


def world(scene: Scene, ui: UiState) -> list[Edit]:
    from ..glyph_drag import drag_light, hit_light

    if imgui.small_button(_("reset camera") + "###resetcamera"):
        ui.world_camera = None
        ui.request("frame_world")
    imgui.same_line()
    hint(_("drag: orbit (a light's glyph: move it)  wheel: distance  right-click: menu   N yellow, L orange, H cyan"))
    pos, w, h = _image_area("world", ui)
    edits: list[Edit] = world_menu(scene, ui)
    io = imgui.get_io()
    cam = ui.world_camera
    m = io.mouse_pos
    xy = (m.x - pos.x, m.y - pos.y)
    if imgui.is_item_activated():
        ui.light_drag = None
        if cam is not None and imgui.is_mouse_down(0) and scene.lights:
            ui.light_drag = hit_light(scene, cam, (w, h), xy)
    if not imgui.is_item_active():
        ui.light_drag = None
    grab = ui.light_drag
    if grab is not None and grab.light >= len(scene.lights):
        grab = ui.light_drag = None
    if grab is not None:
        ui.active_field = grab.path  # one undo entry per drag
        if imgui.is_mouse_dragging(0, 0.0) and (io.mouse_delta.x or io.mouse_delta.y):
            old = scene.lights[grab.light].position
            new = drag_light(scene, cam, (w, h), grab, xy)
            if new != old:
                edits.append(Edit(grab.path, old, new))
    elif cam is not None and imgui.is_item_active() and imgui.is_mouse_dragging(0, 1.0):
        d = io.mouse_delta
        if d.x or d.y:
            ui.world_camera = cam.orbited(-d.x * 0.4, d.y * 0.4)
    if cam is not None and imgui.is_item_hovered() and io.mouse_wheel:
        ui.world_camera = dataclasses.replace(cam, distance=max(0.05, cam.distance * math.pow(0.9, io.mouse_wheel)))
    if cam is not None and grab is None and imgui.is_item_hovered() and not imgui.is_item_active() and scene.lights:
        hover = hit_light(scene, cam, (w, h), xy)
        if hover is not None:
            imgui.set_mouse_cursor(imgui.MouseCursor_.hand)
            imgui.set_tooltip((_("GL_LIGHT{n}: drag to turn its direction") if hover.directional
                               else _("GL_LIGHT{n}: drag to move it")).format(n=scene.lights[hover.light].id))
    return edits
