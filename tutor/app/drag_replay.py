"""`tutor --frames N --stats`: replay a scripted drag in the real window and time the frames."""

from __future__ import annotations

import math
import os
import time

import numpy as np

from .. import i18n
from ..scene import Material, Scene, get_path
from . import fonts
from .state import Edit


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
            start_ticks = int(f.read().rsplit(b")", 1)[1].split()[19])
        with open("/proc/uptime", "rb") as f:
            uptime = float(f.read().split()[0])
    except (OSError, ValueError, IndexError):
        return None
    return uptime - start_ticks / os.sysconf("SC_CLK_TCK")


def script_value(path: str, start: float, frame: int) -> float:
    if path.endswith("shininess"):
        return float(64.0 + 60.0 * math.sin(frame * 0.05))
    if "ambient" in path:
        return float(0.5 + 0.4 * math.sin(frame * 0.05))
    return float(start + 2.0 * math.sin(frame * 0.05))


def run_bench(scene: Scene, name: str, frames: int, stats: bool, size=(1280, 800), quiet: bool = False,
              lang: str | None = None) -> int:
    from .main import App

    app = App(scene, name, size=size, use_ini=False, offer_autosave=False, lang=lang)
    app.autosave_path = app.config / "bench-autosave.toml"  # never touch the user's autosave
    rp = app.runner_params
    rp.fps_idling.enable_idling = False
    rp.app_window_params.window_geometry.size = size
    path = drag_field(scene)
    start = float(get_path(scene, path))
    warmup = 10
    idle_frames = min(30, frames)
    idle: list[float] = []
    times: list[float] = []
    cpu: list[float] = []  # the whole process's CPU time a frame (llvmpipe's threads too)
    info: dict = {}
    state = {"last": None, "i": 0, "cpu": None}

    def hook(app: App) -> None:
        now = time.perf_counter()
        now_cpu = time.process_time()
        i = state["i"]
        state["i"] += 1
        if warmup <= i <= warmup + idle_frames and state["last"] is not None and i > warmup:
            idle.append((now - state["last"]) * 1000.0)
        if i < warmup + idle_frames:
            state["last"] = now
            return
        if i == warmup + idle_frames:
            info["compiles_before"] = app.views.renderer.compiles if app.views else 0
            info["renders_before"] = dict(app.views.renders) if app.views else {}
        if i > warmup + idle_frames:
            times.append((now - state["last"]) * 1000.0)
            cpu.append((now_cpu - state["cpu"]) * 1000.0)
        state["last"], state["cpu"] = now, now_cpu
        k = i - warmup - idle_frames
        if k >= frames:
            info["compiles_after"] = app.views.renderer.compiles
            info["renders_after"] = dict(app.views.renders)
            info["gpu"] = app.views.gpu_objects()
            info["atlas"] = fonts.atlas_size()
            app.runner_params.app_shall_exit = True
            return
        old = get_path(app.doc.scene, path)
        app.apply([Edit(path, old, script_value(path, start, k + 1))], key=path)

    def first_swap() -> None:
        if "first_frame" not in info:
            info["first_frame"] = process_age()

    app.frame_hooks.append(hook)
    rp.callbacks.after_swap = first_swap
    app.run()
    if not times:
        print("tutor: no frames were timed", flush=True)
        return 1
    t = np.array(times)
    p50, p90, p99 = np.percentile(t, [50, 90, 99])
    compiled = info.get("compiles_after", 0) - info.get("compiles_before", 0)
    rb, ra = info.get("renders_before", {}), info.get("renders_after", {})
    rendered = {k: ra.get(k, 0) - rb.get(k, 0) for k in ra}
    line = (f"{name}: {len(t)} frames at {size[0]}x{size[1]} dragging {path}: "
            f"p50 {p50:.2f} ms, p90 {p90:.2f} ms, p99 {p99:.2f} ms")
    print(line, flush=True)
    if stats:
        first = info.get("first_frame")
        print("  time to the first frame: " + (f"{first:.2f} s after the process started" if first is not None
                                               else "(unknown: no /proc here)"), flush=True)
        print(f"  CPU time a drag frame, all threads: p50 {np.percentile(cpu, 50):.2f} ms "
              f"(2 cores: a frame takes at least half of it)", flush=True)
        if idle:
            print(f"  idle frames (nothing changed, nothing re-rendered): p50 {np.percentile(idle, 50):.2f} ms", flush=True)
        print(f"  programs compiled during the drag: {compiled} "
              f"(compiles {info.get('compiles_before', 0)} before, {info.get('compiles_after', 0)} after); "
              f"views re-rendered: screen {rendered.get('screen', 0)}, world {rendered.get('world', 0)}; "
              f"GPU objects {info.get('gpu')}", flush=True)
        if app.font_report is not None:
            print("  " + app.font_report.line(info.get("atlas")) + f" (window language {i18n.language()})", flush=True)
    return 0
