"""tutor.lighting.shade, the fixed-function lighting equation, without GL.

Three parts:

1. Hand-worked cases from the lecture (shared/seed, "OpenGL 的反射计算公式"),
   one term at a time.  Every expected number is worked out here by hand
   (the arithmetic is in the comments and in plain ``math`` expressions); the
   module under test is never asked for an expected value.
2. Properties (hypothesis): random valid scenes from tests/random_scenes.py and
   a strategy of extreme-but-valid states built directly; the breakdown
   reassembles into the color; the limits GL defines.
3. Shapes, dtypes and object_index.

The last section pins down four bugs found in tutor/lighting/ while writing
this file (NaN from an overflowing specular term, a spot cone lost to
rounding, n.H wrong where L or E is zero, a crash on a singular modelview),
each now fixed.

The GL oracle comparison lives in test_lighting_oracle.py; this file needs no GL.
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

import random_scenes as rs
from tutor.lighting import shade
from tutor.scene import (
    Camera,
    ColorMaterial,
    Light,
    LookAt,
    Object,
    Scene,
    State,
    Transform,
    object_materials,
)
from tutor.scene import LightModel as GLLightModel
from tutor.scene import Material as GLMaterial
from tutor.scene.model import COLOR_MATERIAL_MODES, FACES

# The cases below are worked by hand with the lecture's decimals for GL's default
# material (ambient 0.2, diffuse 0.8) and global ambient (0.2).  The model holds
# those defaults as GL does, as float32s (0.2 is 0.2000000029802...; test_scene_io
# checks them), so here they are spelled out as the decimals the hand values use.
LECTURE_AMBIENT, LECTURE_DIFFUSE = (0.2, 0.2, 0.2, 1.0), (0.8, 0.8, 0.8, 1.0)


def Material(**kw) -> GLMaterial:
    return GLMaterial(**{"ambient": LECTURE_AMBIENT, "diffuse": LECTURE_DIFFUSE, **kw})


def LightModel(**kw) -> GLLightModel:
    return GLLightModel(**{"ambient": LECTURE_AMBIENT, **kw})

WHITE = (1.0, 1.0, 1.0, 1.0)
BLACK = (0.0, 0.0, 0.0, 1.0)
NO_AMBIENT = LightModel(ambient=BLACK)

EXACT = dict(rtol=0.0, atol=1e-12)


# --------------------------------------------------------------------------- helpers


def make_scene(
    lights=(),
    material=None,
    back_material=None,
    light_model=None,
    state=None,
    camera=None,
    transform=(),
    color=WHITE,
) -> Scene:
    return Scene(
        camera=camera if camera is not None else Camera(),
        state=state if state is not None else State(lighting=True),
        light_model=light_model if light_model is not None else LightModel(),
        lights=tuple(lights),
        objects=(
            Object(
                shape="sphere",
                transform=tuple(transform),
                material=material if material is not None else Material(),
                back_material=back_material,
                color=color,
            ),
        ),
    )


def run(scene, positions, normals, colors=None, index=0):
    return shade(
        scene,
        index,
        np.asarray(positions, dtype=np.float64).reshape(-1, 3),
        np.asarray(normals, dtype=np.float64).reshape(-1, 3),
        None if colors is None else np.asarray(colors, dtype=np.float64).reshape(-1, 4),
    )


def rgb(x):
    return np.asarray(x)[..., :3]


def grey(v, alpha=1.0):
    return (v, v, v, alpha)


def assert_rgb(actual, expected, atol=1e-12):
    np.testing.assert_allclose(rgb(actual), np.broadcast_to(expected, rgb(actual).shape), rtol=0.0, atol=atol)


# --------------------------------------------------------------------------- 1. hand-worked cases

# (a) The lecture's first program, light.c: glutSolidSphere(1.0, 20, 16) under
#     glOrtho(-1.5, 1.5, ..., -10, 10) and an identity modelview.
LIGHT_C = Scene(
    camera=Camera(ortho=(-1.5, 1.5, -1.5, 1.5, -10.0, 10.0)),
    state=State(lighting=True, depth_test=True),
    light_model=LightModel(ambient=(0.1, 0.1, 0.1, 1.0)),  # lmodel_ambient
    lights=(Light(id=0, position=(1.0, 1.0, 1.0, 0.0), diffuse=WHITE, specular=WHITE),),
    objects=(Object(shape="sphere", material=Material(specular=(1.0, 1.0, 1.0, 1.0), shininess=50.0)),),
)

# By hand, at the sphere's point (0, 0, 1) with normal (0, 0, 1):
#   L = (1, 1, 1) / sqrt(3), n . L = 1/sqrt(3) = 0.5773502691896258
#   E = (0, 0, 1) (infinite viewer)
#   L + E = (1/√3, 1/√3, 1/√3 + 1), |L + E|^2 = 1/3 + 1/3 + (1/√3 + 1)^2 = 2 + 2/√3
#   n . H = (1/√3 + 1) / sqrt(2 + 2/√3) = sqrt((1 + 1/√3) / 2) = 0.8880738339771153
#   (n . H)^50 = ((1 + 1/√3) / 2)^25 = 0.788675^25 = 0.0026451707663985606
INV_SQRT3 = 1.0 / math.sqrt(3.0)  # 0.5773502691896258
LIGHT_C_EMISSION = 0.0  # default GL_EMISSION (0, 0, 0, 1)
LIGHT_C_GLOBAL_AMBIENT = 0.2 * 0.1  # default material ambient x lmodel_ambient = 0.02
LIGHT_C_LIGHT_AMBIENT = 0.2 * 0.0  # light 0's GL_AMBIENT defaults to black
LIGHT_C_DIFFUSE = 0.8 * 1.0 * INV_SQRT3  # d_cm 0.8 x d_cl 1 x n.L = 0.4618802153517007
LIGHT_C_N_DOT_H = math.sqrt((1.0 + INV_SQRT3) / 2.0)  # 0.8880738339771153
LIGHT_C_SPECULAR = LIGHT_C_N_DOT_H**50 * 1.0 * 1.0  # 0.0026451707663985606
LIGHT_C_TOTAL = LIGHT_C_EMISSION + LIGHT_C_GLOBAL_AMBIENT + LIGHT_C_LIGHT_AMBIENT + LIGHT_C_DIFFUSE + LIGHT_C_SPECULAR


def test_light_c_hand_values_are_what_the_comments_say():
    # Guard on the arithmetic above (pure math, no module call).
    assert LIGHT_C_DIFFUSE == pytest.approx(0.4618802153517007, abs=1e-15)
    assert LIGHT_C_N_DOT_H == pytest.approx((INV_SQRT3 + 1.0) / math.sqrt(2.0 + 2.0 * INV_SQRT3), abs=1e-15)
    assert LIGHT_C_SPECULAR == pytest.approx(0.0026451707663985606, rel=1e-12)
    assert LIGHT_C_TOTAL == pytest.approx(0.4845253861180993, abs=1e-15)


def test_a_light_c_term_by_term():
    sh = run(LIGHT_C, [0, 0, 1], [0, 0, 1])
    t = sh.front_terms
    assert_rgb(t.emission, LIGHT_C_EMISSION)
    assert_rgb(t.scene_ambient, LIGHT_C_GLOBAL_AMBIENT)
    (lt,) = t.lights
    assert lt.id == 0
    np.testing.assert_allclose(lt.attenuation, [1.0], **EXACT)  # directional: no attenuation
    np.testing.assert_allclose(lt.spot, [1.0], **EXACT)  # cutoff 180: no spot
    np.testing.assert_allclose(lt.n_dot_l, [INV_SQRT3], **EXACT)
    np.testing.assert_allclose(lt.l_eye, [[INV_SQRT3] * 3], **EXACT)
    # H = normalize(L + E) = (1/√3, 1/√3, 1/√3 + 1) / sqrt(2 + 2/√3)
    h_len = math.sqrt(2.0 + 2.0 * INV_SQRT3)
    np.testing.assert_allclose(lt.h_eye, [[INV_SQRT3 / h_len, INV_SQRT3 / h_len, (INV_SQRT3 + 1.0) / h_len]], **EXACT)
    np.testing.assert_allclose(lt.n_dot_h, [LIGHT_C_N_DOT_H], **EXACT)
    np.testing.assert_allclose(lt.specular_factor, [LIGHT_C_N_DOT_H**50], rtol=1e-12)
    assert_rgb(lt.ambient, LIGHT_C_LIGHT_AMBIENT)
    assert_rgb(lt.diffuse, LIGHT_C_DIFFUSE)
    assert_rgb(lt.specular, LIGHT_C_SPECULAR)
    # The total: 0 + 0.02 + 0 + 0.46188 + 0.00265 = 0.48453; alpha = d_cm alpha = 1.
    np.testing.assert_allclose(sh.front, [[LIGHT_C_TOTAL] * 3 + [1.0]], **EXACT)
    np.testing.assert_allclose(sh.front_secondary, np.zeros((1, 4)), **EXACT)  # single color
    np.testing.assert_allclose(sh.back, sh.front, **EXACT)  # one-sided: the back shows the front


def test_a_light_c_other_sphere_points():
    # (0, 1, 0) with normal (0, 1, 0): n . L = 1/√3 again, but E = (0, 0, 1) is
    # now perpendicular to n: n . H = n . (L + E) / |L + E| = (1/√3) / sqrt(2 + 2/√3)
    #                              = 0.57735 / 1.77615 = 0.32506, ^50 ~ 4e-25.
    # (0, 0, -1) with normal (0, 0, -1): n . L = -1/√3 < 0: no diffuse, no specular.
    sh = run(LIGHT_C, [[0, 1, 0], [0, 0, -1]], [[0, 1, 0], [0, 0, -1]])
    n_dot_h = INV_SQRT3 / math.sqrt(2.0 + 2.0 * INV_SQRT3)
    assert_rgb(sh.front[0], 0.02 + 0.8 * INV_SQRT3 + n_dot_h**50)
    assert_rgb(sh.front[1], 0.02)


def test_b_emission_only():
    # The lecture's mat_emission = {0.3, 0.2, 0.2, 0.0}; everything else black:
    # c = e_cm = (0.3, 0.2, 0.2); alpha is the DIFFUSE alpha (1), not emission's 0.
    mat = Material(ambient=BLACK, diffuse=BLACK, specular=BLACK, emission=(0.3, 0.2, 0.2, 0.0), shininess=0.0)
    scene = make_scene(lights=[Light(id=0)], material=mat, light_model=NO_AMBIENT)
    sh = run(scene, [[0, 0, 0], [1, 2, 3]], [[0, 0, 1], [0, 0, -1]])
    np.testing.assert_allclose(sh.front, [[0.3, 0.2, 0.2, 1.0]] * 2, **EXACT)
    assert_rgb(sh.front_terms.emission, (0.3, 0.2, 0.2))
    for lt in sh.front_terms.lights:
        assert_rgb(lt.ambient + lt.diffuse + lt.specular, 0.0)


def test_c_global_ambient_only_and_not_attenuated():
    # The lecture's lmodel_ambient {0.5, 0.5, 0.5, 1} x amb_diff {0.1, 0.5, 0.8}:
    #   a_cm * a_cs = (0.05, 0.25, 0.40).
    mat = Material(ambient=(0.1, 0.5, 0.8, 1.0), diffuse=BLACK)
    lm = LightModel(ambient=(0.5, 0.5, 0.5, 1.0))
    expected = (0.1 * 0.5, 0.5 * 0.5, 0.8 * 0.5)  # (0.05, 0.25, 0.4)
    no_lights = run(make_scene(material=mat, light_model=lm), [0, 0, 0], [0, 0, 1])
    assert_rgb(no_lights.front, expected)
    assert_rgb(no_lights.front_terms.scene_ambient, expected)
    assert no_lights.front_terms.lights == []
    # A black point light 10 away with 1/d^2 attenuation (0.01): the global
    # ambient is still (0.05, 0.25, 0.4), untouched by any light's attenuation.
    dark = Light(id=0, position=(0, 0, 10, 1), diffuse=BLACK, specular=BLACK,
                 constant_attenuation=0.0, quadratic_attenuation=1.0)
    sh = run(make_scene(lights=[dark], material=mat, light_model=lm), [0, 0, 0], [0, 0, 1])
    np.testing.assert_allclose(sh.front_terms.lights[0].attenuation, [0.01], rtol=1e-12)
    assert_rgb(sh.front, expected)
    assert_rgb(sh.front_terms.scene_ambient, expected)


# (d) The lecture's point light at (0, 0, 10, 1), with the lecture's light colors
#     (light_ambient 0.2, light_diffuse 0.8, light_specular (0, 0, 0.5)), the
#     default material ambient 0.2 / diffuse 0.8, specular 1, low_shininess 5.
#     Two vertices, normal (0, 0, 1), infinite viewer E = (0, 0, 1):
#       v0 = (0, 0, 0): VP = (0, 0, 10), d = 10, L = (0, 0, 1), n.L = 1,
#                        H = (0, 0, 1), n.H = 1, (n.H)^5 = 1
#       v1 = (6, 0, 2): VP = (-6, 0, 8), d = sqrt(36 + 64) = 10, L = (-0.6, 0, 0.8),
#                        n.L = 0.8, n.H = cos(θ/2) with cos θ = 0.8 -> sqrt(0.9),
#                        (n.H)^5 = 0.9^2.5 = 0.7684334714209162
#     Unattenuated light terms:
#       ambient  0.2 x 0.2             = 0.04          (both)
#       diffuse  0.8 x 0.8 x n.L       = 0.64 / 0.512
#       specular (0, 0, 0.5) x (n.H)^5 = (0, 0, 0.5) / (0, 0, 0.38421673571)
#     Global ambient 0.2 x 0.2 = 0.04, never attenuated.
POINT_MAT = Material(specular=(1.0, 1.0, 1.0, 1.0), shininess=5.0)
POINT_LIGHT = Light(id=0, position=(0.0, 0.0, 10.0, 1.0), ambient=(0.2, 0.2, 0.2, 1.0),
                    diffuse=(0.8, 0.8, 0.8, 1.0), specular=(0.0, 0.0, 0.5, 1.0))
POINT_P = [[0, 0, 0], [6, 0, 2]]
POINT_N = [[0, 0, 1], [0, 0, 1]]
SPEC_V1 = 0.9**2.5  # 0.7684334714209162


@pytest.mark.parametrize(
    "kc, kl, kq, att",
    [
        (0.0, 1.0, 0.0, 1.0 / 10.0),  # the lecture's "inversely proportional to distance": 1/d = 0.1
        (0.0, 0.0, 1.0, 1.0 / 100.0),  # "inversely proportional to distance squared": 1/d^2 = 0.01
        (2.0, 0.3, 0.05, 1.0 / (2.0 + 3.0 + 5.0)),  # 1 / (2 + 0.3*10 + 0.05*100) = 0.1
    ],
)
def test_d_point_light_attenuation(kc, kl, kq, att):
    light = dc.replace(POINT_LIGHT, constant_attenuation=kc, linear_attenuation=kl, quadratic_attenuation=kq)
    sh = run(make_scene(lights=[light], material=POINT_MAT), POINT_P, POINT_N)
    t = sh.front_terms
    (lt,) = t.lights
    np.testing.assert_allclose(lt.attenuation, [att, att], rtol=1e-12)
    np.testing.assert_allclose(lt.n_dot_l, [1.0, 0.8], **EXACT)
    np.testing.assert_allclose(lt.n_dot_h, [1.0, math.sqrt(0.9)], **EXACT)
    np.testing.assert_allclose(lt.l_eye, [[0, 0, 1], [-0.6, 0, 0.8]], **EXACT)
    # The attenuation scales all three of the light's terms ...
    assert_rgb(lt.ambient, att * 0.04)
    assert_rgb(lt.diffuse, np.array([[att * 0.64], [att * 0.512]]))
    np.testing.assert_allclose(rgb(lt.specular), [[0, 0, att * 0.5], [0, 0, att * 0.5 * SPEC_V1]], **EXACT)
    # ... but not the global ambient.
    assert_rgb(t.scene_ambient, 0.04)
    # 1/d: v0 = 0.04 + 0.1 (0.04 + 0.64) = 0.108, blue + 0.05 = 0.158;
    #      v1 = 0.04 + 0.1 (0.04 + 0.512) = 0.0952, blue + 0.0384216735710458.
    r0 = 0.04 + att * (0.04 + 0.64)
    r1 = 0.04 + att * (0.04 + 0.512)
    expected = [[r0, r0, r0 + att * 0.5, 1.0], [r1, r1, r1 + att * 0.5 * SPEC_V1, 1.0]]
    np.testing.assert_allclose(sh.front, expected, **EXACT)
    if att == 0.1:
        np.testing.assert_allclose(sh.front[0], [0.108, 0.108, 0.158, 1.0], **EXACT)
    if att == 0.01:
        np.testing.assert_allclose(sh.front[0], [0.0468, 0.0468, 0.0518, 1.0], **EXACT)


def test_d_default_attenuation_is_none_and_clamps():
    # (1, 0, 0): att = 1.  v0 = 0.04 + 0.04 + 0.64 = 0.72, blue 0.72 + 0.5 = 1.22 -> 1.
    sh = run(make_scene(lights=[POINT_LIGHT], material=POINT_MAT), POINT_P, POINT_N)
    np.testing.assert_allclose(sh.front_terms.lights[0].attenuation, [1.0, 1.0], **EXACT)
    np.testing.assert_allclose(sh.front[0], [0.72, 0.72, 1.0, 1.0], **EXACT)
    np.testing.assert_allclose(sh.front[1], [0.592, 0.592, 0.592 + 0.5 * SPEC_V1, 1.0], **EXACT)


def test_d_directional_light_is_never_attenuated():
    # w = 0: the attenuation coefficients are ignored (GL: att = 1 for w = 0).
    light = Light(id=0, position=(0, 0, 10, 0), constant_attenuation=0.0, quadratic_attenuation=1.0)
    sh = run(make_scene(lights=[light]), POINT_P, POINT_N)
    np.testing.assert_allclose(sh.front_terms.lights[0].attenuation, [1.0, 1.0], **EXACT)
    assert_rgb(sh.front, 0.04 + 0.8)  # n.L = 1 for the direction (0, 0, 1)


# (e) A spot at (0, 0, 10, 1) aimed at (0, 0, -1), cutoff 30°, exponent 2;
#     cos 30° = 0.8660254.  Light ambient 0.2 x material ambient 0.5 = 0.1 (so the
#     cone's effect on the light's ambient shows), diffuse 1 x 0.8, no global ambient.
#       v0 (0, 0, 0):  -L.s = 1                 inside, spot 1^2 = 1
#                      c = 0.1 + 0.8 x 1 = 0.9
#       v1 (5, 0, 0):  VP = (-5, 0, 10), |VP| = √125, -L.s = 10/√125 = 0.894427 > 0.866
#                      inside, spot = 100/125 = 0.8; n.L = 0.894427
#                      c = 0.8 (0.1 + 0.8 x 0.894427) = 0.6524334022399462
#       v2 (10, 0, 0): -L.s = 10/√200 = 0.707107 < 0.866: outside, spot 0, c = 0
SPOT_MAT = Material(ambient=(0.5, 0.5, 0.5, 1.0), diffuse=(0.8, 0.8, 0.8, 1.0))
SPOT = Light(id=0, position=(0, 0, 10, 1), ambient=(0.2, 0.2, 0.2, 1.0), spot_direction=(0, 0, -1),
             spot_cutoff=30.0, spot_exponent=2.0)
SPOT_P = [[0, 0, 0], [5, 0, 0], [10, 0, 0]]
SPOT_N = [[0, 0, 1]] * 3


def test_e_spot_inside_and_outside_the_cone():
    sh = run(make_scene(lights=[SPOT], material=SPOT_MAT, light_model=NO_AMBIENT), SPOT_P, SPOT_N)
    lt = sh.front_terms.lights[0]
    np.testing.assert_allclose(lt.spot, [1.0, 100.0 / 125.0, 0.0], **EXACT)
    np.testing.assert_allclose(lt.n_dot_l, [1.0, 10 / math.sqrt(125), 10 / math.sqrt(200)], **EXACT)
    assert_rgb(sh.front, np.array([[0.9], [0.8 * (0.1 + 0.8 * 10 / math.sqrt(125))], [0.0]]))
    np.testing.assert_allclose(sh.front[1, 0], 0.6524334022399462, **EXACT)
    assert_rgb(lt.ambient[2], 0.0)  # outside the cone the light's ambient goes too


def test_e_spot_exponent_zero_is_a_hard_edged_cone():
    sh = run(make_scene(lights=[dc.replace(SPOT, spot_exponent=0.0)], material=SPOT_MAT, light_model=NO_AMBIENT),
             SPOT_P, SPOT_N)
    np.testing.assert_allclose(sh.front_terms.lights[0].spot, [1.0, 1.0, 0.0], **EXACT)


def test_e_cutoff_180_is_no_spot():
    # Cutoff 180 (the default) ignores direction and exponent: spot 1 everywhere.
    #   v1: 0.1 + 0.8 x 10/√125 = 0.8155417527999327
    #   v2: 0.1 + 0.8 x 10/√200 = 0.1 + 0.8/√2 = 0.665685424949238
    light = dc.replace(SPOT, spot_cutoff=180.0, spot_exponent=2.0)
    sh = run(make_scene(lights=[light], material=SPOT_MAT, light_model=NO_AMBIENT), SPOT_P, SPOT_N)
    np.testing.assert_allclose(sh.front_terms.lights[0].spot, [1.0, 1.0, 1.0], **EXACT)
    assert_rgb(sh.front, np.array([[0.9], [0.1 + 0.8 * 10 / math.sqrt(125)], [0.1 + 0.8 / math.sqrt(2)]]))


# (f) Directional light (0, 0, 1, 0), material ambient 0.2 (x 0.2 global = 0.04),
#     diffuse 0.2, specular 0.5, shininess 2.  Vertex (1, 0, 0), normal (0, 0, 1):
#       infinite viewer: E = (0, 0, 1), H = (0, 0, 1), (n.H)^2 = 1   -> spec 0.5
#       local viewer:    E = -p/|p| = (-1, 0, 0), H = (-1, 0, 1)/√2,
#                        n.H = 1/√2, (n.H)^2 = 0.5                      -> spec 0.25
#       colors 0.04 + 0.2 + 0.5 = 0.74 and 0.04 + 0.2 + 0.25 = 0.49.
#     Vertex (0, 0, -5): E = (0, 0, 1) either way: 0.74 both.
def test_f_local_viewer_changes_only_the_specular():
    mat = Material(diffuse=(0.2, 0.2, 0.2, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=2.0)
    light = Light(id=0, position=(0, 0, 1, 0))
    p, n = [[1, 0, 0], [0, 0, -5]], [[0, 0, 1], [0, 0, 1]]
    inf = run(make_scene(lights=[light], material=mat), p, n)
    loc = run(make_scene(lights=[light], material=mat, light_model=LightModel(local_viewer=True)), p, n)
    assert_rgb(inf.front, 0.74)
    assert_rgb(loc.front, np.array([[0.49], [0.74]]))
    li, ll = inf.front_terms.lights[0], loc.front_terms.lights[0]
    np.testing.assert_allclose(ll.h_eye[0], [-1 / math.sqrt(2), 0, 1 / math.sqrt(2)], **EXACT)
    np.testing.assert_allclose(ll.n_dot_h, [1 / math.sqrt(2), 1.0], **EXACT)
    for a, b in [
        (inf.front_terms.emission, loc.front_terms.emission),
        (inf.front_terms.scene_ambient, loc.front_terms.scene_ambient),
        (li.ambient, ll.ambient),
        (li.diffuse, ll.diffuse),
        (li.n_dot_l, ll.n_dot_l),
    ]:
        np.testing.assert_allclose(a, b, **EXACT)
    assert_rgb(li.specular, 0.5)
    assert_rgb(ll.specular, np.array([[0.25], [0.5]]))


# (g) Two-sided lighting.  Directional white light (0, 0, 1, 0), global ambient 0.2.
#     Front: default material (0.2 / 0.8).  Back: ambient 0.1, diffuse (0.5, 0.25, 0.125, 0.7).
#       v0 normal (0, 0, -1): front n.L = -1: 0.2 x 0.2 = 0.04, alpha 1
#                             back uses n = (0, 0, 1): 0.1 x 0.2 + (0.5, 0.25, 0.125)
#                             = (0.52, 0.27, 0.145), alpha 0.7
#       v1 normal (0, 0, 1):  front 0.04 + 0.8 = 0.84; back n.L = -1: 0.02, alpha 0.7
BACK_MAT = Material(ambient=(0.1, 0.1, 0.1, 1.0), diffuse=(0.5, 0.25, 0.125, 0.7))


def test_g_two_sided_back_uses_back_material_and_negated_normal():
    scene = make_scene(lights=[Light(id=0)], back_material=BACK_MAT, light_model=LightModel(two_side=True))
    sh = run(scene, [[0, 0, 0], [0, 0, 0]], [[0, 0, -1], [0, 0, 1]])
    np.testing.assert_allclose(sh.front, [[0.04, 0.04, 0.04, 1.0], [0.84, 0.84, 0.84, 1.0]], **EXACT)
    np.testing.assert_allclose(sh.back, [[0.52, 0.27, 0.145, 0.7], [0.02, 0.02, 0.02, 0.7]], **EXACT)
    np.testing.assert_allclose(sh.back_terms.n_eye, -sh.front_terms.n_eye, **EXACT)
    np.testing.assert_allclose(sh.back_terms.lights[0].n_dot_l, [1.0, -1.0], **EXACT)
    assert sh.back_terms.material == BACK_MAT
    assert sh.front_terms.material == Material()


def test_g_one_sided_back_equals_front():
    scene = make_scene(lights=[Light(id=0)], back_material=BACK_MAT)
    sh = run(scene, [[0, 0, 0], [0, 0, 0]], [[0, 0, -1], [0, 0, 1]])
    np.testing.assert_allclose(sh.front, [[0.04, 0.04, 0.04, 1.0], [0.84, 0.84, 0.84, 1.0]], **EXACT)
    np.testing.assert_array_equal(sh.back, sh.front)
    np.testing.assert_array_equal(sh.back_secondary, sh.front_secondary)
    assert sh.back_terms is None


def test_g_two_sided_back_specular_uses_back_shininess():
    # Back material specular 1, shininess 3; the back face of normal (0, 0, -1)
    # sees n = (0, 0, 1): n.H = 1 -> specular 1 x 1; the front (n.L = -1) gets none.
    back = Material(ambient=BLACK, diffuse=BLACK, specular=(1.0, 1.0, 1.0, 1.0), shininess=3.0)
    front = Material(ambient=BLACK, diffuse=BLACK, specular=(0.5, 0.5, 0.5, 1.0), shininess=100.0)
    scene = make_scene(lights=[Light(id=0, position=(0, 1, 1, 0))], material=front, back_material=back,
                       light_model=LightModel(two_side=True, ambient=BLACK))
    # L = (0, 1, 1)/√2; back normal (0, 0, 1): n.L = 1/√2, H = normalize(0, 1/√2, 1 + 1/√2),
    # n.H = cos(22.5°) = sqrt((1 + 1/√2)/2) = 0.9238795, ^3 = 0.7885805
    sh = run(scene, [0, 0, 0], [0, 0, -1])
    assert_rgb(sh.front, 0.0)
    assert_rgb(sh.back, math.sqrt((1 + 1 / math.sqrt(2)) / 2) ** 3)


def test_h_separate_specular_adds_up_to_single_color():
    sep = dc.replace(LIGHT_C, light_model=dc.replace(LIGHT_C.light_model, color_control="separate_specular_color"))
    single = run(LIGHT_C, [0, 0, 1], [0, 0, 1])
    sh = run(sep, [0, 0, 1], [0, 0, 1])
    # primary = 0.02 + 0.8/√3 = 0.4818802153517007, alpha 1; secondary = (n.H)^50, alpha 0
    np.testing.assert_allclose(sh.front, [[0.02 + LIGHT_C_DIFFUSE] * 3 + [1.0]], **EXACT)
    np.testing.assert_allclose(sh.front_secondary, [[LIGHT_C_SPECULAR] * 3 + [0.0]], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(sh.front + sh.front_secondary, single.front, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(sh.back_secondary, sh.front_secondary)


def test_h_separate_specular_clamps_each_color_on_its_own():
    # Where the sum would clamp, the two colors clamp separately: material diffuse 0.9,
    # specular 0.9, n.L = n.H = 1 -> single: 0.04 + 0.9 + 0.9 -> 1; separate: 0.94 and 0.9.
    mat = Material(diffuse=(0.9, 0.9, 0.9, 1.0), specular=(0.9, 0.9, 0.9, 1.0), shininess=10.0)
    sep = make_scene(lights=[Light(id=0)], material=mat, light_model=LightModel(color_control="separate_specular_color"))
    sh = run(sep, [0, 0, 0], [0, 0, 1])
    assert_rgb(sh.front, 0.94)
    assert_rgb(sh.front_secondary, 0.9)
    assert_rgb(run(dc.replace(sep, light_model=LightModel()), [0, 0, 0], [0, 0, 1]).front, 1.0)


# (i) Color material.  Material A = (0.1, 0.2, 0.3, 1), D = (0.4, 0.3, 0.2, 0.9),
#     S = (0.5, 0.5, 0.5, 1), E = (0.05, 0.05, 0.05, 1), shininess 10; light
#     (0, 0, 1, 0) with ambient 0.1, diffuse 0.5, specular 0.2; global ambient 0.2;
#     two-sided.  Where n = (0, 0, 1) faces the light n.L = n.H = 1, so
#       lit   = E + A (0.2 + 0.1) + 0.5 D + 0.2 S
#       unlit = E + A (0.2 + 0.1)          (n.L = -1: no diffuse, no specular)
#     glColor C = (0.4, 0.5, 0.6, 0.5) replaces the tracked terms on the tracked faces.
CM_A, CM_D, CM_S, CM_E = (0.1, 0.2, 0.3, 1.0), (0.4, 0.3, 0.2, 0.9), (0.5, 0.5, 0.5, 1.0), (0.05, 0.05, 0.05, 1.0)
CM_C = (0.4, 0.5, 0.6, 0.5)


def _cm_expected(mode, tracked, lit):
    a, d, s, e = (np.array(x) for x in (CM_A, CM_D, CM_S, CM_E))
    c = np.array(CM_C)
    if tracked:
        if mode in ("ambient", "ambient_and_diffuse"):
            a = c
        if mode in ("diffuse", "ambient_and_diffuse"):
            d = c
        if mode == "specular":
            s = c
        if mode == "emission":
            e = c
    col = e + a * 0.3 + ((0.5 * d + 0.2 * s) if lit else 0.0)
    col[3] = d[3]  # lit alpha = diffuse alpha (tracked or not)
    assert (col[:3] < 1.0).all() and (col[:3] > 0.0).all()  # nothing clamps: a pure check of the terms
    return col


@pytest.mark.parametrize("face", FACES)
@pytest.mark.parametrize("mode", COLOR_MATERIAL_MODES)
def test_i_color_material_replaces_exactly_the_tracked_terms(mode, face):
    mat = Material(ambient=CM_A, diffuse=CM_D, specular=CM_S, emission=CM_E, shininess=10.0)
    light = Light(id=0, position=(0, 0, 1, 0), ambient=grey(0.1), diffuse=grey(0.5), specular=grey(0.2))
    scene = make_scene(lights=[light], material=mat, light_model=LightModel(two_side=True),
                       state=State(lighting=True, color_material=ColorMaterial(face=face, mode=mode)))
    # v0: normal (0, 0, 1): front lit, back unlit; v1: normal (0, 0, -1): front unlit, back lit
    sh = run(scene, [[0, 0, 0], [0, 0, 0]], [[0, 0, 1], [0, 0, -1]], [CM_C, CM_C])
    front_tracked = face in ("front", "front_and_back")
    back_tracked = face in ("back", "front_and_back")
    expected_front = [_cm_expected(mode, front_tracked, True), _cm_expected(mode, front_tracked, False)]
    expected_back = [_cm_expected(mode, back_tracked, False), _cm_expected(mode, back_tracked, True)]
    np.testing.assert_allclose(sh.front, expected_front, **EXACT)
    np.testing.assert_allclose(sh.back, expected_back, **EXACT)
    # The breakdown shows the tracked emission / ambient too.
    e_front = np.array(CM_C if (front_tracked and mode == "emission") else CM_E)
    assert_rgb(sh.front_terms.emission, e_front[:3])
    a_front = np.array(CM_C if (front_tracked and mode in ("ambient", "ambient_and_diffuse")) else CM_A)
    assert_rgb(sh.front_terms.scene_ambient, a_front[:3] * 0.2)


def test_i_without_color_material_the_vertex_color_is_ignored():
    mat = Material(ambient=CM_A, diffuse=CM_D, specular=CM_S, emission=CM_E, shininess=10.0)
    light = Light(id=0, position=(0, 0, 1, 0), ambient=grey(0.1), diffuse=grey(0.5), specular=grey(0.2))
    scene = make_scene(lights=[light], material=mat)
    sh = run(scene, [[0, 0, 0]] * 2, [[0, 0, 1]] * 2, [CM_C, (0.9, 0.1, 0.9, 0.1)])
    np.testing.assert_allclose(sh.front, [_cm_expected("ambient", False, True)] * 2, **EXACT)


def test_i_color_material_defaults_to_the_object_color():
    # colors=None: glColor is the object's color; ambient_and_diffuse (the GL default mode)
    # with color (0.25, 0.5, 0.75, 0.6), white light (0, 0, 1, 0), n.L = 1, global 0.2:
    #   c = 0.2 C + C = 1.2 C = (0.3, 0.6, 0.9), alpha 0.6
    scene = make_scene(lights=[Light(id=0)], color=(0.25, 0.5, 0.75, 0.6),
                       state=State(lighting=True, color_material=ColorMaterial()))
    sh = run(scene, [0, 0, 0], [0, 0, 1])
    np.testing.assert_allclose(sh.front, [[0.3, 0.6, 0.9, 0.6]], **EXACT)


def test_j_lighting_off_is_the_clamped_color():
    scene = make_scene(lights=[Light(id=0)], state=State(lighting=False), color=(0.25, 0.5, 0.75, 1.0),
                       material=Material(emission=WHITE))
    c = [[1.5, -0.2, 0.5, 2.0], [0.3, 0.6, 0.9, 0.4]]
    sh = run(scene, [[0, 0, 0], [1, 1, 1]], [[0, 0, 1], [1, 0, 0]], c)
    np.testing.assert_allclose(sh.front, [[1.0, 0.0, 0.5, 1.0], [0.3, 0.6, 0.9, 0.4]], **EXACT)
    np.testing.assert_array_equal(sh.back, sh.front)
    np.testing.assert_array_equal(sh.front_secondary, np.zeros((2, 4)))
    np.testing.assert_array_equal(sh.back_secondary, np.zeros((2, 4)))
    assert sh.front_terms is None and sh.back_terms is None
    # Without per-vertex colors: the object's glColor.
    sh = run(scene, [[0, 0, 0]], [[0, 0, 1]])
    np.testing.assert_allclose(sh.front, [[0.25, 0.5, 0.75, 1.0]], **EXACT)


# (k) glScalef and the normal: directional white light (0, 0, 1, 0), no global
#     ambient, default diffuse 0.8, so c = 0.8 n.L.
#     Uniform glScalef(2, 2, 2), object normal (0, 0, 1): M^-T n = (0, 0, 0.5)
#       none:     n.L = 0.5 -> 0.4  (the lecture's warning: the normal shrinks)
#       rescale:  divide by |third row of M^-1| = 0.5 -> (0, 0, 1) -> 0.8
#       normalize: (0, 0, 1) -> 0.8
#     Non-uniform glScalef(1, 1, 2), object normal (1, 0, 1)/√2:
#       M^-T n = (1, 0, 0.5)/√2, |.| = sqrt(1.25)/√2 = 0.7905694150420948
#       none:      n.L = 0.5/√2 = 0.353553  -> 0.282842712474619
#       rescale:   / 0.5 -> (√2, 0, 1/√2), |.| = 1.5811388300841898, n.L = 1/√2 -> 0.565685 (wrong)
#       normalize: (1, 0, 0.5)/sqrt(1.25) ∝ (2, 0, 1)/√5 (the true surface normal:
#                  the tangent (1, 0, -1) becomes (1, 0, -2), and (2, 0, 1) . (1, 0, -2) = 0),
#                  n.L = 1/√5 = 0.4472136 -> 0.35777087639996635
@pytest.mark.parametrize(
    "scale, normal, normalize, rescale, n_len, expected",
    [
        ((2, 2, 2), (0, 0, 1), False, False, 0.5, 0.4),
        ((2, 2, 2), (0, 0, 1), False, True, 1.0, 0.8),
        ((2, 2, 2), (0, 0, 1), True, False, 1.0, 0.8),
        ((2, 2, 2), (0, 0, 1), True, True, 1.0, 0.8),
        ((1, 1, 2), (1 / math.sqrt(2), 0, 1 / math.sqrt(2)), False, False, math.sqrt(1.25) / math.sqrt(2), 0.4 / math.sqrt(2)),
        ((1, 1, 2), (1 / math.sqrt(2), 0, 1 / math.sqrt(2)), False, True, math.sqrt(1.25) * math.sqrt(2), 0.8 / math.sqrt(2)),
        ((1, 1, 2), (1 / math.sqrt(2), 0, 1 / math.sqrt(2)), True, False, 1.0, 0.8 / math.sqrt(5)),
    ],
)
def test_k_normalize_and_rescale_under_glscale(scale, normal, normalize, rescale, n_len, expected):
    scene = make_scene(
        lights=[Light(id=0)],
        light_model=NO_AMBIENT,
        transform=[Transform("scale", tuple(float(s) for s in scale))],
        state=State(lighting=True, normalize=normalize, rescale_normal=rescale),
    )
    sh = run(scene, [0, 0, 0], normal)
    np.testing.assert_allclose(np.linalg.norm(sh.n_eye, axis=1), [n_len], rtol=1e-12)
    assert_rgb(sh.front, expected)
    np.testing.assert_allclose(sh.p_eye, [[0, 0, 0]], **EXACT)


def test_k_scaled_position_goes_to_eye_space():
    scene = make_scene(lights=[Light(id=0)], transform=[Transform("translate", (1, 2, 3)), Transform("scale", (2, 2, 2))])
    sh = run(scene, [1, 1, 1], [0, 0, 1])
    np.testing.assert_allclose(sh.p_eye, [[3, 4, 5]], **EXACT)  # translate(1,2,3) @ scale(2) @ (1,1,1)


# (l) frame "eye" vs "world" under gluLookAt(eye (5, 0, 0), center 0, up y):
#     f = (-1, 0, 0), s = f x up = (0, 0, -1), u = s x f = (0, 1, 0); the view's rows
#     are s, u, -f, so a world vector (x, y, z) goes to (-z, y, x) in eye space.
#       light (0, 0, 1, 0), frame "eye":   stays (0, 0, 1) in eye space, in front of the viewer
#       light (0, 0, 1, 0), frame "world": (0, 0, 1) world -> (-1, 0, 0) eye
#     Vertex at the origin (eye (0, 0, -5)):
#       v0 world normal (1, 0, 0) -> eye (0, 0, 1): eye frame n.L = 1 -> 0.04 + 0.8 = 0.84;
#                                                   world frame n.L = 0 -> 0.04
#       v1 world normal (0, 0, 1) -> eye (-1, 0, 0): eye frame 0.04; world frame 0.84
def test_l_eye_frame_light_moves_with_the_viewer():
    cam = Camera(look_at=LookAt(eye=(5.0, 0.0, 0.0), center=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0)))
    p, n = [[0, 0, 0], [0, 0, 0]], [[1, 0, 0], [0, 0, 1]]
    eye = run(make_scene(lights=[Light(id=0, frame="eye")], camera=cam), p, n)
    world = run(make_scene(lights=[Light(id=0, frame="world")], camera=cam), p, n)
    np.testing.assert_allclose(eye.p_eye, [[0, 0, -5]] * 2, **EXACT)
    np.testing.assert_allclose(eye.n_eye, [[0, 0, 1], [-1, 0, 0]], **EXACT)
    np.testing.assert_allclose(eye.front_terms.lights[0].l_eye, [[0, 0, 1]] * 2, **EXACT)
    np.testing.assert_allclose(world.front_terms.lights[0].l_eye, [[-1, 0, 0]] * 2, **EXACT)
    assert_rgb(eye.front, np.array([[0.84], [0.04]]))
    assert_rgb(world.front, np.array([[0.04], [0.84]]))


def test_l_positional_light_frames():
    # A positional light at (0, 0, 1, 1): eye frame -> 1 in front of the eye at (0, 0, 1)
    # in eye space; world frame -> world (0, 0, 1) = eye (-1, 0, -5).
    cam = Camera(look_at=LookAt(eye=(5.0, 0.0, 0.0), center=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0)))
    p, n = [[0, 0, 0]], [[1, 0, 0]]  # eye (0, 0, -5), eye normal (0, 0, 1)
    eye = run(make_scene(lights=[Light(id=0, frame="eye", position=(0, 0, 1, 1))], camera=cam), p, n)
    world = run(make_scene(lights=[Light(id=0, frame="world", position=(0, 0, 1, 1))], camera=cam), p, n)
    np.testing.assert_allclose(eye.front_terms.lights[0].l_eye, [[0, 0, 1]], **EXACT)  # (0,0,1)-(0,0,-5)
    np.testing.assert_allclose(world.front_terms.lights[0].l_eye, [[-1, 0, 0]], **EXACT)  # (-1,0,-5)-(0,0,-5)


def test_m_alpha_is_the_diffuse_alpha_and_secondary_alpha_is_zero():
    mat = Material(ambient=(0.2, 0.2, 0.2, 0.5), diffuse=(0.8, 0.8, 0.8, 0.25),
                   specular=(1.0, 1.0, 1.0, 0.3), emission=(0.0, 0.0, 0.0, 0.9), shininess=1.0)
    p, n = [[0, 0, 0], [0, 0, 0]], [[0, 0, 1], [0, 0, -1]]  # lit and unlit
    for cc in ("single_color", "separate_specular_color"):
        sh = run(make_scene(lights=[Light(id=0)], material=mat, light_model=LightModel(color_control=cc)), p, n)
        np.testing.assert_array_equal(sh.front[:, 3], [0.25, 0.25])
        np.testing.assert_array_equal(sh.front_secondary[:, 3], [0.0, 0.0])
    # A diffuse alpha outside [0, 1] is clamped like the rest.
    for a, clamped in ((1.7, 1.0), (-0.5, 0.0)):
        m = dc.replace(mat, diffuse=(0.8, 0.8, 0.8, a))
        sh = run(make_scene(lights=[Light(id=0)], material=m), p, n)
        np.testing.assert_array_equal(sh.front[:, 3], [clamped, clamped])
    # Color material on the diffuse: the alpha is the vertex color's.
    scene = make_scene(lights=[Light(id=0)], material=mat,
                       state=State(lighting=True, color_material=ColorMaterial(mode="diffuse")))
    sh = run(scene, p, n, [[0.1, 0.1, 0.1, 0.6], [0.1, 0.1, 0.1, 0.7]])
    np.testing.assert_allclose(sh.front[:, 3], [0.6, 0.7], **EXACT)
    # ... but not on the ambient only.
    scene = dc.replace(scene, state=State(lighting=True, color_material=ColorMaterial(mode="ambient")))
    sh = run(scene, p, n, [[0.1, 0.1, 0.1, 0.6], [0.1, 0.1, 0.1, 0.7]])
    np.testing.assert_allclose(sh.front[:, 3], [0.25, 0.25], **EXACT)


# (n) Shininess 0.  Light (1, 0, 0, 0) (L = (1, 0, 0)), infinite viewer,
#     H = (1, 0, 1)/√2.  Material specular (0.3, 0.2, 0.1) x light specular 0.5
#     = (0.15, 0.1, 0.05); ambient and diffuse black, no global ambient.
#       n = (1, 0, 0):       n.L = 1 > 0, n.H = 1/√2      -> (0.15, 0.1, 0.05)
#       n = (1, 0, -1)/√2:   n.L = 1/√2 > 0, n.H = 1/2 - 1/2 = 0 -> 0^0 = 1 -> (0.15, 0.1, 0.05)
#       n = (1, 0, -2)/√5:   n.L > 0, n.H = (1 - 2)/√10 < 0 -> still (0.15, 0.1, 0.05)
#       n = (0, 1, 0):       n.L = 0   -> 0
#       n = (-1, 0, 0):      n.L = -1  -> 0
def test_n_shininess_zero_is_flat_where_lit():
    mat = Material(ambient=BLACK, diffuse=BLACK, specular=(0.3, 0.2, 0.1, 1.0), shininess=0.0)
    light = Light(id=0, position=(1, 0, 0, 0), specular=grey(0.5))
    normals = [[1, 0, 0], [1 / math.sqrt(2), 0, -1 / math.sqrt(2)], [1 / math.sqrt(5), 0, -2 / math.sqrt(5)],
               [0, 1, 0], [-1, 0, 0]]
    sh = run(make_scene(lights=[light], material=mat, light_model=NO_AMBIENT), [[0, 0, 0]] * 5, normals)
    lt = sh.front_terms.lights[0]
    assert lt.n_dot_h[2] < 0.0 and lt.n_dot_l[2] > 0.0
    np.testing.assert_array_equal(lt.specular_factor, [1.0, 1.0, 1.0, 0.0, 0.0])
    lit = np.array([0.15, 0.1, 0.05])
    expected = np.array([lit, lit, lit, [0, 0, 0], [0, 0, 0]])
    np.testing.assert_allclose(rgb(sh.front), expected, **EXACT)
    np.testing.assert_allclose(rgb(lt.specular), expected, **EXACT)


def test_o_no_specular_on_the_unlit_side_even_if_n_dot_h_positive():
    # Light (1, 0, 0, 0), H = (1, 0, 1)/√2, shininess 10.
    # n = normalize(-0.1, 0, 1): n.L = -0.1/|n| < 0 but n.H = 0.9/(√2 |n|) = 0.633 > 0 -> f = 0.
    mat = Material(ambient=BLACK, diffuse=BLACK, specular=WHITE, shininess=10.0)
    n = np.array([-0.1, 0.0, 1.0]) / math.sqrt(1.01)
    for lm in (NO_AMBIENT, dc.replace(NO_AMBIENT, local_viewer=True)):
        sh = run(make_scene(lights=[Light(id=0, position=(1, 0, 0, 0))], material=mat, light_model=lm), [0, 0, -1], n)
        lt = sh.front_terms.lights[0]
        assert lt.n_dot_l[0] < 0.0 and lt.n_dot_h[0] > 0.0
        np.testing.assert_array_equal(lt.specular_factor, [0.0])
        assert_rgb(sh.front, 0.0)
    sh = run(make_scene(lights=[Light(id=0, position=(1, 0, 0, 0))], material=mat, light_model=NO_AMBIENT), [0, 0, 0], n)
    lt = sh.front_terms.lights[0]
    np.testing.assert_allclose(lt.n_dot_h, [0.9 / (math.sqrt(2) * math.sqrt(1.01))], rtol=1e-12)
    np.testing.assert_array_equal(lt.specular_factor, [0.0])
    assert_rgb(sh.front, 0.0)


def test_lights_sum_and_disabled_lights_do_nothing():
    # Light 0 (0, 0, 1, 0) white and light 3 (0, 1, 0, 0) diffuse 0.5; light 5 disabled.
    # Normal (0, 1, 1)/√2: n.L0 = n.L3 = 1/√2.  c = 0.04 + 0.8/√2 + 0.4/√2.
    lights = [Light(id=3, position=(0, 1, 0, 0), diffuse=grey(0.5)),
              Light(id=0), Light(id=5, enabled=False, diffuse=WHITE, ambient=WHITE)]
    sh = run(make_scene(lights=lights), [0, 0, 0], [0, 1 / math.sqrt(2), 1 / math.sqrt(2)])
    assert [lt.id for lt in sh.front_terms.lights] == [0, 3]
    assert_rgb(sh.front, 0.04 + 1.2 / math.sqrt(2))


# --------------------------------------------------------------------------- 2. properties

FACE_FIELDS = ("front", "back", "front_secondary", "back_secondary")


def _assert_finite_clamped(sh, n):
    for name in FACE_FIELDS:
        a = getattr(sh, name)
        assert a.shape == (n, 4), name
        assert a.dtype == np.float64, name
        assert np.isfinite(a).all(), f"{name} has NaN/inf: {a[~np.isfinite(a).all(axis=1)]}"
        assert ((a >= 0.0) & (a <= 1.0)).all(), f"{name} outside [0, 1]"


def _lit_alpha(scene, face, colors, n):
    """d_cm's alpha for ``face``, worked out from the scene (not from the module)."""
    front, back = object_materials(scene, scene.objects[0])
    mat = front if face == "front" else back
    cm = scene.state.color_material
    if cm is not None and cm.mode in ("diffuse", "ambient_and_diffuse") and cm.face in (face, "front_and_back"):
        return np.asarray(colors, dtype=np.float64).reshape(-1, 4)[:, 3]
    return np.full(n, float(mat.diffuse[3]))


