"""GLU's quadrics drawn as lines and points (gluQuadricDrawStyle GLU_LINE / GLU_SILHOUETTE / GLU_POINT)
against the real thing.

* tutor.geometry.glu_lines and glu_points against libGLU in GL feedback (tests/glu_lines_capture.py,
  under a private Xvfb): every line segment (every point) GL emits, in order, its vertices' positions
  and the normals GL lit them with within 1e-5, for the four quadrics, each normals mode, both
  orientations.
* A C program compiled with gcc + freeglut + libGLU, run under Xvfb: its window against ``tutor
  render`` of its import (99.9% of pixels within 1/255), and the export of that import compiled and
  run against the same render.
"""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tutor.cimport import import_c
from tutor.geometry import glu_lines
from tutor.geometry.wire import LineMesh

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

import codegen_harness as harness  # noqa: E402
from test_geometry_freeglut import TOL, _start_xvfb  # noqa: E402
from test_glu_shapes import _MISSING  # noqa: E402

_SHAPES = {  # key -> (scene shape, GLU's arguments)
    "sphere": ("glu_sphere", [1.0, 8, 5]),
    "sphere-one-stack": ("glu_sphere", [0.7, 5, 1]),
    "cylinder": ("glu_cylinder", [1.0, 0.5, 2.0, 7, 3]),
    "cone": ("glu_cylinder", [0.6, 0.0, 1.0, 5, 1]),
    "disk": ("glu_disk", [0.0, 1.0, 6, 3]),
    "annulus": ("glu_disk", [0.3, 1.0, 5, 2]),
    "ring": ("glu_disk", [0.5, 0.5, 6, 2]),  # inner == outer: one ring
    "partial": ("glu_partial_disk", [0.0, 1.0, 6, 2, 30.0, 135.0]),
    "partial-negative": ("glu_partial_disk", [0.2, 1.2, 4, 1, 10.0, -200.0]),
}
CASES = [dict(key=f"{key}-{normals}-{orientation}-{style}", shape=shape, args=args + [normals, orientation],
              style=style)
         for key, (shape, args) in _SHAPES.items()
         for normals in ("smooth", "flat", "none") for orientation in ("outside", "inside")
         for style in glu_lines.STYLES
         if glu_lines.undefined(shape, style, normals) is None]


def _lines(case: dict) -> LineMesh:
    return glu_lines.quadric_lines(case["shape"], tuple(case["args"]), case["style"])


@pytest.fixture(scope="module")
def capture(tmp_path_factory):
    if _MISSING:
        pytest.skip(f"needs {', '.join(_MISSING)} for the libGLU oracle")
    tmp = tmp_path_factory.mktemp("glu_lines")
    (tmp / "cases.json").write_text(json.dumps(CASES))
    xvfb, display = _start_xvfb()
    try:
        env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
        env["DISPLAY"] = display
        env["PYTHONPATH"] = os.pathsep.join([str(ROOT), str(HERE), env.get("PYTHONPATH", "")])
        run = subprocess.run([sys.executable, str(HERE / "glu_lines_capture.py"), str(tmp / "cases.json"),
                              str(tmp / "out.npz")], env=env, capture_output=True, text=True, timeout=120)
    finally:
        xvfb.terminate()
        try:
            xvfb.wait(timeout=10)
        except subprocess.TimeoutExpired:
            xvfb.kill()
    assert run.returncode == 0, f"libGLU capture failed:\n{run.stdout}\n{run.stderr}"
    with np.load(tmp / "out.npz") as data:
        return {k: data[k] for k in data.files}


def _problems(mesh: LineMesh, pos: np.ndarray, nrm: np.ndarray) -> list[str]:
    idx = mesh.indices.reshape(len(mesh.indices), -1)  # (segments, 2) or (points, 1)
    ours_p = mesh.positions[idx].astype(np.float64)
    ours_n = mesh.normals[idx].astype(np.float64)
    if ours_p.shape != pos.shape:
        return [f"{len(ours_p)} segments, libGLU drew {len(pos)}"]
    out = []
    for what, a, b in (("position", ours_p, pos), ("normal", ours_n, nrm)):
        err = float(np.abs(a - b).max()) if len(a) else 0.0
        if err > TOL:
            out.append(f"{what}s differ by up to {err:.2e}")
    return out


