"""Nate's gesture on a code number: the axis that moves first wins, up raises, the field's
description decides the speed, the stops and the steps (tutor.scene.fields.Drag)."""

from __future__ import annotations

import pytest

from tutor.app.gesture import AXIS_PIXELS, FINE, NumberDrag
from tutor.app.help import drag_rule
from tutor.scene import fields
from tutor.scene.model import Light, Material, Perspective

CUTOFF = fields.info(Light, "spot_cutoff")
SHININESS = fields.info(Material, "shininess")


def _drag(path: str, value: float, moves, fine: bool = False) -> tuple[float, NumberDrag]:
    g = NumberDrag(path, drag_rule(path), value)
    out = value
    for dx, dy in moves:
        out = g.move(dx, dy, fine)
    return out, g


def test_a_vertical_drag_up_raises_and_down_lowers():
    speed = SHININESS.speed
    up, g = _drag("objects[0].material.shininess", 10.0, [(0, -1)] * 40)
    assert g.axis == 1
    assert up == pytest.approx(10.0 + 40 * speed)
    down, _ = _drag("objects[0].material.shininess", 10.0, [(0, 1)] * 20)
    assert down == pytest.approx(10.0 - 20 * speed)


def test_the_axis_that_moves_first_wins():
    # sideways first: the later vertical movement is ignored
    v, g = _drag("objects[0].material.shininess", 10.0, [(4, 0)] + [(0, -5)] * 10)
    assert g.axis == 0 and v == pytest.approx(10.0 + 4 * SHININESS.speed)
    # up first: later sideways movement is ignored
    v, g = _drag("objects[0].material.shininess", 10.0, [(0, -4)] + [(7, 0)] * 10)
    assert g.axis == 1 and v == pytest.approx(10.0 + 4 * SHININESS.speed)


def test_nothing_moves_until_the_mouse_has_moved_past_the_threshold():
    small = AXIS_PIXELS / 2
    v, g = _drag("objects[0].material.shininess", 10.0, [(small, 0)])
    assert v == 10.0 and g.axis is None
    v, g = g.move(small, 0), g
    assert v == pytest.approx(10.0 + 2 * small * SHININESS.speed)  # the pixels before the threshold count


def test_shift_drags_finely():
    coarse, _ = _drag("objects[0].material.shininess", 10.0, [(0, -10)])
    fine, _ = _drag("objects[0].material.shininess", 10.0, [(0, -10)], fine=True)
    assert fine - 10.0 == pytest.approx((coarse - 10.0) * FINE)


def test_a_drag_clamps_to_the_gl_range_and_comes_back_at_once():
    v, g = _drag("objects[0].material.shininess", 120.0, [(0, -100)])
    assert v == SHININESS.range.hi
    assert g.move(0, 4) == pytest.approx(SHININESS.range.hi - 4 * SHININESS.speed)  # no dead travel past the stop
    v, _ = _drag("objects[0].material.shininess", 3.0, [(0, 100)])
    assert v == SHININESS.range.lo


def test_an_open_bound_stops_the_drag_inside():
    fovy = fields.info(Perspective, "fovy")
    v, _ = _drag("camera.perspective.fovy", 179.9, [(0, -50)])
    assert fovy.range.contains(v) and v == 179.9


def test_cutoff_steps_from_90_to_180_and_back():
    path = "lights[0].spot_cutoff"
    v, g = _drag(path, 180.0, [(0, 4)])
    assert v == 90.0  # down from 180 lands on 90
    assert g.move(0, 4) == pytest.approx(90.0 - 4 * CUTOFF.speed)
    v, g = _drag(path, 89.0, [(0, -20)])
    assert v == 90.0  # up from below stops on 90 first...
    assert g.move(0, -4) == 180.0  # ...one step more is 180
    assert g.move(0, -40) == 180.0
    assert g.move(0, 4) == 90.0
    assert all(CUTOFF.range.contains(x) for x in (_drag(path, 45.0, [(0, d)])[0] for d in range(-400, 400, 7)))


def test_w_drags_between_0_and_1_only():
    path = "lights[0].position[3]"
    seen = set()
    g = NumberDrag(path, drag_rule(path), 0.0)
    for _ in range(60):
        seen.add(g.move(0, -1))
    for _ in range(120):
        seen.add(g.move(0, 1))
    assert seen == {0.0, 1.0}
    assert g.move(0, 0.5) == 0.0
    # the other components glide
    x, _ = _drag("lights[0].position[0]", 0.0, [(0, -1)] * 10)
    assert x not in (0.0, 1.0)


def test_every_drag_rule_comes_from_the_field_description():
    assert drag_rule("lights[0].spot_cutoff") == CUTOFF.drag()
    assert drag_rule("lights[2].position[3]") == fields.info(Light, "position").drag(3)
    assert drag_rule("lights[2].position[3]").steps == (0.0, 1.0)
    assert drag_rule("lights[2].position[1]").steps == ()


@pytest.mark.parametrize("rng,value,delta,want", [
    (fields.Range(lo=0.0, hi=128.0), 100.0, 50.0, 128.0),
    (fields.Range(lo=0.0, hi=128.0), 100.0, -150.0, 0.0),
    (fields.Range(lo=0.0, hi=128.0), 100.0, 5.0, 105.0),
    (fields.NON_NEGATIVE, 1.0, -3.0, 0.0),
    (fields.POSITIVE, 1.0, -3.0, 1.0),
    (fields.Range(), 1.0, -3.0, -2.0),
    (fields.Range(lo=0.0, hi=90.0, also=(180.0,)), 90.0, 0.1, 180.0),
    (fields.Range(lo=0.0, hi=90.0, also=(180.0,)), 180.0, -0.1, 90.0),
    (fields.Range(lo=0.0, hi=90.0, also=(180.0,)), 180.0, 3.0, 180.0),
])
def test_range_step_drag(rng, value, delta, want):
    assert rng.step_drag(value, delta) == want
