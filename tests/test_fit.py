"""``tutor fit``: the whole fitted scene within the tolerance of its truth, measured again here.

The measurement here is the test's own (not :func:`tutor.accuracy.fit.whole_error`): the fitted
file read back, rendered headless, and compared with the ray-cast truth over the pixels an object
covers in the truth or that differ from the clear color in the render, the truth's 1 px silhouettes
left out.
"""

from __future__ import annotations

import io
from contextlib import redirect_stderr, redirect_stdout

import numpy as np
import pytest

from tutor import cli
from tutor.accuracy.fit import fit
from tutor.accuracy.groundtruth import ground_truth
from tutor.accuracy.tessellation import triangle_count
from tutor.render.headless import Offscreen
from tutor.scene import dumps_scene, load_scene, parse_scene


def share_within(scene, size, tolerance: float = 2.0, whole_picture: bool = False) -> float:
    """The test's own measure: the share of object pixels (truth-covered, or not the clear color in the
    render), outside the truth's silhouettes, whose every channel is within ``tolerance``/255; with
    ``whole_picture``, the share of all the picture's pixels, silhouettes and background included."""
    truth = ground_truth(scene, size)
    off = Offscreen(*size)
    try:
        image = off.render(scene)
    finally:
        off.release()
    clear = np.floor(np.clip(np.asarray(scene.clear_color[:3]), 0, 1) * 255 + 0.5)
    drawn = np.any(image.astype(np.int16) != clear.astype(np.int16), axis=2)
    mask = np.ones_like(drawn) if whole_picture else (truth.covered | drawn) & ~truth.edge
    diff = np.abs(truth.image.astype(np.int16) - image.astype(np.int16)).max(axis=2)
    return float((diff[mask] <= tolerance).mean())


def run_fit(*argv: str):
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        rc = cli.main(["fit", *argv])
    return rc, out.getvalue(), err.getvalue()


@pytest.mark.parametrize("size", [None, (160, 120)], ids=["own-size-500x500", "160x120"])
def test_fit_hw5_is_within_2_of_its_truth_on_98_percent_with_fewer_triangles(tmp_path, size):
    out_path = tmp_path / "fitted.toml"
    argv = ["hw5", "-o", str(out_path)] + (["--size", f"{size[0]}x{size[1]}"] if size else [])
    rc, out, err = run_fit(*argv)
    assert rc == 0, out + err
    preset = load_scene("hw5")
    fitted = load_scene(str(out_path))
    size = size or tuple(preset.size)
    assert share_within(fitted, size) >= 0.98
    assert share_within(fitted, size, whole_picture=True) >= 0.98  # and of the whole picture, silhouettes included
    assert triangle_count(fitted) < triangle_count(preset)
    # per object: the scene smooth, the table top per pixel (the spot light's pool lies between its corners:
    # Gouraud cannot draw it), some objects (the legs, the cube) left smooth
    assert fitted.state.shading == "smooth"
    own = [o.shading for o in fitted.objects]
    assert own[0] == "per-pixel" and None in own and set(own) == {None, "per-pixel"}, own
    # measured again here: each per-pixel object is needed, the top for sure (smooth again, it fails)
    assert share_within(_smooth_again(fitted, 0), size) < 0.98
    assert share_within(preset, size) < 0.98  # the preset as given does not meet it (so the fit had work to do)
    # the report: each object's triangles before and after, the whole scene's, the error, the time ratio
    assert "objects[6] sphere: triangles 1,536 -> " in out
    assert f"whole scene: triangles {triangle_count(preset):,} -> {triangle_count(fitted):,}" in out
    assert "objects[5] teapot: triangles 3,136 -> 3,136" in out
    assert "before (smooth): " in out and "per-pixel: " in out and "% within, max " in out
    assert "objects[0] cube: triangles 12 -> 12, smooth -> per-pixel: " in out
    assert "chosen: per-object shading (each object the cheaper way the whole allows)" in out
    assert "the other passing candidates, same run: per-pixel " in out  # the scene-wide fit, timed beside it
    assert "draw time, median of interleaved frames in this run: before " in out and "ratio before/after " in out
    assert "tutor fit: casting the ray-cast truth..." in err  # progress


