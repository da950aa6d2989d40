"""`tutor import-c`: a GLUT C program read into a scene, never compiled or run.

- Round trip: import-c(export-c(scene)) == scene for every preset and for
  random scenes (tests/random_scenes.py), up to what a C program cannot say:
  GLfloat values are float32 (the scene keeps the shortest decimal of each),
  the title and notes live in comments, and without gluLookAt a light's
  eye and world frames are one and the same.
- Real programs of our own in the red book's styles (tests/c_programs/*_style.c):
  compiled as they are with gcc and freeglut, run under Xvfb and grabbed
  (tests/c_grab.py), against `tutor render` of the imported scene: at least
  99.9% of pixels within 1/255 (skipped, with the reason, without gcc, Xvfb
  or the GLUT headers).
- Calls reach scene fields through the field descriptions: every Light,
  Material and LightModel field the descriptions give a GL call is set by a
  generated program and read back.
- Hostile programs: endless loops, deep recursion, huge arrays, syntax errors,
  input at run time, #include outside the program's folder: one line
  `PROGRAM.c:LINE: what`, exit 1, in seconds; unmodelled state warns and the
  import goes on.
"""

from __future__ import annotations

import dataclasses
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from random_scenes import random_scene
from tutor.cimport import CImportError, import_c
from tutor.codegen import program_text
from tutor.scene import (Camera, Light, LightModel, Material, Scene, load_scene, parse_scene, presets, scene_from_dict,
                         scene_to_dict)
from tutor.scene.fields import described

ROOT = Path(__file__).resolve().parent.parent

# -- what a C program can say of a scene -------------------------------------------------------

# The fields export-c writes as GLdouble (gluLookAt, gluPerspective, glOrtho, glClipPlane, GLUT's
# arguments): they come back as they are; every other number is a GLfloat.
_DOUBLE_FIELDS = {"camera", "clip_planes", "args"}


def _as_float32(value):
    """What a GLfloat holds of ``value``, as the shortest decimal of that float32."""
    if isinstance(value, bool) or isinstance(value, int) or value is None or isinstance(value, str):
        return value
    if isinstance(value, float):
        return float(str(np.float32(value)))
    if isinstance(value, tuple):
        return tuple(_as_float32(v) for v in value)
    if dataclasses.is_dataclass(value):
        return dataclasses.replace(value, **{
            f.name: getattr(value, f.name) if f.name in _DOUBLE_FIELDS else _as_float32(getattr(value, f.name))
            for f in dataclasses.fields(value) if f.init})
    return value


#: Scene fields that are no GL state, only the tutor's (a program has none of them).
_NOT_GL = ("title", "notes", "world_view")


def as_loaded(scene: Scene) -> Scene:
    """``scene`` as a file holding it loads (the importer's scenes are)."""
    again, problems = scene_from_dict(scene_to_dict(scene))
    assert again is not None, problems
    return again


def as_program_says(scene: Scene, imported: Scene) -> Scene:
    """``scene`` as its exported program states it (see the module's docstring), as a file holding it loads."""
    s = _as_float32(scene)
    if s.camera.look_at is None:
        s = dataclasses.replace(s, lights=tuple(dataclasses.replace(light, frame="world") for light in s.lights))
    s = dataclasses.replace(s, **{f: getattr(imported, f) for f in _NOT_GL if hasattr(s, f)})
    return as_loaded(s)


def round_trip(scene: Scene, tmp_path: Path, name: str = "scene") -> Scene:
    path = tmp_path / f"{name}.c"
    path.write_text(program_text(scene), encoding="utf-8")
    result = import_c(path)
    assert result.warnings == (), result.warnings
    return result.scene


def _differences(want: Scene, got: Scene) -> str:
    out = []
    for f in dataclasses.fields(want):
        a, b = getattr(want, f.name), getattr(got, f.name)
        if a != b:
            out.append(f"{f.name}:\n  want {a}\n  got  {b}")
    return "\n".join(out)


