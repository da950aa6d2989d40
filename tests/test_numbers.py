"""Numbers as GL holds them (issue 13, findings 2 and 7).

Every float field is a float32 from the moment it is loaded; a value beyond
float32's range is refused with the range; a scene in which GL would divide by
zero or by infinity in single precision is refused with the reason; values GL
accepts but leaves undefined are warnings (test_undefined.py).
"""

from __future__ import annotations

from decimal import Decimal

import numpy as np
import pytest

from float32 import f32, f32s
from tutor.app.state import Document, Edit, EditRefused, apply_edits
from tutor.codegen import program_text, snippet_text
from tutor.render.headless import render_scene
from tutor.scene import SceneError, dumps_scene, load_scene, parse_scene
from tutor.scene.numbers import FLOAT32_MAX, shortest_decimal, to_float32


def problems(text: str) -> list[str]:
    with pytest.raises(SceneError) as e:
        parse_scene(text)
    return [str(p) for p in e.value.problems]


# -- float32 at load -------------------------------------------------------------------


@pytest.mark.parametrize(
    "text,get,want",
    [
        ("[light_model]\nambient = [0.1, 0.2, 0.3, 1]", lambda s: s.light_model.ambient, f32s(0.1, 0.2, 0.3, 1)),
        ("[[lights]]\nposition = [0.1, 1, 1, 0.7]", lambda s: s.lights[0].position, f32s(0.1, 1, 1, 0.7)),
        ("[[lights]]\nspot_cutoff = 33.3", lambda s: (s.lights[0].spot_cutoff,), f32s(33.3)),
        ("[camera]\northo = [-1.1, 1.1, -1.3, 1.3, -0.1, 10]", lambda s: s.camera.ortho, f32s(-1.1, 1.1, -1.3, 1.3, -0.1, 10)),
        ("[camera]\nperspective = { fovy = 45.1, near = 0.1, far = 99.9 }",
         lambda s: (s.camera.perspective.fovy, s.camera.perspective.near, s.camera.perspective.far), f32s(45.1, 0.1, 99.9)),
        ("[[objects]]\nshape = 'sphere'\nradius = 0.3\ntransform = [{ rotate = [33.3, 0.1, 1, 0] }]",
         lambda s: (s.objects[0].arg("radius"),) + s.objects[0].transform[0].values, f32s(0.3, 33.3, 0.1, 1, 0)),
        ("[[objects]]\nshape = 'triangles'\nvertices = [[0.1, 0.2, 0.3], [1, 0, 0], [0, 1, 0]]",
         lambda s: s.objects[0].vertices[0], f32s(0.1, 0.2, 0.3)),
    ],
)
def test_each_float_field_is_float32_at_load(text, get, want):
    got = get(parse_scene(text))
    assert got == want
    assert all(float(np.float32(v)) == v for v in got)


def test_a_w_of_1e_320_is_a_directional_light_as_in_gl():
    light = parse_scene("[[lights]]\nposition = [1, 1, 1, 1e-320]").lights[0]
    assert light.position == (1.0, 1.0, 1.0, 0.0) and light.directional  # (GLfloat) 1e-320 is 0


@pytest.mark.parametrize("value", ["1e39", "-1e39", "3.5e38", "1e308"])
def test_a_value_beyond_float32_is_refused_with_the_range(value):
    (msg,) = problems(f"[[objects]]\nshape = 'cube'\ntransform = [{{ translate = [0, {value}, 0] }}]")
    assert msg.startswith("objects[0].transform[0].translate[1]: ")
    assert "outside float32's range -3.4028235e38..3.4028235e38" in msg


def test_the_largest_float32_is_accepted():
    pos = parse_scene("[[lights]]\nposition = [3.4028235e38, -3.4028235e38, 0, 0]").lights[0].position
    assert pos[:2] == (FLOAT32_MAX, -FLOAT32_MAX)


