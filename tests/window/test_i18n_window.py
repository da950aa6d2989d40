"""The window in Chinese and English under Xvfb: it starts in the system locale's language
(LANG=zh_CN.UTF-8), View > Language switches it live and is remembered, and every character of the
catalog has a glyph in the font the window loaded (imgui's own glyph lookup).

Screenshots of both go to $TUTOR_TEST_ARTIFACTS (default /tmp/tutor-test-artifacts);
TUTOR_UPDATE_SCREENSHOT=1 writes them to docs/ (window-zh_CN.png, window-en.png) for the READMEs.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile

import pytest

from test_app_window import ROOT, make_app, run, xdisplay  # noqa: F401 (fixtures)

from tutor import i18n
from tutor.app import fonts

pytestmark = pytest.mark.skipif(fonts.find_cjk_font() is None,
                                reason="no CJK font on this machine (scripts/setup.sh installs fonts-wqy-microhei)")


def _shot_path(name: str) -> str:
    if os.environ.get("TUTOR_UPDATE_SCREENSHOT"):
        return os.path.join(ROOT, "docs", name)
    d = os.environ.get("TUTOR_TEST_ARTIFACTS", os.path.join(tempfile.gettempdir(), "tutor-test-artifacts"))
    os.makedirs(d, exist_ok=True)
    return os.path.join(d, name)


def _catalog_chars() -> set[str]:
    """Every character of the zh_CN translations, read from the compiled catalog the window uses."""
    import gettext

    t = gettext.translation(i18n.DOMAIN, localedir=str(i18n.LOCALE_DIR), languages=["zh_CN"])
    return {c for text in (t.gettext(m) for m in _msgids()) for c in text if not c.isspace()}


def _msgids() -> list[str]:
    sys.path.insert(0, os.path.join(ROOT, "scripts"))
    try:
        import i18n as tools  # scripts/i18n.py
    finally:
        sys.path.pop(0)
    return [m.id for m in tools.read_po(tools.po_path("zh_CN")) if m.id]


def _grab(xdisplay, name: str) -> str:
    from PIL import ImageGrab

    path = _shot_path(name)
    ImageGrab.grab(xdisplay=xdisplay).crop((0, 0, 1280, 800)).save(path)
    return path


def test_starts_in_chinese_switches_live_and_remembers(make_app, xdisplay, monkeypatch, tmp_path):
    from imgui_bundle import imgui

    from tutor.app.main import App, window_language
    from tutor.scene import load_scene

    for var in ("LANGUAGE", "LC_ALL", "LC_MESSAGES"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("LANG", "zh_CN.UTF-8")
    config = tmp_path / "config"  # make_app's GL_TUTOR_CONFIG_DIR
    app = make_app(lang=window_language(None, config))
    chars = _catalog_chars()
    out: dict = {}

    def title(name):
        w = imgui.internal.find_window_by_name("###" + name)
        return w.name if w is not None else None

    def test(ctx):
        ctx.yield_(5)
        out["start"] = (i18n.language(), title("Editors"))
        font = imgui.get_font()
        out["missing"] = sorted(c for c in chars if not font.is_glyph_in_font(ord(c)))
        x, y, w, h = app.ui.view_rects["screen"]  # a point picked: the inspector's terms show, translated
        ctx.mouse_move_to_pos(imgui.ImVec2(x + w * 0.33, y + h * 0.42))
        ctx.mouse_click(0)
        ctx.mouse_move_to_pos(imgui.ImVec2(x + w * 0.5, y + h * 0.9))
        ctx.yield_(8)
        out["zh_rows"] = list(app.ui.inspector_rows)
        out["zh_shot"] = _grab(xdisplay, "window-zh_CN.png")
        ctx.set_ref("##MainMenuBar")
        ctx.menu_click("###View/###Language/English")
        ctx.mouse_move_to_pos(imgui.ImVec2(x + w * 0.5, y + h * 0.9))
        ctx.yield_(5)
        out["en"] = (i18n.language(), title("Editors"), (config / "language.txt").read_text().strip())
        out["en_shot"] = _grab(xdisplay, "window-en.png")
        ctx.set_ref("##MainMenuBar")
        ctx.menu_click("###View/###Language/中文（简体）")
        ctx.yield_(3)
        out["back"] = (i18n.language(), title("Editors"), (config / "language.txt").read_text().strip())

    try:
        run(app, test)
    finally:
        i18n.set_language(i18n.ENGLISH)
    assert out["start"] == ("zh_CN", "编辑器###Editors")
    assert out["zh_rows"] and out["zh_rows"][0][0] == "emission"  # the state keeps English; the panel translates
    assert out["missing"] == [], f"{len(out['missing'])} catalog characters have no glyph: {''.join(out['missing'][:40])}"
    assert out["en"] == ("en", "Editors###Editors", "en")
    assert out["back"] == ("zh_CN", "编辑器###Editors", "zh_CN")
    assert os.path.getsize(out["zh_shot"]) > 10000 and os.path.getsize(out["en_shot"]) > 10000
    # the next window, under an English locale, takes the remembered choice
    monkeypatch.setenv("LANG", "C.UTF-8")
    assert window_language(None, config) == "zh_CN"
    assert window_language("en", config) == "en"  # --lang wins
    later = App(load_scene("light"), "light", config=config, use_ini=False, offer_autosave=False,
                lang=window_language(None, config))
    try:
        assert i18n.language() == "zh_CN" and later.runner_params.app_window_params.window_title == "OpenGL 光照教学程序"
    finally:
        i18n.set_language(i18n.ENGLISH)


def test_no_cjk_font_falls_back_to_english_with_one_line(make_app, monkeypatch):
    monkeypatch.setenv("TUTOR_CJK_FONT", "")  # as on a machine without one
    app = make_app(lang="zh_CN")
    try:
        assert i18n.language() == "en"
        assert len(app.ui.notices) == 1 and "\n" not in app.ui.notices[0] and "No CJK font found" in app.ui.notices[0]
        assert app.runner_params.app_window_params.window_title == "OpenGL Lighting Tutor"
    finally:
        i18n.set_language(i18n.ENGLISH)


def test_lang_option_and_font_report(xdisplay, tmp_path):
    """`tutor --lang zh_CN --frames N --stats`: the real entry point; it prints what the font cost."""
    env = dict(os.environ, GL_TUTOR_CONFIG_DIR=str(tmp_path), LANG="C.UTF-8")
    r = subprocess.run([sys.executable, "-m", "tutor", "--lang", "zh_CN", "--frames", "5", "--stats", "light"],
                       env=env, capture_output=True, text=True, timeout=180, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    line = next(l for l in r.stdout.splitlines() if "CJK font:" in l)
    assert "window language zh_CN" in line and "font atlas" in line, line
    env["LANG"] = "zh_CN.UTF-8"
    r = subprocess.run([sys.executable, "-m", "tutor", "--lang", "en", "--frames", "5", "--stats", "light"],
                       env=env, capture_output=True, text=True, timeout=180, cwd=ROOT)
    assert r.returncode == 0 and "window language en" in r.stdout, r.stdout + r.stderr


def test_the_help_window_and_the_file_dialog_in_chinese(make_app, xdisplay, monkeypatch):
    """F1's Help window and a typed-path file dialog show Chinese and keep their English imgui ids."""
    from imgui_bundle import imgui

    from tutor.app import dialogs

    monkeypatch.setenv("TUTOR_NO_NATIVE_DIALOG", "1")
    app = make_app(lang="zh_CN")
    out: dict = {}

    def test(ctx):
        ctx.yield_(3)
        ctx.key_press(imgui.Key.f1)
        app.ui.help_page = "Spot lights and attenuation"
        ctx.yield_(4)
        w = imgui.internal.find_window_by_name("###Help")
        out["help"] = w.name if w is not None else None
        ctx.set_ref("//###Help")
        out["open_button"] = ctx.item_exists("**/###help-open-spotlight")
        out["help_shot"] = _grab(xdisplay, "help-zh_CN.png")
        app.ui.help_page = None
        app.ui.popup = dialogs.PNG.title
        ctx.yield_(4)
        w = imgui.internal.find_window_by_name(f"###{dialogs.PNG.title}")
        out["dialog"] = w.name if w is not None else None
        out["dialog_shot"] = _grab(xdisplay, "png-dialog-zh_CN.png")
        ctx.item_click(f"//###{dialogs.PNG.title}/取消")
        ctx.yield_(2)

    try:
        run(app, test)
    finally:
        i18n.set_language(i18n.ENGLISH)
    assert out["help"] == "帮助###Help" and out["open_button"]
    assert out["dialog"] == f"把屏幕视图保存为 PNG###{dialogs.PNG.title}"
    assert os.path.getsize(out["help_shot"]) > 10000
