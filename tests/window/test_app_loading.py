"""File > Open of a slow or a bad file in the real window under Xvfb, driven by imgui's test engine.

A slow file (a scene with a 400,000-face OBJ model) is read by a worker: the window goes on
drawing frames, shows the progress and Cancel, and Cancel leaves the open scene as it was.
A bad file shows the CLI's own words in the "Cannot open" dialog.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time

import pytest

from slow_files import slow_scene

pytestmark = pytest.mark.skipif(shutil.which("Xvfb") is None, reason="needs Xvfb")


@pytest.fixture(scope="module")
def xdisplay():
    r, w = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1600x1000x24", "-noreset", "-nolisten", "tcp"],
                            pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    num = b""
    while not num.endswith(b"\n"):
        chunk = os.read(r, 16)
        if not chunk:
            break
        num += chunk
    os.close(r)
    old = os.environ.get("DISPLAY")
    os.environ["DISPLAY"] = ":" + num.decode().strip()
    yield os.environ["DISPLAY"]
    if old is None:
        os.environ.pop("DISPLAY", None)
    else:
        os.environ["DISPLAY"] = old
    proc.terminate()
    proc.wait(10)


@pytest.fixture
def app(xdisplay, tmp_path, monkeypatch):
    from tutor.app.main import App
    from tutor.scene import load_scene

    monkeypatch.setenv("GL_TUTOR_CONFIG_DIR", str(tmp_path / "config"))
    a = App(load_scene("lightmaterial"), "lightmaterial", use_ini=False, offer_autosave=False)
    a.frame_times = []
    a.frame_hooks.append(lambda x: x.frame_times.append(time.monotonic()))
    return a


def run(app, test):
    from imgui_bundle.immapp import testing

    testing.run(test_function=test, runner_params=app.runner_params, add_ons_params=app.add_ons())


CANCEL = "//###Opening/Cancel##loading"


def test_a_slow_open_draws_on_shows_progress_and_cancel_keeps_the_scene(app, tmp_path):
    path = slow_scene(tmp_path)
    out = {}

    def test(ctx):
        ctx.yield_(3)
        out["before"] = app.doc.scene
        t0 = time.monotonic()
        app.ui.request("open", path)  # what File > Open asks for
        ctx.yield_(1)
        frames0 = app.frame_count
        for _ in range(400):
            ctx.yield_(1)
            if ctx.item_exists(CANCEL):
                break
        out["shown_after"] = time.monotonic() - t0
        out["modal"] = ctx.item_exists(CANCEL)
        out["loading"] = app.ui.loading
        ctx.yield_(10)  # the window goes on drawing while the worker reads
        out["frames"] = app.frame_count - frames0
        times = [t for t in app.frame_times if t >= t0]
        out["longest_gap"] = max(b - a for a, b in zip(times, times[1:]))
        job = app.load_job
        out["still_loading"] = job is not None and not job.done
        ctx.item_click(CANCEL)
        ctx.yield_(5)
        out["job_stopped"] = job is not None and job.wait(10) and job.cancelled
        out["after"], out["dirty"] = app.doc.scene, app.doc.dirty
        out["modal_after"] = ctx.item_exists(CANCEL)
        out["status"] = app.ui.status
        f1 = app.frame_count
        ctx.yield_(3)
        out["alive"] = app.frame_count > f1

    run(app, test)
    assert out["modal"] and out["still_loading"], out
    assert out["loading"][0] == path and out["loading"][1]  # the file and the stage it is at
    assert 0.4 <= out["shown_after"] < 10.0  # shown once the load has run half a second
    assert out["frames"] >= 10 and out["longest_gap"] < 1.0, out  # drawn on, frame after frame
    assert out["job_stopped"], "Cancel did not stop the worker"
    assert out["after"] is out["before"] and not out["dirty"]
    assert not out["modal_after"] and "cancelled" in out["status"] and out["alive"]


def test_a_bad_file_shows_the_clis_message_in_the_dialog(app, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('format = 1\n[[objects]]\nshape = "sphere"\nslices = 100000\nstacks = 100000\n')
    cli = subprocess.run([sys.executable, "-m", "tutor", "render", str(bad), "-o", str(tmp_path / "x.png")],
                         capture_output=True, text=True, timeout=120)
    assert cli.returncode == 1
    out = {}

    def test(ctx):
        ctx.yield_(3)
        out["before"] = app.doc.scene
        app.ui.request("open", str(bad))
        for _ in range(200):
            ctx.yield_(1)
            if ctx.item_exists("//###Cannot open/OK##problems"):
                break
        out["modal"] = ctx.item_exists("//###Cannot open/OK##problems")
        out["problems"] = list(app.ui.file_problems)
        out["after"] = app.doc.scene
        ctx.item_click("//###Cannot open/OK##problems")
        ctx.yield_(3)
        out["closed"] = not ctx.item_exists("//###Cannot open/OK##problems")

    run(app, test)
    assert out["modal"] and out["closed"] and out["after"] is out["before"]
    assert out["problems"] == cli.stderr.splitlines()