def test_a_range_is_checked_on_the_float32():
    # 90.000001 is the float32 90: GL accepts it as a cutoff; 90.00001 is not
    assert parse_scene("[[lights]]\nspot_cutoff = 90.000001").lights[0].spot_cutoff == 90.0
    (msg,) = problems("[[lights]]\nspot_cutoff = 90.00001")
    assert msg == "lights[0].spot_cutoff: 90.00001 is outside 0..90 (or 180)"
    (msg,) = problems("[camera]\nperspective = { near = 1e-46 }")  # 0 in float32
    assert msg == "camera.perspective.near: 1e-46 (as a float32, 0) must be > 0"


# -- written back as the shortest decimal ------------------------------------------------


def test_saved_files_read_as_written():
    text = "[light_model]\nambient = [0.1, 0.2, 0.3, 1]\n[camera]\northo = [-1.1, 1.1, -1.5, 1.5, -0.1, 10]\n"
    scene = parse_scene(text)
    saved = dumps_scene(scene)
    assert "ambient = [0.1, 0.2, 0.3, 1.0]" in saved and "0.10000000149011612" not in saved
    assert "-1.1," in saved and "1.1000000238418579" not in saved
    assert parse_scene(saved) == scene


def test_export_reads_as_written():
    scene = parse_scene("[light_model]\nambient = [0.1, 0.2, 0.3, 1]\n[camera]\northo = [-1.1, 1.1, -1.5, 1.5, -0.1, 10]\n")
    code = program_text(scene)
    assert "0.1f, 0.2f, 0.3f, 1.0f" in snippet_text(scene)
    assert "glOrtho(-1.1, 1.1," in code and "1.1000000238418579" not in code


def _digits(text: str) -> int:
    return len(Decimal(text).normalize().as_tuple().digits)


@pytest.mark.parametrize("x", [0.1, 1 / 3, 2.0**-149, 1e-40, 2.0**-126, 3.4028235e38, -7.2e-9, 123456.789, 0.0])
def test_shortest_decimal_gives_the_same_float32(x):
    y = shortest_decimal(x)
    assert np.float32(y) == np.float32(x)
    assert to_float32(float(repr(y))) == to_float32(x)
    assert _digits(repr(y)) <= _digits(str(np.float32(x)))  # as short as numpy's shortest (Dragon4)


def test_shortest_decimal_is_as_short_as_numpys_on_random_float32s():
    rng = np.random.default_rng(5)
    xs = np.concatenate([rng.uniform(-10, 10, 3000), 10.0 ** rng.uniform(-45, 38, 3000)]).astype(np.float32)
    for x in xs:
        y = shortest_decimal(float(x))
        assert np.float32(y) == x and _digits(repr(y)) <= _digits(str(x)), x


def test_an_edit_in_the_window_is_float32_too():
    scene = load_scene("lightmaterial")
    new = apply_edits(scene, [Edit("lights[0].diffuse", scene.lights[0].diffuse, (0.1, 0.2, 0.3, 1.0))])
    assert new.lights[0].diffuse == f32s(0.1, 0.2, 0.3, 1.0)
    with pytest.raises(EditRefused, match="outside float32's range"):
        apply_edits(scene, [Edit("lights[0].diffuse", scene.lights[0].diffuse, (1e39, 0.2, 0.3, 1.0))])


# -- GL's divisions --------------------------------------------------------------------


