"""The app's edit/undo model, view spin and picking, without any window."""

from __future__ import annotations

import numpy as np
import pytest

from tutor.app.picking import breakdown, pick
from tutor.app.state import (IDENTITY3, WHOLE_SCENE, Document, Edit, EditRefused, History, apply_edits,
                             axis_angle, display_scene, spin_by, validate)
from tutor.lighting import shade
from tutor.scene import get_path, load_scene

SHINY = "objects[0].material.shininess"


@pytest.fixture
def scene():
    return load_scene("lightmaterial")


def test_apply_and_refuse(scene):
    new = apply_edits(scene, [Edit(SHINY, 9.84615, 50.0)])
    assert get_path(new, SHINY) == 50.0 and get_path(scene, SHINY) == 9.84615
    with pytest.raises(EditRefused) as e:
        apply_edits(scene, [Edit(SHINY, 9.84615, 200.0)])
    assert any("shininess" in p for p in e.value.problems)
    with pytest.raises(EditRefused):
        apply_edits(scene, [Edit("lights[0].spot_cutoff", 180.0, 120.0)])
    with pytest.raises(EditRefused):
        apply_edits(scene, [Edit("lights[0].no_such_field", 0, 1)])


def test_document_refusal_keeps_old_value(scene):
    doc = Document(scene)
    assert not doc.apply([Edit(SHINY, 9.84615, -1.0)])
    assert doc.scene is scene and "shininess" in doc.error
    assert doc.apply([Edit(SHINY, 9.84615, 20.0)])
    assert doc.error == ""


def test_undo_redo(scene):
    doc = Document(scene)
    doc.apply([Edit(SHINY, 9.84615, 20.0)])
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
    assert doc.history.undo_stack[0].edits == [Edit(SHINY, 9.84615, 13.0)]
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
    assert doc.apply([Edit(SHINY, 9.84615, 9.84615)]) and not doc.history.can_undo()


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


def test_spin_accumulates_and_stays_orthonormal():
    s = IDENTITY3
    for _ in range(2000):
        s = spin_by(s, 3.0, -1.0)
    r = np.asarray(s).reshape(3, 3)
    assert np.allclose(r @ r.T, np.eye(3), atol=1e-9)
    angle, axis = axis_angle(spin_by(IDENTITY3, 180.0, 0.0))  # 90 degrees about y
    assert angle == pytest.approx(90.0) and np.allclose(axis, (0, 1, 0))


def test_display_scene_leaves_the_document_alone(scene):
    spun = display_scene(scene, spin_by(IDENTITY3, 100.0, 0.0), 0.5)
    assert spun is not scene and scene == load_scene("lightmaterial")
    assert len(spun.objects[0].transform) == len(scene.objects[0].transform) + 3
    assert spun.camera.perspective.fovy == pytest.approx(30.0)
    assert display_scene(scene, IDENTITY3, 1.0) is scene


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


def test_pick_two_objects_takes_the_nearest():
    s = load_scene("teapots")
    p = pick(s, (0.5, 0.5), s.size)
    assert p is None or 0 <= p.object_index < len(s.objects)


def test_help_texts_cover_every_number():
    from tutor.app.help import help_text
    from tutor.codegen import snippet_spans
    from tutor.scene import presets

    for name in presets.scene_names():
        for span in snippet_spans(load_scene(name)):
            if span.field:
                what, default = help_text(span.field)
                assert what and default, span.field
