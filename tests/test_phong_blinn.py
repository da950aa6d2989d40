"""The lecture's Phong highlight beside GL's Blinn (state.specular_model, lesson 14).

- the numpy equation's Phong factor against a direct per-point formula (R = 2 (N.L) N - L);
- the shader's Phong picture against the numpy equation at every pixel (per-pixel shading: the
  GLSL shade_face that per-vertex shading runs too);
- the default stays GL's Blinn: the key, the exported C, and (tests/test_render_unchanged.py,
  tests/test_render_vs_mesa.py) the pictures;
- the switch is structural: dragging numbers never compiles, switching compiles one variant;
- the inspector's two numbers; the measurement behind n_Blinn ~ 4 n_Phong and the lesson's figures.
"""

from __future__ import annotations

import dataclasses as dc
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import random_scenes as rs
from tutor.lighting import highlight as hl
from tutor.lighting import shade
from tutor.lighting.equation import MAX_SPECULAR_FACTOR, light_eye
from tutor.scene import (Light, LightModel, Material, Object, Scene, SceneError, State, dumps_scene, load_scene,
                         parse_scene, set_path)
from tutor.shaders import variants

ROOT = Path(__file__).resolve().parent.parent


def _phong(scene: Scene) -> Scene:
    return set_path(scene, "state.specular_model", "phong")


# -- the numpy equation against a direct formula ------------------------------------------


def _direct_phong(scene: Scene, light: Light, p_eye, n_eye, shininess: float) -> float:
    """f max(R.E, 0)^s at one eye-space point, from the vectors themselves."""
    pos, _ = light_eye(scene, light)
    if pos[3] != 0.0:
        to_light = pos[:3] / pos[3] - p_eye
        l_dir = to_light / np.linalg.norm(to_light)
    else:
        l_dir = pos[:3] / np.linalg.norm(pos[:3])
    e = -p_eye / np.linalg.norm(p_eye) if scene.light_model.local_viewer else np.array([0.0, 0.0, 1.0])
    n_dot_l = float(n_eye @ l_dir)
    r = 2.0 * n_dot_l * n_eye - l_dir
    if n_dot_l <= 0.0:
        return 0.0
    if shininess == 0.0:
        return 1.0
    return min(max(float(r @ e), 0.0) ** shininess, MAX_SPECULAR_FACTOR)  # the equation's documented cap


@pytest.mark.parametrize("seed", range(12))
def test_numpy_phong_factor_is_the_direct_formula(seed):
    rng = np.random.default_rng(1000 + seed)
    scene = _phong(rs.random_scene(rng))
    pos, nrm, _ = rs.random_vertices(rng, 40)
    sh = shade(scene, 0, pos, nrm)
    faces = [(sh.front_terms, 1.0)] + ([(sh.back_terms, -1.0)] if sh.back_terms is not None else [])
    checked = 0
    for terms, sign in faces:
        for lt in terms.lights:
            assert lt.specular_model == "phong"
            want = np.array([_direct_phong(scene, lt.light, sh.p_eye[k], sign * sh.n_eye[k], lt.shininess)
                             for k in range(len(pos))])
            assert np.allclose(lt.phong_factor, want, rtol=1e-9, atol=1e-12), (seed, lt.id)
            # and it is the factor the color uses, Blinn's only shown
            assert np.array_equal(lt.specular_factor, lt.phong_factor)
            assert np.allclose(lt.specular, (lt.scale * lt.phong_factor)[:, None] * lt.specular_product)
            checked += int((want > 0).sum())
    assert checked > 0


def test_only_the_specular_term_changes():
    rng = np.random.default_rng(7)
    scene = rs.random_scene(rng)
    pos, nrm, _ = rs.random_vertices(rng, 60, unit_normals=True)
    blinn, phong = shade(scene, 0, pos, nrm), shade(_phong(scene), 0, pos, nrm)
    for a, b in zip(blinn.front_terms.lights, phong.front_terms.lights):
        assert np.array_equal(a.diffuse, b.diffuse) and np.array_equal(a.ambient, b.ambient)
        assert np.array_equal(a.blinn_factor, b.blinn_factor) and np.array_equal(a.phong_factor, b.phong_factor)
        assert np.array_equal(a.specular_factor, a.blinn_factor)
        assert np.array_equal(a.specular, (a.scale * a.blinn_factor)[:, None] * a.specular_product)
        assert np.array_equal(b.specular, (b.scale * b.phong_factor)[:, None] * b.specular_product)


