"""GLU's quadrics, glRect and vertex arrays against the real thing: Mesa's libGLU and real GLUT windows.

* tutor.geometry.glu against libGLU in GL feedback (tests/glu_capture.py, under a private Xvfb):
  every case at several slices/stacks/loops, each normals mode and both orientations; the same
  triangles in the same order, every corner's position and normal within 1e-5, and flat-shaded
  pictures of libGLU's drawing and of the mesh identical (the provoking vertex).
* C programs compiled with gcc + freeglut + libGLU, run under Xvfb: their window against
  ``tutor render`` of their import (99.9% of pixels within 1/255), and the export of that
  import compiled and run against the same render.
"""
from __future__ import annotations

import ctypes.util
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import tutor.geometry as geo
from tutor.cimport import import_c
from tutor.geometry import glu

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

import codegen_harness as harness  # noqa: E402
from test_geometry_freeglut import TOL, _MISSING as _ORACLE_MISSING, _start_xvfb, compare  # noqa: E402

_MISSING = _ORACLE_MISSING + ([] if ctypes.util.find_library("GLU") else ["libGLU"])

_SHAPES = {  # key -> (scene shape, GLU's arguments)
    "sphere": ("glu_sphere", [1.0, 20, 16]),
    "sphere-coarse": ("glu_sphere", [0.7, 5, 3]),
    "sphere-one-stack": ("glu_sphere", [0.5, 4, 1]),
    "sphere-clamped": ("glu_sphere", [1.0, 250, 6]),  # GLU draws 239 slices
    "cylinder": ("glu_cylinder", [1.0, 0.5, 2.0, 12, 3]),
    "cone": ("glu_cylinder", [0.6, 0.0, 1.0, 7, 1]),
    "disk": ("glu_disk", [0.0, 1.0, 10, 3]),
    "annulus": ("glu_disk", [0.3, 1.0, 9, 2]),
    "partial": ("glu_partial_disk", [0.0, 1.0, 10, 2, 30.0, 135.0]),
    "partial-negative": ("glu_partial_disk", [0.2, 1.2, 6, 1, 10.0, -200.0]),
}
CASES = [(f"{key}-{normals}-{orientation}", shape, args + [normals, orientation])
         for key, (shape, args) in _SHAPES.items()
         for normals in glu.NORMALS for orientation in glu.ORIENTATIONS
         if key != "sphere-clamped" or (normals, orientation) == ("smooth", "outside")]
CASE_IDS = [c[0] for c in CASES]


def _mesh(shape: str, args: list) -> geo.Mesh:
    from tutor.scene.model import SHAPE_ARGS

    names = [name for name, _ in SHAPE_ARGS[shape]]
    return geo.mesh_for(shape, **dict(zip(names, args)))


@pytest.fixture(scope="module")
def glu_capture(tmp_path_factory):
    if _MISSING:
        pytest.skip(f"needs {', '.join(_MISSING)} for the libGLU oracle")
    tmp = tmp_path_factory.mktemp("glu")
    cases_file = tmp / "cases.json"
    cases_file.write_text(json.dumps([{"key": k, "shape": s, "args": a} for k, s, a in CASES]))
    meshes = {}
    for key, shape, args in CASES:
        mesh = _mesh(shape, args)
        meshes.update({f"{key}/positions": mesh.positions, f"{key}/normals": mesh.normals,
                       f"{key}/indices": mesh.indices})
    np.savez(tmp / "meshes.npz", **meshes)
    out_file = tmp / "capture.npz"
    xvfb, display = _start_xvfb()
    try:
        env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
        env["DISPLAY"] = display
        env["PYTHONPATH"] = os.pathsep.join([str(ROOT), str(HERE), env.get("PYTHONPATH", "")])
        run = subprocess.run([sys.executable, str(HERE / "glu_capture.py"), str(cases_file), str(out_file),
                              str(tmp / "meshes.npz")], env=env, capture_output=True, text=True, timeout=120)
    finally:
        xvfb.terminate()
        try:
            xvfb.wait(timeout=10)
        except subprocess.TimeoutExpired:
            xvfb.kill()
    assert run.returncode == 0, f"libGLU capture failed:\n{run.stdout}\n{run.stderr}"
    with np.load(out_file) as data:
        return {k: data[k] for k in data.files}


