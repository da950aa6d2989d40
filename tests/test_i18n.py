"""The window's languages: the zh_CN catalog is complete and compiled, uses the lecture's terms,
every character it uses has a glyph in the CJK font the window finds, and what must stay English
(the command line, the C code) does.

The catalog checks are scripts/i18n.py's own (the command that updates the catalogs runs them too);
the negative controls at the bottom show that each of them fails when it should.
"""

from __future__ import annotations

import ast
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tutor import i18n

ROOT = Path(__file__).resolve().parent.parent
LECTURE = ROOT.parent / "shared" / "seed"


def _tools():
    spec = importlib.util.spec_from_file_location("i18n_tools", ROOT / "scripts" / "i18n.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


pytest.importorskip("babel", reason="the catalog checks need Babel (the test extra)")
tools = _tools()


@pytest.fixture(scope="module")
def template():
    return tools.extract()


@pytest.fixture(scope="module")
def zh():
    return tools.read_po(tools.po_path("zh_CN"))


@pytest.fixture
def chinese():
    assert i18n.set_language("zh_CN")
    yield
    i18n.set_language(i18n.ENGLISH)


# -- the catalog ------------------------------------------------------------------------------

def test_every_ui_string_has_its_zh_CN_translation(template, zh):
    """Extracted from the code as it is now: a new _("...") without a translation fails here."""
    assert len([m for m in template if m.id]) > 300
    problems = tools.catalog_problems(template, zh, "zh_CN")
    assert problems == [], "\n".join(problems[:30]) + "\nrun: python scripts/i18n.py (then translate the new strings)"


def test_nothing_fuzzy_nothing_stale(template, zh):
    ids = {m.id for m in template if m.id}
    assert [m.id for m in zh if m.id and m.fuzzy] == []
    assert [m.id for m in zh if m.id and m.id not in ids] == [], "strings no code uses: run python scripts/i18n.py"
    assert not zh.obsolete


def test_the_compiled_catalog_is_the_po():
    mo = tools.po_path("zh_CN").with_suffix(".mo")
    assert mo.read_bytes() == tools.compiled("zh_CN"), "run: python scripts/i18n.py compile"


def test_the_fields_help_and_the_presets_are_in_the_catalog(template):
    from tutor.scene import fields
    from tutor.scene import model
    from tutor.scene import load_scene
    from tutor.scene.presets import scene_names

    ids = {m.id for m in template}
    for cls in (model.LookAt, model.Perspective, model.Camera, model.ColorMaterial, model.State, model.LightModel,
                model.Light, model.Material, model.Object, model.Scene):
        for d in fields.described(cls):
            assert d.info.help in ids, f"{cls.__name__}.{d.name}'s help is not marked with N_"
    for name in scene_names():
        scene = load_scene(name)
        assert scene.title in ids and scene.notes in ids, name


# -- the glossary -----------------------------------------------------------------------------

def test_the_glossary_has_the_issues_terms():
    rows = {row.gl: row.terms for row in tools.read_glossary()}
    for gl, term in (("GL_AMBIENT", "环境光"), ("GL_DIFFUSE", "漫反射"), ("GL_SPECULAR", "镜面反射"),
                     ("GL_EMISSION", "发光"), ("glLightModel", "光照模型"), ("GL_LIGHT_MODEL_TWO_SIDE", "双面光照"),
                     ("attenuation", "衰减"), ("spot light", "聚光灯"), ("GL_LIGHT_MODEL_AMBIENT", "全局环境光"),
                     ("glNormal", "法向量"), ("highlight", "高光"), ("glMaterial", "材质"), ("GL_LIGHTi", "光源")):
        assert term in rows[gl], (gl, rows.get(gl))


def test_the_catalog_uses_the_glossarys_terms(zh):
    problems = tools.glossary_problems(zh, tools.read_glossary())
    assert problems == [], "\n".join(problems[:20])


@pytest.mark.skipif(not LECTURE.is_dir(), reason="the course lecture (../shared/seed) is not beside this checkout")
def test_the_glossarys_terms_are_the_lectures():
    text = "".join(p.read_text(encoding="utf-8") for p in sorted(LECTURE.glob("*.txt")))
    assert text
    rows = tools.read_glossary()
    assert sum(r.lecture for r in rows) >= 25 and sum(not r.lecture for r in rows) >= 10
    missing = [t for r in rows if r.lecture for t in r.terms if t not in text]
    assert missing == []


# -- the font ---------------------------------------------------------------------------------

def test_every_catalog_character_has_a_glyph_in_the_font_found(zh):
    """Through the font file's own character map (fontTools), for the font the window would load."""
    ttlib = pytest.importorskip("fontTools.ttLib")
    from tutor.app.fonts import find_cjk_font

    path = find_cjk_font()
    if path is None:
        if os.environ.get("CI"):
            pytest.fail("no CJK font found (scripts/setup.sh installs fonts-wqy-microhei)")
        pytest.skip("no CJK font on this machine (scripts/setup.sh installs fonts-wqy-microhei)")
    font = ttlib.TTCollection(str(path)).fonts[0] if path.suffix.lower() == ".ttc" else ttlib.TTFont(str(path))
    cmap = font.getBestCmap()
    chars = {c for m in zh if m.id and m.string for c in m.string if not c.isspace()}
    assert len(chars) > 500
    missing = sorted(c for c in chars if ord(c) not in cmap)
    assert missing == [], f"{path.name} lacks {len(missing)} characters: {''.join(missing[:40])}"


def test_font_candidates_on_each_system():
    from tutor.app import fonts

    win = [p.name for p in fonts.candidates("win32", {"WINDIR": "D:\\Windows"})]
    assert win[:3] == ["msyh.ttc", "msyh.ttf", "simhei.ttf"]
    assert str(fonts.candidates("win32", {"WINDIR": "D:\\Windows"})[0]).startswith("D:")
    assert any("PingFang" in str(p) for p in fonts.candidates("darwin", {}))
    linux = [str(p) for p in fonts.candidates("linux", {})]
    assert any("NotoSansCJK" in p for p in linux) and any("wqy" in p for p in linux)
    assert fonts.find_cjk_font({"TUTOR_CJK_FONT": ""}) is None
    assert fonts.find_cjk_font({"TUTOR_CJK_FONT": str(ROOT / "no-such-font.ttc")}) is None


# -- the language -----------------------------------------------------------------------------

@pytest.mark.parametrize("env, lang", [
    ({"LANG": "zh_CN.UTF-8"}, "zh_CN"), ({"LANG": "en_US.UTF-8"}, "en"), ({}, "en"), ({"LANG": "C"}, "en"),
    ({"LANG": "en_US.UTF-8", "LC_ALL": "zh_CN.UTF-8"}, "zh_CN"), ({"LANGUAGE": "en:zh_CN", "LANG": "zh_CN.UTF-8"}, "en"),
    ({"LC_MESSAGES": "zh_TW.UTF-8"}, "zh_CN"),
])
def test_the_system_locale_picks_the_language(env, lang):
    assert i18n.system_language(env) == lang


def test_set_language_switches_and_falls_back():
    try:
        assert i18n.set_language("zh_CN") and i18n.language() == "zh_CN"
        assert i18n._("Save") == "保存" and i18n._("") == ""
        assert i18n._("a string no catalog has") == "a string no catalog has"
        assert not i18n.set_language("fr") and i18n.language() == "en" and i18n._("Save") == "Save"
    finally:
        i18n.set_language(i18n.ENGLISH)


def test_the_help_is_shown_in_chinese(chinese):
    from tutor.app.help import help_text

    what, default = help_text("lights[0].spot_cutoff")
    assert what.startswith("GL_SPOT_CUTOFF：") and "聚光灯" in what
    assert "取值范围：0..90（或 180）。" in what and default == "180 (不是聚光灯)"
    what, default = help_text("lights[0].diffuse[1]")
    assert "漫反射" in what and "GL_LIGHT0 为 (1, 1, 1, 1)" in default


def test_remembered_language(tmp_path):
    from tutor.app import settings

    assert settings.read_language(tmp_path) == ""
    assert settings.write_language(tmp_path, "zh_CN") == ""
    assert settings.read_language(tmp_path) == "zh_CN"
    assert "cannot be written" in settings.write_language(tmp_path / "missing" / "dir", "en")


def test_lang_option():
    from tutor.cli import _window_argv, build_parser

    assert _window_argv(["--lang", "zh_CN"]) == ["open", "--lang", "zh_CN"]
    assert build_parser().parse_args(["open", "--lang", "en", "hw5"]).lang == "en"
    r = subprocess.run([sys.executable, "-m", "tutor", "--lang", "fr"], capture_output=True, text=True, cwd=ROOT,
                       timeout=60)
    assert r.returncode != 0 and "zh_CN" in r.stderr


# -- what stays English -----------------------------------------------------------------------

def test_the_command_line_in_english_is_ascii(tmp_path):
    """--lang en (or an English locale) keeps the command line all ASCII; tests/test_cli_lang.py has Chinese."""
    bad = tmp_path / "bad.toml"
    bad.write_text("format = 1\n[[lights]]\nid = 0\nspot_cutoff = 95\n")
    env = dict(os.environ, LANG="zh_CN.UTF-8", LC_ALL="zh_CN.UTF-8")
    r = subprocess.run([sys.executable, "-m", "tutor", "check", str(bad), "--lang", "en"], capture_output=True,
                       text=True, cwd=ROOT, env=env, timeout=60)
    assert r.returncode == 1 and "is outside 0..90 (or 180)" in r.stdout + r.stderr
    assert all(ord(c) < 128 for c in (r.stdout + r.stderr).replace(str(bad), ""))


def test_the_c_code_stays_c(chinese):
    from tutor.codegen import program_text, snippet_text
    from tutor.scene import load_scene

    scene = load_scene("spotlight")
    zh_code = (snippet_text(scene), program_text(scene))
    i18n.set_language(i18n.ENGLISH)
    assert zh_code == (snippet_text(scene), program_text(scene))


def test_no_function_hides_gettext():
    """A function that binds ``_`` (``x, _ = ...``) and also calls ``_()`` would call its own local."""
    bad = []
    for path in sorted((ROOT / "tutor").rglob("*.py")):
        for fn in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                names = list(ast.walk(fn))
                binds = any(isinstance(n, ast.Name) and n.id == "_" and isinstance(n.ctx, ast.Store) for n in names)
                calls = any(isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id == "_" for n in names)
                if binds and calls:
                    bad.append(f"{path.relative_to(ROOT)}:{fn.lineno} {fn.name}")
    assert bad == []


# -- negative controls: each check fails when it should -----------------------------------------

def _catalog(pairs, fuzzy=()):
    from babel.messages.catalog import Catalog

    cat = Catalog(locale="zh_CN")
    for mid, mstr in pairs:
        cat.add(mid, mstr, flags=("fuzzy",) if mid in fuzzy else ())
    return cat


def test_the_checks_catch_what_they_are_for():
    template = _catalog([("Save", None), ("opened {path}", None), ("Undo", None), ("Redo", None)])
    zh = _catalog([("Save", "保存"), ("opened {path}", "已打开 {file}"), ("Undo", "撤销")])
    zh.get("Undo").flags.add("fuzzy")
    problems = tools.catalog_problems(template, zh, "zh_CN")
    assert any("placeholders" in p and "opened" in p for p in problems)
    assert any("fuzzy" in p and "Undo" in p for p in problems)
    assert any("no translation" in p and "Redo" in p for p in problems)
    assert len(problems) == 3
    glossary = tools.read_glossary()
    wrong = _catalog([("global ambient", "整体环境光"), ("the light model", "光照模式"), ("ambient only", "仅环境光"),
                      ("GL_AMBIENT_AND_DIFFUSE", "GL_AMBIENT_AND_DIFFUSE"), ("light.c: a sphere", "light.c：球体")])
    found = tools.glossary_problems(wrong, glossary)
    assert len(found) == 2 and "全局环境光" in found[0] + found[1] and "光照模型" in found[0] + found[1]


def test_one_name_per_concept_the_rejected_names_are_caught():
    """The review's worst: a coarse mesh called rough, shadows GL 1.x never casts, the spot factor's
    other names, 开启/打开 for glEnable, 红宝书; and what must pass: the accepted terms that hold a
    rejected one (聚光灯因子 holds 聚光), 打开 for a file."""
    glossary = tools.read_glossary()
    wrong = _catalog([
        ("A coarse sphere.", "一个粗糙的球体。"),
        ("the shadows' darkness", "阴影部分的明暗"),
        ("attenuation x spot x (ambient)", "衰减 × 聚光 × (环境光)"),
        ("spot factor", "聚光灯效果"),
        ("on (glEnable)", "开启 (glEnable)"),
        ("Switch GL_NORMALIZE on in the editors.", "在编辑器中打开 GL_NORMALIZE。"),
        ("from the redbook's teapots.c", "取自红宝书的 teapots.c"),
        ("Point the inspector there", "让检查器指向那里"),
        ("Flat and smooth shading", "平面着色与平滑着色"),
    ])
    found = tools.glossary_problems(wrong, glossary)
    for msgid in ("A coarse sphere.", "the shadows' darkness", "attenuation x spot x", "spot factor", "on (glEnable)",
                  "Switch GL_NORMALIZE on", "from the redbook", "Point the inspector", "Flat and smooth"):
        assert any(msgid in f for f in found), (msgid, found)
    right = _catalog([
        ("A coarse sphere.", "一个网格很粗的球体。"),
        ("attenuation x spot x (ambient)", "衰减因子 × 聚光灯因子 × (环境光)"),
        ("spot exponent", "聚光指数"),
        ("on (glEnable)", "启用 (glEnable)"),
        ("Switch GL_NORMALIZE on in the editors.", "在编辑器中启用 GL_NORMALIZE。"),
        ("Open scene", "打开场景"),
        ("from the redbook's teapots.c", "取自红皮书的 teapots.c"),
        ("Point the inspector there", "在“为什么是这个颜色”中查看该点"),
        ("Flat and smooth shading", "平面着色与 Gouraud 着色"),
    ])
    assert tools.glossary_problems(right, glossary) == []


REVIEW = ROOT.parent / "shared" / "reviews" / "zh_CN-catalog-review.md"


@pytest.mark.skipif(not REVIEW.is_file(), reason="the catalog review (../shared/reviews) is not beside this checkout")
def test_the_review_is_answered_entry_by_entry(zh):
    """Each entry of the review is either changed (its English or its Chinese is no longer what the
    review read) or listed in docs/zh_CN-review.md with the reason it was kept, not both."""
    import re

    entries = re.findall(r"^\[(\d+)\] \S+\n  EN: (.*)\n  ZH: (.*)$", REVIEW.read_text(encoding="utf-8"), re.M)
    assert len(entries) == 74
    kept = re.findall(r"^- \[(\d+)\] ", (ROOT / "docs" / "zh_CN-review.md").read_text(encoding="utf-8"), re.M)
    assert len(kept) == len(set(kept))
    unchanged = {n for n, en, was in entries if zh.get(en) is not None and zh.get(en).string == was}
    assert unchanged == set(kept)


# -- the loader's problems, as the window shows them ------------------------------------------------

BAD_SCENES = {
    "range": "format = 1\n[[lights]]\nid = 0\nspot_cutoff = 95\n",
    "below": "format = 1\n[[lights]]\nid = 0\nconstant_attenuation = -1\n",
    "kind": "format = 1\n[light_model]\nambient = 'grey'\n",
    "number": "format = 1\n[[objects]]\nshape = 'sphere'\nmaterial = { shininess = 'high' }\n",
    "key": "format = 1\n[light_model]\nambiant = [0.1, 0.1, 0.1, 1]\n",
    "choice": "format = 1\n[state]\nshading = 'phong'\n",
    "count": "format = 1\n[light_model]\nambient = [0.1, 0.1]\n",
    "toml": "format = 1\n[state\n",
    "shape": "format = 1\n[[objects]]\nshape = 'pyramid'\n",
    "bool": "format = 1\n[state]\nlighting = 1\n",
    "material": "format = 1\n[[objects]]\nshape = 'sphere'\nmaterial = 'no-such-material'\n",
    "format": "format = 99\n",
    "lookat": "format = 1\n[camera.look_at]\neye = [1, 1, 1]\ncenter = [1, 1, 1]\n",
    "id": "format = 1\n[[lights]]\nid = 1\n[[lights]]\nid = 1\n",
    "lights": "format = 1\nlights = 3\n",
    "vertices": "format = 1\n[[objects]]\nshape = 'triangles'\nvertices = [[0, 0, 0], [1, 0, 0]]\n",
    "transform": "format = 1\n[[objects]]\nshape = 'cube'\ntransform = [{ translate = [1, 0, 0], scale = [1, 1, 1] }]\n",
}


@pytest.mark.parametrize("case", sorted(BAD_SCENES))
def test_the_loaders_problems_are_shown_translated(case, tmp_path, chinese):
    from tutor.app import messages
    from tutor.scene import SceneError, load_scene

    path = tmp_path / f"{case}.toml"
    path.write_text(BAD_SCENES[case])
    with pytest.raises(SceneError) as err:
        load_scene(str(path))
    for p in err.value.problems:
        line = f"{path}: {p}"
        shown = messages.problem(line)
        assert shown.startswith(f"{path}: ") and any("\u4e00" <= c <= "\u9fff" for c in shown[len(str(path)):]), shown
        i18n.set_language(i18n.ENGLISH)
        assert messages.problem(line) == line  # English: as the loader words it
        i18n.set_language("zh_CN")


def test_a_refused_edit_and_an_unknown_message(chinese):
    from tutor.app import messages

    text = ("refused: lights[0].spot_cutoff: 95 is outside 0..90 (or 180); "
            "objects[0].material.shininess: 'x' is a string; expected a number")
    assert messages.error(text) == ("被拒绝：lights[0].spot_cutoff: 95 超出取值范围 0..90（或 180）; "
                                    "objects[0].material.shininess: 'x' 是字符串；应为一个数")
    assert messages.error("refused: lights[0].spot_cutoff: an empty entry is not a number (the value is unchanged)") \
        == "被拒绝：lights[0].spot_cutoff: 空的输入不是数字（值保持不变）"
    assert messages.problem("a.toml: something no template knows") == "a.toml: something no template knows"
    assert messages.problem("/x/none.toml: no such file") == "/x/none.toml: 没有这个文件"


# -- every string a student reads in the window is wrapped --------------------------------------------

# The imgui (and implot) calls whose text the window shows, with the positions of their shown arguments.
_SHOWN_ARGS = {
    "text": (0,), "text_unformatted": (0,), "text_wrapped": (0,), "text_disabled": (0,), "bullet_text": (0,),
    "text_colored": (1,), "label_text": (0, 1), "button": (0,), "small_button": (0,), "radio_button": (0,),
    "menu_item": (0,), "begin_menu": (0,), "selectable": (0,), "checkbox": (0,), "combo": (0, 2),
    "begin_combo": (0, 1), "collapsing_header": (0,), "tree_node": (0,), "begin_tab_item": (0,),
    "set_item_tooltip": (0,), "set_tooltip": (0,), "begin": (0,), "begin_popup_modal": (0,),
    "input_text": (0,), "drag_float": (0,), "drag_int": (0,),
}
_SHOWN_PLOT_ARGS = {"begin_plot": (0,), "setup_axes": (0, 1), "plot_line": (0,), "plot_scatter": (0,), "plot_text": (0,)}
# The tutor's own helpers that show their first argument (widgets.hint, help_pages._wrapped).
_SHOWN_HELPERS = {"hint": (0,), "_wrapped": (0,)}
# What the window shows as it is in every language, besides "##ids": GL's and GLUT's names (GL_LIGHT0,
# glLightfv, gluLookAt, glutSolidTeapot), scene field paths (objects[0], lights[{i}].frame) and these:
_ALLOWED = {
    "x",  # the editors' remove-this-transform button
}
_AS_IS = r"\b(?:GL_[A-Z0-9_]*|glu?[A-Z]\w*|GLUT\w*|glut[A-Z]\w*)|\b[a-z_]+\[[^\]]*\]"


def _reads_as_words(text: str) -> bool:
    """Whether a literal has words a student reads (not only an "##id", GL names, paths, digits or marks)."""
    import re

    shown = re.sub(_AS_IS, "", text.split("##", 1)[0])
    return not {text, shown.strip()} & _ALLOWED and any(c.isalpha() for c in shown)


def _unwrapped(node) -> list[str]:
    """The literal texts in an argument expression that reach the window without _()."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return [node.value] if _reads_as_words(node.value) else []
    if isinstance(node, ast.JoinedStr):
        parts = "".join(v.value if isinstance(v, ast.Constant) else "{}" for v in node.values)
        return [parts] if _reads_as_words(parts.replace("{}", "")) else []
    if isinstance(node, ast.BinOp):
        return _unwrapped(node.left) + _unwrapped(node.right)
    if isinstance(node, ast.IfExp):
        return _unwrapped(node.body) + _unwrapped(node.orelse)
    if isinstance(node, (ast.List, ast.Tuple)):
        return [t for e in node.elts for t in _unwrapped(e)]
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "format":
        return _unwrapped(node.func.value)  # "text {x}".format(...) shown as it is
    return []  # a name, _("..."), a call: not a literal here


def unwrapped_literals(source: str, name: str = "<snippet>") -> list[str]:
    """``file:line: text`` for each literal passed straight to a call that shows it, and each f-string in _()."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.Call):
            continue
        func = node.func
        if isinstance(func, ast.Name) and func.id == "_" and node.args and isinstance(node.args[0], ast.JoinedStr):
            found.append(f"{name}:{node.lineno}: an f-string inside _() (use _(\"... {{x}}\").format(x=...))")
            continue
        if isinstance(func, ast.Attribute) and isinstance(func.value, ast.Name) and func.value.id in ("imgui", "implot"):
            positions = (_SHOWN_ARGS if func.value.id == "imgui" else _SHOWN_PLOT_ARGS).get(func.attr, ())
        elif isinstance(func, (ast.Name, ast.Attribute)):
            positions = _SHOWN_HELPERS.get(func.id if isinstance(func, ast.Name) else func.attr, ())
        else:
            positions = ()
        for i in positions:
            if i < len(node.args):
                found += [f"{name}:{node.lineno}: {text!r}" for text in _unwrapped(node.args[i])]
    return found


def test_every_string_the_window_shows_is_wrapped():
    """No literal with words reaches an imgui text/button/menu/label call (or the tutor's hint) unwrapped."""
    found = []
    for path in sorted((ROOT / "tutor" / "app").rglob("*.py")):
        found += unwrapped_literals(path.read_text(encoding="utf-8"), str(path.relative_to(ROOT)))
    assert found == [], "wrap these in _() (then run python scripts/i18n.py):\n" + "\n".join(found)


def test_the_wrapped_check_catches_what_it_is_for():
    snippet = """
imgui.text("Folder:")
imgui.text_colored(DIM, f"Open {name}##help")
imgui.button("Cancel" if a else _("OK"))
imgui.menu_item("swap: now {where}".format(where=w), "S", False)
hint(_(f"drag {x}"))
imgui.begin_menu(_("Lights"))
imgui.text(f"GL_LIGHT{n}: ({v})##x")
imgui.small_button(f"x##{p}t{j}")
imgui.text_disabled(f"objects[{i}]")
imgui.button(label)
implot.plot_text("current", x, y)
"""
    found = sorted(unwrapped_literals(snippet), key=lambda f: int(f.split(":", 2)[1]))
    assert [int(f.split(":", 2)[1]) for f in found] == [2, 3, 4, 5, 6, 12], found
    assert "'Folder:'" in found[0] and "'Open {}##help'" in found[1] and "'Cancel'" in found[2]
    assert "'swap: now {where}'" in found[3] and "f-string" in found[4] and "'current'" in found[5]
