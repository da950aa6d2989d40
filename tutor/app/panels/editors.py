"""Editors beside the code: lights, light model, materials, state, objects, camera."""

from __future__ import annotations

import dataclasses

from imgui_bundle import imgui

from ...scene import (ColorMaterial, Fog, Light, LightModel, LookAt, Material, Object, Perspective, Scene, State, Transform,
                      get_path, object_materials, presets)
from ...i18n import N_, _
from ...scene import fields
from ...scene.fields import described, info
from ...scene.fields import names as described_names
from ...scene.model import LIGHT_KINDS, MAX_LIGHTS, OBJ_ARGS, SHAPE_ARG_INFO, SHAPE_ARGS
from ...accuracy.tessellation import CURVED
from ..state import Edit, UiState, new_light, structure_key
from .widgets import DIM, ERROR, combo, described_widgets, drag, drag_vec, field_widget

SHAPES = tuple(s for s in SHAPE_ARGS if s not in ("triangles", "obj", "lines"))  # obj: File > Import model
_LIGHT_TAB: dict[str, int] = {}  # the light whose tab was shown last frame (key S swaps the selected light)


def _rounded(value):
    return tuple(round(v, 3) for v in value) if isinstance(value, tuple) else f"{value:g}"


# The words the editors build from the scene's own names: GLUT's arguments and the transforms' kinds.
WORDS = {w: w for w in (N_("radius"), N_("size"), N_("base"), N_("height"), N_("inner_radius"), N_("outer_radius"),
                        N_("slices"), N_("stacks"), N_("sides"), N_("rings"),
                        N_("translate"), N_("rotate"), N_("scale"))}


def _add(edits: list[Edit], e: Edit | None) -> None:
    if e is not None:
        edits.append(e)


def _lights(scene: Scene, ui: UiState, edits: list[Edit]) -> None:
    present = {L.id: i for i, L in enumerate(scene.lights)}
    if imgui.begin_tab_bar("lights"):
        for lid in range(MAX_LIGHTS):
            label = f"{lid}{'*' if lid in present and scene.lights[present[lid]].enabled else ''}###light{lid}"
            if not imgui.begin_tab_item(label)[0]:
                continue
            if lid not in present:
                _add_light(scene, lid, edits)
                imgui.end_tab_item()
                continue
            i = present[lid]
            if _LIGHT_TAB.get("shown") != i:  # the student opened this light's tab: it is the selected light
                _LIGHT_TAB["shown"] = ui.selected_light = i
            L = scene.lights[i]
            p = f"lights[{i}]"
            _add(edits, field_widget(scene, ui, f"{p}.enabled", info(Light, "enabled")))
            kind = LIGHT_KINDS.index(L.kind)
            changed, kind_new = imgui.combo(_("type") + f"###type{p}", kind, [_(k) for k in LIGHT_KINDS])
            if changed and kind_new != kind:
                made = L.as_kind(LIGHT_KINDS[kind_new])
                edits += [Edit(f"{p}.{name}", getattr(L, name), getattr(made, name))
                          for name in described_names(Light) if getattr(made, name) != getattr(L, name)]
            edits += described_widgets(scene, ui, Light, p, skip=("id", "enabled"))
            if imgui.button(_("Remove GL_LIGHT{n}").format(n=lid) + f"###remove{lid}"):
                edits.append(Edit("lights", scene.lights, scene.lights[:i] + scene.lights[i + 1 :]))
            imgui.end_tab_item()
        imgui.end_tab_bar()


def _start_text(lid: int) -> str:
    """What Add sets away from GL's defaults, in GL's words (empty when nothing)."""
    new = new_light(lid)
    changed = [d for d in fields.described(Light) if d.name in fields.starts(Light)
               and getattr(new, d.name) != getattr(Light(id=lid), d.name)]
    return ", ".join(f"{d.info.gl} ({', '.join(fields.fmt_number(v) for v in getattr(new, d.name))})" for d in changed)


def _add_light(scene: Scene, lid: int, edits: list[Edit]) -> None:
    imgui.text_colored(DIM, _("GL_LIGHT{n} is not set up (GL defaults, disabled).").format(n=lid))
    if imgui.button(_("Add GL_LIGHT{n}").format(n=lid) + f"###add{lid}"):
        lights = tuple(sorted(scene.lights + (new_light(lid),), key=lambda L: L.id))
        edits.append(Edit("lights", scene.lights, lights))
    start = _start_text(lid)
    if start:
        imgui.push_text_wrap_pos(0.0)
        text = _("Add turns it on with {calls}: GL's defaults for GL_LIGHT{n} are black, so it would add only "
                 "its ambient. The code panel shows these calls.")
        imgui.text_colored(DIM, text.format(calls=start, n=lid))
        imgui.pop_text_wrap_pos()


def _light_model(scene: Scene, ui: UiState, edits: list[Edit]) -> None:
    edits += described_widgets(scene, ui, LightModel, "light_model")


