"""The fog in the real window (Xvfb, imgui's test engine): the Editors' Fog header turns GL_FOG on,
its mode and numbers change the picture, and the exported code shows the glFog calls."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from test_app_window import make_app, run, xdisplay  # noqa: F401  (the window's fixtures)

pytestmark = pytest.mark.skipif(shutil.which("Xvfb") is None, reason="needs Xvfb")


def test_fog_header_turns_fog_on_and_its_numbers_change_the_picture(make_app):
    from imgui_bundle import imgui

    from tutor.codegen import program_text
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
        out["clear"] = snap(ctx)
        ctx.set_ref("###Editors")
        ctx.item_open("###Fog")
        ctx.yield_(3)
        out["widgets"] = all(f"fog.{k}" in app.ui.widget_ids for k in ("enabled", "mode", "density", "color"))
        ctx.item_click(imgui.test_engine.TestRef(app.ui.widget_ids["fog.enabled"]))
        ctx.yield_(3)
        out["enabled"] = get_path(app.doc.scene, "fog.enabled")
        ctx.item_input_value(imgui.test_engine.TestRef(app.ui.widget_ids["fog.density"]), 0.4)
        ctx.yield_(3)
        out["density"] = get_path(app.doc.scene, "fog.density")
        out["exp"] = snap(ctx)
        ctx.combo_click("###fog.mode/exp2")
        ctx.yield_(4)
        out["mode"] = get_path(app.doc.scene, "fog.mode")
        out["exp2"] = snap(ctx)
        out["scene"] = app.doc.scene

    run(app, test)
    assert out["widgets"] and out["enabled"] is True and out["mode"] == "exp2"
    assert out["density"] == pytest.approx(0.4)
    assert np.abs(out["exp"].astype(int) - out["clear"].astype(int)).max() > 40  # the fog is drawn
    assert np.abs(out["exp2"].astype(int) - out["exp"].astype(int)).max() > 5  # and its mode matters
    text = program_text(out["scene"])
    assert "glEnable(GL_FOG);" in text and "glFogi(GL_FOG_MODE, GL_EXP2);" in text
