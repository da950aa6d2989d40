"""The world view as a teaching picture: Nate's glyphs, each where it belongs, sized in screen
pixels, each one toggleable; the side view by default and the scene's own [world_view]."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import _glyphs_reference as reference  # the glyphs' building before it was vectorized, frozen
from tutor.app.glyph_drag import light_world, project
from tutor.lighting import transforms
from tutor.render import world_camera
from tutor.render.glyphs import (ALL_GLYPHS, AXIS_PX, FAR_COLOR, GLYPHS, LABEL_PX, STAR_PX, PixelScale,
                                 WorldCamera, frustum_corners, glyph_geometry, glyph_inputs, glyph_scene)
from tutor.scene import Light, WorldView, dumps_scene, load_scene, parse_scene, presets, set_path

SIZE = (400, 300)


def _segments(scene, cam, size=SIZE, show=ALL_GLYPHS):
    pts, cols, *_ = glyph_geometry(scene, cam, size, show)
    return pts.reshape(-1, 2, 3).astype(np.float64), cols[::2].astype(np.float64)


def _has_segment(segs, a, b, tol=1e-4) -> bool:
    a, b = np.asarray(a, float), np.asarray(b, float)
    fwd = (np.abs(segs[:, 0] - a).max(axis=1) < tol) & (np.abs(segs[:, 1] - b).max(axis=1) < tol)
    back = (np.abs(segs[:, 0] - b).max(axis=1) < tol) & (np.abs(segs[:, 1] - a).max(axis=1) < tol)
    return bool((fwd | back).any())


def _pixel_length(cam, size, a, b) -> float:
    pa, pb = project(cam, size, a), project(cam, size, b)
    return math.dist(pa, pb)


def test_the_default_world_view_is_a_side_view_like_nates():
    scene = load_scene("lightposition")
    cam = world_camera(scene)
    assert (cam.yaw, cam.pitch) == (WorldView().yaw, WorldView().pitch) == (90.0, 0.0)
    # seen from +x: the eye (z = 2) is left of the origin, +y is up
    eye = project(cam, SIZE, (0.0, 0.0, 2.0))
    origin = project(cam, SIZE, (0.0, 0.0, 0.0))
    up = project(cam, SIZE, (0.0, 1.0, 0.0))
    assert eye[0] < origin[0] - 20 and abs(eye[1] - origin[1]) < 1e-6 and up[1] < origin[1]


def test_the_scene_file_sets_the_world_camera_and_it_round_trips():
    text = dumps_scene(load_scene("lightposition"))
    assert "world_view" not in text  # the default is not written
    scene = parse_scene(text + "\n[world_view]\nyaw = 30\npitch = 20\ndistance = 7\ncenter = [0, 0.5, 0]\n")
    cam = world_camera(scene)
    assert (cam.yaw, cam.pitch, cam.distance, cam.center) == (30.0, 20.0, 7.0, (0.0, 0.5, 0.0))
    assert parse_scene(dumps_scene(scene)) == scene
    with pytest.raises(Exception, match=r"world_view.pitch: 95 is outside -89..89"):
        parse_scene("[world_view]\npitch = 95\n")
    with pytest.raises(Exception, match=r"world_view.roll: unknown key"):
        parse_scene("[world_view]\nroll = 5\n")


def test_each_light_has_a_line_to_the_origin_in_its_diffuse_color():
    scene = load_scene("hw5")
    cam = world_camera(scene)
    segs, cols = _segments(scene, cam, show=frozenset({"light_lines"}))
    for i, L in enumerate(scene.lights):
        p, directional = light_world(scene, i)
        if directional:
            continue
        k = [j for j in range(len(segs)) if _has_segment(segs[j:j + 1], p, (0, 0, 0))]
        assert k, f"no line from GL_LIGHT{L.id} to the origin"
        want = np.clip(np.asarray(L.diffuse[:3]), 0, 1)
        if want.max() >= 0.25:
            assert np.allclose(cols[k[0], :3], want, atol=1e-6)


def test_glyphs_are_sized_in_screen_pixels_at_any_distance_and_view_size():
    scene = load_scene("lightposition")
    base = world_camera(scene)
    lengths = []
    for distance, size in ((base.distance, SIZE), (base.distance * 4, SIZE), (base.distance, (900, 700))):
        cam = dataclasses.replace(base, distance=distance)
        inv_view = np.linalg.inv(transforms.view_matrix(scene.camera))
        eye, ex = inv_view[:3, 3], inv_view[:3, 1]  # the eye frame's y: across the side view
        segs, _ = _segments(scene, cam, size, frozenset({"eye_axes"}))
        k = AXIS_PX * PixelScale(cam, size).at(eye)
        assert _has_segment(segs, eye, eye + k * ex)
        lengths.append(_pixel_length(cam, size, eye, eye + k * ex))
    assert lengths == pytest.approx([AXIS_PX] * 3, rel=0.05)


def test_a_positional_lights_star_is_star_px_on_screen():
    scene = load_scene("hw5")
    cam = world_camera(scene)
    i = next(i for i in range(len(scene.lights)) if not light_world(scene, i)[1])
    p, _ = light_world(scene, i)
    segs, _ = _segments(scene, cam, show=frozenset({"lights"}))
    r = STAR_PX * PixelScale(cam, SIZE).at(p)
    assert _has_segment(segs, p - r * np.array([0, 1, 0]), p + r * np.array([0, 1, 0]))
    assert _pixel_length(cam, SIZE, p, p + r * np.array([0, 1, 0])) == pytest.approx(STAR_PX, rel=0.05)


def test_labels_are_drawn_beside_what_they_name():
    scene = load_scene("lightposition")
    cam = world_camera(scene)
    labelled, _ = _segments(scene, cam, show=frozenset({"eye_vector"}))
    assert len(labelled) == 5 + 8  # the arrow (a line and a 4-stroke head) and the letter e (8 strokes)
    inv_view = np.linalg.inv(transforms.view_matrix(scene.camera))
    eye = inv_view[:3, 3]
    anchor = project(cam, SIZE, 0.85 * eye)
    letter = [project(cam, SIZE, q) for q in labelled[5:].reshape(-1, 3)]
    # the letter e sits just up and right of the eye vector, LABEL_PX high
    ys = [q[1] for q in letter]
    xs = [q[0] for q in letter]
    assert max(ys) - min(ys) == pytest.approx(0.7 * LABEL_PX, rel=0.05)
    assert min(xs) >= anchor[0] and max(ys) <= anchor[1]


def test_every_glyph_can_be_turned_off():
    scene = load_scene("spotlight")
    cam = world_camera(scene)
    everything = glyph_geometry(scene, cam, SIZE)
    for name in GLYPHS:
        without = glyph_geometry(scene, cam, SIZE, ALL_GLYPHS - {name})
        assert sum(len(a) for a in without) < sum(len(a) for a in everything), name
    assert all(len(a) == 0 for a in glyph_geometry(scene, cam, SIZE, frozenset()))


def test_the_world_view_picture_shows_each_glyph_where_it_should_be():
    from tutor.render.headless import Offscreen

    scene = load_scene("lightposition")
    framed = world_camera(scene)
    cam = dataclasses.replace(framed, distance=framed.distance * 2.5)  # back far enough to see the far plane
    off = Offscreen(*SIZE)
    try:
        img = off.render(scene, view="world", world_camera=cam).astype(int)
        inv_view = np.linalg.inv(transforms.view_matrix(scene.camera))
        corners = frustum_corners(scene)
        far_mid = np.mean([corners[(x, y, 1.0)] for x in (-1.0, 1.0) for y in (-1.0, 1.0)], axis=0)
        far = np.round(np.asarray(FAR_COLOR[:3]) * 255)
        on_far = 0
        for corner in ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)):
            for t in (0.2, 0.4, 0.6):  # points of the far plane, between its middle and its corners
                fx, fy = project(cam, SIZE, far_mid + t * (corners[(*corner, 1.0)] - far_mid))
                on_far += int(np.abs(img[int(fy), int(fx)] - far).max() <= 1)
        assert on_far >= 10  # (a line drawn over the plane may cover a point or two)
        eye = inv_view[:3, 3]
        k = AXIS_PX * PixelScale(cam, SIZE).at(eye)
        hits = 0
        for axis, channel in ((1, 1), (2, 2)):  # the eye frame's y (green) and z (blue) axes
            tip = eye + inv_view[:3, axis] * k * 0.5
            x, y = project(cam, SIZE, tip)
            patch = img[int(y) - 1:int(y) + 2, int(x) - 1:int(x) + 2]
            hits += int((patch[..., channel] > 200).any())
        assert hits == 2
        off_img = off.render(scene, view="world", world_camera=cam).astype(int)
        assert np.array_equal(off_img, img)
    finally:
        off.release()


def test_the_far_plane_is_seen_only_from_the_eyes_side():
    from tutor.render.headless import Offscreen

    scene = load_scene("lightposition")
    front = world_camera(scene)
    behind = dataclasses.replace(front, yaw=front.yaw + 160.0)  # looking from beyond the far plane
    off = Offscreen(*SIZE)
    try:
        far = np.round(np.asarray(FAR_COLOR[:3]) * 255)
        for cam, want in ((front, True), (behind, False)):
            img = off.render(scene, view="world", world_camera=cam).astype(int)
            found = bool((np.abs(img - far).max(axis=2) <= 1).sum() > 500)
            assert found == want
    finally:
        off.release()


def test_world_camera_is_a_dataclass_with_the_side_view_default():
    cam = WorldCamera((0.0, 0.0, 0.0), 1.0)
    assert (cam.yaw, cam.pitch) == (90.0, 0.0)


@pytest.mark.parametrize("name", ["lightposition", "hw5", "spotlight", "teapots", "two-side", "light"])
def test_the_glyphs_drawn_from_their_inputs_alone_are_the_scenes_glyphs(name):
    scene = load_scene(name)
    cam = world_camera(scene)
    whole = glyph_geometry(scene, cam, SIZE)
    reduced = glyph_geometry(glyph_scene(glyph_inputs(scene)), cam, SIZE)
    assert all(np.array_equal(a, b) for a, b in zip(whole, reduced))


def test_an_objects_size_is_a_glyph_input_as_it_moves_the_far_plane():
    from tutor.app.state import Edit, apply_edits
    from tutor.scene import Object

    # lightposition with a unit sphere in place of its soccer ball (an OBJ model, always unitized)
    scene = dataclasses.replace(load_scene("lightposition"), objects=(Object(shape="sphere", args=(("radius", 1.0),)),))
    big = apply_edits(scene, [Edit("objects[0].args", scene.objects[0].args, (("radius", 3.0), ("slices", 20), ("stacks", 16)))])
    assert glyph_inputs(big) != glyph_inputs(scene)
    inv_view = np.linalg.inv(transforms.view_matrix(scene.camera))
    depth = lambda s: -(np.linalg.inv(inv_view) @ np.append(frustum_corners(s)[(1.0, 1.0, 1.0)], 1.0))[2]  # noqa: E731
    assert depth(big) > depth(scene) + 1.5


# The glyphs against the frozen copy of their building before it was vectorized and cached
# (tests/_glyphs_reference.py): the same arrays, bit for bit.

SHOWS = (ALL_GLYPHS, frozenset(), *(frozenset({name}) for name in GLYPHS),
         frozenset({"lights", "spot_direction"}), frozenset({"eye_vector", "eye_axes", "world_axes"}),
         frozenset({"frustum", "near_plane", "far_plane"}), ALL_GLYPHS - {"frustum", "light_lines"})


def _assert_same_glyphs(new, old, what: str) -> None:
    assert len(new) == len(old) == 6, what
    for i, (a, b) in enumerate(zip(new, old)):
        assert (a.dtype, a.shape) == (b.dtype, b.shape), f"{what}: array {i} is {a.dtype} {a.shape}, not {b.shape}"
        assert np.array_equal(a, b) and a.tobytes() == b.tobytes(), f"{what}: array {i} differs"


def _world_cameras(scene):
    """The scene's world camera, orbited, nearer and farther."""
    base = reference.world_camera(scene)
    return (base, base.orbited(37.0, 25.0),
            dataclasses.replace(base, distance=base.distance * 3.3).orbited(-120.0, -70.0),
            dataclasses.replace(base, distance=base.distance * 0.4).orbited(200.0, 10.0))


