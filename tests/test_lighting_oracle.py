"""tutor.lighting.shade against Mesa's fixed-function pipeline (the oracle).

Mesa lights every vertex through GL feedback mode; we compare float colors.
The vertices where Mesa departs from the GL specification (tests/mesa_quirks.py)
are left out of the main comparison and checked, each, by a test of its own.
"""

from __future__ import annotations

import dataclasses as dc
import os

import numpy as np
import pytest

import gl_oracle
import mesa_quirks
import random_scenes as rs
from tutor.lighting import equation, shade
from tutor.scene import Light, LightModel, Material, Object, Scene, State

TOLERANCE = 1e-4


@pytest.fixture(scope="module")
def oracle():
    try:
        gl_oracle.context()
    except gl_oracle.OracleUnavailable as e:
        if os.environ.get("CI"):
            pytest.fail(f"the GL oracle must run in CI: {e}")
        pytest.skip(f"no GL oracle here: {e}")
    return gl_oracle


def _compare(scene, P, N, C):
    sh = shade(scene, 0, P, N, C)
    f, b = gl_oracle.feedback_colors(scene, 0, P, N, C, sh.p_eye)
    mf, mb = mesa_quirks.quirk_masks(scene, sh)
    return sh, f, b, mf, mb


def _random_cases(seed: int, count: int, verts: int = 9):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        scene = rs.random_scene(rng)
        yield scene, *rs.random_vertices(rng, verts)


def test_random_states_match_mesa(oracle):
    compared_vertices = 0
    worst = 0.0
    seen = {"two_side": 0, "separate": 0, "color_material": 0, "local_viewer": 0, "normalize": 0,
            "rescale": 0, "spot": 0, "directional": 0, "attenuated": 0, "eye_frame": 0, "back_material": 0,
            "shininess0": 0, "back_compared": 0}
    for scene, P, N, C in _random_cases(seed=20261214, count=300):
        sh, f, b, mf, mb = _compare(scene, P, N, C)
        assert not np.isnan(f).any() and not np.isnan(b).any(), "Mesa returned no vertex for some triangle"
        df = np.abs(f - sh.front).max(axis=1)[~mf]
        db = np.abs(b - sh.back).max(axis=1)[~mb]
        worst = max(worst, df.max(initial=0.0), db.max(initial=0.0))
        assert df.max(initial=0.0) <= TOLERANCE and db.max(initial=0.0) <= TOLERANCE, (
            f"shade differs from Mesa by {max(df.max(initial=0), db.max(initial=0)):.3g} for {scene}"
        )
        compared_vertices += int((~mf).sum())
        lm, st = scene.light_model, scene.state
        seen["two_side"] += lm.two_side
        seen["back_compared"] += int(lm.two_side and (~mb).any())
        seen["separate"] += lm.color_control == "separate_specular_color"
        seen["color_material"] += st.color_material is not None
        seen["local_viewer"] += lm.local_viewer
        seen["normalize"] += st.normalize
        seen["rescale"] += st.rescale_normal and not st.normalize
        seen["back_material"] += scene.objects[0].back_material is not None
        seen["shininess0"] += scene.objects[0].material.shininess == 0.0
        for L in scene.lights:
            seen["spot"] += L.spot
            seen["directional"] += L.directional
            seen["attenuated"] += L.attenuated and not L.directional
            seen["eye_frame"] += L.frame == "eye"
    assert compared_vertices >= 2000, compared_vertices
    assert min(seen.values()) >= 10, seen
    print(f"compared {compared_vertices} vertices (front) over 300 states; worst |diff| = {worst:.2e}")


class _BrokenNumpy:
    """numpy with one term broken: every power's exponent off by 2%."""

    def __getattr__(self, name):
        return getattr(np, name)

    @staticmethod
    def power(x, y, **kwargs):
        return np.power(x, np.asarray(y) * 1.02, **kwargs)


def test_negative_control_catches_a_broken_term(oracle, monkeypatch):
    """The comparison above must fail when one term of the equation is wrong."""
    monkeypatch.setattr(equation, "np", _BrokenNumpy())
    worst = 0.0
    for scene, P, N, C in _random_cases(seed=7, count=40):
        sh, f, b, mf, mb = _compare(scene, P, N, C)
        worst = max(worst, np.abs(f - sh.front).max(axis=1)[~mf].max(initial=0.0))
        if worst > 10 * TOLERANCE:
            break  # caught: the states left cannot change the outcome (each costs Mesa a compile)
    assert worst > 10 * TOLERANCE, f"a 2% error in the specular/spot exponent went unnoticed ({worst:.2g})"


def test_separate_specular_color_sum_matches_mesa(oracle):
    """Feedback returns only the primary color; the sum primary + secondary is
    what Mesa's rasterizer writes, read back from a float framebuffer."""
    worst = 0.0
    n_compared = 0
    for scene, P, N, C in _random_cases(seed=99, count=60, verts=6):
        scene = dc.replace(scene, light_model=dc.replace(scene.light_model, color_control="separate_specular_color"))
        sh = shade(scene, 0, P, N, C)
        mf, _ = mesa_quirks.quirk_masks(scene, sh)
        got = gl_oracle.point_colors(scene, 0, P, N, C, sh.p_eye)
        want = sh.front + sh.front_secondary
        d = np.abs(got - want).max(axis=1)[~mf]
        worst = max(worst, d.max(initial=0.0))
        n_compared += len(d)
        assert sh.front_secondary[:, 3].max() == 0.0
    assert n_compared >= 250
    assert worst <= TOLERANCE, worst