@pytest.mark.parametrize("key,shape,args", CASES, ids=CASE_IDS)
def test_quadric_matches_libglu(glu_capture, key, shape, args):
    mesh = _mesh(shape, args)
    assert np.all(glu_capture[f"{key}/count"] == 3), "libGLU drew a polygon that is not a triangle (clipped?)"
    result = compare(mesh, glu_capture[f"{key}/pos"], glu_capture[f"{key}/nrm"])
    assert not result["problems"], "; ".join(result["problems"])
    theirs, ours = glu_capture[f"{key}/flat_glut"], glu_capture[f"{key}/flat_mesh"]
    t = mesh.triangle_vertices().astype(np.float64)
    if np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1).sum() > 1e-6:  # (one stack: no area)
        assert (np.abs(theirs[..., :3].astype(int) - 128).max(axis=-1) > 1).sum() > 50, "nothing was drawn"
    differing = int((theirs != ours).any(axis=-1).sum())
    assert differing == 0, f"{differing} pixels of the flat-shaded pictures differ"


def test_parity_report(glu_capture):
    """Every case's worst difference, printed (see with -s)."""
    rows, worst = [], 0.0
    for key, shape, args in CASES:
        r = compare(_mesh(shape, args), glu_capture[f"{key}/pos"], glu_capture[f"{key}/nrm"])
        worst = max(worst, r["pos_err"], r["nrm_err"])
        rows.append(f"{key:34s} triangles {_mesh(shape, args).triangle_count:5d}  pos {r['pos_err']:.2e}  "
                    f"nrm {r['nrm_err']:.2e}")
    print("\nlibGLU parity (max abs difference):\n" + "\n".join(rows))
    assert worst <= TOL, worst


def test_comparison_catches_the_other_quad_split(glu_capture):
    """The check can fail: the cylinder's quads split the other way (same area, same provoking vertex)."""
    key, shape, args = next(c for c in CASES if c[0] == "cylinder-smooth-outside")
    mesh = _mesh(shape, args)
    idx = mesh.indices.reshape(-1, 2, 3).copy()
    a, b = idx[:, 0].copy(), idx[:, 1].copy()  # (v2, v0, v3), (v0, v1, v3) -> (v0, v1, v2), (v2, v1, v3)
    idx[:, 0] = np.stack([a[:, 1], b[:, 1], a[:, 0]], axis=1)
    idx[:, 1] = np.stack([a[:, 0], b[:, 1], b[:, 2]], axis=1)
    other = geo.Mesh(mesh.positions, mesh.normals, idx.reshape(-1, 3), "ccw")
    assert compare(other, glu_capture[f"{key}/pos"], glu_capture[f"{key}/nrm"])["problems"]


# --- what the scene and the geometry say without GL -------------------------------------------


def test_triangle_counts_agree_with_the_budget():
    from tutor.scene.budget import triangles_of
    from tutor.scene.model import SHAPE_ARGS

    for _key, shape, args in CASES:
        names = [name for name, _ in SHAPE_ARGS[shape]]
        assert _mesh(shape, args).triangle_count == triangles_of(shape, dict(zip(names, args)))


@pytest.mark.parametrize("shape,args,what", [
    ("glu_sphere", dict(slices=1), "slices must be >= 2"),
    ("glu_cylinder", dict(base_radius=-1.0), "base_radius must be >= 0"),
    ("glu_cylinder", dict(base_radius=1.0, top_radius=1.0, height=0.0), "no side"),
    ("glu_disk", dict(outer=0.0), "outer must be > 0"),
    ("glu_partial_disk", dict(loops=0), "loops must be >= 1"),
    ("glu_sphere", dict(quadric_normals="bumpy"), "quadric_normals must be one of smooth, flat, none"),
])
def test_bad_arguments_name_what_is_wrong(shape, args, what):
    with pytest.raises(geo.GeometryError, match=what):
        geo.mesh_for(shape, **args)


