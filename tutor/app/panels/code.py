"""The command panel: the scene as C code, every number a draggable widget (Nate's gesture)."""

from __future__ import annotations

import dataclasses

from imgui_bundle import imgui

from ...codegen import snippet_spans
from ...scene import Scene
from ..state import Edit, UiState
from .widgets import COMMENT, ERROR, NumberSpec, code_number

_CACHE: dict = {"scene": None, "lines": []}


def _lines(scene: Scene):
    """The spans split into lines: [(is_comment, [(text, field, spec), ...]), ...].

    Cached per scene (scenes are immutable): a frame that shows the same scene
    does no codegen, no field lookups and no formatting.
    """
    if _CACHE["scene"] is scene:
        return _CACHE["lines"]
    raw: list[list[tuple[str, str | None]]] = [[]]
    for span in snippet_spans(scene):
        if span.field is not None:
            raw[-1].append((span.text, span.field))
            continue
        parts = span.text.split("\n")
        for i, part in enumerate(parts):
            if i:
                raw.append([])
            if part:
                raw[-1].append((part, None))
    lines = []
    for line in raw:
        is_comment = bool(line) and line[0][1] is None and line[0][0].lstrip().startswith("/*")
        lines.append((is_comment, [(text, field, NumberSpec(scene, field, text) if field else None)
                                   for text, field in line]))
    _CACHE["scene"], _CACHE["lines"] = scene, lines
    return lines


def _line(scene: Scene, ui: UiState, line, edits: list[Edit]) -> None:
    is_comment, items = line
    if not items:
        imgui.dummy(imgui.ImVec2(1, imgui.get_text_line_height()))
        return
    for j, (text, field, spec) in enumerate(items):
        if j:
            imgui.same_line(0.0, 0.0)
        if field is None:
            if is_comment or text.lstrip().startswith("/*"):
                imgui.text_colored(COMMENT, text)
            else:
                imgui.text_unformatted(text)
        else:
            e = code_number(scene, ui, field, text, spec)
            if e is not None:
                edits.append(e)


def show(scene: Scene, ui: UiState, mono_font=None) -> list[Edit]:
    edits: list[Edit] = []
    if ui.error:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(ERROR, ui.error)
        imgui.pop_text_wrap_pos()
    else:
        imgui.text_colored(COMMENT, "Press on a number and drag to change it; ctrl-click or double-click to type; hover for help.")
    # one-click toggles: where each light's GL_POSITION call goes
    for i, light in enumerate(scene.lights):
        if i:
            imgui.same_line()
        where = "after gluLookAt (world)" if light.frame == "world" else "before gluLookAt (eye)"
        if imgui.small_button(f"GL_LIGHT{light.id}: {where}##frame{i}"):
            new = "eye" if light.frame == "world" else "world"
            edits.append(Edit(f"lights[{i}].frame", light.frame, new))
        imgui.set_item_tooltip("Move this light's glLightfv(GL_POSITION) before or after gluLookAt: "
                               "before, the light moves with the eye; after, it stays put in the world.")
    imgui.separator()
    if mono_font is not None:
        imgui.push_font(mono_font, 0.0)
    imgui.begin_child("code", imgui.ImVec2(0, 0), 0, imgui.WindowFlags_.horizontal_scrollbar)
    imgui.push_style_var(imgui.StyleVar_.item_spacing, imgui.ImVec2(0, 1))
    for line in _lines(scene):
        _line(scene, ui, line, edits)
    imgui.pop_style_var()
    imgui.end_child()
    if mono_font is not None:
        imgui.pop_font()
    return edits
