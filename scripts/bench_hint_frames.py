"""How the window's frames go while a hint is looked for, or auto measures (prints figures; needs a display, e.g. Xvfb).

    DISPLAY=:N .venv/bin/python scripts/bench_hint_frames.py [EXERCISE ...] [--rounds R]
    DISPLAY=:N .venv/bin/python scripts/bench_hint_frames.py --auto [SCENE[:OBJECT] ...] [--rounds R]

For each exercise (default: shininess, gold-teapot, hw5-lights), the real window
opens it, checks the start scene (which fails) and times every frame until the
hint is found, twice, taking turns: with the search spread over the frames, a
slice of at most ``tutor.steps.SLICE_S`` each (what the window does), and
with the whole search in one frame (what it did before: the window froze).
With ``--auto``, for each scene (default: lightmaterial's torus and hw5's
sphere, objects[6]) the window asks for ``auto`` and times every frame until
its edit is made, the same two ways (the same slices).
Prints, per exercise or scene, the medians over the rounds of the frames the
work took, the longest frame, and the time from the click to the result.  Every
absolute time is this machine's; the ratios of the two ways, measured in one
run, carry better.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

DEFAULT = ("shininess", "gold-teapot", "hw5-lights")
DEFAULT_AUTO = ("lightmaterial:0", "hw5:6")


def time_frames(app, start, done, what: str) -> dict[str, float]:
    """Run ``app``'s window: ``start(app)`` at frame 15, then time every frame until ``done(app)``."""
    rp = app.runner_params
    rp.fps_idling.enable_idling = False
    rp.fps_idling.vsync_to_monitor = False
    state = {"frame": 0, "clicked": None, "frames": [], "last": None, "done": None}

    def hook(a) -> None:
        now = time.perf_counter()
        state["frame"] += 1
        if state["frame"] == 15:
            start(a)
            state["clicked"] = now
        elif state["clicked"] is not None and state["done"] is None:
            state["frames"].append((now - state["last"]) * 1000.0)
            if done(a):
                state["done"] = now
        if state["done"] is not None or state["frame"] > 20000:
            rp.app_shall_exit = True
        state["last"] = now

    app.frame_hooks.append(hook)
    app.run()
    if state["done"] is None:
        raise SystemExit(f"bench_hint_frames: {what}: no result came")
    return {"frames": len(state["frames"]), "longest": max(state["frames"]),
            "seconds": state["done"] - state["clicked"]}


def _window(scene, name: str):
    from tutor.app.main import App

    app = App(scene, name, size=(1280, 800), use_ini=False, offer_autosave=False)
    app.autosave_path = app.config / "bench-autosave.toml"  # never touch the user's autosave
    return app


def one_search(exercise: str, budget: float) -> dict[str, float]:
    """Open ``exercise`` in a window, check its start, time the frames until the hint: one run."""
    from tutor.app import course_view
    from tutor.lessons.exercises import load_exercise

    app = _window(load_exercise(exercise).start, exercise)
    app.frame_hooks.append(lambda a: a.ui.request("exercise", exercise) if a.frame_count == 5 else None)
    step = course_view.step_hint

    def found(a) -> bool:
        r = a.course.result
        return r is not None and ((a.hint_job is None and r.hint is not None) or r.passed)

    course_view.step_hint = lambda a, budget_=budget: step(a, budget_)
    try:
        return time_frames(app, lambda a: a.ui.request("check"), found, exercise)
    finally:
        course_view.step_hint = step


def one_auto(target: str, budget: float) -> dict[str, float]:
    """Open the scene of ``target`` (NAME or NAME:OBJECT) in a window, ask for auto on that object (default
    0), time the frames until its edit is made and its note written: one run."""
    from tutor.app.main import App
    from tutor.scene import load_scene

    name, _, index = target.partition(":")
    index = int(index or 0)
    app = _window(load_scene(name), name)
    step = App._step_auto
    App._step_auto = lambda a, budget_=budget: step(a, budget_)
    try:  # done: the edit made and its note written (an error says so in the note too)
        return time_frames(app, lambda a: a.ui.request("auto_tessellation", index),
                           lambda a: a.auto_job is None and a.ui.auto_note is not None, target)
    finally:
        App._step_auto = step


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("names", nargs="*", metavar="EXERCISE", help="exercises (with --auto: SCENE or SCENE:OBJECT)")
    p.add_argument("--auto", action="store_true", help="time auto (the editors' button) instead of the hint")
    p.add_argument("--rounds", type=int, default=3)
    args = p.parse_args(argv)
    from tutor.steps import SLICE_S

    names = args.names or list(DEFAULT_AUTO if args.auto else DEFAULT)
    run_one = one_auto if args.auto else one_search
    ways = {"sliced": SLICE_S, "one frame": math.inf}
    runs: dict[tuple[str, str], list[dict]] = {}
    for _ in range(args.rounds):
        for name in names:
            for way, budget in ways.items():
                runs.setdefault((name, way), []).append(run_one(name, budget))
    what, until = ("auto measures", "to edit s") if args.auto else ("a hint is looked for", "to hint s")
    print(f"the window while {what}: medians of {args.rounds} rounds; slice {SLICE_S * 1000:.0f} ms")
    print(f"{'scene' if args.auto else 'exercise':16s} {'way':10s} {'frames':>7s} {'longest ms':>11s} {until:>10s}")
    for name in names:
        for way in ways:
            rs = runs[(name, way)]
            med = {k: statistics.median(r[k] for r in rs) for k in ("frames", "longest", "seconds")}
            print(f"{name:16s} {way:10s} {med['frames']:7.0f} {med['longest']:11.1f} {med['seconds']:10.2f}")
    return 0

if __name__ == "__main__":
    sys.exit(main())
