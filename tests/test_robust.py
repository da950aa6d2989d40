"""Issue 13 ("nothing crashes, nothing is lost"), the command line's part: deep nesting, the
triangle budgets, output paths, and the minor CLI items. Each test fails on the code before it."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tutor.cli import main
from tutor.scene import SceneError, parse_scene

ROOT = Path(__file__).resolve().parent.parent


def run(capsys, *argv: str) -> tuple[int, str, str]:
    try:
        rc = main(list(argv))
    except SystemExit as e:
        rc = e.code
    out, err = capsys.readouterr()
    return rc, out, err


def run_sub(*argv: str, timeout: float = 60) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "tutor", *argv], cwd=ROOT, capture_output=True, timeout=timeout,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})


# -- deep nesting ---------------------------------------------------------------------------------

def _nested(where: str, depth: int) -> str:
    lists = "[" * depth + "1" + "]" * depth
    tables = "{a=" * depth + "1" + "}" * depth
    return {
        "title": f"title = {lists}\n",
        "ortho": f"[camera]\northo = {lists}\n",
        "vertices": f'[[objects]]\nshape = "triangles"\nvertices = {lists}\n',
        "transform": f'[[objects]]\nshape = "sphere"\ntransform = {lists}\n',
        "material": f'[[objects]]\nshape = "sphere"\nmaterial = {tables}\n',
        "unknown": f"whatever = {tables}\n",
        "clip": f"[state]\nclip_planes = [{lists}]\n",
    }[where]


@pytest.mark.parametrize("where", ["title", "ortho", "vertices", "transform", "material", "unknown", "clip"])
@pytest.mark.parametrize("depth", [340, 400, 990, 5000])
def test_deep_nesting_is_one_problem_not_a_recursion_error(where, depth):
    with pytest.raises(SceneError) as e:
        parse_scene(_nested(where, depth), "deep.toml")
    assert e.value.problems and all("\n" not in str(p) and len(str(p)) < 300 for p in e.value.problems)


@pytest.mark.parametrize("command", [["check"], ["render", "-o", "out.png"], ["export-c"]])
def test_every_command_says_one_line_for_a_deeply_nested_file(tmp_path, capsys, command):
    p = tmp_path / "deep.toml"
    p.write_text(_nested("ortho", 400), encoding="utf-8")
    rc, out, err = run(capsys, command[0], str(p), *command[1:])
    lines = (out + err).splitlines()
    assert rc == 1 and len(lines) == 1 and lines[0].startswith(f"{p}: camera.ortho: ")