def _assert_breakdown_reassembles(scene, sh, colors):
    n = sh.front.shape[0]
    separate = scene.light_model.color_control == "separate_specular_color"
    faces = [("front", sh.front_terms, sh.front, sh.front_secondary)]
    if scene.light_model.two_side:
        faces.append(("back", sh.back_terms, sh.back, sh.back_secondary))
    else:
        assert sh.back_terms is None
        np.testing.assert_array_equal(sh.back, sh.front)
        np.testing.assert_array_equal(sh.back_secondary, sh.front_secondary)
    enabled = sorted(L.id for L in scene.lights if L.enabled)
    for face, terms, primary, secondary in faces:
        assert [lt.id for lt in terms.lights] == enabled
        parts = [np.broadcast_to(terms.emission, (n, 4)), np.broadcast_to(terms.scene_ambient, (n, 4))]
        spec_parts = []
        for lt in terms.lights:
            parts += [lt.ambient, lt.diffuse]
            spec_parts.append(lt.specular)
        if not separate:
            parts += spec_parts
            spec_parts = []
        with np.errstate(all="ignore"):
            p_sum = np.sum(parts, axis=0)
            p_mag = np.sum(np.abs(parts), axis=0)
            s_sum = np.sum(spec_parts, axis=0) if spec_parts else np.zeros((n, 4))
            s_mag = np.sum(np.abs(spec_parts), axis=0) if spec_parts else np.zeros((n, 4))
        ok = np.isfinite(p_mag).all(axis=1) & np.isfinite(s_mag).all(axis=1)
        ok &= (p_mag < 1e200).all(axis=1) & (s_mag < 1e200).all(axis=1)
        tol_p = 1e-9 * (1.0 + p_mag[ok, :3])
        tol_s = 1e-9 * (1.0 + s_mag[ok, :3])
        assert (np.abs(np.clip(p_sum[ok, :3], 0, 1) - primary[ok, :3]) <= tol_p).all(), face
        assert (np.abs(np.clip(s_sum[ok, :3], 0, 1) - secondary[ok, :3]) <= tol_s).all(), face
        np.testing.assert_array_equal(primary[:, 3], np.clip(_lit_alpha(scene, face, colors, n), 0.0, 1.0))
        np.testing.assert_array_equal(secondary[:, 3], np.zeros(n))


