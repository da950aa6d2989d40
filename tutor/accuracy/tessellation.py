"""How finely to tessellate the curved solids: levels, and ``auto``.

A *level* n sets a curved solid's two tessellation arguments together, with
about the same angular step both ways: sphere ``slices = n, stacks = n / 2``
(stacks span half a circle), cone and cylinder ``slices = n, stacks =
n / 2``, torus ``rings = n, sides = n / 2`` (never below GLUT's minimum).

``auto`` is :func:`choose_setting`, the coarsest model that is good enough:
for Gouraud and for per-pixel shading it asks :func:`choose_tessellation`
for the fewest slices, times both, and takes the faster (on llvmpipe a small
highlight makes per-pixel shading at a moderate tessellation cheaper than
Gouraud at a fine one).  :func:`choose_setting_steps` and
:func:`choose_tessellation_steps` are the same work as generators that yield
a :class:`Step` after each unit of it (the window runs them a slice of each
frame); the two functions run them to their end.

:func:`choose_tessellation` is one shading's part: the fewest slices and stacks whose
picture (Gouraud by default), for the current view, lights and material, stays within a
threshold (default 2/255) of the equation evaluated per pixel on the exact surface (the
ray-cast ground truth of :mod:`tutor.accuracy.groundtruth`) on at least 99% of
the object's pixels (those within 1 px of its outline excluded: a polygon's
outline always differs from the exact one by a fraction of a pixel).  It
renders each candidate level once (GL, headless) and compares; it returns
the arguments, a sentence saying why, and every measurement it made.

The projected size and the highlight's width are what decide: a sphere that
covers 400 pixels across needs more slices than one of 40, and shininess 128
makes a highlight a few degrees wide that only vertices within those degrees
can catch; the explanation reports both.
"""

from __future__ import annotations

import dataclasses
import math
from typing import NamedTuple

import numpy as np

from ..i18n import N_, _
from ..scene import Scene, object_materials
from ..scene.model import MIN_TESSELLATION, SHADINGS
from ..steps import finish

# The curved solids' (level, half-level) arguments, and GLUT's minimum of the second.
CURVED: dict[str, tuple[str, str, int]] = {
    shape: (first, second, MIN_TESSELLATION[(shape, second)])
    for shape, first, second in (("sphere", "slices", "stacks"), ("cone", "slices", "stacks"),
                                 ("cylinder", "slices", "stacks"), ("torus", "rings", "sides"))
}
AUTO_LEVELS = (4, 6, 8, 10, 12, 16, 20, 24, 32, 40, 48, 64, 80, 96, 128, 160, 192, 256)
AUTO_SHARE = 0.01  # at most 1% of the object's interior pixels may be off by more than the threshold


