"""The one description of the scene's fields (tutor.scene.fields) against Mesa and against its readers.

Each described fact is checked where it matters: the GL defaults and enums
against Mesa itself (a fresh compatibility context, in a process of its own, so
no other test has changed its state), and the reader, writer, help, codegen and
fixed-function reference against the description (every described field, so a
field one of them forgets fails here).
"""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import pytest

from tutor.codegen import program_text
from tutor.scene import fields, parse_scene
from tutor.scene.io import dumps_scene
from tutor.scene.model import (ColorMaterial, Light, LightModel, LookAt, Material, Object, Perspective, Scene, State,
                               WorldView, default_light_color)

TESTS = Path(__file__).resolve().parent
DESCRIBED = (Scene, State, ColorMaterial, LightModel, Light, Material, Object, LookAt, Perspective, WorldView)

# Mesa's state in a fresh context, read with glGet*: every described field that has a GL enum.
_QUERY = r"""
import json, sys
import numpy as np
sys.path.insert(0, sys.argv[1])
import gl_oracle
from tutor.scene import fields
from tutor.scene.model import Light, LightModel, Material, State
GL, GLU = gl_oracle.context()
out = {"light": {}, "material": {}, "light_model": {}, "state": {}}
for i in (0, 1, 7):
    for d in fields.described(Light):
        if d.info.call in ("glLightfv", "glLightf"):
            out["light"][f"{i}.{d.name}"] = [float(x) for x in np.atleast_1d(GL.glGetLightfv(GL.GL_LIGHT0 + i, getattr(GL, d.info.gl)))]
    out["light"][f"{i}.enabled"] = bool(GL.glIsEnabled(GL.GL_LIGHT0 + i))
for d in fields.described(Material):
    out["material"][d.name] = [float(x) for x in np.atleast_1d(GL.glGetMaterialfv(GL.GL_FRONT, getattr(GL, d.info.gl)))]
for d in fields.described(LightModel):
    v = GL.glGetFloatv(getattr(GL, d.info.gl)) if d.info.kind == "color" else GL.glGetIntegerv(getattr(GL, d.info.gl))
    out["light_model"][d.name] = [float(x) for x in np.atleast_1d(v)]
for d in fields.described(State):
    if d.info.call == "glEnable":
        out["state"][d.name] = bool(GL.glIsEnabled(getattr(GL, d.info.gl)))
out["state"]["shade_model"] = int(GL.glGetIntegerv(GL.GL_SHADE_MODEL))
out["state"]["cull_enabled"] = bool(GL.glIsEnabled(GL.GL_CULL_FACE))
out["state"]["front_face"] = int(GL.glGetIntegerv(GL.GL_FRONT_FACE))
out["state"]["cm_face"] = int(GL.glGetIntegerv(GL.GL_COLOR_MATERIAL_FACE))
out["state"]["cm_mode"] = int(GL.glGetIntegerv(GL.GL_COLOR_MATERIAL_PARAMETER))
out["enums"] = {name: int(getattr(GL, name)) for name in
                ("GL_FLAT", "GL_SMOOTH", "GL_CCW", "GL_CW", "GL_FRONT_AND_BACK", "GL_AMBIENT_AND_DIFFUSE",
                 "GL_SINGLE_COLOR", "GL_SEPARATE_SPECULAR_COLOR")}
print(json.dumps(out))
"""


@pytest.fixture(scope="module")
def mesa_defaults():
    r = subprocess.run([sys.executable, "-c", _QUERY, str(TESTS)], capture_output=True, text=True, timeout=120,
                       cwd=TESTS.parent)
    if r.returncode != 0:
        if "CompatUnavailable" in r.stderr:
            pytest.skip(f"no compatibility GL context: {r.stderr.strip().splitlines()[-1]}")
        raise AssertionError(r.stderr)
    return json.loads(r.stdout)


def _as_list(value) -> list[float]:
    if isinstance(value, bool):
        return [float(value)]
    if isinstance(value, (int, float)):
        return [float(value)]
    return [float(x) for x in value]


