"""High-DPI screens (issue 23), emulated: a Retina Mac's framebuffer twice the window, faked in
imgui's io; Windows at 150% in tests/window/test_hidpi_window.py (hello_imgui's DPI factor)."""

from __future__ import annotations

import numpy as np
import pytest

from tutor.app import hidpi


def test_framebuffer_scale_retina_windows_and_a_window_not_shown_yet():
    assert hidpi.framebuffer_scale((1280, 800), (2560, 1600)) == (2.0, 2.0)  # Retina
    assert hidpi.framebuffer_scale((1920, 1200), (1920, 1200)) == (1.0, 1.0)  # Windows at 150%: pixels
    assert hidpi.framebuffer_scale((0, 0), (0, 0)) == (1.0, 1.0)  # minimized


def test_view_pixels_and_uv():
    assert hidpi.view_pixels((349, 312), (2.0, 2.0)) == (698, 624)
    assert hidpi.view_pixels((349, 312), (1.0, 1.0)) == (349, 312)
    assert hidpi.view_pixels((0.2, 0.0), (2.0, 2.0)) == (1, 1)
    assert hidpi.view_uv((150.0, 120.0), (100.0, 20.0), (200.0, 400.0)) == (0.25, 0.25)
    assert hidpi.uv_pixel((0.25, 0.25), (698, 624)) == (174, 156)
    assert hidpi.uv_pixel((1.0, 1.0), (698, 624)) == (697, 623)
    assert hidpi.font_size(16.0, 1.5) == 24.0 and hidpi.font_size(15.0, 1.5) == 23.0 and hidpi.font_size(15.0, 1.0) == 15.0


@pytest.fixture
def imgui_io():
    from imgui_bundle import imgui

    ctx = imgui.create_context()
    yield imgui.get_io()
    imgui.destroy_context(ctx)


def test_the_views_render_at_framebuffer_pixels_on_a_faked_retina(imgui_io, tmp_path):
    from imgui_bundle import imgui

    from tutor.app.main import App
    from tutor.scene import load_scene

    app = App(load_scene("light"), "light", config=tmp_path / "config", use_ini=False, offer_autosave=False)
    try:
        app.ui.view_sizes = {"screen": (349, 312), "world": (349, 318)}
        imgui_io.display_framebuffer_scale = imgui.ImVec2(2.0, 2.0)
        assert app.view_pixels() == {"screen": (698, 624), "world": (698, 636)}
        imgui_io.display_framebuffer_scale = imgui.ImVec2(1.0, 1.0)
        assert app.view_pixels() == {"screen": (349, 312), "world": (349, 318)}
    finally:
        app.slot.release()


@pytest.mark.parametrize("name", ["teapots", "lightmaterial"])
def test_a_click_picks_what_the_retina_picture_shows_under_it(name):
    """The screen view rendered at twice its size in window coordinates; a click at a point (in
    window coordinates) picks an object exactly where that picture's pixel under it shows one."""
    from tutor.app.picking import pick
    from tutor.render.headless import render_scene
    from tutor.scene import load_scene

    scene = load_scene(name)
    size = (160, 120)  # window coordinates
    pixels = hidpi.view_pixels(size, (2.0, 2.0))
    image = render_scene(scene, size=pixels)
    background = image[0, 0]
    rng = np.random.default_rng(5)
    checked = {True: 0, False: 0}
    for _ in range(300):
        point = (rng.uniform(0, size[0]), rng.uniform(0, size[1]))
        uv = hidpi.view_uv(point, (0.0, 0.0), size)
        col, row = hidpi.uv_pixel(uv, pixels)
        block = image[max(0, row - 2):row + 3, max(0, col - 2):col + 3].reshape(-1, 3)
        on_object = (block != background).any(axis=1)
        if on_object.all() != on_object.any():
            continue  # an edge: the pixel centre and the click may fall either side
        hit = pick(scene, uv, size) is not None
        assert hit == bool(on_object.all()), (point, uv, (col, row))
        checked[hit] += 1
    assert checked[True] > 20 and checked[False] > 20, checked