@pytest.mark.parametrize("name", presets.scene_names())
def test_presets_round_trip(name, tmp_path):
    scene = load_scene(name)
    got = round_trip(scene, tmp_path, name)
    if any(o.shape == "obj" for o in scene.objects):
        # the program holds an OBJ model as arrays, one glBegin loop per .mtl group: it comes back as
        # triangle lists with the groups' materials, which draw the same picture
        from tutor.render.headless import render_scene

        assert all(o.shape == "triangles" for o in got.objects) and len(got.materials) >= 2
        assert np.array_equal(render_scene(got), render_scene(scene))
        return
    want = as_program_says(scene, got)
    assert got == want, _differences(want, got)


@pytest.mark.parametrize("seed", range(40))
def test_random_scenes_round_trip(seed, tmp_path):
    scene = random_scene(np.random.default_rng(seed))
    got = round_trip(scene, tmp_path)
    want = as_program_says(scene, got)
    assert got == want, _differences(want, got)


def test_round_trip_keeps_preset_and_scene_material_names(tmp_path):
    got = round_trip(load_scene("hw5"), tmp_path, "hw5")
    refs = {o.material for o in got.objects}
    assert {"wood", "gold", "ruby"} <= refs
    assert dict(got.materials)["wood"] == load_scene("hw5").material_dict["wood"]


def test_title_comes_from_glutCreateWindow(tmp_path):
    scene = dataclasses.replace(load_scene("light"), title="my lit sphere")
    assert round_trip(scene, tmp_path).title == "my lit sphere"


def test_round_trip_reads_back_as_a_scene_file(tmp_path):
    """The imported scene is a valid scene file: written, read back, the same scene."""
    from tutor.scene import dumps_scene

    got = round_trip(load_scene("two-side"), tmp_path)
    assert parse_scene(dumps_scene(got)) == got


# -- calls reach fields through the descriptions -------------------------------------------------

_PROGRAM = """\
#include <GL/glut.h>
{globals}
void display(void)
{{
{body}
    glutSolidSphere(1.0, 8, 6);
}}
int main(int argc, char **argv)
{{
    glutInit(&argc, argv);
    glutInitWindowSize(64, 64);
    glutCreateWindow("t");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}}
"""


def _import(tmp_path: Path, body: str, globals_: str = "", name: str = "p"):
    path = tmp_path / f"{name}.c"
    path.write_text(_PROGRAM.format(globals=globals_, body=body), encoding="utf-8")
    return import_c(path)


def _values(n: int, base: float) -> list[float]:
    return [base + 0.125 * k for k in range(n)]


def test_every_light_field_with_a_gl_call_is_set_through_its_description(tmp_path):
    sizes = {"color": 4, "vec4": 4, "vec3": 3}
    lines, globals_, want = [], [], {}
    for k, d in enumerate(described(Light)):
        if d.info.call == "glLightfv":
            v = _values(sizes[d.info.kind], 0.25 + k)
            globals_.append(f"GLfloat v{k}[] = {{ {', '.join(map(str, v))} }};")
            lines.append(f"    glLightfv(GL_LIGHT3, {d.info.gl}, v{k});")
            want[d.name] = tuple(v)
        elif d.info.call == "glLightf":
            v = 7.0 + k
            lines.append(f"    glLightf(GL_LIGHT3, {d.info.gl}, {v});")
            want[d.name] = v
    lines.append("    glEnable(GL_LIGHT3);")
    light = _import(tmp_path, "\n".join(lines), "\n".join(globals_)).scene.light(3)
    assert light is not None and light.enabled and light.frame == "world"
    for name, value in want.items():
        assert getattr(light, name) == value, name
    assert len(want) == sum(1 for d in described(Light) if d.info.call in ("glLightf", "glLightfv"))


