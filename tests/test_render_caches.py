"""The renderer's caches are keyed by what the cached function reads, never by a
hand-kept copy of it: the per-object folding (object_uniforms reads one
ObjectInputs record, the key), the glyphs (drawn from glyph_inputs alone), and
a drag refolds only the objects whose inputs changed."""

from __future__ import annotations

import numpy as np
import pytest

from tutor.render import glyphs
from tutor.render import renderer as renderer_module
from tutor.render.headless import Offscreen
from tutor.scene import LookAt, load_scene, presets, set_path


@pytest.fixture(scope="module")
def off():
    o = Offscreen(64, 64)
    yield o
    o.release()


def test_a_drag_refolds_only_the_objects_whose_inputs_changed(off, monkeypatch):
    folded = []
    real = renderer_module.object_uniforms
    monkeypatch.setattr(renderer_module, "object_uniforms", lambda inputs: folded.append(inputs) or real(inputs))
    scene = load_scene("teapots")
    n = len(scene.objects)
    off.render(scene)
    for k in range(3):  # the light's position is read by scene_uniforms, by no object
        folded.clear()
        scene = set_path(scene, "lights[0].position[0]", 0.5 * k - 1.0)
        off.render(scene)
        assert folded == []
    folded.clear()
    scene = set_path(scene, "objects[5].color", (0.5, 0.5, 0.5, 1.0))
    off.render(scene)
    assert len(folded) == 1
    folded.clear()
    scene = set_path(scene, "lights[0].diffuse", (0.5, 0.6, 0.7, 1.0))  # read by every object's products
    off.render(scene)
    assert len(folded) == n
    folded.clear()
    scene = set_path(scene, "camera.ortho", (0.0, 16.0, 0.0, 16.0, -11.0, 10.0))  # the projection: the mvp only
    off.render(scene)
    assert folded == []
    scene = set_path(scene, "camera.look_at", LookAt(eye=(0.0, 0.0, 1.0), center=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0)))
    off.render(scene)
    assert len(folded) == n  # the viewing transform is in every modelview


@pytest.mark.parametrize("name", presets.scene_names())
def test_the_glyphs_are_drawn_from_their_key_alone(name):
    """glyph_geometry of the reduced scene the renderer hands it equals glyph_geometry of
    the whole scene: nothing it reads is missing from the key."""
    scene = load_scene(name)
    cam = glyphs.world_camera(scene)
    whole = glyphs.glyph_geometry(scene, cam, (400, 300))
    reduced = glyphs.glyph_geometry(glyphs.glyph_scene(glyphs.glyph_inputs(scene)), cam, (400, 300))
    for a, b in zip(whole, reduced):
        assert np.array_equal(a, b)


def test_the_world_view_redraws_glyphs_only_when_their_inputs_change(off, monkeypatch):
    drawn = []
    real = glyphs.glyph_geometry
    monkeypatch.setattr(glyphs, "glyph_geometry", lambda scene, *a, **k: drawn.append(a) or real(scene, *a, **k))
    scene = load_scene("lightposition")
    cam = glyphs.world_camera(scene)
    off.render(scene, view="world", world_camera=cam)
    drawn.clear()
    scene = set_path(scene, "light_model.ambient", (0.3, 0.3, 0.3, 1.0))  # lights the objects, not the glyphs
    off.render(scene, view="world", world_camera=cam)
    assert drawn == []
    scene = set_path(scene, "lights[0].position[0]", 0.25)
    off.render(scene, view="world", world_camera=cam)
    assert len(drawn) == 1
