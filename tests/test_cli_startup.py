"""What `tutor` loads before it does anything (issue 22's start-up): building the parser loads no scene
code, numpy or GL, and `tutor import-c` loads no GL, window or picture library.

Each command runs in a fresh interpreter that prints which of the watched modules it ended with.
These are module checks, not timed asserts (``python -m tutor bench import`` prints the times).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PROGRAM = ROOT / "tests" / "c_corpus" / "redbook_material.c"

WATCHED = ("numpy", "moderngl", "glcontext", "imgui_bundle", "glfw", "PIL", "OpenGL", "pycparser", "tomllib",
           "tomli_w", "tutor.scene", "tutor.geometry", "tutor.render", "tutor.app", "tutor.cimport")

#: Runs tutor's main with argv[1:] and prints the watched modules it loaded as JSON on stderr's last line.
CHILD = """
import json, sys
from tutor.cli import main
try:
    rc = main(sys.argv[2:])
except SystemExit as e:
    rc = e.code
watched = json.loads(sys.argv[1])
print(json.dumps({"rc": rc, "loaded": sorted(m for m in watched if m in sys.modules)}), file=sys.stderr)
"""


def _loaded(argv: list[str], tmp_path) -> tuple[int, set[str]]:
    done = subprocess.run([sys.executable, "-c", CHILD, json.dumps(WATCHED), *argv], cwd=ROOT, capture_output=True,
                          text=True, timeout=120, stdin=subprocess.DEVNULL)
    report = json.loads(done.stderr.strip().splitlines()[-1])
    return report["rc"], set(report["loaded"])


@pytest.mark.parametrize("argv", [["--help"], ["import-c", "--help"], ["render", "--help"], ["open", "--help"]],
                         ids=" ".join)
def test_building_the_parser_loads_no_scene_numpy_or_gl(argv, tmp_path):
    rc, loaded = _loaded(argv, tmp_path)
    assert rc == 0
    assert loaded == set(), f"`tutor {' '.join(argv)}` loaded {sorted(loaded)}"


def test_import_c_loads_no_gl_window_or_picture_library(tmp_path):
    out = tmp_path / "scene.toml"
    rc, loaded = _loaded(["import-c", str(PROGRAM), "-o", str(out)], tmp_path)
    assert rc == 0 and out.stat().st_size > 0
    assert "tutor.cimport" in loaded and "pycparser" in loaded  # it did import the program
    heavy = loaded & {"moderngl", "glcontext", "imgui_bundle", "glfw", "PIL", "OpenGL", "tutor.render", "tutor.app"}
    assert heavy == set(), f"`tutor import-c` loaded {sorted(heavy)}"
    # the red book's material.c draws glutSolidSphere only: no triangle list or GLU quadric needs the meshes
    assert "tutor.geometry" not in loaded
