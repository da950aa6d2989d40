"""Small widgets bound to scene fields: each returns an Edit (or None) for the main loop."""

from __future__ import annotations

import functools

from imgui_bundle import imgui

from ...i18n import _
from ...scene import Scene, fields, get_path, warnings, warnings_at
from ..gesture import NumberDrag
from ..help import component_name, display_format, drag_rule, drag_speed, help_text, value_range
from ..state import Edit, UiState
from .own_state import is_own_state, own_state_widget

NUMBER = imgui.ImVec4(0.45, 0.95, 0.55, 1.0)
COMMENT = imgui.ImVec4(0.55, 0.58, 0.62, 1.0)
ERROR = imgui.ImVec4(1.0, 0.35, 0.3, 1.0)
DIM = imgui.ImVec4(0.7, 0.7, 0.7, 1.0)


def same_line_if_fits(width: float) -> None:
    """Put the next item, ``width`` pixels wide, on the line of the last one where it fits in the
    window; else it starts a line of its own (nothing is drawn past the window's edge)."""
    right = imgui.get_cursor_screen_pos().x + imgui.get_content_region_avail().x  # the line's right edge
    if imgui.get_item_rect_max().x + imgui.get_style().item_spacing.x + width <= right:
        imgui.same_line()


_warned: list = [None, []]  # [scene, its warnings]: computed once per scene, not once per field


def _warnings(scene: Scene, path: str) -> list[str]:
    if _warned[0] is not scene:
        _warned[:] = [scene, warnings(scene)]
    return warnings_at(_warned[1], path)


def hint(text: str) -> None:
    """A dim hint: the whole text where it fits on the rest of the line, else "(?)" with the
    text as its tooltip (never a hint cut mid-word)."""
    if imgui.calc_text_size(text).x <= imgui.get_content_region_avail().x:
        imgui.text_colored(DIM, text)
        return
    imgui.text_colored(DIM, "(?)")
    if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
        imgui.begin_tooltip()
        imgui.push_text_wrap_pos(imgui.get_font_size() * 30)
        imgui.text_unformatted(text)
        imgui.pop_text_wrap_pos()
        imgui.end_tooltip()


def tooltip_for(scene: Scene, path: str) -> None:
    """The field's help on hover; a "(!)" beside it, with the reason, where GL leaves its result undefined."""
    warned = _warnings(scene, path)
    hovered = imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip)
    if warned:
        imgui.same_line()
        imgui.text_colored(ERROR, "(!)")
        hovered = hovered or imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip)
    if not hovered:
        return
    what, default = help_text(path)
    comp = component_name(path)
    imgui.begin_tooltip()
    imgui.push_text_wrap_pos(imgui.get_font_size() * 30)
    imgui.text_colored(NUMBER, path + (f"  ({_(comp)})" if comp else ""))
    if what:
        imgui.text_unformatted(what)
    if default:
        imgui.text_colored(DIM, _("GL default: {value}").format(value=default))
    for message in warned:
        imgui.text_colored(ERROR, _("Warning: ") + _(message))  # tutor.scene.undefined's, marked for the catalog
    imgui.text_colored(DIM, _("Drag up or down (or sideways) to change, shift for fine steps; ctrl-click or double-click to type."))
    imgui.pop_text_wrap_pos()
    imgui.end_tooltip()


_typing: dict[str, str] = {}  # field path -> its typed text, while a number is typed (ctrl-click)

HIGHLIGHT = imgui.ImVec4(1.0, 0.8, 0.15, 1.0)


def _related(a: str, b: str) -> bool:
    """One path is the other or lies under it (``lights[0].diffuse`` and ``lights[0].diffuse[1]``)."""
    short, long_ = (a, b) if len(a) <= len(b) else (b, a)
    return long_ == short or long_.startswith(short + "[") or long_.startswith(short + ".")


def outline(ui: UiState, path: str) -> None:
    """A frame around the last widget when a lesson's step (or an exercise) points at its field."""
    if ui.highlight and any(_related(h, path) for h in ui.highlight):
        lo, hi = imgui.get_item_rect_min(), imgui.get_item_rect_max()
        imgui.get_window_draw_list().add_rect(imgui.ImVec2(lo.x - 2, lo.y - 1), imgui.ImVec2(hi.x + 2, hi.y + 1),
                                              imgui.get_color_u32(HIGHLIGHT), rounding=2.0, thickness=2.0)
        ui.widget_ids["highlighted:" + path] = imgui.get_item_id()


