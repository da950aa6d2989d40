"""The keys' commands without a window: r resets to the scene as opened (undoable), s moves
the selected light's glLightfv(GL_POSITION) line across gluLookAt."""

from __future__ import annotations

from tutor.scene import fields

from tutor.app.commands import KEYS, key_label, selected_light, swap_frame_edit
from tutor.app.state import Document, Edit, UiState
from tutor.codegen import snippet_text
from tutor.scene import get_path, load_scene

SHINY = "objects[0].material.shininess"


def test_reset_goes_back_to_the_scene_as_opened_and_undo_brings_the_edits_back():
    opened = load_scene("lightmaterial")
    doc = Document(opened, "lightmaterial")
    doc.apply([Edit(SHINY, get_path(opened, SHINY), 77.0)])
    doc.history.seal()
    doc.apply([Edit("lights[0].frame", "world", "eye")])
    edited = doc.scene
    assert doc.reset()
    assert doc.scene == opened
    assert not doc.reset()  # nothing left to reset
    assert doc.undo() and doc.scene == edited


def test_reset_after_an_open_goes_to_the_newly_opened_scene_and_undoing_the_open_restores_the_old_one():
    first, second = load_scene("lightmaterial"), load_scene("hw5")
    doc = Document(first, "lightmaterial")
    doc.open(second, "hw5")
    doc.apply([Edit("clear_color", second.clear_color, (0.5, 0.5, 0.5, 1.0))])
    assert doc.reset() and doc.scene == second
    assert doc.undo() and doc.undo()  # the reset, the edit
    assert doc.undo() and doc.scene == first  # the open
    doc.apply([Edit(SHINY, get_path(first, SHINY), 5.0)])
    assert doc.reset() and doc.scene == first


def test_swap_moves_the_gl_position_line_across_glulookat():
    scene = load_scene("lightposition")
    edit = swap_frame_edit(scene, 0)
    doc = Document(scene)
    assert doc.apply([edit])

    def lines(s):
        text = snippet_text(s).splitlines()
        pos = next(i for i, line in enumerate(text) if "GL_POSITION" in line and "glLightfv" in line)
        look = next(i for i, line in enumerate(text) if line.startswith("gluLookAt("))
        return pos, look

    p0, l0 = lines(scene)
    p1, l1 = lines(doc.scene)
    assert (p0 > l0) != (p1 > l1)
    assert doc.apply([swap_frame_edit(doc.scene, 0)]) and doc.scene == scene


def test_the_selected_light_falls_back_to_the_first():
    scene = load_scene("hw5")
    ui = UiState(selected_light=len(scene.lights) + 3)
    assert selected_light(scene, ui) == 0 and ui.selected_light == 0


def test_every_key_has_a_label():
    assert {key_label(c) for c in KEYS} == {"R", "S", "Esc"}  # F1 is the Help window's (panels/help_pages.py)


def test_every_model_entry_replaces_the_selected_object_and_keeps_its_material():
    from tutor.app.models import model_edit, model_entries
    from tutor.app.state import apply_edits
    from tutor.scene.model import SHAPE_ARGS

    scene = load_scene("hw5")
    entries = model_entries()
    assert {e.shape for e in entries} >= set(SHAPE_ARGS) - {"triangles", "lines"}
    for entry in entries:
        new = apply_edits(scene, [model_edit(scene, 1, entry)])  # validated as the loader reads it
        obj = new.objects[1]
        assert obj.shape == entry.shape
        assert obj.material == scene.objects[1].material and obj.transform == scene.objects[1].transform
        assert obj.front_face == ("cw" if entry.shape == "teapot" else "ccw")
        assert new.objects[0] == scene.objects[0]
    empty = load_scene("hw5").__class__()
    added = apply_edits(empty, [model_edit(empty, 0, entries[1])])
    assert [o.shape for o in added.objects] == [entries[1].shape]


def test_the_code_menu_lists_the_code_sections():
    from tutor.app.panels.code import _lines
    from tutor.app.panels.menus import sections

    lines = _lines(load_scene("lightmaterial"), 80)
    titles = [t for _, t in sections(lines)]
    assert "light model" in titles
    assert any(t.startswith("GL_LIGHT0") for t in titles)
    assert any(t.startswith("objects[0]") for t in titles)
    for k, _ in sections(lines):
        assert lines[k][0]


def test_the_world_view_kept_in_the_scene_gives_back_the_same_camera_and_saves():
    from tutor.app.panels.menus import world_view_of
    from tutor.app.state import apply_edits
    from tutor.render import world_camera
    from tutor.scene import dumps_scene, parse_scene

    scene = load_scene("lightposition")
    cam = world_camera(scene).orbited(-700.0, 30.0)  # orbited past a whole turn
    new = apply_edits(scene, [Edit("world_view", scene.world_view, world_view_of(cam))])  # validated
    back = world_camera(parse_scene(dumps_scene(new)))
    f32 = fields.to_float32  # a file holds every float field as the float32 GL would (issue 13)
    assert back.pitch == f32(cam.pitch) and back.distance == f32(cam.distance)
    assert back.center == tuple(f32(c) for c in cam.center)
    assert -180.0 <= back.yaw < 180.0 and (back.yaw - cam.yaw) % 360.0 == 0.0


# -- the one command table: every command the window asks for has its handler there -------------------


def _requested_names() -> set[str]:
    """The command names the app's sources pass to ``ui.request("name", ...)`` as a literal, read with ``ast``."""
    import ast
    from pathlib import Path

    names = set()
    for path in sorted((Path(__file__).resolve().parent.parent / "tutor" / "app").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "request"
                    and node.args and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str)):
                names.add(node.args[0].value)
    return names


def test_every_command_the_window_asks_for_is_in_the_one_table():
    from tutor.app import course_view, dialogs
    from tutor.app.commands import table

    asked = _requested_names() | set(KEYS) | {k.command for k in dialogs.KINDS.values()} | set(course_view.COMMANDS)
    assert {"open", "undo", "pick", "lesson", "swap_frame"} <= asked  # the scan sees the panels' requests
    missing = sorted(asked - set(table()))
    assert not missing, f"requested but in no table: {missing}"


def test_run_dispatches_through_the_table_and_refuses_an_unknown_name():
    from tutor.app.commands import run

    class FakeApp:
        def __init__(self):
            self.calls = []

        def undo(self, redo=False):
            self.calls.append(("undo", redo))

        def save(self, path):
            self.calls.append(("save", path))

    app = FakeApp()
    assert run(app, "redo") and run(app, "undo") and run(app, "save", "x.toml")
    assert app.calls == [("undo", True), ("undo", False), ("save", "x.toml")]
    assert not run(app, "no_such_command") and len(app.calls) == 3
