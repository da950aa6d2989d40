"""File > Open off the window's thread (tutor.app.loading) and the loaders' Cancel (tutor.scene.progress).

No window: ``App`` is built without running it, and its per-frame step is called by hand.
The slow files are made here: a scene whose OBJ model has a few hundred thousand faces,
and a GLUT program whose display callback never ends.
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time

import pytest

from tutor.app.loading import LoadJob, stage_text
from tutor.app.main import App, read_scene
from tutor.scene import load_scene, progress
from tutor.scene.progress import Cancelled, Progress

from slow_files import LOOPING_C, slow_scene

def app_on(tmp_path):
    return App(load_scene("lightmaterial"), "lightmaterial", config=tmp_path / "config", use_ini=False,
               offer_autosave=False)


# -- the Progress object -------------------------------------------------------------------


def test_check_does_nothing_without_a_progress_running():
    assert progress.current() is None
    progress.check("anything", 1, 2)  # no Progress on this thread: no effect, no error


def test_check_records_the_stage_and_raises_once_cancelled():
    p = Progress()
    with progress.running(p):
        progress.check("reading x.obj", 10, 40)
        assert (p.stage, p.fraction, p.checks) == ("reading x.obj", 0.25, 1)
        progress.check("preparing x.obj")
        assert p.fraction is None  # a new stage: how far is not known yet
        p.cancel()
        with pytest.raises(Cancelled, match="cancelled while preparing x.obj"):
            progress.check()
    assert progress.current() is None


def test_a_deadline_cancels_and_says_so():
    p = Progress(deadline_s=0.0)
    time.sleep(0.01)
    with progress.running(p), pytest.raises(Cancelled, match="deadline"):
        progress.check("following the program")
    assert p.cancelled


def test_cancelled_passes_through_a_loaders_except_exception():
    assert not issubclass(Cancelled, Exception)  # so `except Exception` in a loader cannot swallow a Cancel


def test_the_stages_are_shown_in_the_windows_words():
    assert stage_text("reading the materials of a.mtl") == "reading the materials of a.mtl"
    assert stage_text("reading big model.obj") == "reading big model.obj"
    assert stage_text("something else") == "something else"


# -- Cancel stops the work -----------------------------------------------------------------


def _cancel_after(job, seconds):
    time.sleep(seconds)
    before = job.progress.checks
    t0 = time.monotonic()
    job.cancel()
    assert job.wait(10), "the worker did not stop after Cancel"
    return time.monotonic() - t0, before


def test_cancel_stops_reading_a_large_obj_model(tmp_path):
    path = slow_scene(tmp_path)
    job = LoadJob.start(path, read_scene)
    assert not job.wait(0.3), "the model read too fast to be cancelled; make it larger"
    stage = job.progress.stage
    latency, _checks = _cancel_after(job, 0.0)
    assert job.cancelled and job.result is None
    # a loaded machine may still be counting the faces (scene/budget.py) at 0.3 s: that is the same read
    assert stage.startswith(("counting the model's faces", "reading", "preparing", "checking")), stage
    assert latency < 5.0  # it stops at its next check (every 4,096 lines), not at the end of the file


def test_cancel_stops_a_c_program_that_never_ends(tmp_path):
    program = tmp_path / "loop.c"
    program.write_text(LOOPING_C)
    job = LoadJob.start(str(program), read_scene)
    # import-c's own step limit (interp.MAX_STEPS) stops it within seconds: cancel while it still runs
    assert not job.wait(0.3), "the program ended too soon to be cancelled"
    latency, checks = _cancel_after(job, 0.0)
    assert checks > 0 and job.progress.stage == "following the program"
    assert job.cancelled and job.result is None and latency < 5.0


def test_a_load_finishes_with_the_same_answer_as_read_scene(tmp_path):
    job = LoadJob.start("hw5", read_scene)
    assert job.wait(30)
    scene, problems = job.result
    assert scene == read_scene("hw5")[0] and problems == []


# -- the App: the scene stays until a load succeeds --------------------------------------------


def _frames_until(app, cond, seconds=60.0):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        app._step_open()
        if cond():
            return True
        time.sleep(0.02)
    return False


def test_a_slow_open_shows_its_progress_and_cancel_keeps_the_scene(tmp_path):
    app = app_on(tmp_path)
    before = app.doc.scene
    app.start_open(slow_scene(tmp_path))
    assert app.load_job is not None and app.doc.scene is before
    assert _frames_until(app, lambda: app.ui.loading is not None, 5.0)
    path, stage, _fraction = app.ui.loading
    assert path.endswith("grid.toml")
    job = app.load_job
    app.cancel_open()
    assert app.load_job is None and app.ui.loading is None and job.wait(10) and job.cancelled
    for _ in range(5):
        app._step_open()
    assert app.doc.scene is before and not app.doc.dirty and "cancelled" in app.ui.status
    app._before_exit()


def test_a_slow_open_that_finishes_opens_the_scene(tmp_path):
    app = app_on(tmp_path)
    path = slow_scene(tmp_path)
    app.start_open(path)
    assert _frames_until(app, lambda: app.load_job is None)
    assert app.doc.path == path and app.doc.scene.objects[0].shape == "obj"
    app._before_exit()


def test_another_open_cancels_the_one_under_way(tmp_path):
    app = app_on(tmp_path)
    app.start_open(slow_scene(tmp_path))
    first = app.load_job
    app.start_open("hw5")
    assert first.wait(10) and first.cancelled
    assert _frames_until(app, lambda: app.load_job is None) and app.doc.path == "hw5"
    app._before_exit()


def _cli_lines(*args) -> list[str]:
    r = subprocess.run([sys.executable, "-m", "tutor", *args], capture_output=True, text=True, timeout=120,
                       env={**os.environ, "PYTHONIOENCODING": "utf-8"})
    assert r.returncode == 1
    return [line for line in (r.stdout + r.stderr).splitlines() if line]


def _bad_model_scene(tmp_path) -> str:
    (tmp_path / "far.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    (tmp_path / "bad_model.toml").write_text('format = 1\n[[objects]]\nshape = "obj"\npath = "far.obj"\n')
    return str(tmp_path / "bad_model.toml")


def _bad_field_scene(tmp_path) -> str:
    (tmp_path / "bad.toml").write_text('format = 1\n[[lights]]\nid = 0\nspot_cutoff = 120.0\n')
    return str(tmp_path / "bad.toml")


def _directory(tmp_path) -> str:
    os.mkdir(tmp_path / "folder.toml")
    return str(tmp_path / "folder.toml")


@pytest.mark.parametrize("make_file, command", [(_bad_model_scene, "render"), (_bad_field_scene, "render"),
                                                (_directory, "render")])
def test_the_window_says_what_the_cli_says(tmp_path, make_file, command):
    path = make_file(tmp_path)
    app = app_on(tmp_path)
    before = app.doc.scene
    app.start_open(path)
    assert _frames_until(app, lambda: app.load_job is None)
    assert app.doc.scene is before and app.ui.popup == "Cannot open" and app.ui.file_problems
    cli = _cli_lines(command, path, "-o", str(tmp_path / "out.png"))
    for line in app.ui.file_problems:  # the same words, after the command's own prefix
        assert any(c.endswith(line) for c in cli), (line, cli)
    app._before_exit()


def test_the_window_says_what_import_c_says(tmp_path):
    program = tmp_path / "broken.c"
    program.write_text("int main(void) { return 0 }\n")
    app = app_on(tmp_path)
    app.start_open(str(program))
    assert _frames_until(app, lambda: app.load_job is None)
    assert app.ui.file_problems == _cli_lines("import-c", str(program))


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_fifo_is_refused_at_once_by_the_worker(tmp_path):
    fifo = tmp_path / "pipe.toml"
    os.mkfifo(fifo)
    app = app_on(tmp_path)
    app.start_open(str(fifo))
    assert _frames_until(app, lambda: app.load_job is None, 10.0)
    assert app.ui.file_problems == _cli_lines("render", str(fifo), "-o", str(tmp_path / "out.png"))
    assert threading.active_count() < 20
    c_fifo = tmp_path / "pipe.c"
    os.mkfifo(c_fifo)
    app.start_open(str(c_fifo))
    assert _frames_until(app, lambda: app.load_job is None, 10.0)
    assert app.ui.file_problems == _cli_lines("import-c", str(c_fifo))