def _assert_reference_glyphs(name, scene, sizes) -> None:
    assert repr(world_camera(scene)) == repr(reference.world_camera(scene)), name
    for cam in _world_cameras(scene):
        for size in sizes:
            for show in SHOWS:
                new, old = glyph_geometry(scene, cam, size, show), reference.glyph_geometry(scene, cam, size, show)
                _assert_same_glyphs(new, old, f"{name} {cam} {size} {sorted(show)}")


@pytest.mark.parametrize("name", presets.scene_names())
def test_the_glyphs_are_the_reference_glyphs_bit_for_bit(name):
    _assert_reference_glyphs(name, load_scene(name), ((350, 330), (64, 720)))


def test_the_glyphs_of_odd_lights_are_the_reference_glyphs():
    # lights at the edges of the glyphs' cases: colors to clip, a direction of no length, spot directions
    # along x and of no length, cutoffs at and near 90, lights given in eye space
    kinds = (
        dict(diffuse=(0.0, 0.0, 0.0, 1.0), position=(1.0, 2.0, 3.0, 1.0)),  # black: drawn gray
        dict(diffuse=(-0.0, 1.5, -0.2, 1.0), position=(0.0, 0.0, 0.0, 0.0)),
        dict(enabled=False, position=(-2.0, 1.0, 0.5, 2.0), spot_cutoff=30.0),
        dict(position=(0.5, 3.0, 1.0, 1.0), spot_direction=(1.0, 0.05, 0.0), spot_cutoff=89.5),
        dict(position=(0.5, -1.0, 2.0, 1.0), spot_direction=(0.0, 0.0, 0.0), spot_cutoff=45.0),
        dict(position=(1.0, 1.0, -4.0, 1.0), spot_direction=(-1.0, 0.0, 0.0), spot_cutoff=90.0),
        dict(frame="eye", position=(0.3, 0.2, -1.0, 1.0), spot_cutoff=0.5, diffuse=(0.2, 0.9, 2.0, 1.0)),
        dict(frame="eye", position=(0.0, 1.0, 1.0, 0.0), spot_cutoff=120.0),
    )
    lights = tuple(Light(id=i, **kw) for i, kw in enumerate(kinds))
    for name in ("lightposition", "teapots"):
        _assert_reference_glyphs(name, dataclasses.replace(load_scene(name), lights=lights), (SIZE,))


