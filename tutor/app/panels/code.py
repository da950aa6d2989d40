"""The command panel: the scene as C code, every number a draggable widget (Nate's gesture)."""

from __future__ import annotations

import textwrap

from imgui_bundle import imgui

from ...codegen import snippet_spans
from ...i18n import _
from ...scene import Scene
from .. import messages
from ..state import Edit, UiState
from .menus import code_menu
from .widgets import COMMENT, ERROR, NumberSpec, code_number, hint, outline, pop_code_style, push_code_style

_CACHE: dict = {"scene": None, "columns": None, "lines": [], "specs": {}}


def _wrap_comment(text: str, columns: int) -> list[str]:
    """A comment line longer than ``columns`` as several, broken between words (the code's
    other lines are never broken: the panel opens wide enough for them, see tutor.app.layout)."""
    if len(text) <= columns:
        return [text]
    indent = text[: len(text) - len(text.lstrip())]
    out = textwrap.wrap(text.strip(), max(columns - len(indent), 20), break_long_words=False,
                        subsequent_indent="   ")
    return [indent + line for line in out]


def _lines(scene: Scene, columns: int):
    """The spans split into lines: [(is_comment, [(text, field, spec), ...]), ...], comment
    lines wrapped to ``columns`` characters.

    Cached per scene (scenes are immutable) and width: a frame that shows the same scene
    does no codegen, no field lookups and no formatting.  A number's
    NumberSpec is made when its line is first drawn (see _spec): a drag makes
    a new scene every frame, and most of the lines are scrolled out of view.
    """
    if _CACHE["scene"] is scene and _CACHE["columns"] == columns:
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
        if is_comment and len(line) == 1:
            lines += [(True, [(part, None)]) for part in _wrap_comment(line[0][0], columns)]
        else:
            lines.append((is_comment, line))
    if _CACHE["scene"] is not scene:
        _CACHE["specs"] = {}
    _CACHE["scene"], _CACHE["columns"], _CACHE["lines"] = scene, columns, lines
    return lines


def _spec(scene: Scene, field: str, text: str) -> NumberSpec:
    """The NumberSpec of a number of the cached scene, made once."""
    specs = _CACHE["specs"]
    spec = specs.get((field, text))
    if spec is None:
        spec = specs[(field, text)] = NumberSpec(scene, field, text)
    return spec


def _line(scene: Scene, ui: UiState, line, edits: list[Edit]) -> None:
    is_comment, items = line
    if not items:
        imgui.dummy(imgui.ImVec2(1, imgui.get_text_line_height()))
        return
    for j, (text, field) in enumerate(items):
        if j:
            imgui.same_line(0.0, 0.0)
        if field is None:
            if is_comment or text.lstrip().startswith("/*"):
                imgui.text_colored(COMMENT, text)
            else:
                imgui.text_unformatted(text)
        else:
            e = code_number(scene, ui, field, text, _spec(scene, field, text))
            if e is not None:
                edits.append(e)


def _scroll_to(lines, field: str) -> None:
    """Scroll the listing so that the first line holding ``field`` (or a number under it) is in view."""
    for k, (_comment, items) in enumerate(lines):
        if any(f is not None and (f == field or f.startswith(field + "[")) for _text, f in items):
            imgui.set_scroll_y(max(0.0, (k - 3) * imgui.get_text_line_height_with_spacing()))
            return


def show(scene: Scene, ui: UiState, mono_font=None) -> list[Edit]:
    edits: list[Edit] = []
    if ui.error:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(ERROR, messages.error(ui.error))
        imgui.pop_text_wrap_pos()
    else:
        hint(_("Press on a number and drag it up or down (or sideways; shift: finely); "
               "ctrl-click or double-click to type; hover for help; right-click: menu."))
    # one-click toggles: where each light's GL_POSITION call goes
    for i, light in enumerate(scene.lights):
        if i:
            imgui.same_line()
        where = _("after gluLookAt (world)") if light.frame == "world" else _("before gluLookAt (eye)")
        key = " [S]" if i == ui.selected_light else ""
        if imgui.small_button(f"GL_LIGHT{light.id}: {where}{key}###frame{i}"):
            new = "eye" if light.frame == "world" else "world"
            edits.append(Edit(f"lights[{i}].frame", light.frame, new))
            ui.selected_light = i
        outline(ui, f"lights[{i}].frame")
        imgui.set_item_tooltip(_("Move this light's glLightfv(GL_POSITION) before or after gluLookAt: "
                                 "before, the light moves with the eye; after, it stays put in the world. "
                                 "Key S swaps the selected light (the last one clicked here or chosen in the "
                                 "world view's menu)."))
    imgui.separator()
    if mono_font is not None:
        imgui.push_font(mono_font, 0.0)
    imgui.begin_child("code", imgui.ImVec2(0, 0), 0, imgui.WindowFlags_.horizontal_scrollbar)
    ui.widget_ids["window:code"] = imgui.internal.get_current_window().id_
    imgui.push_style_var(imgui.StyleVar_.item_spacing, imgui.ImVec2(0, 1))
    push_code_style()
    columns = int((imgui.get_content_region_avail().x - imgui.get_style().scrollbar_size) // imgui.calc_text_size("M").x)
    lines = _lines(scene, max(columns, 20))
    goto = code_menu(ui, lines)
    if goto is not None:
        imgui.set_scroll_y(goto * imgui.get_text_line_height_with_spacing())
    if ui.scroll_to is not None:
        _scroll_to(lines, ui.scroll_to)
        ui.scroll_to = None
    # Only the lines in view are submitted (every line is one text line high):
    # teapots' code is 350 lines, of which about 40 show.
    clipper = imgui.ListClipper()
    clipper.begin(len(lines), imgui.get_text_line_height_with_spacing())
    while clipper.step():
        for k in range(clipper.display_start, clipper.display_end):
            _line(scene, ui, lines[k], edits)
    clipper.end()
    pop_code_style()
    imgui.pop_style_var()
    imgui.end_child()
    if mono_font is not None:
        imgui.pop_font()
    return edits
