"""The per-object uniform array is declared once (tutor/shaders/layout.py): the
GLSL #defines the programs read and the values tutor/render/uniforms.py packs
must agree, field by field; every #define a variant emits is read by a chunk;
the shader caps with the numpy equation's constants."""

from __future__ import annotations

import re

import numpy as np
import pytest

from tutor.lighting import transforms
from tutor.lighting.equation import MAX_SPECULAR_FACTOR, MIN_ATTENUATION_DENOMINATOR
from tutor.render.uniforms import MVP_SLOTS, object_inputs, object_uniforms, scene_inputs
from tutor.scene import Light, LightModel, Material, Object, Scene, State, Transform, set_path
from tutor.shaders import layout, variants

_DEFINE = re.compile(r"^#define (\w+)(?:\((\w)\))? (.+?)(?:\s+//.*)?$", re.M)


def _evaluate(declaration: str, u_object: np.ndarray, num_lights: int) -> dict[tuple[str, int], np.ndarray]:
    """Every field the GLSL declaration defines, read out of ``u_object`` as GLSL
    would read it (indexed fields at every index): {(name, index): value}."""
    env = {
        "mat4": lambda *cols: np.column_stack(cols),
        "mat3": lambda *cols: np.column_stack(cols),
        "NUM_LIGHTS": max(num_lights, 1),
    }
    out = {}
    for name, arg, expr in _DEFINE.findall(declaration):
        py = expr.replace(".xyz", "[:3]")
        indices = range(2 * max(num_lights, 1)) if arg == "j" else range(2) if arg == "f" else [0]
        for k in indices:
            out[(name, k)] = np.asarray(eval(py, dict(env, u_object=u_object, **({arg: k} if arg else {}))))
    return out


def _scene() -> Scene:
    """Three enabled lights (and one disabled) and two faces, every color distinct."""
    lights = tuple(
        Light(id=i, enabled=i != 2, ambient=(0.1 * i, 0.2, 0.3, 1.0), diffuse=(0.4, 0.05 * i + 0.5, 0.6, 1.0),
              specular=(0.7, 0.8, 0.02 * i + 0.1, 1.0))
        for i in range(4)
    )
    front = Material(ambient=(0.11, 0.12, 0.13, 1.0), diffuse=(0.21, 0.22, 0.23, 0.5),
                     specular=(0.31, 0.32, 0.33, 1.0), emission=(0.01, 0.02, 0.03, 1.0), shininess=17.0)
    back = Material(ambient=(0.41, 0.42, 0.43, 1.0), diffuse=(0.51, 0.52, 0.53, 0.25),
                    specular=(0.61, 0.62, 0.63, 1.0), emission=(0.04, 0.05, 0.06, 1.0), shininess=93.0)
    obj = Object(shape="sphere", material=front, back_material=back, color=(0.9, 0.8, 0.7, 0.6),
                 transform=(Transform("translate", (1.0, 2.0, 3.0)), Transform("rotate", (30.0, 1.0, 2.0, 0.5)),
                            Transform("scale", (1.0, 2.0, 0.5))))
    return Scene(lights=lights, objects=(obj,), state=State(lighting=True),
                 light_model=LightModel(ambient=(0.15, 0.25, 0.35, 1.0)))


def _expected(scene: Scene) -> tuple[dict[tuple[str, int], np.ndarray], np.ndarray]:
    """What each field means, from the scene itself (not from the packing code)."""
    obj = scene.objects[0]
    front, back = obj.material, obj.back_material
    lit = [L for L in scene.lights if L.enabled]
    n = len(lit)
    m = transforms.modelview(scene, obj)
    mvp = np.diag([2.0, 3.0, 4.0, 1.0]) @ m
    inv = np.linalg.inv(m[:3, :3])
    want = {("u_mvp", 0): mvp, ("u_modelview", 0): m, ("u_normal_matrix", 0): inv.T,
            ("u_rescale", 0): 1.0 / np.linalg.norm(inv[2]), ("u_color", 0): obj.color}
    acs = np.asarray(scene.light_model.ambient)
    for f, mat in enumerate((front, back)):
        want[("u_shininess", f)] = mat.shininess
        want[("u_scene_color", f)] = np.asarray(mat.emission) + np.asarray(mat.ambient) * acs
        for term in ("ambient", "diffuse", "specular", "emission"):
            want[(f"u_mat_{term}", f)] = getattr(mat, term)
        for i, L in enumerate(lit):
            for term in ("ambient", "diffuse", "specular"):
                want[(f"u_{term}_product", f * n + i)] = np.asarray(getattr(mat, term)) * getattr(L, term)
    return want, mvp


def _packed(scene: Scene) -> np.ndarray:
    """u_object as the renderer writes it: the mvp, then object_uniforms' slots."""
    slots, _ = object_uniforms(object_inputs(scene, 0, scene_inputs(scene)))
    _, mvp = _expected(scene)
    data = np.frombuffer(_mat4_bytes(mvp) + slots, dtype=np.float32)
    return data.reshape(-1, 4).astype(np.float64)


