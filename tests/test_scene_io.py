"""The scene-file layer against its contract, the course's scene-format.md (docs/scene-format.md).

Round trips (presets, random scenes), one test per validation rule with its exact path and a
message that names the value and the allowed range, fuzzing of the loader, atomic save,
``get_path``/``set_path``, and the shipped presets against their sources.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import tomllib
from pathlib import Path

import numpy as np
import pytest
import tomli_w
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from float32 import as_float32, f32, f32s
from random_scenes import random_material, random_scene, random_transform
from tutor.scene import (
    Camera,
    ColorMaterial,
    Light,
    LightModel,
    LookAt,
    Material,
    Object,
    Perspective,
    Scene,
    SceneError,
    State,
    Transform,
    dumps_scene,
    get_path,
    load_scene,
    parse_scene,
    presets,
    save_scene,
    scene_from_dict,
    set_path,
)
from tutor.scene.model import SHAPE_ARG_INFO, SHAPE_ARGS

PRESET_SCENES = sorted(presets.scene_names())
PRESET_FILES = {name: presets.scene_path(name) for name in PRESET_SCENES}
# the course lecture, in the project's shared folder beside the repository (../shared/seed)
SEED_DIR = Path(__file__).resolve().parents[2] / "shared" / "seed"


# -- helpers -----------------------------------------------------------------------------------


def problems(text: str) -> list[tuple[str, str]]:
    """(path, message) of every problem parse_scene reports; fails if the text loads."""
    with pytest.raises(SceneError) as info:
        parse_scene(text)
    probs = info.value.problems
    assert probs, "SceneError without problems"
    return [(p.path, p.message) for p in probs]


def only_problem(text: str) -> tuple[str, str]:
    probs = problems(text)
    assert len(probs) == 1, probs
    return probs[0]


def message_at(text: str, path: str) -> str:
    """The message of the one problem at ``path`` (other problems are allowed)."""
    probs = problems(text)
    found = [m for p, m in probs if p == path]
    assert len(found) == 1, f"expected one problem at {path!r}, got {probs}"
    return found[0]


def two_lights(second: str) -> str:
    """A file with lights[0] valid and ``second`` as the body of lights[1]."""
    return f"[[lights]]\nid = 0\n\n[[lights]]\nid = 1\n{second}\n"


def rich_scene(rng: np.random.Generator) -> Scene:
    """random_scene plus everything it leaves out: every shape with random arguments, named
    materials referred to by name, presets by name, triangles with normals and colors, clip
    planes, ortho cameras, strings that need escaping, a non-square size."""
    base = random_scene(rng)
    names = [f"m{i}" for i in range(int(rng.integers(0, 3)))] + ["odd name.x"]
    mats = tuple((n, random_material(rng)) for n in names)
    refs = [None, "gold", "pewter", names[-1], random_material(rng)]
    objs = list(base.objects)
    for shape, arg_defs in SHAPE_ARGS.items():
        args = []
        for name, default in arg_defs:
            if isinstance(default, bool):
                args.append((name, bool(rng.random() < 0.5)))
            elif isinstance(default, str):  # an OBJ model's path and choices
                # a scene read from a file holds its OBJ paths absolute (the reader joins them to its folder)
                choices = SHAPE_ARG_INFO[name].choice_values or ("/models/a b.obj", "/abs/m.obj", '/q"uote.obj')
                args.append((name, choices[int(rng.integers(len(choices)))]))
            elif isinstance(default, int):
                args.append((name, int(rng.integers(2, 60))))
            else:
                args.append((name, float(rng.uniform(0.01, 3.0))))
        kw = {}
        if shape in ("triangles", "lines"):
            n = (3 if shape == "triangles" else 2) * int(rng.integers(1, 4))
            kw["vertices"] = tuple(tuple(float(x) for x in rng.normal(0, 1, 3)) for _ in range(n))
            if rng.random() < 0.6:
                kw["normals"] = tuple(tuple(float(x) for x in rng.normal(0, 1, 3)) for _ in range(n))
            if rng.random() < 0.6:
                kw["colors"] = tuple(tuple(float(x) for x in rng.uniform(0, 1, 4)) for _ in range(n))
        objs.append(
            Object(
                shape=shape,
                args=tuple(args),
                transform=random_transform(rng),
                material=refs[int(rng.integers(len(refs)))],
                back_material=refs[int(rng.integers(len(refs)))],
                color=tuple(float(x) for x in rng.uniform(-0.5, 1.5, 4)),
                front_face=["ccw", "cw", None][int(rng.integers(3))],
                **kw,
            )
        )
    planes = tuple(tuple(float(x) for x in rng.normal(0, 1, 4)) for _ in range(int(rng.integers(0, 7))))
    camera = base.camera
    if rng.random() < 0.5:
        camera = Camera(look_at=base.camera.look_at, ortho=(-2.0, 2.0, -1.5, 1.5, -10.0, 10.0))
    return dataclasses.replace(
        base,
        title='a "title" with\nnewlines, \\backslashes\\ and ünïcödé \t tabs',
        notes="multi\nline\n\nnotes ''' \"\"\" ",
        size=(int(rng.integers(1, 2000)), int(rng.integers(1, 2000))),
        clear_color=tuple(float(x) for x in rng.uniform(0, 1, 4)),
        camera=camera,
        state=dataclasses.replace(
            base.state,
            shading=["smooth", "flat", "per-pixel"][int(rng.integers(3))],
            cull_face=["none", "back", "front", "front_and_back"][int(rng.integers(4))],
            depth_test=bool(rng.random() < 0.5),
            clip_planes=planes,
        ),
        materials=mats,
        objects=tuple(objs),
    )


# -- 1. round trips and defaults ---------------------------------------------------------------


@pytest.mark.parametrize("name", PRESET_SCENES)
def test_preset_round_trip(name, tmp_path):
    scene = load_scene(name)
    assert parse_scene(dumps_scene(scene)) == scene
    path = tmp_path / f"{name}.toml"
    save_scene(scene, path)
    assert load_scene(path) == scene
    # A saved file is explicit: it starts with the format number it was written in.
    assert tomllib.loads(path.read_text(encoding="utf-8"))["format"] == 1


@pytest.mark.parametrize("seed", range(25))
def test_random_scene_round_trip(seed, tmp_path):
    drawn = random_scene(np.random.default_rng(seed))
    scene = parse_scene(dumps_scene(drawn))
    assert scene == as_float32(drawn)  # each float as GL holds it
    assert parse_scene(dumps_scene(scene)) == scene
    save_scene(scene, tmp_path / "s.toml")
    assert load_scene(tmp_path / "s.toml") == scene


@pytest.mark.parametrize("seed", range(15))
def test_rich_scene_round_trip(seed, tmp_path):
    drawn = rich_scene(np.random.default_rng(1000 + seed))
    scene = parse_scene(dumps_scene(drawn))
    assert scene == as_float32(drawn)
    text = dumps_scene(scene)
    back = parse_scene(text)
    assert back == scene
    save_scene(scene, tmp_path / "s.toml")
    assert load_scene(tmp_path / "s.toml") == scene


@settings(max_examples=40, deadline=None)
@given(st.integers(min_value=0, max_value=2**63 - 1))
def test_random_scene_round_trip_hypothesis(seed):
    for make in (random_scene, rich_scene):
        scene = make(np.random.default_rng(seed))
        assert parse_scene(dumps_scene(scene)) == as_float32(scene)


@settings(max_examples=60, deadline=None)
@given(title=st.text(max_size=200), notes=st.text(max_size=200))
def test_strings_round_trip(title, notes):
    scene = Scene(title=title, notes=notes)
    assert parse_scene(dumps_scene(scene)) == scene


def test_round_trip_keeps_float_types_for_saved_integers():
    # A float argument given as an int (radius = 2) comes back as the float 2.0, an int argument
    # stays an int: the file is the same whichever way the scene was built.
    s = Scene(objects=(Object("sphere", args=(("radius", 2), ("slices", 7))),))
    back = parse_scene(dumps_scene(s))
    assert back.objects[0].arg("radius") == 2.0 and isinstance(back.objects[0].arg("radius"), float)
    assert back.objects[0].arg("slices") == 7 and isinstance(back.objects[0].arg("slices"), int)


@pytest.mark.parametrize("text", ["", "\n\n", "# only a comment\n", "format = 1\n"])
def test_empty_file_is_gl_defaults(text):
    scene = parse_scene(text)
    assert scene == Scene()
    assert scene.lights == () and scene.objects == () and scene.materials == ()
    # The GL defaults themselves (spelled out, so a wrong default in model.py fails here).
    assert scene.size == (500, 500)
    assert scene.clear_color == (0.0, 0.0, 0.0, 0.0)
    assert scene.camera == Camera(None, None, None)
    assert scene.camera.ortho_box() == (-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    st_ = scene.state
    assert (st_.lighting, st_.depth_test, st_.normalize, st_.rescale_normal) == (False,) * 4
    assert (st_.shading, st_.cull_face, st_.color_material, st_.clip_planes) == ("smooth", "none", None, ())
    lm = scene.light_model
    assert lm.ambient == f32s(0.2, 0.2, 0.2, 1.0)
    assert (lm.local_viewer, lm.two_side, lm.color_control) == (False, False, "single_color")


def test_zero_byte_file_loads(tmp_path):
    p = tmp_path / "empty.toml"
    p.write_bytes(b"")
    assert load_scene(p) == Scene()


def test_rgb_color_gets_alpha_one():
    s = parse_scene(
        "clear_color = [0.1, 0.2, 0.3]\n"
        "[light_model]\nambient = [0.5, 0.5, 0.5]\n"
        "[[lights]]\ndiffuse = [0.25, 0.5, 0.75]\nspecular = [1, 0, 0]\nambient = [0, 0, 0.5]\n"
        "[materials.m]\nambient_and_diffuse = [0.3, 0.4, 0.5]\nspecular = [1, 1, 1]\nemission = [0.1, 0, 0]\n"
        "[[objects]]\nshape = 'cube'\ncolor = [0.9, 0.8, 0.7]\nmaterial = 'm'\n"
        "[[objects]]\nshape = 'triangles'\nvertices = [[0, 0], [1, 0], [0, 1]]\ncolors = [[1, 0, 0], [0, 1, 0, 0.5], [0, 0, 1]]\n"
    )
    assert s.clear_color == f32s(0.1, 0.2, 0.3, 1.0)
    assert s.light_model.ambient == (0.5, 0.5, 0.5, 1.0)
    L = s.lights[0]
    assert (L.diffuse, L.specular, L.ambient) == ((0.25, 0.5, 0.75, 1.0), (1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.5, 1.0))
    m = s.material_dict["m"]
    assert m.ambient == m.diffuse == f32s(0.3, 0.4, 0.5, 1.0)
    assert (m.specular, m.emission) == ((1.0, 1.0, 1.0, 1.0), f32s(0.1, 0.0, 0.0, 1.0))
    assert s.objects[0].color == f32s(0.9, 0.8, 0.7, 1.0)
    assert s.objects[1].colors == ((1.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 0.5), (0.0, 0.0, 1.0, 1.0))
    # 2-D vertices get z = 0
    assert s.objects[1].vertices == ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0))


def test_colors_are_not_clamped_on_input():
    s = parse_scene("[light_model]\nambient = [-0.5, 2.0, 1.5, 3]\n")
    assert s.light_model.ambient == (-0.5, 2.0, 1.5, 3.0)


def test_light_defaults_light0_white_others_black():
    s = parse_scene("[[lights]]\nid = 0\n[[lights]]\nid = 3\n")
    white, black = (1.0, 1.0, 1.0, 1.0), (0.0, 0.0, 0.0, 1.0)
    L0, L3 = s.lights
    assert (L0.id, L0.diffuse, L0.specular) == (0, white, white)
    assert (L3.id, L3.diffuse, L3.specular) == (3, black, black)
    for L in (L0, L3):
        assert L.enabled is True  # a listed light is on
        assert L.frame == "world"
        assert L.ambient == black
        assert L.position == (0.0, 0.0, 1.0, 0.0)
        assert L.spot_direction == (0.0, 0.0, -1.0)
        assert (L.spot_exponent, L.spot_cutoff) == (0.0, 180.0)
        assert (L.constant_attenuation, L.linear_attenuation, L.quadratic_attenuation) == (1.0, 0.0, 0.0)
    # the model agrees with the file
    assert Light(id=0).diffuse == white and Light(id=5).specular == black
    # lights that are not listed are absent (disabled, as in GL)
    assert s.light(1) is None and s.light(3) is L3


def test_light_without_id_takes_its_index():
    s = parse_scene("[[lights]]\n[[lights]]\n[[lights]]\nenabled = false\n")
    assert [L.id for L in s.lights] == [0, 1, 2]
    assert s.lights[0].diffuse == (1.0, 1.0, 1.0, 1.0) and s.lights[1].diffuse == (0.0, 0.0, 0.0, 1.0)
    assert s.lights[2].enabled is False
    # an explicit id that an earlier index-id already took is a duplicate
    path, msg = only_problem("[[lights]]\n[[lights]]\nid = 0\n")
    assert path == "lights[1].id" and "lights[0]" in msg


def test_color_material_defaults_and_absence():
    assert parse_scene("[state]\nlighting = true\n").state.color_material is None
    assert parse_scene("[state]\ncolor_material = {}\n").state.color_material == ColorMaterial("front_and_back", "ambient_and_diffuse")
    cm = parse_scene("[state]\ncolor_material = { face = 'back', mode = 'specular' }\n").state.color_material
    assert cm == ColorMaterial("back", "specular")


def test_material_defaults():
    s = parse_scene("[materials.plain]\n[[objects]]\nshape = 'cube'\nmaterial = {}\n")
    for m in (s.material_dict["plain"], s.objects[0].material):
        assert m == Material(f32s(0.2, 0.2, 0.2, 1.0), f32s(0.8, 0.8, 0.8, 1.0), (0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0), 0.0)


@pytest.mark.parametrize("shape", sorted(SHAPE_ARGS))
def test_front_face_default_teapot_cw_others_ccw(shape):
    extra = {"triangles": "vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n", "obj": "path = 'm.obj'\n",
             "lines": "vertices = [[0, 0, 0], [1, 0, 0]]\n"}.get(shape, "")
    s = parse_scene(f"[[objects]]\nshape = '{shape}'\n{extra}")
    assert s.objects[0].front_face == ("cw" if shape == "teapot" else "ccw")
    assert Object(shape=shape).front_face == ("cw" if shape == "teapot" else "ccw")
    # an explicit front_face wins, also on the teapot
    s = parse_scene(f"[[objects]]\nshape = '{shape}'\n{extra}front_face = 'ccw'\n")
    assert s.objects[0].front_face == "ccw"


def test_shape_argument_defaults():
    s = parse_scene(
        "[[objects]]\nshape = 'sphere'\n[[objects]]\nshape = 'cone'\n[[objects]]\nshape = 'torus'\n"
        "[[objects]]\nshape = 'cylinder'\n[[objects]]\nshape = 'cube'\n[[objects]]\nshape = 'teapot'\nsize = 0.5\n"
    )
    sphere, cone, torus, cyl, cube, teapot = s.objects
    assert sphere.arg_dict == {"radius": 1.0, "slices": 20, "stacks": 16}
    assert cone.arg_dict == {"base": 1.0, "height": 1.0, "slices": 20, "stacks": 16}
    assert torus.arg_dict == {"inner_radius": 0.25, "outer_radius": 0.75, "sides": 28, "rings": 28}
    assert cyl.arg_dict == {"radius": 1.0, "height": 1.0, "slices": 20, "stacks": 16}
    assert cube.arg_dict == {"size": 1.0} and teapot.arg_dict == {"size": 0.5}


def test_format_field_written_first_and_required_when_asked():
    text = dumps_scene(Scene())
    assert text.lstrip().startswith("format = 1")
    _, probs = scene_from_dict({}, require_format=True)
    assert [p.path for p in probs] == ["format"]
    assert scene_from_dict({"format": 1}, require_format=True)[1] == []


# -- 2. validation: one test per rule ----------------------------------------------------------


def test_spot_cutoff_95_exact_message_for_the_second_light():
    assert only_problem(two_lights("spot_cutoff = 95")) == ("lights[1].spot_cutoff", "95 is outside 0..90 (or 180)")
    with pytest.raises(SceneError) as info:
        parse_scene(two_lights("spot_cutoff = 95"), source="a.toml")
    assert str(info.value) == "a.toml: lights[1].spot_cutoff: 95 is outside 0..90 (or 180)"


@pytest.mark.parametrize("value", ["-1", "90.5", "179", "180.5", "360", "-180"])
def test_spot_cutoff_out_of_range(value):
    path, msg = only_problem(two_lights(f"spot_cutoff = {value}"))
    assert path == "lights[1].spot_cutoff"
    assert msg.startswith(f"{value} ") and "0..90" in msg and "180" in msg


@pytest.mark.parametrize("value", [0, 45, 90, 180])
def test_spot_cutoff_allowed(value):
    assert parse_scene(two_lights(f"spot_cutoff = {value}")).lights[1].spot_cutoff == value


def test_message_names_the_value_exactly():
    # 6 significant digits would print 128.0001 as "128" next to "0..128": nonsense.
    path, msg = only_problem("[materials.m]\nshininess = 128.0001\n")
    assert path == "materials.m.shininess"
    assert msg.startswith("128.0001 ") and "0..128" in msg
    path, msg = only_problem(two_lights("spot_cutoff = 90.00001"))
    assert msg.startswith("90.00001 is outside")


@pytest.mark.parametrize(
    "where,path",
    [
        ("[materials.m]\nshininess = {v}\n", "materials.m.shininess"),
        ("[[objects]]\nshape = 'cube'\nmaterial = {{ shininess = {v} }}\n", "objects[0].material.shininess"),
        ("[[objects]]\nshape = 'cube'\nback_material = {{ shininess = {v} }}\n", "objects[0].back_material.shininess"),
        (two_lights("spot_exponent = {v}"), "lights[1].spot_exponent"),
    ],
)
@pytest.mark.parametrize("value", ["-0.5", "-1", "128.5", "129", "1000"])
def test_shininess_and_spot_exponent_outside_0_128(where, path, value):
    p, msg = only_problem(where.format(v=value))
    assert p == path
    assert msg == f"{value} is outside 0..128"


@pytest.mark.parametrize("value", [0, 0.0, 64.5, 128])
def test_shininess_and_spot_exponent_edges_allowed(value):
    s = parse_scene(f"[materials.m]\nshininess = {value}\n" + two_lights(f"spot_exponent = {value}"))
    assert s.material_dict["m"].shininess == value and s.lights[1].spot_exponent == value


@pytest.mark.parametrize("key", ["constant_attenuation", "linear_attenuation", "quadratic_attenuation"])
def test_negative_attenuation(key):
    path, msg = only_problem(two_lights(f"{key} = -0.25"))
    assert path == f"lights[1].{key}"
    assert msg == "-0.25 must be >= 0"
    assert parse_scene(two_lights(f"{key} = 0")).lights[1] is not None


@pytest.mark.parametrize("value", [8, -1, 100])
def test_light_id_outside_0_7(value):
    path, msg = only_problem(f"[[lights]]\nid = {value}\n")
    assert path == "lights[0].id"
    assert msg == f"{value} is outside 0..7"


def test_light_id_7_allowed():
    assert parse_scene("[[lights]]\nid = 7\n").lights[0].id == 7


def test_light_id_used_twice():
    path, msg = only_problem("[[lights]]\nid = 2\n[[lights]]\nid = 5\n[[lights]]\nid = 2\n")
    assert path == "lights[2].id"
    assert msg.startswith("2 ") and "lights[0]" in msg


def test_light_id_not_a_whole_number():
    path, msg = only_problem("[[lights]]\nid = 1.5\n")
    assert path == "lights[0].id" and msg.startswith("1.5 ") and "whole number" in msg


TESSELLATION = [
    ("sphere", "slices", 1),
    ("sphere", "stacks", 2),
    ("cone", "slices", 1),
    ("cone", "stacks", 1),
    ("cylinder", "slices", 1),
    ("cylinder", "stacks", 1),
    ("torus", "sides", 2),
    ("torus", "rings", 2),
]


@pytest.mark.parametrize("shape,arg,minimum", TESSELLATION)
def test_tessellation_below_glut_minimum(shape, arg, minimum):
    for bad in (minimum - 1, -3):
        path, msg = only_problem(f"[[objects]]\nshape = '{shape}'\n{arg} = {bad}\n")
        assert path == f"objects[0].{arg}"
        assert msg.startswith(f"{bad} ")
        assert re.search(rf"(>= {minimum}\b|\b{minimum}\.\.\d+)", msg), msg
    s = parse_scene(f"[[objects]]\nshape = '{shape}'\n{arg} = {minimum}\n")
    assert s.objects[0].arg(arg) == minimum


@pytest.mark.parametrize("shape,arg", [("sphere", "slices"), ("torus", "rings")])
def test_tessellation_must_be_whole(shape, arg):
    path, msg = only_problem(f"[[objects]]\nshape = '{shape}'\n{arg} = 2.5\n")
    assert path == f"objects[0].{arg}" and msg.startswith("2.5 ")


@pytest.mark.parametrize("key", ["radius", "size", "height", "inner_radius"])
def test_shape_sizes_must_be_positive(key):
    shape = {"radius": "sphere", "size": "cube", "height": "cone", "inner_radius": "torus"}[key]
    path, msg = only_problem(f"[[objects]]\nshape = '{shape}'\n{key} = -1\n")
    assert path == f"objects[0].{key}" and msg.startswith("-1 ") and "> 0" in msg


@pytest.mark.parametrize("literal", ["nan", "+nan", "-nan", "inf", "+inf", "-inf"])
@pytest.mark.parametrize(
    "template,path",
    [
        ("[materials.m]\nshininess = {v}\n", "materials.m.shininess"),
        ("[light_model]\nambient = [0.1, {v}, 0.1, 1]\n", "light_model.ambient[1]"),
        ("[[lights]]\nposition = [0, 0, {v}, 1]\n", "lights[0].position[2]"),
        ("[[lights]]\nlinear_attenuation = {v}\n", "lights[0].linear_attenuation"),
        ("[[objects]]\nshape = 'sphere'\nradius = {v}\n", "objects[0].radius"),
        ("[[objects]]\nshape = 'sphere'\nslices = {v}\n", "objects[0].slices"),
        ("[camera]\nperspective = {{ fovy = {v} }}\n", "camera.perspective.fovy"),
        ("[state]\nclip_planes = [[0, 1, 0, {v}]]\n", "state.clip_planes[0][3]"),
        ("[[objects]]\nshape = 'cube'\ntransform = [{{ translate = [0, {v}, 0] }}]\n", "objects[0].transform[0].translate[1]"),
    ],
)
def test_nan_and_infinity_are_errors(template, path, literal):
    p, msg = only_problem(template.format(v=literal))
    assert p == path
    assert ("nan" if "nan" in literal else "inf") in msg


@pytest.mark.parametrize("n", [0, 1, 2, 5])
@pytest.mark.parametrize(
    "template,path",
    [
        ("clear_color = {c}\n", "clear_color"),
        ("[light_model]\nambient = {c}\n", "light_model.ambient"),
        (two_lights("diffuse = {c}"), "lights[1].diffuse"),
        ("[materials.m]\nemission = {c}\n", "materials.m.emission"),
        ("[[objects]]\nshape = 'cube'\ncolor = {c}\n", "objects[0].color"),
    ],
)
def test_colors_of_wrong_length(template, path, n):
    p, msg = only_problem(template.format(c=[0.5] * n))
    assert p == path
    assert f"{n} numbers" in msg and "3 or 4" in msg


@pytest.mark.parametrize(
    "text,path,fragments",
    [
        ("[[lights]]\nspot_exponent = '5'\n", "lights[0].spot_exponent", ["'5'", "a string", "number"]),
        ("[materials.m]\nshininess = true\n", "materials.m.shininess", ["true", "a boolean", "number"]),
        ("[state]\nlighting = 1\n", "state.lighting", ["1 ", "true or false"]),
        ("[light_model]\ntwo_side = 'yes'\n", "light_model.two_side", ["'yes'", "true or false"]),
        ("title = 5\n", "title", ["5 ", "string"]),
        ("notes = [1]\n", "notes", ["[1]", "string"]),
        ("camera = [1, 2]\n", "camera", ["a list", "table"]),
        ("state = 3\n", "state", ["3 ", "table"]),
        ("[lights]\nid = 0\n", "lights", ["a table", "[[lights]]"]),
        ("[objects]\nshape = 'cube'\n", "objects", ["a table", "[[objects]]"]),
        ("materials = 'gold'\n", "materials", ["'gold'", "[materials.NAME]"]),
        ("[light_model]\nambient = [0, 'a', 0]\n", "light_model.ambient[1]", ["'a'", "number"]),
        ("[light_model]\nambient = 0.5\n", "light_model.ambient", ["0.5", "a list"]),
        ("[state]\nshade_model = 'phong'\n", "state.shade_model", ["'phong'", "'smooth'", "'flat'"]),
        ("[state]\nshading = 'phong'\n", "state.shading", ["'phong'", "'flat'", "'smooth'", "'per-pixel'"]),
        ("[state]\nshading = 'flat'\nper_pixel = true\n", "state.shading", ["shade_model or per_pixel", "alone"]),
        ("[state]\ncull_face = 1\n", "state.cull_face", ["1 ", "'back'"]),
        ("[[lights]]\nframe = 'object'\n", "lights[0].frame", ["'object'", "'world'", "'eye'"]),
        ("[light_model]\ncolor_control = 'separate'\n", "light_model.color_control", ["'separate'", "'separate_specular_color'"]),
        ("[state]\ncolor_material = { mode = 'shiny' }\n", "state.color_material.mode", ["'shiny'", "'ambient_and_diffuse'"]),
        ("[state]\ncolor_material = { face = 'both' }\n", "state.color_material.face", ["'both'", "'front_and_back'"]),
        ("[[objects]]\nshape = 'cube'\nfront_face = 'left'\n", "objects[0].front_face", ["'left'", "'ccw'", "'cw'"]),
        ("[[objects]]\nshape = 'cube'\nmaterial = 3\n", "objects[0].material", ["3 ", "material name"]),
        ("[[objects]]\nshape = 'cube'\ntransform = { translate = [0, 0, 0] }\n", "objects[0].transform", ["a table", "list"]),
        ("[[objects]]\nshape = 'cube'\ntransform = [{ rotate = [1, 2, 3] }]\n", "objects[0].transform[0].rotate", ["3 numbers", "expected 4"]),
        ("[[objects]]\nshape = 'cube'\ntransform = [{ translate = [1, 2, 3], scale = [1, 1, 1] }]\n", "objects[0].transform[0]", ["exactly one"]),
        ("[[lights]]\nposition = [0, 0, 1]\n", "lights[0].position", ["3 numbers", "expected 4"]),
        ("[[lights]]\nspot_direction = [0, 0, -1, 0]\n", "lights[0].spot_direction", ["4 numbers", "expected 3"]),
        ("size = [500]\n", "size", ["[500]", "[width, height]"]),
        ("size = [0, 100]\n", "size[0]", ["0 ", "1..16384"]),
        ("size = [100, 2.5]\n", "size[1]", ["2.5", "whole number"]),
        ("format = 'one'\n", "format", ["'one'", "whole number"]),
        ("format = 0\n", "format", ["0 ", ">= 1"]),
        ("shape_date = 1979-05-27\n", "shape_date", ["unknown key"]),
        ("[[lights]]\nspot_cutoff = 1979-05-27\n", "lights[0].spot_cutoff", ["1979-05-27", "number"]),
    ],
)
def test_wrong_types(text, path, fragments):
    p, msg = only_problem(text)
    assert p == path
    for f in fragments:
        assert f in msg, (f, msg)
    assert not msg.startswith("int ") and not msg.startswith("float "), msg  # the value, not its type


@pytest.mark.parametrize(
    "text,path",
    [
        ("colour = [0, 0, 0]\n", "colour"),
        ("[state]\nlightning = true\n", "state.lightning"),
        ("[state]\ncolor_material = { face = 'front', modes = 'diffuse' }\n", "state.color_material.modes"),
        ("[light_model]\nambiant = [0, 0, 0]\n", "light_model.ambiant"),
        ("[camera]\nfov = 60\n", "camera.fov"),
        ("[camera]\nlook_at = { eye = [0, 0, 5], target = [0, 0, 0] }\n", "camera.look_at.target"),
        ("[camera]\nperspective = { fovy = 60, aspect = 1 }\n", "camera.perspective.aspect"),
        (two_lights("difuse = [1, 1, 1]"), "lights[1].difuse"),
        ("[materials.wood]\nshine = 10\n", "materials.wood.shine"),
        ("[materials.wood]\nambient_and_difuse = [1, 0, 0]\n", "materials.wood.ambient_and_difuse"),
        ("[[objects]]\nshape = 'cube'\nradius = 1\n", "objects[0].radius"),
        ("[[objects]]\nshape = 'sphere'\nsize = 1\n", "objects[0].size"),
        ("[[objects]]\nshape = 'tetrahedron'\nsize = 1\n", "objects[0].size"),
        ("[[objects]]\nshape = 'teapot'\nslices = 8\n", "objects[0].slices"),
        ("[[objects]]\nshape = 'cube'\nvertices = [[0, 0, 0]]\n", "objects[0].vertices"),
        ("[[objects]]\nshape = 'cube'\nmaterial = { shine = 3 }\n", "objects[0].material.shine"),
        ("[[objects]]\nshape = 'cube'\nback_material = { difuse = [1, 1, 1] }\n", "objects[0].back_material.difuse"),
        ("[[objects]]\nshape = 'cube'\ntransform = [{ translate = [0, 0, 0] }, { spin = [0, 0, 0] }]\n", "objects[0].transform[1].spin"),
        ("[[objects]]\nshape = 'cube'\n[[objects]]\nshape = 'triangles'\nvertices = [[0,0],[1,0],[0,1]]\nnormal = [[0,0,1]]\n", "objects[1].normal"),
    ],
)
def test_unknown_keys_name_their_path(text, path):
    p, msg = only_problem(text)
    assert p == path
    assert "unknown key" in msg


def test_unknown_key_message_lists_allowed_keys():
    _, msg = only_problem(two_lights("difuse = [1, 1, 1]"))
    assert "diffuse" in msg and "spot_cutoff" in msg


def test_unknown_key_with_a_newline_stays_on_one_line():
    # A quoted TOML key can hold any character; a problem is still one line (tutor check prints
    # one line per problem) and its path is unambiguous.
    for text in ('"bad\\nkey" = 1\n', '[[lights]]\n"dif use" = 1\n', '[materials."my\\nwood"]\nshine = 1\n'):
        for path, msg in problems(text):
            assert "\n" not in path and "\n" not in msg
    assert only_problem('[[lights]]\n"a.b" = 1\n')[0] == 'lights[0]."a.b"'


def test_format_newer_than_1():
    path, msg = only_problem("format = 2\n")
    assert path == "format"
    assert msg.startswith("2 ") and "format 1" in msg


def test_both_perspective_and_ortho():
    path, msg = only_problem("[camera]\nperspective = { fovy = 60 }\northo = [-1, 1, -1, 1, -1, 1]\n")
    assert path == "camera"
    assert "perspective" in msg and "ortho" in msg


def test_camera_degenerate_values():
    assert only_problem("[camera]\northo = [1, 1, -1, 1, -1, 1]\n")[0] == "camera.ortho"
    assert only_problem("[camera]\nperspective = { near = 2, far = 1 }\n")[0] == "camera.perspective.far"
    for fovy in ("0", "180", "-5", "200"):
        assert only_problem(f"[camera]\nperspective = {{ fovy = {fovy} }}\n") == (
            "camera.perspective.fovy",
            f"{fovy} is outside 0..180 (exclusive)",
        )
    assert only_problem("[camera]\nperspective = { near = 0 }\n")[0] == "camera.perspective.near"
    assert only_problem("[camera]\nlook_at = { eye = [0, 0, 1], center = [0, 0, 1] }\n")[0] == "camera.look_at"
    assert only_problem("[camera]\nlook_at = { eye = [0, 0, 1], center = [0, 0, 0], up = [0, 0, 3] }\n")[0] == "camera.look_at.up"


def test_at_most_6_clip_planes():
    six = ", ".join(["[0, 1, 0, 0]"] * 6)
    assert len(parse_scene(f"[state]\nclip_planes = [{six}]\n").state.clip_planes) == 6
    path, msg = only_problem(f"[state]\nclip_planes = [{six}, [1, 0, 0, 0]]\n")
    assert path == "state.clip_planes"
    assert "7" in msg and "6" in msg
    assert only_problem("[state]\nclip_planes = [[0, 1, 0]]\n")[0] == "state.clip_planes[0]"


def test_at_most_8_lights():
    eight = "".join(f"[[lights]]\nid = {i}\n" for i in range(8))
    assert len(parse_scene(eight).lights) == 8
    path, msg = only_problem(eight + "[[lights]]\n")
    assert path == "lights"
    assert "9" in msg and "8" in msg


def test_unknown_shape():
    path, msg = only_problem("[[objects]]\nshape = 'dodecahedrons'\n")
    assert path == "objects[0].shape"
    assert "'dodecahedrons'" in msg and "sphere" in msg and "rhombic_dodecahedron" in msg
    assert only_problem("[[objects]]\nradius = 1\n")[0] == "objects[0].shape"  # missing
    assert only_problem("[[objects]]\nshape = 3\n")[0] == "objects[0].shape"


def test_unknown_material_name():
    path, msg = only_problem("[[objects]]\nshape = 'cube'\nmaterial = 'goldd'\n")
    assert path == "objects[0].material" and "'goldd'" in msg
    path, msg = only_problem("[[objects]]\nshape = 'cube'\nmaterial = 'gold'\nback_material = 'wood'\n")
    assert path == "objects[0].back_material" and "'wood'" in msg
    # a scene material, wherever [materials] sits in the file, and a preset are both fine
    s = parse_scene("[[objects]]\nshape = 'cube'\nmaterial = 'wood'\nback_material = 'ruby'\n[materials.wood]\nshininess = 3\n")
    assert s.objects[0].material == "wood" and s.objects[0].back_material == "ruby"


def test_ambient_and_diffuse_together_with_ambient():
    path, msg = only_problem("[materials.m]\nambient_and_diffuse = [1, 0, 0]\nambient = [0, 1, 0]\n")
    assert path == "materials.m.ambient"


@pytest.mark.parametrize("n", [1, 2, 4, 5, 7])
def test_triangles_vertex_count_not_multiple_of_3(n):
    verts = ", ".join(["[0, 0, 0]"] * n)
    path, msg = only_problem(f"[[objects]]\nshape = 'triangles'\nvertices = [{verts}]\n")
    assert path == "objects[0].vertices"
    assert f"{n} " in msg and "multiple of 3" in msg


def test_triangles_need_vertices():
    assert only_problem("[[objects]]\nshape = 'triangles'\n")[0] == "objects[0].vertices"
    assert only_problem("[[objects]]\nshape = 'triangles'\nvertices = []\n")[0] == "objects[0].vertices"
    p, msg = only_problem("[[objects]]\nshape = 'triangles'\nvertices = [[0, 0, 0], [1, 0], [0, 1, 0, 1]]\n")
    assert p == "objects[0].vertices[2]" and "4 numbers" in msg


@pytest.mark.parametrize("key,count", [("normals", 2), ("normals", 4), ("colors", 1), ("colors", 6)])
def test_triangles_per_vertex_count_mismatch(key, count):
    verts = "[[0, 0, 0], [1, 0, 0], [0, 1, 0]]"
    items = ", ".join(["[0, 0, 1]"] * count)
    path, msg = only_problem(f"[[objects]]\nshape = 'triangles'\nvertices = {verts}\n{key} = [{items}]\n")
    assert path == f"objects[0].{key}"
    assert str(count) in msg and "3" in msg


def test_triangles_with_matching_normals_and_colors():
    s = parse_scene(
        "[[objects]]\nshape = 'triangles'\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
        "normals = [[0, 0, 1], [0, 0, 1], [0, 0, 1]]\ncolors = [[1, 0, 0, 1], [0, 1, 0], [0, 0, 1]]\n"
    )
    o = s.objects[0]
    assert o.normals == ((0.0, 0.0, 1.0),) * 3
    assert o.colors[1] == (0.0, 1.0, 0.0, 1.0)


def test_every_problem_is_reported():
    text = """