def _state(scene: Scene, ui: UiState, edits: list[Edit]) -> None:
    st = scene.state
    edits += described_widgets(scene, ui, State, "state", skip=("clip_planes",))
    on = st.color_material is not None
    changed, v = imgui.checkbox("GL_COLOR_MATERIAL", on)
    if changed:
        edits.append(Edit("state.color_material", st.color_material, None if on else ColorMaterial()))
    if on:
        edits += described_widgets(scene, ui, ColorMaterial, "state.color_material")
    _add(edits, field_widget(scene, ui, "clear_color", info(Scene, "clear_color")))


def _material(scene: Scene, ui: UiState, edits: list[Edit], i: int, which: str) -> None:
    obj = scene.objects[i]
    front, back = object_materials(scene, obj)
    mat = front if which == "material" else back
    ref = getattr(obj, which)
    p = f"objects[{i}].{which}"
    name = ref if isinstance(ref, str) else (_("GL default") if ref is None else _("inline"))
    if imgui.begin_combo(_("preset") + f"###preset{p}", name):
        for m in presets.material_names():
            if imgui.selectable(m, m == ref)[0]:
                edits.append(Edit(p, ref, presets.material(m)))
        imgui.end_combo()
    imgui.set_item_tooltip(_("Copies a preset material (from the lecture's tables) into this object; then every value is editable."))
    if which == "back_material":
        imgui.same_line()
        if ref is None:
            if imgui.small_button(_("separate back") + f"###separate{p}"):
                edits.append(Edit(p, None, front))
            imgui.text_colored(DIM, _("The back face uses the front material."))
            return
        if imgui.small_button(_("same as front") + f"###same{p}"):
            edits.append(Edit(p, ref, None))
            return
    if not isinstance(ref, Material):
        # a named or default material: show it, and make it inline on the first change
        if imgui.small_button(_("make editable") + f"###editable{p}"):
            edits.append(Edit(p, ref, mat))
        imgui.text_colored(DIM, "  ".join(f"{_(d.info.label)} {_rounded(getattr(mat, d.name))}" for d in described(Material)))
        return
    edits += described_widgets(scene, ui, Material, p)


def _auto_progress(step) -> tuple[float, str]:
    """How far ``auto`` is (0..1: the ground truth the first third, each shading's levels a third, of the
    levels it may try: it stops at the first good enough) and what it did last, from its last Step."""
    if step is None:
        return 0.0, _("auto: starting")
    if step.stage == "truth":
        return step.done / max(step.total, 1) / 3.0, _("auto: ray-casting the exact picture, row {n} of {total}").format(
            n=step.done, total=step.total)
    base = 1.0 / 3.0 if step.method == "smooth" else 2.0 / 3.0
    if step.stage == "timing":
        return base + 1.0 / 3.0, _("auto: timing {shading} shading").format(shading=_(step.method))
    return base + step.done / max(step.total, 1) / 3.0, _("auto: measuring {shading} at level {level}").format(
        shading=_(step.method), level=step.level)


def _auto(scene: Scene, ui: UiState, i: int) -> None:
    """The "auto (choose slices)" button, its progress while it measures and, until the next structural
    change, what it chose and why.  The button is disabled while auto measures (any object)."""
    p = f"objects[{i}]"
    running = ui.auto_progress is not None
    imgui.begin_disabled(running)
    if imgui.button(_("auto (choose shading and slices)") + f"###auto{p}"):
        ui.request("auto_tessellation", i)
        ui.status = _("auto: measuring {object} ...").format(object=p)
    imgui.end_disabled()
    ui.widget_ids[f"auto:{p}"] = imgui.get_item_id()
    imgui.set_item_tooltip(_("The coarsest model that is good enough: for Gouraud and for per-pixel shading, the fewest "
                             "slices and stacks whose picture stays within 2/255 of the lighting equation on the exact "
                             "surface, for this view, lights and material; then the faster of the two (one undoable edit)."))
    if running and ui.auto_progress[0] == i:
        fraction, label = _auto_progress(ui.auto_progress[1])
        imgui.progress_bar(fraction, imgui.ImVec2(imgui.get_font_size() * 16, 0), label)
    note = ui.auto_note
    if note is not None and note.get("structure") != structure_key(scene):
        note = ui.auto_note = None  # an object or light added, removed or replaced: the note no longer applies
    if note is not None and note.get("index") == i:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(ERROR if note.get("error") else DIM, note["text"])
        imgui.pop_text_wrap_pos()
        note["shown"] = note.get("shown", 0) + 1