REFUSED = {
    "all attenuation 0": ("[[lights]]\nposition = [0, 0, 2, 1]\nconstant_attenuation = 0",
                          "lights[0]: constant, linear and quadratic attenuation are all 0: GL divides by zero"),
    "huge ortho box": ("[camera]\northo = [-3e38, 3e38, -1.5, 1.5, -10, 10]",
                       "camera.ortho: right - left = 6e+38 overflows float32"),
    "ortho box a window widens past float32": ("[camera]\northo = [-1e35, 1e35, -1.5, 1.5, -10, 10]",
                                               "(widened 16384 times to a window's aspect) overflows float32"),
    "huge depth range": ("[camera]\northo = [-1, 1, -1, 1, -3e38, 3e38]", "camera.ortho: far - near = 6e+38 overflows"),
    "subnormal ortho box": ("[camera]\northo = [-1e-40, 1e-40, -1.5, 1.5, -10, 10]",
                            "camera.ortho: right - left = 1.9999892e-40 is too small for float32"),
    "fovy 1e-40": ("[camera]\nperspective = { fovy = 1e-40 }", "camera.perspective.fovy: gluPerspective's matrix entry"),
    "huge near and far": ("[camera]\nperspective = { near = 3e38, far = 3.4e38 }", "camera.perspective.near: gluPerspective's"),
    "scale [1, 0, 1]": ("[[objects]]\nshape = 'sphere'\ntransform = [{ scale = [1, 0, 1] }]",
                        "objects[0].transform: glScalef(1, 0, 1) makes the modelview matrix singular"),
    "scale of 1e-9": ("[[objects]]\nshape = 'sphere'\ntransform = [{ scale = [1e-9, 1e-9, 1e-9] }]",
                      "objects[0].transform: the modelview's 3 x 3 determinant is 9.9999993e-28"),
    "scale of 1e20": ("[[objects]]\nshape = 'sphere'\ntransform = [{ scale = [1e20, 1e20, 1e20] }]",
                      "objects[0].transform: the modelview's 3 x 3 determinant is inf"),
    "rotation axis 3e38": ("[[objects]]\nshape = 'sphere'\ntransform = [{ rotate = [30, 3e38, 1, 0] }]",
                           "objects[0].transform[0].rotate: the axis's squared length 9e+76 overflows float32"),
    "rotation axis 1e308": ("[[objects]]\nshape = 'sphere'\ntransform = [{ rotate = [30, 1e308, 1, 0] }]",
                            "objects[0].transform[0].rotate[1]: 1e+308 is outside float32's range"),
    "tiny rotation axis": ("[[objects]]\nshape = 'sphere'\ntransform = [{ rotate = [30, 1e-5, 1e-5, 0] }]",
                           "objects[0].transform[0].rotate: the axis is 1.4142135e-05 long"),
}


@pytest.mark.parametrize("case", sorted(REFUSED))
def test_a_division_gl_cannot_make_is_refused_with_the_reason(case):
    text, start = REFUSED[case]
    found = problems(text)
    assert len(found) == 1 and start in found[0], found


@pytest.mark.parametrize(
    "text",
    [
        "[[lights]]\nposition = [0, 0, 1, 0]\nconstant_attenuation = 0",  # directional: GL attenuates nothing
        "[[lights]]\nposition = [0, 0, 2, 1]\nconstant_attenuation = 0\nquadratic_attenuation = 1e-30",
        "[camera]\northo = [-1e34, 1e34, -1e-38, 1e-38, -3.4e38, 0]",
        "[camera]\nperspective = { fovy = 1e-30, near = 1e-30, far = 1e30 }",
        "[[objects]]\nshape = 'sphere'\ntransform = [{ scale = [1e-8, 1e-8, 1e-8] }, { rotate = [30, 1e-5, 0, 0] }]",
        "[[objects]]\nshape = 'sphere'\ntransform = [{ rotate = [30, 1e19, 1e19, 0] }]",
    ],
)
def test_the_edges_gl_computes_are_accepted(text):
    parse_scene(text)


def test_an_edit_that_makes_gl_divide_by_zero_is_refused_in_the_window():
    doc = Document(parse_scene("[[lights]]\nposition = [0, 0, 2, 1]\nconstant_attenuation = 0\nlinear_attenuation = 1"))
    assert not doc.apply([Edit("lights[0].linear_attenuation", 1.0, 0.0)])
    assert doc.scene.lights[0].linear_attenuation == 1.0


def test_the_huge_ortho_box_of_the_issue_no_longer_reaches_the_world_view():
    # it used to pass `check`, raise LinAlgError in the world view and render the screen view black
    with pytest.raises(SceneError):
        parse_scene("[camera]\northo = [-1e308, 1e308, -1.5, 1.5, -10, 10]")
    widest = parse_scene("[camera]\northo = [-1e34, 1e34, -1.5, 1.5, -10, 10]\n[[objects]]\nshape = 'cube'")
    assert render_scene(widest, view="world", size=(64, 48)).shape == (48, 64, 3)
