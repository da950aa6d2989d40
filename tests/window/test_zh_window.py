"""The Chinese window as a student reads it (issue 25), at 1280x800 and 1920x1080 under Xvfb, driven by
imgui's test engine:

* opaque: with Help, a tooltip, a menu, an undocked panel and every docked panel open, each pixel of a
  window's background (its rim that content never draws on, between its inner rect and its clip rect)
  is that window's background color, read off the screen; where something else was behind it first
  (the 3D view, the code), so that a see-through background would show;
* no tofu: no character any font of the atlas was asked to draw fell back to the fallback glyph, and
  every font of the atlas has a glyph for every character of every catalog string;
* fits: every window's content ends inside the window, or the window scrolls on that axis;
* nothing English: the View menu and the status bar are the tutor's own, translated.

Screenshots go to $TUTOR_TEST_ARTIFACTS (default /tmp/tutor-test-artifacts).
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
import time

import numpy as np
import pytest

from test_app_window import ROOT, _reveal, make_app, run, xdisplay  # noqa: F401 (fixtures)

from tutor import i18n
from tutor.app import fonts

pytestmark = pytest.mark.skipif(fonts.find_cjk_font() is None,
                                reason="no CJK font on this machine (scripts/setup.sh installs fonts-wqy-microhei)")

SIZES = [(1280, 800), (1920, 1080)]
SETTLE = 6  #: frames before the screen is read
AMBIENT = "light_model.ambient[0]"  # the number of the review's screenshot of tofu in a tooltip
#: imgui's own windows that draw nothing of their own or are the docking's plumbing
PLUMBING = ("MainDockSpace", "Debug##Default", "##MainMenuBar")
#: hello_imgui's own View menu and status-bar checkbox (English only), by their imgui ids
ENGLISH_ITEMS = ("//##MainMenuBar/##MenuBar/View##kdsflmkdflm", "//StatusBar/Enable idling")
OUR_ITEMS = ("//##MainMenuBar/##MenuBar/视图###View", "//StatusBar/无变化时降低帧率###status-idling")


def _artifact(name: str) -> str:
    d = os.environ.get("TUTOR_TEST_ARTIFACTS", os.path.join(tempfile.gettempdir(), "tutor-test-artifacts"))
    os.makedirs(d, exist_ok=True)
    return os.path.join(d, name)


def catalog_texts() -> list[str]:
    """Every string the window can show from the catalog, in both languages (msgids and msgstrs)."""
    sys.path.insert(0, os.path.join(ROOT, "scripts"))
    try:
        import i18n as tools  # scripts/i18n.py
    finally:
        sys.path.pop(0)
    out = []
    for m in tools.read_po(tools.po_path("zh_CN")):
        if not m.id:
            continue
        for text in (m.id, m.string):
            out += [text] if isinstance(text, str) else list(text)
    return out


def _screen(ctx, xdisplay, size, name: str) -> np.ndarray:
    """The window as the X server shows it, a few frames on (its copy of the screen trails the frames a
    little), saved as an artifact."""
    from PIL import ImageGrab

    ctx.yield_(SETTLE)
    img = ImageGrab.grab(xdisplay=xdisplay).crop((0, 0, size[0], size[1])).convert("RGB")
    img.save(_artifact(name))
    return np.asarray(img).astype(int)


def _rgb(col) -> np.ndarray:
    return np.array([round(col.x * 255), round(col.y * 255), round(col.z * 255)])


def rim(window, shape) -> np.ndarray:
    """A mask of the window's background rim: its left and right edges' strips of padding that content
    never reaches (a header or a selectable's frame reaches halfway into the padding: the strip ends
    before that; in a window that scrolls sideways content does pass there), less the border and the
    rounded corners and the resize grip."""
    from imgui_bundle import imgui

    h, w = shape[:2]
    inner, pad = window.inner_rect, window.window_padding
    skip = int(np.ceil(window.window_border_size)) + 1
    width = int(pad.x // 2) - skip  # content's frames start pad.x / 2 in from the edge
    x0, x1 = int(np.ceil(inner.min.x)), int(np.floor(inner.max.x))
    y0, y1 = int(np.ceil(inner.min.y)), int(np.floor(inner.max.y))
    r = int(np.ceil(window.window_rounding)) + skip
    mask = np.zeros((h, w), bool)
    if width <= 0 or window.scrollbar_x or x1 - x0 < 2 * (skip + width) or y1 - y0 < 2 * r:
        return mask
    mask[max(y0 + r, 0):max(y1 - r, 0), max(x0 + skip, 0):max(x0 + skip + width, 0)] = True  # left
    grip = 0 if window.flags & imgui.WindowFlags_.no_resize else int(np.ceil(imgui.get_font_size() * 1.35)) + skip
    mask[max(y0 + r, 0):max(y1 - max(r, grip), 0), max(x1 - skip - width, 0):max(x1 - skip, 0)] = True  # right, above the resize grip
    return mask


def covered_by_later(windows, i: int, shape) -> np.ndarray:
    """A mask of what the windows drawn after ``windows[i]`` (above it) cover, its own children aside."""
    h, w = shape[:2]
    mask = np.zeros((h, w), bool)
    me = windows[i]
    for other in windows[i + 1:]:
        if other.name.startswith(me.name + "/"):
            continue
        x0, y0 = int(np.floor(other.pos.x)), int(np.floor(other.pos.y))
        x1, y1 = int(np.ceil(other.pos.x + other.size.x)), int(np.ceil(other.pos.y + other.size.y))
        mask[max(y0, 0):max(y1, 0), max(x0, 0):max(x1, 0)] = True
    return mask


def background_report(windows, i: int, before: np.ndarray | None, after: np.ndarray, bg: np.ndarray) -> dict:
    """How many rim pixels ``windows[i]`` shows (not covered by a window above it), how many differ
    from ``bg`` now (``after``), and how many differed from it before the window was there
    (``before``: what a see-through background would let through)."""
    window = windows[i]
    mask = rim(window, after.shape) & ~covered_by_later(windows, i, after.shape)
    off = np.abs(after - bg).max(axis=2) > 1
    out = {"name": window.name, "rim": int(mask.sum()), "off": int((mask & off).sum())}
    ys, xs = np.nonzero(mask & off)
    out["where"] = [(int(x), int(y), after[y, x].tolist()) for y, x in list(zip(ys, xs))[:: max(1, len(xs) // 6)][:6]]
    if before is not None:
        out["behind"] = int((mask & (np.abs(before - bg).max(axis=2) > 1)).sum())
    return out


def overflow(window) -> list[str]:
    """The axes on which the window's content ends past what it shows without a scroll bar there."""
    inner, clip, pad = window.inner_rect, window.inner_clip_rect, window.window_padding
    bad = []
    if inner.min.x + pad.x + window.content_size.x > clip.max.x + 1 and not window.scrollbar_x:
        bad.append(f"x: content {window.content_size.x:.0f} px from {inner.min.x + pad.x:.0f}, shown to {clip.max.x:.0f}")
    if inner.min.y + pad.y + window.content_size.y > clip.max.y + 1 and not window.scrollbar_y:
        bad.append(f"y: content {window.content_size.y:.0f} px from {inner.min.y + pad.y:.0f}, shown to {clip.max.y:.0f}")
    return bad


