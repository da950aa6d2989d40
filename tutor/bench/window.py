"""Benchmark: the window's frames as ratios to its own floor, for every preset (prints figures).

    tutor bench window [--frames N] [--runs R] [SCENE ...]

For each scene (default: every preset) it runs ``tutor --frames N --stats
SCENE`` in a process of its own (a window each), R times, the scenes taking
turns, and prints the medians over the runs of: the floor's p50 (the same
window showing nothing, timed in the same process, see
:mod:`tutor.app.drag_replay`), the idle and drag frames' p50 over the floor,
the issue's goal for the drag ratio, and the share of a drag frame spent
rendering the two views; beside them, the drag over hello_imgui's own empty
window (its default style, an opaque background over the whole window: what
the issue's goals were first measured against) and the goal met against it.  Milliseconds are printed beside the GL renderer
that gave them.  With no display it starts its own Xvfb when one is installed.
"""

from __future__ import annotations

import os
import re
import shutil
import statistics
import subprocess
import sys

#: drag p50 over the floor (issue 18): these presets 1.5, teapots 4, every other 2.5
GOALS = {"light": 1.5, "lightmaterial": 1.5, "lightposition": 1.5, "hw5": 1.5, "teapots": 4.0}
DEFAULT_GOAL = 2.5

_PATTERNS = {
    "drag_ms": r"dragging \S+: p50 ([\d.]+) ms",
    "floor_ms": r"showing nothing, \d+ frames: p50 ([\d.]+) ms",
    "idle_ms": r"idle \(nothing changes, nothing re-rendered\), \d+ frames: p50 ([\d.]+) ms",
    "views": r"rendering the two views (\d+)%",
    "bare_ms": r"hello_imgui's own empty window .*?, \d+ frames: p50 ([\d.]+) ms",
    "idle": r"^ratios: idle/floor=([\d.]+) drag/floor=[\d.]+$",
    "drag": r"^ratios: idle/floor=[\d.]+ drag/floor=([\d.]+)$",
}


def parse(text: str) -> dict[str, float | str]:
    """The figures of one `tutor --frames N --stats` run; a missing one raises ValueError naming it."""
    out: dict[str, float | str] = {}
    for key, pattern in _PATTERNS.items():
        m = re.search(pattern, text, re.MULTILINE)
        if m is None:
            raise ValueError(f"no {key} in the output of `tutor --frames --stats`")
        out[key] = float(m[1])
    m = re.search(r"ms on GL renderer (.+)\)$", text, re.MULTILINE)
    out["gl"] = m[1] if m else "?"
    return out


def goal(name: str) -> float:
    return GOALS.get(name, DEFAULT_GOAL)


def _xvfb() -> tuple[subprocess.Popen | None, str | None]:
    """A virtual display of our own, or (None, None) when Xvfb is not installed."""
    if shutil.which("Xvfb") is None:
        return None, None
    r, w = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1600x1000x24", "-nolisten", "tcp"],
                            pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    with os.fdopen(r, "rb") as f:
        num = f.readline().decode().strip()
    if not num:
        proc.terminate()
        proc.wait(10)
        return None, None
    return proc, ":" + num


def _one_run(name: str, frames: int, env: dict) -> dict | str:
    cmd = [sys.executable, "-m", "tutor", "--frames", str(frames), "--stats", name]
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        lines = (r.stderr or r.stdout).strip().splitlines()
        return lines[-1] if lines else f"exit {r.returncode}"
    try:
        return parse(r.stdout)
    except ValueError as e:
        return str(e)


def _row(name: str, runs: list[dict]) -> tuple[str, bool, bool]:
    """The table's line for one scene, whether the goal is met against the floor, and against hello_imgui's empty window."""
    med = {k: statistics.median(r[k] for r in runs) for k in _PATTERNS}
    bare = statistics.median(r["drag_ms"] / r["bare_ms"] for r in runs)
    g = goal(name)
    ok, ok_bare = med["drag"] <= g, bare <= g
    line = (f"{name:22s} {med['floor_ms']:8.2f} {med['idle']:10.2f} {med['drag']:10.2f} {med['bare_ms']:8.2f} {bare:9.2f} "
            f"{g:6.1f} {'yes' if ok else 'no':>5s} {'yes' if ok_bare else 'no':>5s} "
            f"{med['views']:7.0f}% {med['drag_ms'] / med['idle_ms']:10.2f}")
    return line, ok, ok_bare


def run(names: list[str], frames: int, repeats: int, env: dict) -> int:
    results: dict[str, list] = {n: [] for n in names}
    failed: dict[str, str] = {}
    for _ in range(repeats):
        for name in names:  # the scenes take turns, so that a busy minute spreads over all of them
            if name in failed:
                continue
            got = _one_run(name, frames, env)
            if isinstance(got, str):
                failed[name] = got
            else:
                results[name].append(got)
    gl = next((r[0]["gl"] for r in results.values() if r), "?")
    print(f"tutor bench window: {frames} drag frames a run, medians of {repeats} run(s); GL renderer {gl}")
    print("floor: the same window showing nothing; bare: hello_imgui's own empty window (its opaque default background)")
    print(f"{'scene':22s} {'floor ms':>8s} {'idle/floor':>10s} {'drag/floor':>10s} {'bare ms':>8s} {'drag/bare':>9s} "
          f"{'goal':>6s} {'met':>5s} {'bare':>5s} {'views':>8s} {'drag/idle':>10s}")
    met = met_bare = 0
    for name in names:
        if name in failed:
            print(f"{name:22s} failed: {failed[name]}")
            continue
        line, ok, ok_bare = _row(name, results[name])
        met, met_bare = met + ok, met_bare + ok_bare
        print(line)
    print(f"goal met on {met} of {len(names)} scenes against the floor, on {met_bare} against hello_imgui's empty window; "
          f"load average now {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    return 1 if failed else 0


def main(argv: list[str] | None = None) -> int:
    from ..scene import presets

    from ..cliargs import Parser, int_arg

    ap = Parser(prog="tutor bench window", description=__doc__.splitlines()[0])
    ap.add_argument("scenes", nargs="*", metavar="SCENE", help="preset names or scene files (default: every preset)")
    ap.add_argument("--frames", type=int_arg(1, 100_000), default=150, help="drag frames a run (1..100,000; default 150)")
    ap.add_argument("--runs", type=int_arg(1, 100), default=3,
                    help="runs of each scene; the table shows their medians (1..100; default 3)")
    args = ap.parse_args(argv)
    env = dict(os.environ)
    xvfb = None
    from ..app.glcheck import X11_PLATFORMS

    if sys.platform.startswith(X11_PLATFORMS) and not (env.get("DISPLAY") or env.get("WAYLAND_DISPLAY")):
        xvfb, display = _xvfb()
        if xvfb is None:
            print("tutor bench window: no display (DISPLAY is not set) and no Xvfb to start one; "
                  "install xvfb or run it under `xvfb-run`", file=sys.stderr)
            return 2
        env["DISPLAY"] = display
    if hasattr(os, "getloadavg"):  # not on Windows
        print(f"load average at start: {' '.join(f'{x:.2f}' for x in os.getloadavg())} ({os.cpu_count()} cores)")
    try:
        return run(args.scenes or presets.scene_names(), args.frames, args.runs, env)
    finally:
        if xvfb is not None:
            xvfb.terminate()
            xvfb.wait(10)
