"""Per-object GL state (tutor/scene/object_state.py): an object drawn with lighting off, with its
own lights on, its own shade model or its own culling.

- Against the real pipeline: small GLUT programs (tests/c_programs/object_state/, written for
  these tests) that change that state between draws, compiled with gcc and freeglut, run under
  Xvfb and grabbed (tests/c_grab.py), against `tutor render` of their import: at least 99.9% of
  pixels within 1/255.  Each also checks that the import says the state per object (a test
  that passed with the scene-wide state would not be testing this).
- Round trip: a scene with every per-object field -> export-c -> gcc window, against `tutor
  render` of the scene; and import-c of the export gives the scene back.
- Scene files: the fields are read and written, an object's light must be one of the scene's,
  and a scene without them is drawn as before.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import codegen_harness as harness
from tutor.cimport import import_c
from tutor.codegen import program_text
from tutor.scene import Light, Object, Scene, SceneError, State, Transform, dumps_scene, parse_scene
from tutor.scene.object_state import object_scene

ROOT = Path(__file__).resolve().parent.parent
PROGRAMS = ROOT / "tests" / "c_programs" / "object_state"


def _close(window: np.ndarray, mine: np.ndarray) -> float:
    assert mine.shape == window.shape
    return float((np.abs(window.astype(int) - mine.astype(int)).max(axis=2) <= 1).mean())


def _drawn(image: np.ndarray, clear_color) -> float:
    background = np.round(np.array(clear_color[:3]) * 255)
    return float(np.any(np.abs(image.astype(int) - background) > 8, axis=2).mean())


#: The Object fields of its own state and of how it is drawn (None: the scene's; solid, filled)
OWN = ("lighting", "lights", "shading", "cull_face", "wire", "polygon_mode")


def _own(obj: Object) -> dict:
    return {k: getattr(obj, k) for k in OWN if getattr(obj, k) is not None}


#: program -> what the import must say of each object's own state
EXPECTED = {
    "sun_planet": [{"lighting": False}, {}, {}],
    "light1_one_object": [{}, {"lights": (0, 1)}, {"lights": (1,)}],
    # GL_LIGHT1 enabled between the draws and left on: the scene's lights include it, the first object's not
    "light1_enabled_later": [{"lights": (0,)}, {}],
    # the scene's shading and culling are what display() leaves between draws: smooth, none
    "shade_cull_lists": [{"shading": "flat"}, {}, {"cull_face": "front"}, {"shading": "flat", "cull_face": "back"}],
    # glutWire* as freeglut draws them, lit per vertex; glPolygonMode(GL_LINE) of a solid torus
    "wire_shapes": [{"wire": True}] * 5 + [{"polygon_mode": "line"}, {"wire": True}],
    # the other wire solids, flat-shaded (each line's last vertex), and one unlit
    "wire_more": [{"wire": True}] * 5 + [{"wire": True, "lighting": False}],
    # unlit GL_LINES and GL_LINE_LOOP in per-vertex colors, a lit GL_LINE_STRIP with its normals
    "lines": [{"lighting": False}, {"lighting": False}, {}, {}],
    # GL_QUADS and GL_POLYGON under glPolygonMode(GL_LINE): their outlines, as lines (no diagonals)
    "quads_line": [{}, {"lighting": False}],
}
SHAPES = {"lines": ["lines", "lines", "lines", "sphere"], "quads_line": ["lines", "lines"]}


def test_depth_lequal_window_equals_tutor_render(display, tmp_path):
    """glDepthFunc(GL_LEQUAL): the second pass over the same quads is what the window shows."""
    import c_grab
    from tutor.render.headless import render_scene

    program = PROGRAMS / "depth_lequal.c"
    window = c_grab.grab(c_grab.build(program, tmp_path), display)
    scene = import_c(program).scene
    assert scene.state.depth_func == "lequal" and scene.state.depth_test
    close = _close(window, render_scene(scene))
    assert close >= 0.999, f"{close:.4%} of pixels within 1/255"
    less = dataclasses.replace(scene, state=dataclasses.replace(scene.state, depth_func="less"))
    assert _close(window, render_scene(less)) < 0.9  # GL_LESS keeps the first pass's red


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_program_window_equals_tutor_render(name, display, tmp_path):
    import c_grab
    from tutor.render.headless import render_scene

    program = PROGRAMS / f"{name}.c"
    window = c_grab.grab(c_grab.build(program, tmp_path), display)
    result = import_c(program)
    scene = result.scene
    assert [_own(o) for o in scene.objects] == EXPECTED[name]
    assert name not in SHAPES or [o.shape for o in scene.objects] == SHAPES[name]
    if name == "quads_line":  # 6 quads' 4 edges and the hexagon's 6, two vertices each: no diagonal
        assert [len(o.vertices) for o in scene.objects] == [48, 12]
    assert not [w for w in result.warnings if "differs from the scene" in w], result.warnings
    mine = render_scene(scene)
    # not a blank window: 1-pixel lines cover about 1% of it (quads_line), solids more
    assert _drawn(window, scene.clear_color) > 0.005, f"{name}: the window shows almost nothing"
    close = _close(window, mine)
    assert close >= 0.999, f"{name}: {close:.4%} of pixels within 1/255"
    # the same scene drawn with one state for all objects is not the window: the test can fail
    flat = dataclasses.replace(scene, objects=tuple(dataclasses.replace(o, **dict.fromkeys(OWN)) for o in scene.objects))
    assert _close(window, render_scene(flat)) < 0.999


def _state_scene() -> Scene:
    """Every per-object field, each different from the scene's; a wire teapot, a torus drawn with GL_LINE."""
    t = lambda x, y: (Transform("translate", (x, y, 0.0)),)  # noqa: E731
    return Scene(
        size=(240, 160), clear_color=(0.1, 0.1, 0.15, 1.0),
        state=State(lighting=True, depth_test=True, shading="smooth"),
        lights=(Light(id=0, position=(0.0, 1.0, 1.0, 0.0)),
                Light(id=2, enabled=False, position=(-1.0, 0.0, 0.3, 0.0), diffuse=(0.1, 0.2, 1.0, 1.0))),
        objects=(
            Object(shape="sphere", args=(("radius", 0.5), ("slices", 10), ("stacks", 6)), transform=t(-0.8, 0.45),
                   lighting=False, color=(1.0, 0.8, 0.1, 1.0)),
            Object(shape="sphere", args=(("radius", 0.5), ("slices", 10), ("stacks", 6)), transform=t(0.8, 0.45),
                   shading="flat", lights=(2,)),
            Object(shape="torus", args=(("inner_radius", 0.15), ("outer_radius", 0.4)), transform=t(-0.8, -0.5),
                   cull_face="front", lights=(0, 2), polygon_mode="line"),
            Object(shape="teapot", args=(("size", 0.4),), transform=t(0.8, -0.5), wire=True),
            Object(shape="lines", vertices=((-1.1, -0.9, 0.5), (1.1, 0.9, 0.5), (-1.1, 0.9, 0.5), (1.1, -0.9, 0.5)),
                   colors=((1.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0), (1.0, 1.0, 1.0, 1.0)),
                   lighting=False),
            Object(shape="lines", vertices=((-1.1, 0.0, 0.5), (1.1, 0.0, 0.5)), normals=((0.0, 1.0, 0.0), (0.0, 0.0, 1.0))),
        ),
    )


