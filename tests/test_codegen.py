"""The C export (tutor.codegen, `tutor export-c`).

- Numbers: every GLfloat literal is the shortest decimal that gives back the
  scene value's float32 (huge and tiny values included), every GLdouble the
  float64's repr.
- Spans: every numbered span's field is a real scene path (get_path) whose
  value is the number shown, and set_path on it works; the snippet's numbers
  all have fields except the documented ones (preset / default materials, the
  default ortho box, computed face normals); light positions sit before or
  after gluLookAt by frame; materials use GL_FRONT_AND_BACK or GL_FRONT +
  GL_BACK.
- The program: snapshots of three presets (tests/snapshots/; rewrite them with
  TUTOR_UPDATE_SNAPSHOTS=1), the order of the state calls.
- Round trip: every preset, hostile scenes and random scenes compile with gcc
  -Wall -Wextra -std=c99 without a single line of output, run under a private
  Xvfb with --dump and draw a frame of the right size; smooth's and light's
  frames are checked against pixels known by hand.
- `tutor export-c`: file, stdout, --snippet, bad scene (one line, exit 1).

Compilation and runs happen once per session (fixture ``built``), two at a
time. The round-trip tests are skipped, with the reason, without gcc, Xvfb
or the GLUT headers.
"""

from __future__ import annotations

import dataclasses
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import codegen_harness as harness
from random_scenes import random_scene
from tutor.cli import main
from tutor.codegen import Span, c_double, c_float, program_spans, program_text, snippet_spans, snippet_text
from tutor.codegen import cfmt
from tutor.scene import (
    Camera,
    ColorMaterial,
    Light,
    LookAt,
    Material,
    Object,
    Perspective,
    Scene,
    State,
    Transform,
    get_path,
    load_scene,
    parse_scene,
    presets,
    set_path,
)

ROOT = Path(__file__).resolve().parent.parent
SNAPSHOTS = Path(__file__).resolve().parent / "snapshots"
SNAPSHOT_PRESETS = ("light", "lightmaterial", "hw5")
PRESETS = presets.scene_names()

# -- numbers -----------------------------------------------------------------------------

EDGE_FLOATS = [
    0.0, -0.0, 1.0, -1.0, 0.1, 0.2, 1 / 3, 2 / 3, 50.0, 128.0, 180.0, 9.84615, 0.105882, 1e-7, 123456789.0,
    16777217.0, 3.4028234663852886e38, 3.4028235e38, 1e38, 1e-38, 1.17549435e-38, 1e-40, 1.401298464324817e-45,
    1e-45, 0.7e-45, 1e-46, 1e-300, 1e300, 1e39, -1e39, 2.0**-149, 2.0**127 * 1.9999999,
]


def _c_float_value(text: str) -> np.float32:
    """What a C compiler makes of the literal: decimal -> float32, correctly rounded."""
    if text in ("INFINITY", "-INFINITY"):
        return np.float32(np.inf if text[0] != "-" else -np.inf)
    assert text.endswith("f") and re.fullmatch(r"-?(\d+\.\d*|\d+(\.\d*)?e[-+]?\d+)f", text), text
    return np.float32(text[:-1])


@pytest.mark.parametrize("x", EDGE_FLOATS)
def test_c_float_is_the_float32_exactly(x):
    with np.errstate(over="ignore", under="ignore"):
        want = np.float32(x)
    got = _c_float_value(c_float(x))
    assert got == want and np.signbit(got) == np.signbit(want), (x, c_float(x))


def test_c_float_random_values_round_trip_and_are_short():
    rng = np.random.default_rng(7)
    bits = rng.integers(0, 2**32, 20000, dtype=np.uint64).astype(np.uint32)
    values = bits.view(np.float32)
    values = values[np.isfinite(values)]
    for v in values:
        text = c_float(float(v))
        assert _c_float_value(text) == v, (v, text)
        digits = re.sub(r"e.*|[^0-9]", "", text.rstrip("f")).strip("0")
        assert len(digits) <= 9, text  # never more digits than float32 needs
    for x in rng.normal(0, 10, 2000):
        assert _c_float_value(c_float(float(x))) == np.float32(x)