def _assert_dot_products_match_vectors(sh):
    faces = [sh.front_terms] + ([sh.back_terms] if sh.back_terms is not None else [])
    for terms in faces:
        nrm = terms.n_eye
        nlen = np.linalg.norm(nrm, axis=1)
        for lt in terms.lights:
            l, h = lt.l_eye, lt.h_eye
            tol = 1e-9 * (1.0 + nlen)
            assert (np.abs(np.einsum("ij,ij->i", nrm, l) - lt.n_dot_l) <= tol).all()
            assert (np.abs(np.einsum("ij,ij->i", nrm, h) - lt.n_dot_h) <= tol).all()
            llen = np.linalg.norm(l, axis=1)
            assert (np.abs(llen - 1.0) < 1e-9).all()


def _random_case(seed, n_verts):
    rng = np.random.default_rng(seed)
    scene = rs.random_scene(rng)
    p, nrm, c = rs.random_vertices(rng, n_verts)
    return scene, p, nrm, c


seeds = st.integers(min_value=0, max_value=2**32 - 1)
FAST = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@FAST
@given(seed=seeds, n_verts=st.integers(0, 12))
def test_random_scenes_finite_clamped_and_reassemble(seed, n_verts):
    scene, p, nrm, c = _random_case(seed, n_verts)
    with np.errstate(all="ignore"):
        sh = shade(scene, 0, p, nrm, c)
    _assert_finite_clamped(sh, n_verts)
    _assert_breakdown_reassembles(scene, sh, c)
    _assert_dot_products_match_vectors(sh)


