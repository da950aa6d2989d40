"""The color-material notice (issue 22, Deliver 5): where the GL spec and Mesa draw a program differently.

The spec: with GL_COLOR_MATERIAL enabled the material tracks the current color at all times, so
glEnable(GL_COLOR_MATERIAL) takes the current glColor at once.  Mesa 22.3 keeps the old material
until the next glColor (or glColorMaterial).  These tests pin Mesa's side down (PyOpenGL and a real
freeglut window), then check that import-c says so in one line exactly where a program depends on
it, and says nothing where it does not.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from tutor.cimport import import_c

HEAD = """\
#include <GL/glut.h>
GLfloat blue[] = { 0.0, 0.0, 1.0, 1.0 };
void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, blue);
"""
TAIL = """\
    glutSolidSphere(0.8, 32, 24);
    glFlush();
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(64, 64);
    glutCreateWindow("t");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""
#: Line 9 is the first of the body; the sphere is drawn on the line after it.
DEPENDS = "    glColor3f(1.0, 0.0, 0.0);\n    glEnable(GL_COLOR_MATERIAL);\n"


def program(tmp_path: Path, body: str, name: str = "p") -> Path:
    path = tmp_path / f"{name}.c"
    path.write_text(HEAD + body + TAIL, encoding="utf-8")
    return path


def notices(path: Path) -> list[str]:
    return [w for w in import_c(path).warnings if "GL_COLOR_MATERIAL" in w]


def test_a_program_that_depends_on_it_gets_one_line(tmp_path):
    path = program(tmp_path, DEPENDS + "    glutSolidSphere(0.5, 8, 6);\n")
    found = notices(path)
    assert len(found) == 1, found  # one line, at the first draw that depends on it
    line = found[0]
    assert line.startswith(f"{path}:11: warning: ")
    assert "line 10" in line and "spec" in line and "Mesa" in line and "the tutor draws that" in line
    assert "\n" not in line


@pytest.mark.parametrize("body", [
    "    glEnable(GL_COLOR_MATERIAL);\n    glColor3f(1.0, 0.0, 0.0);\n",  # a glColor after the enable
    DEPENDS + "    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);\n",  # a change: Mesa takes the color here
    DEPENDS.replace("glEnable(GL_COLOR_MATERIAL)", "glEnable(GL_COLOR_MATERIAL); glDisable(GL_LIGHTING)"),  # unlit
    "    glColor4fv(blue);\n    glEnable(GL_COLOR_MATERIAL);\n",  # the color is the material already
    "    glColor3f(1.0, 0.0, 0.0);\n",  # no color material at all
], ids=["color-after", "glColorMaterial-after", "unlit", "same-color", "no-color-material"])
def test_a_program_that_does_not_depend_on_it_gets_none(tmp_path, body):
    assert notices(program(tmp_path, body)) == []


def test_a_glcolormaterial_that_changes_nothing_leaves_the_dependence(tmp_path):
    path = program(tmp_path, DEPENDS + "    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);\n")
    assert len(notices(path)) == 1


def test_the_tutor_draws_the_spec(tmp_path):
    scene = import_c(program(tmp_path, DEPENDS)).scene
    assert scene.state.color_material is not None and scene.objects[0].color == (1.0, 0.0, 0.0, 1.0)


# -- Mesa's side, measured ----------------------------------------------------------------------


