"""The real window under Xvfb, driven by imgui's test engine (immapp.testing)."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

pytestmark = pytest.mark.skipif(shutil.which("Xvfb") is None, reason="needs Xvfb")

SHINY = "objects[0].material.shininess"
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture(scope="session")
def xdisplay():
    r, w = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "2000x1200x24", "-noreset", "-nolisten", "tcp"],
                            pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    num = b""
    while not num.endswith(b"\n"):
        chunk = os.read(r, 16)
        if not chunk:
            break
        num += chunk
    os.close(r)
    display = ":" + num.decode().strip()
    old = os.environ.get("DISPLAY")
    os.environ["DISPLAY"] = display
    yield display
    if old is None:
        os.environ.pop("DISPLAY", None)
    else:
        os.environ["DISPLAY"] = old
    proc.terminate()
    proc.wait(10)


@pytest.fixture
def make_app(xdisplay, tmp_path, monkeypatch):
    monkeypatch.setenv("GL_TUTOR_CONFIG_DIR", str(tmp_path / "config"))

    def make(name="lightmaterial", **kw):
        from tutor.app.main import App
        from tutor.scene import load_scene

        kw.setdefault("use_ini", False)
        app = App(load_scene(name), name, **kw)
        app.snaps = []
        app.want_snap = 0

        def snap(a):  # GL reads happen here, on the main thread
            if a.want_snap and a.views is not None and "screen" in a.views.targets:
                a.want_snap -= 1
                if a.want_snap == 0:
                    a.snaps.append(a.views.targets["screen"].read())

        app.frame_hooks.append(snap)
        return app

    return make


def run(app, test):
    from imgui_bundle.immapp import testing

    # the GUI is the runner_params' own callbacks; gui_function is positional before imgui-bundle 1.93
    testing.run(None, test, runner_params=app.runner_params, add_ons_params=app.add_ons())


def _snap(app, ctx):
    n = len(app.snaps)
    app.want_snap = 2
    for _ in range(20):
        ctx.yield_(1)
        if len(app.snaps) > n:
            return app.snaps[-1]
    raise AssertionError("no snapshot")


def _reveal(app, ctx, field):
    """Scroll the command panel with the mouse wheel until ``field``'s number is
    drawn (the panel submits only the lines in view)."""
    from imgui_bundle import imgui

    if field in app.ui.widget_ids:
        return
    win = imgui.internal.find_window_by_name("###Command manipulation")
    assert win is not None
    ctx.mouse_move_to_pos(imgui.ImVec2(win.pos.x + win.size.x * 0.5, win.pos.y + win.size.y * 0.6))
    for _ in range(40):
        ctx.mouse_wheel_y(-2.0)
        ctx.yield_(2)
        if field in app.ui.widget_ids:
            return
    raise AssertionError(f"{field} never came into view in the command panel")


def test_drag_shininess_changes_scene_code_and_pixels_then_undo(make_app):
    from imgui_bundle import imgui

    from tutor.codegen import snippet_text
    from tutor.scene import get_path

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(5)
        before_scene = app.doc.scene
        before_img = _snap(app, ctx)
        _reveal(app, ctx, SHINY)
        ref = imgui.test_engine.TestRef(app.ui.widget_ids[SHINY])
        ctx.item_drag_with_delta(ref, imgui.ImVec2(120, 0))
        ctx.yield_(3)
        out["after_scene"] = app.doc.scene
        out["after_img"] = _snap(app, ctx)
        out["undo_entries"] = len(app.doc.history.undo_stack)
        ctx.key_press(imgui.Key.mod_ctrl | imgui.Key.z)
        ctx.yield_(3)
        out["undone"] = app.doc.scene
        ctx.key_press(imgui.Key.mod_ctrl | imgui.Key.mod_shift | imgui.Key.z)
        ctx.yield_(3)
        out["redone"] = app.doc.scene
        out["before_scene"], out["before_img"] = before_scene, before_img

    run(app, test)
    s0, s1 = out["before_scene"], out["after_scene"]
    assert get_path(s1, SHINY) > get_path(s0, SHINY) + 5
    assert snippet_text(s1) != snippet_text(s0)
    assert np.abs(out["after_img"].astype(int) - out["before_img"].astype(int)).sum() > 1000
    assert out["undo_entries"] == 1  # the whole drag is one undo step
    assert out["undone"] == s0
    assert out["redone"] == s1


def test_refused_value_shows_reason_and_keeps_old(make_app):
    from tutor.app.state import Edit
    from tutor.scene import get_path

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(3)
        out["before"] = app.doc.scene
        app.apply([Edit(SHINY, get_path(app.doc.scene, SHINY), 500.0)])
        ctx.yield_(3)
        out["after"] = app.doc.scene
        out["error"] = app.ui.error

    run(app, test)
    assert out["after"] is out["before"]
    assert "shininess" in out["error"] and out["error"].startswith("refused")


def test_pick_shows_the_equation_terms(make_app):
    from imgui_bundle import imgui

    from tutor.lighting import shade

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(5)
        x, y, w, h = app.ui.view_rects["screen"]
        ctx.mouse_move_to_pos(imgui.ImVec2(x + w * 0.33, y + h * 0.42))
        ctx.mouse_click(0)
        ctx.yield_(5)
        out["pick"] = app.ui.pick
        out["rows"] = list(app.ui.inspector_rows)
        out["inspection"] = app.ui.inspection
        out["scene"] = app.display_scene()
        out["world_renders"] = app.views.renders["world"]

    run(app, test)
    p = out["pick"]
    assert p is not None and p.object_index == 0
    ref = shade(out["scene"], 0, np.array([p.position]), np.array([p.normal]))
    labels = [r[0] for r in out["rows"]]
    assert labels[:3] == ["emission", "global ambient", "GL_LIGHT0"]
    rows = {r[0].strip(): r for r in out["rows"]}
    lt = ref.front_terms.lights[0]
    assert np.allclose(rows["diffuse"][1], lt.diffuse[0])
    assert np.allclose(rows["specular"][1], lt.specular[0])
    assert np.allclose(rows["global ambient"][1], ref.front_terms.scene_ambient[0])
    assert np.allclose(out["inspection"]["total"], ref.front[0])
    assert len(out["inspection"]["arrows"]) >= 6  # N, L, H drawn in the world view


def test_broken_file_shows_problems_and_keeps_scene(make_app, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('format = 1\n[[lights]]\nid = 0\nspot_cutoff = 120.0\n[[objects]]\nshape = "sphere"\nslices = 0\n')
    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(3)
        out["before"] = app.doc.scene
        app.ui.request("open", str(bad))
        ctx.yield_(5)
        out["after"] = app.doc.scene
        out["problems"] = list(app.ui.file_problems)
        out["modal"] = ctx.item_exists("//Cannot open/OK##problems")

    run(app, test)
    assert out["after"] is out["before"]
    assert any("spot_cutoff" in p for p in out["problems"])
    assert out["modal"]


def test_soak_2000_edits_no_gpu_growth(make_app, tmp_path):
    from tutor.app.state import Edit
    from tutor.scene import Material, Object, get_path, load_scene, save_scene

    app = make_app()
    rng = np.random.default_rng(7)
    fields = [SHINY, "lights[0].position[0]", "lights[0].diffuse[0]", "lights[0].spot_cutoff",
              "light_model.ambient[1]", "objects[0].material.specular[2]", "lights[0].quadratic_attenuation",
              "objects[0].sides", "objects[0].rings", "state.shading", "light_model.two_side"]
    out = {"stats": []}
    counter = {"n": 0}

    def edits(a):
        if a.views is None or counter["n"] >= 2000 or a.frame_count < 5:
            return
        for _ in range(100):
            counter["n"] += 1
            f = fields[rng.integers(len(fields))]
            old = get_path(a.doc.scene, f)
            if isinstance(old, bool):
                new = not old
            elif f == "state.shading":
                new = {"flat": "smooth", "smooth": "per-pixel", "per-pixel": "flat"}[old]
            elif isinstance(old, int):
                new = int(rng.integers(3, 40))
            else:
                new = float(rng.uniform(-5, 150))
            a.apply([Edit(f, old, new)], key=f if rng.random() < 0.5 else None)
            if counter["n"] % 500 == 0:  # structural edits too
                objs = a.doc.scene.objects
                a.apply([Edit("objects", objs, objs + (Object(shape="sphere", material=Material()),))])
                a.apply([Edit("objects", a.doc.scene.objects, objs)])
        a.views.forget_unused(a.doc.scene)
        out["stats"].append((a.views.gpu_objects(), len(a.ctx.objects) if hasattr(a.ctx, "objects") else 0))

    app.frame_hooks.append(edits)

    def test(ctx):
        for _ in range(200):
            ctx.yield_(1)
            if counter["n"] >= 2000:
                break
        ctx.yield_(3)
        out["scene"] = app.doc.scene

    run(app, test)
    assert counter["n"] >= 2000
    first, last = out["stats"][1], out["stats"][-1]
    assert last[0]["meshes"] <= 3 and last[0]["targets"] == 2
    assert last[0]["programs"] <= 16  # bounded by the variants the edits can reach
    if first[1]:
        assert last[1] <= first[1] + 64
    save_scene(out["scene"], tmp_path / "soaked.toml")
    assert load_scene(str(tmp_path / "soaked.toml")) == out["scene"]


def test_no_display_exits_2():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    r = subprocess.run([sys.executable, "-m", "tutor"], env=env, capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert r.returncode == 2
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and "no display" in lines[0] and "tutor render" in lines[0] and "xvfb-run" in lines[0]


@pytest.mark.skipif(shutil.which("xvfb-run") is None, reason="needs xvfb-run")
def test_no_display_command_works_as_typed(tmp_path):
    """The command the no-display line gives runs the window when typed into a shell, from any folder."""
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["GL_TUTOR_CONFIG_DIR"] = str(tmp_path / "config")
    r = subprocess.run([sys.executable, "-m", "tutor", "--frames", "2", "light"], env=env, capture_output=True,
                       text=True, timeout=60, cwd=ROOT)
    assert r.returncode == 2
    command = r.stderr.strip().rsplit("`", 2)[1]
    assert command.startswith("xvfb-run ") and command.endswith(" --frames 2 light")
    env["PYTHONPATH"] = ROOT  # this checkout's tutor, as `python -m tutor` from the root finds it
    r = subprocess.run(command, shell=True, env=env, capture_output=True, text=True, timeout=180, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "light: 2 frames" in r.stdout


def test_frames_stats(xdisplay, tmp_path):
    env = dict(os.environ, GL_TUTOR_CONFIG_DIR=str(tmp_path))
    r = subprocess.run([sys.executable, "-m", "tutor", "--frames", "20", "--stats", "light"], env=env,
                       capture_output=True, text=True, timeout=180, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert "p50" in r.stdout and "p99" in r.stdout and "programs compiled during the drag: 0" in r.stdout
    first = [line for line in r.stdout.splitlines() if "time to the first frame:" in line]
    assert len(first) == 1 and 0.0 < float(first[0].split(":")[1].split()[0]) < 180.0
    # the floor, timed in the same run, and the ratios to it: printed, never asserted
    assert "the floor, the same window (1280x800, same backend options and style) showing nothing, 20 frames" in r.stdout
    assert re.search(r"ratios to the floor \(p50 / floor p50\): idle frame \d+\.\d\d, drag frame \d+\.\d\d", r.stdout)
    assert re.search(r"rendering the two views \d+%, the UI \d+% \(the panels built in Python \d+%", r.stdout)
    assert "views re-rendered in the 20 drag frames: screen 20, world 20" in r.stdout
    # hello_imgui's own empty window, for comparison: timed in the same run, never the floor
    assert re.search(r"hello_imgui's own empty window \(.*\), 10 frames: p50 \d+\.\d\d ms = \d+\.\d\dx the floor; "
                     r"idle / it \d+\.\d\d, drag / it \d+\.\d\d", r.stdout)
    last = r.stdout.strip().splitlines()[-1]
    m = re.fullmatch(r"ratios: idle/floor=(\d+\.\d\d) drag/floor=(\d+\.\d\d)", last)
    assert m and float(m[1]) > 0 and float(m[2]) > 0, last


def _opaque_area(draw_data) -> float:
    """Pixels covered by the triangles of ``draw_data`` whose color is not transparent (overlaps counted twice)."""
    total = 0.0
    for cl in draw_data.cmd_lists:
        vb, ib = cl.vtx_buffer, cl.idx_buffer
        for c in cl.cmd_buffer:
            for t in range(c.idx_offset, c.idx_offset + c.elem_count, 3):
                v = [vb[c.vtx_offset + ib[t + j]] for j in range(3)]
                if all((x.col >> 24) == 0 for x in v):
                    continue
                (x0, y0), (x1, y1), (x2, y2) = ((x.pos.x, x.pos.y) for x in v)
                total += abs((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)) / 2.0
    return total


def test_the_bare_window_fills_itself_as_an_empty_hello_imgui_app_does(make_app):
    """`--frames --stats`' comparison window: with nothing shown, the floor fills nothing (its docked panels
    and its empty dock space fill no background, the window is cleared to their color); hello_imgui's own
    empty window fills the whole window with its default, opaque window background."""
    from imgui_bundle import imgui

    app = make_app()
    out = {}

    def look(a):  # before NewFrame: the draw data is the last frame's
        if a.frame_count > 3 and "kind" in out:
            dd = imgui.get_draw_data()
            out.setdefault(out["kind"], _opaque_area(dd) / (dd.display_size.x * dd.display_size.y))

    app.frame_hooks.append(look)

    def test(ctx):
        ctx.yield_(3)
        for kind, args in (("whole", (False,)), ("floor", (True,)), ("bare", (True, True)), ("again", (False,))):
            app.show_nothing(*args)
            ctx.yield_(2)
            out["kind"] = kind
            ctx.yield_(2)
            out.pop("kind")

    run(app, test)
    assert out["floor"] < 0.001  # next to nothing (the test engine's own marks): the floor is the cleared window
    assert out["bare"] >= 1.0  # hello_imgui's empty window: its background over every pixel
    assert 0.0 < out["whole"] < 1.0 and abs(out["again"] - out["whole"]) < 0.01  # the panels, as before


def test_layout_and_autosave_persist(make_app, tmp_path):
    from tutor.app.state import Edit
    from tutor.scene import get_path

    app = make_app(use_ini=True)
    app_cfg = app.config

    def test(ctx):
        ctx.yield_(3)
        app.apply([Edit(SHINY, get_path(app.doc.scene, SHINY), 77.0)])
        ctx.yield_(3)

    run(app, test)  # before_exit flushes the pending autosave
    assert (app_cfg / "autosave.toml").exists()
    assert (app_cfg / "layout.ini").exists()
    app2 = make_app(use_ini=True)
    assert app2.ui.autosave_offer is not None and get_path(app2.ui.autosave_offer, SHINY) == 77.0
    out = {}

    def test2(ctx):
        ctx.yield_(3)
        out["modal"] = ctx.item_exists("//Restore autosave?/Restore")
        ctx.item_click("//###Restore autosave?/Restore")
        ctx.yield_(3)
        out["value"] = get_path(app2.doc.scene, SHINY)

    run(app2, test2)
    assert out["modal"] and out["value"] == 77.0


def test_view_drags_spin_and_orbit_without_editing_the_scene(make_app):
    from imgui_bundle import imgui

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(5)
        scene = app.doc.scene
        r0, w0, cam0 = app.views.renders["screen"], app.views.renders["world"], app.ui.world_camera
        ctx.yield_(5)
        out["idle_renders"] = (app.views.renders["screen"] - r0, app.views.renders["world"] - w0)
        ctx.item_drag_with_delta(imgui.test_engine.TestRef(app.ui.widget_ids["view:screen"]), imgui.ImVec2(80, 30))
        ctx.item_drag_with_delta(imgui.test_engine.TestRef(app.ui.widget_ids["view:world"]), imgui.ImVec2(-60, 20))
        ctx.yield_(3)
        out["same_scene"] = app.doc.scene is scene
        out["spin"] = app.ui.spin
        out["cam"] = (cam0, app.ui.world_camera)
        out["renders"] = app.views.renders["screen"] - r0
        out["undo"] = app.doc.history.can_undo()

    run(app, test)
    from tutor.app.state import NO_SPIN

    assert out["idle_renders"] == (0, 0)  # an idle app draws nothing
    assert out["same_scene"] and not out["undo"]
    assert out["spin"] != NO_SPIN and out["renders"] > 0
    assert out["cam"][0].yaw != out["cam"][1].yaw


def _focus(name):
    from imgui_bundle import hello_imgui

    from tutor.app.main import window_label

    hello_imgui.get_runner_params().docking_params.focus_dockable_window(window_label(name))


def _measure(app, ctx, frames=400):
    """Click Measure in the chart window; wait for the sweep; the frames it took and how many ran measuring."""
    _focus("Speed vs accuracy")
    ctx.yield_(3)
    ctx.item_click("//###Speed vs accuracy/###Measure")
    start, busy = app.frame_count, 0
    for _ in range(frames):
        ctx.yield_(1)
        if app.ui.accuracy.running:
            busy += 1
        elif app.sweep is None:
            break
    ctx.yield_(3)
    return app.frame_count - start, busy


def test_speed_vs_accuracy_chart_measures_one_setting_a_frame_and_plots(make_app):
    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(3)
        out["frames"], out["busy"] = _measure(app, ctx)
        acc = app.ui.accuracy
        out["rows"], out["current"], out["plotted"] = list(acc.rows), acc.current, dict(acc.plotted)
        out["error"], out["status"] = acc.error, app.ui.status
        out["scene"] = app.doc.scene
        # a shape the ground truth does not know (none is left: the teapot taken out of what it knows, here):
        # it refuses the scene; the message is shown, the app goes on
        from tutor.accuracy import groundtruth

        known = groundtruth.TRACED_SHAPES
        groundtruth.TRACED_SHAPES = tuple(s for s in known if s != "teapot")
        try:
            app.ui.request("open", "spotlight")
            ctx.yield_(3)
            _measure(app, ctx)
        finally:
            groundtruth.TRACED_SHAPES = known
        out["teapot"] = (acc.error, list(acc.rows), dict(acc.plotted), app.sweep)
        # a scene without a curved solid: nothing to tessellate
        app.ui.request("open", "smooth")
        ctx.yield_(3)
        _measure(app, ctx)
        out["flat_only"] = (acc.error, list(acc.rows))
        f0 = app.frame_count
        ctx.yield_(3)
        out["alive"] = app.frame_count > f0

    run(app, test)
    rows = out["rows"]
    assert out["error"] == "" and len(rows) == 18  # 3 methods x levels 4..128
    assert {r["method"] for r in rows} == {"flat", "smooth", "per-pixel"}
    assert sorted({r["level"] for r in rows}) == [4, 8, 16, 32, 64, 128]
    assert all(r["ms"] > 0 and r["mean"] >= 0 for r in rows)
    # one setting a frame: the UI kept drawing while it measured
    assert out["busy"] >= len(rows) - 1 and out["frames"] >= len(rows)
    cur = out["current"]
    torus = out["scene"].objects[0]
    assert cur is not None and cur["method"] == "smooth" and cur["level"] == torus.arg("rings")
    p = out["plotted"]
    assert p.get("flat") == 6 and p.get("smooth") == 6 and p.get("per-pixel") == 6
    assert p.get("current") == 1 and p.get("Pareto front", 0) >= 2
    # finer is more accurate: the error falls with the level for per-pixel shading
    pp = sorted((r for r in rows if r["method"] == "per-pixel"), key=lambda r: r["level"])
    assert pp[-1]["mean"] < pp[0]["mean"] / 5
    err, trows, tplot, sweep = out["teapot"]
    assert "teapot" in err and "Traceback" not in err and not trows and not tplot and sweep is None
    err, frows = out["flat_only"]
    assert "nothing to tessellate" in err and not frows
    assert out["alive"]


def test_auto_tessellation_is_one_undoable_edit_with_its_explanation(make_app):
    import dataclasses

    from imgui_bundle import imgui

    from tutor.app.state import Edit
    from tutor.scene import Object

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(3)
        out["before"] = app.doc.scene
        out["entries0"] = len(app.doc.history.undo_stack)
        ctx.item_click(imgui.test_engine.TestRef(app.ui.widget_ids["auto:objects[0]"]))
        _wait_for_auto(app, ctx)
        out["after"] = app.doc.scene
        out["entries1"] = len(app.doc.history.undo_stack)
        out["note"] = dict(app.ui.auto_note or {})
        ctx.yield_(3)
        out["shown"] = (app.ui.auto_note or {}).get("shown", 0)
        # a value edit keeps the note; a structural one (an object added) ends it
        objs = app.doc.scene.objects
        app.apply([Edit("objects[0].material.shininess", objs[0].material.shininess, 20.0)])
        ctx.yield_(3)
        out["kept"] = app.ui.auto_note is not None
        app.apply([Edit("objects", objs, objs + (Object(shape="cube"),))])
        ctx.yield_(3)
        out["gone"] = app.ui.auto_note is None
        app.doc.undo()
        app.doc.undo()
        ctx.yield_(2)
        out["mid"] = app.doc.scene
        ctx.key_press(imgui.Key.mod_ctrl | imgui.Key.z)
        ctx.yield_(3)
        out["undone"] = app.doc.scene

    run(app, test)
    before, after = out["before"], out["after"]
    t0, t1 = before.objects[0], after.objects[0]
    assert out["entries1"] == out["entries0"] + 1  # one undo entry
    assert (t1.arg("rings"), t1.arg("sides")) != (t0.arg("rings"), t0.arg("sides"))
    assert dataclasses.replace(t1, args=t0.args) == t0  # only the tessellation changed, and maybe the shading
    assert after.objects[1:] == before.objects[1:] and after.lights == before.lights
    shading = after.state.shading
    assert shading in ("smooth", "per-pixel")
    assert dataclasses.replace(after.state, shading=before.state.shading) == before.state
    note = out["note"]
    assert note["index"] == 0 and not note.get("error")
    text = note["text"]
    assert text.startswith(f"{shading.capitalize()} shading.") and "auto takes it" in text  # which shading, and why
    assert f"rings {t1.arg('rings')}" in text and "pixels" in text  # what and why
    assert out["shown"] > 0  # drawn under the button
    assert out["kept"] and out["gone"]
    assert out["mid"] == after
    assert out["undone"] == before


def _wait_for_auto(app, ctx, frames: int = 3000) -> int:
    """Draw frames until auto is done; how many were drawn while it measured, its progress shown."""
    shown = 0
    for _ in range(frames):
        ctx.yield_(1)
        if app.auto_job is None:
            return shown
        shown += app.ui.auto_progress is not None and app.ui.auto_progress[1] is not None
    raise AssertionError(f"auto still measuring after {frames} frames")


@pytest.mark.parametrize("name, index", [("lightmaterial", 0), ("hw5", 6)])
def test_auto_draws_frames_while_it_measures_and_ends_with_the_synchronous_choice(make_app, name, index):
    """auto is measured a slice a frame: the window draws (with its progress bar) meanwhile, and the edit it
    ends with is the synchronous choose_tessellation's tessellation for the shading it took (which of the two
    shadings is faster is timed, so that is left to the frames of this run)."""
    import dataclasses

    from imgui_bundle import imgui

    from tutor.accuracy.tessellation import CURVED, choose_tessellation
    from tutor.render.headless import Offscreen

    app = make_app(name)
    out = {}

    def test(ctx):
        ctx.yield_(3)
        app.ui.selected_object = index
        ctx.yield_(2)
        _reveal(app, ctx, f"auto:objects[{index}]")
        out["before"] = app.doc.scene
        out["entries0"] = len(app.doc.history.undo_stack)
        ctx.item_click(imgui.test_engine.TestRef(app.ui.widget_ids[f"auto:objects[{index}]"]))
        out["frames"] = _wait_for_auto(app, ctx)
        out["after"], out["note"] = app.doc.scene, dict(app.ui.auto_note or {})
        out["entries1"] = len(app.doc.history.undo_stack)
        app.frame_hooks.append(sync)
        for _ in range(20):
            ctx.yield_(1)
            if "sync" in out:
                break

    def sync(a):  # the synchronous path, in one frame, on the window's GL (the main thread's)
        a.frame_hooks.remove(sync)
        off = Offscreen(*out["before"].size, ctx=a.ctx)
        try:
            out["sync"] = {m: choose_tessellation(out["before"], index, method=m, offscreen=off)
                           for m in ("smooth", "per-pixel")}
        finally:
            off.release()
            a.restore_gl()

    run(app, test)
    before, after, sync = out["before"], out["after"], out["sync"]
    assert out["frames"] >= 3  # drawn while it measured, the progress bar under the button
    assert out["entries1"] == out["entries0"] + 1
    shading = after.state.shading
    other = "per-pixel" if shading == "smooth" else "smooth"
    objs = list(before.objects)
    objs[index] = dataclasses.replace(objs[index], args=tuple(sync[shading][0]))
    assert after.objects == tuple(objs)
    assert dataclasses.replace(after.state, shading=before.state.shading) == before.state
    text = out["note"]["text"]
    assert not out["note"].get("error") and sync[shading][1] in text  # the synchronous explanation, word for word
    first, second = CURVED[before.objects[index].shape][:2]
    oa = dict(sync[other][0])
    assert f"{first} {oa[first]} x {second} {oa[second]}" in text  # and the other shading's tessellation


def test_an_edit_while_auto_measures_drops_it(make_app):
    """auto measures the scene it was asked for: a second request meanwhile is ignored, and an edit
    drops it, says so, and leaves the edit the only change."""
    from tutor.app.state import Edit

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(3)
        app.ui.request("auto_tessellation", 0)
        ctx.yield_(2)
        job = app.auto_job
        out["running"] = job is not None and app.ui.auto_progress is not None
        app.ui.request("auto_tessellation", 0)
        ctx.yield_(1)
        out["same_job"], out["busy"] = app.auto_job is job, app.ui.status
        out["before"] = app.doc.scene
        value = app.doc.scene.objects[0].material.shininess
        app.apply([Edit(SHINY, value, value + 1.0)])
        out["edited"] = app.doc.scene
        ctx.yield_(2)
        out["job"], out["progress"], out["status"] = app.auto_job, app.ui.auto_progress, app.ui.status
        ctx.yield_(10)
        out["scene"], out["note"] = app.doc.scene, app.ui.auto_note

    run(app, test)
    assert out["running"] and out["same_job"] and "still measuring" in out["busy"]
    assert out["job"] is None and out["progress"] is None
    assert "scene changed" in out["status"] and "auto again" in out["status"]
    assert out["scene"] is out["edited"] and out["note"] is None
    assert out["scene"].objects[0].args == out["before"].objects[0].args


def test_drag_a_light_glyph_moves_the_light_as_one_undo_step(make_app):
    from imgui_bundle import imgui

    from tutor.app.glyph_drag import light_world, project

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(5)
        scene = app.doc.scene
        x, y, w, h = app.ui.view_rects["world"]
        cam = app.ui.world_camera
        p, directional = light_world(scene, 0)
        px = project(cam, (w, h), p)
        out["setup"] = (directional, px, (w, h))
        ctx.mouse_move_to_pos(imgui.ImVec2(x + px[0] + 2, y + px[1] + 1))
        ctx.mouse_down(0)
        ctx.yield_(1)
        out["grab"] = app.ui.light_drag
        for k in range(1, 6):
            ctx.mouse_move_to_pos(imgui.ImVec2(x + px[0] + 2 + 12 * k, y + px[1] + 1 + 6 * k))
        ctx.mouse_up(0)
        ctx.yield_(3)
        out["after"] = app.doc.scene
        out["cam"] = (cam, app.ui.world_camera)
        out["entries"] = len(app.doc.history.undo_stack)
        out["moved_to"] = project(cam, (w, h), light_world(app.doc.scene, 0)[0])
        out["before"] = scene
        ctx.key_press(imgui.Key.mod_ctrl | imgui.Key.z)
        ctx.yield_(3)
        out["undone"] = app.doc.scene
        # away from every glyph the same drag orbits the camera and edits nothing
        ctx.mouse_move_to_pos(imgui.ImVec2(x + w * 0.5, y + h * 0.85))
        ctx.mouse_down(0)
        ctx.mouse_move_to_pos(imgui.ImVec2(x + w * 0.5 + 40, y + h * 0.85))
        ctx.mouse_up(0)
        ctx.yield_(3)
        out["orbit"] = (app.ui.world_camera.yaw, cam.yaw, app.doc.scene is out["undone"])

    run(app, test)
    directional, px, size = out["setup"]
    assert not directional and 0 < px[0] < size[0] and 0 < px[1] < size[1]
    assert out["grab"] is not None and out["grab"].light == 0
    b, a = out["before"].lights[0].position, out["after"].lights[0].position
    assert a != b and a[3] == b[3]
    assert out["cam"][0] == out["cam"][1]  # the camera did not orbit
    assert out["entries"] == 1  # the whole drag is one undo entry
    assert np.allclose(out["moved_to"], (px[0] + 60, px[1] + 30), atol=1.5)  # the light followed the cursor
    assert out["undone"].lights[0].position == b and out["undone"] == out["before"]
    yaw1, yaw0, same = out["orbit"]
    assert yaw1 != yaw0 and same


def test_open_over_unsaved_edits_asks_and_open_is_undoable(make_app):
    from imgui_bundle import imgui

    from tutor.app.state import Edit
    from tutor.scene import get_path, load_scene

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(3)
        app.apply([Edit(SHINY, get_path(app.doc.scene, SHINY), 77.0)])
        out["edited"] = app.doc.scene
        app.ui.request("open", "hw5")
        ctx.yield_(3)
        out["asked"] = ctx.item_exists("//Unsaved changes/Cancel##unsaved")
        ctx.item_click("//###Unsaved changes/Cancel##unsaved")
        ctx.yield_(3)
        out["after_cancel"] = app.doc.scene
        app.ui.request("open", "hw5")
        ctx.yield_(3)
        ctx.item_click("//###Unsaved changes/Discard##unsaved")
        ctx.yield_(3)
        out["after_discard"] = app.doc.scene
        ctx.key_press(imgui.Key.mod_ctrl | imgui.Key.z)
        ctx.yield_(3)
        out["after_undo"], out["path"], out["dirty"] = app.doc.scene, app.doc.path, app.doc.dirty

    run(app, test)
    assert out["asked"]
    assert out["after_cancel"] is out["edited"]
    assert out["after_discard"] == load_scene("hw5")
    assert out["after_undo"] is out["edited"] and out["path"] == "lightmaterial" and out["dirty"]


def test_ctrl_o_on_hostile_files_shows_the_error_and_keeps_the_scene(make_app, tmp_path):
    from imgui_bundle import imgui

    deep = tmp_path / "deep.toml"
    deep.write_text("format = 1\nx = " + "[" * 400 + "]" * 400 + "\n")
    binary = tmp_path / "binary.toml"
    binary.write_bytes(bytes(range(256)) * 8)
    fifo = tmp_path / "fifo.toml"
    os.mkfifo(fifo)
    app = make_app()
    out = {"rows": []}

    def test(ctx):
        ctx.yield_(3)
        before = app.doc.scene
        for path in (deep, binary, fifo):
            ctx.key_press(imgui.Key.mod_ctrl | imgui.Key.o)
            ctx.yield_(2)
            ctx.key_chars_replace_enter(str(path))
            ctx.yield_(3)
            shown = ctx.item_exists("//Cannot open/OK##problems")
            out["rows"].append((path.name, shown, app.doc.scene is before, list(app.ui.file_problems)))
            ctx.item_click("//###Cannot open/OK##problems")
            ctx.yield_(2)
        out["frames"] = app.frame_count

    run(app, test)
    assert [r[0] for r in out["rows"]] == ["deep.toml", "binary.toml", "fifo.toml"]
    for name, shown, kept, problems in out["rows"]:
        assert shown and kept, name
        assert problems and all("\n" not in p for p in problems), name


def test_config_dir_that_is_a_file_warns_that_autosave_is_off(make_app, tmp_path):
    (tmp_path / "config").write_text("a file, not a directory")
    app = make_app(use_ini=True)
    out = {}

    def test(ctx):
        ctx.yield_(3)
        out["notice"] = ctx.item_exists("//Notice/OK##notice")
        ctx.item_click("//###Notice/OK##notice")
        ctx.yield_(3)
        out["notices_left"] = list(app.ui.notices)
        out["warning"] = app.ui.autosave_warning

    run(app, test)
    assert out["notice"] and out["notices_left"] == []
    assert "autosave is off" in out["warning"] and "config" in out["warning"]
    assert (tmp_path / "config").read_text() == "a file, not a directory"


def test_lessons_panel_completes_an_exercise_from_start_to_pass(make_app, tmp_path):
    """Lesson 8, its shininess exercise: the target beside the view, a locked field refused, a failing check
    with its hint, the number typed in the command panel, a passing check, the progress saved."""
    from imgui_bundle import hello_imgui, imgui

    from tutor.app.state import Edit
    from tutor.scene import get_path

    app = make_app()
    out = {}

    def click(ctx, key):
        ctx.item_click(imgui.test_engine.TestRef(app.ui.widget_ids[key]))
        ctx.yield_(4)

    def test(ctx):
        ctx.yield_(3)
        app.ui.request("lesson", 8)
        ctx.yield_(4)
        out["lesson"], out["highlight"] = app.course.lesson.number, app.ui.highlight
        out["full_width"] = app.ui.view_sizes["screen"][0]
        click(ctx, "exercise:shininess")
        out["target"] = "target" in app.ui.textures
        out["half_width"] = app.ui.view_sizes["screen"][0]
        light = get_path(app.doc.scene, "lights[0].diffuse[0]")
        out["locked"] = app.apply([Edit("lights[0].diffuse[0]", light, 0.5)]), app.ui.error
        ctx.item_click(imgui.test_engine.TestRef(app.ui.widget_ids["exercise:check"]))
        out["searching"] = 0  # frames drawn with the score shown and the hint still being looked for
        for _ in range(2000):
            ctx.yield_(1)
            r = app.course.result
            if r is not None and r.hint is None and app.hint_job is not None and app.course.hint_progress:
                out["searching"] += 1
                out["score_first"] = r
                out["idling_while"] = hello_imgui.get_runner_params().fps_idling.enable_idling
            if r is not None and r.hint is not None:
                break
        ctx.yield_(1)
        out["idling_after"] = hello_imgui.get_runner_params().fps_idling.enable_idling
        out["first"] = app.course.result
        _reveal(app, ctx, SHINY)
        ctx.item_input_value(imgui.test_engine.TestRef(app.ui.widget_ids[SHINY]), 60.0)
        ctx.yield_(3)
        out["typed"] = get_path(app.doc.scene, SHINY)
        click(ctx, "exercise:check")
        out["second"] = app.course.result

    run(app, test)
    assert out["lesson"] == 8 and out["highlight"] == ("objects[0].material.shininess",)
    assert out["target"] and out["half_width"] < 0.6 * out["full_width"]
    assert out["locked"][0] is False and "locked in this exercise" in out["locked"][1]
    first = out["first"]
    assert not first.passed and first.hint.path == SHINY and first.hint.direction == "too low"
    # the window kept drawing while the hint was looked for: the score showed first, the hint frames later
    assert out["searching"] >= 1 and out["score_first"].score == first.score
    # no idling (one frame a second) while it searches, however still the mouse; as before once found
    assert out["idling_while"] is False and out["idling_after"] is True
    assert out["typed"] == 60.0
    assert out["second"].passed and out["second"].score == 1.0
    saved = json.loads((tmp_path / "config" / "progress.json").read_text())
    assert saved["shininess"] == {"attempts": 2, "solved": True, "best": 1.0}


def test_an_edit_while_a_hint_is_looked_for_drops_the_search(make_app):
    """The hint is about the scene that was checked: an edit before it is found drops the search, says
    so, and leaves the score without a hint (check again for one)."""
    from imgui_bundle import imgui

    from tutor.app.state import Edit
    from tutor.scene import get_path

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(3)
        app.ui.request("lesson", 8)
        ctx.yield_(4)
        ctx.item_click(imgui.test_engine.TestRef(app.ui.widget_ids["exercise:shininess"]))
        ctx.yield_(4)
        app.ui.request("check")
        ctx.yield_(3)
        out["searching"] = app.hint_job is not None
        value = get_path(app.doc.scene, SHINY)
        app.apply([Edit(SHINY, value, value + 1.0)])
        ctx.yield_(2)
        out["job"], out["progress"], out["result"], out["status"] = (
            app.hint_job, app.course.hint_progress, app.course.result, app.ui.status)

    run(app, test)
    assert out["searching"]
    assert out["job"] is None and out["progress"] is None
    assert not out["result"].passed and out["result"].hint is None
    assert "check again" in out["status"]


def test_file_import_model_draws_it_and_undo_restores(make_app, tmp_path):
    from imgui_bundle import imgui

    from tutor.geometry import shipped_models

    goblet = str(dict(shipped_models())["goblet"])
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nf 1 2 3\n")
    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(5)
        before_scene, before_img = app.doc.scene, _snap(app, ctx)
        ctx.set_ref("##MainMenuBar")
        ctx.menu_click("File/Import model...")
        ctx.yield_(2)
        out["dialog"] = ctx.item_exists("//###Import model/Import")
        ctx.item_input_value("//###Import model/##name", goblet)  # typed, then Enter: Import
        ctx.yield_(5)
        out["after_scene"], out["after_img"] = app.doc.scene, _snap(app, ctx)
        ctx.key_press(imgui.Key.mod_ctrl | imgui.Key.z)
        ctx.yield_(3)
        out["undone"] = app.doc.scene
        app.ui.request("import_model", str(bad))
        ctx.yield_(3)
        out["bad_scene"], out["notices"] = app.doc.scene, list(app.ui.notices)
        out["before_scene"], out["before_img"] = before_scene, before_img

    run(app, test)
    o = out["after_scene"].objects[0]
    assert out["dialog"] and o.shape == "obj" and o.arg("path") == goblet
    assert o.material == out["before_scene"].objects[0].material  # the torus's material, kept
    assert np.abs(out["after_img"].astype(int) - out["before_img"].astype(int)).sum() > 1000
    assert out["undone"] == out["before_scene"] and out["bad_scene"] == out["before_scene"]
    assert any(f"{bad}:3: vertex index 3 is out of range" in n for n in out["notices"])
