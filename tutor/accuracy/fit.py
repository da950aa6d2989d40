"""``tutor fit``: a whole scene modelled no finer than it needs, for its window size.

For each curved solid (sphere, cone, cylinder, torus) :func:`fit_steps` asks
:func:`tutor.accuracy.tessellation.choose_tessellation` for its fewest slices
and stacks (rings and sides) *alone*, once for Gouraud ("smooth") and once for
per-pixel shading.  The other shapes keep their meshes: GLUT draws the cube,
the platonic solids and the teapot with a fixed mesh (the teapot's patch grid
is GLUT's own 8 x 8, which a scene cannot set), and an OBJ model is kept as
it is (no decimation).  Each scene-wide shading (``State.shading``) gives one
candidate scene; a third, "per-object", shades each object the cheapest way
it can (:func:`_verify_per_object_steps`): smooth, per pixel (its own
``Object.shading = "per-pixel"``) only where the whole scene needs it.

Each candidate is then verified *whole*: its picture at the fitted size
against the whole scene's ray-cast truth, over the pixels an object covers
in either picture, those within 1 px of the truth's silhouettes left out (a
polygon's outline differs from the exact one by a fraction of a pixel
however fine).  It passes when at least ``share`` (98%) of them are within
``tolerance`` (in 1/255).  When it fails, the curved object with the most
pixels off is refined to the next level, and the whole is measured again,
until it passes or no curved object can be refined further (then it says so).

The candidates that pass, and the scene as given, are timed side by side
(:meth:`tutor.accuracy.sweep.Bench.time_frames`: interleaved frame by frame,
the median of each).  The per-object candidate is the fit when it passes,
else the faster scene-wide one that passes.  Nothing here
imports the UI; the window runs :func:`fit_steps` a slice of each frame.
"""

from __future__ import annotations

import math
import dataclasses

import numpy as np

from ..scene import Scene
from .groundtruth import GroundTruthError, ground_truth_steps
from .tessellation import (AUTO_LEVELS, CURVED, Step, alone_truth_steps, choose_tessellation_steps, coverage,
                           level_args, with_shading)

SHARE = 0.98  # the share of the scene's object pixels that must be within the tolerance
TOLERANCE = 2.0  # in 1/255
METHODS = ("smooth", "per-pixel")
PER_OBJECT = "per-object"  # the candidate whose objects each have their own shading (with both METHODS)
SMOOTH_GAIN = 0.75  # per-object: a smooth refinement must leave at most this share of the object's pixels off
FRAMES = 15


@dataclasses.dataclass
class ObjectFit:
    """One object's model before and after the fit."""

    index: int
    shape: str
    args_before: tuple
    args_after: tuple
    triangles_before: int
    triangles_after: int
    note: str  # why it kept its mesh, or what decided its tessellation
    shading_before: str = ""  # the shading it is drawn with (its own, else the scene's)
    shading_after: str = ""


@dataclasses.dataclass
class Candidate:
    """One shading's fitted scene, verified whole (and refined where it had to be)."""

    method: str
    scene: Scene
    within: float  # share of the object pixels within the tolerance
    max_error: float  # the largest channel error over those pixels, in 1/255
    passed: bool
    refined: list  # (object index, args) for each refinement, in order
    ms: float | None = None
    alone_within: float | None = None  # ``within`` of the objects' choices made alone, before any refinement
    switched: list = dataclasses.field(default_factory=list)  # per-object: the indices made per-pixel, in order


@dataclasses.dataclass
class FitResult:
    """What :func:`fit` chose, measured."""

    original: Scene
    scene: Scene  # the fit (the original when no candidate passed)
    size: tuple
    tolerance: float
    share: float
    method: str | None  # the shading chosen; None when nothing passed
    objects: list  # ObjectFit, one per object
    candidates: dict  # method -> Candidate
    before: dict  # the original scene's within / max_error
    ms_before: float
    ms_after: float
    truth: object = None  # the whole scene's GroundTruth at ``size``

    @property
    def passed(self) -> bool:
        return self.method is not None

    @property
    def triangles_before(self) -> int:
        return sum(o.triangles_before for o in self.objects)

    @property
    def triangles_after(self) -> int:
        return sum(o.triangles_after for o in self.objects)

    @property
    def ratio(self) -> float:
        """Draw time before / after (> 1: the fit draws faster), from the same interleaved run."""
        return self.ms_before / self.ms_after if self.ms_after > 0 else math.nan


def triangles_of(obj) -> int:
    from ..geometry import object_mesh

    return int(object_mesh(obj).triangle_count)