@pytest.mark.parametrize("name", ["hw5", "spotlight", "teapots", "lightposition"])
def test_the_glyphs_frame_after_frame_are_the_reference_glyphs(name):
    # as the renderer builds them, from glyph_inputs: a light dragged frame after frame, and now and then
    # something else changed (what the glyphs keep from the last frame must be dropped when it changes)
    scene = load_scene(name)
    cam = world_camera(scene)
    for k in range(16):
        scene = set_path(scene, "lights[0].position[0]", 1.0 + 0.25 * k)
        show = ALL_GLYPHS
        if k == 3:
            cam = cam.orbited(20.0, 5.0)
        elif k == 5 and scene.camera.look_at is not None:
            scene = set_path(scene, "camera.look_at.eye[1]", 0.7)
        elif k == 7:
            scene = dataclasses.replace(scene, size=(640, 480))
        elif k == 9:
            scene = dataclasses.replace(scene, objects=scene.objects[:-1])
        elif k == 11:
            show = frozenset({"eye_axes", "frustum"})
        elif k == 13:
            cam = dataclasses.replace(cam, distance=cam.distance * 2.0)
        new, old = glyph_scene(glyph_inputs(scene)), reference.glyph_scene(glyph_inputs(scene))
        assert new == old
        _assert_same_glyphs(glyph_geometry(new, cam, SIZE, show), reference.glyph_geometry(old, cam, SIZE, show),
                            f"{name} frame {k}")