def test_a_disk_with_its_hole_wider_than_itself_draws_nothing_as_glu():
    from tutor.render.headless import render_scene
    from tutor.scene.io import parse_scene

    mesh = geo.mesh_for("glu_partial_disk", inner=2.0, outer=1.0)
    assert mesh.triangle_count == 1 and not mesh.positions.any()  # one zero-area triangle: no pixel
    scene = parse_scene('format = 1\n[[objects]]\nshape = "glu_disk"\ninner = 2.0\nouter = 1.0\n')
    assert not render_scene(scene, size=(16, 16)).any()


def test_scene_file_round_trip_and_refusals():
    from tutor.scene.io import SceneError, dumps_scene, parse_scene

    text = """format = 1
[[objects]]
shape = "glu_cylinder"
base_radius = 0.5
top_radius = 0.0
height = 2.0
slices = 9
quadric_normals = "flat"
orientation = "inside"
[[objects]]
shape = "glu_partial_disk"
inner = 0.25
sweep = -120.0
"""
    scene = parse_scene(text)
    assert scene.objects[0].arg_dict == {"base_radius": 0.5, "top_radius": 0.0, "height": 2.0, "slices": 9,
                                         "stacks": 1, "quadric_normals": "flat", "orientation": "inside"}
    assert scene.objects[1].arg("start") == 0.0 and scene.objects[1].arg("sweep") == -120.0
    assert parse_scene(dumps_scene(scene)) == scene
    for bad, message in (('slices = 9', "objects[0].slices: 1 is outside 2..4096"),
                         ('orientation = "inside"', "objects[0].orientation: 'out' is not one of"),
                         ('sweep = -120.0', "objects[1].sweep: -400 is outside -360..360")):
        broken = text.replace(bad, {"slices = 9": "slices = 1", 'orientation = "inside"': 'orientation = "out"',
                                    "sweep = -120.0": "sweep = -400.0"}[bad])
        with pytest.raises(SceneError, match=re.escape(message)):
            parse_scene(broken)


def test_import_keeps_each_quadrics_state_and_warns_of_lines(tmp_path):
    program = tmp_path / "q.c"
    program.write_text(r'''#include <GL/glut.h>
GLUquadric *a, *b;
void display(void)
{
    gluSphere(a, 1.0, 8, 4);
    gluQuadricDrawStyle(b, GLU_LINE);
    gluCylinder(b, 1.0, 0.5, 2.0, 6, 2);
    gluDisk(b, 0.0, 1.0, 1, 1);
    glNormal3f(1.0f, 0.0f, 0.0f);
    gluPartialDisk(a, 0.0, 1.0, 6, 1, 0.0, 90.0);
    gluSphere(b, 0.0, 8, 4);
    gluDisk(b, 1.5, 1.0, 8, 1);
    gluCylinder(b, 1.0, 1.0, 1.0, 500, 5000);
    gluSphere(b, 1.0, 500, 300);
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    a = gluNewQuadric();
    b = gluNewQuadric();
    gluQuadricNormals(a, GLU_NONE);
    gluQuadricOrientation(b, GLU_INSIDE);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
''', encoding="utf-8")
    result = import_c(program, shown="q.c")
    objects = result.scene.objects
    assert [o.shape for o in objects] == ["glu_sphere", "glu_cylinder", "glu_partial_disk", "glu_sphere"]
    assert [(o.arg("quadric_normals"), o.arg("orientation")) for o in objects] == [
        ("none", "outside"), ("smooth", "inside"), ("none", "outside"), ("smooth", "inside")]
    assert (objects[3].arg("slices"), objects[3].arg("stacks")) == (239, 239)  # what GLU draws
    assert [o.draw_style for o in objects] == [None, "line", None, "line"]  # drawn as GLU's lines
    assert result.warnings == (
        "q.c:8: warning: gluDisk: slices must be >= 2 (GLU draws nothing otherwise), got 1; not drawn",
        "q.c:10: warning: gluPartialDisk: with this quadric's normals GLU leaves vertices on the current normal "
        "(1.0, 0.0, 0.0); the scene takes GL's initial (0, 0, 1)",
        "q.c:11: warning: gluSphere: radius 0 must be > 0; not drawn",
        "q.c:12: warning: gluDisk: inner 1.5 is more than outer 1 (GLU_INVALID_VALUE: GLU draws nothing); not drawn",
        "q.c:13: warning: gluCylinder: stacks 5000 is over the scene's 4096; not drawn",
    )


