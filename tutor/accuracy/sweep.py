"""Flat, Gouraud and per-pixel shading at each tessellation level: timed, measured, one row each; the Pareto front.

:func:`iter_rows` draws a scene at each level with each shading, interleaved
frame by frame (:class:`Bench`), and compares each picture with the ray-cast
ground truth (:mod:`tutor.accuracy.groundtruth`); each row is a dict with
:data:`FIELDS` (:func:`make_row`).  With ``auto`` it adds the rows of
``auto``'s two shadings (:func:`choose_auto` picks one, as
:func:`tutor.accuracy.tessellation.choose_setting` does in the app), each
re-timed side by side with its most accurate rivals, so that
:func:`pareto_verdict` compares times measured together.

Used by the app's "Speed vs accuracy" panel (:mod:`tutor.app.measure`) and by
``tutor bench accuracy`` (:mod:`tutor.bench.accuracy`, which prints, writes
the CSV and draws the chart).
"""

from __future__ import annotations

import dataclasses
import math
import time

import numpy as np

from .groundtruth import ground_truth
from ..scene.model import SHADINGS
from .tessellation import AUTO_SHARE, CURVED, alone_truth, choose_tessellation, measure, triangle_count, with_level, with_shading

DEFAULT_LEVELS = (4, 8, 16, 32, 64, 128, 256)
PARETO_SLACK = 1.10
FIELDS = ("scene", "method", "level", "label", "args", "triangles", "ms", "ms_p10", "ms_p90", "frames",
          "mean", "max", "over2", "mean_interior", "max_interior", "over2_interior", "p999_interior",
          "pixels", "interior_pixels")


# --- timing and measuring -----------------------------------------------------------


class Bench:
    """One GL context, one W x H target, the ground truth of each scene cached."""

    def __init__(self, size: tuple[int, int]) -> None:
        from ..render.headless import Offscreen

        self.size = size
        self.off = Offscreen(*size)
        self.ctx = self.off.ctx

    def time_frames(self, scenes: list, frames: int, warmup: int = 3) -> list[list[float]]:
        """ms per frame of each scene, drawn interleaved (frame f draws every scene once, rotating the order)."""
        times = [[] for _ in scenes]
        r, fbo, ctx = self.off.renderer, self.off.fbo, self.ctx
        k = len(scenes)
        for f in range(frames + warmup):
            for j in range(k):
                i = (j + f) % k
                ctx.finish()
                t0 = time.perf_counter()
                r.draw(scenes[i], fbo)
                ctx.finish()
                if f >= warmup:
                    times[i].append((time.perf_counter() - t0) * 1e3)
        return times

    def release(self) -> None:
        self.off.release()


def make_row(name, method, level, label, scene, times, err) -> dict:
    """One row of :data:`FIELDS`: a setting's frame times (ms) and its errors (:func:`tutor.accuracy.groundtruth.errors`)."""
    args = ";".join(
        f"{o.shape}:" + "x".join(str(o.arg(a)) for a in CURVED[o.shape][:2]) for o in scene.objects if o.shape in CURVED
    )
    t = np.asarray(times)
    return {
        "scene": name, "method": method, "level": level, "label": label, "args": args,
        "triangles": triangle_count(scene), "ms": float(np.median(t)), "ms_p10": float(np.percentile(t, 10)),
        "ms_p90": float(np.percentile(t, 90)), "frames": len(times), **err,
    }


