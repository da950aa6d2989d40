"""Help: a menu and a window (F1) with the gestures and keys, a page per lecture topic
(each opening its presets), where files are saved, and "about".

A topic page says nothing of its own about a field: it lists the fields the topic
is about with their help from the field's one description (``tutor.scene.fields``),
and each preset with its title and notes from the preset's file.
"""

from __future__ import annotations

import os

from imgui_bundle import imgui

from ...i18n import N_, _
from ...scene import Light, LightModel, Material, Scene, State, fields, load_scene, presets
from ..state import Edit, UiState
from .widgets import DIM, NUMBER

KEYS = N_("Gestures and keys")
FILES = N_("Where files are saved")
ABOUT = N_("About")
NOT_INSTALLED = N_("(not installed as a package)")

# (what, how): the key names stay as they are; the gestures' names and every explanation are translated.
GESTURES = (
    (N_("Command panel"), N_("press on a number and drag up or down (Nate's way) or left or right: the axis the "
                             "mouse moves along first wins; up and right raise it. Shift drags finely. The drag "
                             "stops at the field's GL range; GL_SPOT_CUTOFF steps from 90 to 180 and back; "
                             "GL_POSITION's w steps between 0 and 1. Ctrl-click or double-click a number to type "
                             "any value (Enter keeps it, Esc drops it); hover it for what it means, its range and "
                             "its GL default. A value GL would refuse is refused, with the reason in red. "
                             "Right-click: reset, sections, quit.")),
    (N_("Screen-space view"), N_("drag: spin the objects (the lights stay); wheel: zoom; click a point: \"Why this "
                                 "color\" shows the lighting equation there, with N, L and H in the world view; "
                                 "right-click: models, shading and the specular model (GL's Blinn or the "
                                 "lecture's Phong, then R in magenta).")),
    (N_("World-space view"), N_("drag: orbit the scene; drag a light's glyph: move the light (or turn a directional "
                                "light); wheel: distance. N is yellow, L orange, H cyan. Right-click: materials, "
                                "lights and which glyphs show.")),
    ("R", N_("reset to the scene as it was opened (Ctrl+Z undoes it).")),
    ("S", N_("swap the selected light's frame: its glLightfv(GL_POSITION) line moves before gluLookAt (the "
             "light moves with the eye) or after it (the light stays in the world).")),
    ("Esc", N_("quit (asks first when there are unsaved changes).")),
    (N_("Editors"), N_("every light, the light model, the materials, color material, shading and the camera; "
                       "the same fields as the code, with the same help on hover.")),
    ("Ctrl+Z / Ctrl+Shift+Z (Ctrl+Y)", N_("undo / redo every edit (a whole drag is one step).")),
    ("Ctrl+O / Ctrl+S", N_("open a scene / save it (File > Save as... for a new file).")),
    ("F1", N_("this help.")),
)

# The lecture's topics: (title, the fields it is about as (class, name), the presets that show it).
TOPICS = (
    (N_("Lights: directional and positional"), ((Light, "position"), (Light, "ambient"), (Light, "diffuse"),
                                                 (Light, "specular"), (Light, "frame")),
     ("light", "lightposition")),
    (N_("Spot lights and attenuation"), ((Light, "spot_direction"), (Light, "spot_cutoff"), (Light, "spot_exponent"),
                                         (Light, "constant_attenuation"), (Light, "linear_attenuation"),
                                         (Light, "quadratic_attenuation")),
     ("spotlight", "fails-spot", "fails-cutoff", "fails-light-at-vertex")),
    (N_("The light model"), ((LightModel, "ambient"), (LightModel, "local_viewer"), (LightModel, "two_side"),
                             (LightModel, "color_control")),
     ("two-side",)),
    (N_("Materials"), ((Material, "ambient"), (Material, "diffuse"), (Material, "specular"), (Material, "emission"),
                       (Material, "shininess")),
     ("material", "teapots", "lightmaterial")),
    (N_("The reflection equation"), ((Material, "shininess"), (Light, "diffuse"), (Light, "specular")),
     ("lightmaterial", "fails-shininess0", "fails-grazing", "fails-tiny-highlight")),
    (N_("Normals"), ((State, "normalize"), (State, "rescale_normal")), ("fails-normalize", "fails-poles")),
    (N_("Flat and smooth shading"), ((State, "shading"),),
     ("smooth", "fails-facets", "gouraud-fails", "fails-highlight")),
    (N_("The homework: hw5"), (), ("hw5",)),
)
PAGES = (KEYS,) + tuple(t[0] for t in TOPICS) + (FILES, ABOUT)