@FAST
@given(seed=seeds, n_verts=st.integers(1, 8), t=st.floats(-100, 100), data=st.data())
def test_directional_lights_ignore_distance(seed, n_verts, t, data):
    scene, p, nrm, c = _random_case(seed, n_verts)
    lights = tuple(dc.replace(L, position=(*L.position[:3], 0.0)) for L in scene.lights)
    scene = dc.replace(scene, lights=lights, light_model=dc.replace(scene.light_model, local_viewer=False))
    d = np.array(data.draw(st.lists(st.tuples(*[st.floats(-1, 1)] * 3), min_size=n_verts, max_size=n_verts)))
    a = shade(scene, 0, p, nrm, c)
    b = shade(scene, 0, p + t * d, nrm, c)
    for name in FACE_FIELDS:
        np.testing.assert_allclose(getattr(b, name), getattr(a, name), **EXACT)


@FAST
@given(seed=seeds, n_verts=st.integers(1, 8), exponent=st.floats(0, 128), sdir=st.tuples(*[st.floats(-2, 2)] * 3))
def test_cutoff_180_equals_no_spot_exactly(seed, n_verts, exponent, sdir):
    scene, p, nrm, c = _random_case(seed, n_verts)
    plain = dc.replace(scene, lights=tuple(dc.replace(L, spot_cutoff=180.0, spot_exponent=0.0,
                                                      spot_direction=(0.0, 0.0, -1.0)) for L in scene.lights))
    odd = dc.replace(scene, lights=tuple(dc.replace(L, spot_cutoff=180.0, spot_exponent=exponent,
                                                    spot_direction=sdir) for L in scene.lights))
    a, b = shade(plain, 0, p, nrm, c), shade(odd, 0, p, nrm, c)
    for name in FACE_FIELDS:
        np.testing.assert_array_equal(getattr(b, name), getattr(a, name))
    for lt in a.front_terms.lights:
        np.testing.assert_array_equal(lt.spot, np.ones(n_verts))