def _mat4_bytes(m: np.ndarray) -> bytes:
    return np.ascontiguousarray(m.T, dtype=np.float32).tobytes()  # column-major, as GL reads a mat4


def _mismatches(declaration: str, scene: Scene) -> list[str]:
    n = sum(L.enabled for L in scene.lights)
    u = _packed(scene)
    got = _evaluate(declaration, u, n)
    want, _ = _expected(scene)
    bad = [f"{name}[{k}]: missing from the declaration" for name, k in want if (name, k) not in got]
    bad += [f"{name}[{k}]: reads {got[(name, k)]}, packed for {v}" for (name, k), v in want.items()
            if (name, k) in got and not np.allclose(got[(name, k)], np.float32(v), rtol=1e-6, atol=1e-7)]
    return bad


def test_every_field_reads_back_what_was_packed():
    scene = _scene()
    declaration = layout.glsl_declaration(3)
    assert _mismatches(declaration, scene) == []
    # the declared array is exactly as long as what is written into it
    assert f"uniform vec4 u_object[{len(_packed(scene))}];" in declaration


def test_unlit_objects_pack_matrices_and_color_only():
    scene = set_path(_scene(), "state.lighting", False)
    declaration = layout.glsl_declaration(None)
    assert "u_shininess" not in declaration and "u_mat_diffuse" not in declaration
    u = _packed(scene)
    got = _evaluate(declaration, u, 0)
    want, _ = _expected(scene)
    for name in ("u_mvp", "u_modelview", "u_normal_matrix", "u_rescale", "u_color"):
        assert np.allclose(got[(name, 0)], np.float32(want[(name, 0)]), rtol=1e-6), name
    assert len(u) == layout.object_slots(None)


def test_a_drifted_declaration_is_caught():
    """The check above can fail: a declaration one field off (or a field dropped) is reported."""
    scene = _scene()
    good = layout.glsl_declaration(3)
    shifted = good.replace("#define u_mat_diffuse(f) u_object[17 + (f)]", "#define u_mat_diffuse(f) u_object[15 + (f)]")
    assert shifted != good
    assert any(m.startswith("u_mat_diffuse[") for m in _mismatches(shifted, scene))
    dropped = "\n".join(line for line in good.splitlines() if "u_specular_product" not in line)
    assert any("u_specular_product" in m and "missing" in m for m in _mismatches(dropped, scene))


@pytest.mark.parametrize("num_lights", [None, 0, 1, 2, 8])
def test_layout_is_contiguous_and_mvp_leads(num_lights):
    places = layout.object_layout(num_lights)
    assert next(iter(places)) == "u_mvp" and places["u_mvp"].slot == 0 and MVP_SLOTS == 4
    used = set()
    for p in places.values():
        if p.kind == "float":
            cells = {(p.slot, p.component + k) for k in range(p.count)}
        else:
            width = {"mat4": 4, "mat3": 3, "vec4": 1}[p.kind] * p.count
            cells = {(p.slot + s, c) for s in range(width) for c in range(4)}
        assert not (cells & used), p  # no two fields share a component
        used |= cells
    assert max(s for s, _ in used) + 1 == layout.object_slots(num_lights)


def test_the_chunks_read_u_object_only_through_the_generated_defines():
    for path in sorted(variants.SHADER_DIR.glob("*.glsl")):
        assert "u_object[" not in path.read_text(encoding="utf-8"), path.name


def test_every_define_is_read_by_a_chunk():
    """No #define that no shader reads (FLAT was one)."""
    code = "".join(p.read_text(encoding="utf-8") for p in variants.SHADER_DIR.glob("*.glsl"))
    text = re.sub(r"//.*", "", code)  # read by code, not named in a comment
    key = variants.ProgramKey(lighting=True, lights=(variants.LightKind(False, True, True),))
    for name in key.defines():
        bare = name.split("(")[0]
        assert re.search(rf"\b{bare}\b", text), bare


def test_the_shader_caps_with_the_equations_constants():
    vs, fs = variants.sources(variants.ProgramKey(lighting=True, lights=(variants.LightKind(False, False, True),)))
    for src in (vs, fs):
        found = dict(re.findall(r"^#define (MAX_SPECULAR_FACTOR|MIN_ATTENUATION_DENOMINATOR) (\S+)$", src, re.M))
        assert float(found["MAX_SPECULAR_FACTOR"]) == MAX_SPECULAR_FACTOR
        assert float(found["MIN_ATTENUATION_DENOMINATOR"]) == MIN_ATTENUATION_DENOMINATOR
    light = variants.chunk("light.glsl")
    assert "1e18" not in light and "1e-12" not in light