@pytest.mark.parametrize("x", [0.0, -0.0, 0.1, 1 / 3, 1e300, 5e-324, -2.5, 1e16, 123.0])
def test_c_double_round_trips(x):
    text = c_double(x)
    assert float(text) == x and ("." in text or "e" in text)


def test_c_float_rejects_nan():
    with pytest.raises(ValueError):
        c_float(float("nan"))


# -- text that reaches C -------------------------------------------------------------------

HOSTILE = [
    "*/ int evil = 1; /*",
    "a\nb\r\nc\rd",
    'quote " and \' and \\ backslash \\',
    "??/\n??= ??( ??) ??' ??< ??! ??> ??-",
    "#include <stdio.h>\n#define main exit",
    "中文 标题 — ünïcødé ☃",
    "bidi \u202e override \u2066 isolate \u200b zero width \u2028 line sep",
    "nul \x00 bell \x07 esc \x1b del \x7f",
    "ends with backslash \\",
    "*\\\n/",
    "///* // */ */",
]


@pytest.mark.parametrize("text", HOSTILE)
def test_comment_text_is_inert(text):
    c = cfmt.comment_text(text)
    assert "\n" not in c and "\r" not in c and "*/" not in c and "/*" not in c and "??" not in c
    assert not c.endswith("\\")
    assert all(ch == " " or ch.isprintable() for ch in c)
    for line in cfmt.comment_lines(text, 20):
        assert "*/" not in line and "??" not in line and not line.endswith("\\") and len(line) <= 20 or " " not in line


@pytest.mark.parametrize("text", HOSTILE)
def test_string_literal_is_inert(text):
    lit = cfmt.string_literal(text)
    inner = lit[1:-1]
    assert lit[0] == lit[-1] == '"'
    assert re.fullmatch(r'([ !#->@-\[\]-~]|\\[0-7]{3})*', inner), lit  # printable ASCII minus " / ? \, or \ooo
    assert "/" not in inner and "?" not in inner
    # decoding the escapes gives the UTF-8 bytes back
    decoded = re.sub(rb"\\([0-7]{3})", lambda m: bytes([int(m.group(1), 8)]), inner.encode())
    assert decoded == text.encode("utf-8")


@pytest.mark.parametrize("name", ["int", "1st", "for", "_Bool", "__LINE__", "wood", "中文", "", "a-b c", "GL_LIGHT0", "x" * 200])
def test_identifier(name):
    ident = cfmt.identifier(name)
    assert re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", ident) and len(ident) <= 45
    assert ident not in cfmt._C_KEYWORDS and "__" not in ident


# -- spans --------------------------------------------------------------------------------

_NUM = re.compile(r"-?(?:\d+\.\d*(?:e[-+]?\d+)?|\d+e[-+]?\d+)f?|-?INFINITY|-?\d+")


def _check_spans(scene: Scene, spans: list[Span]) -> set[str]:
    """Every field span is a number whose field holds exactly that number; the fields seen."""
    seen = set()
    for s in spans:
        assert isinstance(s, Span) and isinstance(s.text, str)
        if s.field is None:
            continue
        assert _NUM.fullmatch(s.text), s
        value = get_path(scene, s.field)
        assert isinstance(value, (int, float)) and not isinstance(value, bool), s
        if s.text.endswith("f") or "INFINITY" in s.text:
            with np.errstate(over="ignore", under="ignore"):
                assert _c_float_value(s.text) == np.float32(value), s
        elif re.fullmatch(r"-?\d+", s.text):
            assert int(s.text) == value, s
        else:  # a GLdouble: GL converts it to a float, so a float32 value need only come back through that cast
            x = float(s.text)
            assert x == value or (float(np.float32(value)) == value and float(np.float32(x)) == value), s
        seen.add(s.field)
    return seen


@pytest.mark.parametrize("name", PRESETS)
def test_preset_spans_point_at_their_fields(name):
    scene = load_scene(name)
    snip = snippet_spans(scene)
    assert snippet_text(scene) == "".join(s.text for s in snip)
    prog = program_spans(scene)
    assert program_text(scene) == "".join(s.text for s in prog)
    _check_spans(scene, snip)
    fields = _check_spans(scene, prog)
    # set_path takes every field (the command panel drags them)
    for f in sorted(fields)[:40]:
        v = get_path(scene, f)
        assert get_path(set_path(scene, f, v), f) == v


