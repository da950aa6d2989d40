"""`tutor --frames N --stats`'s schedule and report, driven by a stand-in for the window (no GL, no display).

The real window's run is tests/window/test_app_window.py::test_frames_stats.
"""

from __future__ import annotations

import math
import re
import types

import numpy as np
import pytest

from tutor.app import drag_replay
from tutor.app.drag_replay import BLOCK, KINDS, SETTLE, WARMUP, Replay, quotas, report
from tutor.scene import get_path, load_scene, set_path


class FakeApp:
    """What the replay touches of App: the document, the views' counters, the floor switch, the timing slot."""

    def __init__(self, scene) -> None:
        self.doc = types.SimpleNamespace(scene=scene)
        self.views = types.SimpleNamespace(renders={"screen": 0, "world": 0}, renderer=types.SimpleNamespace(compiles=1),
                                           gpu_objects=lambda: {"programs": 1})
        self.ctx = types.SimpleNamespace(info={"GL_RENDERER": "fake"})
        self.runner_params = types.SimpleNamespace(app_shall_exit=False)
        self.empty = False
        self.opaque = False
        self.timing = None
        self.switches = 0
        self.edits = 0

    def show_nothing(self, on: bool, opaque: bool = False) -> None:
        self.switches += (self.empty, self.opaque) != (on, on and opaque)
        self.empty, self.opaque = on, on and opaque

    def apply(self, edits, key=None) -> bool:
        (e,) = edits
        assert get_path(self.doc.scene, e.path) == e.old
        self.doc.scene = set_path(self.doc.scene, e.path, e.new)
        self.edits += 1
        return True


def run_fake(frames: int, max_calls: int = 10000):
    """Run the hook as the window would, one call a frame; each frame's kind is what the app was set to."""
    app = FakeApp(load_scene("light"))
    r = Replay(app.doc.scene, frames)
    kinds = []
    calls = 0
    while not app.runner_params.app_shall_exit and calls < max_calls:
        r(app)
        calls += 1
        if not app.runner_params.app_shall_exit:
            kinds.append(("bare" if app.opaque else "floor") if app.empty
                         else ("timed" if app.timing is not None else r.kind))
            if app.timing is not None:  # what App does in a timed frame
                app.timing["views"], app.timing["panels"] = 0.002, 0.001
            if r.kind in ("drag", "timed"):
                app.views.renders["screen"] += 1
                app.views.renders["world"] += 1
    return app, r, kinds


def test_every_kind_gets_its_quota_in_alternating_blocks():
    app, r, kinds = run_fake(40)
    assert app.runner_params.app_shall_exit
    assert {k: len(v) for k, v in r.ms.items()} == quotas(40) == {"floor": 40, "drag": 40, "idle": 20, "timed": 20,
                                                                   "bare": 20}
    assert not app.empty and not app.opaque and app.timing is None  # the window is left as the user would see it
    body = kinds[WARMUP - 1:]
    blocks = [body[i:i + BLOCK] for i in range(0, len(body), BLOCK)]
    assert all(len(set(b)) == 1 for b in blocks)  # a block is one kind
    order = [b[0] for b in blocks]
    assert order[:len(KINDS)] == list(KINDS)  # the kinds take turns
    assert set(order) == set(KINDS)
    # a block counts all but its first SETTLE frames: so many blocks of each kind, no more
    assert {k: order.count(k) for k in KINDS} == {k: math.ceil(n / (BLOCK - SETTLE)) for k, n in quotas(40).items()}
    # the window is switched exactly where the kind of window changes: to the floor, to hello_imgui's
    # empty window, back to the whole window (and back at the end)
    shown = ["whole"] + [k if k in ("floor", "bare") else "whole" for k in order] + ["whole"]
    assert app.switches == sum(a != b for a, b in zip(shown, shown[1:]))
    assert "bare" in order and app.switches >= 2 * order.count("bare")
    assert r.renders == {"screen": 40, "world": 40}  # counted drag frames only
    assert len(r.views) == len(r.panels) == 20 and set(r.views) == {2.0} and set(r.panels) == {1.0}


def test_the_drag_goes_on_across_blocks():
    app, r, kinds = run_fake(30)
    # every drag and timed frame, counted or not, and the second half of the warm-up moved the number
    assert app.edits == r.step == kinds.count("drag") + kinds.count("timed") + (WARMUP - 1 - WARMUP // 2)


def test_report_ratios_are_medians_over_the_floor_and_last():
    r = Replay(load_scene("light"), 4)
    r.ms = {"floor": [2.0, 2.0, 4.0, 100.0], "drag": [3.0, 5.0, 5.0, 9.0], "idle": [4.0, 6.0], "timed": [10.0, 10.0],
            "bare": [8.0, 12.0]}
    r.cpu = {k: list(v) for k, v in r.ms.items()}
    r.views, r.panels = [5.0, 3.0], [1.0, 1.0]
    lines = report(r, "light", (1280, 800), stats=True)
    floor = np.median(r.ms["floor"])  # 3.0
    assert lines[-1] == f"ratios: idle/floor={5.0 / floor:.2f} drag/floor={5.0 / floor:.2f}"
    text = "\n".join(lines)
    assert "the floor, the same window (1280x800" in text and "p50 3.00 ms" in text
    assert "rendering the two views 40%, the UI 60%" in text  # median of 50% and 30%
    assert "the panels built in Python 10%" in text
    # hello_imgui's own empty window, for comparison only: p50 10 ms = 3.33x the floor; drag 5 / 10
    assert "hello_imgui's own empty window" in text and "p50 10.00 ms = 3.33x the floor" in text
    assert "idle / it 0.50, drag / it 0.50" in text
    short = report(r, "light", (1280, 800), stats=False)
    assert len(short) == 2 and short[-1] == lines[-1] and re.match(r"light: 4 frames .* p50 5\.00 ms", short[0])


def test_quotas_never_zero():
    assert quotas(1) == {"floor": 1, "drag": 1, "idle": 1, "timed": 1, "bare": 1}
    assert drag_replay.quotas(7)["idle"] == 4


def test_bench_window_reads_back_what_the_replay_prints():
    from tutor.bench.window import goal, parse

    r = Replay(load_scene("light"), 4)
    r.ms = {"floor": [2.0, 2.0, 4.0, 100.0], "drag": [3.0, 5.0, 5.0, 9.0], "idle": [4.0, 6.0], "timed": [10.0, 10.0],
            "bare": [8.0, 12.0]}
    r.cpu = {k: list(v) for k, v in r.ms.items()}
    r.views, r.panels = [5.0, 3.0], [1.0, 1.0]
    r.info["gl"] = "llvmpipe (LLVM 15.0.6, 256 bits)"
    got = parse("\n".join(report(r, "light", (1280, 800), stats=True)))
    assert got == {"drag_ms": 5.0, "floor_ms": 3.0, "idle_ms": 5.0, "views": 40.0, "idle": 1.67, "drag": 1.67,
                   "bare_ms": 10.0, "gl": "llvmpipe (LLVM 15.0.6, 256 bits)"}
    with pytest.raises(ValueError, match="floor_ms"):  # a run without --stats has no floor line to read
        parse("\n".join(report(r, "light", (1280, 800), stats=False)))
    assert (goal("hw5"), goal("teapots"), goal("spotlight")) == (1.5, 4.0, 2.5)
