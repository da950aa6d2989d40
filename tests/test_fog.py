"""Fog (glFog, glEnable(GL_FOG)) against Mesa's own fixed-function fog, picture for picture.

What Mesa 22.3 (llvmpipe, GL_FOG_HINT at its default GL_DONT_CARE) does, measured here and read in
its source (src/mesa/main/ffvertex_prog.c): the fog coordinate is |z_eye| of each vertex (not the
eye-space length), interpolated with perspective across the triangle (smooth under GL_FLAT too),
and the factor is computed per fragment, clamped to 0..1.  ``test_mesa_fog_is_per_fragment_abs_z``
pins that down on one big quad; the scene tests draw the same scene with Mesa
(tutor.bench.fixed_function, the same triangles) and with the tutor's renderer in one context and
ask for 99.9% of pixels within 1/255, for every mode, lit and unlit, smooth and flat, near and far.
"""

from __future__ import annotations

import dataclasses as dc
import os
from pathlib import Path

import numpy as np
import pytest

from tutor.scene.numbers import to_float32
from tutor.scene import Camera, Fog, Light, LookAt, Material, Object, Perspective, Scene, State, Transform

W, H = 160, 120


@pytest.fixture(scope="module")
def gl():
    from tutor.bench.compat_gl import CompatUnavailable, compat_context, moderngl_on_current

    try:
        GL, GLU = compat_context()
        ctx = moderngl_on_current()
    except CompatUnavailable as e:
        if os.environ.get("CI"):
            pytest.fail(f"the GL oracle must run in CI: {e}")
        pytest.skip(f"no GL oracle here: {e}")
    from tutor.render.renderer import Renderer

    fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((W, H))], depth_attachment=ctx.depth_renderbuffer((W, H)))
    renderer = Renderer(ctx)
    yield GL, GLU, ctx, fbo, renderer
    from tutor.bench.fixed_function import unbind_shader_state

    compat_context()
    unbind_shader_state(GL)  # plain fixed function again for the next test module's oracle (gl_oracle)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    renderer.release()
    fbo.release()


def _read(fbo) -> np.ndarray:
    return np.frombuffer(fbo.read(components=3), dtype=np.uint8).reshape(H, W, 3)