def test_light_snippet_covers_every_field_of_the_scene():
    scene = load_scene("light")
    fields = _check_spans(scene, snippet_spans(scene))
    want = {f"light_model.ambient[{k}]" for k in range(4)}
    for p, n in (("position", 4), ("ambient", 4), ("diffuse", 4), ("specular", 4), ("spot_direction", 3)):
        want |= {f"lights[0].{p}[{k}]" for k in range(n)}
    want |= {f"lights[0].{p}" for p in ("spot_exponent", "spot_cutoff", "constant_attenuation", "linear_attenuation", "quadratic_attenuation")}
    for p in ("ambient", "diffuse", "specular", "emission"):
        want |= {f"objects[0].material.{p}[{k}]" for k in range(4)}
    want |= {"objects[0].material.shininess"} | {f"camera.ortho[{k}]" for k in range(6)}
    assert want <= fields, want - fields
    # and no number of the snippet is left without a field
    for s in snippet_spans(scene):
        if s.field is None:
            assert not re.search(r"\d\.\d*f|\d+e[-+]?\d+f", s.text), s


def test_program_fields_cover_objects_and_clear_color():
    scene = load_scene("hw5")
    fields = _check_spans(scene, program_spans(scene))
    assert {"clear_color[0]", "objects[5].size", "objects[6].slices", "objects[5].transform[1].values[0]", "objects[7].color[3]"} <= fields
    assert {"materials.wood.diffuse[0]", "materials.wood.shininess", "camera.look_at.eye[2]", "camera.perspective.fovy"} <= fields
    assert not any(f.startswith("objects[5].material") for f in fields)  # "gold" is a preset: no field


def test_preset_material_numbers_have_no_field_and_name_the_preset():
    scene = load_scene("hw5")
    text = snippet_text(scene)
    assert "preset material 'gold'" in text and "GLfloat gold_ambient[] = {" in text
    gold = presets.material("gold")
    spans = snippet_spans(scene)
    decl = f"GLfloat gold_ambient[] = {{ {', '.join(c_float(v) for v in gold.ambient)} }};"
    assert any(decl in s.text and s.field is None for s in spans), decl  # plain text: no field
    # the wood arrays are declared once although five objects use them
    assert text.count("GLfloat wood_diffuse[]") == 1 and text.count("GL_DIFFUSE, wood_diffuse)") == 5


def _two_frame_scene() -> Scene:
    return Scene(
        camera=Camera(look_at=LookAt((0.0, 1.0, 4.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)), perspective=Perspective(50.0, 1.0, 20.0)),
        state=State(lighting=True, depth_test=True, clip_planes=((0.0, -1.0, 0.0, 0.5),)),
        lights=(
            Light(id=0, frame="world", position=(1.0, 2.0, 3.0, 1.0)),
            Light(id=3, frame="eye", position=(0.0, 0.0, 1.0, 0.0), diffuse=(0.5, 0.5, 0.5, 1.0), enabled=False),
        ),
        objects=(Object(shape="teapot", material=Material(shininess=10.0), back_material="ruby"),),
    )


def test_light_positions_before_or_after_gluLookAt_by_frame():
    scene = _two_frame_scene()
    for text in (snippet_text(scene), program_text(scene)):
        look = text.index("gluLookAt(")
        eye = text.index("glLightfv(GL_LIGHT3, GL_POSITION, light3_position);")
        eye_dir = text.index("glLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, light3_spot_direction);")
        world = text.index("glLightfv(GL_LIGHT0, GL_POSITION, light_position);")
        clip = text.index("glClipPlane(GL_CLIP_PLANE0, clip_plane0_eq);")
        assert eye < look and eye_dir < look < world < clip
        assert "glDisable(GL_LIGHT3);" in text and "glEnable(GL_LIGHT0);" in text
    prog = program_text(scene)
    disp = prog.index("void display(void)")
    assert disp < prog.index("glLightfv(GL_LIGHT3, GL_POSITION") and disp < prog.index("glClipPlane(")
    assert prog.index("glLoadIdentity();", disp) < prog.index("glLightfv(GL_LIGHT3, GL_POSITION")


