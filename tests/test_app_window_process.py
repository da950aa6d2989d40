"""Runs the real-window tests (tests/window/) in their own pytest process; see conftest.py.

Without Xvfb every window test would skip and the process would report no
pass: this test skips instead, saying why.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent


@pytest.mark.skipif(shutil.which("Xvfb") is None, reason="the window tests need Xvfb (not installed)")
def test_window_tests_pass_in_their_own_process():
    env = {**os.environ, "TUTOR_WINDOW_TESTS": "1"}
    env.pop("PYOPENGL_PLATFORM", None)  # set by the EGL oracles of this process
    r = subprocess.run([sys.executable, "-m", "pytest", "-p", "no:cacheprovider", str(TESTS / "window")],
                       cwd=TESTS.parent, env=env, capture_output=True, text=True, timeout=900)
    print(r.stdout[-4000:], r.stderr[-2000:])
    assert r.returncode == 0, r.stdout[-6000:] + r.stderr[-3000:]
    assert " passed" in r.stdout and " failed" not in r.stdout