def _shown_windows():
    from imgui_bundle import imgui

    g = imgui.get_current_context()
    return [w for w in g.windows if w.active and not w.hidden and not w.name.startswith(PLUMBING)]


def fallback_glyphs() -> dict[str, str]:
    """For each font of the atlas (at each font's size), the characters it was asked for and drew as the
    fallback glyph: imgui keeps an advance for every character it looked up, found or not."""
    from imgui_bundle import imgui

    atlas = imgui.get_io().fonts.fonts
    sizes = sorted({f.legacy_size for f in atlas} | {imgui.get_font_size()})
    out = {}
    for font in atlas:
        for size in sizes:
            baked = font.get_font_baked(size)
            adv = baked.index_advance_x
            missing = "".join(chr(c) for c in range(adv.size()) if adv[c] >= 0 and baked.find_glyph_no_fallback(c) is None)
            if missing:
                out[f"{font.get_debug_name()} at {size:g} px"] = missing
    return out


def glyphless(texts: list[str]) -> dict[str, str]:
    """For each font of the atlas, the characters of ``texts`` it has no glyph for."""
    from imgui_bundle import imgui

    chars = sorted({c for t in texts for c in t if c.isprintable() and not c.isspace()})
    out = {}
    for font in imgui.get_io().fonts.fonts:
        missing = "".join(c for c in chars if not font.is_glyph_in_font(ord(c)))
        if missing:
            out[font.get_debug_name()] = missing
    return out