@FAST
@given(seed=seeds, n_verts=st.integers(1, 8), att=st.tuples(st.floats(0, 3), st.floats(0, 3), st.floats(0, 3)))
def test_attenuation_1_0_0_equals_none_and_directional_never_attenuates(seed, n_verts, att):
    assume(att != (0.0, 0.0, 0.0))
    scene, p, nrm, c = _random_case(seed, n_verts)
    unit = dc.replace(scene, lights=tuple(dc.replace(L, constant_attenuation=1.0, linear_attenuation=0.0,
                                                     quadratic_attenuation=0.0) for L in scene.lights))
    sh = shade(unit, 0, p, nrm, c)
    for lt in sh.front_terms.lights:
        np.testing.assert_array_equal(lt.attenuation, np.ones(n_verts))
    # The same light directional, with any attenuation: still 1, and the same colors
    # as with (1, 0, 0).
    d_unit = dc.replace(unit, lights=tuple(dc.replace(L, position=(*L.position[:3], 0.0)) for L in unit.lights))
    d_att = dc.replace(d_unit, lights=tuple(dc.replace(L, constant_attenuation=att[0], linear_attenuation=att[1],
                                                       quadratic_attenuation=att[2]) for L in d_unit.lights))
    a, b = shade(d_unit, 0, p, nrm, c), shade(d_att, 0, p, nrm, c)
    for lt in b.front_terms.lights:
        np.testing.assert_array_equal(lt.attenuation, np.ones(n_verts))
    for name in FACE_FIELDS:
        np.testing.assert_array_equal(getattr(b, name), getattr(a, name))