def test_highlight_module_agrees_with_the_equation():
    """tutor.lighting.highlight (the measurement) and tutor.lighting.shade compute the same two factors."""
    nrm = hl.sphere_normals(41)
    for angle in (0.0, 50.0, 120.0):
        d = hl.light_at(angle)
        scene = Scene(state=State(lighting=True, specular_model="phong"),
                      lights=(Light(id=0, position=(*d, 0.0)),),
                      objects=(Object(shape="sphere", material=Material(specular=(1, 1, 1, 1), shininess=17.0)),))
        lt = shade(scene, 0, nrm, nrm).front_terms.lights[0]
        assert np.allclose(lt.phong_factor, hl.phong(nrm, d, 17.0), atol=1e-12)
        assert np.allclose(lt.blinn_factor, hl.blinn(nrm, d, 17.0), atol=1e-12)


# -- the shader against the numpy equation ------------------------------------------------


@pytest.fixture(scope="module")
def off():
    from tutor.render.headless import Offscreen

    try:
        o = Offscreen(200, 150)
    except Exception as e:  # no EGL
        pytest.skip(f"no headless GL: {e}")
    yield o
    o.release()


@pytest.mark.parametrize("local_viewer", [True, False])
@pytest.mark.parametrize("directional", [False, True])
def test_shader_phong_is_the_equation_at_each_pixel(off, local_viewer, directional):
    from test_render import _pixel_points_on_plane, _plane_scene

    scene = _phong(_plane_scene(per_pixel=True, shininess=20.0, local_viewer=local_viewer))
    if directional:
        scene = set_path(scene, "lights[0].position", (0.3, 0.2, 0.8, 0.0))
    img = off.render(scene)
    pts, nrm = _pixel_points_on_plane(scene, 2.0)
    want = np.round(shade(scene, 0, pts, nrm).front[:, :3] * 255).reshape(img.shape)
    diff = np.abs(img.astype(int) - want)
    assert (diff.max(axis=2) <= 1).mean() >= 0.999, np.percentile(diff, [50, 99, 100])
    # ...and the picture is not Blinn's: the switch reached the shader
    blinn = off.render(set_path(scene, "state.specular_model", "blinn")).astype(int)
    assert np.abs(blinn - img.astype(int)).max() > 30


# -- the default stays GL's ---------------------------------------------------------------


def test_the_default_is_blinn_everywhere():
    from tutor.codegen import program_text

    assert State().specular_model == "blinn"
    scene = load_scene("light")
    assert variants.key_for(scene).specular_model == "blinn"
    assert "#define SPECULAR_PHONG 0\n" in variants.sources(variants.key_for(scene))[1]
    assert "#define SPECULAR_PHONG 1\n" in variants.sources(variants.key_for(_phong(scene)))[1]
    # the exported C is GL's whatever the scene shows: the same program but for the comments
    plain, taught = program_text(scene), program_text(_phong(scene))
    assert "phong" not in plain.lower()
    def strip(c: str) -> list[str]:  # the code without its comments and the lines they leave empty
        return [line for line in re.sub(r"/\*.*?\*/", "", c, flags=re.S).splitlines() if line.strip()]

    assert strip(plain) == strip(taught) and "Blinn's (N.H)^shininess" in taught


