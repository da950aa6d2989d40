"""The "Speed vs accuracy" panel: measure flat, Gouraud and per-pixel shading at each tessellation; plot them (ImPlot).

The measuring itself is GL work the main loop does, one setting per frame
(:mod:`tutor.app.measure`); this panel only asks for it and draws what is in
``ui.accuracy``.
"""

from __future__ import annotations

import numpy as np
from imgui_bundle import imgui, implot

from ...accuracy.sweep import pareto_front
from ...i18n import _
from ...scene.model import SHADINGS
from ...scene import Scene
from ...accuracy.tessellation import CURVED
from ..state import Edit, UiState
from .widgets import DIM, ERROR
from . import fit_panel

MIN_ERROR = 1e-3  # log axis: a zero error is drawn here
COLORS = {
    "flat": imgui.ImVec4(0.95, 0.55, 0.25, 1.0),
    "smooth": imgui.ImVec4(0.35, 0.75, 1.0, 1.0),
    "per-pixel": imgui.ImVec4(0.5, 0.95, 0.45, 1.0),
}
MARKERS = {"flat": implot.Marker_.square, "smooth": implot.Marker_.circle, "per-pixel": implot.Marker_.diamond}
CURRENT = imgui.ImVec4(1.0, 0.95, 0.2, 1.0)
_fit = {"rows": -1}


def _xy(rows) -> tuple[np.ndarray, np.ndarray]:
    xs = np.array([r["ms"] for r in rows], dtype=np.float64)
    ys = np.maximum(np.array([r["mean"] for r in rows], dtype=np.float64), MIN_ERROR)
    return xs, ys


def setting_name(row: dict) -> str:
    return _("{shading}, level {level}").format(shading=_(row["method"]), level=row["level"])


def _controls(scene: Scene, ui: UiState) -> None:
    """Measure / Stop with the progress, why nothing can be measured, and whether the rows are stale."""
    acc = ui.accuracy
    if acc.running:
        if imgui.button(_("Stop") + "###Stop"):
            ui.request("measure_stop")
        imgui.same_line()
        imgui.progress_bar(acc.fraction, imgui.ImVec2(-1, 0), f"{acc.done}/{acc.total} {acc.what}")
    else:
        if imgui.button(_("Measure") + "###Measure"):
            ui.request("measure")
        ui.widget_ids["measure"] = imgui.get_item_id()
        imgui.same_line()
        imgui.text_colored(DIM, _("{w}x{h}, {frames} frames a setting, error against the ray-cast ground truth").format(
            w=acc.size[0], h=acc.size[1], frames=acc.frames))
        imgui.set_item_tooltip(_("Draws the scene flat, Gouraud and per pixel with its curved solids at levels 4..128 "
                                 "(slices = n, stacks = n / 2), one setting per frame, then the scene as it is set; "
                                 "each picture is compared with the lighting equation evaluated per pixel on the exact "
                                 "surfaces."))
    if acc.error:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(ERROR, acc.error)
        imgui.pop_text_wrap_pos()
    if acc.scene is not None and acc.scene is not scene and acc.rows and not acc.running:
        imgui.text_colored(DIM, _("(measured for an earlier version of the scene: Measure again to update)"))


