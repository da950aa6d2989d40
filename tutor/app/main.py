"""The tutor's window: hello_imgui with docking, the panels, the views and the one place edits are applied."""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

from imgui_bundle import hello_imgui, imgui, immapp  # before glfw/moderngl (pitfalls.md)

from .. import i18n
from ..i18n import N_, _
from ..scene import Scene, load_scene, save_scene
from . import commands, fit_window, fonts, glcheck, hidpi, messages, settings, style
from .documents import Files
from .gl_work import GlWork
from .panels.files import UNSAVED  # noqa: F401 (tutor.app.main.UNSAVED, as before)
from .reading import one_line as _one_line, read_scene
from .settings import config_dir
from .state import Document, Edit, UiState, display_scene

AUTOSAVE_DELAY = 2.0
NO_CJK_FONT = ("No CJK font found (Noto Sans CJK or WenQuanYi on Linux, Microsoft YaHei or SimHei on Windows, "
               "PingFang on macOS; on Debian: apt install fonts-wqy-microhei): the window stays in English.")


def window_label(name: str) -> str:
    """A dockable window's title in the current language; its imgui id stays the English ``name``."""
    return f"{_(name)}###{name}"


class App(Files, GlWork):
    """One window on one document (its files: tutor.app.documents; its measuring: tutor.app.gl_work)."""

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
        """This frame's requests, each through the one command table (tutor.app.command_table)."""
        reqs, self.ui.requests = self.ui.requests, []
        for cmd, *args in reqs:
            commands.run(self, cmd, *args)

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