def test_a_scene_file_says_it_and_a_wrong_value_is_named():
    scene = parse_scene("[state]\nlighting = true\nspecular_model = 'phong'\n")
    assert scene.state.specular_model == "phong"
    assert parse_scene(dumps_scene(scene)) == scene
    assert parse_scene("[state]\nlighting = true\n").state.specular_model == "blinn"
    with pytest.raises(SceneError) as e:
        parse_scene("[state]\nspecular_model = 'Phong'\n")
    assert "state.specular_model: 'Phong' is not one of 'blinn', 'phong'" in str(e.value)
    with pytest.raises(SceneError) as e:
        parse_scene("[light_model]\nspecular_model = 'phong'\n")  # it is no glLightModel parameter
    assert "light_model.specular_model" in str(e.value)


def test_switching_compiles_one_variant_and_dragging_none(off):
    scene = _phong(load_scene("phong-blinn"))
    off.render(scene)
    before = off.renderer.stats()
    for k in range(12):
        scene = set_path(scene, "objects[0].material.shininess", float(2 + 9 * k))
        scene = set_path(scene, "lights[0].position[2]", 0.9 - 0.07 * k)
        off.render(scene)
    assert off.renderer.stats() == before
    key = variants.key_for(scene)
    assert variants.key_for(set_path(scene, "objects[0].material.shininess", 99.0)) == key
    off.render(set_path(scene, "state.specular_model", "blinn"))
    assert off.renderer.stats()["compiles"] == before["compiles"] + 1


# -- the inspector --------------------------------------------------------------------------


@pytest.mark.parametrize("model", ["blinn", "phong"])
def test_the_inspector_shows_both_numbers(model):
    from tutor.app.course import Course
    from tutor.app.picking import breakdown, pick
    from tutor.lessons.catalog import lesson

    item = lesson(14)
    scene, _ = Course(None).lesson_scene(14)
    scene = set_path(scene, "state.specular_model", model)
    p = pick(scene, item.pick, scene.size)
    _, terms, rows, _ = breakdown(scene, p)
    lt = terms.lights[0]
    # the direct formulas at the picked point, from the light's direction and the eye's
    n = np.asarray(terms.n_eye[0])
    l_dir = np.asarray(hl.light_at(30.0))
    blinn = max(float(n @ ((l_dir + hl.V) / np.linalg.norm(l_dir + hl.V))), 0.0) ** 10
    phong = max(float((2 * float(n @ l_dir) * n - l_dir) @ hl.V), 0.0) ** 10
    assert abs(blinn - phong) > 0.1  # the point shows them apart
    text = dict((r[0].strip(), r[2]) for r in rows)["GL vs lecture"]
    assert f"GL (N.H)^10 = {blinn:.4g}" in text and f"lecture (V.R)^10 = {phong:.4g}" in text, text
    drawn = dict((r[0].strip(), r[1]) for r in rows)["specular"]
    assert drawn[0] == pytest.approx((phong if model == "phong" else blinn) * lt.specular_product[0, 0])


# -- the measurement ------------------------------------------------------------------------


def test_four_times_holds_along_the_plane_and_fails_across_it():
    nrm = hl.sphere_normals(121)
    for angle in (0.0, 60.0, 120.0):
        m = hl.match(100.0, angle, nrm)
        assert m.ratio_in_plane == pytest.approx(4.0, abs=0.03), angle  # R's angle is H's doubled, exactly
        assert m.ratio_across == pytest.approx(m.ratio_across_theory, abs=0.03), angle  # 4 cos^2(theta)
        assert m.area_same < 0.6  # same exponent: Phong's highlight is the smaller one here
    near, side = hl.match(100.0, 0.0, nrm), hl.match(100.0, 90.0, nrm)
    assert near.ratio == pytest.approx(4.0, abs=0.1) and near.error_4n < 0.01
    assert side.ratio < 3.0 and side.error_best > 0.1 and side.error_4n > 0.2


def test_the_best_exponent_is_the_least_squares_one():
    """The golden-section search's answer beats its neighbours (a wrong bracket or a flipped test fails)."""
    nrm = hl.sphere_normals(81)
    d = hl.light_at(40.0)
    best = hl.best_blinn_exponent(nrm, d, 10.0)

    def cost(m):
        r = hl.blinn(nrm, d, m) - hl.phong(nrm, d, 10.0)
        return float(r @ r)

    assert cost(best) <= min(cost(best * 0.97), cost(best * 1.03))
    assert cost(best) < cost(40.0) < cost(10.0)


