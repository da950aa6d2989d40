"""An object's own GL state in the real window: the editors draw its fields, an edit of one
redraws the picture and undoes as one step (tests/test_object_state.py checks the state
itself against freeglut and Mesa)."""

from __future__ import annotations

import numpy as np

from test_app_window import _snap, make_app, run, xdisplay  # noqa: F401 - the fixtures of the window tests


def test_object_lighting_off_is_drawn_and_undone(make_app):
    from tutor.app.state import Edit

    app = make_app("light")
    out = {}

    def test(ctx):
        ctx.yield_(5)
        out["drawn"] = {p for p in app.ui.widget_ids if p.startswith("objects[0].") and
                        p.rsplit(".", 1)[-1] in ("lighting", "lights", "shading", "cull_face")}
        out["lit"] = _snap(app, ctx)
        app.apply([Edit("objects[0].lighting", None, False)])
        ctx.yield_(3)
        out["scene"] = app.doc.scene
        out["unlit"] = _snap(app, ctx)
        app.undo()
        ctx.yield_(3)
        out["undone"] = app.doc.scene

    run(app, test)
    assert out["drawn"] == {f"objects[0].{k}" for k in ("lighting", "lights", "shading", "cull_face")}
    assert out["scene"].objects[0].lighting is False
    assert out["undone"].objects[0].lighting is None
    lit, unlit = out["lit"].astype(int), out["unlit"].astype(int)
    assert np.abs(lit - unlit).max() > 30  # unlit, the sphere is its flat glColor
