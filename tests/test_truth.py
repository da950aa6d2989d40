"""The ground truths of the shapes with no closed-form surface: the teapot (its Bezier patches, ray-cast
and refined by Newton's method) and OBJ models (their triangles as given), against references nobody
here wrote (Mesa's evaluators and fixed-function pipeline, freeglut) and against the renderer's
per-pixel shading.

Behavior only; no test asserts a time.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
import pytest

from tutor.accuracy import teapot_truth
from tutor.accuracy.groundtruth import cannot_trace, ground_truth
from tutor.geometry import teapot_bezier
from tutor.scene import Camera, Light, LookAt, Material, Object, Perspective, Scene, State, Transform, load_scene

GOLD = Material(ambient=(0.25, 0.2, 0.07, 1.0), diffuse=(0.75, 0.6, 0.23, 1.0), specular=(0.63, 0.56, 0.37, 1.0),
                shininess=51.2)


def teapot_scene(size=(160, 120), grid_objects=(), **state) -> Scene:
    """One teapot seen from above and the side, a directional and a local light."""
    teapot = Object(shape="teapot", args=(("size", 1.0),), material=GOLD,
                    transform=(Transform("rotate", (-20, 0, 1, 0)),))
    return Scene(
        size=size, clear_color=(0.05, 0.05, 0.1, 1.0),
        camera=Camera(look_at=LookAt((0.6, 1.4, 3.6), (0.1, -0.05, 0.0), (0.0, 1.0, 0.0)),
                      perspective=Perspective(40, 1, 20)),
        state=State(**{"lighting": True, "depth_test": True, "shading": "per-pixel", **state}),
        lights=(Light(id=0, position=(1, 1.5, 1, 0)),
                Light(id=1, position=(-2, 0.5, 2, 1), diffuse=(0.3, 0.3, 0.5, 1), specular=(0.3, 0.3, 0.5, 1))),
        objects=(teapot, *grid_objects),
    )


# --- the teapot's surface -----------------------------------------------------------------------------


def test_teapot_patches_are_freeglut_s_at_its_grid():
    """The exact patches sampled on freeglut's 8 x 8 grid give freeglut's vertices and normals (float32
    rounding apart), except the 16 vertices of the lid's tip where freeglut forces (0, 1, 0): the exact
    surface's normal there points down (the tip's control points, (0, 0, 3.15), (0, -0.002, 3.15),
    (0.002, 0, 3.15), make a fold narrower than 0.0005 of the lid), a fact of the data kept as it is."""
    mesh = teapot_bezier.build_teapot(1.0)
    pos, _, patch, u, v = teapot_truth.seed_mesh(1.0, 8)
    n = teapot_truth.normals(teapot_truth.patches(1.0)[patch], u, v)
    assert np.abs(pos - mesh.positions).max() < 1e-6
    off = np.abs(n - mesh.normals).max(axis=1)
    forced = np.nonzero(off > 1e-4)[0]
    assert len(forced) == 16 and set(patch[forced]) == {12, 13, 14, 15} and np.all(u[forced] == 0.0)
    assert np.allclose(n[forced], (0, -1, 0), atol=1e-6) and np.allclose(mesh.normals[forced], (0, 1, 0))
    assert off[np.setdiff1d(np.arange(len(off)), forced)].max() < 1e-5
    # the bottom's center, where one edge of each bottom patch collapses: the limit normal (0, -1, 0)
    bottom = (patch >= 20) & (patch < 24) & (u == 0.0)
    assert bottom.sum() == 32 and np.allclose(n[bottom], (0, -1, 0), atol=1e-6)


def test_newton_lands_on_the_patch_and_its_normal_is_the_derivatives_cross_product():
    cp = teapot_truth.patches(2.0)
    rng = np.random.default_rng(5)
    k = 400
    patch = rng.integers(0, 32, k)
    u, v = rng.uniform(0.05, 0.95, k), rng.uniform(0.05, 0.95, k)
    target, su, sv = teapot_truth.evaluate(cp[patch], u, v)
    n = teapot_truth.normals(cp[patch], u, v)
    # rays along the normal into the surface, from 0.5 outside, started from a nearby (u, v)
    o, d = target + 0.5 * n, -n
    uu, vv, t, resid = teapot_truth._newton(cp[patch], u + 0.02, v - 0.02, np.full(k, 0.45), o, d)
    ok = resid < 1e-12
    assert ok.mean() > 0.97
    assert np.abs(uu - u)[ok].max() < 1e-9 and np.abs(t - 0.5)[ok].max() < 1e-9
    expect = np.cross(sv, su)
    assert np.allclose(n, expect / np.linalg.norm(expect, axis=1)[:, None])


def test_hw5_and_every_teapot_preset_are_traced():
    for name in ("hw5", "spotlight", "teapots"):
        assert cannot_trace(load_scene(name)) is None, name


def test_teapot_truth_converges_as_the_seed_grid_doubles():
    """The change between seed grids N and 2N - 1 goes to zero, about fourfold a step (the seed mesh's
    outline, and where Newton's iterate leaves a patch, are off by O(h^2)).  Measured here, 160 x 120,
    5 -> 9 -> 17 -> 33: 268, 56, 7 pixels changed (of 5,700); inside the outline 64, 11, 1 (largest change
    42, 4, 1 / 255)."""
    rows = teapot_truth.convergence(teapot_scene(), grids=(5, 9, 17, 33))
    changed = [r["changed"] for r in rows]
    assert rows[0]["pixels"] > 3000
    assert all(b * 2 <= a for a, b in zip(changed, changed[1:])), rows
    assert changed[-1] <= 0.002 * rows[-1]["pixels"], rows
    inner = [r["interior_changed"] for r in rows]
    assert all(b * 2 <= a for a, b in zip(inner, inner[1:])), rows
    assert inner[-1] <= 2 and rows[-1]["interior_max"] <= 1, rows


def test_teapot_truth_is_the_same_whichever_band_casts_a_pixel():
    from tutor.accuracy.groundtruth import ground_truth_steps
    from tutor.steps import finish

    scene = teapot_scene((96, 72))
    a = finish(ground_truth_steps(scene, band_rays=96 * 7))
    b = finish(ground_truth_steps(scene, band_rays=96 * 72))
    assert np.array_equal(a.image, b.image) and np.array_equal(a.object_id, b.object_id)
    assert (a.object_id == 0).sum() > 1000


def test_two_sided_teapot_lights_its_inside_with_the_back_material():
    """Seen through the gap under the lid from above, the inside is a back face: with two-sided lighting
    and a green back material it turns green, one-sided it is lit as the front (gold)."""
    green = dc.replace(GOLD, diffuse=(0.0, 0.8, 0.0, 1.0), ambient=(0.0, 0.2, 0.0, 1.0), specular=(0, 0, 0, 1))
    scene = teapot_scene((120, 120))
    no_lid = dc.replace(scene, camera=dc.replace(scene.camera, look_at=LookAt((0.0, 3.0, 0.3), (0, 0, 0), (0, 1, 0))),
                        state=dc.replace(scene.state, clip_planes=((0.0, -1.0, 0.0, 0.55),)))
    obj = dc.replace(no_lid.objects[0], back_material=green)
    one = ground_truth(dc.replace(no_lid, objects=(obj,)))
    two = ground_truth(dc.replace(no_lid, objects=(obj,), light_model=dc.replace(no_lid.light_model, two_side=True)))
    greenish = (two.image[..., 1].astype(int) > two.image[..., 0].astype(int) + 40) & two.covered
    assert greenish.sum() > 300
    assert not ((one.image[..., 1].astype(int) > one.image[..., 0].astype(int) + 40) & one.covered).any()


# --- OBJ models -----------------------------------------------------------------------------------------

TWO_GROUPS_OBJ = """mtllib two.mtl
v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
v 0 0 0.6
g left
usemtl red
f 1 5 4
f 1 2 5
g right
usemtl blue
f 2 3 5
f 3 4 5
"""
TWO_GROUPS_MTL = """newmtl red
Kd 0.9 0.1 0.1
Ka 0 0 0
newmtl blue
Kd 0.1 0.1 0.9
Ka 0 0 0
"""


def obj_scene(tmp_path, materials="mtl", normals="facet", size=(80, 80), **state) -> Scene:
    (tmp_path / "two.obj").write_text(TWO_GROUPS_OBJ)
    (tmp_path / "two.mtl").write_text(TWO_GROUPS_MTL)
    pyramid = Object(shape="obj", args=(("path", str(tmp_path / "two.obj")), ("normals", normals),
                                        ("smoothing_angle", 90.0), ("unitize", True), ("materials", materials)),
                     material=Material(diffuse=(0.1, 0.9, 0.1, 1.0), ambient=(0, 0, 0, 1)))
    return Scene(size=size, clear_color=(0.0, 0.0, 0.0, 1.0),
                 camera=Camera(look_at=LookAt((0.0, 0.0, 4.0), (0, 0, 0), (0, 1, 0)), perspective=Perspective(40, 1, 20)),
                 state=State(**{"lighting": True, "depth_test": True, "shading": "per-pixel", **state}),
                 lights=(Light(id=0, position=(0, 0, 1, 0)),), objects=(pyramid,))


def test_obj_truth_lights_each_group_with_its_material(tmp_path):
    """A pyramid of four faces seen from its apex: the two faces of group "left" red, of "right" blue (the
    .mtl's Kd); with materials = "object", all green (the object's own)."""
    truth = ground_truth(obj_scene(tmp_path))
    img = truth.image.astype(int)
    inner = truth.covered & ~truth.edge
    red = inner & (img[..., 0] > 3 * img[..., 2] + 20)
    blue = inner & (img[..., 2] > 3 * img[..., 0] + 20)
    assert red.sum() > 500 and blue.sum() > 500 and (red | blue).sum() == inner.sum()
    assert red[:, :30].sum() > red[:, 50:].sum()  # face 1-5-4 is on the left
    own = ground_truth(obj_scene(tmp_path, materials="object"))
    g = own.image.astype(int)
    assert np.all(g[own.covered & ~own.edge][:, 1] > g[own.covered & ~own.edge][:, 0] + 20)


def test_obj_truth_of_a_mesh_too_deep_for_a_band_is_refused_naming_the_limit(tmp_path, monkeypatch):
    from tutor.accuracy import meshcast
    from tutor.accuracy.groundtruth import GroundTruthError

    monkeypatch.setattr(meshcast, "MAX_BAND_PAIRS", 100)
    with pytest.raises(GroundTruthError, match=r"ray-triangle tests for one band of \d+ rays; the ground truth "
                                               r"tests at most 100"):
        ground_truth(obj_scene(tmp_path))


def test_obj_truth_is_the_shipped_model_s_triangles(tmp_path):
    """lightposition's soccer ball (7,680 triangles, smooth normals): every covered pixel's truth is on one of
    the model's triangles, and the cast finds every pixel the brute-force test of all triangles finds."""
    from tutor.accuracy import meshcast
    from tutor.geometry import object_model

    scene = dc.replace(load_scene("lightposition"), size=(16, 16))
    truth = ground_truth(scene)
    assert truth.covered.sum() > 150
    from tutor.accuracy.groundtruth import eye_rays
    from tutor.lighting import transforms

    o, d = eye_rays(scene, 16, 16)
    mv = transforms.modelview(scene, scene.objects[0])
    inv = np.linalg.inv(mv)
    o_obj, d_obj = o @ inv[:3, :3].T + inv[:3, 3], d @ inv[:3, :3].T
    mesh = object_model(scene.objects[0]).mesh
    prepared = meshcast.prepare(mesh.positions, mesh.indices, mv, True)
    # brute force: every triangle against every ray, one grid cell holding all rays
    everything = dc.replace(prepared, whole=np.ones(len(prepared.whole), dtype=bool))
    ray_a, t_a, _, _, _ = meshcast.hits(prepared, o_obj, d_obj, meshcast.plane_points(o, True)[0])
    ray_b, t_b, _, _, _ = meshcast.hits(everything, o_obj, d_obj, meshcast.plane_points(o, True)[0])
    assert np.array_equal(ray_a, ray_b) and np.array_equal(t_a, t_b)
    assert set(np.unique(ray_a)) == set(np.flatnonzero(truth.covered.ravel()))