def _objects(scene: Scene, ui: UiState, edits: list[Edit]) -> None:
    n = len(scene.objects)
    if n:
        ui.selected_object = min(ui.selected_object, n - 1)
        names = [f"{k}: {o.shape}" for k, o in enumerate(scene.objects)]
        imgui.set_next_item_width(imgui.get_font_size() * 10)
        ui.selected_object = imgui.combo(_("object") + "###object", ui.selected_object, names)[1]
    if imgui.begin_combo("##add", _("add a GLUT solid"), imgui.ComboFlags_.width_fit_preview):
        for s in SHAPES:
            if imgui.selectable(s, False)[0]:
                edits.append(Edit("objects", scene.objects, scene.objects + (Object(shape=s, material=Material()),)))
                ui.selected_object = n
        imgui.end_combo()
    if not n:
        return
    i = ui.selected_object
    obj = scene.objects[i]
    p = f"objects[{i}]"
    if imgui.small_button(_("remove") + f"###remove{p}"):
        edits.append(Edit("objects", scene.objects, scene.objects[:i] + scene.objects[i + 1 :]))
        return
    if obj.shape == "obj":
        _obj_args(scene, ui, edits, p)
    elif obj.shape not in ("triangles", "lines"):
        cur = SHAPES.index(obj.shape) if obj.shape in SHAPES else 0
        changed, new = imgui.combo(_("shape") + f"###shape{p}", cur, list(SHAPES))
        if changed and SHAPES[new] != obj.shape:
            o2 = Object(shape=SHAPES[new], transform=obj.transform, material=obj.material, back_material=obj.back_material, color=obj.color)
            edits.append(Edit(p, obj, o2))
        for name, _value in obj.args:
            info = SHAPE_ARG_INFO[name]
            if info.kind == "choice":  # a GLU quadric's normals and orientation, shown as GLU's enums
                _add(edits, combo(_(info.label), scene, ui, f"{p}.{name}", info.choice_values,
                                  [gl for _value, gl in info.choices]))
                continue
            _add(edits, drag(_(WORDS.get(name, name)), scene, ui, f"{p}.{name}"))
        if obj.shape in CURVED:
            _auto(scene, ui, i)
    edits += described_widgets(scene, ui, Object, p, skip=() if obj.shape.startswith("glu_") else ("draw_style",))
    imgui.text(_("transforms (applied in this order, as in the code):"))
    for j, t in enumerate(obj.transform):
        _add(edits, drag_vec(_(WORDS.get(t.kind, t.kind)), scene, ui, f"{p}.transform[{j}].values", speed=0.5 if t.kind == "rotate" else 0.02))
        imgui.same_line()
        if imgui.small_button(f"x##{p}t{j}"):
            edits.append(Edit(f"{p}.transform", obj.transform, obj.transform[:j] + obj.transform[j + 1 :]))
    for kind, values in (("translate", (0.0, 0.0, 0.0)), ("rotate", (0.0, 0.0, 1.0, 0.0)), ("scale", (1.0, 1.0, 1.0))):
        if imgui.small_button(f"+ {_(WORDS[kind])}###{kind}{p}"):
            edits.append(Edit(f"{p}.transform", obj.transform, obj.transform + (Transform(kind, values),)))
        imgui.same_line()
    imgui.new_line()
    if imgui.tree_node(_("front material") + f"###front{p}"):
        _material(scene, ui, edits, i, "material")
        imgui.tree_pop()
    if imgui.tree_node(_("back material") + f"###back{p}"):
        _material(scene, ui, edits, i, "back_material")
        imgui.tree_pop()


def _obj_args(scene: Scene, ui: UiState, edits: list[Edit], p: str) -> None:
    """An OBJ model's file (shown) and its options (edited, by their descriptions)."""
    obj = get_path(scene, p)
    imgui.text(_("model: {path}").format(path=obj.arg('path')))
    for name in OBJ_ARGS[1:]:
        _add(edits, field_widget(scene, ui, f"{p}.{name}", SHAPE_ARG_INFO[name]))


def _camera(scene: Scene, ui: UiState, edits: list[Edit]) -> None:
    cam = scene.camera
    if cam.look_at is None:
        if imgui.button(_("add gluLookAt") + "###lookat"):
            edits.append(Edit("camera.look_at", None, LookAt(eye=(0.0, 0.0, 3.0), center=(0.0, 0.0, 0.0))))
    else:
        edits += described_widgets(scene, ui, LookAt, "camera.look_at")
    if cam.perspective is not None:
        edits += described_widgets(scene, ui, Perspective, "camera.perspective")
    elif imgui.button(_("use gluPerspective") + "###perspective"):
        edits.append(Edit("camera", cam, dataclasses.replace(cam, perspective=Perspective(), ortho=None)))


def show(scene: Scene, ui: UiState) -> list[Edit]:
    edits: list[Edit] = []
    imgui.push_item_width(-imgui.get_font_size() * 7.5)
    if imgui.collapsing_header(_("Lights") + "###Lights", imgui.TreeNodeFlags_.default_open):
        _lights(scene, ui, edits)
    if imgui.collapsing_header(_("Objects and materials") + "###Objects", imgui.TreeNodeFlags_.default_open):
        _objects(scene, ui, edits)
    if imgui.collapsing_header(_("Light model") + "###Light model"):
        _light_model(scene, ui, edits)
    if imgui.collapsing_header(_("State: shading, normals, color material") + "###State"):
        _state(scene, ui, edits)
    if imgui.collapsing_header(_("Camera") + "###Camera"):
        _camera(scene, ui, edits)
    if imgui.collapsing_header(_("Fog") + "###Fog"):
        edits += described_widgets(scene, ui, Fog, "fog")
    imgui.pop_item_width()
    return edits
