"""The window's files without a window: config directory, autosave slots, Open over unsaved edits, hostile files.

``App`` is built without running it (hello_imgui's parameters need no display).
"""

from __future__ import annotations

import errno
import os
import sys
import threading
import types

import pytest

from tutor.app import settings
from tutor.app.main import UNSAVED, App, read_scene
from tutor.app.state import Document, Edit
from tutor.scene import get_path, load_scene, save_scene

SHINY = "objects[0].material.shininess"


def make(config, name="lightmaterial", **kw):
    app = App(load_scene(name), name, config=config, use_ini=False, **kw)
    return app


def edit(app, value=77.0):
    assert app.apply([Edit(SHINY, get_path(app.doc.scene, SHINY), value)])


# -- the config directory ----------------------------------------------------


def test_config_dir_comes_from_platformdirs(monkeypatch, tmp_path):
    import platformdirs

    monkeypatch.delenv("GL_TUTOR_CONFIG_DIR", raising=False)
    calls = []

    def user_config_dir(appname=None, appauthor=None, *a, **kw):
        calls.append((appname, appauthor))
        return str(tmp_path / "platform" / appname)

    monkeypatch.setattr(platformdirs, "user_config_dir", user_config_dir)
    assert settings.config_dir() == tmp_path / "platform" / "gl-lighting-tutor"
    assert calls == [("gl-lighting-tutor", False)]
    monkeypatch.setenv("GL_TUTOR_CONFIG_DIR", str(tmp_path / "mine"))
    assert settings.config_dir() == tmp_path / "mine"


def _a_file(tmp_path):
    f = tmp_path / "config"
    f.write_text("not a directory")
    return f


def _under_a_file(tmp_path):
    return _a_file(tmp_path) / "sub"


@pytest.mark.parametrize("where", [_a_file, _under_a_file])
def test_unusable_config_dir_turns_autosave_off_with_a_warning_and_the_app_runs(tmp_path, where):
    config = where(tmp_path)
    app = make(config)  # no FileExistsError / NotADirectoryError
    assert app.autosave_path is None
    assert "autosave is off" in app.ui.autosave_warning and str(config) in app.ui.autosave_warning
    assert len(app.ui.notices) == 1 and "Autosave is off" in app.ui.notices[0]
    assert "\n" not in app.ui.autosave_warning
    edit(app)
    app._autosave(0.0, flush=True)  # nothing written, nothing raised
    assert app.runner_params.ini_disable


def test_config_dir_that_cannot_be_written_warns(tmp_path, monkeypatch):
    """A read-only directory (as root chmod does not stop writes, so the write itself is refused here)."""
    config = tmp_path / "config"
    config.mkdir()

    def refuse(*a, **kw):
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    monkeypatch.setattr(settings.tempfile, "mkstemp", refuse)
    problem = settings.prepare(config)
    assert problem == f"the config directory {config} cannot be written ({os.strerror(errno.EROFS)})"
    app = make(config)
    assert app.autosave_path is None and "Read-only file system" in app.ui.autosave_warning


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="root writes into a 0555 directory")
def test_read_only_config_dir_warns(tmp_path):
    config = tmp_path / "config"
    config.mkdir()
    config.chmod(0o555)
    try:
        app = make(config)
        assert app.autosave_path is None and "cannot be written" in app.ui.autosave_warning
    finally:
        config.chmod(0o755)


def test_autosave_that_fails_later_turns_autosave_off_visibly(tmp_path, monkeypatch):
    import tutor.app.main as main

    app = make(tmp_path / "config")
    assert app.autosave_path is not None and not app.ui.notices
    edit(app)

    def full(*a, **kw):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(main, "save_scene", full)
    app._autosave(0.0, flush=True)
    assert app.autosave_path is None and "No space left" in app.ui.autosave_warning and app.ui.notices


# -- autosave: one slot a window, a broken one moved aside -----------------------


