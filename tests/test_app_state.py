"""The app's edit/undo model, view spin and picking, without any window."""

from __future__ import annotations

import numpy as np
import pytest

from float32 import f32, f32s
from tutor.app.picking import breakdown, pick
from tutor.app.state import (NO_SPIN, WHOLE_SCENE, Document, Edit, EditRefused, History, apply_edits,
                             axis_angle, display_scene, spin_by, validate)
from tutor.lighting import shade
from tutor.scene import get_path, load_scene, set_path

SHINY = "objects[0].material.shininess"
PEWTER = f32(9.84615)  # the preset's shininess, as GL (and the loader) holds it


@pytest.fixture
def scene():
    return load_scene("lightmaterial")


def test_apply_and_refuse(scene):
    new = apply_edits(scene, [Edit(SHINY, PEWTER, 50.0)])
    assert get_path(new, SHINY) == 50.0 and get_path(scene, SHINY) == PEWTER
    with pytest.raises(EditRefused) as e:
        apply_edits(scene, [Edit(SHINY, PEWTER, 200.0)])
    assert any("shininess" in p for p in e.value.problems)
    with pytest.raises(EditRefused):
        apply_edits(scene, [Edit("lights[0].spot_cutoff", 180.0, 120.0)])
    with pytest.raises(EditRefused):
        apply_edits(scene, [Edit("lights[0].no_such_field", 0, 1)])


def test_document_refusal_keeps_old_value(scene):
    doc = Document(scene)
    assert not doc.apply([Edit(SHINY, PEWTER, -1.0)])
    assert doc.scene is scene and "shininess" in doc.error
    assert doc.apply([Edit(SHINY, PEWTER, 20.0)])
    assert doc.error == ""


def test_undo_redo(scene):
    doc = Document(scene)
    doc.apply([Edit(SHINY, PEWTER, 20.0)])
    doc.apply([Edit("lights[0].position[0]", -2.0, 1.0)])
    assert doc.undo() and get_path(doc.scene, "lights[0].position[0]") == -2.0
    assert doc.undo() and doc.scene is scene
    assert not doc.undo()
    assert doc.redo() and get_path(doc.scene, SHINY) == 20.0
    doc.apply([Edit(SHINY, 20.0, 30.0)])
    assert not doc.history.can_redo()  # a new edit drops the redo branch


def test_drag_coalesces_into_one_entry(scene):
    doc = Document(scene)
    for v in (10.0, 11.0, 12.0, 13.0):
        doc.apply([Edit(SHINY, get_path(doc.scene, SHINY), v)], key=SHINY)
    assert len(doc.history.undo_stack) == 1
    assert doc.history.undo_stack[0].edits == [Edit(SHINY, PEWTER, 13.0)]
    doc.history.seal()  # the mouse was released
    doc.apply([Edit(SHINY, 13.0, 14.0)], key=SHINY)
    assert len(doc.history.undo_stack) == 2
    doc.apply([Edit("lights[0].position[1]", 2.0, 3.0)], key="lights[0].position[1]")
    assert len(doc.history.undo_stack) == 3
    doc.undo(), doc.undo()
    assert get_path(doc.scene, SHINY) == 13.0
    doc.undo()
    assert doc.scene is scene


def test_whole_scene_edit_and_noop(scene):
    doc = Document(scene)
    other = load_scene("light")
    assert doc.apply([Edit(WHOLE_SCENE, scene, other)])
    assert doc.scene is other
    doc.undo()
    assert doc.scene is scene
    assert doc.apply([Edit(SHINY, PEWTER, PEWTER)]) and not doc.history.can_undo()


def test_history_limit():
    h = History(limit=3)
    s = load_scene("light")
    for i in range(10):
        h.push([Edit("x", i, i + 1)], s, s)
    assert len(h.undo_stack) == 3