def _plot_series(rows: list, cur: dict | None, plotted: dict[str, int]) -> None:
    """Inside the plot: one line a shading (levels at its ends), the Pareto front, the current setting."""
    for method in SHADINGS:
        mine = sorted((r for r in rows if r["method"] == method), key=lambda r: r["level"])
        if not mine:
            continue
        xs, ys = _xy(mine)
        spec = implot.Spec(line_color=COLORS[method], line_weight=1.5, marker=MARKERS[method], marker_size=4,
                           marker_fill_color=COLORS[method])
        implot.plot_line(_(method) + "###" + method, xs, ys, spec)
        plotted[method] = len(mine)
        # the levels at the ends (the coarsest once: the three start close together)
        implot.plot_text(str(mine[-1]["level"]), float(xs[-1]), float(ys[-1]), imgui.ImVec2(0, -10))
        if method == "flat":
            implot.plot_text(_("level {level}").format(level=mine[0]["level"]), float(xs[0]), float(ys[0]), imgui.ImVec2(0, -10))
    if rows:
        front = pareto_front(rows, key="mean")
        xs, ys = _xy(front)
        spec = implot.Spec(line_color=imgui.ImVec4(1, 1, 1, 0.45), line_weight=4.0, marker=implot.Marker_.circle,
                           marker_size=7, marker_fill_color=imgui.ImVec4(0, 0, 0, 0),
                           marker_line_color=imgui.ImVec4(1, 1, 1, 0.8))
        implot.plot_line(_("Pareto front") + "###Pareto front", xs, ys, spec)
        plotted["Pareto front"] = len(front)
    if cur is not None:
        xs, ys = _xy([cur])
        spec = implot.Spec(marker=implot.Marker_.asterisk, marker_size=12, marker_line_color=CURRENT,
                           marker_fill_color=CURRENT, line_weight=2.5)
        implot.plot_scatter(_("current setting") + "###current setting", xs, ys, spec)
        implot.plot_text(_("current"), float(xs[0]), float(ys[0]), imgui.ImVec2(0, 14))
        plotted["current"] = 1


def _current_verdict(rows: list, cur: dict) -> None:
    """Below the plot: the current setting's figures, and a faster setting as accurate if there is one."""
    imgui.push_text_wrap_pos(0.0)
    imgui.text_colored(CURRENT, _("current: {setting} ({args}): {ms} ms, mean error {mean}/255, {share}% of interior "
                                  "pixels off by > 2/255").format(setting=setting_name(cur), args=cur["args"],
                                                                  ms=f"{cur['ms']:.2f}", mean=f"{cur['mean']:.2f}",
                                                                  share=f"{100 * cur['over2_interior']:.1f}"))
    front = pareto_front(rows, key="mean") if rows else []
    faster = [r for r in rows if r["mean"] <= cur["mean"] and r["ms"] < cur["ms"] / 1.1]
    if faster:
        best = min(faster, key=lambda r: r["ms"])
        imgui.text_colored(DIM, _("{setting} is as accurate in {ms} ms").format(setting=setting_name(best), ms=f"{best['ms']:.2f}"))
    elif front:
        imgui.text_colored(DIM, _("the current setting is on (or within 10% of) the Pareto front"))
    imgui.pop_text_wrap_pos()


def show(scene: Scene, ui: UiState) -> list[Edit]:
    acc = ui.accuracy
    _controls(scene, ui)
    fit_panel.controls(ui)
    plotted: dict[str, int] = {}
    rows = acc.rows
    if rows or acc.current is not None:
        if _fit["rows"] != len(rows) + (acc.current is not None):
            implot.set_next_axes_to_fit()
            _fit["rows"] = len(rows) + (acc.current is not None)
        avail = imgui.get_content_region_avail()
        height = max(160.0, avail.y - imgui.get_text_line_height_with_spacing() * 3.2)
        if implot.begin_plot("##speed-accuracy", imgui.ImVec2(-1, height)):
            implot.setup_axes(_("ms per frame"), _("mean error per channel (1/255)"))
            implot.setup_axis_scale(implot.ImAxis_.x1, implot.Scale_.log10)
            implot.setup_axis_scale(implot.ImAxis_.y1, implot.Scale_.log10)
            implot.setup_legend(implot.Location_.north_east)
            _plot_series(rows, acc.current, plotted)
            implot.end_plot()
        if acc.current is not None:
            _current_verdict(rows, acc.current)
    elif not acc.running and not acc.error:
        curved = [o.shape for o in scene.objects if o.shape in CURVED]
        imgui.text_colored(DIM, _("Measure draws each setting and plots error against time per frame.")
                           if curved else _("This scene has no curved solid (sphere, cone, cylinder, torus) to tessellate."))
    acc.plotted = plotted
    return []