def _mark(ui: UiState, path: str) -> None:
    ui.widget_ids[path] = imgui.get_item_id()
    outline(ui, path)
    if imgui.is_item_active():
        ui.active_field = path
    _refuse_empty(ui, path)


def _refuse_empty(ui: UiState, path: str) -> None:
    """A number typed empty is refused with the reason, like any bad value (imgui keeps the old
    value silently); Esc is a cancel, not an entry."""
    active = imgui.internal.get_active_id()
    if imgui.is_item_active() and active and imgui.internal.temp_input_is_active(active):
        state = imgui.internal.get_input_text_state(active)
        if state is not None:
            _typing[path] = state.get_text()
    elif path in _typing and not imgui.is_item_active():
        text = _typing.pop(path)
        if not text.strip() and not imgui.is_key_pressed(imgui.Key.escape):
            ui.error = f"refused: {path}: an empty entry is not a number (the value is unchanged)"


def _fmt_for(text: str) -> str:
    body = text[:-1] if text.endswith("f") and not text.endswith("0xf") else text
    suffix = "f" if body != text else ""
    if "e" in body.lower():
        return "%g" + suffix
    decimals = len(body.split(".", 1)[1]) if "." in body else 0
    return f"%.{min(max(decimals, 1), 6)}f" + suffix


class NumberSpec:
    """What a code number's widget needs, worked out once per scene (not per frame)."""

    __slots__ = ("path", "text", "value", "fmt", "rule", "label")

    def __init__(self, scene: Scene, path: str, text: str) -> None:
        self.path, self.text = path, text
        self.value = float(get_path(scene, path))
        self.fmt, self.rule, self.label = _number_style(path, text)


@functools.lru_cache(maxsize=4096)
def _number_style(path: str, text: str) -> tuple[str, fields.Drag, str]:
    """What a number's widget needs besides its value: the same from frame to frame of a drag."""
    return _fmt_for(text), drag_rule(path), "##" + path


def push_code_style() -> None:
    """The look of code numbers (frames invisible until hovered); pop_code_style() undoes it.
    Pushed once around the whole code listing, not once a number."""
    imgui.push_style_color(imgui.Col_.frame_bg, imgui.ImVec4(0, 0, 0, 0))
    imgui.push_style_color(imgui.Col_.frame_bg_hovered, imgui.ImVec4(0.25, 0.35, 0.28, 1.0))
    imgui.push_style_color(imgui.Col_.frame_bg_active, imgui.ImVec4(0.2, 0.45, 0.3, 1.0))
    imgui.push_style_var(imgui.StyleVar_.frame_padding, imgui.ImVec2(1, 0))


def pop_code_style() -> None:
    imgui.pop_style_var()
    imgui.pop_style_color(3)


def code_number(scene: Scene, ui: UiState, path: str, text: str, spec: NumberSpec | None = None) -> Edit | None:
    """A number in the C code: looks like text; press and drag it up, down, left or right
    (:mod:`tutor.app.gesture`), or ctrl-click or double-click to type it (between
    push_code_style() and pop_code_style()).

    imgui's own drag is given speed 0 (it moves nothing, and only along x): the
    gesture moves the value, held to the field's range; a typed value is
    returned as typed, for the validation to accept or refuse with the reason.
    """
    if spec is None:
        spec = NumberSpec(scene, path, text)
    value = spec.value
    imgui.set_next_item_width(imgui.calc_text_size(text).x + 2.0)
    imgui.push_style_color(imgui.Col_.text, NUMBER)
    changed, new = imgui.drag_float(spec.label, value, 0.0, 0.0, 0.0, spec.fmt, imgui.SliderFlags_.no_round_to_format)
    imgui.pop_style_color()
    _mark(ui, path)
    ui.widget_ids["code:" + path] = imgui.get_item_id()  # the editors' widget of the field has its own
    activated, active = imgui.is_item_activated(), imgui.is_item_active()  # before the tooltip's window
    tooltip_for(scene, path)
    if changed and new != value:
        return Edit(path, value, float(new))  # typed
    if activated:
        ui.number_drag = NumberDrag(path, spec.rule, value)
    grab = ui.number_drag
    io = imgui.get_io()
    if grab is None or grab.path != path or not active or io.want_text_input:
        return None
    d = io.mouse_delta
    if d.x or d.y:
        moved = grab.move(d.x, d.y, fine=io.key_shift)
        if moved != value:
            return Edit(path, value, moved)
    return None