format = 1
colour = 1
[state]
lightning = true
clip_planes = [[0, 1, 0]]
[light_model]
ambient = [0, 0]
[[lights]]
id = 0
spot_cutoff = 95
[[lights]]
id = 0
difuse = [1, 1, 1]
quadratic_attenuation = -1
[materials.wood]
shininess = 200
[[objects]]
shape = "sphere"
stacks = 1
[[objects]]
shape = "cube"
material = "nope"
[[objects]]
shape = "blob"
"""
    paths = [p for p, _ in problems(text)]
    expected = [
        "colour",
        "state.lightning",
        "state.clip_planes[0]",
        "light_model.ambient",
        "lights[0].spot_cutoff",
        "lights[1].difuse",
        "lights[1].id",
        "lights[1].quadratic_attenuation",
        "materials.wood.shininess",
        "objects[0].stacks",
        "objects[1].material",
        "objects[2].shape",
    ]
    assert sorted(paths) == sorted(expected)


def test_several_problems_in_one_light_and_one_object():
    probs = problems(two_lights("spot_cutoff = 95\nspot_exponent = -1\ndiffuse = [1]\nenabled = 'on'"))
    assert sorted(p for p, _ in probs) == sorted(
        ["lights[1].spot_cutoff", "lights[1].spot_exponent", "lights[1].diffuse", "lights[1].enabled"]
    )
    probs = problems("[[objects]]\nshape = 'torus'\nsides = 1\nrings = 0\ncolor = 'red'\nfront_face = 'up'\n")
    assert sorted(p for p, _ in probs) == sorted(
        ["objects[0].sides", "objects[0].rings", "objects[0].color", "objects[0].front_face"]
    )


def test_not_toml_and_not_utf8():
    path, msg = only_problem("this is = = not toml")
    assert path == "" and "TOML" in msg
    with pytest.raises(SceneError) as info:
        parse_scene(b"title = '\xff\xfe'\n")
    assert len(info.value.problems) == 1 and "UTF-8" in info.value.problems[0].message


def test_huge_integers_are_problems_not_crashes():
    for text in (
        "[[lights]]\nspot_exponent = 1" + "0" * 400 + "\n",
        "[[lights]]\nid = 1" + "0" * 400 + "\n",
        "size = [1" + "0" * 400 + ", 1]\n",
        "title = 1" + "0" * 5000 + "\n",  # more digits than Python's int() takes
    ):
        assert problems(text)


# -- 4. fuzzing the loader ---------------------------------------------------------------------

PRESET_TEXTS = [PRESET_FILES[n].read_text(encoding="utf-8") for n in PRESET_SCENES]
FUZZ = settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _loads_or_scene_error(data):
    try:
        scene = parse_scene(data)
    except SceneError as e:
        assert e.problems and all(isinstance(p.message, str) and p.message for p in e.problems)
        for p in e.problems:
            assert "\n" not in str(p)
        return None
    assert isinstance(scene, Scene)
    # whatever loads also saves and loads back the same
    assert parse_scene(dumps_scene(scene)) == scene
    return scene


@FUZZ
@given(st.text())
def test_fuzz_any_text(text):
    _loads_or_scene_error(text)


@FUZZ
@given(st.binary())
def test_fuzz_any_bytes(data):
    _loads_or_scene_error(data)


@st.composite
def mutated_preset(draw):
    text = draw(st.sampled_from(PRESET_TEXTS))
    chars = list(text)
    for _ in range(draw(st.integers(1, 8))):
        op = draw(st.sampled_from(["delete", "insert", "replace", "truncate", "duplicate"]))
        if not chars:
            break
        i = draw(st.integers(0, len(chars) - 1))
        if op == "delete":
            del chars[i : i + draw(st.integers(1, 20))]
        elif op == "insert":
            chars[i:i] = list(draw(st.text(alphabet=st.sampled_from('=[]{}",.#\n 0123456789-+einaftrux\'\\\x00é'), max_size=6)))
        elif op == "replace":
            chars[i] = draw(st.characters())
        elif op == "truncate":
            chars = chars[:i]
        else:
            j = draw(st.integers(0, len(chars) - 1))
            chars[j:j] = chars[i : i + draw(st.integers(1, 80))]
    return "".join(chars)


@FUZZ
@given(mutated_preset())
def test_fuzz_mutated_presets(text):
    _loads_or_scene_error(text)
    _loads_or_scene_error(text.encode("utf-8", "surrogatepass"))


# Structural fuzzing: valid TOML documents whose keys are the format's own, with values of
# every TOML type (random text is almost never TOML, so the validator needs this to be reached).
KEYS = sorted(
    {
        *"format title notes size clear_color camera state light_model lights materials objects".split(),
        *"look_at eye center up perspective fovy near far ortho".split(),
        *"lighting shading shade_model normalize rescale_normal depth_test cull_face color_material face mode clip_planes per_pixel".split(),
        *"ambient local_viewer two_side color_control id enabled frame position diffuse specular".split(),
        *"spot_direction spot_exponent spot_cutoff constant_attenuation linear_attenuation quadratic_attenuation".split(),
        *"emission shininess ambient_and_diffuse shape transform translate rotate scale material back_material".split(),
        *"color front_face vertices normals colors radius slices stacks size base height".split(),
        *"inner_radius outer_radius sides rings gold wood".split(),
    }
)
leaf = st.one_of(
    st.booleans(),
    st.integers(min_value=-(2**63), max_value=2**63 - 1),
    st.integers(min_value=-3, max_value=200),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, 1.0, 90.0, 95.0, 128.0, 180.0, -1.0]),
    st.sampled_from(["sphere", "cube", "teapot", "triangles", "torus", "gold", "world", "eye", "cw", "smooth"]),
    st.text(max_size=5),
)
documents = st.recursive(
    leaf,
    lambda children: st.one_of(
        st.lists(children, max_size=7),
        st.dictionaries(st.sampled_from(KEYS), children, max_size=6),
    ),
    max_leaves=40,
)


def _validate_document(doc):
    scene, probs = scene_from_dict(doc)
    assert (scene is None) == bool(probs)
    for p in probs:
        assert isinstance(p.path, str) and p.message and "\n" not in str(p)
    if scene is not None:
        assert parse_scene(dumps_scene(scene)) == scene


@FUZZ
@given(st.dictionaries(st.sampled_from(KEYS), documents, max_size=8))
def test_fuzz_documents(doc):
    _validate_document(doc)


def _leaf_paths(node, prefix=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaf_paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaf_paths(v, prefix + (i,))
    yield prefix


PRESET_DOCS = [tomllib.loads(t) for t in PRESET_TEXTS]


@FUZZ
@given(st.data())
def test_fuzz_preset_with_one_value_replaced(data):
    """A real scene with one field (anywhere in it) replaced by a value of any TOML type."""
    import copy

    doc = copy.deepcopy(data.draw(st.sampled_from(PRESET_DOCS)))
    paths = [p for p in _leaf_paths(doc) if p]
    for _ in range(data.draw(st.integers(1, 3))):
        path = data.draw(st.sampled_from(paths))
        node = doc
        try:
            for k in path[:-1]:
                node = node[k]
            node[path[-1]] = data.draw(documents)
        except (KeyError, IndexError, TypeError):
            pass  # an earlier replacement removed this path
    _validate_document(doc)
    # and as a file, through tomli_w and the loader
    try:
        text = tomli_w.dumps(doc)
    except (TypeError, ValueError):
        return
    _loads_or_scene_error(text)


# -- 5. atomic save and failed loads -----------------------------------------------------------


def _write_old(tmp_path) -> tuple[Path, bytes]:
    target = tmp_path / "scene.toml"
    old = dumps_scene(load_scene("light")).encode("utf-8")
    target.write_bytes(old)
    return target, old


@pytest.mark.parametrize("fail", ["fsync", "replace", "write"])
def test_failed_save_keeps_old_file_and_leaves_no_temp(tmp_path, monkeypatch, fail):
    import tutor.scene.io as scene_io

    target, old = _write_old(tmp_path)

    def boom(*args, **kwargs):
        raise OSError(28, "No space left on device")

    if fail == "write":
        real_fdopen = os.fdopen

        class HalfWriter:
            def __init__(self, f):
                self.f = f

            def __enter__(self):
                return self

            def __exit__(self, *exc):
                self.f.close()
                return False

            def write(self, text):
                self.f.write(text[: len(text) // 2])
                self.f.flush()
                boom()

            def __getattr__(self, name):
                return getattr(self.f, name)

        monkeypatch.setattr(scene_io.os, "fdopen", lambda *a, **k: HalfWriter(real_fdopen(*a, **k)))
    else:
        monkeypatch.setattr(scene_io.os, fail, boom)
    with pytest.raises(OSError):
        save_scene(load_scene("hw5"), target)
    monkeypatch.undo()
    assert target.read_bytes() == old
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scene.toml"]


def test_successful_save_leaves_no_temp_files(tmp_path, monkeypatch):
    target, _ = _write_old(tmp_path)
    new = load_scene("hw5")
    save_scene(new, target)  # over an existing file
    save_scene(new, tmp_path / "fresh.toml")  # a new file
    monkeypatch.chdir(tmp_path)
    save_scene(new, "relative.toml")  # a bare name: the temp file goes in the current folder
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fresh.toml", "relative.toml", "scene.toml"]
    for name in ("fresh.toml", "relative.toml", "scene.toml"):
        assert load_scene(tmp_path / name) == new


@pytest.mark.skipif(os.name != "posix", reason="POSIX permissions")
def test_save_keeps_permissions(tmp_path):
    # the temp file is made private (0600); the saved file must not be
    target, _ = _write_old(tmp_path)
    target.chmod(0o640)
    save_scene(Scene(), target)
    assert target.stat().st_mode & 0o777 == 0o640
    umask = os.umask(0o022)
    try:
        save_scene(Scene(), tmp_path / "new.toml")
    finally:
        os.umask(umask)
    assert (tmp_path / "new.toml").stat().st_mode & 0o777 == 0o644


def test_save_into_missing_folder_raises_and_creates_nothing(tmp_path):
    with pytest.raises(OSError):
        save_scene(Scene(), tmp_path / "no" / "such" / "dir.toml")
    assert list(tmp_path.iterdir()) == []


def test_failed_load_raises_and_returns_nothing(tmp_path):
    good = load_scene("light")
    before = dumps_scene(good)
    bad = tmp_path / "bad.toml"
    bad.write_text(two_lights("spot_cutoff = 95"), encoding="utf-8")
    current = good
    with pytest.raises(SceneError) as info:
        current = load_scene(bad)
    assert current is good and dumps_scene(current) == before
    assert info.value.source == str(bad)
    assert [str(p) for p in info.value.problems] == ["lights[1].spot_cutoff: 95 is outside 0..90 (or 180)"]


def test_load_errors_for_paths(tmp_path):
    with pytest.raises(SceneError, match="no such file"):
        load_scene(tmp_path / "missing.toml")
    with pytest.raises(SceneError, match="no preset"):
        load_scene("no-such-preset")
    with pytest.raises(SceneError, match="folder"):
        load_scene(tmp_path)
    with pytest.raises(SceneError):
        load_scene("x" * 5000)  # a name too long for the OS
    huge = tmp_path / "huge.toml"
    with open(huge, "wb") as f:
        f.truncate(17 * 1024 * 1024)
    with pytest.raises(SceneError, match="limit"):
        load_scene(huge)


@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="no /dev/zero")
def test_load_of_an_endless_device_is_bounded():
    with pytest.raises(SceneError, match="limit"):
        load_scene("/dev/zero")


# -- 6. get_path / set_path --------------------------------------------------------------------


@pytest.fixture
def edit_scene() -> Scene:
    return parse_scene(
        """