def test_materials_front_and_back():
    scene = _two_frame_scene()
    text = snippet_text(scene)
    assert "glMaterialfv(GL_FRONT, GL_AMBIENT, mat0_ambient);" in text
    assert "glMaterialfv(GL_BACK, GL_SHININESS, ruby_shininess);" in text
    assert "GL_FRONT_AND_BACK" not in text
    light = snippet_text(load_scene("light"))
    assert "glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, mat_shininess);" in light and "GL_BACK," not in light


def test_program_state_calls():
    scene = dataclasses.replace(
        _two_frame_scene(),
        state=State(
            lighting=True, shading="flat", normalize=True, rescale_normal=True, cull_face="front",
            color_material=ColorMaterial("back", "specular"),
        ),
        objects=(
            Object(shape="teapot", args=(("size", 0.5),), transform=(Transform("translate", (1.0, 2.0, 3.0)), Transform("rotate", (30.0, 0.0, 1.0, 0.0)), Transform("scale", (2.0, 1.0, 1.0)))),
            Object(shape="cylinder", args=(("radius", 0.5),), color=(0.25, 0.5, 0.75, 1.0)),
        ),
    )
    prog = program_text(scene)
    for call in ("glShadeModel(GL_FLAT);", "glEnable(GL_NORMALIZE);", "glEnable(GL_RESCALE_NORMAL);", "glCullFace(GL_FRONT);",
                 "glEnable(GL_CULL_FACE);", "glEnable(GL_LIGHTING);", "glDisable(GL_DEPTH_TEST);"):
        assert call in prog, call
    assert prog.index("glColorMaterial(GL_BACK, GL_SPECULAR);") < prog.index("glEnable(GL_COLOR_MATERIAL);")
    assert "per-pixel" not in prog
    per_pixel = program_text(dataclasses.replace(scene, state=dataclasses.replace(scene.state, shading="per-pixel")))
    assert "glShadeModel(GL_SMOOTH);" in per_pixel and "per-pixel" in per_pixel and "per-vertex" in per_pixel
    assert "#include <GL/freeglut.h>" in prog  # glutSolidCylinder
    teapot = prog[prog.index("/* objects[0]"):prog.index("/* objects[1]")]
    order = [teapot.index(s) for s in ("glPushMatrix();", "glTranslatef(1.0f, 2.0f, 3.0f);", "glRotatef(30.0f, 0.0f, 1.0f, 0.0f);",
                                        "glScalef(2.0f, 1.0f, 1.0f);", "glMaterialfv(", "glColor4f(", "glFrontFace(GL_CW);",
                                        "glutSolidTeapot(0.5);", "glFrontFace(GL_CCW);", "glPopMatrix();")]
    assert order == sorted(order)
    cyl = prog[prog.index("/* objects[1]"):]
    assert "glFrontFace(GL_CCW);\n    glutSolidCylinder(0.5, 1.0, 20, 16);" in cyl
    assert "glColor4f(0.25f, 0.5f, 0.75f, 1.0f);" in cyl


def test_projection_rules():
    persp = program_text(load_scene("lightmaterial"))
    assert "gluPerspective(60.0, (GLdouble) w / h, 0.5, 8.0);" in persp
    ortho = program_text(load_scene("light"))
    assert "if (w <= h)\n        glOrtho(-1.5, 1.5, -1.5 * ((GLdouble) h / w), 1.5 * ((GLdouble) h / w), -10.0, 10.0);" in ortho
    assert "else\n        glOrtho(-1.5 * ((GLdouble) w / h), 1.5 * ((GLdouble) w / h), -1.5, 1.5, -10.0, 10.0);" in ortho
    default = snippet_spans(Scene())
    start = next(k for k, s in enumerate(default) if "glOrtho(" in s.text)
    end = next(k for k, s in enumerate(default) if "GL_MODELVIEW" in s.text)
    assert not any(s.field for s in default[start:end + 1])  # the default box is no scene field
    assert "glOrtho(-1.0, 1.0, -1.0 * ((GLdouble) h / w)" in "".join(s.text for s in default)
    assert "no gluLookAt" in "".join(s.text for s in default)


