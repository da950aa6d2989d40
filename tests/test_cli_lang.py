"""The command line in both languages: ``--lang zh_CN|en`` and the locale (LANG, LC_ALL) choose what
``tutor lesson list``, ``tutor lesson N``, ``tutor exercise list|check`` and ``tutor check`` print and
every error they print; each line's start stays ASCII (``SCENE: score``, ``hint: FIELD_PATH:``,
``FILE: FIELD_PATH:``, ``SCENE: warning:``) for scripts and graders; a console that cannot encode
Chinese (cp1252) gets English and ``\\uXXXX`` escapes, never a UnicodeEncodeError; a locked field's change is named
with its value and the locked value.
"""

from __future__ import annotations

import io
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tutor import i18n
from tutor.lessons.catalog import LESSONS

ROOT = Path(__file__).resolve().parent.parent
CJK = re.compile(r"[\u4e00-\u9fff]")
_LOCALE_VARS = ("LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG", "PYTHONIOENCODING")


def _tutor(*args, timeout=300, **env):
    """``python -m tutor ARGS`` with only the given locale variables set (none: English)."""
    base = {k: v for k, v in os.environ.items() if k not in _LOCALE_VARS + ("DISPLAY", "WAYLAND_DISPLAY")}
    return subprocess.run([sys.executable, "-m", "tutor", *args], cwd=ROOT, capture_output=True, timeout=timeout,
                          env={**base, **env}, encoding="utf-8", errors="strict")


ZH = {"LANG": "zh_CN.UTF-8"}


@pytest.fixture
def chinese():
    assert i18n.set_language("zh_CN")
    yield
    i18n.set_language(i18n.ENGLISH)


# -- lesson list / lesson N ---------------------------------------------------------------------

@pytest.mark.parametrize("args, env, chinese_out", [
    ((), {}, False),
    ((), ZH, True),
    ((), {"LANG": "en_US.UTF-8", "LC_ALL": "zh_CN.UTF-8"}, True),
    (("--lang", "zh_CN"), {"LANG": "C"}, True),
    (("--lang", "en"), ZH, False),
    (("--lang=zh_CN",), {}, True),
])
def test_lesson_list_speaks_the_chosen_language(args, env, chinese_out):
    r = _tutor("lesson", "list", *args, **env)
    assert r.returncode == 0 and r.stderr == ""
    lines = r.stdout.splitlines()
    assert len(lines) == len(LESSONS)
    first = lines[0]
    # the number, the title, the lecture's slide heading (Chinese in both languages: a citation), the scene
    assert first.startswith(" 1  ") and "[1、定义法向量 / 注意：]" in first and first.endswith("fails-normalize")
    if chinese_out:
        assert "法向量  [" in first and "场景：" in first and "Normals" not in first
    else:
        assert first == " 1  Normals  [1、定义法向量 / 注意：]  scene: fails-normalize"


def test_lesson_errors_in_both_languages():
    from tutor.lessons.catalog import LESSONS

    r = _tutor("lesson", "99")
    assert r.returncode == 1 and r.stderr.strip() == f"tutor lesson: '99' is not 'list' or a lesson number 1..{len(LESSONS)}"
    r = _tutor("lesson", "99", **ZH)
    assert r.returncode == 1 and r.stderr.startswith("tutor lesson: '99' ") and "课号" in r.stderr
    # lesson N opens the window: without a display, the window's own one line, in the language asked for
    r = _tutor("lesson", "3", "--lang", "zh_CN", timeout=60)
    assert r.returncode == 2 and r.stderr.startswith("tutor: ") and "找不到显示器" in r.stderr
    assert "--lang zh_CN" in r.stderr  # the command it suggests runs the same lesson in the same language
    r = _tutor("lesson", "3", timeout=60)
    assert r.returncode == 2 and "no display found" in r.stderr and not CJK.search(r.stderr)


def test_exercise_list_names_fields_with_their_labels():
    en = _tutor("exercise", "list").stdout.splitlines()
    zh = _tutor("exercise", "list", **ZH).stdout.splitlines()
    assert len(en) == len(zh) >= 15
    assert [line.split()[0] for line in en] == [line.split()[0] for line in zh]  # the names stay
    light = next(line for line in zh if line.startswith("light-color "))
    assert "0 号光源的漫反射 (lights[0].diffuse)" in light and "及格分" in light
    assert "(editable: lights[0].diffuse)" in next(line for line in en if line.startswith("light-color "))


