"""Nate's gestures, keys and menus in the real window (issue 12), driven by imgui's test engine:
a vertical drag changes a number, cutoff dragged down from 180 gives 90, r restores the scene as
opened, s moves the glLightfv(GL_POSITION) line, a right-click menu picks a model, Esc asks first."""

from __future__ import annotations

import pytest

from test_app_window import SHINY, make_app, run, xdisplay  # noqa: F401 (fixtures)

pytestmark = pytest.mark.usefixtures("xdisplay")
CUTOFF = "lights[0].spot_cutoff"


def _reveal_code(app, ctx, field):
    """Scroll the command panel until ``field``'s code number is drawn; its item id."""
    from imgui_bundle import imgui

    key = "code:" + field
    win = imgui.internal.find_window_by_name("###Command manipulation")
    ctx.mouse_move_to_pos(imgui.ImVec2(win.pos.x + win.size.x * 0.5, win.pos.y + win.size.y * 0.6))
    ctx.mouse_wheel_y(50.0)  # from the top of the code down
    top, bottom = win.pos.y + 2 * imgui.get_frame_height(), win.pos.y + win.size.y - 2 * imgui.get_frame_height()
    for _ in range(60):
        app.ui.widget_ids.pop(key, None)  # only an id drawn in the frames just run counts
        ctx.yield_(3)
        if key in app.ui.widget_ids:
            rect = ctx.item_info(imgui.test_engine.TestRef(app.ui.widget_ids[key])).rect_full
            if top <= rect.min.y and rect.max.y <= bottom:  # drawn well inside the panel, not at its edge
                return app.ui.widget_ids[key]
            ctx.mouse_wheel_y(-1.0 if rect.max.y > bottom else 1.0)
            continue
        ctx.mouse_wheel_y(-2.0)
    raise AssertionError(f"{field} never came into view in the command panel")


def _press_drag(ctx, app, field, dy, steps=1):
    """Press on a code number and move the mouse ``dy`` pixels down (negative: up) in ``steps``
    frames; the field's value while the button is still down (then it is released)."""
    from imgui_bundle import imgui

    from tutor.scene import get_path

    rect = ctx.item_info(imgui.test_engine.TestRef(_reveal_code(app, ctx, field))).rect_full
    x, y = (rect.min.x + rect.max.x) / 2, (rect.min.y + rect.max.y) / 2
    ctx.mouse_move_to_pos(imgui.ImVec2(x, y))
    ctx.yield_(2)
    ctx.mouse_down(0)
    ctx.yield_(2)
    for k in range(1, steps + 1):
        ctx.mouse_move_to_pos(imgui.ImVec2(x, y + dy * k / steps))
        ctx.yield_(1)
    ctx.yield_(2)
    held = get_path(app.doc.scene, field)
    ctx.mouse_up(0)
    ctx.yield_(2)
    return held


def test_a_vertical_drag_changes_the_number_and_cutoff_goes_from_180_to_90(make_app):
    from tutor.scene import get_path, load_scene
    from tutor.scene.fields import info
    from tutor.scene.model import Material

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(5)
        out["shiny0"] = get_path(app.doc.scene, SHINY)
        out["up"] = _press_drag(ctx, app, SHINY, -40, steps=4)  # up raises
        out["down"] = _press_drag(ctx, app, SHINY, 20, steps=2)
        out["cutoff0"] = get_path(app.doc.scene, CUTOFF)
        out["cutoff"] = _press_drag(ctx, app, CUTOFF, 5)  # down from 180
        out["entries"] = len(app.doc.history.undo_stack)

    run(app, test)
    speed = info(Material, "shininess").speed
    assert out["shiny0"] == get_path(load_scene("lightmaterial"), SHINY)
    assert out["up"] == pytest.approx(out["shiny0"] + 40 * speed, abs=speed)
    assert out["down"] == pytest.approx(out["up"] - 20 * speed, abs=speed)
    assert out["cutoff0"] == 180.0 and out["cutoff"] == 90.0
    assert out["entries"] == 3  # each press-and-drag is one undo step


