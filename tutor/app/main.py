"""The tutor's window: hello_imgui with docking, the panels, the views and the one place edits are applied."""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

from imgui_bundle import hello_imgui, imgui, immapp  # before glfw/moderngl (pitfalls.md)

from .. import i18n
from ..i18n import N_, _
from ..geometry.mesh import GeometryError
from ..scene import Light, LightModel, Material, Scene, SceneError, State, atomic_write, load_scene, save_scene
from . import commands, fit_window, fonts, glcheck, hidpi, messages, settings, style
from .panels.files import UNSAVED
from .settings import config_dir
from ..steps import SLICE_S, run_for
from .state import WHOLE_SCENE, Document, Edit, UiState, display_scene, structure_key

AUTOSAVE_DELAY = 2.0
NO_CJK_FONT = ("No CJK font found (Noto Sans CJK or WenQuanYi on Linux, Microsoft YaHei or SimHei on Windows, "
               "PingFang on macOS; on Debian: apt install fonts-wqy-microhei): the window stays in English.")


def window_label(name: str) -> str:
    """A dockable window's title in the current language; its imgui id stays the English ``name``."""
    return f"{_(name)}###{name}"


def _one_line(text: str, limit: int = 300) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[:limit] + "..."


def read_scene(path: str) -> tuple[Scene | None, list[str]]:
    """A scene file or preset read for the window: the scene, or one line per problem, each naming the file.

    The problems are worded as the CLI words them (``tutor render``, ``tutor
    import-c``): the loaders refuse a FIFO, a device or a folder without
    blocking; whatever a hostile file provokes in a loader is reported, so the
    window keeps the scene it has.  Never raises (but for a Cancel,
    :class:`tutor.scene.progress.Cancelled`, in the worker of :mod:`.loading`).
    """
    try:
        exists = os.path.exists(path)
    except (OSError, ValueError):  # a NUL in the name (the loader says so)
        exists = False
    if exists and is_c_program(path):
        return _import_c(path)  # a FIFO or a folder: import-c's own "not a regular file"
    try:
        scene = load_scene(path)
        return scene, _model_warnings(scene)
    except SceneError as e:
        return None, [_one_line(f"{path}: {p}") for p in e.problems] or [_one_line(e)]
    except GeometryError as e:  # an OBJ model of the scene: its FILE:LINE: what, as `tutor render` says it
        return None, [_one_line(e)]
    except OSError as e:
        return None, [_one_line(f"{path}: {e.strerror or e}")]
    except Exception as e:  # RecursionError, MemoryError, ...: the window says so and stays open
        return None, [_one_line(_("{path}: cannot be read ({error})").format(path=path, error=f"{type(e).__name__}: {e}"))]


def _model_warnings(scene: Scene) -> list[str]:
    """The scene's OBJ models read (and cached for the views), as `tutor render` reads them: their
    warnings, one line each; GeometryError if one cannot be read."""
    from ..geometry import model_warnings

    return [_one_line(w) for w in model_warnings(scene)]


def is_c_program(path: str) -> bool:
    return path.lower().endswith((".c", ".cpp", ".cc", ".cxx", ".c++"))  # C, and C++ (cimport.cplusplus.SUFFIXES)


def _import_c(path: str) -> tuple[Scene | None, list[str]]:
    """A C program read as `tutor import-c` reads it: the scene and its warnings, or the one line why not."""
    from ..cimport import CImportError, import_c

    try:
        result = import_c(path)
    except CImportError as e:
        return None, [_one_line(e)]
    except Exception as e:  # whatever a hostile program provokes: the window says so and stays open
        error = f"{type(e).__name__}: {e}"
        return None, [_one_line(_("{path}: cannot be read ({error})").format(path=path, error=error))]
    return result.scene, [_one_line(w) for w in result.warnings]


def gl_defaults(scene: Scene) -> Scene:
    """The scene's lighting state reset to OpenGL's defaults (objects, transforms, camera kept)."""
    import dataclasses

    lights = tuple(Light(id=L.id, enabled=L.enabled) for L in scene.lights)
    objects = tuple(dataclasses.replace(o, material=Material(), back_material=None) for o in scene.objects)
    state = State(lighting=scene.state.lighting, depth_test=scene.state.depth_test)
    return dataclasses.replace(scene, lights=lights, light_model=LightModel(), state=state, objects=objects, materials=())