def test_every_segment_is_libglus(capture):
    """All the cases, each segment in order (one test: the capture is one subprocess)."""
    failed = {}
    for case in CASES:
        pos, nrm = capture[f"{case['key']}/pos"], capture[f"{case['key']}/nrm"]
        assert len(pos) > 0, f"{case['key']}: libGLU drew no line"
        problems = _problems(_lines(case), pos, nrm)
        if problems:
            failed[case["key"]] = problems
    assert not failed, failed
    assert len(CASES) >= 130


def test_the_comparison_catches_the_other_style_and_lost_normals(capture):
    """The check can fail: a cylinder's silhouette is not its GLU_LINE, and GLU_NONE's normals are not smooth's."""
    case = next(c for c in CASES if c["key"] == "cylinder-smooth-outside-line")
    other = dict(case, style="silhouette")
    assert _problems(_lines(other), capture[f"{case['key']}/pos"], capture[f"{case['key']}/nrm"])
    case = next(c for c in CASES if c["key"] == "disk-none-inside-line")  # GLU_NONE keeps (0, 0, 1)
    smooth = dict(case, args=case["args"][:-2] + ["smooth", "inside"])  # (0, 0, -1)
    assert _problems(_lines(smooth), capture[f"{case['key']}/pos"], capture[f"{case['key']}/nrm"])


def test_scene_file_round_trip_and_refusals():
    from tutor.scene.io import SceneError, dumps_scene, parse_scene

    text = """format = 1
[[objects]]
shape = "glu_sphere"
draw_style = "line"
[[objects]]
shape = "glu_disk"
draw_style = "silhouette"
"""
    scene = parse_scene(text)
    assert [o.draw_style for o in scene.objects] == ["line", "silhouette"]
    assert parse_scene(dumps_scene(scene)) == scene
    assert "draw_style" not in dumps_scene(parse_scene('format = 1\n[[objects]]\nshape = "glu_sphere"\n'))
    for bad, message in (
            ('shape = "glu_disk"', "objects[1].draw_style: only GLU's quadrics (glu_*) have a draw style"),
            ('draw_style = "line"', "objects[0].draw_style: 'dots' is not one of"),
            ('shape = "glu_sphere"', "objects[0].draw_style: silhouette with quadric_normals = \"flat\"")):
        broken = text.replace(bad, {'shape = "glu_disk"': 'shape = "sphere"',
                                    'draw_style = "line"': 'draw_style = "dots"',
                                    'shape = "glu_sphere"': 'shape = "glu_sphere"\nquadric_normals = "flat"\n'
                                                            'draw_style = "silhouette"'}[bad], 1)
        if bad == 'shape = "glu_sphere"':
            broken = broken.replace('draw_style = "line"\n', "", 1)
        with pytest.raises(SceneError, match=re.escape(message)):
            parse_scene(broken)


def test_import_keeps_points_and_warns_of_glus_undefined_normals(tmp_path):
    program = tmp_path / "q.c"
    program.write_text(r'''#include <GL/glut.h>
GLUquadric *a;
void display(void)
{
    gluQuadricDrawStyle(a, GLU_POINT);
    gluSphere(a, 1.0, 8, 4);
    gluQuadricNormals(a, GLU_FLAT);
    gluQuadricDrawStyle(a, GLU_SILHOUETTE);
    gluCylinder(a, 1.0, 0.5, 2.0, 6, 2);
    gluDisk(a, 0.0, 1.0, 6, 1);
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    a = gluNewQuadric();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
''', encoding="utf-8")
    result = import_c(program, shown="q.c")
    objects = result.scene.objects
    assert [(o.shape, o.draw_style, o.arg("quadric_normals")) for o in objects] == [
        ("glu_sphere", "points", "smooth"), ("glu_cylinder", "silhouette", "smooth"), ("glu_disk", "silhouette", "flat")]
    assert result.warnings == (
        "q.c:9: warning: gluCylinder: glu_cylinder with GLU_SILHOUETTE and GLU_FLAT: GLU reads normal tables it "
        "never fills (undefined); the tutor draws GLU_SMOOTH's normals",
    )


