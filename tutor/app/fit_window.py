"""The window's "Fit to truth": ``tutor fit`` on the open scene, a slice of each frame, then one undoable edit.

:func:`start` begins :func:`tutor.accuracy.fit.fit_steps` on the scene as it
is, drawn into an offscreen framebuffer of the window's context at the
scene's own size; :func:`step` (called once a frame) runs it for a slice of
the frame and keeps its progress in ``ui.fit_progress``; when it ends, the
fitted scene replaces the open one as ONE edit (``WHOLE_SCENE``), so Undo
puts the scene back whole, and ``ui.fit_note`` says what changed.  An edit
of the scene meanwhile drops the fit (it measured a scene that is gone).

No imgui here.
"""

from __future__ import annotations

import dataclasses

from ..i18n import N_, _
from ..steps import SLICE_S, run_for
from .state import WHOLE_SCENE, Edit

N_("per-object")  # tutor fit's candidate with each object's own shading (result.method, step.method)

FRAMES = 6  # frames timed per scene: the timing step is one unit (three scenes, interleaved)


@dataclasses.dataclass
class FitJob:
    steps: object  # the generator of _fit_steps
    scene: object  # the scene it fits: any edit makes it moot


def _fit_steps(scene, ctx):
    from ..accuracy.fit import fit_steps
    from ..render.headless import Offscreen

    off = Offscreen(*scene.size, ctx=ctx)
    try:
        return (yield from fit_steps(scene, scene.size, frames=FRAMES, offscreen=off))
    finally:
        off.release()


def start(app) -> None:
    """Begin the fit of the open scene (ignored, with a status line, while one runs)."""
    if app.ctx is None:
        return
    if getattr(app, "fit_job", None) is not None:
        app.ui.status = _("Fit to truth is still measuring")
        return
    scene = app.doc.scene
    app.fit_job = FitJob(_fit_steps(scene, app.ctx), scene)
    app.ui.fit_progress = (None,)
    app.ui.fit_note = None


def busy(app) -> bool:
    return getattr(app, "fit_job", None) is not None


def end(app) -> None:
    job, app.fit_job = getattr(app, "fit_job", None), None
    app.ui.fit_progress = None
    if job is not None:
        job.steps.close()  # its framebuffer is released


def step(app, budget: float = SLICE_S) -> None:
    """Go on with the fit for up to ``budget`` seconds; apply it when done."""
    job = getattr(app, "fit_job", None)
    if job is None:
        return
    if app.doc.scene is not job.scene:
        end(app)
        app.ui.status = _("the scene changed while Fit to truth measured it: click Fit to truth again")
        return
    try:
        done, value = run_for(job.steps, budget)
    except Exception as e:  # no truth for this scene, or GL refused: say why
        end(app)
        app.ui.fit_note = {"text": _("Fit to truth: {error}").format(error=e), "error": True}
        app.ui.status = app.ui.fit_note["text"]
        return
    finally:
        app.restore_gl()
    if done:
        end(app)
        _apply(app, job, value)
    elif value is not None:  # the bar never goes back (each curved object casts its own truth alone)
        shown = app.ui.fit_progress[1] if app.ui.fit_progress and len(app.ui.fit_progress) > 1 else 0.0
        app.ui.fit_progress = (value, max(shown, progress(value)[0]))


def _apply(app, job, result) -> None:
    """The fit as one undoable edit of the whole scene, and the note saying what it did."""
    tol = f"{result.tolerance:g}"
    share = f"{100 * result.share:g}"
    if not result.passed:
        text = _("Fit to truth: no shading brings the whole scene within {tol}/255 of the truth on {share}% of its "
                 "pixels; nothing changed.").format(tol=tol, share=share)
        app.ui.fit_note = {"text": text, "error": True}
        app.ui.status = text
        return
    ok = app.apply([Edit(WHOLE_SCENE, job.scene, result.scene)])
    cand = result.candidates[result.method]
    w, h = result.size
    text = _("Fit to truth: {shading} shading, {before} -> {after} triangles; {within}% of the object pixels within "
             "{tol}/255 of the ray-cast truth at {w} x {h} (at least {share}% needed); draw time before / after "
             "{ratio}x, measured side by side. Undo puts the scene back.").format(
        shading=_(result.method), before=f"{result.triangles_before:,}", after=f"{result.triangles_after:,}",
        within=f"{100 * cand.within:.1f}", tol=tol, w=w, h=h, share=share, ratio=f"{result.ratio:.2f}")
    if ok and result.scene == job.scene:
        text += " " + _("(The scene was already fitted so: nothing changed.)")
    app.ui.fit_note = {"text": text if ok else app.ui.error, "error": not ok}
    app.ui.status = _("Fit to truth: {shading} shading, {after} triangles").format(
        shading=_(result.method), after=f"{result.triangles_after:,}") if ok else app.ui.error


def progress(step) -> tuple[float, str]:
    """How far the fit is (0..1) and what it does, from its last Step (None: starting)."""
    if step is None:
        return 0.0, _("Fit to truth: starting")
    if step.stage == "truth":
        return 0.4 * step.done / max(step.total, 1), _("Fit to truth: ray-casting the exact picture, row {n} of "
                                                      "{total}").format(n=step.done, total=step.total)
    if step.stage == "level":
        return 0.4 + 0.4 * step.done / max(step.total, 1), _("Fit to truth: measuring {shading} at level {level}").format(
            shading=_(step.method), level=step.level)
    if step.stage == "cost":  # per-object: each curved object's two shadings timed alone
        return 0.8, _("Fit to truth: timing each object smooth and per pixel")
    if step.stage == "whole":
        return 0.8 + 0.15 * step.done / max(step.total, 1), _("Fit to truth: checking the whole scene, {shading}").format(
            shading=_(step.method))
    return 1.0, _("Fit to truth: timing the scene and the fit")