def drag(label: str, scene: Scene, ui: UiState, path: str, speed: float | None = None, fmt: str | None = None) -> Edit | None:
    old = get_path(scene, path)
    fmt = display_format(path) if fmt is None else fmt
    if isinstance(old, int) and not isinstance(old, bool):
        changed, new = imgui.drag_int(f"{label}###{path}", old, 0.2 if speed is None else speed)
        _mark(ui, path)
        tooltip_for(scene, path)
        return Edit(path, old, int(new)) if changed and new != old else None
    lo, hi = value_range(path)
    changed, new = imgui.drag_float(f"{label}###{path}", float(old), drag_speed(path) if speed is None else speed, lo, hi, fmt)
    _mark(ui, path)
    tooltip_for(scene, path)
    return Edit(path, old, float(new)) if changed and new != old else None


def drag_vec(label: str, scene: Scene, ui: UiState, path: str, speed: float | None = None, fmt: str | None = None) -> Edit | None:
    old = tuple(get_path(scene, path))
    fmt = display_format(path) if fmt is None else fmt
    fn = {2: imgui.drag_float2, 3: imgui.drag_float3, 4: imgui.drag_float4}[len(old)]
    changed, new = fn(f"{label}###{path}", list(old), drag_speed(path + "[0]") if speed is None else speed, 0.0, 0.0, fmt)
    _mark(ui, path)
    tooltip_for(scene, path)
    new = tuple(float(v) for v in new)
    return Edit(path, old, new) if changed and new != old else None


def color(label: str, scene: Scene, ui: UiState, path: str) -> Edit | None:
    old = tuple(get_path(scene, path))
    changed, new = imgui.color_edit4(f"{label}###{path}", list(old), imgui.ColorEditFlags_.float | imgui.ColorEditFlags_.hdr)
    _mark(ui, path)
    tooltip_for(scene, path)
    new = tuple(float(v) for v in new)
    return Edit(path, old, new) if changed and new != old else None


def checkbox(label: str, scene: Scene, ui: UiState, path: str) -> Edit | None:
    old = bool(get_path(scene, path))
    changed, new = imgui.checkbox(f"{label}###{path}", old)
    ui.widget_ids[path] = imgui.get_item_id()
    outline(ui, path)
    tooltip_for(scene, path)
    return Edit(path, old, bool(new)) if changed and new != old else None


def combo(label: str, scene: Scene, ui: UiState, path: str, options: tuple[str, ...],
          shown: list[str] | None = None) -> Edit | None:
    """A choice among ``options`` (the file's values), shown translated or as ``shown`` says."""
    old = get_path(scene, path)
    idx = options.index(old) if old in options else 0
    changed, new = imgui.combo(f"{label}###{path}", idx, [_(o) for o in options] if shown is None else shown)
    ui.widget_ids[path] = imgui.get_item_id()
    outline(ui, path)
    tooltip_for(scene, path)
    return Edit(path, old, options[new]) if changed and options[new] != old else None


def field_widget(scene: Scene, ui: UiState, path: str, info: fields.FieldInfo, label: str | None = None) -> Edit | None:
    """The editor widget a described field's kind calls for, labelled by its description."""
    label = _(info.label) if label is None else label
    kind = info.kind
    if is_own_state(path, info):  # an object's own GL state: "(the scene's)" or its own value
        return own_state_widget(scene, ui, path, info, label, tooltip_for)
    if kind == "bool":
        return checkbox(label, scene, ui, path)
    if kind == "choice":
        return combo(label, scene, ui, path, info.choice_values)
    if kind == "color":
        return color(label, scene, ui, path)
    if kind in ("vec3", "vec4", "vec6"):
        return drag_vec(label, scene, ui, path)
    if kind in ("number", "int"):
        return drag(label, scene, ui, path)
    raise ValueError(f"no widget for the kind {kind!r} ({path})")


def described_widgets(scene: Scene, ui: UiState, cls: type, base: str, skip: tuple[str, ...] = ()) -> list[Edit]:
    """Widgets for the described fields of ``cls`` at ``base`` (in declaration order)."""
    edits = []
    for d in fields.described(cls):
        if d.name not in skip:
            e = field_widget(scene, ui, f"{base}.{d.name}", d.info)
            if e is not None:
                edits.append(e)
    return edits
