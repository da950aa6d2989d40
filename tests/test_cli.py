"""`tutor check` and `tutor presets`: one line per problem, `FILE: path: message`, exit 1 on a
bad file, a one-line summary and exit 0 on good ones, and never a traceback, whatever the file."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tutor.cli import main
from tutor.scene import presets

ROOT = Path(__file__).resolve().parent.parent
BAD = """\
[[lights]]
id = 0

[[lights]]
id = 1
spot_cutoff = 95
difuse = [1, 1, 1]

[[objects]]
shape = "sphere"
stacks = 1
"""
BAD_LINES = {
    "lights[1].spot_cutoff: 95 is outside 0..90 (or 180)",
    "lights[1].difuse: unknown key",
    "objects[0].stacks: 1 is outside 2..4096",
}


def run_main(capsys, *argv: str) -> tuple[int, list[str], str]:
    try:
        rc = main(["check", *argv])
    except SystemExit as e:  # argparse errors
        rc = e.code
    out, err = capsys.readouterr()
    return rc, out.splitlines(), err


def run_sub(*argv: str, cwd: Path = ROOT, timeout: float = 60) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "tutor", *argv],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
    )


@pytest.fixture
def bad_file(tmp_path) -> Path:
    p = tmp_path / "bad.toml"
    p.write_text(BAD, encoding="utf-8")
    return p


@pytest.fixture
def good_file(tmp_path) -> Path:
    p = tmp_path / "good.toml"
    p.write_text(
        "format = 1\n[[lights]]\nid = 0\n[[lights]]\nid = 1\nenabled = false\n"
        "[[objects]]\nshape = 'cube'\n[[objects]]\nshape = 'teapot'\nmaterial = 'gold'\n",
        encoding="utf-8",
    )
    return p


def _assert_problem_lines(lines: list[str], name: str) -> None:
    assert len(lines) == 3, lines
    prefix = f"{name}: "
    assert all(line.startswith(prefix) for line in lines), lines
    rest = [line[len(prefix) :] for line in lines]
    for want in BAD_LINES:
        assert sum(r.startswith(want) for r in rest) == 1, (want, rest)


# -- in process -----------------------------------------------------------------------------------


def test_check_bad_file_one_line_per_problem(capsys, bad_file):
    rc, lines, err = run_main(capsys, str(bad_file))
    assert rc == 1
    _assert_problem_lines(lines, str(bad_file))
    assert "Traceback" not in err


def test_check_good_file_one_line_summary(capsys, good_file):
    rc, lines, err = run_main(capsys, str(good_file))
    assert rc == 0
    assert lines == [f"{good_file}: ok (2 objects, 1 lights on)"]
    assert err == ""


def test_check_several_good_files_and_preset_names(capsys, good_file):
    rc, lines, err = run_main(capsys, str(good_file), "light", "hw5")
    assert rc == 0
    assert len(lines) == 1
    assert lines[0].startswith("3 scenes ok")
    assert str(good_file) in lines[0] and "light" in lines[0] and "hw5" in lines[0]


@pytest.mark.parametrize("name", presets.scene_names())
def test_check_every_preset_by_name(capsys, name):
    rc, lines, err = run_main(capsys, name)
    assert rc == 0 and len(lines) == 1 and lines[0].startswith(f"{name}: ok ("), lines


def test_check_preset_file_paths(capsys):
    paths = [str(presets.scene_path(n)) for n in presets.scene_names()]
    rc, lines, _ = run_main(capsys, *paths)
    assert rc == 0 and lines == [f"{len(paths)} scenes ok: " + ", ".join(paths)]


def test_check_mixed_good_and_bad(capsys, good_file, bad_file):
    rc, lines, err = run_main(capsys, str(good_file), str(bad_file), "light")
    assert rc == 1
    _assert_problem_lines(lines, str(bad_file))  # only the bad file's problems, no summary


def test_check_unknown_preset(capsys):
    rc, lines, err = run_main(capsys, "no-such-scene")
    assert rc == 1
    assert len(lines) == 1 and lines[0].startswith("no-such-scene: ") and "preset" in lines[0]
    assert "light" in lines[0]  # names the presets there are


def _bad_inputs(tmp_path: Path) -> dict[str, tuple[str, str]]:
    """name -> (path, a word its one-line message must contain)."""
    (tmp_path / "folder").mkdir()
    (tmp_path / "binary.toml").write_bytes(bytes(range(256)) * 4)
    (tmp_path / "latin1.toml").write_bytes('title = "café"\n'.encode("latin-1"))
    (tmp_path / "nul.toml").write_bytes(b"title = 'a'\x00\n")
    (tmp_path / "not-toml.toml").write_text("[[lights]\nid = = 0\n", encoding="utf-8")
    (tmp_path / "bigint.toml").write_text("[[lights]]\nspot_exponent = 1" + "0" * 400 + "\n", encoding="utf-8")
    (tmp_path / "digits.toml").write_text("title = 1" + "0" * 5000 + "\n", encoding="utf-8")
    (tmp_path / "deep.toml").write_text("x = " + "[" * 5000 + "]" * 5000 + "\n", encoding="utf-8")
    with open(tmp_path / "huge.toml", "wb") as f:
        f.truncate(17 * 1024 * 1024)  # sparse: no time spent writing it
    return {
        "missing": (str(tmp_path / "missing.toml"), "no such file"),
        "folder": (str(tmp_path / "folder"), "folder"),
        "binary": (str(tmp_path / "binary.toml"), "UTF-8"),
        "latin1": (str(tmp_path / "latin1.toml"), "UTF-8"),
        "nul": (str(tmp_path / "nul.toml"), "TOML"),
        "not-toml": (str(tmp_path / "not-toml.toml"), "TOML"),
        "bigint": (str(tmp_path / "bigint.toml"), "spot_exponent"),
        "digits": (str(tmp_path / "digits.toml"), "TOML"),
        "deep": (str(tmp_path / "deep.toml"), ""),
        "huge": (str(tmp_path / "huge.toml"), "limit"),
        "long-name": (str(tmp_path / ("x" * 4000 + ".toml")), ""),
    }


BAD_INPUTS = ["missing", "folder", "binary", "latin1", "nul", "not-toml", "bigint", "digits", "deep", "huge", "long-name"]


@pytest.mark.parametrize("which", BAD_INPUTS)
def test_check_unreadable_inputs_give_one_clean_line(capsys, tmp_path, which):
    path, word = _bad_inputs(tmp_path)[which]
    rc, lines, err = run_main(capsys, path)
    assert rc == 1
    assert len(lines) == 1, lines
    assert lines[0].startswith(f"{path}: ") and len(lines[0]) > len(path) + 2
    assert word in lines[0]
    assert "Traceback" not in err


def test_check_zero_byte_file_is_valid(capsys, tmp_path):
    p = tmp_path / "empty.toml"
    p.write_bytes(b"")
    rc, lines, err = run_main(capsys, str(p))
    assert rc == 0 and lines == [f"{p}: ok (0 objects, 0 lights on)"]


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="root reads any file")
def test_check_unreadable_permissions(capsys, tmp_path):
    p = tmp_path / "secret.toml"
    p.write_text("", encoding="utf-8")
    p.chmod(0)
    try:
        rc, lines, err = run_main(capsys, str(p))
    finally:
        p.chmod(0o644)
    assert rc == 1 and len(lines) == 1 and "cannot be read" in lines[0]


def test_check_without_files_is_a_usage_error(capsys):
    rc, lines, err = run_main(capsys)
    assert rc == 1
    assert "usage" in err and "Traceback" not in err


def test_presets_lists_scenes_and_materials(capsys):
    assert main(["presets"]) == 0
    out = capsys.readouterr().out
    assert "broken preset" not in out
    for name in presets.scene_names():
        assert f"  {name} " in out
    for name in ("emerald", "yellow_rubber", "pewter", "polished_gold", "nate_ruby"):
        assert name in out


def test_presets_columns_line_up(capsys):
    """Every title starts in one column, whatever the length of the names; so do the materials."""
    from tutor.scene import load_scene

    assert main(["presets"]) == 0
    lines = capsys.readouterr().out.splitlines()
    scenes = lines[1 : lines.index("materials:")]
    names = presets.scene_names()
    assert len(scenes) == len(names)
    starts = set()
    for line, name in zip(scenes, names):
        title = load_scene(name).title
        assert line.startswith(f"  {name} ") and line.endswith(title)
        starts.add(len(line) - len(title))
    assert len(starts) == 1 and starts.pop() >= 2 + max(map(len, names)) + 1
    table = lines[lines.index("materials:") + 1 :]
    assert sum((line.split() for line in table), []) == presets.material_names()
    columns = [[m.start() for m in re.finditer(r"\S+", line)] for line in table]
    for cols in columns:
        assert cols == columns[0][: len(cols)]  # each name starts where the first row's does


# -- as a subprocess (the real entry point, real stdout/stderr) ------------------------------------


def test_subprocess_check_bad_and_good(bad_file, good_file, tmp_path):
    r = run_sub("check", str(bad_file))
    assert r.returncode == 1
    _assert_problem_lines(r.stdout.splitlines(), str(bad_file))
    assert "Traceback" not in r.stderr

    r = run_sub("check", str(good_file), "light")
    assert r.returncode == 0
    assert r.stdout.splitlines() == [f"2 scenes ok: {good_file}, light"]
    assert "Traceback" not in r.stderr

    # preset names work from any folder, not only the repository
    r = run_sub("check", "two-side", cwd=tmp_path)
    assert r.returncode == 0 and r.stdout.splitlines()[0].startswith("two-side: ok (")


def test_subprocess_check_unreadable_inputs(tmp_path):
    inputs = _bad_inputs(tmp_path)
    empty = tmp_path / "empty.toml"
    empty.write_bytes(b"")
    for which in BAD_INPUTS:
        path, word = inputs[which]
        r = run_sub("check", path)
        assert r.returncode == 1, (which, r.stdout, r.stderr)
        lines = r.stdout.splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"{path}: ") and word in lines[0], (which, lines)
        assert "Traceback" not in r.stderr, (which, r.stderr)
    r = run_sub("check", str(empty))
    assert r.returncode == 0 and r.stdout.splitlines() == [f"{empty}: ok (0 objects, 0 lights on)"]
    assert r.stderr == ""


@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="no /dev/zero")
def test_subprocess_check_endless_device_is_bounded():
    # /dev/zero reports size 0 but never ends: the read must stop at the file-size limit
    r = run_sub("check", "/dev/zero", timeout=30)
    assert r.returncode == 1
    assert r.stdout.splitlines() == [r.stdout.strip()] and "limit" in r.stdout
    assert "Traceback" not in r.stderr


def test_subprocess_no_arguments_and_bad_command():
    r = run_sub("check")
    assert r.returncode == 1 and "Traceback" not in r.stderr and "usage" in r.stderr
    r = run_sub("frobnicate")
    assert r.returncode == 1 and "Traceback" not in r.stderr
    r = run_sub("presets")
    assert r.returncode == 0 and "scenes:" in r.stdout and "materials:" in r.stdout


def test_no_display_line_gives_this_python_under_xvfb_run_with_the_same_arguments(tmp_path):
    """One line, exit 2, and a command that needs nothing on PATH but xvfb-run: this very Python
    (quoted for the shell) running the tutor with the arguments given."""
    import shlex

    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["PYTHONPATH"] = str(ROOT)
    r = subprocess.run([sys.executable, "-m", "tutor", "open", "my scene.toml"], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "no display" in lines[0]
    command = shlex.split(lines[0].rsplit("`", 2)[1])
    assert command[:2] == ["xvfb-run", "-a"] and command[4:] == [sys.executable, "-m", "tutor", "open", "my scene.toml"]
