"""Under CI=true a test that needs the real pipeline (gcc, freeglut, Mesa, Xvfb) fails where it would
skip (tests/conftest.py's hook): CI installs all of it, so a skip there would hide a check that stopped
running. Checked by running pytest on a small file with this suite's conftest."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

CONFTEST = Path(__file__).resolve().parent / "conftest.py"

CASES = '''
import pytest
def test_needs_gcc():
    pytest.skip("missing gcc, Xvfb")
@pytest.mark.skipif(True, reason="needs freeglut for the oracle")
def test_needs_freeglut():
    pass
def test_root_only():
    pytest.skip("root reads any file")
'''


def _run(tmp_path, ci: bool) -> str:
    shutil.copy(CONFTEST, tmp_path / "conftest.py")
    (tmp_path / "test_cases.py").write_text(CASES)
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    if ci:
        env["CI"] = "true"
    r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-rA", "-p", "no:cacheprovider", str(tmp_path)],
                       cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
    return r.stdout


def test_under_ci_a_skip_for_a_pipeline_tool_fails(tmp_path):
    out = _run(tmp_path, ci=True)
    assert "FAILED test_cases.py::test_needs_gcc" in out, out
    assert "ERROR test_cases.py::test_needs_freeglut" in out, out
    assert "SKIPPED" in out and "root reads any file" in out, out  # other skips stay skips


def test_outside_ci_they_skip(tmp_path):
    out = _run(tmp_path, ci=False)
    assert "3 skipped" in out, out
