"""Where flat, Gouraud and per-pixel shading fail: each case measured against the ray-cast truth.

One test (or two) per documented case, each on its preset ``presets/scenes/fails-*.toml``
(the preset shows it in the app; its notes say what to drag).  The numbers asserted are
measured behavior, with margins; no test asserts a time.
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np
import pytest

from tutor.accuracy.groundtruth import ground_truth
from tutor.lighting import shade
from tutor.scene import load_scene
from tutor.accuracy.tessellation import measure, with_level, with_shading

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")  # a NaN or an overflow fails the test


@pytest.fixture(scope="module")
def offscreens():
    from tutor.render.headless import NoGLError, Offscreen

    made = {}

    def get(w, h):
        if (w, h) not in made:
            try:
                made[(w, h)] = Offscreen(w, h)
            except NoGLError as e:
                pytest.skip(str(e))
        return made[(w, h)]

    yield get
    for off in made.values():
        off.release()


def preset(name):
    return load_scene(f"fails-{name}")


def diff(a, b):
    return np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2)


def state(scene, **kw):
    return dc.replace(scene, state=dc.replace(scene.state, **kw))


def test_presets_have_title_and_notes():
    from tutor.scene import presets

    names = [n for n in presets.scene_names() if n.startswith("fails-")]
    assert len(names) >= 10
    for n in names:
        s = load_scene(n)
        assert s.title and len(s.notes) > 80, n


# --- Gouraud misses a highlight smaller than a triangle ---------------------------------


def test_gouraud_misses_a_highlight_smaller_than_a_triangle(offscreens):
    s = preset("highlight")
    off = offscreens(*s.size)
    truth = ground_truth(s)
    region = truth.image[..., 1] > 150  # the highlight (the material's green is 0.1: only specular is that bright)
    assert 20 < region.sum() < 2000
    gouraud = off.render(s)
    assert diff(gouraud, truth.image)[region].max() > 100  # the highlight is missing
    assert gouraud[..., 1].max() < 60  # no pixel of the Gouraud sphere is anywhere near white
    coarse_pp = off.render(with_shading(s, "per-pixel"))
    assert coarse_pp[..., 1].max() > 200  # per-pixel on the same 8 x 6 mesh shows it (displaced)
    fine_pp = off.render(with_shading(with_level(s, 64), "per-pixel"))
    assert diff(fine_pp, truth.image)[region & ~truth.edge].max() <= 3  # and on a fine mesh recovers it


# --- a narrow spot between vertices lights nothing --------------------------------------


def test_narrow_spot_between_vertices_lights_nothing(offscreens):
    s = preset("spot")
    off = offscreens(*s.size)
    lit = off.render(s)
    dark = off.render(dc.replace(s, lights=tuple(dc.replace(L, enabled=False) for L in s.lights)))
    assert np.array_equal(lit, dark)  # Gouraud: exactly as if the spot were off
    truth = ground_truth(s)
    assert (diff(truth.image, dark) > 100).sum() > 500  # the truth has a pool of light
    e = measure(off, truth, with_shading(s, "per-pixel"))
    assert e["max_interior"] <= 2  # per-pixel shading recovers it


# --- flat shading shows facets ----------------------------------------------------------


def test_flat_shading_facets(offscreens):
    s = preset("facets")
    off = offscreens(*s.size)
    truth = ground_truth(s)
    flat = off.render(s)
    obj = truth.covered & ~truth.edge
    colors = np.unique(flat[obj].reshape(-1, 3), axis=0)
    assert len(colors) <= 16 * 8 * 2  # one color per triangle at most
    ef = measure(off, truth, s)
    eg = measure(off, truth, with_shading(s, "smooth"))
    ep = measure(off, truth, with_shading(s, "per-pixel"))
    assert ef["max_interior"] > 30
    assert eg["mean_interior"] < ef["mean_interior"] / 3
    assert ep["mean_interior"] < eg["mean_interior"]


# --- unnormalized normals under a scale (GL_NORMALIZE) ----------------------------------


def test_unnormalized_normals_under_a_scale(offscreens):
    s = preset("normalize")
    off = offscreens(*s.size)
    meant = ground_truth(state(s, normalize=True))  # what the student meant: unit normals
    wrong = measure(off, meant, s)
    assert wrong["mean_interior"] > 20 and wrong["over2_interior"] > 0.5
    assert np.all(np.isfinite(ground_truth(s).color))
    for fix in (dict(normalize=True), dict(rescale_normal=True)):
        e = measure(off, meant, with_shading(state(s, **fix), "per-pixel"))
        assert e["max_interior"] <= 3, fix
    # the eye-space normals are 2 long without the fix
    sh = shade(s, 0, np.array([[0.0, 0.0, 2.0]]), np.array([[0.0, 0.0, 1.0]]))
    assert np.linalg.norm(sh.n_eye) == pytest.approx(2.0)


# --- shininess going to 0 (0^0 = 1) -----------------------------------------------------


def _sphere_points(n=4000, seed=1):
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(n, 3))
    v /= np.linalg.norm(v, axis=1)[:, None]
    return v


def test_shininess_zero_is_the_limit_of_small_shininess(offscreens):
    s = preset("shininess0")
    p = _sphere_points()
    def with_shininess(x):
        mat = dc.replace(s.objects[0].material, shininess=x)
        return dc.replace(s, objects=(dc.replace(s.objects[0], material=mat),))
    c0 = shade(with_shininess(0.0), 0, p, p)
    c_small = shade(with_shininess(1e-3), 0, p, p)
    assert np.all(np.isfinite(c0.front)) and np.all(np.isfinite(c_small.front))
    terms = c0.front_terms.lights[0]
    lit = terms.n_dot_l > 0
    assert np.all(terms.specular_factor[lit] == 1.0) and np.all(terms.specular_factor[~lit] == 0.0)
    # 0^0 = 1: the limit from above wherever n.H > 0
    pos = c_small.front_terms.lights[0].n_dot_h > 0.01
    assert np.abs(c0.front - c_small.front)[pos].max() <= 2 / 255
    off = offscreens(*s.size)
    e = measure(off, ground_truth(s), with_shading(with_level(s, 64), "per-pixel"))
    assert e["over2_interior"] < 0.005  # only the hard edge at the terminator


# --- spot cutoff 90 and 180 -------------------------------------------------------------


def test_cutoff_180_is_no_spot_exactly(offscreens):
    s = preset("cutoff")
    off = offscreens(*s.size)
    spot180 = dc.replace(s, lights=(dc.replace(s.lights[0], spot_cutoff=180.0),))
    plain = dc.replace(s, lights=(dc.replace(s.lights[0], spot_cutoff=180.0, spot_direction=(0.0, 0.0, -1.0)),))
    for method in ("smooth", "per-pixel"):
        assert np.array_equal(off.render(with_shading(spot180, method)), off.render(with_shading(plain, method)))
    assert np.array_equal(ground_truth(spot180).image, ground_truth(plain).image)


def test_cutoff_90_is_a_half_space(offscreens):
    s = preset("cutoff")
    off = offscreens(*s.size)
    truth = ground_truth(s)
    x = truth.point_eye[..., 0]  # eye x is world x here (the camera only tilts about x)
    floor = truth.covered & ~truth.edge
    ambient_only = np.round(255 * (0.5 * 0.1)).astype(int)
    behind = floor & (x < -0.02)
    ahead = floor & (x > 0.02)
    assert np.all(truth.image[behind] == ambient_only)
    assert np.all(truth.image[ahead].min(axis=1) > ambient_only)
    e = measure(off, truth, s)  # the preset draws per pixel
    assert e["max_interior"] <= 2
    # Gouraud: the floor's vertices at x = -2 get nothing, at x = 2 full light, so the edge is smeared
    g = measure(off, truth, with_shading(s, "smooth"))
    assert g["max_interior"] > 30


# --- grazing light: n.L near 0 ----------------------------------------------------------


def test_grazing_light_is_continuous_in_diffuse_and_steps_by_cos45_to_the_s_in_specular():
    s = preset("grazing")
    a = np.radians(90.0) + np.array([-1e-9, -1e-7, 0.0, 1e-7, 1e-9])
    n = np.stack([np.cos(a), np.zeros_like(a), np.sin(a)], axis=1)  # n.L = cos a crosses 0; n = V at a = 90
    n[2] = (0.0, 0.0, 1.0)  # n.L = 0 exactly
    sh = shade(s, 0, n, n)
    t = sh.front_terms.lights[0]
    assert np.all(np.isfinite(sh.front))
    diffuse = t.diffuse[:, :3]
    assert np.abs(np.diff(diffuse, axis=0)).max() < 1e-6  # continuous
    spec = t.specular[:, 0]
    step = spec[0] - spec[-1]
    assert step == pytest.approx(math.cos(math.radians(45)) ** 2 * 0.8, rel=1e-6)  # shininess 2: a visible step
    assert spec[2] == 0.0  # n.L = 0 exactly: not lit (GL: only where n.L > 0), no NaN
    shiny = dc.replace(s, objects=(dc.replace(s.objects[0], material=dc.replace(s.objects[0].material, shininess=30.0)),))
    t30 = shade(shiny, 0, n, n).front_terms.lights[0]
    assert t30.specular[0, 0] - t30.specular[-1, 0] < 1 / 255  # shininess 30: no visible step


# --- a positional light at a vertex (d -> 0) --------------------------------------------


def test_light_at_a_vertex_stays_finite(offscreens):
    s = preset("light-at-vertex")
    p = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 1.0 - 1e-12], [0.3, 0.0, math.sqrt(1 - 0.09)]])
    sh = shade(s, 0, p, p / np.linalg.norm(p, axis=1)[:, None])
    assert np.all(np.isfinite(sh.front)) and np.all((sh.front >= 0) & (sh.front <= 1))
    assert np.all(sh.front[0, :3] == 1.0)  # att capped at 1e12: the vertex saturates
    truth = ground_truth(s)
    assert np.all(np.isfinite(truth.color))
    # on the exact sphere a light on its surface lights no other point (n.L = p.q - 1 <= 0)
    assert truth.image[truth.covered].max() <= round(255 * 0.7 * 0.1) + 1
    off = offscreens(*s.size)
    gouraud = off.render(s)
    assert gouraud[truth.covered].max() > 200  # Gouraud smears the one saturated vertex over its fan
    # moving the light off the vertex by 1e-9 changes nothing away from it
    moved = dc.replace(s, lights=(dc.replace(s.lights[0], position=(0.0, 0.0, 1.0 + 1e-9, 1.0)),))
    q = _sphere_points(500)
    q = q[q[:, 2] < 0.9]
    assert np.abs(shade(moved, 0, q, q).front - shade(s, 0, q, q).front).max() < 1e-6


# --- shininess 128: a highlight under one pixel -----------------------------------------


def test_highlight_under_one_pixel(offscreens):
    s = preset("tiny-highlight")
    off = offscreens(*s.size)
    truth = ground_truth(s)
    peak = truth.image[..., 1].max()
    assert peak > 130
    fine_pp = off.render(with_shading(with_level(s, 128), "per-pixel"))
    assert abs(int(fine_pp[..., 1].max()) - int(peak)) <= 3  # per-pixel samples the same pixel centers
    gouraud = off.render(with_shading(s, "smooth"))
    assert peak - int(gouraud[..., 1].max()) > 80  # Gouraud at 16 slices loses it (measured 163 vs 55)
    from tutor.scene import Transform

    peaks = []
    for dx in np.linspace(0.0, 0.0047, 9):  # sub-pixel shifts (a pixel is about 0.0047 units here)
        moved = dc.replace(s, objects=(dc.replace(s.objects[0], transform=(Transform("translate", (dx, 0.0, 0.0)),)),))
        peaks.append(int(ground_truth(moved).image[..., 1].max()))
    assert max(peaks) - min(peaks) > 50  # aliasing: even the truth's peak pixel jumps


# --- the poles of the sphere and the tip of the cone ------------------------------------


def test_sphere_pole_and_cone_tip(offscreens):
    s = preset("poles")
    off = offscreens(*s.size)
    truth = ground_truth(s)
    assert np.all(np.isfinite(truth.color))
    sphere = (truth.object_id == 0) & ~truth.edge
    pole = sphere & (truth.image[..., 1] > 120)  # the highlight around the pole
    assert pole.sum() > 20
    g = off.render(s)
    assert diff(g, truth.image)[pole].max() > 40  # the 12-pointed star
    pp = off.render(with_shading(with_level(s, 64), "per-pixel"))
    assert diff(pp, truth.image)[pole].max() <= 3
    # the cone's apex: the normal is undefined at one point; nothing there is NaN
    cone = s.objects[1]
    h = cone.arg("height")
    apex = np.array([[0.0, 0.0, h]])
    from tutor.accuracy.groundtruth import _cone
    o = np.array([[0.0, 0.0, h + 1.0]])
    d = np.array([[0.0, 0.0, -1.0]])
    hits = _cone(o, d, cone.arg("base"), h)
    t = min(hit[0][0] for hit in hits)
    assert t == pytest.approx(1.0)
    normals = [hit[1][0] for hit in hits]
    assert all(np.all(np.isfinite(nrm)) for nrm in normals)
    assert np.all(np.isfinite(shade(s, 1, apex, normals[0][None, :]).front))
    cone_px = (truth.object_id == 1) & ~truth.edge
    e = diff(off.render(with_shading(with_level(s, 128), "per-pixel")), truth.image)[cone_px]
    assert (e > 2).mean() < 0.01