def _unlit_scene() -> Scene:
    """The other way round: an unlit scene, flat and culling front faces, with one lit, smooth object."""
    scene = _state_scene()
    lit = dataclasses.replace(scene.objects[1], lighting=True, shading="smooth", cull_face="none", lights=(0, 2))
    return dataclasses.replace(scene, state=State(lighting=False, depth_test=True, shading="flat", cull_face="front"),
                               objects=(lit, scene.objects[2], scene.objects[3]))


@pytest.mark.parametrize("make", [_state_scene, _unlit_scene], ids=["lit_scene", "unlit_scene"])
def test_export_window_equals_tutor_render(make, display, tmp_path):
    from tutor.render.headless import render_scene

    scene = make()
    window = harness.compile_and_dump(scene, tmp_path, display=display)
    close = _close(window, render_scene(scene))
    assert close >= 0.999, f"{close:.4%} of pixels within 1/255"


def test_export_then_import_gives_the_state_back(tmp_path):
    scene = _state_scene()
    path = tmp_path / "state.c"
    path.write_text(program_text(scene), encoding="utf-8")
    back = import_c(path).scene
    assert [_own(o) for o in back.objects] == [_own(o) for o in scene.objects]
    as_file = parse_scene(dumps_scene(scene))  # its numbers as float32, as the C program's GLfloats
    assert [(o.shape, o.vertices, o.normals, o.colors) for o in back.objects] == \
        [(o.shape, o.vertices, o.normals, o.colors) for o in as_file.objects]
    assert [(L.id, L.enabled) for L in back.lights] == [(L.id, L.enabled) for L in scene.lights]