def level_args(shape: str, level: int) -> dict[str, int]:
    """The tessellation arguments of ``shape`` at ``level`` (empty for shapes GLUT does not tessellate)."""
    if shape not in CURVED:
        return {}
    first, second, minimum = CURVED[shape]
    return {first: max(3, int(level)), second: max(minimum, int(level) // 2)}


def with_level(scene: Scene, level: int, indices=None) -> Scene:
    """``scene`` with its curved solids (or only ``indices``) tessellated at ``level``."""
    objs = list(scene.objects)
    for i, obj in enumerate(objs):
        if (indices is None or i in indices) and obj.shape in CURVED:
            objs[i] = dataclasses.replace(obj, args=tuple({**obj.arg_dict, **level_args(obj.shape, level)}.items()))
    return dataclasses.replace(scene, objects=tuple(objs))


def with_shading(scene: Scene, shading: str) -> Scene:
    """``scene`` with ``state.shading`` set: "flat", "smooth" or "per-pixel"."""
    if shading not in SHADINGS:
        raise ValueError(f"shading {shading!r} is not one of {', '.join(SHADINGS)}")
    return dataclasses.replace(scene, state=dataclasses.replace(scene.state, shading=shading))


def shading_of(scene: Scene) -> str:
    return scene.state.shading


def triangle_count(scene: Scene) -> int:
    from ..geometry import object_mesh

    return sum(object_mesh(obj).triangle_count for obj in scene.objects)


def coverage(offscreen, scene: Scene) -> np.ndarray:
    """(H, W) int: the index of the object the renderer draws at each pixel, -1 for none.

    The same scene drawn unlit, each object in a color that encodes its index.
    """
    if len(scene.objects) > 254:
        raise ValueError("coverage: at most 254 objects")
    objs = tuple(
        dataclasses.replace(o, color=((i + 1) / 255.0, 0.0, 0.0, 1.0), colors=None) for i, o in enumerate(scene.objects)
    )
    plain = dataclasses.replace(
        scene,
        objects=objs,
        clear_color=(0.0, 0.0, 0.0, 0.0),
        state=dataclasses.replace(scene.state, lighting=False, shading="flat", color_material=None),
    )
    return offscreen.render(plain)[..., 0].astype(np.int64) - 1


def measure(offscreen, truth, scene: Scene, only: int | None = None) -> dict[str, float]:
    """Render ``scene`` once and compare it with ``truth`` (see :func:`tutor.accuracy.groundtruth.errors`)."""
    from .groundtruth import errors

    image = offscreen.render(scene)
    ids = coverage(offscreen, scene)
    cov = ids >= 0 if only is None else ids == only
    return errors(truth, image, cov)


def _highlight_degrees(shininess: float) -> float | None:
    """The angle between n and H at which (n.H)^s falls to one half."""
    if shininess <= 0.0:
        return None
    return math.degrees(math.acos(0.5 ** (1.0 / shininess)))


class Step(NamedTuple):
    """Where :func:`choose_setting_steps` (or :func:`choose_tessellation_steps`) is, yielded after each unit of work.

    ``stage``: "truth" (``done`` of ``total`` rows of the ground truth cast),
    "level" (``method`` measured at ``level``, the ``done``-th of ``total``
    levels) or "timing" (``method``'s frames timed; ``level`` the one chosen).
    """

    stage: str
    method: str | None
    level: int | None
    done: int
    total: int


def alone_truth(scene: Scene, object_index: int, size=None):
    """The ray-cast ground truth of ``scene.objects[object_index]`` drawn alone (the other objects
    removed), at ``size`` (default the scene's): what :func:`choose_tessellation` measures against.
    It depends on neither the shading tried nor the levels, so a caller trying both shadings
    computes it once."""
    return finish(alone_truth_steps(scene, object_index, size))


def alone_truth_steps(scene: Scene, object_index: int, size=None):
    """:func:`alone_truth` in steps: yields a :class:`Step` ("truth") after each band of rows cast
    (:func:`tutor.accuracy.groundtruth.ground_truth_steps`) and once more when the truth is done."""
    from .groundtruth import ground_truth_steps

    alone = dataclasses.replace(scene, objects=(scene.objects[object_index],))
    steps = ground_truth_steps(alone, tuple(size or scene.size))
    while True:
        try:
            done, total = next(steps)
        except StopIteration as end:
            yield Step("truth", None, None, total, total)
            return end.value
        yield Step("truth", None, None, done, total)


def choose_tessellation(scene: Scene, object_index: int, threshold: float = 2 / 255, size=None,
                        method: str = "smooth", offscreen=None, levels=AUTO_LEVELS, truth=None):
    """``auto``: the fewest slices and stacks of ``scene.objects[object_index]`` that are good enough.

    Returns ``(args, explanation, measurements)``: ``args`` the object's GLUT
    arguments, as ``(name, value)`` pairs, at the chosen level; ``explanation``
    one paragraph for the app; ``measurements`` one dict per level tried (level,
    args, triangles, the errors of :func:`tutor.accuracy.groundtruth.errors`,
    ``ok``).  The object is measured alone (the other objects removed), in
    this scene's view, lights and state, with ``method`` ("smooth" by
    default; "per-pixel" or "flat" to choose for those), at ``size`` (default
    the scene's).  ``truth``: :func:`alone_truth` of the same object and size,
    when the caller has it.  A shape GLUT does not tessellate returns its own arguments.
    :func:`choose_tessellation_steps` run to its end.
    """
    return finish(choose_tessellation_steps(scene, object_index, threshold, size, method, offscreen, levels, truth))


def choose_tessellation_steps(scene: Scene, object_index: int, threshold: float = 2 / 255, size=None,
                              method: str = "smooth", offscreen=None, levels=AUTO_LEVELS, truth=None):
    """:func:`choose_tessellation` in steps, for a window that must not freeze: a generator that yields
    a :class:`Step` after each band of the ground truth (when it casts its own) and after each level
    measured, and returns what :func:`choose_tessellation` returns."""
    from ..render.headless import Offscreen

    obj = scene.objects[object_index]
    if obj.shape not in CURVED:
        return obj.args, _("{shape}: GLUT draws it with a fixed mesh; nothing to choose.").format(shape=obj.shape), []
    size = tuple(size or scene.size)
    alone = dataclasses.replace(scene, objects=(obj,))
    if truth is None:
        truth = yield from alone_truth_steps(scene, object_index, size)
    own = offscreen is None
    off = offscreen or Offscreen(*size)
    limit = threshold * 255.0
    measurements = []
    chosen = None
    try:
        for k, level in enumerate(levels):
            s = with_shading(with_level(alone, level), method)
            e = measure(off, truth, s)
            share = _share_over(off, truth, s, limit) if abs(limit - 2.0) > 1e-9 else e["over2_interior"]
            ok = share <= AUTO_SHARE
            measurements.append({"level": level, "args": s.objects[0].args, "triangles": triangle_count(s),
                                 "share_over_threshold": share, **e, "ok": ok})
            yield Step("level", method, level, k + 1, len(levels))
            if ok:
                chosen = measurements[-1]
                break
    finally:
        if own:
            off.release()
    front, _material = object_materials(scene, obj)
    hl = _highlight_degrees(front.shininess) if scene.state.lighting and any(
        max(L.specular[:3]) > 0 for L in scene.lights if L.enabled) and max(front.specular[:3]) > 0 else None
    text = _explanation(obj, method, limit, measurements, chosen, int(truth.covered.sum()), hl, front.shininess)
    return (chosen or measurements[-1])["args"], text, measurements


def _explanation(obj, method: str, limit: float, measurements: list, chosen: dict | None, pixels: int,
                 hl: float | None, shininess: float) -> str:
    """What :func:`choose_tessellation` chose and why, in the window's language (``tutor.i18n``)."""
    radius_px = math.sqrt(pixels / math.pi)
    a_name, b_name = CURVED[obj.shape][:2]
    why_size = _("it covers {pixels} pixels (about {across} px across)").format(
        pixels=f"{pixels:,}", across=f"{2 * radius_px:.0f}")
    if hl is not None:
        # a highlight of half-angle a on a curved surface of projected radius R spans about 2 R a pixels
        why_hl = _("shininess {shininess} makes a highlight about {degrees} degrees wide (about {px} px)").format(
            shininess=f"{shininess:g}", degrees=f"{2 * hl:.1f}", px=f"{2 * radius_px * math.radians(hl):.0f}")
    else:
        why_hl = _("no highlight to catch")
    common = dict(shape=obj.shape, a=a_name, b=b_name, method=method, limit=f"{limit:.0f}",
                  share=f"{100 * (1 - AUTO_SHARE):.0f}", why_size=why_size, why_hl=why_hl)
    if chosen is not None:
        args = dict(chosen["args"])
        prev = measurements[-2] if len(measurements) > 1 else None
        tail = ""
        if prev is not None:
            pa = dict(prev["args"])
            tail = " " + _("The next coarser, {a} {na} x {b} {nb}, left {off}% of them off.").format(
                a=a_name, na=pa[a_name], b=b_name, nb=pa[b_name], off=f"{100 * prev['share_over_threshold']:.1f}")
        return _("{shape}: {a} {na}, {b} {nb} ({triangles} triangles): the fewest for which {method} shading's "
                 "picture stays within {limit}/255 of the equation evaluated per pixel on the exact surface on "
                 "{share}% of its pixels in this view ({off}% off, worst {worst}/255): {why_size}; {why_hl}.").format(
            na=args[a_name], nb=args[b_name], triangles=f"{chosen['triangles']:,}",
            off=f"{100 * chosen['share_over_threshold']:.2f}", worst=f"{chosen['max_interior']:.0f}", **common) + tail
    last = measurements[-1]
    args = dict(last["args"])
    advice = (_("Use per-pixel shading;") + " ") if method != "per-pixel" else ""
    return _("{shape}: no tessellation up to {a} {na} x {b} {nb} brings {method} shading's picture within {limit}/255 "
             "of the equation evaluated per pixel on the exact surface on {share}% of its pixels ({off}% still off): "
             "{why_size}; {why_hl}. {advice}{a} {na} is the finest tried.").format(
        na=args[a_name], nb=args[b_name], off=f"{100 * last['share_over_threshold']:.1f}", advice=advice, **common)


def _share_over(off, truth, scene, limit: float) -> float:
    img = off.render(scene)
    cov = coverage(off, scene) >= 0
    mask = (truth.covered | cov) & ~truth.edge
    if not mask.any():
        return 0.0
    diff = np.abs(truth.image.astype(np.int16) - img.astype(np.int16)).max(axis=2)
    return float((diff[mask] > limit).mean())


def frame_ms(offscreen, scene: Scene, frames: int = 15, warmup: int = 3) -> float:
    """Median ms per frame of ``scene`` (ctx.finish() before and after each draw)."""
    import time

    ctx, r, fbo = offscreen.ctx, offscreen.renderer, offscreen.fbo
    times = []
    for f in range(frames + warmup):
        ctx.finish()
        t0 = time.perf_counter()
        r.draw(scene, fbo)
        ctx.finish()
        if f >= warmup:
            times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1e3)


def choose_setting(scene: Scene, object_index: int, threshold: float = 2 / 255, size=None, offscreen=None,
                   levels=AUTO_LEVELS):
    """``auto`` choosing the shading too: Gouraud's and per-pixel's ``auto`` tessellations, timed; the faster wins.

    Returns ``(method, args, explanation, measurements)``; ``measurements``
    maps each method to (ms per frame, its :func:`choose_tessellation` list).
    On a renderer where per-fragment lighting is cheap next to more vertices
    (every GPU, and llvmpipe for a highlight that needs many slices), this is
    per-pixel shading at a moderate tessellation.  :func:`choose_setting_steps` run to its end.
    """
    return finish(choose_setting_steps(scene, object_index, threshold, size, offscreen, levels))


def choose_setting_steps(scene: Scene, object_index: int, threshold: float = 2 / 255, size=None, offscreen=None,
                         levels=AUTO_LEVELS):
    """:func:`choose_setting` in steps, for a window that must not freeze: a generator that yields a
    :class:`Step` after each band of the ground truth (cast once, for both shadings), after each
    level measured and after each shading's timing (:func:`frame_ms`, whole: its frames back to back),
    and returns what :func:`choose_setting` returns."""
    from ..render.headless import Offscreen

    size = tuple(size or scene.size)
    own = offscreen is None
    off = offscreen or Offscreen(*size)
    try:
        res = {}
        truth = None
        if scene.objects[object_index].shape in CURVED:
            truth = yield from alone_truth_steps(scene, object_index, size)
        for method in ("smooth", "per-pixel"):
            args, text, meas = yield from choose_tessellation_steps(scene, object_index, threshold, size, method,
                                                                    off, levels, truth)
            obj = dataclasses.replace(scene.objects[object_index], args=args)
            alone = with_shading(dataclasses.replace(scene, objects=(obj,)), method)
            ok = bool(meas) and meas[-1]["ok"]
            res[method] = (frame_ms(off, alone), args, text, meas, ok)
            yield Step("timing", method, meas[-1]["level"] if meas else None, 1, 1)
    finally:
        if own:
            off.release()
    return _setting(scene, object_index, res)


#: The shading values as a sentence names them (the editor's choices: "smooth" is smooth（Gouraud 着色）),
#: and capitalised, first in a sentence (before "shading": Gouraud, 逐像素).
SHADING_NAMES = {"flat": N_("flat"), "smooth": N_("smooth"), "per-pixel": N_("per-pixel")}
SHADING_FIRST = {"flat": N_("Flat"), "smooth": N_("Smooth"), "per-pixel": N_("Per-pixel")}


def _setting(scene: Scene, object_index: int, res: dict):
    """:func:`choose_setting`'s answer from each method's (ms, args, explanation, measurements, ok)."""
    good = [m for m in res if res[m][4]] or list(res)
    best = min(good, key=lambda m: res[m][0])
    other = "per-pixel" if best == "smooth" else "smooth"
    first, second = CURVED[scene.objects[object_index].shape][:2]
    oa = dict(res[other][1])
    template = (_("{Best} shading. {why} {Other} shading would need {a} {na} x {b} {nb} and draws in {ms} ms a frame; "
                  "{best} shading draws in {best_ms} ms, so auto takes it.") if res[other][4] else
                _("{Best} shading. {why} {Other} shading never got within the threshold, even at {a} {na} x {b} {nb} "
                  "and draws in {ms} ms a frame; {best} shading draws in {best_ms} ms, so auto takes it."))
    text = template.format(Best=_(SHADING_FIRST[best]), why=res[best][2], Other=_(SHADING_FIRST[other]), a=first,
                           na=oa[first], b=second, nb=oa[second], ms=f"{res[other][0]:.2f}", best=_(SHADING_NAMES[best]),
                           best_ms=f"{res[best][0]:.2f}")
    return best, res[best][1], text, {m: (v[0], v[3]) for m, v in res.items()}
