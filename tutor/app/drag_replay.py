"""`tutor --frames N --stats`: replay a scripted drag in the real window and time its frames against
the window's own floor.

Milliseconds say more about the machine than about the tutor, so the same
process also times the *floor*: the same window (size, backend options,
style) showing nothing, only its cleared background (:meth:`App.show_nothing`).
The frames are timed in blocks that take turns, so that whatever else loads
the machine loads every kind alike:

* ``floor``: the window showing nothing;
* ``bare``: the window showing nothing in hello_imgui's own default style,
  whose window background imgui fills over the whole window (the tutor's
  panels docked in the main dock space fill none: the window is cleared to
  their color instead, see :mod:`tutor.app.style`).  It is what an empty hello_imgui app costs, the floor
  issue 18's goals were first measured against; it is printed for comparison,
  never used as the floor;
* ``drag``: the scripted drag of one number (N frames);
* ``idle``: the whole window, nothing changing;
* ``timed``: the drag again, with a glFinish before and after the views are
  rendered and the panels' Python timed, which gives the share of a drag
  frame spent rendering the two views and the share spent in the UI (these
  frames are not counted in the drag's percentiles: the brackets cost time).

The first frames of each block are not counted (the window lays itself out
again after the floor; a drag's last change is rendered).  The last line,
``ratios: idle/floor=X drag/floor=Y``, is for scripts (``tutor bench window``).
"""

from __future__ import annotations

import math
import os
import time

import numpy as np

from .. import i18n
from ..scene import Material, Scene, get_path
from ..scene.numtext import parse_float, parse_int
from . import fonts
from .state import Edit

BLOCK = 12  #: frames a block
SETTLE = 3  #: first frames of a block not counted
WARMUP = 10  #: frames before the first block (programs, meshes, layout)
KINDS = ("floor", "drag", "idle", "timed", "bare")
#: how the window is shown for each kind: (showing nothing, in hello_imgui's default opaque style)
SHOWN = {"floor": (True, False), "bare": (True, True)}


def drag_field(scene: Scene) -> str:
    """The field the scripted drag changes: the first inline shininess, else light 0's x."""
    for i, o in enumerate(scene.objects):
        if isinstance(o.material, Material):
            return f"objects[{i}].material.shininess"
    if scene.lights:
        return "lights[0].position[0]"
    return "light_model.ambient[0]"


def process_age() -> float | None:
    """Seconds since this process started (Linux's /proc), None where that cannot be read."""
    try:
        with open("/proc/self/stat", "rb") as f:
            start_ticks = parse_int(f.read().rsplit(b")", 1)[1].split()[19].decode("ascii", "replace"))
        with open("/proc/uptime", "rb") as f:
            uptime = parse_float(f.read().split()[0].decode("ascii", "replace"))
    except (OSError, ValueError, IndexError):
        return None
    return uptime - start_ticks / os.sysconf("SC_CLK_TCK")


def script_value(path: str, start: float, frame: int) -> float:
    if path.endswith("shininess"):
        return float(64.0 + 60.0 * math.sin(frame * 0.05))
    if "ambient" in path:
        return float(0.5 + 0.4 * math.sin(frame * 0.05))
    return float(start + 2.0 * math.sin(frame * 0.05))