def _smooth_again(scene, index):
    import dataclasses

    objs = list(scene.objects)
    objs[index] = dataclasses.replace(objs[index], shading=None)
    return dataclasses.replace(scene, objects=tuple(objs))


def test_per_object_fit_of_hw5_against_the_scene_wide_fit():
    """hw5 at 160 x 120: the per-object fit draws fewer objects per pixel than the scene-wide per-pixel fit,
    both re-measured here within 2/255 on 98%; their draw times side by side are printed, not asserted
    (a 2-core software GL machine shared with other work)."""
    from tutor.accuracy.fit import PER_OBJECT, _on_target, shading_of_object

    scene = load_scene("hw5")
    size = (160, 120)
    r = fit(scene, size, frames=2)
    assert r.passed and r.method == PER_OBJECT
    wide = r.candidates["per-pixel"].scene
    assert wide.state.shading == "per-pixel" and r.candidates["per-pixel"].passed
    per_pixel = [i for i, o in enumerate(r.scene.objects) if shading_of_object(r.scene, o) == "per-pixel"]
    assert 0 in per_pixel and len(per_pixel) < len(scene.objects), per_pixel
    assert [o.shading_after for o in r.objects] == [shading_of_object(r.scene, o) for o in r.scene.objects]
    for s in (r.scene, wide):
        assert share_within(parse_scene(dumps_scene(s)), size) >= 0.98
    off = Offscreen(*size)
    try:
        t_obj, t_wide, t_preset = (float(np.median(t)) for t in _on_target(off).time_frames([r.scene, wide, scene], 30))
    finally:
        off.release()
    print(f"\nhw5 at 160 x 120, median ms: per-object {t_obj:.2f}, scene-wide per-pixel {t_wide:.2f}, preset "
          f"{t_preset:.2f}; scene-wide / per-object {t_wide / t_obj:.2f}x, preset / per-object {t_preset / t_obj:.2f}x")


def test_fitted_scene_round_trips_and_renders_the_same(tmp_path):
    scene = load_scene("hw5")
    r = fit(scene, (120, 90), frames=2)
    assert r.passed
    back = parse_scene(dumps_scene(r.scene))
    assert back == r.scene
    off = Offscreen(120, 90)
    try:
        assert np.array_equal(off.render(back), off.render(r.scene))
    finally:
        off.release()


TWINS = """format = 1
size = [160, 120]
clear_color = [0.0, 0.0, 0.0, 1.0]
[camera]
look_at = { eye = [0.0, 0.5, 5.0], center = [0.0, 0.0, 0.0], up = [0.0, 1.0, 0.0] }
perspective = { fovy = 40.0, near = 0.5, far = 20.0 }
[state]
lighting = true
shading = "smooth"
depth_test = true
[[lights]]
id = 0
position = [1.0, 2.0, 3.0, 0.0]
diffuse = [0.9, 0.9, 0.9, 1.0]
specular = [0.0, 0.0, 0.0, 1.0]
[[objects]]
shape = "sphere"
radius = 1.0
slices = 64
stacks = 32
transform = [{ translate = [-0.15, 0.0, 0.0] }]
color = [0.9, 0.2, 0.2, 1.0]
[[objects]]
shape = "sphere"
radius = 1.0
slices = 64
stacks = 32
transform = [{ translate = [0.15, 0.0, 0.0] }]
color = [0.2, 0.4, 0.9, 1.0]
"""


def test_a_fit_that_must_refine_refines_the_worst_object_until_the_whole_passes():
    """Two interpenetrating spheres of two colors: where they meet, each one's facets decide which
    color shows, which neither sphere measured alone sees. Asked for 99.6% of the pixels, the
    choices made alone fall short on the whole scene, and the fit refines until it passes."""
    scene = parse_scene(TWINS)
    r = fit(scene, share=0.996, frames=2, methods=("smooth",))
    c = r.candidates["smooth"]
    assert c.alone_within < 0.996 and c.refined, (c.alone_within, c.refined)
    assert r.passed and c.passed and r.method == "smooth"
    assert share_within(r.scene, tuple(scene.size)) >= 0.996
    for i, args in c.refined:
        assert dict(args)["slices"] > 38  # finer than the alone choice at 160 x 120