def about(gl_info: dict, config) -> dict:
    """What "About" shows: the versions of the tutor and what it runs on, the GL in use."""
    import platform
    from importlib import metadata

    out = {}
    for dist in ("gl-lighting-tutor", "imgui-bundle", "moderngl", "glfw", "numpy"):
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = NOT_INSTALLED
    out["Python"] = platform.python_version()
    for key in ("GL_RENDERER", "GL_VERSION", "GL_VENDOR"):
        out[key] = gl_info.get(key, "?")
    out["config"] = str(config)
    return out


def menu(ui: UiState) -> None:
    """The Help menu: one item a page."""
    if imgui.begin_menu(_("Help")):
        for page in PAGES:
            if imgui.menu_item(_(page), "F1" if page == KEYS else "", ui.help_page == page)[0]:
                ui.help_page = page
        imgui.end_menu()


def _wrapped(text: str, color=None) -> None:
    imgui.push_text_wrap_pos(0.0)
    if color is None:
        imgui.text_unformatted(text)
    else:
        imgui.text_colored(color, text)
    imgui.pop_text_wrap_pos()


def _topic(ui: UiState, title: str, about: tuple, names: tuple[str, ...]) -> None:
    for cls, name in about:
        d = fields.info(cls, name)
        imgui.text_colored(NUMBER, d.gl)
        rng = " " + _("Range: {range}.").format(range=_(d.range.describe())) if d.range is not None else ""
        _wrapped(_(d.help) + rng)
    for name in names:
        imgui.separator()
        if imgui.button(_("Open {name}").format(name=name) + f"###help-open-{name}"):
            ui.request("open", name)
        imgui.same_line()
        imgui.text(_(presets.scene_title(name)))
        _wrapped(_notes(name), DIM)


def _notes(name: str) -> str:
    try:
        return _(load_scene(name).notes)
    except Exception as e:  # a broken preset: say so, as `tutor presets` does
        return _("(broken preset: {error})").format(error=e)


def _files(ui: UiState) -> None:
    _wrapped(_("Scenes, C programs and PNG pictures go where you choose in the file dialog; it starts in the "
             "open scene's folder (the folder the tutor was started from for a preset or a new scene) and shows "
             "the full path. A relative path, on the command line or typed, means the folder the tutor was "
             "started from."))
    imgui.text(_("The tutor was started from: {path}").format(path=os.getcwd()))
    config = ui.about.get("config", "")
    imgui.text(_("The tutor's own files:"))
    for name, what in (("autosave.toml", N_("the scene with unsaved edits, offered back after a crash")),
                       ("recent.json", N_("File > Recent")), ("layout.ini", N_("the window's layout"))):
        imgui.bullet_text(f"{config}/{name}: {_(what)}" if config else f"{name}: {_(what)}")


def _about(ui: UiState) -> None:
    for key, value in ui.about.items():
        if key != "config":
            imgui.text_colored(DIM, f"{key}:")
            imgui.same_line()
            imgui.text_unformatted(_(value) if value == NOT_INSTALLED else str(value))


def show(scene: Scene, ui: UiState) -> list[Edit]:
    """The Help window when a page is chosen (F1 opens and closes it)."""
    if imgui.is_key_pressed(imgui.Key.f1, False):
        ui.help_page = None if ui.help_page else KEYS
    if ui.help_page is None:
        return []
    em = imgui.get_font_size()
    imgui.set_next_window_size(imgui.ImVec2(em * 50, em * 30), imgui.Cond_.first_use_ever)
    opened, keep = imgui.begin(_("Help") + "###Help", True)  # its imgui id stays "Help" (main.window_label)
    if opened:
        imgui.begin_child("pages", imgui.ImVec2(em * 15, 0), imgui.ChildFlags_.resize_x)
        for page in PAGES:
            if imgui.selectable(_(page), ui.help_page == page)[0]:
                ui.help_page = page
        imgui.end_child()
        imgui.same_line()
        imgui.begin_child("page", imgui.ImVec2(0, 0))
        page = ui.help_page
        imgui.text(_(page))
        imgui.separator()
        if page == KEYS:
            for what, how in GESTURES:
                imgui.text_colored(NUMBER, _(what))
                _wrapped(_(how))
        elif page == FILES:
            _files(ui)
        elif page == ABOUT:
            _about(ui)
        else:
            _topic(ui, *next(t for t in TOPICS if t[0] == page))
        imgui.end_child()
    imgui.end()
    if not keep:
        ui.help_page = None
    return []