def test_mesa_color_material_waits_for_a_glcolor():
    """PyOpenGL on Mesa: after glColor(red), glEnable(GL_COLOR_MATERIAL), glGetMaterialfv reads the old
    blue and a quad drawn with no glColor is blue, also after a glColorMaterial that changes nothing;
    one that changes the mode takes the red."""
    from tutor.bench.compat_gl import CompatUnavailable, compat_context

    try:
        GL, GLU = compat_context()
    except CompatUnavailable as e:
        if os.environ.get("CI"):
            pytest.fail(f"the GL oracle must run in CI: {e}")
        pytest.skip(f"no GL oracle here: {e}")
    from tutor.bench.fixed_function import unbind_shader_state

    unbind_shader_state(GL)
    fbo, rb = GL.glGenFramebuffers(1), GL.glGenRenderbuffers(1)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, 4, 4)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, rb)
    GL.glViewport(0, 0, 4, 4)
    for m in (GL.GL_PROJECTION, GL.GL_MODELVIEW):
        GL.glMatrixMode(m)
        GL.glLoadIdentity()
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glDisable(GL.GL_FOG)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.0, 0.0, 1.0, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    black = (0.0, 0.0, 0.0, 1.0)  # what an earlier test of this context left: no highlight, no glow
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, black)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, black)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_EMISSION, black)
    for i in range(1, 8):
        GL.glDisable(GL.GL_LIGHT0 + i)
    GL.glDisable(GL.GL_CULL_FACE)
    seen = {}
    try:
        for case, mode in (("enable", None), ("same", GL.GL_AMBIENT_AND_DIFFUSE), ("changed", GL.GL_DIFFUSE)):
            GL.glDisable(GL.GL_COLOR_MATERIAL)
            GL.glColorMaterial(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE)
            GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE, (0.0, 0.0, 1.0, 1.0))
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            GL.glColor3f(1.0, 0.0, 0.0)
            GL.glEnable(GL.GL_COLOR_MATERIAL)
            if mode is not None:
                GL.glColorMaterial(GL.GL_FRONT_AND_BACK, mode)
            material = np.asarray(GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE))
            GL.glBegin(GL.GL_QUADS)
            GL.glNormal3f(0.0, 0.0, 1.0)
            for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                GL.glVertex3f(x, y, 0.0)
            GL.glEnd()
            pixel = np.frombuffer(GL.glReadPixels(1, 1, 1, 1, GL.GL_RGB, GL.GL_UNSIGNED_BYTE), np.uint8)
            seen[case] = (tuple(float(c) for c in material.round(3)), tuple(int(c) for c in pixel))
    finally:
        GL.glDisable(GL.GL_COLOR_MATERIAL)
        GL.glDisable(GL.GL_LIGHTING)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        GL.glDeleteFramebuffers(1, [fbo])
        GL.glDeleteRenderbuffers(1, [rb])
    assert seen["enable"] == ((0.0, 0.0, 1.0, 1.0), (0, 0, 255)), seen  # Mesa: the old material, drawn
    assert seen["same"] == seen["enable"], seen
    assert seen["changed"] == ((1.0, 0.0, 0.0, 1.0), (255, 0, 0)), seen  # the spec's


def test_the_real_window_shows_mesa_and_the_render_shows_the_spec(tmp_path):
    """The same program built with gcc and freeglut, under Xvfb: Mesa draws the sphere blue (the old
    material); `tutor render` of its import draws it red, as the spec says, and the import says so."""
    import c_grab
    import codegen_harness as harness
    from tutor.render.headless import render_scene

    missing = harness.missing_tools()
    if missing:
        if os.environ.get("CI"):
            pytest.fail(f"the window oracle must run in CI; missing: {missing}")
        pytest.skip(f"needs {', '.join(missing)}")
    path = program(tmp_path, DEPENDS)
    with harness.Xvfb() as display:
        window = c_grab.grab(c_grab.build(path, tmp_path), display)
    mine = render_scene(import_c(path).scene)
    w_center, m_center = window[32, 32].astype(int), mine[32, 32].astype(int)
    assert w_center[2] > 40 and w_center[0] <= 1, w_center  # Mesa: blue, the old material
    assert m_center[0] > 40 and m_center[2] <= 1, m_center  # the tutor: the spec's red
    assert (np.abs(window.astype(int) - mine.astype(int)).max(axis=2) > 8).mean() > 0.2  # the whole sphere
    assert len(notices(path)) == 1


def test_redbook_colormat_gets_the_notice_and_its_window_is_mesas_material(tmp_path):
    """The redbook's colormat.c (as found) enables GL_COLOR_MATERIAL in init() and draws with no glColor:
    its window shows the old GL_DIFFUSE (Mesa), the tutor the spec's white; the import says so at line 74.
    The scene with color material left off (the material as set) is what the window shows."""
    import dataclasses as dc

    import c_grab
    import codegen_harness as harness
    from tutor.render.headless import render_scene

    missing = harness.missing_tools()
    if missing:
        if os.environ.get("CI"):
            pytest.fail(f"the window oracle must run in CI; missing: {missing}")
        pytest.skip(f"needs {', '.join(missing)}")
    path = Path(__file__).resolve().parent / "c_corpus" / "redbook_colormat.c"
    result = import_c(path)
    found = [w for w in result.warnings if "GL_COLOR_MATERIAL" in w]
    assert len(found) == 1 and found[0].startswith(f"{path}:74: warning: ") and "line 68" in found[0], found
    with harness.Xvfb() as display:
        window = c_grab.grab(c_grab.build(path, tmp_path), display)
    scene = result.scene
    mesa_like = dc.replace(scene, state=dc.replace(scene.state, color_material=None))

    def share(picture):
        return (np.abs(window.astype(int) - picture.astype(int)).max(axis=2) <= 1).mean()

    assert share(render_scene(mesa_like)) >= 0.999
    assert share(render_scene(scene)) < 0.9