def whole_error(truth, image: np.ndarray, ids: np.ndarray, tolerance: float) -> dict:
    """The whole picture against the truth: over the pixels an object covers in either (``ids`` the render's
    coverage, :func:`tutor.accuracy.tessellation.coverage`), the truth's silhouettes left out.

    ``within``: the share of them with every channel within ``tolerance`` (1/255); ``max_error``; ``pixels``;
    ``off_by_object``: per object index, the pixels off (by the truth's object, else the render's)."""
    diff = np.abs(truth.image.astype(np.int16) - image.astype(np.int16)).max(axis=2)
    mask = (truth.covered | (ids >= 0)) & ~truth.edge
    n = int(mask.sum())
    if n == 0:
        return {"within": 1.0, "max_error": 0.0, "pixels": 0, "off_by_object": {}}
    off = mask & (diff > tolerance)
    owner = np.where(truth.object_id >= 0, truth.object_id, ids)[off]
    counts = np.bincount(owner[owner >= 0]) if owner.size else np.zeros(0, dtype=np.int64)
    return {"within": float(1.0 - off.sum() / n), "max_error": float(diff[mask].max()), "pixels": n,
            "off_by_object": {int(i): int(c) for i, c in enumerate(counts) if c}}


def _level_of(obj) -> int:
    return int(obj.arg(CURVED[obj.shape][0]))


def _with_args(scene: Scene, index: int, args) -> Scene:
    objs = list(scene.objects)
    objs[index] = dataclasses.replace(objs[index], args=tuple(args))
    return dataclasses.replace(scene, objects=tuple(objs))


def _refined_args(obj):
    """The object's arguments at the next level of AUTO_LEVELS above its own, or None at the finest."""
    finer = [lv for lv in AUTO_LEVELS if lv > _level_of(obj)]
    if not finer:
        return None
    return tuple({**obj.arg_dict, **level_args(obj.shape, finer[0])}.items())


def fit(scene: Scene, size=None, tolerance: float = TOLERANCE, share: float = SHARE, frames: int = FRAMES,
        offscreen=None, methods=METHODS) -> FitResult:
    """:func:`fit_steps` run to its end."""
    from ..steps import finish

    return finish(fit_steps(scene, size, tolerance, share, frames, offscreen, methods))


def fit_steps(scene: Scene, size=None, tolerance: float = TOLERANCE, share: float = SHARE, frames: int = FRAMES,
              offscreen=None, methods=METHODS):
    """The fit in steps (a generator yielding a :class:`tutor.accuracy.tessellation.Step` after each unit of
    work: the truth's bands, each level measured, each whole verification, the timing) that returns a
    :class:`FitResult`.  Raises :class:`tutor.accuracy.groundtruth.GroundTruthError` for a scene with no truth."""
    from ..render.headless import Offscreen

    size = tuple(size or scene.size)
    if not scene.objects:
        raise GroundTruthError("the scene has no objects: nothing to fit")
    steps = ground_truth_steps(scene, size)
    while True:  # the whole scene's truth first: a scene with no truth fails before any other work
        try:
            done, total = next(steps)
        except StopIteration as end:
            truth = end.value
            break
        yield Step("truth", None, None, done, total)
    own = offscreen is None
    off = offscreen or Offscreen(*size)
    limit = float(tolerance)
    try:
        curved = [i for i, o in enumerate(scene.objects) if o.shape in CURVED]
        chosen = {m: {} for m in methods}  # method -> index -> args
        alone_ok = {m: {} for m in methods}  # method -> index -> whether its fewest passed alone
        for i in curved:
            alone = yield from alone_truth_steps(scene, i, size)
            for m in methods:
                chosen[m][i], alone_ok[m][i] = yield from _fewest_steps(scene, i, limit, size, m, off, alone)
        candidates = {}
        for k, m in enumerate(methods):
            cand = with_shading(scene, m)
            for i, args in chosen[m].items():
                cand = _with_args(cand, i, args)
            candidates[m] = yield from _verify_steps(off, truth, cand, m, limit, share, k, len(methods))
        if all(m in methods for m in METHODS):
            cheaper = yield from _cheaper_alone_steps(off, scene, chosen, alone_ok, frames)
            candidates[PER_OBJECT] = yield from _verify_per_object_steps(off, truth, scene, chosen, cheaper, limit,
                                                                         share)
        before_img = off.render(scene)
        before = whole_error(truth, before_img, coverage(off, scene), limit)
        passing = [c for c in candidates.values() if c.passed]
        bench = _on_target(off)
        timed = [scene] + [c.scene for c in passing]
        times = bench.time_frames(timed, frames)
        meds = [float(np.median(t)) for t in times]
        for c, ms in zip(passing, meds[1:]):
            c.ms = ms
        yield Step("timing", None, None, 1, 1)
    finally:
        if own:
            off.release()
    # the per-object candidate when it passes (each object drawn the cheaper way that the whole allows: its
    # per-pixel objects are the ones that need it); else the faster scene-wide shading that passes
    per_object = [c for c in passing if c.method == PER_OBJECT]
    best = per_object[0] if per_object else min(passing, key=lambda c: c.ms) if passing else None
    fitted = best.scene if best else scene
    objects = []
    for i, (a, b) in enumerate(zip(scene.objects, fitted.objects)):
        objects.append(ObjectFit(i, a.shape, a.args, b.args, triangles_of(a), triangles_of(b), _note(a, best, i),
                                 shading_of_object(scene, a), shading_of_object(fitted, b)))
    return FitResult(scene, fitted, size, limit, share, best.method if best else None, objects, candidates,
                     before, meds[0], best.ms if best else meds[0], truth)


