"""Windows at 150% scaling, emulated in the real window under Xvfb (issue 23).

On Windows hello_imgui turns glfw's content scale (1.5 at 150%) into ``dpi_window_size_factor``;
here the factor is set by hand (Xvfb's content scale is 1). The fonts are drawn 1.5 times their
nominal size, rounded (tutor.app.hidpi.font_size), the views' pictures are their size in pixels (the
framebuffer is the window there), and a click in the screen view picks as at 100%.
"""

from __future__ import annotations

import shutil

import pytest
from test_app_window import make_app, run, xdisplay  # noqa: F401 (fixtures)

pytestmark = [pytest.mark.skipif(shutil.which("Xvfb") is None, reason="needs Xvfb"), pytest.mark.usefixtures("xdisplay")]


def _measure(app, factor):
    from imgui_bundle import hello_imgui, imgui

    from tutor.app import hidpi

    app.runner_params.dpi_aware_params.dpi_window_size_factor = factor
    got = {}

    def test(ctx):
        ctx.yield_(8)
        io = imgui.get_io()
        got["font"] = imgui.get_font_size()
        got["font_scale_dpi"] = imgui.get_style().font_scale_dpi
        got["factor"] = hello_imgui.get_dpi_aware_params().dpi_window_size_factor
        got["fb_scale"] = (io.display_framebuffer_scale.x, io.display_framebuffer_scale.y)
        got["display"] = (io.display_size.x, io.display_size.y)
        got["sizes"] = dict(app.ui.view_sizes)
        got["targets"] = {name: t.size for name, t in app.views.targets.items()}
        x, y, w, h = app.ui.view_rects["screen"]
        got["uv"] = hidpi.view_uv((x + w / 2, y + h / 2), (x, y), (w, h))
        app.ui.request("pick", got["uv"], (w, h))
        ctx.yield_(2)
        got["pick"] = app.ui.pick
        got["nominal"] = imgui.get_font().legacy_size

    run(app, test)
    return got


def test_at_150_percent_fonts_are_15_times_the_views_are_pixels_and_picking_holds(make_app):
    from tutor.app import hidpi

    at100 = _measure(make_app("light"), 1.0)
    at150 = _measure(make_app("light"), 1.5)
    assert at150["factor"] == 1.5 and at100["factor"] == 1.0
    # the font as drawn: the 100% size times 1.5, rounded as imgui rounds it (hello_imgui 1.93 does it
    # with style.font_scale_dpi, 1.92.700 otherwise: the size drawn is what counts)
    assert at100["font"] == hidpi.font_size(at100["nominal"], 1.0)
    assert at150["font"] == hidpi.font_size(at100["font"], 1.5)
    assert at150["fb_scale"] == (1.0, 1.0)
    # the views' pictures: exactly their size in window coordinates (= pixels here)
    for got in (at100, at150):
        assert got["targets"] == {name: hidpi.view_pixels(size, got["fb_scale"]) for name, size in got["sizes"].items()}
    # the window was asked for 1280 x 800 at 96 ppi: larger at 150%, as far as the 2000 x 1200 screen allows
    assert at150["display"][0] > at100["display"][0] and at150["display"][0] <= 2000 and at150["display"][1] <= 1200
    # the sphere's centre is picked at both scales
    assert at100["pick"] is not None and at150["pick"] is not None and at150["pick"].object_index == 0
