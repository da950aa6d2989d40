"""GLU's quadrics in the real window: each drawn and editable, its normals a choice (not a drag)."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from test_app_window import _snap, make_app, run, xdisplay  # noqa: F401  (fixtures)

pytestmark = pytest.mark.skipif(shutil.which("Xvfb") is None, reason="needs Xvfb")

SCENE = """format = 1
[state]
lighting = true
depth_test = true
[[lights]]
id = 0
position = [1.0, 2.0, 3.0, 0.0]
[[objects]]
shape = "glu_sphere"
radius = 0.5
slices = 8
stacks = 6
transform = [{ translate = [-0.5, 0.4, 0.0] }]
[[objects]]
shape = "glu_cylinder"
base_radius = 0.3
top_radius = 0.1
transform = [{ translate = [0.5, 0.2, 0.0] }, { rotate = [-60.0, 1.0, 0.0, 0.0] }]
[[objects]]
shape = "glu_disk"
inner = 0.1
outer = 0.3
transform = [{ translate = [-0.5, -0.5, 0.0] }]
[[objects]]
shape = "glu_partial_disk"
outer = 0.3
sweep = 200.0
transform = [{ translate = [0.5, -0.5, 0.0] }]
"""


def test_each_quadric_is_drawn_selected_and_its_normals_edited(make_app, tmp_path):  # noqa: F811
    from tutor.app.state import Edit

    path = tmp_path / "quadrics.toml"
    path.write_text(SCENE, encoding="utf-8")
    app = make_app(str(path))
    out = {}

    def test(ctx):
        ctx.yield_(3)
        for i in range(4):
            app.ui.selected_object = i
            ctx.yield_(3)
            out.setdefault("ids", []).append(set(app.ui.widget_ids))
        out["smooth"] = _snap(app, ctx)
        app.apply([Edit("objects[0].quadric_normals", "smooth", "flat")])
        ctx.yield_(3)
        out["flat"] = _snap(app, ctx)
        out["scene"] = app.doc.scene
        out["error"] = app.ui.error

    run(app, test)
    assert not out["error"], out["error"]
    for i, ids in enumerate(out["ids"]):  # the object editor shows the quadric's state as choices
        assert {f"objects[{i}].quadric_normals", f"objects[{i}].orientation", f"objects[{i}].slices"} <= ids, i
    assert out["scene"].objects[0].arg("quadric_normals") == "flat"
    assert [o.shape for o in out["scene"].objects] == ["glu_sphere", "glu_cylinder", "glu_disk", "glu_partial_disk"]
    smooth, flat = (np.asarray(out[k]).astype(int) for k in ("smooth", "flat"))
    assert (smooth[..., :3].max(axis=-1) > 40).mean() > 0.05, "the quadrics are not drawn"
    assert (np.abs(smooth - flat).max(axis=-1) > 8).sum() > 100, "GLU_FLAT normals changed nothing on screen"
