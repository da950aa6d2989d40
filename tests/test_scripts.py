"""scripts/run.sh, test.sh and setup.sh on a copy of the repository whose .venv holds stand-ins
that log how they were called: arguments keep meaning the caller's folder, and setup runs pip
only when the package's files changed."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
STAND_IN = '#!/bin/sh\necho "$(basename "$0") $* in $(pwd)" >> "$(dirname "$0")/../calls"\n'


def _system_ready() -> bool:
    """Whether setup.sh would find every system package (else it would run apt-get)."""
    libs = subprocess.run(["ldconfig", "-p"], capture_output=True, text=True).stdout if shutil.which("ldconfig") else ""
    return (all(shutil.which(t) for t in ("Xvfb", "gcc", "sha1sum"))
            and os.path.isfile("/usr/include/GL/freeglut.h") and os.path.isfile("/usr/include/GL/glu.h")
            and "libEGL_mesa.so" in libs and "libGLX_mesa.so" in libs)


pytestmark = pytest.mark.skipif(not _system_ready(), reason="setup.sh would install system packages here")


@pytest.fixture
def repo(tmp_path):
    copy = tmp_path / "repo"
    for name in ("scripts", "tutor", "presets"):
        shutil.copytree(ROOT / name, copy / name, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "pyproject.toml", copy)
    venv = copy / ".venv" / "bin"
    venv.mkdir(parents=True)
    for tool in ("python", "tutor"):
        (venv / tool).write_text(STAND_IN)
        (venv / tool).chmod(0o755)
    (tmp_path / "elsewhere").mkdir()
    return copy


def _run(repo: Path, script: str, *args: str) -> list[str]:
    calls = repo / ".venv" / "calls"
    calls.unlink(missing_ok=True)
    r = subprocess.run(["bash", str(repo / "scripts" / script), *args], cwd=repo.parent / "elsewhere",
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return calls.read_text().splitlines()


def test_run_sh_keeps_the_callers_folder_and_pip_runs_only_after_a_change(repo):
    elsewhere = repo.parent / "elsewhere"
    pip = f"python -m pip install -q --disable-pip-version-check .[test] in {repo}"
    assert _run(repo, "run.sh", "check", "mine.toml") == [pip, f"tutor check mine.toml in {elsewhere}"]
    assert _run(repo, "run.sh", "render", "hw5", "-o", "x.png") == [f"tutor render hw5 -o x.png in {elsewhere}"]
    (repo / "tutor" / "cli.py").write_text((repo / "tutor" / "cli.py").read_text() + "\n# edited\n")
    assert _run(repo, "run.sh") == [pip, f"tutor  in {elsewhere}"]
    (repo / "presets" / "scenes" / "light.toml").unlink()
    assert _run(repo, "run.sh")[0] == pip


def test_test_sh_runs_in_the_repository_with_the_callers_paths_made_absolute(repo):
    elsewhere = repo.parent / "elsewhere"
    (elsewhere / "t").mkdir()
    (elsewhere / "t" / "test_a.py").write_text("")
    _run(repo, "test.sh")  # the first setup runs pip
    assert _run(repo, "test.sh") == [f"python -m pytest in {repo}"]
    assert _run(repo, "test.sh", "t/test_a.py::test_x", "-k", "fuzz", "--durations=20") == [
        f"python -m pytest {elsewhere}/t/test_a.py::test_x -k fuzz --durations=20 in {repo}"]