def quotas(frames: int) -> dict[str, int]:
    """Frames counted of each kind: N drag and N floor frames, half as many idle, timed and bare ones."""
    half = max(1, (frames + 1) // 2)
    return {"floor": frames, "drag": frames, "idle": half, "timed": half, "bare": half}


class Replay:
    """The frame hook that runs the blocks and keeps each counted frame's figures."""

    def __init__(self, scene: Scene, frames: int) -> None:
        self.path = drag_field(scene)
        self.start = float(get_path(scene, self.path))
        self.quota = quotas(frames)
        self.ms: dict[str, list[float]] = {k: [] for k in KINDS}
        self.cpu: dict[str, list[float]] = {k: [] for k in KINDS}  # the whole process's CPU ms a frame (llvmpipe's threads too)
        self.views: list[float] = []  # ms rendering the views, a timed frame
        self.panels: list[float] = []  # ms building the panels (Python), a timed frame
        self.renders = {"screen": 0, "world": 0}  # views re-rendered in counted drag frames
        self.info: dict = {}
        self.frame = 0  # hook calls so far
        self.block = -1  # blocks begun
        self.kind = "warmup"
        self.in_block = 0
        self.step = 0  # the drag script's position, across blocks
        self.last: tuple | None = None  # (kind, counted, perf_counter, process_time, renders) of the frame under way

    def _next_kind(self) -> str | None:
        for _ in KINDS:
            self.block += 1
            kind = KINDS[self.block % len(KINDS)]
            if len(self.ms[kind]) < self.quota[kind]:
                return kind
        return None

    def _record(self, app, now: float, now_cpu: float) -> None:
        kind, counted, t0, c0, renders = self.last
        if not counted or len(self.ms[kind]) >= self.quota[kind]:
            return
        ms = (now - t0) * 1000.0
        self.ms[kind].append(ms)
        self.cpu[kind].append((now_cpu - c0) * 1000.0)
        if kind == "drag":
            for name, n in app.views.renders.items():
                self.renders[name] = self.renders.get(name, 0) + n - renders.get(name, 0)
        if kind == "timed":
            timing = app.timing or {}
            self.views.append(timing.get("views", 0.0) * 1000.0)
            self.panels.append(timing.get("panels", 0.0) * 1000.0)

    def __call__(self, app) -> None:
        now, now_cpu = time.perf_counter(), time.process_time()
        if self.last is not None:
            self._record(app, now, now_cpu)
        self.frame += 1
        if self.frame == WARMUP:
            self.info["compiles_before"] = app.views.renderer.compiles if app.views else 0
        if self.frame >= WARMUP and (self.kind == "warmup" or self.in_block >= BLOCK):
            kind = self._next_kind()
            if kind is None:
                self._finish(app)
                return
            shown = SHOWN.get(kind, (False, False))
            if shown != SHOWN.get(self.kind, (False, False)):
                app.show_nothing(*shown)
            self.kind, self.in_block = kind, 0
        app.timing = {} if self.kind == "timed" else None
        counted = self.kind != "warmup" and self.in_block >= SETTLE
        self.in_block += 1
        renders = dict(app.views.renders) if app.views else {}
        self.last = (self.kind, counted, time.perf_counter(), time.process_time(), renders)
        if self.kind in ("drag", "timed") or self.kind == "warmup" and self.frame > WARMUP // 2:
            self.step += 1
            old = get_path(app.doc.scene, self.path)
            app.apply([Edit(self.path, old, script_value(self.path, self.start, self.step))], key=self.path)

    def _finish(self, app) -> None:
        app.show_nothing(False)
        app.timing = None
        self.info["compiles_after"] = app.views.renderer.compiles
        self.info["gpu"] = app.views.gpu_objects()
        self.info["gl"] = app.ctx.info.get("GL_RENDERER", "?")
        if getattr(app, "font_report", None) is not None:  # read while imgui's context is alive
            self.info["atlas"] = fonts.atlas_size()
        app.runner_params.app_shall_exit = True
        self.last = None


def _shares(r: Replay) -> tuple[float, float, float, float]:
    """The timed frames' p50 ms and the medians of the views', panels' and the rest's shares of them."""
    t = np.array(r.ms["timed"])
    v, p = np.array(r.views[: len(t)]), np.array(r.panels[: len(t)])
    rest = np.maximum(t - v - p, 0.0)
    return float(np.median(t)), float(np.median(v / t)), float(np.median(p / t)), float(np.median(rest / t))


def report(r: Replay, name: str, size: tuple[int, int], stats: bool) -> list[str]:
    """What `--frames N [--stats]` prints; the last line is ``ratios: idle/floor=X drag/floor=Y``."""
    p = {k: np.percentile(v, [50, 90, 99]) for k, v in r.ms.items() if v}
    floor = p["floor"][0]
    drag, idle = p["drag"][0] / floor, p["idle"][0] / floor
    w, h = size
    lines = [f"{name}: {len(r.ms['drag'])} frames at {w}x{h} dragging {r.path}: "
             f"p50 {p['drag'][0]:.2f} ms, p90 {p['drag'][1]:.2f} ms, p99 {p['drag'][2]:.2f} ms"]
    if stats:
        timed, views, panels, rest = _shares(r)
        bare = p["bare"][0]
        compiled = r.info.get("compiles_after", 0) - r.info.get("compiles_before", 0)
        lines += [
            f"  the floor, the same window ({w}x{h}, same backend options and style) showing nothing, "
            f"{len(r.ms['floor'])} frames: p50 {floor:.2f} ms, p90 {p['floor'][1]:.2f} ms",
            f"  the whole window idle (nothing changes, nothing re-rendered), {len(r.ms['idle'])} frames: "
            f"p50 {p['idle'][0]:.2f} ms",
            f"  (frames timed in blocks of {BLOCK} taking turns, floor / drag / idle / timed drag / bare, the first "
            f"{SETTLE} of each block not counted; no vsync; ms on GL renderer {r.info.get('gl', '?')})",
            f"  ratios to the floor (p50 / floor p50): idle frame {idle:.2f}, drag frame {drag:.2f}",
            f"  hello_imgui's own empty window (its default style: an opaque background imgui fills over the "
            f"whole window), {len(r.ms['bare'])} frames: p50 {bare:.2f} ms = {bare / floor:.2f}x the floor; "
            f"idle / it {p['idle'][0] / bare:.2f}, drag / it {p['drag'][0] / bare:.2f}",
            f"  a drag frame with glFinish around the views, {len(r.ms['timed'])} frames (p50 {timed:.2f} ms, "
            f"{timed / floor:.2f}x the floor): rendering the two views {views:.0%}, the UI {1 - views:.0%} "
            f"(the panels built in Python {panels:.0%}, imgui drawing the window and the swap {rest:.0%})",
            "  CPU time a frame, all threads (2 cores: a frame takes at least half of it): p50 "
            + ", ".join(f"{k} {np.median(r.cpu[k]):.2f} ms" for k in ("floor", "idle", "drag")),
            f"  programs compiled during the drag: {compiled} "
            f"(compiles {r.info.get('compiles_before', 0)} before, {r.info.get('compiles_after', 0)} after); "
            f"views re-rendered in the {len(r.ms['drag'])} drag frames: screen {r.renders.get('screen', 0)}, "
            f"world {r.renders.get('world', 0)}; GPU objects {r.info.get('gpu')}",
        ]
    lines.append(f"ratios: idle/floor={idle:.2f} drag/floor={drag:.2f}")
    return lines


def run_bench(scene: Scene, name: str, frames: int, stats: bool, size=(1280, 800), quiet: bool = False,
              lang: str | None = None) -> int:
    from .main import App

    app = App(scene, name, size=size, use_ini=False, offer_autosave=False, lang=lang)
    app.autosave_path = app.config / "bench-autosave.toml"  # never touch the user's autosave
    rp = app.runner_params
    rp.fps_idling.enable_idling = False
    # Time the work, not the display's refresh: with vsync a frame waits for the
    # next refresh (60 Hz: 16.7 ms), the floor would be that wait, and every
    # ratio to it a count of refreshes.  (Xvfb has no vsync to wait for.)
    rp.fps_idling.vsync_to_monitor = False
    rp.app_window_params.window_geometry.size = size
    replay = Replay(scene, frames)
    app.frame_hooks.append(replay)

    def first_swap() -> None:
        if "first_frame" not in replay.info:
            replay.info["first_frame"] = process_age()

    rp.callbacks.after_swap = first_swap
    app.run()
    if any(len(replay.ms[k]) < replay.quota[k] for k in KINDS):
        print("tutor: the window closed before every frame was timed", flush=True)
        return 1
    lines = report(replay, name, size, stats)
    if stats:
        first = replay.info.get("first_frame")
        extra = ["  time to the first frame: " + (f"{first:.2f} s after the process started" if first is not None
                                                  else "(unknown: no /proc here)")]
        if app.font_report is not None:
            extra.append("  " + app.font_report.line(replay.info.get("atlas")) + f" (window language {i18n.language()})")
        lines[1:1] = extra
    for line in lines:
        print(line, flush=True)
    return 0