def test_random_edits_soak_saves_and_reloads(scene, tmp_path):
    rng = np.random.default_rng(1)
    doc = Document(scene)
    fields = ["lights[0].position[0]", "lights[0].diffuse[1]", SHINY, "lights[0].spot_cutoff",
              "lights[0].linear_attenuation", "light_model.ambient[2]", "objects[0].material.specular[0]"]
    for _ in range(500):
        f = fields[rng.integers(len(fields))]
        doc.apply([Edit(f, get_path(doc.scene, f), float(rng.uniform(-10, 200)))], key=f if rng.random() < 0.5 else None)
    checked, problems = validate(doc.scene)
    assert not problems
    from tutor.scene import save_scene

    save_scene(doc.scene, tmp_path / "s.toml")
    assert load_scene(str(tmp_path / "s.toml")) == checked


def test_spin_accumulates_and_stays_a_rotation():
    from tutor.lighting import transforms

    s = NO_SPIN
    for _ in range(2000):
        s = spin_by(s, 3.0, -1.0)
    assert np.linalg.norm(s) == pytest.approx(1.0, abs=1e-12)
    # every drag turned about the same eye axis (dy, dx, 0) = (-1, 3, 0), by hypot(3, 1) / 2 degrees
    angle, axis = axis_angle(s)
    want = transforms.rotate(2000 * np.hypot(3.0, 1.0) * 0.5, -1.0, 3.0, 0.0)
    assert np.allclose(transforms.rotate(angle, *axis), want, atol=1e-9)
    assert 0.0 <= angle <= 180.0
    angle, axis = axis_angle(spin_by(NO_SPIN, 180.0, 0.0))  # 90 degrees about y
    assert angle == pytest.approx(90.0) and np.allclose(axis, (0, 1, 0))
    angle, axis = axis_angle(spin_by(NO_SPIN, 0.0, 90.0))  # a drag down: 45 degrees about x
    assert angle == pytest.approx(45.0) and np.allclose(axis, (1, 0, 0))
    # a later drag turns after the earlier one (about the eye's axes, not the turned object's)
    two = spin_by(spin_by(NO_SPIN, 180.0, 0.0), 0.0, 180.0)
    angle, axis = axis_angle(two)
    assert np.allclose(transforms.rotate(angle, *axis), transforms.rotate(90, 1, 0, 0) @ transforms.rotate(90, 0, 1, 0))
    assert axis_angle(NO_SPIN) == (0.0, (0.0, 0.0, 1.0))


def test_display_scene_leaves_the_document_alone(scene):
    spun = display_scene(scene, spin_by(NO_SPIN, 100.0, 0.0), 0.5)
    assert spun is not scene and scene == load_scene("lightmaterial")
    assert len(spun.objects[0].transform) == len(scene.objects[0].transform) + 3
    assert spun.camera.perspective.fovy == pytest.approx(30.0)
    assert display_scene(scene, NO_SPIN, 1.0) is scene


def test_pick_matches_shade(scene):
    p = pick(scene, (0.35, 0.4), (500, 500))
    assert p is not None and p.object_index == 0
    assert pick(scene, (0.5, 0.5), (500, 500)) is None  # the torus's hole
    assert pick(scene, (0.02, 0.02), (500, 500)) is None
    shading, terms, rows, total = breakdown(scene, p)
    ref = shade(scene, 0, np.array([p.position]), np.array([p.normal]))
    assert np.allclose(total, ref.front[0])
    parts = ref.front_terms.emission[0] + ref.front_terms.scene_ambient[0]
    for lt in ref.front_terms.lights:
        parts = parts + lt.ambient[0] + lt.diffuse[0] + lt.specular[0]
    assert np.allclose(np.clip(parts[:3], 0, 1), total[:3])
    # the picked point is on the torus: distance from the tube's center circle = tube radius
    x, y, z = p.position
    ring = np.hypot(x, y) - 0.75
    assert np.hypot(ring, z) == pytest.approx(0.25, abs=0.01)