def pictures(gl, scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """(Mesa's picture, the tutor's) of ``scene``, drawn into one framebuffer of one context."""
    import moderngl

    from tutor.bench.fixed_function import FixedFunctionFrame

    from tutor.bench.compat_gl import compat_context

    GL, GLU, ctx, fbo, renderer = gl
    compat_context()  # current again, if a test between made another context current
    ff = FixedFunctionFrame(GL, GLU, scene, W, H)
    fbo.use()
    fbo.clear(*scene.clear_color, depth=1.0)
    ff.draw()
    GL.glFinish()
    mesa = _read(fbo)
    ff.release()
    GL.glDisable(GL.GL_FOG)
    ctx.disable(moderngl.DEPTH_TEST)  # moderngl's state as it thinks it is
    renderer.draw(scene, fbo)
    return mesa, _read(fbo)


def within(mesa: np.ndarray, ours: np.ndarray) -> tuple[float, int]:
    diff = np.abs(mesa.astype(np.int16) - ours.astype(np.int16)).max(axis=2)
    return float((diff <= 1).mean()), int(diff.max())


FOG_COLOR = (0.5, 0.55, 0.6, 1.0)
FOGS = {
    "linear": Fog(enabled=True, mode="linear", start=3.0, end=30.0, color=FOG_COLOR),
    "exp": Fog(enabled=True, mode="exp", density=0.08, color=FOG_COLOR),
    "exp2": Fog(enabled=True, mode="exp2", density=0.06, color=FOG_COLOR),
}


def fog_scene(fog: Fog, lighting: bool, shading: str) -> Scene:
    """Spheres from 2 to 40 units away and a floor reaching past the fog's end."""
    floor = ((-12.0, -1.0, 4.0), (12.0, -1.0, 4.0), (12.0, -1.0, -60.0),
             (-12.0, -1.0, 4.0), (12.0, -1.0, -60.0), (-12.0, -1.0, -60.0))
    mat = Material(diffuse=(0.9, 0.4, 0.2, 1.0), specular=(0.6, 0.6, 0.6, 1.0), shininess=30.0)
    spheres = tuple(Object(shape="sphere", args=(("radius", 0.8), ("slices", 24), ("stacks", 16)), material=mat,
                           color=(0.2, 0.8, 0.3, 1.0), transform=(Transform("translate", (x, 0.0, z)),))
                    for x, z in ((-1.5, 1.0), (1.5, -4.0), (-2.5, -12.0), (3.0, -22.0), (0.0, -36.0)))
    floor_obj = Object(shape="triangles", vertices=floor, normals=((0.0, 1.0, 0.0),) * 6, material=mat,
                       color=(0.9, 0.9, 0.2, 1.0))
    return Scene(
        size=(W, H), clear_color=(0.1, 0.1, 0.1, 1.0),
        camera=Camera(look_at=LookAt(eye=(0.0, 1.0, 4.0), center=(0.0, 0.0, -10.0)),
                      perspective=Perspective(fovy=50.0, near=1.0, far=80.0)),
        state=State(lighting=lighting, shading=shading, depth_test=True),
        lights=(Light(id=0, position=(0.3, 1.0, 0.6, 0.0)),),
        objects=(floor_obj,) + spheres,
        fog=fog,
    )


@pytest.mark.parametrize("mode", sorted(FOGS))
@pytest.mark.parametrize("lighting,shading", [(True, "smooth"), (False, "smooth"), (True, "flat"), (False, "flat")])
def test_fog_equals_mesa(gl, mode, lighting, shading):
    scene = fog_scene(FOGS[mode], lighting, shading)
    mesa, ours = pictures(gl, scene)
    clear, _ = pictures(gl, dc.replace(scene, fog=Fog()))
    assert within(mesa, clear)[0] < 0.9, "the fog changes Mesa's picture"  # the test sees the fog at all
    share, worst = within(mesa, ours)
    assert share >= 0.999, f"{mode} lighting={lighting} {shading}: {share:.4%} within 1/255 (max {worst})"


@pytest.mark.parametrize("depth_func", ["lequal", "always", "notequal"])
def test_depth_func_equals_mesa(gl, depth_func):
    """glDepthFunc with the depth test on: the same picture as Mesa's (always: the last drawn wins, so the
    floor, drawn first, is hidden behind nothing; the far spheres, drawn last, come in front)."""
    scene = fog_scene(Fog(), True, "smooth")
    scene = dc.replace(scene, state=dc.replace(scene.state, depth_func=depth_func))
    mesa, ours = pictures(gl, scene)
    if depth_func == "always":
        assert within(mesa, pictures(gl, fog_scene(Fog(), True, "smooth"))[0])[0] < 0.99
    share, worst = within(mesa, ours)
    assert share >= 0.999, f"{depth_func}: {share:.4%} within 1/255 (max {worst})"


def test_fog_in_ortho_with_points_behind_the_eye(gl):
    """glOrtho with a negative near plane draws points at z_eye > 0: the fog takes |z_eye|."""
    scene = fog_scene(dc.replace(FOGS["linear"], start=0.0, end=4.0), True, "smooth")
    scene = dc.replace(scene, camera=Camera(look_at=LookAt(eye=(0.0, 1.0, 4.0), center=(0.0, 0.0, -10.0)),
                                            ortho=(-6.0, 6.0, -4.5, 4.5, -8.0, 40.0)))
    mesa, ours = pictures(gl, scene)
    share, worst = within(mesa, ours)
    assert share >= 0.999, f"{share:.4%} within 1/255 (max {worst})"


def test_linear_fog_with_start_equal_to_end(gl):
    """GL divides by END - START; Mesa takes a scale of 1 there (f = z - END: fog up to END, clear beyond),
    and so does the tutor."""
    scene = fog_scene(dc.replace(FOGS["linear"], start=6.0, end=6.0), False, "smooth")
    mesa, ours = pictures(gl, scene)
    share, worst = within(mesa, ours)
    assert share >= 0.999, f"{share:.4%} within 1/255 (max {worst})"


def test_mesa_fog_is_per_fragment_abs_z(gl):
    """One quad from 1.2 to 35 units away, unlit, EXP2 fog: Mesa's picture is the factor of |z_eye| at each
    pixel's own point (within rounding), and not that of the eye-space distance."""
    GL, GLU, ctx, fbo, renderer = gl
    fbo.use()
    GL.glUseProgram(0)
    GL.glBindVertexArray(0)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(60.0, W / H, 1.0, 40.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_FOG)
    GL.glFogi(GL.GL_FOG_MODE, GL.GL_EXP2)
    GL.glFogf(GL.GL_FOG_DENSITY, 0.15)
    GL.glFogfv(GL.GL_FOG_COLOR, (0.3, 0.4, 0.5, 1.0))
    GL.glColor3f(1.0, 0.5, 0.2)
    GL.glBegin(GL.GL_QUADS)
    for x, z in ((-12.0, -1.2), (12.0, -1.2), (12.0, -35.0), (-12.0, -35.0)):
        GL.glVertex3f(x, -1.0, z)
    GL.glEnd()
    GL.glDisable(GL.GL_FOG)
    GL.glFinish()
    got = _read(fbo).astype(np.float64)
    ys, xs = np.mgrid[0:H, 0:W] + 0.5
    t = np.tan(np.radians(30.0))
    dx, dy = (xs / W * 2 - 1) * t * W / H, (ys / H * 2 - 1) * t
    with np.errstate(divide="ignore"):
        z = np.where(dy < 0, -1.0 / np.minimum(dy, -1e-9), np.inf)  # the floor y = -1 along each pixel's ray
    inside = (z > 1.3) & (z < 34.0) & (np.abs(dx * z) < 11.0)
    color, fog_color = np.array([1.0, 0.5, 0.2]), np.array([0.3, 0.4, 0.5])
    for distance, expect_match in ((z, True), (z * np.sqrt(dx**2 + dy**2 + 1), False)):
        f = np.exp(-(0.15 * distance) ** 2)[..., None]
        want = (f * color + (1 - f) * fog_color) * 255
        ok = (np.abs(got - want).max(axis=2) <= 1.0)[inside].mean()
        assert (ok > 0.999) == expect_match, ok


def test_dragging_a_fog_number_compiles_nothing(gl):
    GL, GLU, ctx, fbo, renderer = gl
    scene = fog_scene(FOGS["linear"], True, "smooth")
    renderer.draw(scene, fbo)
    before, picture = renderer.compiles, _read(fbo)
    for end in (20.0, 12.0, 8.0):
        renderer.draw(dc.replace(scene, fog=dc.replace(scene.fog, end=end)), fbo)
    assert renderer.compiles == before
    assert not np.array_equal(_read(fbo), picture)  # the uniform reached the picture


# -- the redbook's fog programs, as found (tests/c_corpus), against their own windows -------------

CORPUS = Path(__file__).resolve().parent / "c_corpus"


@pytest.fixture(scope="module")
def display():
    import codegen_harness as harness

    missing = harness.missing_tools()
    if missing:
        if os.environ.get("CI"):
            pytest.fail(f"the window oracle must run in CI; missing: {missing}")
        pytest.skip(f"needs {', '.join(missing)}")
    with harness.Xvfb() as d:
        yield d


def window_and_render(program: Path, display: str, workdir: Path) -> tuple[np.ndarray, np.ndarray, Scene]:
    import c_grab
    from tutor.cimport import import_c
    from tutor.render.headless import render_scene

    window = c_grab.grab(c_grab.build(program, workdir), display)
    scene = import_c(program).scene
    return window, render_scene(scene), scene


def test_redbook_fog_window_equals_tutor_render(display, tmp_path):
    window, mine, scene = window_and_render(CORPUS / "redbook_fog.c", display, tmp_path)
    assert scene.fog == Fog(enabled=True, mode="exp", density=to_float32(0.35), color=(0.5, 0.5, 0.5, 1.0))
    assert mine.shape == window.shape
    unfogged = render_scene_without_fog(scene)
    assert within(window, unfogged)[0] < 0.9  # the fog is in the picture
    share, worst = within(window, mine)
    assert share >= 0.999, f"{share:.4%} of pixels within 1/255 (max {worst})"


def render_scene_without_fog(scene: Scene) -> np.ndarray:
    from tutor.render.headless import render_scene

    return render_scene(dc.replace(scene, fog=Fog()))


def test_redbook_depthcue_imports_its_fog(display, tmp_path):
    window, mine, scene = window_and_render(CORPUS / "redbook_depthcue.c", display, tmp_path)
    assert scene.fog == Fog(enabled=True, mode="linear", start=3.0, end=5.0, color=(0.0, 0.0, 0.0, 1.0))
    assert scene.state.depth_func == "less" and scene.state.shading == "flat"


def test_redbook_depthcue_window_equals_tutor_render(display, tmp_path):
    window, mine, scene = window_and_render(CORPUS / "redbook_depthcue.c", display, tmp_path)
    assert within(window, mine)[0] >= 0.999


# -- import-c and export-c -----------------------------------------------------------------------

PROGRAM = """\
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


def imported(tmp_path: Path, body: str, globals_: str = ""):
    from tutor.cimport import import_c

    path = tmp_path / "p.c"
    path.write_text(PROGRAM.format(globals=globals_, body=body), encoding="utf-8")
    return import_c(path)


def test_import_reads_every_fog_call(tmp_path):
    result = imported(tmp_path, "    glEnable(GL_FOG);\n    glFogi(GL_FOG_MODE, GL_EXP2);\n    glFogf(GL_FOG_DENSITY, 0.25);\n"
                                "    glFogi(GL_FOG_START, 2);\n    glFogfv(GL_FOG_END, end);\n    glFogfv(GL_FOG_COLOR, c);\n"
                                "    glHint(GL_FOG_HINT, GL_NICEST);\n    glDepthFunc(GL_LEQUAL);",
                      "GLfloat end[] = { 7.5 };\nGLfloat c[] = { 0.25, 0.5, 0.75, 1.0 };")
    assert result.warnings == ()
    assert result.scene.fog == Fog(enabled=True, mode="exp2", density=0.25, start=2.0, end=7.5,
                                   color=(0.25, 0.5, 0.75, 1.0))
    assert result.scene.state.depth_func == "lequal"


def test_import_fogiv_color_and_a_display_list(tmp_path):
    result = imported(tmp_path, "    GLuint list = glGenLists(1);\n    glNewList(list, GL_COMPILE);\n"
                                "    glEnable(GL_FOG);\n    glFogiv(GL_FOG_COLOR, c);\n    glFogi(GL_FOG_MODE, GL_LINEAR);\n"
                                "    glEndList();\n    glCallList(list);",
                      "GLint c[] = { 2147483647, 0, 0, 2147483647 };")
    assert result.warnings == ()
    assert result.scene.fog == Fog(enabled=True, mode="linear", color=(1.0, 0.0, 0.0, 1.0))


def test_import_warns_of_what_gl_rejects_and_what_is_not_modelled(tmp_path):
    result = imported(tmp_path, "    glFogf(GL_FOG_DENSITY, -1.0);\n    glFogi(GL_FOG_MODE, GL_LESS);\n"
                                "    glFogf(GL_FOG_INDEX, 3.0);\n    glFogf(GL_FOG_COLOR, 1.0);\n"
                                "    glHint(GL_FOG_HINT, GL_FASTEST);\n    glDepthFunc(GL_LIGHT0);\n    glEnable(GL_FOG);")
    lines = [(w.split(":")[1], w.split(": warning: ")[1]) for w in result.warnings]
    assert [n for n, _ in lines] == ["5", "6", "7", "8", "9", "10"], result.warnings
    assert "GL_INVALID_VALUE" in lines[0][1] and "GL_INVALID_ENUM" in lines[1][1] and "color-index" in lines[2][1]
    assert "per pixel" in lines[4][1] and "not a depth function" in lines[5][1]
    assert result.scene.fog == Fog(enabled=True)  # every rejected value left GL's default


def test_export_writes_the_fog_and_the_depth_function_and_defaults_write_nothing():
    from tutor.codegen.emit import program_text

    plain = fog_scene(Fog(), True, "smooth")
    assert "glFog" not in program_text(plain) and "GL_FOG" not in program_text(plain)
    assert "glDepthFunc" not in program_text(plain)
    text = program_text(dc.replace(plain, fog=FOGS["exp2"], state=dc.replace(plain.state, depth_func="lequal")))
    for call in ("glEnable(GL_FOG);", "glFogi(GL_FOG_MODE, GL_EXP2);", "glFogf(GL_FOG_DENSITY, 0.06f);",
                 "glFogfv(GL_FOG_COLOR, fog_color);", "glDepthFunc(GL_LEQUAL);"):
        assert call in text


@pytest.mark.parametrize("mode", ["linear", "exp2"])
def test_exported_program_window_equals_tutor_render(display, tmp_path, mode):
    """export-c's program, built with gcc and freeglut and run under Xvfb, draws what `tutor render` draws."""
    import codegen_harness as harness
    from tutor.render.headless import render_scene

    scene = fog_scene(FOGS[mode], True, "smooth")
    scene = dc.replace(scene, size=(200, 150), state=dc.replace(scene.state, depth_func="lequal"))
    window = harness.compile_and_dump(scene, tmp_path, display=display)
    assert within(window, render_scene(dc.replace(scene, fog=Fog())))[0] < 0.9
    share, worst = within(window, render_scene(scene))
    assert share >= 0.999, f"{share:.4%} of pixels within 1/255 (max {worst})"


def test_scene_file_round_trip_and_a_file_without_fog_is_unchanged():
    from tutor.scene import dumps_scene, parse_scene

    scene = dc.replace(fog_scene(FOGS["linear"], True, "flat"), state=dc.replace(State(), depth_func="gequal"))
    once = parse_scene(dumps_scene(scene))
    assert once.fog == dc.replace(FOGS["linear"], color=tuple(to_float32(c) for c in FOG_COLOR))
    assert once.state.depth_func == "gequal" and parse_scene(dumps_scene(once)) == once
    assert "[fog]" not in dumps_scene(dc.replace(scene, fog=Fog()))


def test_import_warns_where_objects_are_drawn_in_another_fog(tmp_path):
    result = imported(tmp_path, "    glEnable(GL_FOG);\n    glutSolidCube(1.0);\n    glFogf(GL_FOG_DENSITY, 0.5);")
    assert any(w.split(":")[1] == "8" and "(fog)" in w and "one such state for every object" in w for w in result.warnings), result.warnings
    assert result.scene.fog == Fog(enabled=True)  # the first object's


def _print_measurements() -> None:
    """`PYTHONPATH=. python tests/test_fog.py`: the share of pixels within 1/255 of Mesa's, per case."""
    from tutor.bench.compat_gl import compat_context, moderngl_on_current
    from tutor.render.renderer import Renderer

    GL, GLU = compat_context()
    ctx = moderngl_on_current()
    fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((W, H))], depth_attachment=ctx.depth_renderbuffer((W, H)))
    gl = (GL, GLU, ctx, fbo, Renderer(ctx))
    for mode in sorted(FOGS):
        for lighting in (True, False):
            for shading in ("smooth", "flat"):
                mesa, ours = pictures(gl, fog_scene(FOGS[mode], lighting, shading))
                share, worst = within(mesa, ours)
                print(f"{mode:6s} lighting={lighting!s:5s} {shading:6s}: {share:.4%} of pixels within 1/255 of Mesa "
                      f"(max {worst}/255)")


if __name__ == "__main__":  # PYTHONPATH=. python tests/test_fog.py
    _print_measurements()