def test_fields_read_and_write_and_check_the_lights():
    text = dumps_scene(_state_scene())
    scene = parse_scene(text)  # its numbers as float32, as a file holds them
    assert [_own(o) for o in scene.objects] == [_own(o) for o in _state_scene().objects]
    assert parse_scene(dumps_scene(scene)) == scene
    # a scene without the fields writes none of them
    plain = dumps_scene(dataclasses.replace(scene, objects=(Object(),)))
    assert "lights = [" not in plain and "cull_face" not in plain.split("[[objects]]")[1]
    bad = text.replace("lights = [2]", "lights = [3]", 1)
    assert bad != text
    with pytest.raises(SceneError, match=r"objects\[1\]\.lights: 3 is not one of the scene's lights \(their ids: 0, 2\)"):
        parse_scene(bad)
    with pytest.raises(SceneError, match=r"objects\[1\]\.lights: \[2, 2\] names an id twice"):
        parse_scene(text.replace("lights = [2]", "lights = [2, 2]", 1))
    with pytest.raises(SceneError, match=r"objects\[1\]\.lights\[0\]: 9 is outside 0\.\.7"):
        parse_scene(text.replace("lights = [2]", "lights = [9]", 1))


def test_object_scene_is_the_scene_where_nothing_is_overridden():
    scene = _state_scene()
    assert object_scene(scene, scene.objects[3]) is scene
    assert object_scene(scene, Object(lighting=True, shading="smooth")) is scene  # the scene's own values
    seen = object_scene(scene, scene.objects[1])
    assert seen.state.shading == "flat" and [(L.id, L.enabled) for L in seen.lights] == [(0, False), (2, True)]
    per_pixel = dataclasses.replace(scene, state=dataclasses.replace(scene.state, shading="per-pixel"))
    assert object_scene(per_pixel, Object(shading="smooth")) is per_pixel  # smooth per pixel stays per pixel


def test_the_equation_lights_an_object_with_its_own_state():
    """The "Why this color" panel's numbers (tutor.lighting.shade) take the object's own state: unlit,
    its glColor as it is; its own lights, only those."""
    from tutor.lighting import shade

    scene = _state_scene()
    p, n = np.array([[0.0, 0.0, 0.5]]), np.array([[0.0, 0.0, 1.0]])
    unlit = shade(scene, 0, p, n)
    assert unlit.front_terms is None and tuple(unlit.front[0]) == scene.objects[0].color
    own = shade(scene, 1, p, n)
    assert [lt.id for lt in own.front_terms.lights] == [2]
    assert [lt.id for lt in shade(scene, 3, p, n).front_terms.lights] == [0]  # the scene's