# -- exercise check -----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def scenes(tmp_path_factory):
    """A solved scene, one with the shininess wrong, and one that also changed a locked field."""
    from tutor.lessons.exercises import load_exercise
    from tutor.scene import save_scene, set_path

    d = tmp_path_factory.mktemp("ex")
    ex = load_exercise("gold-teapot")
    assert "lights[0].diffuse" not in ex.editable
    good, bad, locked = d / "good.toml", d / "bad.toml", d / "locked.toml"
    save_scene(ex.target, good)
    save_scene(set_path(ex.target, "objects[0].material.shininess", 10.0), bad)
    save_scene(set_path(set_path(ex.target, "objects[0].material.shininess", 10.0), "lights[0].diffuse",
                        (1.0, 0.5, 0.25, 1.0)), locked)
    return good, bad, locked


def _gl_or_skip():
    from tutor.lessons.scoring import Painter
    from tutor.scene import load_scene

    try:
        p = Painter()
        p.picture(load_scene("light"), (8, 8))
        p.release()
    except Exception as e:  # no EGL
        pytest.skip(f"no headless GL: {e}")


SCORE = re.compile(r"^(?P<file>\S+): score (?P<score>\d\.\d{4}) \(pass (?P<pass>\d\.\d\d)\): (?P<verdict>.+)$")
HINT = re.compile(r"^hint: (?P<path>[\w.\[\]]+): (?P<what>.+)$")
WARNING = re.compile(r"^(?P<file>\S+): warning: (?P<what>.+)$")


@pytest.mark.parametrize("lang", ["en", "zh_CN"])
def test_exercise_check_in_both_languages_keeps_the_machine_starts(scenes, lang):
    _gl_or_skip()
    good, bad, locked = scenes
    env = {"LC_ALL": "zh_CN.UTF-8"} if lang == "zh_CN" else {"LANG": "en_US.UTF-8"}
    r = _tutor("exercise", "check", "gold-teapot", str(good), str(bad), str(locked), **env)
    assert r.returncode == 1, r.stderr
    lines = r.stdout.splitlines()
    scores = [SCORE.match(line) for line in lines if SCORE.match(line)]
    assert [m["file"] for m in scores] == [str(good), str(bad), str(locked)]
    assert scores[0]["score"] == "1.0000" and float(scores[1]["score"]) < 0.99
    verdicts = [m["verdict"] for m in scores]
    assert verdicts == (["pass", "fail", "fail"] if lang == "en" else ["及格", "不及格", "不及格"])
    hints = [HINT.match(line) for line in lines if line.startswith("hint: ")]
    assert len(hints) == 2 and all(hints)
    assert hints[0]["path"] == "objects[0].material.shininess"
    if lang == "en":
        assert hints[0]["what"].startswith("too low; ") and not CJK.search(r.stdout)
    else:
        assert hints[0]["what"].startswith("太低：") and CJK.search(hints[0]["what"])
    # the locked field: named, with its value and the locked value, only for the scene that changed it
    warnings = [WARNING.match(line) for line in lines if WARNING.match(line)]
    assert [m["file"] for m in warnings] == [str(locked)]
    what = warnings[0]["what"]
    assert "(1, 0.5, 0.25, 1)" in what and "(1, 1, 1, 1)" in what
    if lang == "en":
        assert what == "lights[0].diffuse is (1, 0.5, 0.25, 1), but this exercise locks it at (1, 1, 1, 1)"
    else:
        assert what == "0 号光源的漫反射 (lights[0].diffuse) 是 (1, 0.5, 0.25, 1)，但本练习把它锁定为 (1, 1, 1, 1)"
    # --lang wins over the locale
    other = "en" if lang == "zh_CN" else "zh_CN"
    r2 = _tutor("exercise", "check", "gold-teapot", str(good), "--lang", other, **env)
    assert r2.returncode == 0 and bool(CJK.search(r2.stdout)) == (other == "zh_CN")