def _check_all(ctx, out: dict, key: str, size, xdisplay, before) -> np.ndarray:
    """Record the overflows of every shown window and the background of every one, under ``key``."""
    from imgui_bundle import imgui

    shot = _screen(ctx, xdisplay, size, f"zh-{size[0]}x{size[1]}-{key}.png")
    style = imgui.get_style()
    windows = _shown_windows()
    for i, w in enumerate(windows):
        for bad in overflow(w):
            out["overflow"].append(f"{key}: {w.name}: {bad}")
        popup = bool(w.flags & (imgui.WindowFlags_.popup | imgui.WindowFlags_.tooltip))
        if w.flags & imgui.WindowFlags_.child_window and w.dock_node is None:
            continue  # a child region draws its parent's background (checked with the parent); a docked panel counts
        bg = _rgb(style.color_(imgui.Col_.popup_bg if popup else imgui.Col_.window_bg))
        out["bg"].append({"key": key, **background_report(windows, i, before, shot, bg)})
    return shot


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_chinese_window_opaque_no_tofu_fits(make_app, xdisplay, size):
    from imgui_bundle import hello_imgui, imgui

    app = make_app(lang="zh_CN", size=size)
    out: dict = {"overflow": [], "bg": []}

    def test(ctx):
        # a full-HD window on a busy software renderer: a few frames a second
        imgui.test_engine.get_io(hello_imgui.get_imgui_test_engine()).config_watchdog_kill_test = 400.0
        ctx.yield_(6)
        _check_all(ctx, out, "start", size, xdisplay, None)
        # hello_imgui's English View menu and status-bar checkbox are gone; the tutor's own are there
        out["english"] = {ref: ctx.item_exists(ref) for ref in ENGLISH_ITEMS}
        out["ours"] = {ref: ctx.item_exists(ref) for ref in OUR_ITEMS}
        # every panel in front (the tab behind the code too), a lesson open in the Lessons panel
        app.ui.request("lesson", 1)
        for w in hello_imgui.get_runner_params().docking_params.dockable_windows:
            ctx.window_focus("//" + w.label)
            ctx.yield_(3)
            _check_all(ctx, out, "panel " + w.label.split("###")[-1], size, xdisplay, None)
        ctx.window_focus("//###Command manipulation")
        ctx.yield_(3)
        base = _screen(ctx, xdisplay, size, f"zh-{size[0]}x{size[1]}-base.png")
        # Help, over the screen view and the code
        ctx.key_press(imgui.Key.f1)
        app.ui.help_page = "Spot lights and attenuation"
        ctx.yield_(3)
        ctx.window_move("//###Help", imgui.ImVec2(20, 60))
        ctx.yield_(4)
        _check_all(ctx, out, "help", size, xdisplay, base)
        ctx.key_press(imgui.Key.f1)
        ctx.yield_(3)
        # a number's tooltip in the command panel (the code font's tooltip)
        _reveal(app, ctx, AMBIENT)
        ctx.yield_(3)
        before = _screen(ctx, xdisplay, size, f"zh-{size[0]}x{size[1]}-before-tooltip.png")
        ctx.mouse_move(imgui.test_engine.TestRef(app.ui.widget_ids[AMBIENT]))
        # imgui shows a tooltip once the mouse has rested on the item for its hover delay, in real time:
        # frames are waited for until it shows (on a fast machine a few frames are not enough)
        for _ in range(100):
            ctx.yield_(1)
            if any(w.flags & imgui.WindowFlags_.tooltip for w in _shown_windows()):
                break
            time.sleep(0.02)
        ctx.yield_(2)
        _check_all(ctx, out, "tooltip", size, xdisplay, before)
        out["tooltip"] = [w.name for w in _shown_windows() if w.flags & imgui.WindowFlags_.tooltip]
        # the File menu, open over the views
        ctx.mouse_move_to_pos(imgui.ImVec2(size[0] - 5, size[1] // 2))
        ctx.yield_(3)
        before = _screen(ctx, xdisplay, size, f"zh-{size[0]}x{size[1]}-before-menu.png")
        ctx.set_ref("//##MainMenuBar")
        ctx.menu_click("文件")  # File
        ctx.set_ref("")
        ctx.yield_(3)
        _check_all(ctx, out, "menu", size, xdisplay, before)
        out["menu_items"] = [w.name for w in _shown_windows() if w.flags & imgui.WindowFlags_.popup]
        ctx.popup_close_all()
        ctx.yield_(3)
        # a panel undocked, floating over the screen view: its background is filled again
        before = _screen(ctx, xdisplay, size, f"zh-{size[0]}x{size[1]}-before-undock.png")
        ctx.undock_window("###Lessons")
        ctx.yield_(3)
        ctx.window_move("//###Lessons", imgui.ImVec2(30, 80))
        ctx.yield_(4)
        _check_all(ctx, out, "undocked", size, xdisplay, before)
        out["fallback"] = fallback_glyphs()
        out["glyphless"] = glyphless(catalog_texts())
        out["atlas"] = fonts.atlas_size()  # after the whole tour (reported, not asserted)

    try:
        run(app, test)
    finally:
        i18n.set_language(i18n.ENGLISH)
    with open(_artifact(f"zh-{size[0]}x{size[1]}-report.json"), "w", encoding="utf-8") as f:
        json.dump(out, f, ensure_ascii=False, indent=1)
    # the test's own footing: every window it means to look at was there, with something behind it
    seen = {(b["key"], b["name"].split("###")[-1]) for b in out["bg"]}
    for want in [("help", "Help"), ("undocked", "Lessons"), ("panel Lessons", "Lessons"), ("panel Editors", "Editors")]:
        assert want in seen, (want, sorted(seen))
    assert out["tooltip"], "no tooltip was shown"
    assert any(b["key"] == "tooltip" and b["name"] in out["tooltip"] for b in out["bg"])
    assert any(b["key"] == "menu" and "###Menu_" in b["name"] for b in out["bg"])
    assert all(b["rim"] > 50 for b in out["bg"]), [b for b in out["bg"] if b["rim"] <= 50]
    for key in ("help", "undocked", "tooltip", "menu"):  # a see-through window would show what was behind it
        covered = [b for b in out["bg"] if b["key"] == key and b.get("behind", 0) > 20]
        assert covered, f"{key}: nothing but the background color was behind the window; the check would prove nothing"
    # what a student would see: every problem at once
    problems = [f"English item: {ref}" for ref, there in out["english"].items() if there]
    problems += [f"missing item: {ref}" for ref, there in out["ours"].items() if not there]
    problems += [f"clipped: {o}" for o in out["overflow"]]
    problems += [f"background lets other pixels through: {b}" for b in out["bg"] if b["off"]]
    problems += [f"drawn as the fallback glyph, {font}: {chars}" for font, chars in out["fallback"].items()]
    problems += [f"no glyph in {font} for catalog characters: {chars}" for font, chars in out["glyphless"].items()]
    assert problems == [], f"{len(problems)} problems:\n" + "\n".join(problems)