AXES = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)]


def _spot_on_axis_case(axis, at, dist, k, exponent, cutoff):
    # Vertex at `at` * axis, light at (at + dist) * axis, spot direction -k * axis:
    # L = axis exactly (a one-component vector divided by its length), s = -axis,
    # so -L . s = 1 exactly, which is inside any cone (cos 0 = 1): spot = 1^e = 1.
    a = np.array(axis, dtype=np.float64)
    light = Light(id=0, frame="eye", position=(*(a * (at + dist)), 1.0), spot_direction=tuple(-k * a),
                  spot_exponent=exponent, spot_cutoff=cutoff)
    scene = make_scene(lights=[light], light_model=NO_AMBIENT)
    return scene, (a * at)[None, :], a[None, :]


@settings(max_examples=200, deadline=None)
@given(
    axis=st.sampled_from(AXES),
    at=st.floats(-20, 20),
    dist=st.floats(0.01, 1000),
    k=st.floats(0.01, 100),
    exponent=st.one_of(st.sampled_from([0.0, 1.0, 128.0]), st.floats(0, 128)),
    cutoff=st.one_of(st.sampled_from([0.0, 90.0]), st.floats(0, 90)),
)
@example(axis=(0, 0, 1), at=0.0, dist=49.0, k=1.0, exponent=128.0, cutoff=45.0)
def test_spot_pointing_exactly_at_the_vertex_gives_factor_1(axis, at, dist, k, exponent, cutoff):
    scene, p, n = _spot_on_axis_case(axis, at, dist, k, exponent, cutoff)
    assume(abs((at + dist) - at) > 0.0)
    sh = shade(scene, 0, p, n)
    np.testing.assert_array_equal(sh.front_terms.lights[0].spot, [1.0])