def test_light_defaults_are_mesas(mesa_defaults):
    for key, got in mesa_defaults["light"].items():
        i, name = key.split(".")
        if name == "enabled":
            continue  # GL's lights start disabled; a light the scene lists starts on
        want = Light(id=int(i))
        value = getattr(want, name)
        if name == "spot_direction":
            value = (*value,)
        assert got[: len(_as_list(value))] == pytest.approx(_as_list(value)), key
    assert mesa_defaults["light"]["0.enabled"] is False
    assert default_light_color(0) == tuple(mesa_defaults["light"]["0.diffuse"])
    assert default_light_color(1) == tuple(mesa_defaults["light"]["1.specular"])


def test_material_light_model_and_state_defaults_are_mesas(mesa_defaults):
    for d in fields.described(Material):
        assert mesa_defaults["material"][d.name][: len(_as_list(d.default))] == pytest.approx(_as_list(d.default)), d.name
    enums = mesa_defaults["enums"]
    for d in fields.described(LightModel):
        got = mesa_defaults["light_model"][d.name]
        if d.info.kind == "choice":
            assert got == [enums[d.info.gl_choice(d.default)]], d.name
        else:
            assert got[: len(_as_list(d.default))] == pytest.approx(_as_list(d.default)), d.name
    for name, on in mesa_defaults["state"].items():
        if name in fields.names(State):
            assert on == fields.default_of(State, name), name
    shading = fields.info(State, "shading")
    assert mesa_defaults["state"]["shade_model"] == enums[shading.gl_choice(fields.default_of(State, "shading"))]
    assert mesa_defaults["state"]["cull_enabled"] is (fields.default_of(State, "cull_face") != "none")
    assert mesa_defaults["state"]["front_face"] == enums[fields.info(Object, "front_face").gl_choice("ccw")]
    cm = ColorMaterial()
    assert mesa_defaults["state"]["cm_face"] == enums[fields.info(ColorMaterial, "face").gl_choice(cm.face)]
    assert mesa_defaults["state"]["cm_mode"] == enums[fields.info(ColorMaterial, "mode").gl_choice(cm.mode)]


def _other_value(d: fields.Described, cls: type):
    """A valid value of the field other than its default."""
    info = d.info
    if info.kind == "bool":
        return not d.default
    if info.kind == "choice":
        return next(v for v in info.choice_values if v != d.default)
    if info.kind in ("color", "vec3", "vec4"):
        n = 3 if info.kind == "vec3" else 4
        return tuple(0.125 * (k + 1) for k in range(n))
    if info.kind == "int":
        return int(info.range.hi) if info.range and info.range.hi is not None else 3
    if info.kind == "number":
        rng = info.range
        if rng is not None and rng.lo is not None and rng.hi is not None:
            return (rng.lo + rng.hi) / 4
        return float(d.default or 0.0) + 0.75
    return None


def test_every_described_field_round_trips_through_a_file():
    """Each described field set to a non-default value survives dump and parse: a field the
    reader or the writer forgets to handle fails here."""
    light = Light(**{d.name: _other_value(d, Light) for d in fields.described(Light)})
    mat = Material(**{d.name: _other_value(d, Material) for d in fields.described(Material)})
    lm = LightModel(**{d.name: _other_value(d, LightModel) for d in fields.described(LightModel)})
    state = State(**{d.name: _other_value(d, State) for d in fields.described(State) if d.info.kind != "planes"},
                  color_material=ColorMaterial(**{d.name: _other_value(d, ColorMaterial) for d in fields.described(ColorMaterial)}),
                  clip_planes=((0.0, 1.0, 0.0, 0.5),))
    obj = Object(shape="sphere", material=mat,
                 **{d.name: _other_value(d, Object) for d in fields.described(Object)})
    scene = Scene(clear_color=(0.5, 0.25, 0.125, 1.0), state=state, light_model=lm, lights=(light,), objects=(obj,))
    back = parse_scene(dumps_scene(scene))
    assert back == scene
    for d in fields.described(Light):
        assert getattr(back.lights[0], d.name) != d.default or d.info.per_light_default, d.name


