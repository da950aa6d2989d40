"""The window's "Fit to truth" (Speed vs accuracy window) under Xvfb, driven by imgui's test engine: the fit
runs a slice a frame (the window draws, its progress bar shown), ends as ONE undoable edit equal to the
synchronous ``tutor fit`` of the same scene, and Ctrl+Z puts the scene back."""

from __future__ import annotations

import shutil

import pytest

from test_app_window import _focus, make_app, run, xdisplay  # noqa: F401  (the window's fixtures)

pytestmark = pytest.mark.skipif(shutil.which("Xvfb") is None, reason="needs Xvfb")


def test_fit_to_truth_is_one_undoable_edit_and_the_window_draws_meanwhile(make_app):
    from imgui_bundle import imgui

    from tutor.accuracy.fit import fit
    from tutor.render.headless import Offscreen

    app = make_app("hw5")
    out = {}

    def sync(a):  # the synchronous fit, in one frame, on the window's GL (the main thread's)
        a.frame_hooks.remove(sync)
        off = Offscreen(*out["before"].size, ctx=a.ctx)
        try:
            out["sync"] = fit(out["before"], frames=1, offscreen=off)
        finally:
            off.release()
            a.restore_gl()

    def test(ctx):
        ctx.yield_(3)
        _focus("Speed vs accuracy")
        ctx.yield_(3)
        out["before"] = app.doc.scene
        out["entries0"] = len(app.doc.history.undo_stack)
        ctx.item_click("//###Speed vs accuracy/###FitToTruth")
        start, shown = app.frame_count, 0
        for _ in range(4000):
            ctx.yield_(1)
            if app.fit_job is None:
                break
            shown += app.ui.fit_progress is not None and app.ui.fit_progress[0] is not None
        out["frames"], out["shown"] = app.frame_count - start, shown
        out["after"], out["note"] = app.doc.scene, dict(app.ui.fit_note or {})
        out["entries1"] = len(app.doc.history.undo_stack)
        ctx.yield_(3)
        app.frame_hooks.append(sync)
        for _ in range(20):
            ctx.yield_(1)
            if "sync" in out:
                break
        ctx.key_press(imgui.Key.mod_ctrl | imgui.Key.z)
        ctx.yield_(3)
        out["undone"] = app.doc.scene

    run(app, test)
    before, after, sync = out["before"], out["after"], out["sync"]
    assert out["frames"] < 4000 and out["shown"] >= 10  # frames drawn while it measured, its progress on them
    assert out["entries1"] == out["entries0"] + 1  # one undo entry
    assert sync.passed and after == sync.scene != before  # the same fit as tutor fit's
    assert after.state.shading == "smooth" and after.objects[0].shading == "per-pixel"  # per object: the top per pixel
    note = out["note"]
    assert not note.get("error"), note
    assert note["text"].startswith(f"Fit to truth: per-object shading, 4,744 -> {sync.triangles_after:,} triangles;")
    assert out["undone"] == before
