"""scripts/floors.txt is pyproject.toml's floors pinned, for CI's floor job (scripts/test_floors.sh)."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_floors_txt_is_pyprojects_floors():
    r = subprocess.run([sys.executable, "scripts/floors.py", "--check"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    pins = [line for line in (ROOT / "scripts" / "floors.txt").read_text(encoding="utf-8").splitlines()
            if line and not line.startswith("#")]
    import tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    declared = project["dependencies"] + project["optional-dependencies"]["test"]
    assert "imgui-bundle==1.92.700" in pins and all("==" in p for p in pins) and len(pins) == len(declared)


def test_the_floor_job_installs_floors_txt_and_ci_runs_it():
    job = (ROOT / "scripts" / "test_floors.sh").read_text(encoding="utf-8")
    assert "-r scripts/floors.txt" in job and "--only-binary=:all:" in job and ".venv-floors" in job
    assert "bash scripts/test_floors.sh" in (ROOT / ".ci" / "run").read_text(encoding="utf-8")
