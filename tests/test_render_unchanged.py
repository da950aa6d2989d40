"""Every preset renders bit-identically to the pictures made from main before the
one-description refactor (issue 11): both views, and the screen view under each
of the three shadings.

The pictures in tests/golden/unchanged/ were made by make_at_3d3b778.py there,
run on commit 3d3b778; CLI renders of the same presets matched them exactly.
They were themselves checked against Mesa by the image tests of that commit
(test_render_vs_mesa.py); this test only guards that nothing a user sees changed.

Changed on purpose since: lightposition's five pictures (issue 12: the soccer ball,
an OBJ model, in place of the sphere), made with render_scene as below and matched
against the exported C program under Mesa by tests/test_obj.py.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from tutor.render.headless import render_scene
from tutor.scene import load_scene, presets

GOLDEN = Path(__file__).parent / "golden" / "unchanged"
SHADINGS = ("flat", "smooth", "per-pixel")


def _with_shading(scene, shading: str):
    return dataclasses.replace(scene, state=dataclasses.replace(scene.state, shading=shading))


def _cases():
    for name in presets.scene_names():
        yield name, "screen", None
        yield name, "world", None
        for shading in SHADINGS:
            yield name, "screen", shading


def _golden_name(name, view, shading):
    return f"{name}.{view}{'.' + shading if shading else ''}.png"


def test_every_preset_has_its_pictures():
    want = {_golden_name(*c) for c in _cases()}
    have = {p.name for p in GOLDEN.glob("*.png")}
    assert want == have


@pytest.mark.parametrize("name,view,shading", list(_cases()), ids=lambda v: str(v))
def test_preset_renders_as_before(name, view, shading):
    scene = load_scene(name)
    if shading is not None:
        scene = _with_shading(scene, shading)
    got = render_scene(scene, view=view)
    want = np.asarray(Image.open(GOLDEN / _golden_name(name, view, shading)).convert("RGB"))
    assert got.shape == want.shape
    differ = int(np.any(got != want, axis=2).sum())
    assert differ == 0, f"{differ} pixels differ from the picture made before the refactor"