def _on_target(off):
    """:class:`tutor.accuracy.sweep.Bench` on an offscreen target that exists (timed the sweep's way)."""
    from .sweep import Bench

    class OnTarget(Bench):
        def __init__(self) -> None:  # the target is the caller's: released by the caller
            self.size, self.off, self.ctx = off.size, off, off.ctx

    return OnTarget()


def _fewest_steps(scene: Scene, index: int, limit: float, size, method: str, off, alone):
    """The object's fewest slices alone for ``method``: :func:`choose_tessellation_steps` over AUTO_LEVELS, then
    again over the levels between the chosen one and the next coarser tried (every second one): AUTO_LEVELS
    steps by up to a third, which would leave up to a third of the triangles unneeded.  Returns (the args,
    whether any level passed alone)."""
    args, _text, meas = yield from choose_tessellation_steps(scene, index, limit / 255.0, size, method, off,
                                                             AUTO_LEVELS, alone)
    ok = [m for m in meas if m["ok"]]
    if not ok or len(meas) < 2:
        return tuple(args), bool(ok)
    between = tuple(range(meas[-2]["level"] + 2, ok[0]["level"], 2))
    if between:
        finer, _text, fmeas = yield from choose_tessellation_steps(scene, index, limit / 255.0, size, method, off,
                                                                   between, alone)
        if fmeas and fmeas[-1]["ok"]:
            return tuple(finer), True
    return tuple(args), True


def _note(obj, best, index: int) -> str:
    if obj.shape == "obj":
        return "an OBJ model: kept as it is (no decimation)"
    if obj.shape == "teapot":
        return "GLUT's teapot: its patch grid is fixed (8 x 8), nothing to choose"
    if obj.shape not in CURVED:
        return "GLUT draws it with a fixed mesh, nothing to choose"
    if best is not None and any(i == index for i, _a in best.refined):
        return "refined after the whole scene was measured"
    if best is not None and best.method == PER_OBJECT:
        how = "per-pixel" if shading_of_object(best.scene, best.scene.objects[index]) == "per-pixel" else "smooth"
        return f"its fewest for {how} shading, measured alone"
    return f"its fewest for {best.method if best else ''} shading, measured alone"


def shading_of_object(scene: Scene, obj) -> str:
    """The shading ``obj`` is drawn with: its own, else the scene's (:func:`tutor.scene.object_state.object_scene`)."""
    from ..scene.object_state import object_scene

    return object_scene(scene, obj).state.shading


def _with_shading(scene: Scene, index: int, shading) -> Scene:
    objs = list(scene.objects)
    objs[index] = dataclasses.replace(objs[index], shading=shading)
    return dataclasses.replace(scene, objects=tuple(objs))


def _alone(scene: Scene, index: int, args, shading) -> Scene:
    """The smooth scene with only its object ``index``, at ``args`` and its own ``shading``."""
    obj = dataclasses.replace(scene.objects[index], args=tuple(args), shading=shading)
    return dataclasses.replace(with_shading(scene, "smooth"), objects=(obj,))


def _cheaper_alone_steps(off, scene: Scene, chosen: dict, alone_ok: dict, frames: int):
    """Per curved object, "smooth" or "per-pixel": the one that draws it faster alone at its fewest for that
    shading (timed side by side, interleaved, the medians); "per-pixel" where its smooth fewest did not pass
    alone.  Yields a step after each object timed."""
    out = {}
    bench = _on_target(off)
    for i in chosen["smooth"]:
        if not alone_ok["smooth"][i]:
            out[i] = "per-pixel"
            continue
        own = scene.objects[i].shading
        pair = [_alone(scene, i, chosen["smooth"][i], own), _alone(scene, i, chosen["per-pixel"][i], "per-pixel")]
        smooth_ms, pixel_ms = (float(np.median(t)) for t in bench.time_frames(pair, frames))
        out[i] = "smooth" if smooth_ms <= pixel_ms else "per-pixel"
        yield Step("cost", PER_OBJECT, None, 1, 1)
    return out