class App:
    """One window on one document."""

    def __init__(self, scene: Scene, path: str | None, size: tuple[int, int] = (1280, 800),
                 config: Path | None = None, use_ini: bool = True, offer_autosave: bool = True,
                 lang: str | None = None) -> None:
        from ..render import world_camera
        from ..shaders.variants import TERMS

        self.doc = Document(scene, path)
        self.ui = UiState()
        self.ui.terms_available = TERMS
        self.cjk_font = fonts.find_cjk_font()
        self.font_report: fonts.FontReport | None = None
        self.ui.world_camera = world_camera(scene)
        self.config = config or config_dir()
        problem = settings.prepare(self.config)
        self.slot = None if problem else settings.claim_slot(self.config)
        if self.slot is None:
            self._autosave_off(problem or _("no autosave slot in {path} could be locked").format(path=self.config))
        self.autosave_path = self.slot.path if self.slot is not None else None
        from .course import Course

        self.course = self.ui.course = Course(None if problem else self.config)
        self.painter = self.target_view = self.target_key = None  # the exercise's GL side (course_view)
        self.hint_job = None  # a hint being looked for, a slice a frame (course_view.step_hint)
        self.auto_job = None  # auto under way, a slice a frame (_step_auto)
        self.fit_job = None  # Fit to truth under way, a slice a frame (tutor.app.fit_window)
        self.load_job = None  # a File > Open being read by a worker thread (tutor.app.loading)
        self.views = None
        self.ctx = None
        self.mono_font = None
        self._autosaved_changes = self.doc.changes
        self._last_change_time = 0.0
        self._seen_changes = self.doc.changes
        self._display_key = None
        self._display = scene
        self._inspect_key = None
        self.frame_hooks: list = []  # callables(app) run at the start of each frame (bench, tests)
        self.sweep = None  # the speed/accuracy measurement under way (tutor.app.measure.AccuracySweep)
        self._idling = None  # fps idling as it was before a sweep turned it off
        self.frame_count = 0
        self.empty = False  # the floor of `--frames --stats`: the same window showing nothing (show_nothing)
        self.empty_opaque = False  # and filled with hello_imgui's default window background (show_nothing)
        self.default_window_bg = None  # hello_imgui's default style's window background (ImVec4)
        self.timing: dict | None = None  # when a dict: this frame's views (glFinish-bracketed) and panels, in seconds
        self.ui.recent = self._load_recent()
        self.ui.save_path = path if path and (os.path.dirname(path) or path.endswith(".toml")) else ""
        if lang is not None:
            self.set_language(lang, remember=False)
        if offer_autosave:
            self._check_autosave()
        self.runner_params = self._runner_params(size, use_ini and self._layout_usable())

    # -- the language (View > Language, --lang, the system locale) --------------
    def set_language(self, lang: str, remember: bool = True) -> bool:
        """Switch the window's language now; ``remember`` it for the next window. Chinese needs a CJK
        font: without one the window says so in one line and stays in English."""
        lang = i18n.normalize(lang)
        if lang != i18n.ENGLISH and self.cjk_font is None:
            i18n.set_language(i18n.ENGLISH)
            self.ui.notices.append(NO_CJK_FONT)
            self.ui.status = NO_CJK_FONT
            return False
        ok = i18n.set_language(lang)
        self._inspect_key = None  # the inspector's rows are worded in the language
        self._relabel_windows()
        if remember and self.config.is_dir():
            problem = settings.write_language(self.config, i18n.language())
            if problem:
                self.ui.status = _("the language is not remembered: {problem}").format(problem=problem)
        return ok

    def _relabel_windows(self) -> None:
        """The dockable windows' titles in the current language (their ids do not change)."""
        params = getattr(self, "runner_params", None)
        if params is None:
            return
        try:
            params = hello_imgui.get_runner_params()
        except Exception:  # not running yet
            pass
        windows = params.docking_params.dockable_windows
        for w in windows:
            w.label = window_label(w.label.split("###")[-1])
        params.docking_params.dockable_windows = windows

    def _layout_usable(self) -> bool:
        """Whether hello_imgui may read and write layout.ini; if not, the default layout, and a notice."""
        if not self.config.is_dir():
            return False
        problem = settings.settings_file_problem(self.config / "layout.ini")
        if problem:
            self.ui.notices.append(_("The window layout is not read or saved: {problem}.").format(problem=_one_line(problem)))
        return not problem

    # -- the one place edits are applied ---------------------------------------
    def apply(self, edits: list[Edit], key: str | None = None) -> bool:
        if not edits:
            return True
        ok = self.doc.apply(edits, key)
        self.ui.error = self.doc.error
        return ok

    # -- files -----------------------------------------------------------------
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

    # -- autosave --------------------------------------------------------------
    def _autosave_off(self, reason: str) -> None:
        """Autosave stops; the window says why (a modal now, the status bar for as long as it lasts)."""
        self.ui.autosave_warning = _("autosave is off: {reason}").format(reason=_one_line(reason))
        self.ui.notices.append(_("Autosave is off: {reason}. The tutor runs on; save your work with File > Save.")
                               .format(reason=_one_line(reason)))
        if getattr(self, "slot", None) is not None:
            self.slot.release()
            self.slot = None
        self.autosave_path = None

    def _check_autosave(self) -> None:
        """Offer this window's autosave back; an unreadable one is reported and moved aside."""
        path = self.autosave_path
        if path is None or not os.path.lexists(path):
            return
        scene, problems = read_scene(str(path))
        if scene is None:
            try:
                where = _("it was moved to {path}").format(path=settings.move_aside(path))
            except OSError as e:
                where = _("it could not be moved aside ({error})").format(error=e.strerror or e)
            self.ui.notices.append(_("The autosave {path} could not be read and is not offered; {where}. First problem: "
                                     "{problem}").format(path=path, where=where, problem=problems[0]))
            return
        if scene != self.doc.scene:
            self.ui.autosave_offer = scene
            self.ui.popup = "Restore autosave?"

    def _autosave(self, now: float, flush: bool = False) -> None:
        """Autosave the document once it has rested AUTOSAVE_DELAY seconds (at once with ``flush``)."""
        if self.doc.changes != self._seen_changes:
            self._seen_changes = self.doc.changes
            self._last_change_time = now
        if self.autosave_path is None:
            return
        rested = flush or now - self._last_change_time >= AUTOSAVE_DELAY
        if self.doc.changes != self._autosaved_changes and rested:
            self._autosaved_changes = self.doc.changes
            try:
                if self.doc.dirty:
                    save_scene(self.doc.scene, self.autosave_path)
                elif self.autosave_path.exists():
                    self.autosave_path.unlink()
            except OSError as e:
                self._autosave_off(_("{path} cannot be written ({error})").format(path=self.autosave_path, error=e.strerror or e))

    # -- requests from panels --------------------------------------------------
    def _do_requests(self) -> None:
        from . import course_view

        reqs, self.ui.requests = self.ui.requests, []
        for cmd, *args in reqs:
            if commands.run(self, cmd, *args):
                continue
            if cmd == "open":
                self.start_open(args[0])
            elif cmd == "open_cancel":
                self.cancel_open()
            elif cmd == "save":
                self.save(args[0])
            elif cmd == "export_c":
                self.export_c(args[0])
            elif cmd == "png":
                self.save_png(args[0])
            elif cmd == "import_model":
                self.import_model(args[0])
            elif cmd == "unsaved":
                self.answer_unsaved(*args)
            elif cmd == "language":
                self.set_language(args[0])
            elif cmd == "undo":
                self.undo()
            elif cmd == "redo":
                self.undo(redo=True)
            elif cmd == "reset_defaults":
                self.apply([Edit(WHOLE_SCENE, self.doc.scene, gl_defaults(self.doc.scene))])
            elif cmd == "restore_autosave" and self.ui.autosave_offer is not None:
                self.apply([Edit(WHOLE_SCENE, self.doc.scene, self.ui.autosave_offer)])
                self.ui.autosave_offer = None
            elif cmd == "discard_autosave":
                self.ui.autosave_offer = None
                try:
                    if self.autosave_path is not None:
                        self.autosave_path.unlink()
                except OSError:
                    pass
            elif cmd == "frame_world":
                from ..render import world_camera

                self.ui.world_camera = world_camera(self.doc.scene)
            elif cmd == "measure":
                self.start_measure()
            elif cmd == "measure_stop" and self.sweep is not None:
                self.sweep.cancel()
            elif cmd == "auto_tessellation":
                self.auto_tessellation(args[0])
            elif cmd == "fit_scene":
                fit_window.start(self)
            elif cmd in course_view.COMMANDS:
                course_view.do(self, cmd, *args)
            elif cmd == "pick":
                from .picking import pick

                self.ui.pick = pick(self.display_scene(), args[0], args[1])
                if self.ui.pick is None:
                    self.ui.status = _("no object there")

    # -- GL work beside the views: the speed/accuracy sweep, auto --------------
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

    # -- per frame -------------------------------------------------------------
    def display_scene(self) -> Scene:
        key = (self.doc.scene, self.ui.spin, self.ui.zoom)
        if self._display_key is None or self._display_key[0] is not key[0] or self._display_key[1:] != key[1:]:
            self._display = display_scene(*key)
            self._display_key = key
        return self._display

    def _inspect(self, scene: Scene):
        p = self.ui.pick
        if p is None:
            self.ui.inspection = None
            return None
        key = (scene, p)
        if self._inspect_key is not None and self._inspect_key[0] is scene and self._inspect_key[1] is p:
            return self.ui.inspection
        from .picking import breakdown
        from .view_targets import arrow_lines

        try:
            if p.object_index >= len(scene.objects):
                raise IndexError
            shading, terms, rows, total = breakdown(scene, p)
            cam = self.ui.world_camera
            scale = (cam.distance / 6.0) if cam is not None else 0.5
            self.ui.inspection = {"rows": rows, "total": total, "shading": shading,
                                  "arrows": arrow_lines(scene, p, shading, scale)}
        except (IndexError, ValueError):
            self.ui.pick = None
            self.ui.inspection = None
        self._inspect_key = key
        return self.ui.inspection

    def _pre_new_frame(self) -> None:
        self.frame_count += 1
        for hook in list(self.frame_hooks):
            hook(self)
        from . import course_view

        self._do_requests()
        course_view.step_hint(self)  # a slice of the hint's search, if one is under way
        self._step_auto()  # a slice of auto's measuring, if it is under way
        fit_window.step(self)  # a slice of Fit to truth, if it is under way
        self._step_open()  # a file being read by the worker, if one is
        # frames keep coming while work goes on a slice a frame (or in the worker), input or none
        self._set_idling(self.sweep is None and self.auto_job is None and self.hint_job is None
                         and self.load_job is None and self.fit_job is None)
        self.ui.doc_path = self.doc.path
        self._autosave(time.monotonic())
        if self.views is None:
            return
        if self.empty:
            return
        scene = self.display_scene()
        ins = self._inspect(scene)
        arrows = ins["arrows"] if ins else None
        timing = self.timing
        if timing is not None:
            self.ctx.finish()
            t0 = time.perf_counter()
        self.ui.textures = self.views.update(scene, self.view_pixels(), self.ui.world_camera, self.ui.term, arrows,
                                             self.ui.world_glyphs)
        if timing is not None:
            self.ctx.finish()
            timing["views"] = timing.get("views", 0.0) + time.perf_counter() - t0
        target = course_view.target_texture(self)
        if target is not None:
            self.ui.textures["target"] = target
        if self.views.last_error:
            self.ui.status = self.views.last_error
        self._step_measure()

    def view_pixels(self) -> dict[str, tuple[int, int]]:
        """Each view's size in framebuffer pixels: its pictures are rendered at this size, so a
        Retina Mac's (framebuffer twice the window) are sharp (tutor.app.hidpi)."""
        fb = imgui.get_io().display_framebuffer_scale
        return {name: hidpi.view_pixels(size, (fb.x, fb.y)) for name, size in self.ui.view_sizes.items()}

    def _post_init(self) -> None:
        import moderngl

        from .panels import help_pages
        from .view_targets import Views

        self.ctx = moderngl.create_context()
        self.views = Views(self.ctx)
        self.ui.about = help_pages.about(self.ctx.info, self.config)

    def _before_exit(self) -> None:
        self._autosave(time.monotonic(), flush=True)  # a pending autosave is written now
        self.cancel_open(quiet=True)
        if self.sweep is not None:
            self.sweep.cancel()
            self.sweep = None
        if self.auto_job is not None:
            self._end_auto()  # its framebuffer released while the context is there
        fit_window.end(self)
        if self.views is not None:
            from . import course_view

            course_view.release(self)
            self.views.release()
            self.views = None
        if self.slot is not None:
            self.slot.release()

    def _load_fonts(self) -> None:
        hello_imgui.imgui_default_settings.load_default_font_with_font_awesome_icons()
        # the CJK glyphs merge into the default font, at its size (before the mono font is loaded)
        loaded = imgui.get_io().fonts.fonts
        self.font_report = fonts.load_cjk(loaded[len(loaded) - 1].legacy_size if len(loaded) else 15.0, self.cjk_font)
        if self.font_report.path is None and self.cjk_font is not None:  # the file would not load
            self.cjk_font = None
            if i18n.language() != i18n.ENGLISH:
                self.set_language(i18n.ENGLISH, remember=False)
                self.ui.notices.append(self.font_report.error)
        try:
            self.mono_font = hello_imgui.load_font("fonts/Inconsolata-Medium.ttf", fonts.CODE_SIZE)
        except Exception:
            self.mono_font = None
        else:  # the code font draws Chinese too (its tooltips, a comment): the CJK glyphs merged at its size
            if self.cjk_font is not None:
                fonts.load_cjk(fonts.CODE_SIZE, self.cjk_font)

    def _shortcuts(self) -> None:
        io = imgui.get_io()
        if io.want_text_input:
            return
        if io.key_ctrl and imgui.is_key_pressed(imgui.Key.z, False):
            self.undo(redo=io.key_shift)
        elif io.key_ctrl and imgui.is_key_pressed(imgui.Key.y, False):
            self.undo(redo=True)
        elif io.key_ctrl and imgui.is_key_pressed(imgui.Key.s, False):
            self.save(None)
        elif io.key_ctrl and imgui.is_key_pressed(imgui.Key.o, False):
            self.ui.popup = "Open scene"

    def show_nothing(self, on: bool, opaque: bool = False) -> None:
        """Hide (or show again) every panel, the menu bar and the status bar: the window, its
        size, backend options and style stay, and it draws only its cleared background.
        ``opaque``: also fill the window with hello_imgui's default, opaque window background, as
        the full-screen window of an empty hello_imgui app draws it (the tutor's own backgrounds
        docked in the main dock space fill no background, the window cleared to its color instead)."""
        self.empty = on
        self.empty_opaque = on and opaque
        rp = hello_imgui.get_runner_params()
        for w in rp.docking_params.dockable_windows:
            w.is_visible = not on
        rp.imgui_window_params.show_menu_bar = not on
        rp.imgui_window_params.show_status_bar = not on

    def _timed(self, fn):
        """``fn``, its time added to ``timing["panels"]`` while :attr:`timing` is set."""
        def call(*args):
            if self.timing is None:
                return fn(*args)
            t0 = time.perf_counter()
            try:
                return fn(*args)
            finally:
                self.timing["panels"] = self.timing.get("panels", 0.0) + time.perf_counter() - t0
        return call

    def _show_gui(self) -> None:
        from .panels import files, help_pages

        if self.empty:
            if self.empty_opaque and self.default_window_bg is not None:
                size = imgui.get_io().display_size
                imgui.get_background_draw_list().add_rect_filled(
                    imgui.ImVec2(0, 0), size, imgui.get_color_u32(self.default_window_bg))
            return
        style.update_docked_backgrounds(style.current_runner_params(self.runner_params))
        self._shortcuts()
        commands.handle_keys(self)
        self.apply(files.dialogs(self.doc.scene, self.ui))
        self.apply(help_pages.show(self.doc.scene, self.ui))
        commands.dialogs(self)
        if not imgui.is_any_item_active():
            self.doc.history.seal()  # a drag ended: the next edit is a new undo step
            self.ui.active_field = None

    def _panel(self, fn):
        def gui():
            self.ui.active_field = None
            edits = fn(self.doc.scene, self.ui)
            self.apply(edits, key=self.ui.active_field)
        return self._timed(gui)

    def _menus(self) -> None:
        from .panels import files, help_pages, view_menu

        files.menus(self.doc.scene, self.ui, self.doc.history.can_undo(), self.doc.history.can_redo())
        view_menu.show(self.ui, style.current_runner_params(self.runner_params))
        help_pages.menu(self.ui)

    def _status(self) -> None:
        from .panels import view_menu

        name = self.doc.path or _("(untitled)")
        imgui.text(f"{name}{' *' if self.doc.dirty else ''}   {_(self.doc.scene.title)}")
        if self.doc.scene.notes and imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
            imgui.begin_tooltip()  # the scene's notes: what it teaches
            imgui.push_text_wrap_pos(imgui.get_font_size() * 36)
            imgui.text_unformatted(_(self.doc.scene.notes))
            imgui.pop_text_wrap_pos()
            imgui.end_tooltip()
        if self.ui.status:
            imgui.same_line()
            imgui.text_colored(imgui.ImVec4(0.7, 0.8, 1.0, 1.0), "   " + messages.error(self.ui.status))
        if self.ui.autosave_warning:
            imgui.same_line()
            imgui.text_colored(imgui.ImVec4(1.0, 0.7, 0.2, 1.0), "   " + self.ui.autosave_warning)
        view_menu.status_fps(self.ui, style.current_runner_params(self.runner_params))

    def _runner_params(self, size, use_ini: bool) -> hello_imgui.RunnerParams:
        from . import layout
        from .panels import chart, code, editors, inspector, lessons, views as view_panels

        rp = hello_imgui.RunnerParams()
        rp.app_window_params.window_title = _("OpenGL Lighting Tutor")
        rp.app_window_params.window_geometry.size = size
        rp.app_window_params.restore_previous_geometry = False
        rp.imgui_window_params.default_imgui_window_type = hello_imgui.DefaultImGuiWindowType.provide_full_screen_dock_space
        rp.imgui_window_params.enable_viewports = False
        rp.imgui_window_params.show_menu_bar = True
        rp.imgui_window_params.show_menu_app = False
        rp.imgui_window_params.show_menu_view = False  # hello_imgui's View menu and status-bar items are
        rp.imgui_window_params.show_status_bar = True  # English only: the tutor draws its own (panels/view_menu.py)
        rp.imgui_window_params.show_status_fps = False
        rp.imgui_window_params.remember_status_bar_settings = False
        rp.imgui_window_params.remember_theme = False
        rp.fps_idling.fps_idle = 1.0  # idle (no input for a few seconds): one frame a second
        # hello_imgui asks for an 8x multisampled window by default. The UI is
        # axis-aligned text and rectangles (imgui anti-aliases its own edges) and
        # the 3D views render into their own textures, so multisampling the
        # window buys nothing visible; on llvmpipe it multiplied every pixel the
        # UI fills: 21 -> 8 ms an idle frame, 27 -> 14 ms a drag, at 1280 x 800.
        gl_options = hello_imgui.OpenGlOptions()
        gl_options.anti_aliasing_samples = 0
        glcheck.apply(glcheck.context_request(), gl_options)  # macOS: 4.1 core, forward-compatible
        rp.renderer_backend_options.open_gl_options = gl_options
        if use_ini:
            rp.ini_folder_type = hello_imgui.IniFolderType.absolute_path
            rp.ini_filename = str(self.config / "layout.ini")
        else:
            rp.ini_disable = True
        cb = rp.callbacks
        cb.post_init = self._post_init
        cb.before_exit = self._before_exit
        cb.pre_new_frame = self._pre_new_frame
        cb.show_gui = self._timed(self._show_gui)
        cb.show_menus = self._timed(self._menus)
        cb.show_status = self._timed(self._status)
        cb.load_additional_fonts = self._load_fonts
        default_style = cb.setup_imgui_style

        def setup_style() -> None:  # opaque backgrounds; the docked panels' fill left to the clear (style.py)
            self.default_window_bg = style.setup(default_style, rp)

        cb.setup_imgui_style = setup_style

        def code_panel(scene, ui):
            return code.show(scene, ui, self.mono_font)

        windows = [
            hello_imgui.DockableWindow(window_label(N_("Screen-space view")), "LeftSpace", self._panel(view_panels.screen)),
            hello_imgui.DockableWindow(window_label(N_("World-space view")), "WorldSpace", self._panel(view_panels.world)),
            hello_imgui.DockableWindow(window_label(N_("Command manipulation")), "MainDockSpace", self._panel(code_panel)),
            hello_imgui.DockableWindow(window_label(N_("Editors")), "RightSpace", self._panel(editors.show)),
            hello_imgui.DockableWindow(window_label(N_("Why this color")), "InspectorSpace", self._panel(inspector.show)),
            hello_imgui.DockableWindow(window_label(N_("Lessons")), "LessonSpace", self._panel(lessons.show)),
            # a tab behind the code (docked after it, so the code shows at start)
            hello_imgui.DockableWindow(window_label(N_("Speed vs accuracy")), "MainDockSpace", self._panel(chart.show)),
        ]
        for w in windows:
            w.can_be_closed = False
        rp.docking_params.docking_splits = layout.docking_splits(size[0], self.doc.scene)
        rp.docking_params.dockable_windows = windows
        rp.docking_params.layout_name = layout.NAME
        # hello_imgui's default (PassthruCentralNode) has DockSpace() fill the window background over the
        # whole dock space under the panels: a full-window fill, now that the background is opaque (style.py)
        rp.docking_params.main_dock_space_node_flags = imgui.DockNodeFlags_.none
        return rp

    def add_ons(self) -> immapp.AddOnsParams:
        return immapp.AddOnsParams(with_implot=True)

    def run(self) -> None:
        immapp.run(self.runner_params, self.add_ons())