# ---- extreme but valid states, built directly

EXTREME_COLOR = st.sampled_from([0.0, 1.0, 0.5, -0.3, 1.6, 1e6, -1e6])
colors4 = st.tuples(EXTREME_COLOR, EXTREME_COLOR, EXTREME_COLOR, EXTREME_COLOR)
exponents = st.one_of(st.sampled_from([0.0, 128.0]), st.floats(0, 128))
cutoffs = st.one_of(st.sampled_from([0.0, 90.0, 180.0]), st.floats(0, 90))
attenuations = st.one_of(
    st.sampled_from([(1.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]),
    st.tuples(st.floats(0, 10), st.floats(0, 10), st.floats(0, 10)),
)
coords = st.one_of(st.sampled_from([0.0, 1.0, -1.0, 3.0]), st.floats(-10, 10))
vec3 = st.tuples(coords, coords, coords)
NORMAL_LENGTHS = [0.0, 1e-20, 1.0, 1e20]


@st.composite
def extreme_lights(draw, light_id):
    w = draw(st.sampled_from([0.0, 1.0, 2.0, 0.5, -1.0]))
    att = draw(attenuations)
    return Light(
        id=light_id,
        enabled=draw(st.booleans()),
        frame=draw(st.sampled_from(["world", "eye"])),
        position=(*draw(vec3), w),
        ambient=draw(colors4),
        diffuse=draw(colors4),
        specular=draw(colors4),
        spot_direction=draw(vec3),
        spot_exponent=draw(exponents),
        spot_cutoff=draw(cutoffs),
        constant_attenuation=att[0],
        linear_attenuation=att[1],
        quadratic_attenuation=att[2],
    )


extreme_materials = st.builds(Material, ambient=colors4, diffuse=colors4, specular=colors4, emission=colors4,
                              shininess=exponents)


@st.composite
def extreme_cases(draw):
    ids = draw(st.lists(st.integers(0, 7), unique=True, max_size=8))
    lights = tuple(draw(extreme_lights(i)) for i in sorted(ids))
    at_light = draw(st.booleans()) and any(L.position[3] != 0.0 for L in lights)
    camera = Camera()
    transform = ()
    if not at_light:  # vertices exactly at a light need identity matrices to stay exact
        if draw(st.booleans()):
            camera = Camera(look_at=LookAt(eye=(3.0, 2.0, 5.0), center=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0)))
        transform = tuple(draw(st.lists(st.sampled_from([
            Transform("scale", (2.0, 2.0, 2.0)), Transform("scale", (0.5, 1.0, 3.0)),
            Transform("rotate", (30.0, 1.0, 1.0, 0.0)), Transform("translate", (1.0, -2.0, 0.5)),
        ]), max_size=3)))
    cm = draw(st.one_of(st.none(), st.builds(ColorMaterial, face=st.sampled_from(FACES),
                                              mode=st.sampled_from(COLOR_MATERIAL_MODES))))
    scene = Scene(
        camera=camera,
        state=State(lighting=True, normalize=draw(st.booleans()),
                    rescale_normal=draw(st.booleans()), color_material=cm),
        light_model=LightModel(ambient=draw(colors4), local_viewer=draw(st.booleans()), two_side=draw(st.booleans()),
                               color_control=draw(st.sampled_from(["single_color", "separate_specular_color"]))),
        lights=lights,
        objects=(Object(shape="sphere", transform=transform, material=draw(extreme_materials),
                        back_material=draw(st.one_of(st.none(), extreme_materials)), color=draw(colors4)),),
    )
    n = draw(st.integers(1, 6))
    positions, normals, colors = [], [], []
    positional = [L for L in lights if L.position[3] != 0.0]
    for _ in range(n):
        if at_light and draw(st.booleans()):
            L = draw(st.sampled_from(positional))
            positions.append([x / L.position[3] for x in L.position[:3]])  # w is a power of 2: exact
        else:
            positions.append(list(draw(vec3)))
        direction = np.array(draw(st.sampled_from(AXES + [(1, 1, 1), (0.3, -0.4, 0.5), (-1, 2, -3)])), dtype=np.float64)
        direction /= np.linalg.norm(direction)
        normals.append(direction * draw(st.sampled_from(NORMAL_LENGTHS)))
        colors.append(draw(colors4))
    return scene, np.array(positions, dtype=np.float64), np.array(normals), np.array(colors, dtype=np.float64)


def _specular_power_can_overflow(scene, sh):
    """The trigger of the capped specular power (test_long_normal_with_high_shininess_stays_finite).

    |n_eye|^shininess above ~1e250 (then times an attenuation up to 1e12 and
    colors up to 1e6 x 1e6) can reach inf, and inf x 0 is NaN.
    """
    if sh.n_eye.shape[0] == 0:
        return False
    longest = float(np.max(np.linalg.norm(sh.n_eye, axis=1)))
    shin = [m.shininess for m in object_materials(scene, scene.objects[0])]
    return longest > 1.0 and any(s > 0.0 and s * math.log10(longest) > 250.0 for s in shin)


EXTREME = settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@EXTREME
@given(case=extreme_cases())
def test_extreme_states_finite_clamped_and_reassemble(case):
    scene, p, nrm, c = case
    with np.errstate(all="ignore"):
        sh = shade(scene, 0, p, nrm, c)
    _assert_finite_clamped(sh, p.shape[0])
    # Where the specular power overflows the cap (see test_long_normal_with_high_shininess_stays_finite)
    # the sum of the terms no longer reassembles exactly; everything else must.
    if not _specular_power_can_overflow(scene, sh):
        _assert_breakdown_reassembles(scene, sh, c)