def test_every_material_and_light_model_field_is_set_through_its_description(tmp_path):
    lines, globals_, want_mat, want_lm = [], [], {}, {}
    for k, d in enumerate(described(Material)):
        if d.info.kind == "color":
            v = _values(4, 0.0625 * k)
            globals_.append(f"GLfloat m{k}[] = {{ {', '.join(map(str, v))} }};")
            lines.append(f"    glMaterialfv(GL_FRONT_AND_BACK, {d.info.gl}, m{k});")
            want_mat[d.name] = tuple(v)
        else:
            lines.append(f"    glMaterialf(GL_FRONT_AND_BACK, {d.info.gl}, 17.5);")
            want_mat[d.name] = 17.5
    for d in described(LightModel):
        if d.info.kind == "color":
            globals_.append("GLfloat lm[] = { 0.5, 0.25, 0.125, 1.0 };")
            lines.append(f"    {d.info.call}({d.info.gl}, lm);")
            want_lm[d.name] = (0.5, 0.25, 0.125, 1.0)
        elif d.info.kind == "bool":
            lines.append(f"    {d.info.call}({d.info.gl}, GL_TRUE);")
            want_lm[d.name] = True
        else:
            value, gl = d.info.choices[-1]
            lines.append(f"    {d.info.call}({d.info.gl}, {gl});")
            want_lm[d.name] = value
    scene = _import(tmp_path, "\n".join(lines), "\n".join(globals_)).scene
    assert scene.objects[0].material == Material(**want_mat)
    assert scene.light_model == LightModel(**want_lm)


def test_a_value_gl_rejects_is_ignored_with_a_warning(tmp_path):
    result = _import(tmp_path, "    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95.0);\n    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0);")
    assert result.scene.light(0).spot_cutoff == 30.0
    assert result.warnings == (f"{tmp_path / 'p.c'}:5: warning: glLightf GL_SPOT_CUTOFF: 95 is outside 0..90 "
                               "(or 180) (GL_INVALID_VALUE); ignored",)


def test_unmodelled_state_warns_naming_the_line_and_goes_on(tmp_path):
    result = _import(tmp_path, "    glEnable(GL_ALPHA_TEST);\n    glAlphaFunc(GL_GREATER, 0.3);\n    glEnable(GL_TEXTURE_2D);\n"
                               "    glEnable(GL_BLEND);\n    glEnable(GL_LIGHTING);")
    lines = [w.split(":")[1] for w in result.warnings]
    assert lines == ["5", "6", "7", "8"], result.warnings
    assert "alpha test" in result.warnings[0] and "textures" in result.warnings[2] and "blending" in result.warnings[3]
    assert result.scene.state.lighting and result.scene.objects[0].shape == "sphere"


def test_gl_defaults_set_again_do_not_warn_and_others_do(tmp_path):
    quiet = _import(tmp_path, "    glDepthFunc(GL_LESS);\n    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);", name="q")
    assert quiet.warnings == ()
    assert quiet.scene.state.depth_func == "less" and quiet.scene.objects[0].polygon_mode is None
    # modelled: the scene's depth function, an object's polygon mode (tests/test_object_state.py draws them)
    modelled = _import(tmp_path, "    glDepthFunc(GL_GREATER);\n    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);", name="m")
    assert modelled.warnings == ()
    assert modelled.scene.state.depth_func == "greater" and modelled.scene.objects[0].polygon_mode == "line"
    loud = _import(tmp_path, "    glDepthFunc(GL_GREATER);\n    glPolygonMode(GL_FRONT, GL_POINT);", name="l")
    assert [w.split(": warning: ")[1].split(":")[0] for w in loud.warnings] == ["glPolygonMode"]


def test_program_structure_is_followed(tmp_path):
    """Functions with arguments, arrays, loops with known bounds, if/else, #define, casts."""
    body = """
    int i;
    for (i = 0; i < N; i++) {
        if (i % 2 == 0)
            place((float) i * 1.5f, 0.5);
        else
            place((float) -i, (double) i / 4);
    }"""
    globals_ = """
#define N 4
static void place(float x, double y)
{
    glPushMatrix();
    glTranslatef(x, y, 0);
    glutSolidCube(0.5 + x / 8);
    glPopMatrix();
}"""
    scene = _import(tmp_path, body, globals_).scene
    cubes = [o for o in scene.objects if o.shape == "cube"]
    assert [o.transform[0].values for o in cubes] == [(0.0, 0.5, 0.0), (-1.0, 0.25, 0.0), (3.0, 0.5, 0.0),
                                                      (-3.0, 0.75, 0.0)]
    assert [o.arg("size") for o in cubes] == [0.5, 0.375, 0.875, 0.125]


