"""Lesson 14 in the real window (Xvfb, imgui's test engine): the specular model switched in the editors
changes the picture, the inspector shows GL's (N.H)^shininess and the lecture's (V.R)^n, and the screen view's
right-click menu switches it back."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from test_app_window import make_app, run, xdisplay  # noqa: F401  (the window's fixtures)

pytestmark = pytest.mark.skipif(shutil.which("Xvfb") is None, reason="needs Xvfb")


def test_lesson_14_switches_the_highlight_and_the_inspector_shows_both(make_app):
    from imgui_bundle import imgui

    from tutor.lessons.catalog import lesson
    from tutor.lighting import shade
    from tutor.scene import get_path

    app = make_app()
    out = {}

    def snap(ctx):
        n = len(app.snaps)
        app.want_snap = 2
        for _ in range(20):
            ctx.yield_(1)
            if len(app.snaps) > n:
                return app.snaps[-1]
        raise AssertionError("no snapshot")

    def test(ctx):
        ctx.yield_(3)
        app.ui.request("lesson", 14)
        ctx.yield_(4)
        out["lesson"] = app.course.lesson.number
        out["blinn"] = snap(ctx)
        ctx.set_ref("###Editors")
        ctx.item_open("###State")
        ctx.yield_(3)
        out["widget"] = "state.specular_model" in app.ui.widget_ids
        ctx.combo_click("###state.specular_model/phong")
        ctx.yield_(4)
        out["model"] = get_path(app.doc.scene, "state.specular_model")
        out["phong"] = snap(ctx)
        x, y, w, h = app.ui.view_rects["screen"]
        u, v = lesson(14).pick
        ctx.mouse_move_to_pos(imgui.ImVec2(x + w * u, y + h * v))
        ctx.mouse_click(0)
        ctx.yield_(5)
        out["pick"] = app.ui.pick
        out["rows"] = list(app.ui.inspector_rows)
        out["scene"] = app.display_scene()
        # the screen view's right-click menu switches it back
        ctx.item_click(imgui.test_engine.TestRef(app.ui.widget_ids["view:screen"]), imgui.MouseButton_.right)
        ctx.yield_(2)
        ctx.set_ref("//$FOCUSED")
        ctx.menu_click("specular model/blinn")
        ctx.yield_(3)
        out["menu"] = get_path(app.doc.scene, "state.specular_model")
        out["blinn_again"] = snap(ctx)

    run(app, test)
    assert out["lesson"] == 14 and out["widget"] and out["model"] == "phong"
    assert np.abs(out["blinn"].astype(int) - out["phong"].astype(int)).max() > 40  # the highlight changed
    p = out["pick"]
    lt = shade(out["scene"], 0, np.array([p.position]), np.array([p.normal])).front_terms.lights[0]
    text = {r[0].strip(): r[2] for r in out["rows"]}["GL vs lecture"]
    assert f"GL (N.H)^10 = {lt.blinn_factor[0]:.4g}" in text and f"lecture (V.R)^10 = {lt.phong_factor[0]:.4g}" in text
    assert abs(lt.blinn_factor[0] - lt.phong_factor[0]) > 0.05
    assert out["menu"] == "blinn" and np.array_equal(out["blinn_again"], out["blinn"])
