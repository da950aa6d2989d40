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
    scene = teapot_scene((80, 80))
    no_lid = dc.replace(scene, camera=dc.replace(scene.camera, look_at=LookAt((0.0, 3.0, 0.3), (0, 0, 0), (0, 1, 0))),
                        state=dc.replace(scene.state, clip_planes=((0.0, -1.0, 0.0, 0.55),)))
    obj = dc.replace(no_lid.objects[0], back_material=green)
    one = ground_truth(dc.replace(no_lid, objects=(obj,)))
    two = ground_truth(dc.replace(no_lid, objects=(obj,), light_model=dc.replace(no_lid.light_model, two_side=True)))
    greenish = (two.image[..., 1].astype(int) > two.image[..., 0].astype(int) + 40) & two.covered
    assert greenish.sum() > 300
    assert not ((one.image[..., 1].astype(int) > one.image[..., 0].astype(int) + 40) & one.covered).any()


# --- the teapot's truth against Mesa and freeglut ---------------------------------------------------------


@pytest.fixture(scope="module")
def mesa_teapots(tmp_path_factory):
    """tests/truth_capture.py under a private Xvfb: a teapot scene drawn by freeglut (glutSolidTeapot) and by
    Mesa's evaluators at grids 8 to 64 a patch, Gouraud shaded by Mesa; with the scene and its truth."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    import codegen_harness as ch
    from tutor.scene import dumps_scene

    missing = ch.missing_tools()
    if missing:
        if os.environ.get("CI"):
            pytest.fail(f"the Mesa/freeglut oracle must run in CI; missing: {missing}")
        pytest.skip(f"missing {missing}")
    scene = teapot_scene((200, 150), shading="smooth")
    tmp = tmp_path_factory.mktemp("truth")
    (tmp / "teapot.toml").write_text(dumps_scene(scene))
    here = Path(__file__).resolve().parent
    with ch.Xvfb() as display:
        env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
        env["DISPLAY"] = display
        env["PYTHONPATH"] = os.pathsep.join([str(here.parent), env.get("PYTHONPATH", "")])
        run = subprocess.run([sys.executable, str(here / "truth_capture.py"), str(tmp / "teapot.toml"),
                              str(tmp / "out.npz"), "8", "16", "32", "64"],
                             env=env, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, f"truth capture failed:\n{run.stdout}\n{run.stderr}"
    with np.load(tmp / "out.npz") as data:
        images = {k: data[k] for k in data.files}
    return scene, ground_truth(scene), images


def against_truth(truth, image) -> dict:
    inner = truth.covered & ~truth.edge
    d = np.abs(image.astype(np.int16) - truth.image.astype(np.int16)).max(axis=2)[inner]
    return {"mean": float(d.mean()), "over2": float((d > 2).mean()), "max": int(d.max())}


def test_teapot_truth_is_what_mesa_s_evaluators_converge_to(mesa_teapots):
    """Mesa's own evaluation of the 32 patches (glEvalMesh2 with GL_AUTO_NORMAL: its points and normals),
    Gouraud shaded by Mesa, at grids 8, 16, 32, 64 a patch: the error against the truth falls about
    fourfold a doubling (Gouraud's O(h^2)) toward zero.  Measured at 200 x 150 (inside the outline): mean
    2.85, 0.98, 0.34, 0.11 / 255; share off by > 2/255: 32%, 6.3%, 0.91%, 0.16%."""
    scene, truth, images = mesa_teapots
    rows = [against_truth(truth, images[f"eval{n}"]) for n in (8, 16, 32, 64)]
    means = [r["mean"] for r in rows]
    assert all(b * 2.2 <= a for a, b in zip(means, means[1:])), rows
    assert rows[-1]["mean"] <= 0.2 and rows[-1]["over2"] <= 0.005, rows
    assert rows[0]["over2"] > 0.1  # a coarse grid is visibly off: the comparison can fail


def test_glut_s_teapot_is_as_far_from_the_truth_as_its_8_x_8_grid(mesa_teapots):
    """freeglut's glutSolidTeapot, lit by Mesa, is an 8 x 8 grid a patch: about as far from the truth as Mesa's
    8 x 8 evaluation (measured: mean 3.44 against 2.85 / 255), and far farther than the 32 x 32 one."""
    scene, truth, images = mesa_teapots
    glut = against_truth(truth, images["glut"])
    eval8 = against_truth(truth, images["eval8"])
    eval32 = against_truth(truth, images["eval32"])
    assert 0.6 * eval8["mean"] <= glut["mean"] <= 1.6 * eval8["mean"], (glut, eval8)
    assert glut["mean"] > 4 * eval32["mean"], (glut, eval32)
    # and the outline: freeglut's covers the truth's pixels but for the seam between its polygons
    covered = (images["glut"] != images["glut"][0, 0]).any(axis=2)
    assert (covered != truth.covered)[~truth.edge].mean() < 0.002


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
    """lightposition's soccer ball (2,880 triangles, smooth normals): every covered pixel's truth is on one of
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


# --- per-pixel shading against the drawn meshes' truth ---------------------------------------------------
# The drawn truth (tutor/accuracy/drawn_truth.py) casts the very triangles the renderer draws and evaluates
# the equation per pixel in numpy, so a per-pixel render must equal it but for rasterization at triangle
# seams.  Measured (160 px on the long side, every preset): no interior pixel off by more than 1/255, but
# one of 18,487 in lightposition (a ray through a seam of the model, 114/255); at this file's 96 px, none.
# The bar: at most 0.05% of the interior pixels off by more than 1/255.

PER_PIXEL_SHARE = 0.0005


@pytest.fixture(scope="module")
def gl():
    from tutor.render.headless import NoGLError, Offscreen

    try:
        Offscreen(8, 8).release()
    except NoGLError as e:
        pytest.skip(f"headless GL: {e}")
    return Offscreen


def small(scene: Scene, longest: int = 96) -> tuple[int, int]:
    w, h = scene.size
    k = longest / max(w, h)
    return max(8, round(w * k)), max(8, round(h * k))


def per_pixel_against_drawn_truth(Offscreen, scene: Scene, size=None) -> dict:
    from tutor.accuracy.drawn_truth import drawn_truth
    from tutor.accuracy.tessellation import coverage, with_shading

    scene = with_shading(scene, "per-pixel")
    size = size or small(scene)
    truth = drawn_truth(scene, size)
    off = Offscreen(*size)
    try:
        image = off.render(scene)
        ids = coverage(off, scene)
    finally:
        off.release()
    diff = np.abs(image.astype(np.int16) - truth.image.astype(np.int16)).max(axis=2)
    inner = ~truth.edge & ~creases(truth.image) & (truth.covered | (ids >= 0))
    d = diff[inner]
    return {"pixels": int(inner.sum()), "over1": float((d > 1).mean()) if d.size else 0.0,
            "max": int(d.max(initial=0)), "creases": int((creases(truth.image) & ~truth.edge).sum())}


def creases(ref: np.ndarray, jump: int = 24) -> np.ndarray:
    """Pixels of the reference picture (alone) beside a jump of more than ``jump``/255 to a neighbour: an
    object's crease (a cube's edge, a .mtl group's border) within 1 px, where GL's snapping of vertices
    to 1/256 px can put a pixel's center on the other face."""
    img = ref.astype(np.int16)
    out = np.zeros(img.shape[:2], dtype=bool)
    h, w = out.shape
    for dy, dx in ((0, 1), (1, 0), (1, 1), (1, -1)):
        a = img[dy:, max(dx, 0): w + min(dx, 0)]
        b = img[: h - dy, max(-dx, 0): w - max(dx, 0)]
        j = np.abs(a - b).max(axis=2) > jump
        out[dy:, max(dx, 0): w + min(dx, 0)] |= j
        out[: h - dy, max(-dx, 0): w - max(dx, 0)] |= j
    return out


@pytest.mark.parametrize("name", __import__("tutor.scene.presets", fromlist=["x"]).scene_names())
def test_per_pixel_render_of_every_preset_is_the_equation_on_its_triangles(gl, name):
    r = per_pixel_against_drawn_truth(gl, load_scene(name))
    assert r["over1"] <= PER_PIXEL_SHARE, r


def unnormalized_scene(**state) -> Scene:
    """A flat strip of 4 quads whose corner normals turn from -60 to 60 degrees about y (a cylinder's, 30
    degrees apart) and are 0.5 to 1.3 long, under a uniform scale of 1.5 (which shortens them by 1 / 1.5
    more); a local light close by, specular 30: a wrong normal length or direction shows at once."""
    xs = np.linspace(-1.0, 1.0, 5)
    angles = np.radians(np.linspace(-60.0, 60.0, 5))
    lengths = (0.5, 1.3, 0.8, 1.1, 0.6)
    corner = [np.array([np.sin(a), 0.0, np.cos(a)]) * k for a, k in zip(angles, lengths)]
    verts, norms = [], []
    for i in range(4):
        a, b = xs[i], xs[i + 1]
        na, nb = corner[i], corner[i + 1]
        for p, n in (((a, -1, 0), na), ((b, -1, 0), nb), ((b, 1, 0), nb), ((a, -1, 0), na), ((b, 1, 0), nb), ((a, 1, 0), na)):
            verts.append(tuple(float(x) for x in p))
            norms.append(tuple(float(x) for x in n))
    strip = Object(shape="triangles", vertices=tuple(verts), normals=tuple(norms),
                   material=Material(diffuse=(0.5, 0.4, 0.3, 1.0), specular=(0.3, 0.3, 0.3, 1.0), shininess=30.0,
                                     ambient=(0.1, 0.1, 0.1, 1.0)),
                   transform=(Transform("rotate", (-25, 1, 0, 0)), Transform("scale", (1.5, 1.5, 1.5))))
    return Scene(size=(96, 96), clear_color=(0, 0, 0, 1),
                 camera=Camera(look_at=LookAt((0.4, 0.6, 4.2), (0, 0, 0), (0, 1, 0)), perspective=Perspective(45, 1, 20)),
                 state=State(**{"lighting": True, "depth_test": True, **state}),
                 lights=(Light(id=0, position=(0.5, 0.6, 2.0, 1.0), diffuse=(0.8, 0.8, 0.8, 1.0)),), objects=(strip,))


def back_faces_scene(two_side=True) -> Scene:
    """An open cylinder seen from above at an angle: its inside shows back faces, a green back material."""
    tube = Object(shape="cylinder", args=(("radius", 0.7), ("height", 1.4), ("slices", 24), ("stacks", 2)),
                  material=GOLD, back_material=Material(diffuse=(0.1, 0.7, 0.3, 1.0), specular=(0.5, 0.5, 0.5, 1.0),
                                                        shininess=20.0),
                  transform=(Transform("rotate", (-70, 1, 0, 0)), Transform("translate", (0, 0, -0.7))))
    scene = teapot_scene((96, 96))
    return dc.replace(scene, objects=(tube,), state=dc.replace(scene.state, clip_planes=((0, -1, 0, 0.5),)),
                      light_model=dc.replace(scene.light_model, two_side=two_side))


EXTRA_SCENES = {
    "unnormalized": lambda: unnormalized_scene(),
    "unnormalized-normalize": lambda: unnormalized_scene(normalize=True),
    "unnormalized-rescale": lambda: unnormalized_scene(rescale_normal=True),
    "back-faces-two-sided": lambda: back_faces_scene(True),
    "back-faces-one-sided": lambda: back_faces_scene(False),
}


@pytest.mark.parametrize("name", list(EXTRA_SCENES))
def test_per_pixel_render_of_two_sided_and_unnormalized_scenes_is_the_equation_on_its_triangles(gl, name):
    r = per_pixel_against_drawn_truth(gl, EXTRA_SCENES[name]())
    assert r["pixels"] > 1000 and r["over1"] <= PER_PIXEL_SHARE, r


def mutated_sources(monkeypatch, old: str, new: str) -> None:
    """The renderer's fragment shader with ``old`` replaced by ``new`` (in memory; the file is untouched)."""
    from tutor.shaders import variants

    real = variants.sources.__wrapped__

    def sources(key):
        vs, fs = real(key)
        assert old in fs
        return vs, fs.replace(old, new)

    monkeypatch.setattr(variants, "sources", sources)


@pytest.mark.parametrize("old, new, names", [
    # (a) the interpolated normal used as it comes (shorter than unit inside each triangle)
    ("vec3 n = dot(v_n_eye, v_n_eye) > 0.0 ? normalize(v_n_eye) * v_n_len : v_n_eye;", "vec3 n = v_n_eye;",
     ("light", "unnormalized", "unnormalized-normalize")),
    # (b) the back face lit with the front's normal
    ("shade_face(1, -n, v_p_eye", "shade_face(1, n, v_p_eye", ("two-side", "back-faces-two-sided")),
])
def test_the_comparison_catches_a_broken_fragment_shader(gl, monkeypatch, old, new, names):
    mutated_sources(monkeypatch, old, new)
    for name in names:
        scene = EXTRA_SCENES[name]() if name in EXTRA_SCENES else load_scene(name)
        r = per_pixel_against_drawn_truth(gl, scene)
        assert r["over1"] > 20 * PER_PIXEL_SHARE, (name, r)


# --- tutor render --truth --------------------------------------------------------------------------------


def test_render_truth_writes_the_ground_truth(tmp_path):
    import os
    import subprocess
    import sys
    from pathlib import Path

    from PIL import Image

    root = Path(__file__).resolve().parent.parent
    out = tmp_path / "truth.png"
    env = {**os.environ, "PYTHONPATH": str(root)}
    r = subprocess.run([sys.executable, "-m", "tutor", "render", "hw5", "--truth", "--size", "60x50", "-o", str(out)],
                       cwd=root, capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith(f"{out}: 60 x 50, the ray-cast ground truth of hw5")
    assert np.array_equal(np.asarray(Image.open(out).convert("RGB")), ground_truth(load_scene("hw5"), (60, 50)).image)
    r = subprocess.run([sys.executable, "-m", "tutor", "render", "hw5", "--truth", "--view", "world", "-o", str(out)],
                       cwd=root, capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 1 and r.stderr == "tutor render: --truth draws the screen view only (the camera's), not --view world\n"


# --- tutor bench accuracy over the presets the truth could not draw before --------------------------------


def test_bench_accuracy_charts_hw5_and_the_obj_model(gl, tmp_path, capsys):
    import csv

    from PIL import Image

    from tutor.bench import accuracy

    rc = accuracy.run(["hw5", "lightposition"], (4, 8), 1, (48, 36), tmp_path / "a.csv",
                      tmp_path / "a.png", False, False)
    out, err = capsys.readouterr()
    assert rc == 0 and "tutor bench accuracy:" not in err, err
    rows = list(csv.DictReader(open(tmp_path / "a.csv")))
    per_scene = {name: [r for r in rows if r["scene"] == name] for name in ("hw5", "lightposition")}
    assert len(per_scene["hw5"]) == 6  # its sphere: 3 shadings at each of 2 levels
    assert len(per_scene["lightposition"]) == 3  # an OBJ model: nothing a level changes
    assert all(int(r["pixels"]) > 0 for r in rows)
    assert Image.open(tmp_path / "a.png").size[1] > 2 * 400  # a row of panels per scene


def test_bench_accuracy_all_presets_names_every_preset(monkeypatch):
    from tutor.bench import accuracy
    from tutor.scene import presets

    seen = {}
    monkeypatch.setattr(accuracy, "run", lambda names, *a, **k: seen.setdefault("names", names) and 0)
    accuracy.main(["--no-tunables", "--all-presets"])
    assert seen["names"] == presets.scene_names() and "hw5" in seen["names"] and "teapots" in seen["names"]


def test_truths_are_the_same_with_numpy_s_simd_kernels_off():
    """The teapot's and the OBJ model's truths, float64 colors bit for bit, with numpy's AVX2 / FMA / AVX-512
    kernels switched off in a second process (another CPU's code path): no number depends on the CPU."""
    import hashlib
    import os
    import subprocess
    import sys
    from pathlib import Path

    code = ("import hashlib; from tutor.scene import load_scene; from tutor.accuracy.groundtruth import ground_truth; "
            "print(' '.join(hashlib.sha1(ground_truth(load_scene(n), (64, 64)).color.tobytes()).hexdigest() "
            "for n in ('hw5', 'lightposition')))")
    root = Path(__file__).resolve().parent.parent
    env = {**os.environ, "PYTHONPATH": str(root),
           "NPY_DISABLE_CPU_FEATURES": "AVX512F AVX512CD AVX512_SKX AVX512_CLX AVX512_CNL AVX512_ICL AVX512_SPR AVX2 FMA3"}
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120, cwd=root)
    assert r.returncode == 0, r.stderr
    here = " ".join(hashlib.sha1(ground_truth(load_scene(n), (64, 64)).color.tobytes()).hexdigest()
                    for n in ("hw5", "lightposition"))
    assert r.stdout.split() == here.split()
