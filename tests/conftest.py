"""Test-suite wiring.

The real-window tests (tests/window/) run in a process of their own: a GLX
window cannot be made current in a process that has already made an EGL
context (the oracles and the headless renderer use EGL), so they are
collected only when TUTOR_WINDOW_TESTS is set, which
tests/test_app_window_process.py does for its subprocess.
"""

import os
import re
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the helper modules (gl_oracle, ...)

collect_ignore_glob = [] if os.environ.get("TUTOR_WINDOW_TESTS") else ["window/*"]

#: A skip whose reason names one of these is a missing piece of the real pipeline (gcc + freeglut +
#: Mesa under Xvfb), which the project's claims rest on. Under CI=true such a skip is a failure: CI
#: installs all of them (scripts/setup.sh), so a skip there means a test silently stopped checking.
ORACLE_TOOLS = re.compile(r"\b(gcc|g\+\+|freeglut|glut|xvfb(-run)?|GL headers|headless GL|GL oracle|"
                          r"GL context|EGL|image oracle)\b", re.IGNORECASE)


def oracle_skip_is_failure(reason: str, environ=os.environ) -> bool:
    """True where CI is set and ``reason`` names a tool of the real pipeline."""
    return bool(environ.get("CI")) and bool(ORACLE_TOOLS.search(reason))


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if report.skipped and isinstance(report.longrepr, tuple):
        reason = str(report.longrepr[2])
        if oracle_skip_is_failure(reason):
            report.outcome = "failed"
            report.longrepr = f"skipped under CI=true, where the real pipeline must run: {reason}"


@pytest.fixture(scope="module")
def display():
    """An Xvfb display for a module's gcc + freeglut programs (tests/codegen_harness.py); skipped, with
    the missing tools named, where they are absent (a failure under CI=true: the hook above)."""
    import codegen_harness as harness

    missing = harness.missing_tools()
    if missing:
        pytest.skip(f"needs {', '.join(missing)}")
    with harness.Xvfb() as d:
        yield d