def test_r_restores_the_scene_as_opened_and_s_moves_the_gl_position_line(make_app):
    from imgui_bundle import imgui

    from tutor.app.state import Edit
    from tutor.codegen import snippet_text
    from tutor.scene import get_path, load_scene

    app = make_app("lightposition")
    out = {}

    def order(scene):
        lines = snippet_text(scene).splitlines()
        pos = next(i for i, line in enumerate(lines) if line.startswith("glLightfv(GL_LIGHT0, GL_POSITION"))
        look = next(i for i, line in enumerate(lines) if line.startswith("gluLookAt("))
        return "before" if pos < look else "after"

    def test(ctx):
        ctx.yield_(5)
        out["order0"] = order(app.doc.scene)
        ctx.key_press(imgui.Key.s)
        ctx.yield_(3)
        out["order1"], out["frame1"] = order(app.doc.scene), app.doc.scene.lights[0].frame
        app.apply([Edit("lights[0].position", get_path(app.doc.scene, "lights[0].position"), (0.0, 2.0, 1.0, 1.0))])
        ctx.yield_(2)
        out["edited"] = app.doc.scene
        ctx.key_press(imgui.Key.r)
        ctx.yield_(3)
        out["reset"] = app.doc.scene
        ctx.key_press(imgui.Key.mod_ctrl | imgui.Key.z)
        ctx.yield_(3)
        out["undone"] = app.doc.scene

    run(app, test)
    assert out["order0"] == "after" and out["order1"] == "before" and out["frame1"] == "eye"
    assert out["reset"] == load_scene("lightposition")
    assert out["undone"] is out["edited"]  # the reset is one undoable step


def test_a_right_click_menu_picks_a_model(make_app):
    from imgui_bundle import imgui

    app = make_app("lightposition")
    out = {}

    def test(ctx):
        ctx.yield_(5)
        out["shape0"] = app.doc.scene.objects[0].shape
        renders = app.views.renders["screen"]
        ref = imgui.test_engine.TestRef(app.ui.widget_ids["view:screen"])
        ctx.item_click(ref, imgui.MouseButton_.right)
        ctx.yield_(2)
        out["pick"] = app.ui.pick  # a right click does not pick
        ctx.set_ref("//$FOCUSED")
        ctx.menu_click("Models/glutSolidTorus")
        ctx.yield_(3)
        out["shape1"] = app.doc.scene.objects[0].shape
        out["redrawn"] = app.views.renders["screen"] > renders
        ctx.item_click(ref, imgui.MouseButton_.right)
        ctx.yield_(2)
        ctx.set_ref("//$FOCUSED")
        ctx.menu_click("Models/goblet.obj")  # a shipped OBJ model
        ctx.yield_(3)
        out["model2"] = app.doc.scene.objects[0]

    run(app, test)
    assert out["shape0"] == "obj" and out["shape1"] == "torus"  # lightposition's soccer ball, then GLUT's torus
    assert out["pick"] is None and out["redrawn"]
    assert out["model2"].shape == "obj" and out["model2"].arg("path").endswith("goblet.obj")


def test_esc_asks_before_quitting_over_unsaved_edits_and_f1_shows_the_help(make_app):
    from imgui_bundle import imgui

    from tutor.app.state import Edit
    from tutor.scene import get_path

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(3)
        ctx.key_press(imgui.Key.f1)
        ctx.yield_(3)
        out["help"] = app.ui.help_page == "Gestures and keys" and ctx.item_exists("//###Help")
        ctx.key_press(imgui.Key.f1)
        ctx.yield_(2)
        app.apply([Edit(SHINY, get_path(app.doc.scene, SHINY), 77.0)])
        ctx.key_press(imgui.Key.escape)
        ctx.yield_(3)
        out["asked"] = ctx.item_exists("//###Quit with unsaved changes?/Cancel##quit")
        ctx.item_click("//###Quit with unsaved changes?/Cancel##quit")
        ctx.yield_(3)
        out["exit"] = __import__("imgui_bundle").hello_imgui.get_runner_params().app_shall_exit

    run(app, test)
    assert out["help"] and out["asked"]
    assert out["exit"] is False


def test_typed_values_bypass_the_drag_rules_and_are_refused_with_the_reason(make_app):
    from imgui_bundle import imgui

    from tutor.scene import get_path

    app = make_app("lightposition")
    out = {}
    w = "lights[0].position[3]"

    def test(ctx):
        ctx.yield_(5)
        ctx.item_input_value(imgui.test_engine.TestRef(_reveal_code(app, ctx, CUTOFF)), "120")
        ctx.yield_(3)
        out["cutoff"], out["error"] = get_path(app.doc.scene, CUTOFF), app.ui.error
        ctx.item_input_value(imgui.test_engine.TestRef(_reveal_code(app, ctx, w)), "0.5")
        ctx.yield_(3)
        out["w"] = get_path(app.doc.scene, w)

    run(app, test)
    assert out["cutoff"] == 180.0
    assert "spot_cutoff" in out["error"] and "0..90 (or 180)" in out["error"]
    assert out["w"] == 0.5  # a drag steps w between 0 and 1; typing takes any value
