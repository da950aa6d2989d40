"""Small widgets bound to scene fields: each returns an Edit (or None) for the main loop."""

from __future__ import annotations

import functools

from imgui_bundle import imgui

from ...scene import Scene, fields, get_path, warnings, warnings_at
from ..help import component_name, display_format, drag_speed, help_text, value_range
from ..state import Edit, UiState

NUMBER = imgui.ImVec4(0.45, 0.95, 0.55, 1.0)
COMMENT = imgui.ImVec4(0.55, 0.58, 0.62, 1.0)
ERROR = imgui.ImVec4(1.0, 0.35, 0.3, 1.0)
DIM = imgui.ImVec4(0.7, 0.7, 0.7, 1.0)


_warned: list = [None, []]  # [scene, its warnings]: computed once per scene, not once per field


def _warnings(scene: Scene, path: str) -> list[str]:
    if _warned[0] is not scene:
        _warned[:] = [scene, warnings(scene)]
    return warnings_at(_warned[1], path)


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
    imgui.text_colored(NUMBER, path + (f"  ({comp})" if comp else ""))
    if what:
        imgui.text_unformatted(what)
    if default:
        imgui.text_colored(DIM, "GL default: " + default)
    for message in warned:
        imgui.text_colored(ERROR, "Warning: " + message)
    imgui.text_colored(DIM, "Drag to change; ctrl-click or double-click to type.")
    imgui.pop_text_wrap_pos()
    imgui.end_tooltip()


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
                                              imgui.get_color_u32(HIGHLIGHT), 2.0, 2.0)
        ui.widget_ids["highlighted:" + path] = imgui.get_item_id()


def _mark(ui: UiState, path: str) -> None:
    ui.widget_ids[path] = imgui.get_item_id()
    outline(ui, path)
    if imgui.is_item_active():
        ui.active_field = path


def _fmt_for(text: str) -> str:
    body = text[:-1] if text.endswith("f") and not text.endswith("0xf") else text
    suffix = "f" if body != text else ""
    if "e" in body.lower():
        return "%g" + suffix
    decimals = len(body.split(".", 1)[1]) if "." in body else 0
    return f"%.{min(max(decimals, 1), 6)}f" + suffix


class NumberSpec:
    """What a code number's widget needs, worked out once per scene (not per frame)."""

    __slots__ = ("path", "text", "value", "fmt", "speed", "lo", "hi", "label")

    def __init__(self, scene: Scene, path: str, text: str) -> None:
        self.path, self.text = path, text
        self.value = float(get_path(scene, path))
        self.fmt, self.speed, self.lo, self.hi, self.label = _number_style(path, text)


@functools.lru_cache(maxsize=4096)
def _number_style(path: str, text: str) -> tuple[str, float, float, float, str]:
    """What a number's widget needs besides its value: the same from frame to frame of a drag."""
    lo, hi = value_range(path)
    return _fmt_for(text), drag_speed(path), lo, hi, "##" + path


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
    """A number in the C code: looks like text, press and drag to change it (between
    push_code_style() and pop_code_style())."""
    if spec is None:
        spec = NumberSpec(scene, path, text)
    value = spec.value
    imgui.set_next_item_width(imgui.calc_text_size(text).x + 2.0)
    imgui.push_style_color(imgui.Col_.text, NUMBER)
    changed, new = imgui.drag_float(spec.label, value, spec.speed, spec.lo, spec.hi, spec.fmt,
                                    imgui.SliderFlags_.no_round_to_format)
    imgui.pop_style_color()
    _mark(ui, path)
    tooltip_for(scene, path)
    if changed and new != value:
        return Edit(path, value, float(new))
    return None


def drag(label: str, scene: Scene, ui: UiState, path: str, speed: float | None = None, fmt: str | None = None) -> Edit | None:
    old = get_path(scene, path)
    fmt = display_format(path) if fmt is None else fmt
    if isinstance(old, int) and not isinstance(old, bool):
        changed, new = imgui.drag_int(f"{label}##{path}", old, 0.2 if speed is None else speed)
        _mark(ui, path)
        tooltip_for(scene, path)
        return Edit(path, old, int(new)) if changed and new != old else None
    lo, hi = value_range(path)
    changed, new = imgui.drag_float(f"{label}##{path}", float(old), drag_speed(path) if speed is None else speed, lo, hi, fmt)
    _mark(ui, path)
    tooltip_for(scene, path)
    return Edit(path, old, float(new)) if changed and new != old else None


def drag_vec(label: str, scene: Scene, ui: UiState, path: str, speed: float | None = None, fmt: str | None = None) -> Edit | None:
    old = tuple(get_path(scene, path))
    fmt = display_format(path) if fmt is None else fmt
    fn = {2: imgui.drag_float2, 3: imgui.drag_float3, 4: imgui.drag_float4}[len(old)]
    changed, new = fn(f"{label}##{path}", list(old), drag_speed(path + "[0]") if speed is None else speed, 0.0, 0.0, fmt)
    _mark(ui, path)
    tooltip_for(scene, path)
    new = tuple(float(v) for v in new)
    return Edit(path, old, new) if changed and new != old else None


def color(label: str, scene: Scene, ui: UiState, path: str) -> Edit | None:
    old = tuple(get_path(scene, path))
    changed, new = imgui.color_edit4(f"{label}##{path}", list(old), imgui.ColorEditFlags_.float | imgui.ColorEditFlags_.hdr)
    _mark(ui, path)
    tooltip_for(scene, path)
    new = tuple(float(v) for v in new)
    return Edit(path, old, new) if changed and new != old else None


def checkbox(label: str, scene: Scene, ui: UiState, path: str) -> Edit | None:
    old = bool(get_path(scene, path))
    changed, new = imgui.checkbox(f"{label}##{path}", old)
    ui.widget_ids[path] = imgui.get_item_id()
    outline(ui, path)
    tooltip_for(scene, path)
    return Edit(path, old, bool(new)) if changed and new != old else None


def combo(label: str, scene: Scene, ui: UiState, path: str, options: tuple[str, ...]) -> Edit | None:
    old = get_path(scene, path)
    idx = options.index(old) if old in options else 0
    changed, new = imgui.combo(f"{label}##{path}", idx, list(options))
    ui.widget_ids[path] = imgui.get_item_id()
    outline(ui, path)
    tooltip_for(scene, path)
    return Edit(path, old, options[new]) if changed and options[new] != old else None


def field_widget(scene: Scene, ui: UiState, path: str, info: fields.FieldInfo, label: str | None = None) -> Edit | None:
    """The editor widget a described field's kind calls for, labelled by its description."""
    label = info.label if label is None else label
    kind = info.kind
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