def test_triangles_face_normals_and_colors():
    text = program_text(load_scene("smooth"))
    assert "glBegin(GL_TRIANGLES);" in text and "glEnd();" in text
    assert "glNormal3f(0.0f, 0.0f, 1.0f);   /* face normal */" in text
    assert "glColor4f(0.0f, 1.0f, 0.0f, 1.0f);\n    glVertex3f(25.0f, 5.0f, 0.0f);" in text


# -- snapshots -------------------------------------------------------------------------------


@pytest.mark.parametrize("name", SNAPSHOT_PRESETS)
@pytest.mark.parametrize("kind", ["c", "snippet.c"])
def test_snapshot(name, kind):
    scene = load_scene(name)
    text = program_text(scene) if kind == "c" else snippet_text(scene)
    path = SNAPSHOTS / f"{name}.{kind}"
    if os.environ.get("TUTOR_UPDATE_SNAPSHOTS"):
        SNAPSHOTS.mkdir(exist_ok=True)
        path.write_text(text, encoding="utf-8")
    assert path.is_file(), f"{path} missing: run with TUTOR_UPDATE_SNAPSHOTS=1 and review it"
    assert text == path.read_text(encoding="utf-8"), f"{path} differs: review, then TUTOR_UPDATE_SNAPSHOTS=1"


_ALL_PROGRAMS = """
import sys
import numpy as np
sys.path.insert(0, "tests")
from random_scenes import random_scene
from tutor.codegen import program_text, snippet_text
from tutor.scene import load_scene, presets
scenes = [load_scene(name) for name in sorted(presets.scene_names())]
scenes += [random_scene(np.random.default_rng(seed)) for seed in range(8)]
for scene in scenes:
    sys.stdout.write(program_text(scene) + "\\f" + snippet_text(scene) + "\\f")
"""