# --- real programs: gcc + freeglut + libGLU windows --------------------------------------------

#: program -> the shapes its import must have
PROGRAMS = {
    HERE / "c_programs" / "glu_shapes.c": {"glu_sphere", "glu_cylinder", "glu_partial_disk", "triangles"},
    HERE / "c_programs" / "glu_shapes_flat.c": {"glu_sphere", "glu_cylinder", "glu_disk", "triangles"},
    HERE / "c_programs" / "vertex_arrays.c": {"triangles"},
    HERE / "c_corpus" / "redbook_varray.c": {"triangles"},  # the redbook's, as found (glDrawArrays of GL_INT)
}


def _close(a: np.ndarray, b: np.ndarray) -> float:
    return float((np.abs(a.astype(int) - b.astype(int)).max(axis=2) <= 1).mean())


@pytest.mark.parametrize("program", list(PROGRAMS), ids=lambda p: p.stem)
def test_program_window_equals_render_of_its_import_and_of_its_export(program, display, tmp_path):
    import c_grab
    from tutor.render.headless import render_scene

    window = c_grab.grab(c_grab.build(program, tmp_path), display)
    result = import_c(program)
    assert result.warnings == ()
    scene = result.scene
    shapes = {o.shape for o in scene.objects}
    assert shapes == PROGRAMS[program], shapes
    mine = render_scene(scene)
    background = np.round(np.array(scene.clear_color[:3]) * 255)
    drawn = np.any(np.abs(window.astype(int) - background) > 8, axis=2).mean()
    assert drawn > 0.05, f"{program.name}: the window shows almost nothing ({drawn:.1%} drawn)"
    assert _close(window, mine) >= 0.999, f"{program.name}: {_close(window, mine):.4%} of pixels within 1/255"
    exported = harness.compile_and_dump(scene, tmp_path / "export", display=display)
    assert _close(exported, mine) >= 0.999, f"export of {program.name}: {_close(exported, mine):.4%} within 1/255"


def _program(tmp_path: Path, body: str, globals_: str = "") -> Path:
    path = tmp_path / "p.c"
    path.write_text("#include <GL/glut.h>\n" + globals_ + "\nvoid display(void)\n{\n" + body + "\n}\n"
                    "int main(int argc, char **argv)\n{\n    glutInit(&argc, argv);\n"
                    "    glutDisplayFunc(display);\n    glutMainLoop();\n    return 0;\n}\n", encoding="utf-8")
    return path


def test_vertex_arrays_read_rows_strides_and_indices_as_gl_does(tmp_path):
    globals_ = """
GLfloat rows[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
GLfloat mixed[] = {9, 9, 0, 0, 1,  9, 9, 2, 0, 1,  9, 9, 2, 2, 1};
GLushort idx[] = {3, 2, 0};
GLdouble wrong[] = {0, 0, 0, 1, 0, 0, 1, 1, 0};
"""
    body = """
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, rows);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, idx);
    glVertexPointer(3, GL_FLOAT, 5 * sizeof(GLfloat), &mixed[2]);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDrawArrays(GL_TRIANGLES, 1, 3);
    glVertexPointer(3, GL_FLOAT, 0, wrong);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3);"""
    result = import_c(_program(tmp_path, body, globals_), shown="p.c")
    objects = result.scene.objects
    assert [o.vertices for o in objects] == [((0.0, 1.0, 0.0), (1.0, 1.0, 0.0), (0.0, 0.0, 0.0)),
                                             ((0.0, 0.0, 1.0), (2.0, 0.0, 1.0), (2.0, 2.0, 1.0))]
    assert result.warnings == (
        "p.c:16: warning: glDrawArrays: element 3 of the vertex array reads past the end of the array; not drawn",
        "p.c:18: warning: glDrawArrays: the vertex array is read as GL_FLOAT but the program's array holds doubles; "
        "not drawn",
        "p.c:20: warning: glDrawArrays with GL_VERTEX_ARRAY disabled draws nothing",
    )