def test_lighting_off_gives_the_clamped_color(oracle):
    for scene, P, N, C in _random_cases(seed=5, count=10):
        scene = dc.replace(scene, state=dc.replace(scene.state, lighting=False))
        sh, f, b, _, _ = _compare(scene, P, N, C)
        assert np.abs(f - sh.front).max() <= TOLERANCE
        assert np.abs(b - sh.back).max() <= TOLERANCE
        assert np.array_equal(sh.front, np.clip(C, 0, 1))


# -- Mesa's departures from the specification, pinned down ------------------------


def _one_light_scene(light: Light, material: Material, two_side=False, cm=None) -> Scene:
    return Scene(
        state=State(lighting=True, color_material=cm),
        light_model=LightModel(ambient=(0.0, 0.0, 0.0, 1.0), two_side=two_side),
        lights=(light,),
        objects=(Object(material=material),),
    )


def _unit_vertices(seed, n=30):
    rng = np.random.default_rng(seed)
    P = rng.normal(0, 0.5, (n, 3))
    N = rng.normal(0, 1, (n, 3))
    N /= np.linalg.norm(N, axis=1)[:, None]
    return P, N, rng.uniform(0, 1, (n, 4))


def test_mesa_quirk_q1_shininess_zero_with_attenuation(oracle):
    """Q1: Mesa's specular factor is pow(n.L, n.L) where the spec says 1."""
    light = Light(id=0, position=(0.0, 2.0, 3.0, 1.0), constant_attenuation=2.0, linear_attenuation=0.3)
    mat = Material(ambient=(0, 0, 0, 1), diffuse=(0, 0, 0, 1), specular=(1, 1, 1, 1), shininess=0.0)
    scene = _one_light_scene(light, mat)
    P, N, C = _unit_vertices(1)
    sh = shade(scene, 0, P, N, C)
    f, _ = gl_oracle.feedback_colors(scene, 0, P, N, C, sh.p_eye)
    lt = sh.front_terms.lights[0]
    lit = lt.n_dot_l > 0
    assert lit.sum() >= 5
    # The specification: att * 1 where n.L > 0.
    assert np.allclose(sh.front[lit, 0], np.minimum(lt.attenuation[lit], 1.0))
    # Mesa: att * pow(n.L, n.L).
    mesa_model = lt.attenuation * np.where(lit, np.power(np.maximum(lt.n_dot_l, 1e-30), lt.n_dot_l), 0.0)
    assert np.abs(f[:, 0] - np.minimum(mesa_model, 1.0)).max() <= TOLERANCE
    # Without attenuation Mesa follows the specification.
    scene = _one_light_scene(dc.replace(light, constant_attenuation=1.0, linear_attenuation=0.0), mat)
    sh = shade(scene, 0, P, N, C)
    f, _ = gl_oracle.feedback_colors(scene, 0, P, N, C, sh.p_eye)
    assert np.abs(f - sh.front).max() <= TOLERANCE


def test_mesa_quirk_q3_back_color_material_red_only(oracle):
    """Q3: with two-sided color material, only the red of Mesa's back color is right."""
    from tutor.scene import ColorMaterial

    light = Light(id=0, position=(0.3, 1.0, 1.0, 0.0))
    mat = Material(specular=(0.5, 0.5, 0.5, 1), shininess=20.0)
    scene = _one_light_scene(light, mat, two_side=True, cm=ColorMaterial("back", "diffuse"))
    P, N, C = _unit_vertices(2)
    sh = shade(scene, 0, P, N, C)
    f, b = gl_oracle.feedback_colors(scene, 0, P, N, C, sh.p_eye)
    assert np.abs(f - sh.front).max() <= TOLERANCE  # the front is unaffected
    assert np.abs(b[:, 0] - sh.back[:, 0]).max() <= TOLERANCE  # red is right
    assert np.abs(b[:, 1:3] - sh.back[:, 1:3]).max() > 0.05  # green and blue are not


def test_positional_light_at_a_vertex_is_finite(oracle):
    """d = 0: the tutor lights the vertex along its normal; never NaN."""
    light = Light(id=0, position=(0.0, 0.0, 0.0, 1.0), constant_attenuation=0.0, linear_attenuation=1.0)
    mat = Material(specular=(1, 1, 1, 1), shininess=10.0)
    scene = _one_light_scene(light, mat)
    P = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    N = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    sh = shade(scene, 0, P, N, np.ones((3, 4)))
    assert np.isfinite(sh.front).all()
    lt = sh.front_terms.lights[0]
    assert np.allclose(lt.l_eye[0], (0, 0, 1)) and lt.n_dot_l[0] == pytest.approx(1.0)
    assert lt.attenuation[0] == pytest.approx(1.0 / equation.MIN_ATTENUATION_DENOMINATOR)
    assert np.allclose(sh.front[0, :3], 1.0)  # saturated, not infinite
    # The other two vertices are ordinary (d = 1, facing the light): same as Mesa.
    f, _ = gl_oracle.feedback_colors(scene, 0, P, N, np.ones((3, 4)), sh.p_eye)
    assert np.abs(f[1:] - sh.front[1:]).max() <= TOLERANCE