PER_PIXEL = """format = 1
size = [128, 96]
clear_color = [0.0, 0.0, 0.0, 1.0]
[camera]
look_at = { eye = [0.0, 0.0, 5.0], center = [0.0, 0.0, 0.0], up = [0.0, 1.0, 0.0] }
perspective = { fovy = 40.0, near = 0.5, far = 20.0 }
[state]
lighting = true
shading = "smooth"
depth_test = true
[[lights]]
id = 0
position = [0.0, 0.3, 2.0, 1.0]
specular = [1.0, 1.0, 1.0, 1.0]
spot_direction = [0.0, 0.0, -1.0]
spot_cutoff = 50.0
spot_exponent = 4.0
[[objects]]
shape = "sphere"
radius = 0.8
slices = 10
stacks = 6
transform = [{ translate = [-0.9, 0.0, 0.0] }]
material = { specular = [0.9, 0.9, 0.9, 1.0], shininess = 60.0 }
[[objects]]
shape = "cube"
size = 1.2
transform = [{ translate = [0.9, 0.0, 0.0] }, { rotate = [30.0, 1.0, 1.0, 0.0] }]
material = { specular = [0.9, 0.9, 0.9, 1.0], shininess = 60.0 }
"""


def test_an_object_of_its_own_per_pixel_shading_draws_as_in_a_per_pixel_scene():
    """An object's own shading = "per-pixel" in a smooth scene draws its pixels exactly as the same object in
    the scene-wide per-pixel scene, and the others exactly as the smooth scene; the coarse sphere and the
    spot's pool make smooth and per-pixel differ (else the test could not fail)."""
    from tutor.render.headless import Offscreen

    smooth = parse_scene(PER_PIXEL)
    per_pixel = dataclasses.replace(smooth, state=dataclasses.replace(smooth.state, shading="per-pixel"))
    assert parse_scene(dumps_scene(per_pixel)) == per_pixel
    off = Offscreen(*smooth.size)
    try:
        for k in range(2):
            own = dataclasses.replace(smooth, objects=tuple(dataclasses.replace(o, shading="per-pixel") if i == k
                                                            else o for i, o in enumerate(smooth.objects)))
            assert parse_scene(dumps_scene(own)) == own  # read and written
            assert 'shading = "per-pixel"' in dumps_scene(own).split("[[objects]]")[k + 1]
            a, b, c = off.render(own), off.render(per_pixel), off.render(smooth)
            ids = harness_ids(off, smooth)
            mine = ids == k
            assert mine.sum() > 500
            assert np.abs(b.astype(int) - c.astype(int))[mine].max() > 8  # the shadings differ on this object
            assert np.array_equal(a[mine], b[mine])
            assert np.array_equal(a[~mine], c[~mine])
            text = program_text(own)
            assert text.count("GL 1.x cannot light per pixel") == 1  # before the object, as the scene-wide one
            assert f'shading = "per-pixel" in objects[{k}]' in text and "glShadeModel(GL_FLAT)" not in text
    finally:
        off.release()


def harness_ids(off, scene):
    from tutor.accuracy.tessellation import coverage

    return coverage(off, scene)


def test_export_of_an_own_per_pixel_object_draws_it_smooth_as_mesa_does(display, tmp_path):
    """export-c of a smooth scene with one per-pixel object: gcc -Wall -Wextra builds it without a word, and its
    window equals `tutor render` of the same scene with that object smooth (GL 1.x's per-vertex equivalent)."""
    from tutor.render.headless import render_scene

    smooth = parse_scene(PER_PIXEL)
    own = dataclasses.replace(smooth, objects=(dataclasses.replace(smooth.objects[0], shading="per-pixel"),
                                               smooth.objects[1]))
    window = harness.compile_and_dump(own, tmp_path, display=display)
    assert _close(window, render_scene(smooth)) >= 0.999
    assert _close(window, render_scene(own)) < 0.999  # the tutor's own picture of it is per pixel
    # the object's comment is not the scene-wide note: import-c reads the scene back smooth, not per pixel
    back = import_c(tmp_path / "scene.c").scene
    assert back.state.shading == "smooth" and [o.shading for o in back.objects] == [None, None]
