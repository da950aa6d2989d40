"""Values GL accepts but whose result the specification leaves undefined (issue 13):
warnings on their field, which ``tutor check`` prints and the window shows; not failures."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tutor.scene import load_scene, parse_scene, presets, warnings, warnings_at

ROOT = Path(__file__).resolve().parent.parent


WARNED = {
    "zero spot direction": ("[[lights]]\nspot_cutoff = 30\nspot_direction = [0, 0, 0]", "lights[0].spot_direction"),
    "directional light with no direction": ("[[lights]]\nposition = [0, 0, 0, 0]", "lights[0].position"),
    "rotation about no axis": ("[[objects]]\nshape = 'cube'\ntransform = [{ rotate = [30, 0, 0, 0] }]",
                               "objects[0].transform[0].rotate"),
    "zero normal under GL_NORMALIZE": ("[state]\nnormalize = true\n[[objects]]\nshape = 'triangles'\n"
                                       "vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\nnormals = [[0, 0, 1], [0, 0, 0], [0, 0, 1]]",
                                       "objects[0].normals[1]"),
}


@pytest.mark.parametrize("case", sorted(WARNED))
def test_an_undefined_result_is_a_warning_on_its_field(case):
    text, path = WARNED[case]
    scene = parse_scene(text)  # loads: not a failure
    (w,) = warnings(scene)
    assert w.path == path and "undefined" in w.message
    assert warnings_at([w], path + "[0]") == [w.message] and warnings_at([w], path + "x") == []


@pytest.mark.parametrize(
    "text",
    [
        "[[lights]]\nspot_direction = [0, 0, 0]",  # not a spot: the direction is never used
        "[[objects]]\nshape = 'cube'\ntransform = [{ rotate = [0, 0, 0, 0] }]",  # no angle: no rotation either way
        "[[objects]]\nshape = 'triangles'\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\nnormals = [[0, 0, 0], [0, 0, 1], [0, 0, 1]]",
    ],
)
def test_a_defined_result_gets_no_warning(text):
    assert warnings(parse_scene(text)) == []


@pytest.mark.parametrize("name", presets.scene_names())
def test_no_preset_is_warned_about(name):
    assert warnings(load_scene(name)) == []


def test_check_prints_warnings_and_passes(tmp_path):
    f = tmp_path / "spot.toml"
    f.write_text("[[lights]]\nspot_cutoff = 30\nspot_direction = [0, 0, 0]\n")
    r = subprocess.run([sys.executable, "-m", "tutor", "check", str(f)], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith(f"{f}: warning: lights[0].spot_direction: is [0, 0, 0]") and "undefined" in lines[0]
    assert lines[1] == f"{f}: ok (0 objects, 1 lights on)"


@pytest.mark.parametrize("case", sorted(WARNED))
def test_the_window_shows_each_warning_translated(case):
    """The "(!)" tooltip shows ``_(message)``: each warning's message is in the zh_CN catalog."""
    from tutor import i18n

    (w,) = warnings(parse_scene(WARNED[case][0]))
    assert i18n.set_language("zh_CN")
    try:
        shown = i18n._(w.message)
    finally:
        i18n.set_language(i18n.ENGLISH)
    assert shown != w.message and any("\u4e00" <= c <= "\u9fff" for c in shown), shown
    assert i18n._(w.message) == w.message  # tutor check's English, unchanged