def _two_spheres(near_first: bool):
    """lightmaterial's camera (eye (0, 0, 3) looking down -z, fovy 60) over a sphere of radius 1 at
    the origin and a sphere of radius 0.5 at (0.3, 0, 1), in front of it and overlapping it on screen."""
    import dataclasses

    from tutor.scene import Object, Transform

    s = load_scene("lightmaterial")
    spheres = [((0.3, 0.0, 1.0), 0.5), ((0.0, 0.0, 0.0), 1.0)]
    if not near_first:
        spheres.reverse()
    objects = tuple(Object("sphere", (("radius", r), ("slices", 64), ("stacks", 32)), (Transform("translate", c),))
                    for c, r in spheres)
    return dataclasses.replace(s, objects=objects), spheres


def _nearest_sphere(spheres, uv):
    """(index, world point) of the first sphere the eye ray under ``uv`` meets, worked out here
    analytically, and how far the ray passes inside each silhouette (to stay clear of the edges)."""
    t30 = np.tan(np.radians(30.0))
    d = np.array([(2 * uv[0] - 1) * t30, (1 - 2 * uv[1]) * t30, -1.0])
    d /= np.linalg.norm(d)
    eye = np.array([0.0, 0.0, 3.0])
    best, margins = None, []
    for i, (c, r) in enumerate(spheres):
        oc = eye - np.asarray(c)
        b = oc @ d
        disc = b * b - (oc @ oc - r * r)
        margins.append(disc)
        if disc > 0 and (best is None or -b - np.sqrt(disc) < best[1]):
            best = (i, -b - np.sqrt(disc))
    return (None, None, margins) if best is None else (best[0], eye + best[1] * d, margins)


@pytest.mark.parametrize("near_first", [True, False])
def test_pick_two_objects_takes_the_nearest(near_first):
    s, spheres = _two_spheres(near_first)
    near = 0 if near_first else 1
    overlapped = {0: 0, 1: 0}
    for u in np.linspace(0.1, 0.9, 25):
        for v in np.linspace(0.1, 0.9, 25):
            want, point, margins = _nearest_sphere(spheres, (u, v))
            if any(abs(m) < 0.02 for m in margins):
                continue  # near a silhouette, where the tessellated sphere and the exact one differ
            p = pick(s, (u, v), (500, 500))
            if want is None:
                assert p is None, (u, v)
                continue
            assert p is not None and p.object_index == want, (u, v, want, p)
            center = np.asarray(spheres[want][0])
            assert np.allclose(np.asarray(p.position) + center, point, atol=0.01), (u, v)
            if all(m > 0 for m in margins):
                overlapped[want] += 1
    # points where both spheres are under the cursor: the nearer one wins there, and only it
    assert overlapped[near] > 20 and overlapped[1 - near] == 0


def test_help_texts_cover_every_number():
    from tutor.app.help import help_text
    from tutor.codegen import snippet_spans
    from tutor.scene import presets

    for name in presets.scene_names():
        for span in snippet_spans(load_scene(name)):
            if span.field:
                what, default = help_text(span.field)
                assert what and default, span.field


# --- dragging a light's glyph in the world view (tutor.app.glyph_drag) -------------------------------

SIZE = (400, 300)


def _light_scene(position, frame="world"):
    import dataclasses

    s = load_scene("lightmaterial")
    L = dataclasses.replace(s.lights[0], position=tuple(float(v) for v in position), frame=frame)
    return dataclasses.replace(s, lights=(L,) + s.lights[1:])


def _world(scene, cam, grab_or_light):
    from tutor.app.glyph_drag import light_world

    return light_world(scene, grab_or_light)[0]