def test_display_lists_and_immediate_mode(tmp_path):
    body = """
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glColor3f(1, 0, 0); glVertex3f(0, 0, 0);
    glVertex3f(1, 0, 0); glVertex3f(1, 1, 0); glVertex3f(0, 1, 0);
    glEnd();
    glEndList();
    glTranslatef(2, 0, 0);
    glCallList(list);
    glCallList(list);"""
    objects = _import(tmp_path, body).scene.objects
    quads = [o for o in objects if o.shape == "triangles"]
    assert len(quads) == 2 and all(len(o.vertices) == 6 for o in quads)
    assert quads[0].transform == quads[1].transform and quads[0].transform[0].values == (2.0, 0.0, 0.0)
    assert quads[0].color == (1.0, 0.0, 0.0, 1.0) and quads[0].normals[0] == (0.0, 0.0, 1.0)


# -- real programs, against the real pipeline ------------------------------------------------------

PROGRAMS = sorted((ROOT / "tests" / "c_programs").glob("*_style.c"))


@pytest.mark.parametrize("program", PROGRAMS, ids=lambda p: p.stem)
def test_real_program_window_equals_tutor_render(program, display, tmp_path):
    import c_grab
    from tutor.render.headless import render_scene

    window = c_grab.grab(c_grab.build(program, tmp_path), display)
    result = import_c(program)
    scene = result.scene
    mine = render_scene(scene)
    assert mine.shape == window.shape
    background = np.round(np.array(scene.clear_color[:3]) * 255)
    drawn = np.any(np.abs(window.astype(int) - background) > 8, axis=2).mean()
    assert drawn > 0.05, f"{program.name}: the window shows almost nothing ({drawn:.1%} drawn)"
    close = (np.abs(window.astype(int) - mine.astype(int)).max(axis=2) <= 1).mean()
    assert close >= 0.999, f"{program.name}: {close:.4%} of pixels within 1/255"


def test_real_programs_cover_the_styles():
    styles = {p.stem.removesuffix("_style") for p in PROGRAMS}
    assert styles >= {"light", "material", "teapots", "movelight", "colormat", "scene", "smooth"}


def test_movelight_light_is_moved_into_the_world_frame():
    scene = import_c(ROOT / "tests" / "c_programs" / "movelight_style.c").scene
    light = scene.light(0)
    assert light.frame == "world" and scene.camera.look_at is not None
    # glRotated(40, 1, 0, 0) of (0, 0, 1.5, 1): y = -1.5 sin 40, z = 1.5 cos 40
    assert light.position == pytest.approx((0.0, -1.5 * np.sin(np.radians(40)), 1.5 * np.cos(np.radians(40)), 1.0))


# -- hostile programs ---------------------------------------------------------------------------------