def test_each_window_has_its_own_autosave(tmp_path):
    config = tmp_path / "config"
    a, b = make(config), make(config)
    assert a.autosave_path == config / "autosave.toml"
    assert b.autosave_path == config / "autosave-2.toml"
    edit(a, 10.0)
    edit(b, 20.0)
    a._autosave(0.0, flush=True)
    b._autosave(0.0, flush=True)
    assert get_path(load_scene(str(a.autosave_path)), SHINY) == 10.0
    assert get_path(load_scene(str(b.autosave_path)), SHINY) == 20.0
    a._before_exit()  # the first window closes: its slot, and its autosave, go to the next window
    c = make(config)
    assert c.autosave_path == config / "autosave.toml"
    assert get_path(c.ui.autosave_offer, SHINY) == 10.0
    b._before_exit()
    c._before_exit()


def test_slot_lock_is_held_across_processes(tmp_path):
    import subprocess

    config = tmp_path / "config"
    config.mkdir()
    code = ("import sys; from pathlib import Path; from tutor.app import settings; "
            "s = settings.claim_slot(Path(sys.argv[1])); print(s.path.name)")
    mine = settings.claim_slot(config)
    r = subprocess.run([sys.executable, "-c", code, str(config)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert mine.path.name == "autosave.toml" and r.stdout.strip() == "autosave-2.toml"
    mine.release()


@pytest.mark.parametrize("content", [b"format = 1\n[[lights]]\nid = 0\nspot_cutoff = 120.0\n",
                                     b"\x00\xff\xfe garbage", b"x = " + b"[" * 400 + b"]" * 400 + b"\n"])
def test_broken_autosave_is_reported_and_moved_aside(tmp_path, content):
    config = tmp_path / "config"
    config.mkdir()
    (config / "autosave.toml").write_bytes(content)
    app = make(config)
    assert app.ui.autosave_offer is None
    moved = sorted(config.glob("autosave.broken-*.toml"))
    assert len(moved) == 1 and moved[0].read_bytes() == content
    assert not (config / "autosave.toml").exists()
    assert len(app.ui.notices) == 1 and str(moved[0]) in app.ui.notices[0] and "\n" not in app.ui.notices[0]
    app._before_exit()


# -- Open over unsaved edits; Open undoable --------------------------------------


def test_document_open_is_undoable_with_its_path_and_saved_state():
    s1, s2 = load_scene("lightmaterial"), load_scene("hw5")
    doc = Document(s1, "lightmaterial")
    assert doc.apply([Edit(SHINY, get_path(s1, SHINY), 40.0)])
    edited = doc.scene
    doc.open(s2, "hw5")
    assert doc.scene is s2 and doc.path == "hw5" and not doc.dirty
    assert doc.undo()
    assert doc.scene is edited and doc.path == "lightmaterial" and doc.dirty
    assert doc.redo()
    assert doc.scene is s2 and doc.path == "hw5" and not doc.dirty
    assert doc.undo() and doc.undo() and doc.scene is s1 and not doc.dirty


def test_open_over_unsaved_edits_asks_and_cancel_keeps_them(tmp_path):
    app = make(tmp_path / "config")
    edit(app)
    edited = app.doc.scene
    assert not app.open("hw5")
    assert app.doc.scene is edited and app.ui.popup == UNSAVED and app.ui.pending_open["path"] == "hw5"
    assert not app.answer_unsaved("cancel")
    assert app.doc.scene is edited and app.ui.pending_open is None


def test_discard_opens_and_ctrl_z_brings_the_edits_back(tmp_path):
    app = make(tmp_path / "config")
    edit(app)
    edited = app.doc.scene
    app.open("hw5")
    assert app.answer_unsaved("discard")
    assert app.doc.scene == load_scene("hw5") and app.doc.path == "hw5"
    assert app.undo()
    assert app.doc.scene is edited and app.doc.path == "lightmaterial" and app.doc.dirty


def test_save_then_open(tmp_path):
    app = make(tmp_path / "config")
    edit(app)
    edited = app.doc.scene
    app.open("hw5")
    target = tmp_path / "mine.toml"
    assert app.answer_unsaved("save", str(target))
    assert load_scene(str(target)) == edited and app.doc.path == "hw5"


def test_save_that_fails_asks_again(tmp_path):
    app = make(tmp_path / "config")
    edit(app)
    edited = app.doc.scene
    app.open("hw5")
    assert not app.answer_unsaved("save", str(tmp_path / "no" / "such" / "dir.toml"))
    assert app.doc.scene is edited and app.ui.popup == UNSAVED and app.ui.pending_open["path"] == "hw5"
    assert "cannot save" in app.ui.status
    assert not app.answer_unsaved("save", "")  # no file given: asked again, not a Save-as dialog
    assert app.ui.popup == UNSAVED and app.doc.scene is edited


def test_open_clean_scene_asks_nothing_and_is_undoable(tmp_path):
    app = make(tmp_path / "config")
    before = app.doc.scene
    assert app.open("hw5") and app.ui.pending_open is None
    assert app.undo() and app.doc.scene is before


# -- hostile files ------------------------------------------------------------------


def _deep(tmp_path):
    p = tmp_path / "deep.toml"
    p.write_text("format = 1\nx = " + "[" * 400 + "]" * 400 + "\n")
    return p


def _binary(tmp_path):
    p = tmp_path / "binary.toml"
    p.write_bytes(bytes(range(256)) * 8)
    return p


def _directory(tmp_path):
    p = tmp_path / "adir.toml"
    p.mkdir()
    return p


def _fifo(tmp_path):
    p = tmp_path / "fifo.toml"
    os.mkfifo(p)
    return p


def _deep_table(tmp_path):
    p = tmp_path / "deeptable.toml"
    p.write_text("format = 1\nx = " + "{a = " * 400 + "1" + "}" * 400 + "\n")
    return p


HOSTILE = [_deep, _deep_table, _binary, _directory] + ([_fifo] if hasattr(os, "mkfifo") else [])


@pytest.mark.parametrize("make_file", HOSTILE)
def test_hostile_file_shows_one_line_errors_and_keeps_the_scene(tmp_path, make_file):
    app = make(tmp_path / "config")
    edit(app)
    before = app.doc.scene
    path = str(make_file(tmp_path))
    done = []
    t = threading.Thread(target=lambda: done.append(app.open(path)), daemon=True)
    t.start()
    t.join(30)  # a FIFO with no writer must not block the window
    assert done == [False]
    assert app.doc.scene is before and app.ui.popup == "Cannot open"
    assert app.ui.file_problems and all("\n" not in p for p in app.ui.file_problems)


def test_read_scene_never_raises_on_a_bad_name():
    scene, problems = read_scene("no\x00such")
    assert scene is None and len(problems) == 1


def test_recent_files_that_are_not_a_list_of_strings_are_ignored(tmp_path):
    config = tmp_path / "config"
    config.mkdir()
    for text in ["[" * 100000 + "]" * 100000, "42", '{"a": 1}', "\xff"]:
        (config / "recent.json").write_text(text, errors="surrogateescape")
        app = make(config)
        assert app.ui.recent == []
        app._before_exit()


# -- nothing POSIX-only on the window's path -------------------------------------


class _WindowsOs(types.ModuleType):
    """The os module as the tutor's modules would see it on Windows: os.name "nt", and a directory
    cannot be opened (so it cannot be fsynced); everything else is the real os."""

    def __init__(self) -> None:
        super().__init__("os")
        self.name = "nt"
        self.opened_dirs: list = []

    def open(self, path, flags, *a, **kw):
        if os.path.isdir(path):
            self.opened_dirs.append(path)
            raise PermissionError(errno.EACCES, "a directory cannot be opened on Windows")
        return os.open(path, flags, *a, **kw)

    def __getattr__(self, name):
        return getattr(os, name)


def test_no_posix_only_call_when_on_windows(tmp_path, monkeypatch):
    """Seen as on Windows, the window's file paths open no directory (no directory fsync) and
    lock the autosave slot with msvcrt, not fcntl."""
    import tutor.scene.io as io

    fake_os = _WindowsOs()
    for module in (io, settings):
        monkeypatch.setattr(module, "os", fake_os)
    locks = []
    fake_msvcrt = types.SimpleNamespace(LK_NBLCK=2, locking=lambda fd, mode, n: locks.append((mode, n)))
    monkeypatch.setitem(sys.modules, "msvcrt", fake_msvcrt)
    monkeypatch.setitem(sys.modules, "fcntl", None)  # importing it fails, as on Windows
    app = make(tmp_path / "config")
    assert app.autosave_path == tmp_path / "config" / "autosave.toml" and locks == [(2, 1)]
    edit(app)
    app._autosave(0.0, flush=True)
    save_scene(app.doc.scene, tmp_path / "saved.toml")
    assert load_scene(str(app.autosave_path)) == app.doc.scene == load_scene(str(tmp_path / "saved.toml"))
    assert fake_os.opened_dirs == []
    app._before_exit()


@pytest.mark.parametrize("make_file", HOSTILE)
def test_tutor_open_on_a_hostile_file_says_one_line_per_problem_and_exits_1(tmp_path, make_file):
    """The file is read before any window is made: a display that is named but absent is never reached."""
    import subprocess

    path = str(make_file(tmp_path))
    env = {**os.environ, "DISPLAY": ":9999", "GL_TUTOR_CONFIG_DIR": str(tmp_path / "config")}
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    r = subprocess.run([sys.executable, "-m", "tutor", "open", path], env=env, capture_output=True, text=True,
                       timeout=60, cwd=root)
    assert r.returncode == 1, r.stderr
    lines = r.stderr.splitlines()
    assert lines and all(line.startswith(path + ": ") for line in lines), r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs mkfifo")
def test_recent_and_layout_files_that_are_fifos_are_not_read(tmp_path):
    config = tmp_path / "config"
    config.mkdir()
    os.mkfifo(config / "recent.json")
    os.mkfifo(config / "layout.ini")
    done = []
    t = threading.Thread(target=lambda: done.append(App(load_scene("light"), "light", config=config)), daemon=True)
    t.start()
    t.join(30)
    assert len(done) == 1
    app = done[0]
    assert app.ui.recent == [] and app.runner_params.ini_disable
    assert len(app.ui.notices) == 1 and "layout.ini is not a regular file" in app.ui.notices[0]
    app._before_exit()


def test_a_huge_layout_file_is_not_read(tmp_path):
    config = tmp_path / "config"
    config.mkdir()
    with open(config / "layout.ini", "wb") as f:
        f.truncate(settings.MAX_SETTINGS_BYTES + 1)
    app = App(load_scene("light"), "light", config=config)
    assert app.runner_params.ini_disable and "the limit is" in app.ui.notices[0]
    app._before_exit()
    good = App(load_scene("light"), "light", config=tmp_path / "other")
    assert not good.runner_params.ini_disable and good.runner_params.ini_filename.endswith("layout.ini")
    good._before_exit()


@pytest.mark.parametrize("body,words", [
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1e39 0 0\nf 1 2 3\n", "m.obj:4: v 1e39 is outside float32's range"),
    ("v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n", "m.obj:3: nan is not a finite number"),
    (None, "m.obj: cannot be read: is a FIFO (named pipe), not a regular file"),
])
def test_read_scene_reads_the_models_as_the_command_line_does(tmp_path, body, words):
    """File > Open refuses a scene whose OBJ model `tutor check` refuses, with the same line."""
    if body is None:
        if not hasattr(os, "mkfifo"):
            pytest.skip("no FIFOs here")
        os.mkfifo(tmp_path / "m.obj")
    else:
        (tmp_path / "m.obj").write_text(body)
    (tmp_path / "s.toml").write_text('format = 1\n[[objects]]\nshape = "obj"\npath = "m.obj"\n')
    scene, problems = read_scene(str(tmp_path / "s.toml"))
    assert scene is None and len(problems) == 1 and words in problems[0], problems