def test_world_camera_orbit_is_the_look_at_of_its_eye():
    from tutor.lighting import transforms
    from tutor.render import WorldCamera

    for yaw in np.linspace(-400.0, 400.0, 17):
        for pitch in np.linspace(-89.0, 89.0, 9):
            cam = WorldCamera((0.1, -0.2, 0.3), 2.5, float(yaw), float(pitch))
            eye = cam.eye()
            assert np.linalg.norm(eye - cam.center) == pytest.approx(2.5)
            y, p = np.radians(yaw), np.radians(pitch)  # yaw about +y from +z, pitch above the horizon
            assert np.allclose(eye - cam.center, 2.5 * np.array([np.sin(y) * np.cos(p), np.sin(p), np.cos(y) * np.cos(p)]))
            assert np.allclose(cam.view(), transforms.look_at(eye, cam.center, (0.0, 1.0, 0.0)), atol=1e-12)
    cam = WorldCamera((0.0, 0.0, 0.0), 1.0)
    assert cam.orbited(-10.0, 5.0) == WorldCamera((0.0, 0.0, 0.0), 1.0, cam.yaw - 10.0, cam.pitch + 5.0)
    assert cam.orbited(0.0, 500.0).pitch == 89.0 and cam.orbited(0.0, -500.0).pitch == -89.0


def test_project_and_mouse_ray_agree():
    from tutor.app.glyph_drag import mouse_ray, project
    from tutor.render import world_camera

    scene = load_scene("lightmaterial")
    cam = world_camera(scene)
    for p in ([0.0, 0.0, 0.0], [0.5, -0.3, 0.2], [-2.0, 2.0, 2.0]):
        xy = project(cam, SIZE, p)
        assert xy is not None and 0 <= xy[0] <= SIZE[0] and 0 <= xy[1] <= SIZE[1]
        o, d = mouse_ray(cam, SIZE, xy)
        v = np.asarray(p) - o
        assert np.linalg.norm(v - (v @ d) * d) < 1e-6  # the point is on the ray
    # pixel y grows downwards: a point above the center projects higher on screen
    assert project(cam, SIZE, [0.0, 1.0, 0.0])[1] < project(cam, SIZE, [0.0, 0.0, 0.0])[1]


@pytest.mark.parametrize("frame,w", [("world", 1.0), ("world", 2.0), ("eye", 1.0)])
def test_positional_light_hit_and_drag_in_the_camera_plane(frame, w):
    from tutor.app.glyph_drag import HIT_PIXELS, drag_light, hit_light, light_world, project
    from tutor.app.state import Edit
    from tutor.render import world_camera

    scene = _light_scene((-2.0 * w, 2.0 * w, 2.0 * w, w), frame)
    if frame == "eye":  # the same world point, given in eye coordinates
        from tutor.lighting import transforms

        view = transforms.view_matrix(scene.camera)
        scene = _light_scene(view @ np.array([-2.0, 2.0, 2.0, 1.0]), "eye")
    cam = world_camera(scene)
    p0, directional = light_world(scene, 0)
    assert not directional and np.allclose(p0, [-2.0, 2.0, 2.0])
    c = project(cam, SIZE, p0)
    assert hit_light(scene, cam, SIZE, (c[0] + 30, c[1])) is None  # too far: the drag orbits
    grab = hit_light(scene, cam, SIZE, (c[0] + 5, c[1] - 3))
    assert grab is not None and grab.light == 0 and not grab.directional and grab.path == "lights[0].position"
    # no motion: no change (the grab offset is kept, the light does not jump to the cursor)
    assert np.allclose(drag_light(scene, cam, SIZE, grab, (c[0] + 5, c[1] - 3)), scene.lights[0].position)
    new = drag_light(scene, cam, SIZE, grab, (c[0] + 45, c[1] + 20))
    assert new[3] == scene.lights[0].position[3]  # w kept
    moved = Document(scene)
    assert moved.apply([Edit("lights[0].position", scene.lights[0].position, new)])
    assert moved.scene.lights[0].position == f32s(*new)  # stored as GL holds it
    # the drag's own result, before that rounding, follows the cursor in the camera's plane
    p1, _ = light_world(set_path(scene, "lights[0].position", tuple(float(v) for v in new)), 0)
    assert np.allclose(project(cam, SIZE, p1), (c[0] + 40, c[1] + 23), atol=1e-6)  # follows the cursor
    fwd = np.asarray(cam.center) - cam.eye()
    assert abs((p1 - p0) @ fwd) < 1e-9 * np.linalg.norm(fwd) + 1e-9  # in the plane facing the camera
    assert HIT_PIXELS >= 8