def _close(a: np.ndarray, b: np.ndarray) -> float:
    return float((np.abs(a.astype(int) - b.astype(int)).max(axis=2) <= 1).mean())


def test_program_window_equals_render_of_its_import_and_of_its_export(display, tmp_path):
    import c_grab
    from tutor.render.headless import render_scene

    program = HERE / "c_programs" / "glu_lines.c"
    window = c_grab.grab(c_grab.build(program, tmp_path), display)
    result = import_c(program)
    assert result.warnings == ()
    scene = result.scene
    assert [(o.shape, o.draw_style) for o in scene.objects] == [
        ("glu_sphere", "line"), ("glu_cylinder", "silhouette"), ("glu_partial_disk", "silhouette"),
        ("glu_disk", "line"), ("glu_sphere", "points"), ("glu_cylinder", "points"), ("glu_sphere", None)]
    mine = render_scene(scene)
    drawn = np.any(window.astype(int) > 8, axis=2).mean()
    assert drawn > 0.02, f"the window shows almost nothing ({drawn:.1%} drawn)"
    filled = render_scene(type(scene)(**{**scene.__dict__, "objects": tuple(
        type(o)(**{**o.__dict__, "draw_style": None}) for o in scene.objects)}))
    assert _close(window, filled) < 0.95, "the lines drawn filled would match too: the test shows nothing"
    assert _close(window, mine) >= 0.999, f"{_close(window, mine):.4%} of pixels within 1/255"
    exported = harness.compile_and_dump(scene, tmp_path / "export", display=display)
    assert _close(exported, mine) >= 0.999, f"export: {_close(exported, mine):.4%} within 1/255"


def test_polygon_mode_per_face_window_equals_render_of_its_import_and_of_its_export(display, tmp_path):
    """glPolygonMode(GL_FRONT, ...) and glPolygonMode(GL_BACK, ...) apart: two culled passes (tutor.render.polygon_faces)."""
    import dataclasses

    import c_grab
    from tutor.render.headless import render_scene

    program = HERE / "c_programs" / "polygon_mode_faces.c"
    window = c_grab.grab(c_grab.build(program, tmp_path), display)
    result = import_c(program)
    assert result.warnings == ()
    scene = result.scene
    assert [(o.shape, o.polygon_mode, o.polygon_mode_back) for o in scene.objects] == [
        ("torus", "line", "fill"), ("cube", "line", "fill"), ("sphere", None, "line"), ("cube", None, None)]
    mine = render_scene(scene)
    alike = render_scene(dataclasses.replace(scene, objects=tuple(
        dataclasses.replace(o, polygon_mode_back=None) for o in scene.objects)))
    assert _close(window, alike) < 0.95, "both faces drawn alike would match too: the test shows nothing"
    assert _close(window, mine) >= 0.999, f"{_close(window, mine):.4%} of pixels within 1/255"
    exported = harness.compile_and_dump(scene, tmp_path / "export", display=display)
    assert _close(exported, mine) >= 0.999, f"export: {_close(exported, mine):.4%} within 1/255"


def test_face_passes():
    from tutor.render.polygon_faces import face_passes

    assert face_passes("line", None, "none") is None and face_passes(None, "fill", "none") is None
    assert face_passes("line", "fill", "none") == [("back", True), ("front", False)]  # lines first
    assert face_passes(None, "line", "none") == [("front", True), ("back", False)]
    assert face_passes("line", "fill", "back") == [("back", True)]
    assert face_passes("line", "fill", "front_and_back") == []
