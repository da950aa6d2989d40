"""Windows consoles and students' folders (issue 23).

Emulated: a Windows console's code page with PYTHONIOENCODING (cp1252: Western Europe, no Chinese;
cp936: Simplified Chinese, GBK). Every command runs on files in a folder named ``张三 作业`` (a space
and Chinese letters) and must end with no traceback: Chinese where the encoding has it, a
``\\uXXXX`` escape where it has not.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    d = tmp_path_factory.mktemp("paths") / "张三 作业"
    d.mkdir()
    shutil.copy(ROOT / "presets" / "scenes" / "hw5.toml", d / "hw5.toml")
    from tutor.codegen import program_text
    from tutor.scene import load_scene

    (d / "hw5.c").write_text(program_text(load_scene("light")), encoding="utf-8")
    (d / "坏的.toml").write_text("[[objects]]\nshape = 'blob'\n", encoding="utf-8")
    return d


def _commands(d: Path) -> list[tuple[list[str], int]]:
    return [
        (["check", str(d / "hw5.toml")], 0),
        (["check", str(d / "坏的.toml")], 1),  # problems name the file
        (["check", str(d / "没有.toml")], 1),  # a missing file too
        (["render", str(d / "hw5.toml"), "-o", str(d / "图 1.png"), "--size", "64x48"], 0),
        (["export-c", str(d / "hw5.toml"), "-o", str(d / "输出 1.c")], 0),
        (["import-c", str(d / "hw5.c"), "-o", str(d / "回来.toml")], 0),
        (["presets"], 0),
        (["lesson", "list"], 0),
        (["exercise", "list"], 0),
        (["exercise", "check", "normalize", str(d / "hw5.toml")], 1),  # graded: not the answer
        (["open", str(d / "没有.toml")], 1),  # the window's file is read before any window
    ]


@pytest.mark.parametrize("encoding", ["cp1252", "cp936", "utf-8"])
def test_every_command_on_a_chinese_folder_with_a_space_and_a_windows_code_page(folder, encoding):
    # DISPLAY names a display that is not there: `open` reads its file before any window is made
    env = {**os.environ, "PYTHONIOENCODING": encoding, "GL_TUTOR_CONFIG_DIR": str(folder / "config"), "DISPLAY": ":9999"}
    env.pop("PYOPENGL_PLATFORM", None)
    for args, rc in _commands(folder):
        r = subprocess.run([sys.executable, "-m", "tutor", *args], env=env, capture_output=True, timeout=180, cwd=ROOT)
        out, err = r.stdout.decode(encoding), r.stderr.decode(encoding)
        assert "Traceback" not in err and "UnicodeEncodeError" not in err, (args, err)
        assert r.returncode == rc, (args, r.returncode, err)
        shown = out + err
        if args[0] in ("check", "render") or args[:2] == ["exercise", "check"]:
            # the file's name is in what it printed: as it is, or escaped where the code page lacks it
            name = "张三 作业"
            escaped = name.encode("ascii", "backslashreplace").decode("ascii")
            assert (name in shown) if encoding != "cp1252" else (escaped in shown), (args, shown)
    for written in ("图 1.png", "输出 1.c", "回来.toml"):
        assert (folder / written).stat().st_size > 0
    from tutor.scene import load_scene

    assert load_scene(str(folder / "回来.toml")) is not None


def test_the_window_reads_a_chinese_path_with_a_space(folder):
    """What File > Open and `tutor open PATH` call: the scene, and its name in the recent files."""
    from tutor.app.main import App, read_scene
    from tutor.scene import load_scene

    scene, problems = read_scene(str(folder / "hw5.toml"))
    assert problems == [] and scene == load_scene(str(folder / "hw5.toml"))
    scene, problems = read_scene(str(folder / "hw5.c"))  # a C program is imported
    assert scene is not None
    app = App(load_scene("light"), "light", config=folder / "window-config", use_ini=False, offer_autosave=False)
    try:
        assert app.open(str(folder / "hw5.toml"))
        again = App(load_scene("light"), "light", config=folder / "window-config", use_ini=False, offer_autosave=False)
        again.slot.release()
        assert again.ui.recent[0] == os.path.abspath(folder / "hw5.toml")
    finally:
        app.slot.release()