def iter_rows(scene, name: str = "scene", levels=DEFAULT_LEVELS, frames: int = 30, size=None, auto: bool = True,
              bench: Bench | None = None, progress=None):
    """Yield one row (a dict with :data:`FIELDS`) per (method, level), then the auto rows.

    ``progress(done, total, what)`` is called before each step.  The app can
    plot the rows as they come (a generator: stop iterating to stop).
    """
    size = tuple(size or scene.size)
    own = bench is None
    b = bench or Bench(size)
    curved = [i for i, o in enumerate(scene.objects) if o.shape in CURVED]
    steps = len(levels) + (2 if auto and curved else 0)
    try:
        if progress:
            progress(0, steps, "ground truth")
        truth = ground_truth(scene, size)
        swept = []  # (row, scene): auto is re-timed against these
        for done, level in enumerate(levels):
            if progress:
                progress(done, steps, f"level {level}")
            variants = [with_shading(with_level(scene, level), m) for m in SHADINGS]
            times = b.time_frames(variants, frames)
            for m, s, t in zip(SHADINGS, variants, times):
                row = make_row(name, method=m, level=level, label="", scene=s, times=t, err=measure(b.off, truth, s))
                swept.append((row, s))
                yield row
        if auto and curved:
            # auto is the coarsest model that is good enough: each shading's own
            # fewest slices (choose_tessellation), then the faster of the two that
            # meet the threshold (as tessellation.choose_setting decides).  Both
            # rows come out; the chosen one is labelled "auto", the other
            # "auto-alone" (that shading's own tessellation, not chosen).
            found = []
            truths = {i: alone_truth(scene, i, size) for i in curved}  # the same for both shadings
            for k, method in enumerate(("smooth", "per-pixel")):
                if progress:
                    progress(len(levels) + k, steps, f"auto {method}")
                objs = list(scene.objects)
                for i in curved:
                    args, _, _ = choose_tessellation(scene, i, size=size, method=method, offscreen=b.off,
                                                     truth=truths[i])
                    objs[i] = dataclasses.replace(objs[i], args=args)
                found.append((method, with_shading(dataclasses.replace(scene, objects=tuple(objs)), method)))
            times = b.time_frames([s for _, s in found], frames)  # the two interleaved: a fair choice
            autos = []
            for (method, s), t in zip(found, times):
                lvl = s.objects[curved[0]].arg(CURVED[s.objects[curved[0]].shape][0])
                autos.append((make_row(name, method, lvl, "auto-alone", s, t, measure(b.off, truth, s)), s))
            chosen = choose_auto([r for r, _ in autos])
            for r, s in autos:
                r["label"] = "auto" if r is chosen else "auto-alone"
                _pair(b, r, s, swept, frames)
                yield r
        if progress:
            progress(steps, steps, "done")
    finally:
        if own:
            b.release()


# --- the Pareto front ---------------------------------------------------------------

ERROR_KEY = "over2_interior"


def pareto_front(rows: list[dict], key: str = ERROR_KEY) -> list[dict]:
    """The rows no other row beats on both time and error (sorted by time)."""
    front = []
    best = math.inf
    for r in sorted(rows, key=lambda r: (r["ms"], r[key])):
        if r[key] < best:
            front.append(r)
            best = r[key]
    return front


def _pair(bench, auto_row: dict, auto_scene, swept: list, frames: int, rivals: int = 3) -> None:
    """Time an auto setting again, interleaved frame by frame with the fastest
    swept settings that are at least as accurate (``rivals`` of them, by their
    sweep times): the Pareto verdict compares times measured side by side, not
    minutes apart on a noisy machine.  Stores ``auto_row["paired"]``: the
    rivals' rows and the paired medians (auto's first)."""
    reach = sorted((p for p in swept if p[0][ERROR_KEY] <= auto_row[ERROR_KEY]), key=lambda p: p[0]["ms"])[:rivals]
    if not reach:
        return
    times = bench.time_frames([auto_scene] + [s for _, s in reach], frames)
    meds = [float(np.median(t)) for t in times]
    auto_row["paired"] = {"ms": meds[0], "rivals": [(r, m) for (r, _), m in zip(reach, meds[1:])]}


def choose_auto(autos: list[dict]) -> dict:
    """Of each shading's auto row, the one auto picks: the fastest of those that
    meet the threshold (at most AUTO_SHARE of interior pixels off by > 2/255),
    else the fastest of all."""
    meet = [r for r in autos if r[ERROR_KEY] <= AUTO_SHARE] or autos
    return min(meet, key=lambda r: r["ms"])


def pareto_verdict(rows: list[dict], auto_row: dict, key: str = ERROR_KEY) -> tuple[bool, dict, float]:
    """(within 10%?, the fastest row reaching auto's error, auto's ms / that row's ms).

    Where the auto row was re-timed side by side with its rivals (``paired``,
    see :func:`_pair`), those paired times decide; else the rows' own."""
    paired = auto_row.get("paired")
    if paired and key == ERROR_KEY:
        fastest, ms = min(paired["rivals"], key=lambda p: p[1])
        if paired["ms"] <= ms:  # auto itself is the fastest that accurate
            return True, auto_row, 1.0
        ratio = paired["ms"] / ms
        return ratio <= PARETO_SLACK, fastest, ratio
    reach = [r for r in rows if r[key] <= auto_row[key]]
    fastest = min(reach, key=lambda r: r["ms"])
    ratio = auto_row["ms"] / fastest["ms"]
    return ratio <= PARETO_SLACK, fastest, ratio