HOSTILE = {
    "endless-loop": ("int main(void) { int i = 0; for (;;) { i++; } return 0; }", 1, "evaluation steps"),
    "while-forever": ("int main(void) { while (1) ; return 0; }", 1, "evaluation steps"),
    "deep-recursion": ("int f(int n) { return f(n + 1) + 1; }\nint main(void) { return f(0); }", 1, "recursion deeper"),
    "huge-array": ("float big[100000000];\nint main(void) { return 0; }", 1, "1,000,000 elements"),
    "huge-local-array": ("int main(void) {\n  double a[50000][50000];\n  return 0; }", 2, "1,000,000 elements"),
    "syntax-error": ("int main(void) {\n  int x = ;\n  return 0; }", 2, "syntax error"),
    "missing-brace": ("int main(void) {\n  return 0;\n", 2, "syntax error: at end of input"),
    "scanf": ("#include <stdio.h>\nint main(void) { int n;\n scanf(\"%d\", &n); return 0; }", 3, "input read at run time"),
    "loop-bound-by-input": ("#include <stdio.h>\nint main(void) { int i;\n for (i = 0; i < getchar(); i++) ; return 0; }", 3,
                            "input read at run time"),
    "rand": ("#include <stdlib.h>\nint main(void) {\n return rand(); }", 3, "known only at run time"),
    "absolute-include": ('#include "/etc/passwd"\nint main(void) { return 0; }', 1, "refused"),
    "parent-include": ('#include "../secret.h"\nint main(void) { return 0; }', 1, "refused"),
    "system-include": ("#include <sys/socket.h>\nint main(void) { return 0; }", 1, "refused"),
    "macro-include": ('#define F "/etc/passwd"\n#include F\nint main(void) { return 0; }', 2, "refused"),
    "hidden-include": ('/* a */ # /* b */ include \\\n"/etc/passwd"\nint main(void) { return 0; }', 1, "refused"),
    "digraph-include": ('%:include "/etc/passwd"\nint main(void) { return 0; }', 1, "refused"),
    "huge-tessellation": ("#include <GL/glut.h>\nvoid d(void) {\n  glutSolidSphere(1.0, 1e9, 5); }\n"
                          "int main(void) { glutDisplayFunc(d); glutMainLoop(); return 0; }", 3,
                          "objects[0].slices: 1000000000 is outside 1..4096"),
    "undeclared": ("int main(void) {\n  return y; }", 2, "y is not declared"),
    "unknown-function": ("int main(void) {\n  system(\"rm -rf /\"); return 0; }", 2, "does not define"),
    "out-of-bounds": ("int a[3];\nint main(void) {\n  a[7] = 1; return 0; }", 3, "outside the array"),
    "division-by-zero": ("int main(void) { int z = 0;\n  return 1 / z; }", 2, "division by zero"),
    "no-main": ("int x;", 0, "no main()"),
    "exit-before-loop": ("#include <stdlib.h>\nint main(void) {\n  exit(0); }", 3, "exits before glutMainLoop"),
    "no-display": ("#include <GL/glut.h>\nint main(void) { glutMainLoop(); return 0; }", 2, "no glutDisplayFunc"),
    "deep-expression": ("int main(void) { return " + "(" * 3000 + "1" + ")" * 3000 + "; }", None, "nested too deeply"),
}


@pytest.mark.parametrize("name", list(HOSTILE))
def test_hostile_program_gives_one_line(name, tmp_path):
    source, line, what = HOSTILE[name]
    path = tmp_path / f"{name}.c"
    path.write_text(source, encoding="utf-8")
    t0 = time.perf_counter()
    with pytest.raises(CImportError) as caught:
        import_c(path, shown=f"{name}.c")
    assert time.perf_counter() - t0 < 30
    message = str(caught.value)
    assert "\n" not in message and what in message, message
    if line is not None:
        assert message.startswith(f"{name}.c:{line}: " if line else f"{name}.c: "), message


def test_local_include_of_the_programs_folder_is_read(tmp_path):
    (tmp_path / "colors.h").write_text("#define RED 0.75\n", encoding="utf-8")
    result = _import(tmp_path, "    glColor3f(RED, 0, 0);", '#include "colors.h"')
    assert result.scene.objects[0].color == (0.75, 0.0, 0.0, 1.0)


def test_cli_writes_the_scene_and_reports_errors_in_one_line(tmp_path):
    out = tmp_path / "light.toml"
    program = ROOT / "tests" / "c_programs" / "light_style.c"
    done = subprocess.run([sys.executable, "-m", "tutor", "import-c", str(program), "-o", str(out)], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert load_scene(out) == parse_scene(out.read_text(encoding="utf-8"))
    assert load_scene(out).objects[0].arg("slices") == 32

    bad = tmp_path / "loop.c"
    bad.write_text("int main(void) {\n  for (;;) ;\n}\n", encoding="utf-8")
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "tutor", "import-c", str(bad)], cwd=ROOT, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 1 and done.stdout == ""
    assert done.stderr.count("\n") == 1 and done.stderr.startswith(f"{bad}:2: "), done.stderr
    assert time.perf_counter() - t0 < 30