def no_display_message(argv: list[str] | None = None, platform: str | None = None,
                       environ: dict | None = None) -> str | None:
    """The one line saying there is no display, with a command that works as typed: this very
    Python (``tutor`` itself may not be on PATH) under xvfb-run, with the same arguments.
    Only where X11/Wayland is the display (``platform``: ``sys.platform``); None elsewhere."""
    platform = sys.platform if platform is None else platform
    env = os.environ if environ is None else environ
    if not platform.startswith(glcheck.X11_PLATFORMS) or env.get("DISPLAY") or env.get("WAYLAND_DISPLAY"):
        return None
    import shlex

    args = sys.argv[1:] if argv is None else argv
    cmd = shlex.join(["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", sys.executable, "-m", "tutor", *args])
    return "tutor: " + _("no display found (neither DISPLAY nor WAYLAND_DISPLAY is set); render headless with "
                         "`{render}`, or run the window on a virtual display: `{window}`").format(
        render=shlex.join([sys.executable, "-m", "tutor", "render", "SCENE", "-o", "out.png"]), window=cmd)


def gl_problem() -> str | None:
    """The one line saying the driver cannot give the window's OpenGL context, or None (also when
    glfw itself cannot start: hello_imgui then says why)."""

    request = glcheck.context_request()
    result = glcheck.probe(request)
    if result is None or result.ok:
        return None
    return glcheck.too_old_line(result, request)


def window_language(lang: str | None, config: Path) -> str:
    """The window's language: ``--lang``, else the one last chosen in View > Language, else the system locale's."""
    return lang or settings.read_language(config) or i18n.system_language()


def run(scene_arg: str = "lightmaterial", frames: int | None = None, stats: bool = False,
        lang: str | None = None, lesson: int | None = None) -> int:
    """The window on ``scene_arg`` (or, with ``lesson``, at that lesson with its scene)."""
    msg = no_display_message() or gl_problem()
    if msg:
        print(msg, file=sys.stderr)
        return 2
    if lesson is not None:
        app = App(load_scene("lightmaterial"), "lightmaterial", lang=window_language(lang, config_dir()))
        app.ui.request("lesson", lesson)
        app.run()
        return 0
    scene, problems = read_scene(scene_arg)
    if scene is None:
        for p in problems:
            print(p, file=sys.stderr)
        return 1
    if frames is not None:
        from .drag_replay import run_bench

        return run_bench(scene, scene_arg, frames, stats, lang=window_language(lang, config_dir()))
    app = App(scene, scene_arg, lang=window_language(lang, config_dir()))
    app._remember(scene_arg)
    app.run()
    return 0
