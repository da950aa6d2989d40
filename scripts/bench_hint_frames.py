"""How the window's frames go while a hint is looked for (prints figures; needs a display, e.g. Xvfb).

    DISPLAY=:N .venv/bin/python scripts/bench_hint_frames.py [EXERCISE ...] [--rounds R]

For each exercise (default: shininess, gold-teapot, hw5-lights), the real window
opens it, checks the start scene (which fails) and times every frame until the
hint is found, twice, taking turns: with the search spread over the frames, a
slice of at most ``course_view.HINT_SLICE_S`` each (what the window does), and
with the whole search in one frame (what it did before: the window froze).
Prints, per exercise, the medians over the rounds of the frames the search
took, the longest frame, and the time from the click to the hint.  Every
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


def one_search(exercise: str, budget: float) -> dict[str, float]:
    """Open ``exercise`` in a window, check its start, time the frames until the hint: one run."""
    from tutor.app import course_view
    from tutor.app.main import App
    from tutor.lessons.exercises import load_exercise

    ex = load_exercise(exercise)
    app = App(ex.start, exercise, size=(1280, 800), use_ini=False, offer_autosave=False)
    app.autosave_path = app.config / "bench-autosave.toml"  # never touch the user's autosave
    rp = app.runner_params
    rp.fps_idling.enable_idling = False
    rp.fps_idling.vsync_to_monitor = False
    state = {"frame": 0, "clicked": None, "frames": [], "last": None, "done": None}
    step = course_view.step_hint

    def hook(a) -> None:
        now = time.perf_counter()
        state["frame"] += 1
        if state["frame"] == 5:
            a.ui.request("exercise", exercise)
        elif state["frame"] == 15:
            a.ui.request("check")
            state["clicked"] = now
        elif state["clicked"] is not None and state["done"] is None:
            state["frames"].append((now - state["last"]) * 1000.0)
            if a.course.result is not None and a.hint_job is None and a.course.result.hint is not None:
                state["done"] = now
            elif a.course.result is not None and a.course.result.passed:
                state["done"] = now
        if state["done"] is not None or state["frame"] > 20000:
            rp.app_shall_exit = True
        state["last"] = now

    course_view.step_hint = lambda a, budget_=budget: step(a, budget_)
    try:
        app.frame_hooks.append(hook)
        app.run()
    finally:
        course_view.step_hint = step
    if state["done"] is None:
        raise SystemExit(f"bench_hint_frames: {exercise}: no hint came")
    return {"frames": len(state["frames"]), "longest": max(state["frames"]),
            "seconds": state["done"] - state["clicked"]}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("exercises", nargs="*", default=list(DEFAULT))
    p.add_argument("--rounds", type=int, default=3)
    args = p.parse_args(argv)
    from tutor.app import course_view

    ways = {"sliced": course_view.HINT_SLICE_S, "one frame": math.inf}
    runs: dict[tuple[str, str], list[dict]] = {}
    for _ in range(args.rounds):
        for name in args.exercises:
            for way, budget in ways.items():
                runs.setdefault((name, way), []).append(one_search(name, budget))
    print(f"the window while a hint is looked for: medians of {args.rounds} rounds; slice {course_view.HINT_SLICE_S * 1000:.0f} ms")
    print(f"{'exercise':14s} {'way':10s} {'frames':>7s} {'longest ms':>11s} {'to hint s':>10s}")
    for name in args.exercises:
        for way in ways:
            rs = runs[(name, way)]
            med = {k: statistics.median(r[k] for r in rs) for k in ("frames", "longest", "seconds")}
            print(f"{name:14s} {way:10s} {med['frames']:7.0f} {med['longest']:11.1f} {med['seconds']:10.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
