"""A student's first hour in the real window: Help (menu and F1), the preset menu's titles, the
file dialogs' typed-path fallback, a typed empty entry, and the default layout at 1280 x 800
and 1920 x 1080 (with the README's screenshots)."""

from __future__ import annotations

import os
import shutil

import pytest

from test_app_window import ROOT, make_app, run, xdisplay  # noqa: F401  (fixtures)

pytestmark = pytest.mark.skipif(shutil.which("Xvfb") is None, reason="needs Xvfb")


def _window(name):
    from imgui_bundle import imgui

    win = imgui.internal.find_window_by_name(name)
    assert win is not None, name
    return win


def test_f1_and_the_help_menu_show_every_page_and_a_topic_opens_its_preset(make_app):
    from imgui_bundle import imgui

    from tutor.app.panels import help_pages

    app = make_app()
    out = {"pages": []}

    def test(ctx):
        ctx.yield_(3)
        ctx.key_press(imgui.Key.f1)
        ctx.yield_(3)
        out["after_f1"] = app.ui.help_page
        out["help_window"] = imgui.internal.find_window_by_name("###Help") is not None
        for page in help_pages.PAGES:
            ctx.menu_click(f"//##MainMenuBar/Help/{page}")
            ctx.yield_(2)
            out["pages"].append((page, app.ui.help_page))
        out["about"] = dict(app.ui.about)
        ctx.menu_click("//##MainMenuBar/Help/Spot lights and attenuation")
        ctx.yield_(2)
        ctx.set_ref("//###Help")
        ctx.item_click("**/###help-open-spotlight")
        ctx.yield_(3)
        out["opened"] = app.doc.path
        ctx.key_press(imgui.Key.f1)
        ctx.yield_(2)
        out["closed"] = app.ui.help_page

    run(app, test)
    assert out["after_f1"] == help_pages.KEYS and out["help_window"]
    assert [p for p, shown in out["pages"] if p != shown] == []
    assert "llvmpipe" in out["about"]["GL_RENDERER"] or out["about"]["GL_RENDERER"] not in ("", "?")
    assert out["about"]["imgui-bundle"][0].isdigit() and out["about"]["config"] == str(app.config)
    assert out["opened"] == "spotlight"
    assert out["closed"] is None


def test_preset_menu_shows_titles_and_opens_the_preset(make_app):
    from tutor.scene import presets

    app = make_app()
    out = {}
    title = presets.scene_title("hw5")
    assert title and title != "hw5"

    def test(ctx):
        ctx.yield_(3)
        ctx.menu_click(f"//##MainMenuBar/File/Open preset/{title}##hw5")
        ctx.yield_(3)
        out["path"], out["title"] = app.doc.path, app.doc.scene.title

    run(app, test)
    assert out == {"path": "hw5", "title": title}


def test_export_dialog_without_a_system_dialog_types_a_path_with_a_default(make_app, tmp_path, monkeypatch):
    """No zenity: the modal shows the scene's folder in full and a default name; Export writes
    there and the status names the full path.  For a preset the folder is the working directory."""
    from tutor.app import dialogs
    from tutor.scene import load_scene, save_scene

    monkeypatch.setenv("TUTOR_NO_NATIVE_DIALOG", "1")
    folder = tmp_path / "course work"
    folder.mkdir()
    scene_file = folder / "mine.toml"
    save_scene(load_scene("hw5"), scene_file)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    app = make_app(str(scene_file))
    out = {}

    def test(ctx):
        ctx.yield_(3)
        app.ui.popup = dialogs.EXPORT.title
        ctx.yield_(3)
        out["folder"], out["name"] = app.ui.dialog_folder, app.ui.dialog_name
        out["modal"] = ctx.item_exists(f"//###{dialogs.EXPORT.title}/Export")
        ctx.item_click(f"//###{dialogs.EXPORT.title}/Export")
        ctx.yield_(3)
        out["status"] = app.ui.status
        app.ui.request("open", "light")
        ctx.yield_(3)
        app.ui.popup = dialogs.PNG.title
        ctx.yield_(3)
        out["preset"] = (app.ui.dialog_folder, app.ui.dialog_name)
        ctx.item_click(f"//###{dialogs.PNG.title}/Cancel")
        ctx.yield_(2)

    run(app, test)
    assert out["modal"] and out["folder"] == str(folder) and out["name"] == "mine.c"
    assert (folder / "mine.c").read_text().startswith("/*")
    assert out["status"] == f"wrote {folder / 'mine.c'}"
    assert out["preset"] == (str(elsewhere), "light.png")
    assert not (elsewhere / "light.png").exists()  # cancelled


