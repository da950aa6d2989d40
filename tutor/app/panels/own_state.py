"""Widgets for an object's own GL state (tutor/scene/object_state.py): each field is either
"(the scene's)" (None) or a value of its own."""

from __future__ import annotations

from imgui_bundle import imgui

from ...i18n import _
from ...scene import Scene, fields, get_path
from ..state import Edit, UiState

SCENES = "(the scene's)"


def is_own_state(path: str, info: fields.FieldInfo) -> bool:
    """Whether ``path`` is one of an object's own-state fields (None: the scene's)."""
    from ...scene.object_state import OVERRIDES

    return path.startswith("objects[") and path.rsplit(".", 1)[-1] in OVERRIDES and info.no_default == SCENES


def own_state_widget(scene: Scene, ui: UiState, path: str, info: fields.FieldInfo, label: str, tooltip) -> Edit | None:
    """A combo of "(the scene's)" and the field's own values (a bool's on and off; for the lights
    on, "own" and a checkbox per scene light)."""
    old = get_path(scene, path)
    if info.kind == "bool":
        options, names = (None, True, False), [_(SCENES), _("on"), _("off")]
    elif info.kind == "ids":
        options, names = (None, "own"), [_(SCENES), _("own")]
    else:
        options = (None, *info.choice_values)
        names = [_(SCENES)] + [_(v) for v in info.choice_values]
    current = "own" if info.kind == "ids" and old is not None else old
    idx = options.index(current) if current in options else 0
    changed, new = imgui.combo(f"{label}###{path}", idx, names)
    ui.widget_ids[path] = imgui.get_item_id()
    tooltip(scene, path)
    if info.kind == "ids":
        return _lights(scene, ui, path, old, changed and options[new] != current, options[new])
    return Edit(path, old, options[new]) if changed and options[new] != old else None


def _lights(scene: Scene, ui: UiState, path: str, old, switched: bool, choice) -> Edit | None:
    if switched:  # to "own": the lights the scene has on; back to the scene's: None
        on = tuple(sorted(L.id for L in scene.lights if L.enabled))
        return Edit(path, old, on if choice == "own" else None)
    if old is None:
        return None
    edit = None
    for light in sorted(scene.lights, key=lambda L: L.id):
        imgui.same_line()
        ticked = light.id in old
        changed, now = imgui.checkbox(f"GL_LIGHT{light.id}###{path}.{light.id}", ticked)
        if changed and now != ticked:
            new = tuple(sorted(set(old) ^ {light.id}))
            edit = Edit(path, old, new)
    return edit