def test_exercise_check_errors_in_both_languages(scenes, tmp_path):
    good = scenes[0]
    broken = tmp_path / "broken.toml"
    broken.write_text("format = 1\n[state\n")
    missing = tmp_path / "missing.toml"
    for env, words in (({}, ("no such exercise", "cannot be read", "not a scene file")),
                       (ZH, ("没有这个练习", "无法读取", "不是场景文件"))):
        r = _tutor("exercise", "check", "no-such", str(good), **env)
        assert r.returncode == 1 and r.stderr.startswith("no-such: ") and words[0] in r.stderr
        assert "attenuation, color-material," in r.stderr  # the exercises, sorted
        r = _tutor("exercise", "check", "gold-teapot", str(missing), str(broken), **env)
        err = r.stderr.splitlines()
        assert r.returncode == 1 and len(err) == 2
        assert err[0].startswith(f"{missing}: ") and words[1] in err[0]
        assert err[1].startswith(f"{broken}: ") and words[2] in err[1]
        r = _tutor("exercise", "check", "gold-teapot", **env)
        assert r.returncode == 1 and r.stderr.startswith("tutor exercise check: ")
        assert bool(CJK.search(r.stderr)) == bool(env)
    r = _tutor("exercise", "check", "gold-teapot", "presets/scenes/hw5.toml", **ZH)
    assert r.returncode == 1 and r.stderr.startswith("presets/scenes/hw5.toml: objects[0].material.ambient[0]: ")
    assert "不是练习 gold-teapot 的场景" in r.stderr


# -- tutor check, and the console ------------------------------------------------------------------

