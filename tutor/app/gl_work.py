"""GL work beside the views, a slice a frame: the speed/accuracy sweep and ``auto`` tessellation; methods of
:class:`tutor.app.main.App` (its document ``doc``, UI state ``ui`` and moderngl context ``ctx``)."""

from __future__ import annotations

from imgui_bundle import hello_imgui

from ..i18n import _
from ..steps import SLICE_S, run_for
from .state import Edit, structure_key


class GlWork:
    """The App's measuring: the sweep and ``auto`` (a part of :class:`tutor.app.main.App`)."""

    def start_measure(self, size=None, levels=None, frames=None) -> None:
        """Start measuring the current scene (one setting a frame, see :mod:`tutor.app.measure`)."""
        from . import measure

        if self.sweep is not None:
            self.sweep.cancel()
        self.sweep = measure.AccuracySweep(self.doc.scene, self.ui.accuracy, self.ctx, size or measure.SIZE,
                                           levels or measure.LEVELS, frames or measure.FRAMES)

    def _set_idling(self, on: bool) -> None:
        """hello_imgui's idling (one frame a second after a few idle seconds) off while work runs a
        slice a frame (the sweep, auto, a hint), as the user had it otherwise; set once a frame."""
        try:
            fps = hello_imgui.get_runner_params().fps_idling
        except Exception:  # no runner yet
            fps = self.runner_params.fps_idling
        if not on:
            if self._idling is None:
                self._idling = fps.enable_idling
            fps.enable_idling = False
        elif self._idling is not None:
            fps.enable_idling = self._idling
            self._idling = None

    def _step_measure(self) -> None:
        sweep = self.sweep
        if sweep is None or self.ctx is None:
            return
        try:
            more = sweep.step()
        finally:
            self.restore_gl()
        if not more:
            self.sweep = None
            acc = self.ui.accuracy
            self.ui.status = acc.error or _("measured {n} settings and the current one").format(n=len(acc.rows))

    def restore_gl(self) -> None:
        import moderngl

        self.ctx.screen.use()
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)

    def auto_tessellation(self, index: int) -> None:
        """Start ``auto`` for ``objects[index]``: measured a slice of each frame (:meth:`_step_auto`),
        then applied as one undoable edit with the note saying what it chose and why.  While one runs,
        another request is ignored (the status says so; the panel's buttons are disabled)."""
        from ..accuracy.tessellation import CURVED
        from .measure import AutoJob, auto_steps

        scene = self.doc.scene
        if self.ctx is None or not 0 <= index < len(scene.objects) or scene.objects[index].shape not in CURVED:
            return
        if self.auto_job is not None:
            self.ui.status = _("auto is still measuring objects[{index}]").format(index=self.auto_job.index)
            return
        self.auto_job = AutoJob(auto_steps(scene, index, self.ctx), scene, index)
        self.ui.auto_progress = (index, None)

    def _step_auto(self, budget: float = SLICE_S) -> None:
        """Go on with ``auto`` for up to ``budget`` seconds (each unit whole); apply it when done.  An edit
        of the scene meanwhile (or another scene opened) drops it: it measured a scene that is gone."""
        job = self.auto_job
        if job is None:
            return
        if self.doc.scene is not job.scene:
            self._end_auto()
            self.ui.status = _("the scene changed while auto measured objects[{index}]: click auto again").format(
                index=job.index)
            return
        try:
            done, value = run_for(job.steps, budget)
        except Exception as e:  # the ground truth or GL refused: say why
            self._end_auto()
            text = _("auto: {error}").format(error=e)
            self.ui.auto_note = {"index": job.index, "structure": structure_key(job.scene), "text": text, "error": True}
            self.ui.status = text
            return
        finally:
            self.restore_gl()
        if done:
            self._end_auto()
            self._apply_auto(job, *value)
        elif value is not None:
            self.ui.auto_progress = (job.index, value)

    def _end_auto(self) -> None:
        job, self.auto_job = self.auto_job, None
        self.ui.auto_progress = None
        job.steps.close()  # its offscreen framebuffer is released

    def _apply_auto(self, job, new, state, text: str) -> None:
        """``auto``'s choice for ``objects[job.index]`` as one undoable edit, the note and the status line."""
        from ..accuracy.tessellation import CURVED

        index, scene = job.index, job.scene
        obj = scene.objects[index]
        edits = [Edit(f"objects[{index}]", obj, new)]
        if state != scene.state:
            edits.append(Edit("state", scene.state, state))
        ok = self.apply(edits)
        if ok and new == obj and state == scene.state:
            text += " " + _("(The object was already tessellated and shaded so: nothing changed.)")
        self.ui.auto_note = {"index": index, "structure": structure_key(self.doc.scene), "error": not ok,
                             "text": text if ok else _("auto chose {args}, but {error}").format(args=dict(new.args), error=self.ui.error)}
        shading = state.shading
        chosen = ", ".join([_(shading)] + [f"{k} {v}" for k, v in new.args if k in CURVED[obj.shape]])
        self.ui.status = _("auto: {chosen}").format(chosen=chosen) if ok else self.ui.error