def _smooth_again_steps(off, truth, scene: Scene, cand: Scene, e: dict, switched: list, limit: float,
                        share: float):
    """Each fixed-mesh object made per-pixel for the whole scene's sake, last first, given its own shading
    back (``scene``'s) where the whole still passes without it (a later switch may have done its work): per
    pixel only where needed.  ``switched`` loses the ones put back.  Returns (the scene, its whole error)."""
    for i in reversed(list(switched)):
        if cand.objects[i].shape in CURVED:  # per pixel at its per-pixel fewest (faster, or smooth could not)
            continue
        trial = _with_shading(cand, i, scene.objects[i].shading)
        t = whole_error(truth, off.render(trial), coverage(off, trial), limit)
        yield Step("whole", PER_OBJECT, None, 1, 1)
        if t["within"] >= share:
            cand, e = trial, t
            switched.remove(i)
    return cand, e


def _verify_per_object_steps(off, truth, scene: Scene, chosen: dict, cheaper: dict, limit: float, share: float):
    """The per-object candidate: the scene smooth, each curved object at the fewest of its cheaper shading
    (:func:`_cheaper_alone_steps`; per pixel is its own ``shading = "per-pixel"``); then measured whole.
    While it fails, the object with the most pixels off is made per-pixel (a curved one at its per-pixel
    fewest) when it is smooth and is not a curved object whose smooth fewest passed alone; such a curved
    object, or one already per pixel, is refined one level; an object that is per pixel at its finest (or
    has a fixed mesh) is left, and the next worst is taken.  A smooth refinement that leaves more than
    :data:`SMOOTH_GAIN` of that object's pixels off is undone and the object made per-pixel instead (finer
    facets do not bring a Gouraud picture nearer where the light varies inside a facet).  Each step switches
    or refines one object, so it ends: passing, or with no object left that can change."""
    cand = with_shading(scene, "smooth")
    for i, args in chosen["smooth"].items():
        if cheaper[i] == "smooth":
            cand = _with_args(cand, i, args)
        else:
            cand = _with_shading(_with_args(cand, i, chosen["per-pixel"][i]), i, "per-pixel")
    switched = [i for i in chosen["smooth"] if cheaper[i] == "per-pixel"]
    refined, first, last = [], None, None  # last: (index, its pixels off, the scene) before its smooth refinement
    while True:
        img = off.render(cand)
        e = whole_error(truth, img, coverage(off, cand), limit)
        first = e["within"] if first is None else first
        yield Step("whole", PER_OBJECT, None, 1, 1)
        if e["within"] >= share:
            cand, e = yield from _smooth_again_steps(off, truth, scene, cand, e, switched, limit, share)
            return Candidate(PER_OBJECT, cand, e["within"], e["max_error"], True, refined, None, first, switched)
        if last is not None and e["off_by_object"].get(last[0], 0) > SMOOTH_GAIN * last[1]:
            # refining it smooth did not take a quarter of its pixels off away: per pixel instead, at its fewest
            i, cand, last = last[0], last[2], None
            refined.pop()
            cand = _with_shading(_with_args(cand, i, chosen["per-pixel"][i]), i, "per-pixel")
            switched.append(i)
            continue
        last = None
        change = None
        for _n, i in sorted(((n, i) for i, n in e["off_by_object"].items()), reverse=True):
            obj = cand.objects[i]
            curved = obj.shape in CURVED
            smooth_ok = curved and cheaper.get(i) == "smooth"
            if shading_of_object(cand, obj) != "per-pixel" and not (smooth_ok and _refined_args(obj) is not None):
                change = ("switch", i)
            elif curved and _refined_args(obj) is not None:
                change = ("refine", i)
            if change:
                break
        if change is None:
            return Candidate(PER_OBJECT, cand, e["within"], e["max_error"], False, refined, None, first, switched)
        what, i = change
        if what == "switch":
            if cand.objects[i].shape in CURVED:
                cand = _with_args(cand, i, chosen["per-pixel"][i])
            cand = _with_shading(cand, i, "per-pixel")
            switched.append(i)
        else:
            if shading_of_object(cand, cand.objects[i]) != "per-pixel":
                last = (i, e["off_by_object"][i], cand)
            args = _refined_args(cand.objects[i])
            cand = _with_args(cand, i, args)
            refined.append((i, args))