[light_model]
ambient = [0.1, 0.2, 0.3, 1]
[[lights]]
id = 0
diffuse = [0.9, 0.8, 0.7, 1]
[[lights]]
id = 4
spot_cutoff = 30
[materials.wood]
diffuse = [0.5, 0.3, 0.1, 1]
[materials.steel]
shininess = 90
[[objects]]
shape = "sphere"
slices = 12
material = { shininess = 20, diffuse = [0, 0, 1, 1] }
[[objects]]
shape = "cube"
material = "wood"
"""
    )


@pytest.mark.parametrize(
    "path,value,new",
    [
        ("lights[0].diffuse", (0.9, 0.8, 0.7, 1.0), (0.1, 0.2, 0.3, 1.0)),
        ("lights[0].diffuse[2]", 0.7, 0.25),
        ("lights[1].spot_cutoff", 30.0, 45.0),
        ("objects[0].slices", 12, 40),
        ("objects[0].material.shininess", 20.0, 64.0),
        ("objects[0].material.diffuse[2]", 1.0, 0.5),
        ("materials.wood.diffuse", (0.5, 0.3, 0.1, 1.0), (0.6, 0.4, 0.2, 1.0)),
        ("materials.steel.shininess", 90.0, 10.0),
        ("light_model.ambient", (0.1, 0.2, 0.3, 1.0), (0.0, 0.0, 0.0, 1.0)),
        ("light_model.two_side", False, True),
        ("state.lighting", False, True),
        ("objects[1].material", "wood", "gold"),
    ],
)
def test_get_and_set_path(edit_scene, path, value, new):
    value = as_float32(value)  # the file's values, as the loader holds them
    before = dumps_scene(edit_scene)
    assert get_path(edit_scene, path) == value
    changed = set_path(edit_scene, path, new)
    assert isinstance(changed, Scene) and changed is not edit_scene
    assert get_path(changed, path) == new
    # the old scene is untouched (undo keeps it)
    assert get_path(edit_scene, path) == value
    assert dumps_scene(edit_scene) == before
    # and nothing else changed: setting the old value back gives the old scene
    assert set_path(changed, path, value) == edit_scene


def test_set_path_component_keeps_the_rest(edit_scene):
    s = set_path(edit_scene, "lights[0].diffuse[2]", 0.25)
    assert s.lights[0].diffuse == f32s(0.9, 0.8) + (0.25, 1.0)
    assert s.lights[1] == edit_scene.lights[1]
    s = set_path(edit_scene, "objects[0].slices", 40)
    assert s.objects[0].arg_dict == {"radius": 1.0, "slices": 40, "stacks": 16}
    assert s.objects[0].material == edit_scene.objects[0].material and s.objects[1] == edit_scene.objects[1]
    s = set_path(edit_scene, "materials.wood.diffuse", (1.0, 1.0, 1.0, 1.0))
    assert [n for n, _ in s.materials] == ["wood", "steel"]
    assert s.material_dict["steel"] == edit_scene.material_dict["steel"]


def test_set_path_component_int_becomes_float(edit_scene):
    # colors are tuples of floats (model.py); a slider or a typed "1" must not put an int in one
    s = set_path(edit_scene, "lights[0].diffuse[1]", 1)
    assert s.lights[0].diffuse == (f32(0.9), 1.0, f32(0.7), 1.0)
    assert all(type(c) is float for c in s.lights[0].diffuse)


def test_set_path_result_round_trips(edit_scene):
    s = set_path(edit_scene, "lights[1].spot_cutoff", 45.0)
    s = set_path(s, "objects[0].material.shininess", 64.0)
    assert parse_scene(dumps_scene(s)) == s


@pytest.mark.parametrize(
    "path",
    [
        "lights[0].difuse",
        "lights[5].diffuse",
        "lights[0].diffuse[4]",
        "objects[1].slices",  # a cube has no slices
        "materials.oak.diffuse",
        "materials.wood.shine",
        "camera.look_at.eye",  # look_at is None
        "nonsense",
        "lights[x]",
    ],
)
def test_bad_paths_raise_key_or_index_error(edit_scene, path):
    with pytest.raises((KeyError, IndexError)):
        get_path(edit_scene, path)
    with pytest.raises((KeyError, IndexError)):
        set_path(edit_scene, path, 1.0)


def test_set_path_on_a_missing_material_name_is_an_error(edit_scene):
    with pytest.raises(KeyError):
        set_path(edit_scene, "materials.oak", Material())


# -- 7. presets ---------------------------------------------------------------------------------

REDBOOK = [
    "emerald", "jade", "obsidian", "pearl", "ruby", "turquoise",
    "brass", "bronze", "chrome", "copper", "gold", "silver",
    "black_plastic", "cyan_plastic", "green_plastic", "red_plastic", "white_plastic", "yellow_plastic",
    "black_rubber", "cyan_rubber", "green_rubber", "red_rubber", "white_rubber", "yellow_rubber",
]  # fmt: skip


def test_scene_presets_load():
    # the ten the foundation issue asked for, and the failure cases of the accuracy issue (fails-*)
    assert {"gouraud-fails", "hw5", "light", "lightmaterial", "lightposition", "material", "smooth", "spotlight",
            "teapots", "two-side"} <= set(PRESET_SCENES)
    assert len([n for n in PRESET_SCENES if n.startswith("fails-")]) == 10
    for name in PRESET_SCENES:
        by_name = load_scene(name)
        assert isinstance(by_name, Scene)
        assert by_name == load_scene(PRESET_FILES[name])
        assert by_name.title, name
        # saved presets are explicit about their format, as saved files must be
        assert tomllib.loads(PRESET_FILES[name].read_text(encoding="utf-8")).get("format") == 1, name


def test_preset_scenes_refer_only_to_known_materials():
    names = set(presets.material_names())
    for name in PRESET_SCENES:
        s = load_scene(name)
        for o in s.objects:
            for ref in (o.material, o.back_material):
                if isinstance(ref, str):
                    assert ref in s.material_dict or ref in names


def test_materials_toml_has_the_24_redbook_names():
    names = presets.material_names()
    assert set(REDBOOK) <= set(names)
    assert len(names) == len(set(names))
    for name in REDBOOK:
        m = presets.material(name)
        assert 0.0 <= m.shininess <= 128.0
        assert m.ambient[3] == m.diffuse[3] == m.specular[3] == 1.0  # renderTeapot sets alpha 1
        assert m.emission == (0.0, 0.0, 0.0, 1.0)


@pytest.mark.parametrize(
    "name,a,d,s,shine",
    [
        ("emerald", (0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568), (0.633, 0.727811, 0.633), 0.6),
        ("jade", (0.135, 0.2225, 0.1575), (0.54, 0.89, 0.63), (0.316228, 0.316228, 0.316228), 0.1),
        ("pearl", (0.25, 0.20725, 0.20725), (1.0, 0.829, 0.829), (0.296648, 0.296648, 0.296648), 0.088),
        ("brass", (0.329412, 0.223529, 0.027451), (0.780392, 0.568627, 0.113725), (0.992157, 0.941176, 0.807843), 0.21794872),
        ("gold", (0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648), (0.628281, 0.555802, 0.366065), 0.4),
        ("cyan_plastic", (0.0, 0.1, 0.06), (0.0, 0.50980392, 0.50980392), (0.50196078, 0.50196078, 0.50196078), 0.25),
        ("yellow_rubber", (0.05, 0.05, 0.0), (0.5, 0.5, 0.4), (0.7, 0.7, 0.04), 0.078125),
    ],
)
def test_redbook_materials_spot_check(name, a, d, s, shine):
    m = presets.material(name)
    assert m.ambient == f32s(*a, 1.0)
    assert m.diffuse == f32s(*d, 1.0)
    assert m.specular == f32s(*s, 1.0)
    assert m.shininess == pytest.approx(shine * 128.0, abs=1e-5)


def _lecture_tables() -> list[tuple[tuple, tuple, tuple, float]]:
    text = "\n".join(p.read_text(encoding="utf-8") for p in sorted(SEED_DIR.glob("*.txt")))
    start = text.index("teapot.c")
    num = r"\(([-\d.,\s]+)\)"
    pat = re.compile(rf"A\s*=\s*{num}.*?D\s*=\s*{num}.*?S\s*=\s*{num}.*?shininess\W*=\s*([\d.]+)", re.S)
    out = []
    for m in pat.finditer(text, start):
        vecs = [tuple(float(x) for x in g.split(",")) for g in m.groups()[:3]]
        out.append((*vecs, float(m.group(4))))
    return out


@pytest.mark.skipif(not SEED_DIR.is_dir(), reason="the course lecture (../shared/seed) is not here")
def test_redbook_materials_match_the_lecture():
    tables = _lecture_tables()
    assert len(tables) == 24
    for name, (a, d, s, shine) in zip(REDBOOK, tables):
        m = presets.material(name)
        assert m.ambient[:3] == f32s(*a), name
        assert m.diffuse[:3] == f32s(*d), name
        assert m.specular[:3] == f32s(*s), name
        assert m.shininess == pytest.approx(shine * 128.0, abs=1e-5), name


@pytest.mark.parametrize(
    "name,a,d,s,shine",
    [  # Nate Robins' materials.h (shininess already the GL value)
        ("polished_bronze", (0.25, 0.148, 0.06475), (0.4, 0.2368, 0.1036), (0.774597, 0.458561, 0.200621), 76.8),
        ("polished_copper", (0.2295, 0.08825, 0.0275), (0.5508, 0.2118, 0.066), (0.580594, 0.223257, 0.0695701), 51.2),
        ("polished_gold", (0.24725, 0.2245, 0.0645), (0.34615, 0.3143, 0.0903), (0.797357, 0.723991, 0.208006), 83.2),
        ("polished_silver", (0.23125, 0.23125, 0.23125), (0.2775, 0.2775, 0.2775), (0.773911, 0.773911, 0.773911), 89.6),
        ("pewter", (0.105882, 0.058824, 0.113725), (0.427451, 0.470588, 0.541176), (0.333333, 0.333333, 0.521569), 9.84615),
    ],
)
def test_nate_robins_materials(name, a, d, s, shine):
    m = presets.material(name)
    assert m.ambient == pytest.approx(a + (1.0,), abs=1e-6)
    assert m.diffuse == pytest.approx(d + (1.0,), abs=1e-6)
    assert m.specular == pytest.approx(s + (1.0,), abs=1e-6)
    assert m.shininess == pytest.approx(shine, abs=1e-4)


def test_nate_gems_differ_from_redbook_only_in_alpha():
    for gem, alpha in [("emerald", 0.55), ("jade", 0.95), ("obsidian", 0.82), ("pearl", 0.922), ("ruby", 0.55), ("turquoise", 0.8)]:
        r, n = presets.material(gem), presets.material(f"nate_{gem}")
        for key in ("ambient", "diffuse", "specular"):
            assert getattr(n, key)[:3] == getattr(r, key)[:3]
            assert getattr(n, key)[3] == f32(alpha)
        assert n.shininess == r.shininess


def test_preset_material_by_name_in_a_scene_resolves():
    from tutor.scene import object_materials

    s = parse_scene("[[objects]]\nshape = 'teapot'\nmaterial = 'emerald'\nback_material = 'pewter'\n")
    front, back = object_materials(s, s.objects[0])
    assert front == presets.material("emerald") and back == presets.material("pewter")
    assert front.shininess == pytest.approx(76.8)
    with pytest.raises(KeyError):
        presets.material("unobtainium")


@pytest.mark.parametrize(
    "old,shading",
    [
        ("shade_model = 'flat'", "flat"),
        ("shade_model = 'smooth'", "smooth"),
        ("per_pixel = true", "per-pixel"),
        ("shade_model = 'flat'\nper_pixel = false", "flat"),
        ("shade_model = 'flat'\nper_pixel = true", "per-pixel"),  # per_pixel drew per pixel whatever the model
        ("per_pixel = false", "smooth"),
    ],
)
def test_old_shading_fields_still_load(old, shading):
    """Files written before the one shading field (shade_model + per_pixel) load as the shading
    they drew, and are written back with the one field."""
    scene = parse_scene(f"[state]\n{old}\n")
    assert scene.state.shading == shading
    text = dumps_scene(scene)
    assert f'shading = "{shading}"' in text and "shade_model" not in text and "per_pixel" not in text


def test_a_triangle_list_at_the_vertex_limit_is_written_within_the_file_limit():
    """What import-c writes at its limit reads back: a triangle list of MAX_TRIANGLE_VERTICES vertices with
    normals and colors, each number a float32 of full length, is written under MAX_FILE_BYTES (tomli_w's
    one number a line made 147 bytes a vertex with its normal: an import of 29,000 vertices wrote a file
    of 4,258,415 bytes that `tutor check` refused)."""
    import numpy as np

    from tutor.scene import Object, Scene
    from tutor.scene.io import MAX_FILE_BYTES, MAX_TRIANGLE_VERTICES, dumps_scene, parse_scene

    rng = np.random.default_rng(7)
    n = MAX_TRIANGLE_VERTICES
    f32 = lambda a: tuple(tuple(float(x) for x in row) for row in a.astype(np.float32))  # noqa: E731
    verts = f32(rng.uniform(-123.456, 123.456, (n, 3)))
    normals = f32(rng.uniform(-1, 1, (n, 3)))
    colors = f32(rng.uniform(0, 1, (n, 4)))
    scene = Scene(objects=(Object(shape="triangles", vertices=verts, normals=normals, colors=colors),))
    text = dumps_scene(scene)
    assert len(text.encode()) < MAX_FILE_BYTES, f"{len(text.encode()):,} bytes"
    assert "[\n        " not in text  # every vertex on one line
    assert parse_scene(text) == scene