@settings(max_examples=100, deadline=None)
@given(case=extreme_cases())
def test_extreme_states_lighting_off(case):
    scene, p, nrm, c = case
    scene = dc.replace(scene, state=dc.replace(scene.state, lighting=False))
    sh = shade(scene, 0, p, nrm, c)
    _assert_finite_clamped(sh, p.shape[0])
    np.testing.assert_array_equal(sh.front, np.clip(c, 0, 1))


def test_light_exactly_at_vertex_is_documented_choice():
    # The module's documented choice: d = 0 -> L = n/|n|, attenuation 1/max(kc, 1e-12).
    # Light at (1, 2, 3, 1), vertex (1, 2, 3), normal (0, 0, 2): L = (0, 0, 1), n.L = 2 (unnormalized n).
    light = Light(id=0, position=(1, 2, 3, 1), constant_attenuation=0.5)
    sh = run(make_scene(lights=[light], light_model=NO_AMBIENT), [1, 2, 3], [0, 0, 2])
    lt = sh.front_terms.lights[0]
    np.testing.assert_allclose(lt.l_eye, [[0, 0, 1]], **EXACT)
    np.testing.assert_allclose(lt.n_dot_l, [2.0], **EXACT)
    np.testing.assert_allclose(lt.attenuation, [2.0], **EXACT)  # 1 / 0.5
    assert_rgb(sh.front, 1.0)  # 2 x 2 x 0.8 = 3.2 -> 1
    # kc = 0 at d = 0: the denominator is taken as 1e-12; everything saturates, no inf.
    light = Light(id=0, position=(1, 2, 3, 1), constant_attenuation=0.0, linear_attenuation=1.0)
    sh = run(make_scene(lights=[light], light_model=NO_AMBIENT), [1, 2, 3], [0, 0, 1])
    assert np.isfinite(sh.front_terms.lights[0].attenuation).all()
    assert_rgb(sh.front, 1.0)


# ---- bugs found while writing this file, now fixed (each test shows the fixed behavior)


@pytest.mark.parametrize("how", ["glScalef(0.003)", "normal length 1e20"])
def test_long_normal_with_high_shininess_stays_finite(how):
    mat = Material(shininess=128.0)  # GL default specular (0, 0, 0, 1)
    if how == "glScalef(0.003)":
        scene = make_scene(lights=[Light(id=0)], material=mat, transform=[Transform("scale", (0.003, 0.003, 0.003))])
        normal = [0, 0, 1]
    else:
        scene = make_scene(lights=[Light(id=0)], material=mat)
        normal = [0, 0, 1e20]
    with np.errstate(all="ignore"):
        sh = run(scene, [0, 0, 0], normal)
    _assert_finite_clamped(sh, 1)


@pytest.mark.parametrize("dist", [49.0, 98.0])
def test_spot_cutoff_0_aimed_exactly_at_vertex_lights_it(dist):
    scene, p, n = _spot_on_axis_case((0, 0, 1), 0.0, dist, 1.0, 0.0, 0.0)
    sh = shade(scene, 0, p, n)
    np.testing.assert_array_equal(sh.front_terms.lights[0].spot, [1.0])
    assert_rgb(sh.front, 0.8)


@pytest.mark.parametrize("case", ["local viewer, vertex at the eye", "directional light (0,0,0,0)"])
def test_n_dot_h_agrees_with_h_eye_when_l_or_e_is_zero(case):
    mat = Material(ambient=BLACK, diffuse=BLACK, specular=WHITE, shininess=1.0)
    if case.startswith("local"):
        scene = make_scene(lights=[Light(id=0, position=(0, 0, 1, 0))], material=mat,
                           light_model=LightModel(local_viewer=True, ambient=BLACK))
    else:
        scene = make_scene(lights=[Light(id=0, position=(0, 0, 0, 0))], material=mat, light_model=NO_AMBIENT)
    sh = run(scene, [0, 0, 0], [0, 0, 1])
    lt = sh.front_terms.lights[0]
    np.testing.assert_allclose(lt.n_dot_h, np.einsum("ij,ij->i", sh.front_terms.n_eye, lt.h_eye), **EXACT)


def test_singular_scale_uses_the_identity_for_normals():
    """glScalef(1, 1, 0) has no inverse: like Mesa, normals then go through the identity."""
    scene = make_scene(lights=[Light(id=0)], transform=[Transform("scale", (1.0, 1.0, 0.0))])
    sh = run(scene, [[0, 0, 0], [1, 1, 1]], [[0, 0, 1], [0, 1, 0]])
    _assert_finite_clamped(sh, 2)
    np.testing.assert_array_equal(sh.n_eye, [[0, 0, 1], [0, 1, 0]])


# --------------------------------------------------------------------------- 3. shapes, dtypes, object_index


@pytest.mark.parametrize("n", [0, 1, 5])
@pytest.mark.parametrize("two_side", [False, True])
@pytest.mark.parametrize("lighting", [False, True])
def test_shapes_and_dtypes(n, two_side, lighting):
    scene = make_scene(lights=[Light(id=0), Light(id=2, position=(1, 2, 3, 1), spot_cutoff=45.0)],
                       light_model=LightModel(two_side=two_side, color_control="separate_specular_color"),
                       state=State(lighting=lighting))
    rng = np.random.default_rng(n)
    p = rng.normal(size=(n, 3)).astype(np.float32)  # float32 input still gives float64 out
    nrm = rng.normal(size=(n, 3)).tolist() if n else np.zeros((0, 3))
    sh = shade(scene, 0, p, nrm)
    for name in FACE_FIELDS:
        a = getattr(sh, name)
        assert isinstance(a, np.ndarray) and a.shape == (n, 4) and a.dtype == np.float64, name
    assert sh.p_eye.shape == (n, 3) and sh.n_eye.shape == (n, 3)
    if lighting:
        faces = [sh.front_terms] + ([sh.back_terms] if two_side else [])
        assert (sh.back_terms is not None) == two_side
        for t in faces:
            assert len(t.lights) == 2
            assert np.broadcast_to(t.emission, (n, 4)).shape == (n, 4)
            for lt in t.lights:
                for arr in (lt.attenuation, lt.spot, lt.n_dot_l, lt.n_dot_h, lt.specular_factor):
                    assert np.shape(arr) == (n,)
                assert np.shape(lt.l_eye) == (n, 3) and np.shape(lt.h_eye) == (n, 3)
                for arr in (lt.ambient, lt.diffuse, lt.specular):
                    assert np.shape(arr) == (n, 4)
    else:
        assert sh.front_terms is None


def test_single_vertex_as_flat_lists():
    sh = shade(LIGHT_C, 0, [0, 0, 1], [0, 0, 1])
    assert sh.front.shape == (1, 4)
    np.testing.assert_allclose(sh.front, [[LIGHT_C_TOTAL] * 3 + [1.0]], **EXACT)


def test_object_index_picks_transform_and_material():
    red = Material(ambient=BLACK, diffuse=(1.0, 0.0, 0.0, 1.0))
    green = Material(ambient=BLACK, diffuse=(0.0, 0.5, 0.0, 0.5))
    obj0 = Object(shape="sphere", material=red, transform=(Transform("translate", (10.0, 0.0, 0.0)),))
    obj1 = Object(shape="cube", material=green, transform=(Transform("scale", (2.0, 2.0, 2.0)),),
                  color=(0.1, 0.2, 0.3, 0.4))
    scene = Scene(state=State(lighting=True), light_model=NO_AMBIENT, lights=(Light(id=0),), objects=(obj0, obj1))
    p, n = [[1, 1, 1]], [[0, 0, 1]]
    s0, s1 = run(scene, p, n, index=0), run(scene, p, n, index=1)
    # object 0: translated by (10, 0, 0), red, unit normal: n.L = 1 -> (1, 0, 0, 1)
    np.testing.assert_allclose(s0.p_eye, [[11, 1, 1]], **EXACT)
    np.testing.assert_allclose(s0.front, [[1.0, 0.0, 0.0, 1.0]], **EXACT)
    # object 1: scaled by 2 (no normalize: normal halves, n.L = 0.5), green 0.5 -> 0.25, alpha 0.5
    np.testing.assert_allclose(s1.p_eye, [[2, 2, 2]], **EXACT)
    np.testing.assert_allclose(s1.front, [[0.0, 0.25, 0.0, 0.5]], **EXACT)
    # ... and the same as a scene holding object 1 alone.
    alone = dc.replace(scene, objects=(obj1,))
    np.testing.assert_array_equal(run(alone, p, n).front, s1.front)
    # With lighting off each object shows its own glColor.
    off = dc.replace(scene, state=State(lighting=False))
    np.testing.assert_allclose(run(off, p, n, index=1).front, [[0.1, 0.2, 0.3, 0.4]], **EXACT)
    np.testing.assert_allclose(run(off, p, n, index=0).front, [[1.0, 1.0, 1.0, 1.0]], **EXACT)


def test_named_material_reference():
    scene = Scene(
        state=State(lighting=True), light_model=NO_AMBIENT, lights=(Light(id=0),),
        materials=(("mine", Material(ambient=BLACK, diffuse=(0.5, 0.25, 0.125, 1.0))),),
        objects=(Object(material="mine"),),
    )
    sh = run(scene, [0, 0, 0], [0, 0, 1])
    np.testing.assert_allclose(sh.front, [[0.5, 0.25, 0.125, 1.0]], **EXACT)