def _verify_steps(off, truth, cand: Scene, method: str, limit: float, share: float, k: int, total: int):
    """Measure ``cand`` whole; refine its worst curved object until it passes or none can be refined."""
    refined = []
    first = None
    while True:
        img = off.render(cand)
        e = whole_error(truth, img, coverage(off, cand), limit)
        first = e["within"] if first is None else first
        yield Step("whole", method, None, k + 1, total)
        if e["within"] >= share:
            return Candidate(method, cand, e["within"], e["max_error"], True, refined, None, first)
        fixed_off = sum(n for i, n in e["off_by_object"].items() if cand.objects[i].shape not in CURVED)
        if fixed_off > (1.0 - share) * e["pixels"]:  # the fixed meshes alone are off by too much: no refinement helps
            return Candidate(method, cand, e["within"], e["max_error"], False, refined, None, first)
        worst = sorted(((n, i) for i, n in e["off_by_object"].items()
                        if cand.objects[i].shape in CURVED and _refined_args(cand.objects[i]) is not None),
                       reverse=True)
        if not worst:
            return Candidate(method, cand, e["within"], e["max_error"], False, refined, None, first)
        i = worst[0][1]
        args = _refined_args(cand.objects[i])
        cand = _with_args(cand, i, args)
        refined.append((i, args))


def _args_text(obj_fit: ObjectFit, args) -> str:
    names = CURVED[obj_fit.shape][:2] if obj_fit.shape in CURVED else ()
    d = dict(args)
    return " x ".join(f"{n} {d[n]}" for n in names if n in d)


def report_lines(r: FitResult, name: str = "scene") -> list[str]:
    """What ``tutor fit`` prints (English, as the benchmarks' figures): each object's triangles before and
    after, the whole scene's, each shading's whole-scene error, the draw times side by side and their ratio."""
    w, h = r.size
    lines = [f"fit of {name} at {w} x {h}: within {r.tolerance:g}/255 of the ray-cast truth on at least "
             f"{100 * r.share:g}% of the object pixels (the truth's 1 px silhouettes left out)"]
    for o in r.objects:
        change = ""
        if o.args_before != o.args_after:
            change = f" ({_args_text(o, o.args_before)} -> {_args_text(o, o.args_after)})"
        shade = f", {o.shading_before} -> {o.shading_after}" if o.shading_before != o.shading_after else ""
        lines.append(f"  objects[{o.index}] {o.shape}: triangles {o.triangles_before:,} -> {o.triangles_after:,}"
                     f"{change}{shade}: {o.note}")
    lines.append(f"  whole scene: triangles {r.triangles_before:,} -> {r.triangles_after:,}")
    lines.append(f"  before ({r.original.state.shading}): {100 * r.before['within']:.2f}% of "
                 f"{r.before['pixels']:,} pixels within {r.tolerance:g}/255, max {r.before['max_error']:.0f}/255")
    for m, c in r.candidates.items():
        verdict = "passes" if c.passed else ("cannot pass (no curved object left to refine helps)" if m != PER_OBJECT
                                             else "cannot pass (every object per pixel or at its finest)")
        ref = (f" (the choices made alone: {100 * c.alone_within:.2f}%), refined "
               + ", ".join(f"objects[{i}] to {_args_text(r.objects[i], a)}" for i, a in c.refined)
               if c.refined else "")
        tris = sum(triangles_of(o) for o in c.scene.objects)
        pp = (", per-pixel: " + ", ".join(f"objects[{i}]" for i in c.switched)) if m == PER_OBJECT else ""
        lines.append(f"  {m}: {tris:,} triangles, {100 * c.within:.2f}% within, max {c.max_error:.0f}/255: "
                     f"{verdict}{ref}{pp}")
    if r.passed:
        lines.append(f"  chosen: {r.method} shading" + (" (each object the cheaper way the whole allows)"
                                                         if r.method == PER_OBJECT else " (the faster that passes)"))
        lines.append(f"  draw time, median of interleaved frames in this run: before {r.ms_before:.2f} ms, "
                     f"after {r.ms_after:.2f} ms, ratio before/after {r.ratio:.2f}x")
        others = [(m, c.ms) for m, c in r.candidates.items() if c.passed and c.ms and m != r.method]
        if others:
            lines.append("  the other passing candidates, same run: " + ", ".join(
                f"{m} {ms:.2f} ms (ratio to the chosen {ms / r.ms_after:.2f}x)" for m, ms in others))
    else:
        lines.append("  no shading brings the whole scene within the tolerance: nothing written")
    return lines
