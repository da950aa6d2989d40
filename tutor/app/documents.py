"""The window's files: Open (read by a worker), Save, Export C, Import model, Save PNG, Undo across an Open,
and the recent files; methods of :class:`tutor.app.main.App` (its document ``doc`` and UI state ``ui``)."""

from __future__ import annotations

import json
import os

from ..i18n import _
from ..scene import Scene, SceneError, atomic_write, save_scene
from . import settings
from .panels.files import UNSAVED
from .reading import is_c_program, read_scene


class Files:
    """The App's file commands (a part of :class:`tutor.app.main.App`)."""

    def _load_recent(self) -> list[str]:
        text = settings.read_settings_text(self.config / "recent.json")
        try:
            data = json.loads(text) if text is not None else []
        except Exception:  # not JSON, nested too deep: no recent files
            return []
        return [p for p in data if isinstance(p, str)][:10] if isinstance(data, list) else []

    def _remember(self, path: str) -> None:
        if not (os.path.exists(path)):
            return
        path = os.path.abspath(path)
        self.ui.recent = [path] + [p for p in self.ui.recent if p != path][:9]
        try:
            atomic_write(self.config / "recent.json", json.dumps(self.ui.recent).encode("utf-8"))
        except OSError:
            pass

    def open(self, path: str) -> bool:
        """Open a file or preset: a bad one shows its problems and changes nothing; over unsaved edits, ask first."""
        return self._opened(path, *read_scene(path))

    def start_open(self, path: str) -> None:
        """File > Open: ``path`` read by a worker (:mod:`.loading`) while the window draws; a quick
        one opens now, a slow one shows its progress and Cancel.  Another Open cancels this one."""
        from .loading import QUICK_S, LoadJob

        self.cancel_open(quiet=True)
        job = LoadJob.start(path, read_scene)
        if job.wait(QUICK_S):
            self._end_open(job)
        else:
            self.load_job = job

    def cancel_open(self, quiet: bool = False) -> None:
        """Stop the Open under way (its worker stops at its next check); the scene stays as it is."""
        job, self.load_job = self.load_job, None
        self.ui.loading = None
        if job is not None:
            job.cancel()
            if not quiet:
                self.ui.status = _("open of {path} cancelled; the scene is unchanged").format(path=job.path)

    def _step_open(self) -> None:
        """Once a frame: the Open under way, shown (after a moment) or, once done, opened or refused."""
        job = self.load_job
        if job is None:
            return
        if job.done:
            self.load_job = None
            self.ui.loading = None
            self._end_open(job)
        else:
            self.ui.loading = job.shown()

    def _end_open(self, job) -> None:
        if job.cancelled or job.result is None:
            self.ui.status = _("open of {path} cancelled; the scene is unchanged").format(path=job.path)
            return
        self._opened(job.path, *job.result)

    def _opened(self, path: str, scene: Scene | None, problems: list[str]) -> bool:
        if scene is None:
            self.ui.file_problems = problems
            self.ui.popup = "Cannot open"
            return False
        self.ui.notices += problems  # an imported C program's warnings
        if self.doc.dirty:
            has_file = bool(self.doc.path) and os.path.isfile(self.doc.path)
            self.ui.pending_open = {"path": path, "scene": scene, "save_to": self.doc.path if has_file else ""}
            self.ui.popup = UNSAVED
            return False
        return self.open_scene(scene, path)

    def answer_unsaved(self, choice: str, save_path: str | None = None) -> bool:
        """The answer to :data:`UNSAVED`: "save" (to ``save_path`` or the open file), "discard" or "cancel"."""
        pending, self.ui.pending_open = self.ui.pending_open, None
        if pending is None or choice == "cancel":
            self.ui.status = _("open cancelled; the scene is unchanged")
            return False
        if choice == "save" and not self.save(save_path or pending["save_to"] or None, ask=False):
            self.ui.pending_open = pending  # not saved: ask again
            self.ui.popup = UNSAVED
            return False
        return self.open_scene(pending["scene"], pending["path"])

    def open_scene(self, scene: Scene, path: str) -> bool:
        # an imported C program is never the file Save writes: Save asks, offering PROGRAM.toml
        self.doc.open(scene, None if is_c_program(path) else path)
        self._autosaved_changes = self.doc.changes
        self._new_scene_view()
        self.ui.status = _("opened {path}").format(path=path)
        self.ui.save_path = path[:-2] + ".toml" if is_c_program(path) else (path if os.path.exists(path) else "")
        self._remember(path)
        return True

    def _new_scene_view(self) -> None:
        """Views, pick and notes reset for a scene that was opened (or an Open undone)."""
        from ..render import world_camera

        self.ui.pick = None
        self.ui.auto_note = None
        self.ui.light_drag = None
        self.ui.reset_view()
        self.ui.world_camera = world_camera(self.doc.scene)
        if self.views is not None:
            self.views.forget_unused(self.doc.scene)

    def undo(self, redo: bool = False) -> bool:
        """Undo (or redo) one step; an Open undone brings back the previous scene and its file."""
        path = self.doc.path
        ok = self.doc.redo() if redo else self.doc.undo()
        if ok and self.doc.path != path:
            self._new_scene_view()
            self.ui.status = _("back to {path}").format(path=self.doc.path or _("(untitled)"))
        return ok

    def save(self, path: str | None, ask: bool = True) -> bool:
        """Save to ``path`` or the open file; with neither, ask for a file (``ask``) or say one is needed."""
        path = path or (self.doc.path if self.doc.path and os.path.isfile(self.doc.path) else None)
        if not path:
            if ask:
                self.ui.popup = "Save scene as"
            else:
                self.ui.status = _("cannot save: give a file to save to")
            return False
        try:
            save_scene(self.doc.scene, path)
        except (OSError, SceneError) as e:
            self.ui.status = _("cannot save {path}: {error}").format(path=os.path.abspath(path), error=e)
            return False
        self.doc.path = path
        self.doc.saved_scene = self.doc.scene
        self.ui.status = _("saved {path}").format(path=os.path.abspath(path))
        self._remember(path)
        return True

    def export_c(self, path: str) -> None:
        from ..codegen import ExportError, program_text
        from ..geometry import GeometryError

        try:
            atomic_write(path, program_text(self.doc.scene).encode("utf-8"))
            self.ui.status = _("wrote {path}").format(path=os.path.abspath(path))
        except OSError as e:
            self.ui.status = _("cannot write {path}: {error}").format(path=os.path.abspath(path), error=e.strerror or e)
        except (GeometryError, ExportError) as e:  # a model that can no longer be read, or too large a one
            self.ui.status = _("not exported: {error}").format(error=e)

    def import_model(self, path: str) -> bool:
        """File > Import model: the .obj at ``path`` as the selected object (undoable); a file
        that cannot be read is a notice and the scene stays."""
        from ..geometry import GeometryError
        from .models import use_model

        try:
            edit, warnings = use_model(self.doc.scene, self.ui.selected_object, path)
        except GeometryError as e:
            self.ui.notices.append(_("The model was not imported: {error}").format(error=e))
            return False
        if not self.apply([edit]):
            return False
        self.ui.status = _("imported {path}").format(path=path) + "".join(
            _("; warning: {warning}").format(warning=w) for w in warnings)
        return True

    def save_png(self, path: str) -> None:
        from ..render.headless import save_png

        if self.views is None or "screen" not in self.views.targets:
            self.ui.status = _("no screen view yet")
            return
        try:
            save_png(self.views.targets["screen"].read(), path)
            self.ui.status = _("wrote {path}").format(path=os.path.abspath(path))
        except OSError as e:
            self.ui.status = _("cannot write {path}: {error}").format(path=os.path.abspath(path), error=e.strerror or e)