def test_program_text_is_deterministic():
    """Every preset's program and snippet (and some random scenes') are the same text in two processes
    with different string hashes (PYTHONHASHSEED), so set or dict order, or ids, cannot leak into them."""
    outs = []
    for seed in ("1", "2"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        proc = subprocess.run([sys.executable, "-c", _ALL_PROGRAMS], capture_output=True, text=True, cwd=ROOT,
                              env=env, timeout=120)
        assert proc.returncode == 0, proc.stderr
        outs.append(proc.stdout)
    assert outs[0].count("\f") == 2 * (len(presets.scene_names()) + 8)
    assert outs[0] == outs[1]


# -- hostile scenes ------------------------------------------------------------------------------


def _toml_str(s: str) -> str:
    out = []
    for ch in s:
        o = ord(ch)
        if ch in '"\\' or o < 0x20 or o == 0x7F:
            out.append(f"\\u{o:04X}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


HOSTILE_NAMES = ["int", "1wood", "*/x/*", "a\nb", 'q"uote', "back\\slash", "??/", "#include", "中文", "main", "light", "mat", "__FILE__", ""]


def _hostile_scene() -> Scene:
    title = " | ".join(HOSTILE)
    lines = [
        f"title = {_toml_str(title)}",
        f"notes = {_toml_str(title + ' ??/')}",
        "size = [64, 48]",
        "[state]\nlighting = true\ndepth_test = true",
        "[[lights]]\nposition = [-3.4028235e38, -1e-50, 1, 0]\ndiffuse = [3.4028235e38, 1e-45, 0.1, 1]",
    ]
    for k, name in enumerate(HOSTILE_NAMES):
        lines.append(f"[materials.{_toml_str(name)}]\ndiffuse = [{0.1 * k}, 0.5, 0.5, 1]\nshininess = {k}")
    for k, name in enumerate(HOSTILE_NAMES):
        lines.append(f"[[objects]]\nshape = \"sphere\"\nradius = 0.1\nmaterial = {_toml_str(name)}\nback_material = {_toml_str(HOSTILE_NAMES[-1 - k])}")
    return parse_scene("\n".join(lines), "hostile.toml")


def test_hostile_scene_text():
    scene = _hostile_scene()
    text = program_text(scene)
    assert "??" not in text.replace("??/", "")  # ... and even "??/" only where we wrote none:
    assert "??/" not in text
    assert "int evil" not in text.split("/*", 1)[0]
    # every comment opens and closes where we put it: no code outside the known lines contains */
    body = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    assert "/*" not in body and "*/" not in body
    assert "#include <stdio.h>\n#define" not in text and "\n#define main" not in text
    # a file holds only float32 values (1e39 is refused at load): nothing overflows to INFINITY
    assert "INFINITY" not in text and "#include <math.h>" not in text
    _check_spans(scene, program_spans(scene))


def _big_triangles_scene() -> Scene:
    rng = np.random.default_rng(3)
    n = 3 * 120  # above the array threshold
    verts = tuple(tuple(float(x) for x in rng.uniform(-1, 1, 3)) for _ in range(n))
    cols = tuple(tuple(float(x) for x in rng.uniform(0, 1, 3)) + (1.0,) for _ in range(n))
    return Scene(size=(40, 30), objects=(Object(shape="triangles", vertices=verts, colors=cols),))


# -- round trip: gcc + Xvfb --------------------------------------------------------------------------

_MISSING = harness.missing_tools()
needs_tools = pytest.mark.skipif(bool(_MISSING), reason=f"missing: {', '.join(_MISSING)}")
N_RANDOM = 6


def _cases() -> dict[str, Scene]:
    cases = {f"preset-{name}": load_scene(name) for name in PRESETS}
    cases["smooth-wide"] = dataclasses.replace(load_scene("smooth"), size=(120, 60))
    cases["light-tall"] = dataclasses.replace(load_scene("light"), size=(50, 100))
    cases["hostile"] = _hostile_scene()
    cases["big-triangles"] = _big_triangles_scene()
    cases["empty"] = Scene(size=(32, 32))
    cases["frames"] = dataclasses.replace(_two_frame_scene(), size=(64, 64))
    for seed in range(N_RANDOM):
        cases[f"random-{seed}"] = dataclasses.replace(random_scene(np.random.default_rng(1000 + seed)), size=(96, 80))
    return cases


@pytest.fixture(scope="session")
def built(tmp_path_factory):
    """Every case compiled and dumped once: name -> image or the exception it raised."""
    if _MISSING:
        pytest.skip(f"missing: {', '.join(_MISSING)}")
    root = tmp_path_factory.mktemp("codegen")
    cases = _cases()
    with harness.Xvfb("2048x2048x24") as display:

        def one(item):
            name, scene = item
            try:
                return name, harness.compile_and_dump(scene, root / name, display=display)
            except Exception as e:  # reported by the test of that case
                return name, e

        with ThreadPoolExecutor(max_workers=2) as pool:
            return dict(pool.map(one, cases.items()))


def _image(built, name) -> np.ndarray:
    result = built[name]
    if isinstance(result, Exception):
        raise result
    return result


@needs_tools
@pytest.mark.parametrize("name", [f"preset-{p}" for p in PRESETS] + ["smooth-wide", "light-tall", "hostile", "big-triangles", "empty", "frames"] + [f"random-{k}" for k in range(N_RANDOM)])
def test_compiles_without_warnings_and_dumps(built, name):
    img = _image(built, name)
    scene = _cases()[name] if name != "hostile" else _hostile_scene()
    w, h = scene.size
    assert img.shape == (h, w, 3) and img.dtype == np.uint8
    if name != "empty":
        assert len(np.unique(img.reshape(-1, 3), axis=0)) > 1, "a blank frame"


@needs_tools
def test_smooth_pixels(built):
    img = _image(built, "preset-smooth").astype(int)
    h, w, _ = img.shape
    # ortho 0..30 on 500 px: vertex (x, y) at column x * w / 30, row h - y * h / 30
    def px(x, y):
        return img[int(round(h - y * h / 30.0)), int(round(x * w / 30.0))]
    assert (px(6, 6) > [200, 0, 0]).all() or px(6, 6)[0] > 200 and px(6, 6)[1] < 40 and px(6, 6)[2] < 40
    r, g, b = px(5.6, 5.3), px(23.5, 5.3), px(5.6, 23.5)
    assert r[0] > 220 and r[1] < 30 and r[2] < 30, r
    assert g[1] > 200 and g[0] < 40 and g[2] < 30, g
    assert b[2] > 200 and b[0] < 40 and b[1] < 40, b
    assert (img[0, 0] == 0).all() and (img[-1, -1] == 0).all() and (px(25, 25) == 0).all()


@needs_tools
def test_smooth_wide_is_widened_in_x(built):
    img = _image(built, "smooth-wide").astype(int)
    h, w, _ = img.shape  # 120 x 60: x spans 0..60
    red = img[int(h - 6 * h / 30), int(6 * w / 60)]
    assert red[0] > 200 and red[1] < 60 and red[2] < 60, red
    assert (img[h // 2, w - 5] == 0).all()  # x = 57.5 is right of the triangle


@needs_tools
def test_light_pixels(built):
    img = _image(built, "preset-light").astype(int)
    h, w, _ = img.shape
    center = img[h // 2, w // 2]
    # normal (0, 0, 1), light (1, 1, 1)/sqrt(3): 0.8 * 0.577 + 0.2 * 0.1 = 0.482 -> 123; no specular (H.n < 1)
    assert np.all(np.abs(center - 123) <= 2), center
    assert (img[0, 0] == 0).all()  # clear color black
    hi = img[int(h / 2 - 0.46 * h / 3), int(w / 2 + 0.46 * w / 3)]  # toward the upper right: the highlight
    assert hi.min() > 200, hi
    tall = _image(built, "light-tall").astype(int)
    assert tall.shape == (100, 50, 3) and (tall[2, 25] == 0).all() and tall[50, 25].min() > 100


@needs_tools
def test_program_rejects_unknown_arguments(tmp_path):
    exe = harness.compile_c(program_text(Scene(size=(8, 8))), tmp_path)
    with harness.Xvfb() as display:
        proc = subprocess.run([str(exe), "--bogus"], capture_output=True, text=True, timeout=30, env={**os.environ, "DISPLAY": display})
    assert proc.returncode == 1 and "usage" in proc.stderr


# -- the CLI ---------------------------------------------------------------------------------------


def test_cli_writes_program_and_snippet(tmp_path, capsys):
    out = tmp_path / "scene.c"
    assert main(["export-c", "light", "-o", str(out)]) == 0
    assert out.read_text(encoding="utf-8") == program_text(load_scene("light"))
    capsys.readouterr()
    scene_file = ROOT / "presets" / "scenes" / "hw5.toml"
    snippet = tmp_path / "snippet.c"
    assert main(["export-c", str(scene_file), "--snippet", "-o", str(snippet)]) == 0
    assert snippet.read_text(encoding="utf-8") == snippet_text(load_scene("hw5"))


def test_cli_prints_to_stdout():
    proc = subprocess.run([sys.executable, "-m", "tutor", "export-c", "lightmaterial", "--snippet"], capture_output=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 0 and proc.stdout.decode("utf-8") == snippet_text(load_scene("lightmaterial"))


def test_cli_bad_scene_is_one_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[[lights]]\nspot_cutoff = 95\n")
    for arg in (str(bad), "no-such-preset"):
        proc = subprocess.run([sys.executable, "-m", "tutor", "export-c", arg, "-o", str(tmp_path / "x.c")], capture_output=True, text=True, cwd=ROOT, timeout=60)
        assert proc.returncode == 1 and proc.stdout == ""
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"{arg}: ") and "Traceback" not in proc.stderr, proc.stderr
    assert not (tmp_path / "x.c").exists()
    proc = subprocess.run([sys.executable, "-m", "tutor", "export-c", "light", "-o", str(tmp_path / "no" / "dir" / "x.c")], capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 1 and len(proc.stderr.strip().splitlines()) == 1 and "Traceback" not in proc.stderr