def _numbers(text: str) -> list[str]:
    return re.findall(r"\d+(?:\.\d+)?", text)


def test_the_lessons_figures_are_the_measurement():
    """Lesson 14 quotes tutor bench highlight at its scene's light (30 degrees) and exponent (10), and at 90
    and 150 degrees; measured again here (201 pixels across), they round to the quoted figures, in both
    languages."""
    from tutor import i18n
    from tutor.lessons.catalog import lesson

    scene = load_scene("phong-blinn")
    d = np.asarray(scene.lights[0].position[:3])
    assert math.degrees(math.acos(d[2] / np.linalg.norm(d))) == pytest.approx(30.0, abs=1e-4)
    assert scene.objects[0].material.shininess == 10.0
    nrm = hl.sphere_normals(201)
    at30, at90, at150 = (hl.match(10.0, a, nrm) for a in (30.0, 90.0, 150.0))
    quoted = [f"{at30.area_same:.2f}", f"{at30.n_blinn:.0f}", f"{at30.ratio:.1f}", f"{at30.error_4n:.2f}",
              f"{at90.n_blinn:.0f}", f"{at90.ratio:.1f}", f"{at90.error_best:.2f}", f"{at90.error_4n:.2f}",
              f"{at90.ratio_in_plane:.0f}", f"{at90.ratio_across:.0f}", f"{at150.ratio:.1f}"]
    assert quoted == ["0.27", "40", "4.0", "0.02", "29", "2.9", "0.14", "0.25", "4", "2", "0.4"], quoted
    assert at150.area_same > 1.0  # "Phong's highlight is the wider" near grazing
    text = lesson(14).text
    try:
        i18n.set_language("zh_CN")
        zh = i18n._(text)
    finally:
        i18n.set_language("en")
    assert zh != text
    for t in (text, zh):
        nums = _numbers(t)
        for q in quoted:
            assert q in nums, (q, t)


def test_bench_highlight_prints_the_table():
    r = subprocess.run([sys.executable, "-m", "tutor", "bench", "highlight", "--grid", "61", "--exponents", "10",
                        "--angles", "0", "90"], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[1].split()[:4] == ["n_Phong", "L", "to", "V"] and len(lines) == 5
    assert lines[2].split()[:2] == ["10", "0"] and lines[3].split()[:2] == ["10", "90"]
    bad = subprocess.run([sys.executable, "-m", "tutor", "bench", "highlight", "--grid", "5"], capture_output=True,
                         text=True, timeout=120, cwd=ROOT)
    assert bad.returncode == 1 and "--grid: '5' is outside 16..2,000" in bad.stderr and len(bad.stderr.splitlines()) == 1


def test_the_world_view_draws_r_instead_of_h_under_phong():
    from tutor.app.course import Course
    from tutor.app.picking import breakdown, pick
    from tutor.app.view_targets import arrow_lines
    from tutor.lessons.catalog import lesson

    scene, _ = Course(None).lesson_scene(14)
    for model, color in (("blinn", (0.3, 0.9, 1.0)), ("phong", (1.0, 0.4, 1.0))):
        s = set_path(scene, "state.specular_model", model)
        p = pick(s, lesson(14).pick, s.size)
        shading, terms, _, _ = breakdown(s, p)
        lines = arrow_lines(s, p, shading, 1.0)
        mine = lines[np.all(np.isclose(lines[:, 3:6], color), axis=1)]
        assert len(mine) == 6, model  # the shaft and the arrowhead's two strokes
        n, l_dir = terms.n_eye[0], terms.lights[0].l_eye[0]
        want = 2 * float(n @ l_dir) * n - l_dir if model == "phong" else terms.lights[0].h_eye[0]
        shaft = mine[1, :3] - mine[0, :3]  # the view is the identity (no gluLookAt): world = eye
        assert np.allclose(shaft / np.linalg.norm(shaft), want / np.linalg.norm(want), atol=1e-6), model