def test_a_fit_that_cannot_pass_says_so_and_writes_nothing(tmp_path):
    """hw5 with Gouraud only: the table top's spot pool lies between its corners, no curved object's
    refinement brings the whole within the tolerance, and the fit says so."""
    r = fit(load_scene("hw5"), (100, 100), frames=2, methods=("smooth",))
    assert not r.passed and not r.candidates["smooth"].passed
    assert r.scene == r.original


def test_cli_a_scene_with_no_truth_is_one_line_and_rc_1(tmp_path):
    k = 4097
    xs = np.linspace(-1.0, 1.0, k + 1)
    verts = ", ".join(f"[{x0:.6f}, -0.5, 0.0], [{x1:.6f}, -0.5, 0.0], [{x0:.6f}, 0.5, 0.0]"
                      for x0, x1 in zip(xs[:-1], xs[1:]))
    big = tmp_path / "big.toml"
    big.write_text(f'format = 1\nsize = [64, 48]\n[[objects]]\nshape = "triangles"\nvertices = [{verts}]\n')
    rc, out, err = run_fit(str(big), "-o", str(tmp_path / "f.toml"))
    assert rc == 1 and not (tmp_path / "f.toml").exists()
    assert err.splitlines()[-1] == (f"tutor fit: cannot fit {big}: objects[0] has 4097 triangles; the ray-cast "
                                    "ground truth draws at most 4096")


def test_cli_tolerance_out_of_range_is_refused(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        cli.main(["fit", "hw5", "--tolerance", "0.1", "-o", str(tmp_path / "f.toml")])
    assert e.value.code == 1
    assert "argument --tolerance: '0.1' is outside 0.5..64" in capsys.readouterr().err


def test_bench_accuracy_fit_adds_the_fitted_row_the_chart_marks(tmp_path):
    import csv
    import os
    import subprocess
    import sys
    from pathlib import Path

    from PIL import Image

    from tutor.bench.accuracy_chart import save_chart

    root = Path(__file__).resolve().parent.parent
    r = subprocess.run([sys.executable, "-m", "tutor", "bench", "accuracy", "hw5", "--size", "96x96", "--levels", "8",
                        "--frames", "1", "--no-auto", "--no-tunables", "--fit", "--csv", str(tmp_path / "a.csv"),
                        "--png", str(tmp_path / "a.png")], cwd=root, capture_output=True, text=True, timeout=120,
                       env={**os.environ, "PYTHONPATH": str(root)})
    assert r.returncode == 0, r.stdout + r.stderr
    rows = list(csv.DictReader(open(tmp_path / "a.csv")))
    fitted = [row for row in rows if row["label"] == "fit"]
    assert len(fitted) == 1 and fitted[0]["method"] == "per-object", rows
    assert "hw5: fit: per-object shading, 4,744 -> " in r.stdout
    # the chart draws the fit row (a diamond): without it the picture differs
    for row in rows:
        for k in ("ms", "mean_interior", "max_interior", "over2_interior"):
            row[k] = float(row[k])
    save_chart([row for row in rows if row["label"] != "fit"], tmp_path / "without.png")
    assert Image.open(tmp_path / "a.png").tobytes() != Image.open(tmp_path / "without.png").tobytes()


def test_the_truth_draws_an_object_whose_own_state_is_only_its_shading():
    """The ray-cast truth is the exact surface shaded exactly: an object's own shading does not change it (the
    fit's per-object scenes are measured against it); other own state is still refused."""
    import dataclasses

    from tutor.accuracy.groundtruth import GroundTruthError, cannot_trace

    scene = parse_scene(TWINS)
    own = dataclasses.replace(scene, objects=(dataclasses.replace(scene.objects[0], shading="per-pixel"),
                                              scene.objects[1]))
    assert cannot_trace(own) is None
    assert np.array_equal(ground_truth(own, (40, 30)).image, ground_truth(scene, (40, 30)).image)
    unlit = dataclasses.replace(own, objects=(dataclasses.replace(own.objects[0], lighting=False), own.objects[1]))
    with pytest.raises(GroundTruthError, match=r"objects\[0\] has GL state of its own"):
        ground_truth(unlit, (40, 30))