def test_directional_light_ray_turns_about_the_origin():
    from tutor.app.glyph_drag import _sphere_point, drag_light, glyph_scale, hit_light, light_world, project
    from tutor.render import world_camera

    scene = _light_scene((1.0, 1.0, 1.0, 0.0))
    cam = world_camera(scene)
    d0, directional = light_world(scene, 0)
    assert directional
    s = glyph_scale(cam)
    mid = d0 * 0.95 * s  # halfway along the drawn ray (1.4 s .. 0.5 s)
    m = project(cam, SIZE, mid)
    grab = hit_light(scene, cam, SIZE, (m[0] + 3, m[1]))
    assert grab is not None and grab.directional and abs(grab.radius - 0.95 * s) < 0.05 * s
    target = (m[0] + 25, m[1] + 15)
    new = drag_light(scene, cam, SIZE, grab, target)
    assert new[3] == 0.0
    assert np.isclose(np.linalg.norm(new[:3]), np.linalg.norm(scene.lights[0].position[:3]))  # length kept
    d1 = np.asarray(new[:3]) / np.linalg.norm(new[:3])
    assert np.degrees(np.arccos(np.clip(d1 @ d0, -1, 1))) > 2.0
    # the grabbed point of the ray stays under the cursor
    assert np.allclose(project(cam, SIZE, d1 * grab.radius), target, atol=1e-6)
    # a cursor off the sphere still gives a direction (the sphere's outline)
    q = _sphere_point(cam, SIZE, (0.0, 0.0), grab.radius, True)
    assert np.isclose(np.linalg.norm(q), grab.radius)
    # an eye-frame directional light: the same world direction, given in eye coordinates
    from tutor.lighting import transforms

    view = transforms.view_matrix(scene.camera)
    eye_scene = _light_scene(np.append(view[:3, :3] @ np.array([1.0, 1.0, 1.0]), 0.0), "eye")
    g2 = hit_light(eye_scene, cam, SIZE, (m[0] + 3, m[1]))
    new2 = np.asarray(drag_light(eye_scene, cam, SIZE, g2, target))
    assert np.allclose(np.linalg.inv(view)[:3, :3] @ new2[:3], new[:3], atol=1e-9)


def test_hit_prefers_the_nearest_glyph_and_none_without_lights():
    import dataclasses

    from tutor.app.glyph_drag import hit_light, light_world, project
    from tutor.render import world_camera

    scene = _light_scene((-2.0, 2.0, 2.0, 1.0))
    L1 = dataclasses.replace(scene.lights[0], id=1, position=(-1.9, 2.0, 2.0, 1.0))
    two = dataclasses.replace(scene, lights=scene.lights + (L1,))
    cam = world_camera(two)
    c1 = project(cam, SIZE, light_world(two, 1)[0])
    assert hit_light(two, cam, SIZE, c1).light == 1
    assert hit_light(dataclasses.replace(scene, lights=()), cam, SIZE, c1) is None


def test_structure_key_ignores_values_not_objects():
    import dataclasses

    from tutor.app.state import structure_key
    from tutor.scene import Object

    scene = load_scene("lightmaterial")
    k = structure_key(scene)
    assert structure_key(apply_edits(scene, [Edit(SHINY, PEWTER, 30.0)])) == k
    assert structure_key(apply_edits(scene, [Edit("objects[0].rings", 28, 40)])) == k
    more = dataclasses.replace(scene, objects=scene.objects + (Object(shape="cube"),))
    assert structure_key(more) != k


# --- the speed/accuracy sweep, one setting a step (tutor.app.measure), on a headless context --------------