def test_array_element_sets_the_current_color_and_draw_arrays_keeps_it(tmp_path):
    globals_ = """
GLfloat v[] = {0, 0, 1, 0, 0, 1};
GLubyte c[] = {255, 0, 0,  0, 255, 0,  0, 0, 255};
"""
    body = """
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, c);
    glColor3f(0.5f, 0.5f, 0.5f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnableClientState(GL_COLOR_ARRAY);
    glBegin(GL_TRIANGLES);
    glArrayElement(0); glArrayElement(1); glArrayElement(2);
    glEnd();
    glDisableClientState(GL_COLOR_ARRAY);
    glBegin(GL_TRIANGLES);
    glArrayElement(0); glArrayElement(1); glArrayElement(2);
    glEnd();"""
    objects = import_c(_program(tmp_path, body, globals_)).scene.objects
    red, green, blue, grey = (1.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0), (0.5, 0.5, 0.5, 1.0)
    assert [o.colors or (o.color,) * 3 for o in objects] == [(red, green, blue), (grey, grey, grey),
                                                             (red, green, blue), (blue, blue, blue)]


def test_export_of_every_normals_mode_and_orientation_draws_what_the_tutor_draws(display, tmp_path):
    """Scene -> export-c -> gcc -> window, against tutor render: GLU_NONE (under GL's initial
    normal, which the export sets), a flat sphere's poles, GLU_INSIDE under two-sided lighting."""
    from tutor.render.headless import render_scene
    from tutor.scene.io import parse_scene

    objects = []
    for k, (shape, extra) in enumerate([
            ("glu_sphere", 'quadric_normals = "none"'), ("glu_sphere", 'quadric_normals = "flat"\nslices = 7\nstacks = 5'),
            ("glu_cylinder", 'orientation = "inside"\nslices = 9\nstacks = 2'),
            ("glu_partial_disk", 'orientation = "inside"\nquadric_normals = "flat"\ninner = 0.2\nsweep = -250.0'),
            ("glu_disk", 'quadric_normals = "none"\nloops = 3')]):
        x, y = -1.2 + 1.2 * (k % 3), 0.7 - 1.4 * (k // 3)
        objects.append(f'[[objects]]\nshape = "{shape}"\n{extra}\nmaterial = "gold"\n'
                       f'transform = [{{ translate = [{x}, {y}, 0.0] }}, {{ rotate = [-50.0, 1.0, 0.3, 0.0] }}, '
                       f'{{ scale = [0.5, 0.5, 0.5] }}]\n')
    scene = parse_scene('format = 1\nsize = [240, 160]\n[camera]\northo = [-2.0, 2.0, -1.5, 1.5, -5.0, 5.0]\n'
                        '[state]\nlighting = true\ndepth_test = true\n[light_model]\ntwo_side = true\n'
                        '[[lights]]\nid = 0\nposition = [1.0, 2.0, 3.0, 1.0]\n' + "".join(objects))
    mine = render_scene(scene)
    exported = harness.compile_and_dump(scene, tmp_path / "export", display=display)
    assert (np.abs(mine.astype(int) - 0).max(axis=2) > 8).mean() > 0.1, "almost nothing drawn"
    assert _close(exported, mine) >= 0.999, f"{_close(exported, mine):.4%} of pixels within 1/255"