def test_export_through_the_system_dialog(make_app, tmp_path, monkeypatch):
    """With a dialog program on PATH (a stand-in zenity that logs its arguments and answers a
    path) the export goes through portable-file-dialogs: asked with the default name in the
    scene's folder, polled until it answers, then written where it answered."""
    import time

    from tutor.app import dialogs
    from tutor.scene import load_scene, save_scene

    bin_dir, folder = tmp_path / "bin", tmp_path / "scenes"
    bin_dir.mkdir()
    folder.mkdir()
    answer = tmp_path / "chosen" / "picked.c"
    answer.parent.mkdir()
    log = tmp_path / "zenity.log"
    zenity = bin_dir / "zenity"
    zenity.write_text(f'#!/bin/sh\necho "$@" >> "{log}"\nsleep 0.2\necho "{answer}"\n')
    zenity.chmod(0o755)
    monkeypatch.setenv("PATH", f"{bin_dir}{os.pathsep}{os.environ['PATH']}")
    monkeypatch.delenv("TUTOR_NO_NATIVE_DIALOG", raising=False)
    scene_file = folder / "mine.toml"
    save_scene(load_scene("hw5"), scene_file)
    app = make_app(str(scene_file))
    out = {}

    def test(ctx):
        ctx.yield_(3)
        app.ui.popup = dialogs.EXPORT.title
        ctx.yield_(1)
        out["pending"] = app.ui.native_dialog is not None
        out["modal"] = ctx.item_exists(f"//###{dialogs.EXPORT.title}/Export")
        deadline = time.monotonic() + 20
        while app.ui.native_dialog is not None and time.monotonic() < deadline:
            ctx.yield_(1)
        ctx.yield_(3)
        out["status"] = app.ui.status

    run(app, test)
    assert dialogs.native_available()
    assert out["pending"] and not out["modal"]
    assert str(folder / "mine.c") in log.read_text()
    assert answer.read_text().startswith("/*")
    assert out["status"] == f"wrote {answer}"


@pytest.mark.parametrize("field, typed", [("objects[0].material.shininess", 42.0),
                                          ("lights[0].spot_direction[0]", 0.5)])
def test_a_typed_empty_entry_is_refused(make_app, field, typed):
    """Ctrl-click a number of the code and type: a number goes in; an empty entry is refused
    with the reason (the value stays, nothing to undo), never read as 0."""
    from imgui_bundle import imgui

    from tutor.scene import get_path

    app = make_app()
    out = {}

    def test(ctx):
        ctx.yield_(5)
        from test_app_window import _reveal

        _reveal(app, ctx, field)
        ref = imgui.test_engine.TestRef(app.ui.widget_ids[field])
        ctx.item_input_value(ref, f"{typed:g}")
        ctx.yield_(3)
        out["typed"] = get_path(app.doc.scene, field)
        out["undo"] = len(app.doc.history.undo_stack)
        out["error_typed"] = app.ui.error
        ctx.item_input_value(imgui.test_engine.TestRef(app.ui.widget_ids[field]), "")
        ctx.yield_(3)
        out["empty"] = get_path(app.doc.scene, field)
        out["undo_after"] = len(app.doc.history.undo_stack)
        out["error"] = app.ui.error

    run(app, test)
    assert out["typed"] == typed and out["undo"] == 1 and out["error_typed"] == ""
    assert out["empty"] == typed and out["undo_after"] == 1
    assert out["error"].startswith(f"refused: {field}: an empty entry")


@pytest.mark.parametrize("size", [(1280, 800), (1920, 1080)])
def test_default_layout_fits(make_app, xdisplay, tmp_path, size):  # noqa: F811
    """The code of the default scene needs no horizontal scrolling, "Why this color" no scrolling
    at all, and nothing is cut; TUTOR_UPDATE_SCREENSHOT=1 writes docs/screenshot-WxH.png."""
    from imgui_bundle import imgui

    w, h = size
    app = make_app(size=size)
    shot = (os.path.join(ROOT, "docs", f"screenshot-{w}x{h}.png") if os.environ.get("TUTOR_UPDATE_SCREENSHOT")
            else str(tmp_path / "shot.png"))
    out = {}

    def test(ctx):
        ctx.yield_(5)
        x, y, vw, vh = app.ui.view_rects["screen"]
        ctx.mouse_move_to_pos(imgui.ImVec2(x + vw * 0.33, y + vh * 0.42))
        ctx.mouse_click(0)
        ctx.mouse_move_to_pos(imgui.ImVec2(x + vw * 0.5, y + vh * 0.9))
        ctx.yield_(8)
        out["pick"] = app.ui.pick is not None
        why = _window("Why this color")
        out["why"] = (why.scroll_max.x, why.scroll_max.y)
        code = imgui.internal.find_window_by_id(app.ui.widget_ids["window:code"])
        out["code"] = code.scroll_max.x
        out["editors"] = _window("Editors").scroll_max.x
        from PIL import ImageGrab

        ImageGrab.grab(xdisplay=xdisplay).crop((0, 0, w, h)).save(shot)

    run(app, test)
    assert out["pick"]
    assert out["why"] == (0.0, 0.0)
    assert out["code"] == 0.0
    assert out["editors"] == 0.0