def test_never_compiles_or_runs(tmp_path, monkeypatch):
    """The importer starts no program at all: the preprocessor is Python's (pcpp)."""
    started = []
    real = subprocess.Popen.__init__

    def spy(self, cmd, *a, **kw):
        started.append(str(cmd))
        return real(self, cmd, *a, **kw)

    monkeypatch.setattr(subprocess.Popen, "__init__", spy)
    import_c(ROOT / "tests" / "c_programs" / "teapots_style.c")
    assert started == []


def test_camera_kinds(tmp_path):
    persp = _import(tmp_path, "", name="a")
    assert persp.scene.camera == Camera(ortho=(-1.0, 1.0, -1.0, 1.0, 1.0, -1.0))  # no projection: GL's identity
    frustum = _import(tmp_path, "    glMatrixMode(GL_PROJECTION);\n    glFrustum(-1, 1, -1, 1, 1, 10);\n"
                                "    glMatrixMode(GL_MODELVIEW);", name="b").scene.camera
    assert frustum.perspective.fovy == pytest.approx(90.0) and frustum.perspective.near == 1.0


# -- File -> Open takes a .c ------------------------------------------------------------------------


def _app(tmp_path):
    from tutor.app.main import App

    return App(load_scene("lightmaterial"), "lightmaterial", config=tmp_path / "config", use_ini=False)


def test_window_opens_a_c_program_and_never_saves_over_it(tmp_path):
    program = tmp_path / "fog.c"
    program.write_text(_PROGRAM.format(globals="", body="    glEnable(GL_BLEND);\n    glEnable(GL_LIGHTING);"),
                       encoding="utf-8")
    app = _app(tmp_path)
    assert app.open(str(program))
    assert app.doc.scene == import_c(program).scene
    assert any("GL_BLEND" in n and f"{program}:5:" in n for n in app.ui.notices)
    assert app.doc.path is None and app.ui.save_path == str(tmp_path / "fog.toml")
    assert not app.save(None, ask=True) and app.ui.popup == "Save scene as"
    assert program.read_text(encoding="utf-8").startswith("#include <GL/glut.h>")


def test_window_shows_why_a_c_program_cannot_be_opened(tmp_path):
    program = tmp_path / "loop.c"
    program.write_text("int main(void) {\n  while (1) ;\n}\n", encoding="utf-8")
    app = _app(tmp_path)
    before = app.doc.scene
    assert not app.open(str(program))
    assert app.doc.scene is before and app.ui.popup == "Cannot open"
    assert len(app.ui.file_problems) == 1 and app.ui.file_problems[0].startswith(f"{program}:2: ")


def test_structures_enums_quadrics_and_apple_headers(tmp_path):
    """What students' own programs use beyond the red book: a material struct (copied by value,
    reached through a pointer, designated initializers), enum constants, a GLU quadric, the
    macOS header names."""
    program = tmp_path / "hw.c"
    program.write_text(r'''
#ifdef __APPLE__
#include <GLUT/glut.h>
#else
#include <GL/glut.h>
#endif
#include <time.h>
typedef struct { GLfloat ambient[4], diffuse[4]; GLfloat shininess; } Mat;
enum shape { BALL, BOX = 3, POT };
Mat gold = { {0.25, 0.2, 0.07, 1}, {0.75, 0.6, 0.23, 1}, 51.2 };
Mat mats[2] = { { .shininess = 77, .diffuse = {0, 0.5, 0, 1} } };
GLUquadricObj *quad;
static void apply(const Mat *m)
{
    glMaterialfv(GL_FRONT, GL_AMBIENT, m->ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, m->diffuse);
    glMaterialf(GL_FRONT, GL_SHININESS, m->shininess);
}
static void draw(enum shape s)
{
    if (s == BALL) gluSphere(quad, 0.5, 12, 8);
    else if (s == BOX) glutSolidCube(1);
    else glutSolidTeapot(0.5);
}
void display(void)
{
    Mat mine = gold;
    mine.shininess = 5;
    apply(&mine); draw(BALL);
    apply(&gold); draw(BOX);
    apply(&mats[0]); draw(POT);
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    quad = gluNewQuadric();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
''', encoding="utf-8")
    result = import_c(program, shown="hw.c")
    objects = result.scene.objects
    assert [o.shape for o in objects] == ["glu_sphere", "cube", "teapot"]
    assert objects[0].args == (("radius", 0.5), ("slices", 12), ("stacks", 8), ("quadric_normals", "smooth"),
                               ("orientation", "outside"))
    assert [o.material.shininess for o in objects] == pytest.approx([5.0, 51.2, 77.0], rel=1e-7)
    assert objects[1].material.diffuse == pytest.approx((0.75, 0.6, 0.23, 1.0), rel=1e-7)
    assert objects[2].material.diffuse == (0.0, 0.5, 0.0, 1.0) and objects[2].material.ambient == (0.0, 0.0, 0.0, 0.0)
    assert result.warnings == ()