def test_accuracy_sweep_steps_one_row_at_a_time():
    from tutor.app.measure import AccuracySweep
    from tutor.app.state import AccuracyState

    st = AccuracyState()
    sweep = AccuracySweep(load_scene("light"), st, None, size=(80, 60), levels=(4, 8), frames=2)
    assert st.running and st.total == 7
    steps = 0
    while sweep.step():
        steps += 1
        assert len(st.rows) == steps and 0 < st.fraction <= 1
    assert not st.running and st.error == "" and len(st.rows) == 6
    assert {r["method"] for r in st.rows} == {"flat", "smooth", "per-pixel"}
    cur = st.current
    assert cur is not None and cur["label"] == "current" and cur["method"] == "smooth" and cur["level"] == 20
    assert cur["ms"] > 0 and cur["mean"] >= 0 and st.fraction == 1.0


def test_accuracy_sweep_says_why_it_cannot_measure(monkeypatch):
    from tutor.app.measure import AccuracySweep
    from tutor.app.state import AccuracyState

    st = AccuracyState()
    AccuracySweep(load_scene("smooth"), st, None, size=(80, 60), levels=(4,), frames=1)
    assert not st.running and "no sphere" in st.error and not st.rows
    # a shape the ray-cast ground truth would not know (none is left; the obj model, taken out): the sweep
    # says so (the CLI's sentence) and stops
    from tutor.accuracy import groundtruth
    from tutor.accuracy.groundtruth import cannot_trace

    monkeypatch.setattr(groundtruth, "TRACED_SHAPES", tuple(s for s in groundtruth.TRACED_SHAPES if s != "obj"))
    st = AccuracyState()
    scene = load_scene("lightposition")
    sweep = AccuracySweep(scene, st, None, size=(80, 60), levels=(4,), frames=1)
    assert not st.running and not sweep.step() and not st.rows
    assert st.error == f"cannot measure this scene: {cannot_trace(scene)}" and '"obj"' in st.error


@pytest.mark.parametrize("bad", ["lights[0]..", "lights[0].", ".lights", "lights..diffuse", "lights[0]diffuse",
                                 "lights[x]", "", "lights[0].diffuse[2]."])
def test_malformed_field_paths_are_refused(bad):
    from tutor.scene import set_path

    scene = load_scene("light")
    with pytest.raises(KeyError, match="bad field path"):
        get_path(scene, bad)
    with pytest.raises(KeyError, match="bad field path"):
        set_path(scene, bad, 1.0)


def test_well_formed_paths_still_read():
    scene = load_scene("hw5")
    assert get_path(scene, "lights[0].diffuse[2]") == scene.lights[0].diffuse[2]
    assert get_path(scene, "materials.wood.diffuse") == scene.material_dict["wood"].diffuse
    assert get_path(scene, "objects[6].slices") == scene.objects[6].arg("slices")


def test_an_added_light_lights_the_object_as_spot_and_the_code_shows_why():
    """A light added in the editors starts white (as GL_LIGHT0), so turning it into a spot
    pointed at the object visibly lights it; with GL's black defaults it would add nothing."""
    import dataclasses

    from tutor.app.state import new_light
    from tutor.codegen import program_text
    from tutor.scene import Light

    base = load_scene("light")
    base = dataclasses.replace(base, lights=(), light_model=dataclasses.replace(base.light_model, ambient=(0, 0, 0, 1)))
    point, normal = np.array([[0.0, 0.0, 1.0]]), np.array([[0.0, 0.0, 1.0]])
    spot = dict(position=(0.0, 0.0, 3.0, 1.0), spot_direction=(0.0, 0.0, -1.0), spot_cutoff=30.0)
    for light, lit in ((new_light(1), True), (Light(id=1, enabled=True), False)):
        scene = dataclasses.replace(base, lights=(dataclasses.replace(light, **spot),))
        color = shade(scene, 0, point, normal).front[0][:3]
        assert bool(color.max() > 0.3) == lit, (light, color)
    added = new_light(1)
    assert added.enabled and added.diffuse == added.specular == (1.0, 1.0, 1.0, 1.0)
    assert added.ambient == Light(id=1).ambient and added.position == Light(id=1).position
    code = program_text(dataclasses.replace(base, lights=(added,)))
    assert "glLightfv(GL_LIGHT1, GL_DIFFUSE," in code and "glLightfv(GL_LIGHT1, GL_SPECULAR," in code