def test_check_problems_in_both_languages_with_the_file_and_field_first(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("format = 1\n[[lights]]\nid = 0\nspot_cutoff = 95\n")
    r = _tutor("check", str(bad), "--lang", "en", **ZH)
    assert r.returncode == 1 and r.stdout.strip() == f"{bad}: lights[0].spot_cutoff: 95 is outside 0..90 (or 180)"
    r = _tutor("check", str(bad), **ZH)
    assert r.returncode == 1
    assert r.stdout.strip() == f"{bad}: lights[0].spot_cutoff: 95 超出取值范围 0..90（或 180）"


def test_a_console_that_cannot_encode_chinese_gets_english_never_a_traceback(scenes):
    for args in (("lesson", "list"), ("exercise", "check", "no-such", str(scenes[0])), ("lesson", "99")):
        r = subprocess.run([sys.executable, "-m", "tutor", *args], cwd=ROOT, capture_output=True, timeout=120,
                           env={**os.environ, "LANG": "zh_CN.UTF-8", "PYTHONIOENCODING": "cp1252"})
        out = (r.stdout + r.stderr).decode("cp1252")
        assert "Traceback" not in out and "UnicodeEncodeError" not in out, out
        assert r.returncode == (0 if args[0:2] == ("lesson", "list") else 1)
    lines = subprocess.run([sys.executable, "-m", "tutor", "lesson", "list"], cwd=ROOT, capture_output=True,
                           timeout=120, env={**os.environ, "LC_ALL": "zh_CN.UTF-8", "PYTHONIOENCODING": "cp1252"}
                           ).stdout.decode("cp1252").splitlines()
    slide = "1、定义法向量 / 注意：".encode("ascii", "backslashreplace").decode("ascii")
    assert lines[0] == f" 1  Normals  [{slide}]  scene: fails-normalize"  # English; the slide's CJK escaped


def _stream(encoding):
    return io.TextIOWrapper(io.BytesIO(), encoding=encoding)


def test_console_language_decides_once_from_the_option_the_locale_and_the_streams():
    from tutor.cli import console_language

    try:
        assert console_language(None, (_stream("utf-8"),) * 2, {"LANG": "zh_CN.UTF-8"}) == "zh_CN"
        assert console_language("en", (_stream("utf-8"),), {"LANG": "zh_CN.UTF-8"}) == "en"
        assert console_language("zh_CN", (_stream("utf-8"),), {}) == "zh_CN"
        assert console_language(None, (_stream("gbk"),), {"LANG": "zh_CN.GBK"}) == "zh_CN"  # cp936 shows Chinese
        out, err = _stream("cp1252"), _stream("utf-8")
        assert console_language("zh_CN", (out, err), {}) == "en"
        out.write("1、定义法向量\n")  # escaped, not raised
        out.flush()
        assert out.buffer.getvalue() == "1、定义法向量\n".encode("cp1252", "backslashreplace")
        assert console_language(None, (_stream("ascii"),), {"LANG": "C"}) == "en"
    finally:
        i18n.set_language(i18n.ENGLISH)


def test_lang_goes_first_so_positionals_still_parse():
    from tutor.cli import _lang_first, build_parser

    argv = _lang_first(["exercise", "check", "--lang", "zh_CN", "gold-teapot", "a.toml"])
    assert argv == ["exercise", "--lang", "zh_CN", "check", "gold-teapot", "a.toml"]
    args = build_parser().parse_args(argv)
    assert (args.lang, args.what, args.args) == ("zh_CN", "check", ["gold-teapot", "a.toml"])
    assert _lang_first(["check", "a.toml", "--lang=en"]) == ["check", "--lang=en", "a.toml"]
    assert _lang_first(["bench", "speed", "--lang", "x"]) == ["bench", "speed", "--lang", "x"]
    assert _lang_first(["check", "--", "--lang", "x"]) == ["check", "--", "--lang", "x"]


# -- field paths in sentences, and the locked fields ---------------------------------------------

def test_a_field_path_in_a_chinese_sentence_has_its_label(chinese):
    assert i18n.field_text("lights[0].diffuse") == "0 号光源的漫反射 (lights[0].diffuse)"
    assert i18n.field_text("lights[1].diffuse[0]") == "1 号光源的漫反射的红色分量 (lights[1].diffuse[0])"
    assert i18n.field_text("objects[0].material.shininess") == "0 号物体的材质的镜面指数 (objects[0].material.shininess)"
    assert i18n.field_text("objects[2].back_material.diffuse") == "2 号物体的背面材质的漫反射 (objects[2].back_material.diffuse)"
    assert i18n.field_text("lights[0].position[3]") == "0 号光源的位置的 w 分量 (lights[0].position[3])"
    assert i18n.field_text("light_model.ambient") == "全局环境光 (light_model.ambient)"
    assert i18n.field_text("no.such[0].field") == "no.such[0].field"
    assert i18n.field_list(["state.shading", "light_model.two_side"]) == "着色 (state.shading)、双面光照 (light_model.two_side)"


def test_a_field_path_in_english_is_the_path():
    assert i18n.language() == i18n.ENGLISH
    assert i18n.field_text("lights[0].diffuse") == "lights[0].diffuse"
    assert i18n.field_list(["lights[0].diffuse", "state.shading"]) == "lights[0].diffuse, state.shading"


def test_locked_changes_name_each_field_its_value_and_the_locked_value():
    from tutor.lessons.commands import locked_changes
    from tutor.lessons.exercises import load_exercise
    from tutor.scene import set_path

    ex = load_exercise("gold-teapot")
    assert locked_changes(ex, ex.target) == []
    edited = set_path(ex.target, "objects[0].material.shininess", 10.0)  # editable: no warning
    assert locked_changes(ex, edited) == []
    edited = set_path(set_path(edited, "lights[0].diffuse[1]", 0.5), "lights[0].diffuse[2]", 0.25)
    edited = set_path(edited, "light_model.two_side", True)
    assert locked_changes(ex, edited) == [("light_model.two_side", True, False),  # in the scene's field order
                                          ("lights[0].diffuse", (1.0, 0.5, 0.25, 1.0), (1.0, 1.0, 1.0, 1.0))]


def test_the_windows_lock_names_the_fields_with_their_labels(chinese):
    """The window's refusal of a locked field (tutor.app.course), as the status line shows it."""
    from tutor.app import messages
    from tutor.app.course import Course
    from tutor.app.state import Document, Edit
    from tutor.scene import get_path

    course = Course(None)
    ex = course.start("shininess")
    doc = Document(ex.start)
    doc.lock = course.lock
    assert not doc.apply([Edit("lights[0].diffuse[0]", get_path(doc.scene, "lights[0].diffuse[0]"), 0.5)])
    shown = messages.error(doc.error)
    assert shown.startswith("被拒绝：0 号光源的漫反射的红色分量 (lights[0].diffuse[0])：")
    assert shown.endswith("0 号物体的材质的镜面指数 (objects[0].material.shininess)")


def test_check_s_summary_in_both_languages_keeps_its_ascii_start():
    r = _tutor("check", "hw5", **ZH)
    assert r.returncode == 0 and r.stdout.strip() == "hw5: ok (8 个物体，3 个光源已启用)", r.stdout
    r = _tutor("check", "hw5", "light", **ZH)
    assert r.returncode == 0 and r.stdout.strip() == "2 个场景均无问题：hw5, light", r.stdout
    r = _tutor("check", "hw5", "--lang", "en", **ZH)
    assert r.returncode == 0 and r.stdout.strip() == "hw5: ok (8 objects, 3 lights on)", r.stdout