def test_a_matrix_multiplied_in_is_decomposed_into_transforms(tmp_path):
    from tutor.cimport.matrices import of_op

    rng = np.random.default_rng(5)
    m = np.eye(4)
    m[:3, :3] = rng.normal(0, 1, (3, 3))
    m[:3, 3] = rng.normal(0, 2, 3)
    column_major = ", ".join(repr(float(x)) for x in m.T.reshape(-1))
    scene = _import(tmp_path, f"    GLdouble m[16] = {{ {column_major} }};\n    glMultMatrixd(m);").scene
    product = np.eye(4)
    for t in scene.objects[0].transform:
        product = product @ of_op((t.kind, t.values))
    assert np.allclose(product, m, atol=1e-9)


def test_gluLookAt_on_the_projection_matrix_warns_and_becomes_the_camera(tmp_path):
    body = ("    glMatrixMode(GL_PROJECTION);\n    glLoadIdentity();\n    gluPerspective(45, 1, 1, 20);\n"
            "    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);\n    glMatrixMode(GL_MODELVIEW);\n    glEnable(GL_LIGHT0);")
    result = _import(tmp_path, body)
    assert result.scene.camera.look_at.eye == (0.0, 0.0, 5.0) and result.scene.camera.perspective.fovy == 45.0
    assert result.scene.light(0).frame == "eye"
    assert any("GL_PROJECTION" in w for w in result.warnings)


def test_a_path_that_is_no_regular_file_is_refused_at_once(tmp_path):
    import os

    cases = [(tmp_path, "not a regular file (a directory)"), (tmp_path / "no.c", "no such file")]
    if hasattr(os, "mkfifo"):
        os.mkfifo(tmp_path / "fifo.c")
        cases.append((tmp_path / "fifo.c", "not a regular file (a FIFO)"))
    for path, what in cases:
        with pytest.raises(CImportError) as caught:
            import_c(path, shown="p.c")
        assert str(caught.value) == f"p.c: {what}"


def test_push_and_pop_attrib_restore_what_their_bits_save(tmp_path):
    body = """
    GLfloat red[] = { 1, 0, 0, 1 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColor3f(0, 0, 1);
    glPushAttrib(GL_LIGHTING_BIT | GL_CURRENT_BIT);
    glDisable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glColor3f(1, 1, 0);
    glutSolidCube(0.1);
    glPopAttrib();
    glPushAttrib(GL_POLYGON_BIT);
    glEnable(GL_DEPTH_TEST);
    glFrontFace(GL_CW);
    glPopAttrib();"""
    objects = _import(tmp_path, body).scene.objects
    marker, sphere = objects
    assert marker.lighting is False and marker.color == (1.0, 1.0, 0.0, 1.0)  # drawn unlit, with its glColor
    assert sphere.lighting is None  # the scene's: GL_LIGHTING on again after glPopAttrib
    assert sphere.material is None and sphere.color == (0.0, 0.0, 1.0, 1.0) and sphere.front_face == "ccw"
    assert _import(tmp_path, body, name="q").scene.state.depth_test  # not a GL_POLYGON_BIT state