def test_help_for_every_described_field():
    from tutor.app.help import drag_speed, help_text

    paths = {Light: "lights[0]", Material: "objects[0].material", LightModel: "light_model", State: "state",
             ColorMaterial: "state.color_material", LookAt: "camera.look_at", Perspective: "camera.perspective",
             Object: "objects[0]", Scene: "", WorldView: "world_view"}
    for cls, base in paths.items():
        for d in fields.described(cls):
            path = f"{base}.{d.name}" if base else d.name
            what, default = help_text(path)
            assert what.startswith(d.info.help), path
            assert default, path
            if d.info.range is not None:
                assert d.info.range.describe() in what, path
            assert drag_speed(path) == d.info.speed, path
    assert help_text("lights[2].diffuse[1]")[1] == "(1, 1, 1, 1) for GL_LIGHT0, (0, 0, 0, 1) for the others"
    assert help_text("lights[0].spot_cutoff") == (
        fields.info(Light, "spot_cutoff").help + " Range: 0..90 (or 180).", "180 (not a spot light)")
    assert help_text("lights[0].position[3]")[1] == "0 (directional)"


def test_codegen_names_every_light_and_material_parameter():
    scene = parse_scene("[state]\nlighting = true\n[[lights]]\nid = 0\n[[objects]]\nshape = 'cube'\nmaterial = { shininess = 5 }\n")
    prog = program_text(scene)
    for cls in (Light, Material, LightModel):
        for d in fields.described(cls):
            if d.info.call:
                assert d.info.gl.replace("GL_LIGHTi", "GL_LIGHT0") in prog, (cls.__name__, d.name)


def test_a_range_message_is_the_readers():
    rng = fields.info(Light, "spot_cutoff").range
    assert rng.problem(95.0) == "95 is outside 0..90 (or 180)"
    assert rng.problem(180.0) is None and rng.problem(90.0) is None
    assert fields.info(Light, "constant_attenuation").range.problem(-1.0) == "-1 must be >= 0"
    with pytest.raises(Exception) as e:
        parse_scene("[[lights]]\nspot_cutoff = 95\n")
    assert "lights[0].spot_cutoff: 95 is outside 0..90 (or 180)" in str(e.value)


def test_resolve_walks_paths():
    assert fields.resolve(Scene, "lights[3].position[3]")[1:] == ("position", fields.info(Light, "position"), 3)
    assert fields.resolve(Scene, "materials.gold.shininess")[0] is Material
    assert fields.resolve(Scene, "objects[0].back_material.diffuse[2]")[3] == 2
    with pytest.raises(KeyError):
        fields.resolve(Scene, "lights[0].nonsense.x")


def test_descriptions_are_complete():
    for cls in DESCRIBED:
        for d in fields.described(cls):
            assert d.info.help and d.info.label and d.info.gl, (cls.__name__, d.name)
            if d.info.kind == "choice":
                assert d.default is None or d.default in d.info.choice_values, (cls.__name__, d.name)
    # the plain fields of the lighting state are all described
    for cls in (Light, Material, LightModel, LookAt, Perspective, ColorMaterial, WorldView):
        assert fields.names(cls) == tuple(f.name for f in dataclasses.fields(cls)), cls.__name__


def test_a_light_made_another_kind():
    light = Light(id=2, position=(1.0, 2.0, 3.0, 0.0))
    assert light.kind == "directional"
    spot = light.as_kind("spot")
    assert spot.kind == "spot" and spot.position == (1.0, 2.0, 3.0, 1.0)
    assert spot.as_kind("point").kind == "point"
    assert spot.as_kind("point").spot_cutoff == fields.default_of(Light, "spot_cutoff")
    assert spot.as_kind("directional").position[3] == 0.0
    assert light.as_kind("directional") is light
    with pytest.raises(ValueError):
        light.as_kind("area")
