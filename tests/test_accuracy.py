"""The accuracy benchmark's parts: the ray-cast ground truth, the errors, the rows, auto, the outputs.

Behavior only; no test asserts a time.
"""

from __future__ import annotations

import csv
import dataclasses as dc
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tutor.accuracy import sweep
from tutor.bench import accuracy
from tutor.accuracy.groundtruth import GroundTruthError, cannot_trace, errors, ground_truth
from tutor.scene import Camera, Light, LookAt, Material, Object, Perspective, Scene, State, Transform
from tutor.accuracy.tessellation import choose_tessellation, level_args, measure, with_level


@pytest.fixture(scope="module")
def off():
    from tutor.render.headless import NoGLError, Offscreen

    try:
        o = Offscreen(160, 120)
    except NoGLError as e:
        pytest.skip(str(e))
    yield o
    o.release()


def scene_of(*objects, shininess=30.0, size=(160, 120), **state):
    mat = Material(diffuse=(0.7, 0.4, 0.3, 1.0), specular=(0.8, 0.8, 0.8, 1.0), shininess=shininess)
    return Scene(
        size=size, clear_color=(0.05, 0.05, 0.1, 1.0),
        camera=Camera(look_at=LookAt((0.5, 1.0, 4.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)), perspective=Perspective(45, 1, 20)),
        state=State(**{"lighting": True, "depth_test": True, "shading": "per-pixel", **state}),
        lights=(Light(id=0, position=(1, 1, 1, 0)), Light(id=1, position=(-2, 0.5, 2, 1), diffuse=(0.3, 0.3, 0.5, 1))),
        objects=tuple(dc.replace(o, material=mat) for o in objects),
    )


SPHERE = Object(shape="sphere", args=(("radius", 1.2),))
SHAPES = {
    "sphere": SPHERE,
    "cube": Object(shape="cube", args=(("size", 1.4),), transform=(Transform("rotate", (30, 1, 1, 0)),)),
    "torus": Object(shape="torus", args=(("inner_radius", 0.3), ("outer_radius", 0.9)), transform=(Transform("rotate", (60, 1, 0, 0)),)),
    "cylinder": Object(shape="cylinder", args=(("radius", 0.7), ("height", 1.2)), transform=(Transform("rotate", (-70, 1, 0.3, 0)), Transform("translate", (0, 0, -0.6)))),
    "cone": Object(shape="cone", args=(("base", 0.8), ("height", 1.5)), transform=(Transform("rotate", (-80, 1, 0.2, 0)), Transform("translate", (0, 0, -0.7)))),
    "octahedron": Object(shape="octahedron", transform=(Transform("rotate", (20, 0, 1, 0)),)),
}


@pytest.mark.parametrize("shape", list(SHAPES))
def test_ground_truth_is_what_fine_per_pixel_shading_converges_to(off, shape):
    s = scene_of(SHAPES[shape])
    truth = ground_truth(s)
    assert truth.covered.sum() > 1500 and np.all(np.isfinite(truth.color))
    e = {n: measure(off, truth, with_level(s, n)) for n in (8, 32, 256)}
    fine = e[256]
    assert fine["over2"] < 0.01 and fine["p999_interior"] <= 2  # converged (and the outline too)
    if shape != "octahedron":  # a flat solid's creases: a pixel center on an edge may pick either face
        assert fine["max_interior"] <= 2
    if shape in ("sphere", "torus", "cylinder", "cone"):
        assert e[8]["mean_interior"] > e[32]["mean_interior"] > fine["mean_interior"]


def test_ground_truth_honors_culling_clip_planes_and_two_sided_lighting(off):
    s = scene_of(SPHERE, clip_planes=((0.0, 0.0, -1.0, 0.3),))  # the front cap cut off: we look inside
    s = dc.replace(s, light_model=dc.replace(s.light_model, two_side=True),
                   objects=(dc.replace(s.objects[0], back_material=Material(diffuse=(0.1, 0.8, 0.1, 1.0))),))
    truth = ground_truth(s)
    green = (truth.image[..., 1] > truth.image[..., 0] + 40) & truth.covered
    assert green.sum() > 3000  # the inside (back faces, back material) shows through the clipped cap
    assert measure(off, truth, with_level(s, 256))["max_interior"] <= 2
    culled = dc.replace(s, state=dc.replace(s.state, cull_face="back"))
    ct = ground_truth(culled)
    assert not ((ct.image[..., 1] > ct.image[..., 0] + 40) & ct.covered).any()
    from tutor.accuracy.tessellation import coverage

    rim = coverage(off, with_level(culled, 256)) >= 0  # only a rim of outside faces 1-2 px thin is left
    assert ct.covered.sum() < 0.2 * truth.covered.sum()
    assert (rim != ct.covered).sum() <= 0.3 * ct.covered.sum()


def test_teapot_is_traced():  # its exact patches: tests/test_truth.py
    truth = ground_truth(scene_of(Object(shape="teapot")))
    assert truth.covered.sum() > 2000


def test_cannot_trace_names_the_first_object_it_cannot_draw_and_what_it_can(monkeypatch):
    from tutor.accuracy import groundtruth
    from tutor.scene import load_scene

    assert cannot_trace(scene_of(*SHAPES.values())) is None
    for name in ("hw5", "lightposition", "teapots"):  # every shape has a truth now (tests/test_truth.py)
        assert cannot_trace(load_scene(name)) is None
    # a shape it would not know (none is left): the first such object, named, and what it knows
    monkeypatch.setattr(groundtruth, "TRACED_SHAPES", tuple(s for s in groundtruth.TRACED_SHAPES if s != "obj"))
    why = cannot_trace(load_scene("lightposition"))
    assert why.startswith('objects[0] has shape = "obj", which the ray-cast ground truth cannot draw (it knows: ')
    assert "sphere" in why and "triangles" in why and "teapot" in why and "obj," not in why
    with pytest.raises(GroundTruthError) as e:
        ground_truth(load_scene("lightposition"), (8, 8))
    assert str(e.value) == why


def test_errors_count_pixels_covered_in_either_image():
    s = scene_of(SPHERE, size=(40, 30))
    truth = ground_truth(s)
    blank = np.tile(truth.image[0, 0], (30, 40, 1))  # the background everywhere
    e = errors(truth, blank, np.zeros((30, 40), bool))
    assert e["pixels"] == truth.covered.sum() and e["max"] > 100 and e["over2"] > 0.9
    same = errors(truth, truth.image, truth.covered)
    assert same["max"] == 0 and same["over2"] == 0 and same["interior_pixels"] < same["pixels"]


def test_level_args_respect_glut_minimums():
    assert level_args("sphere", 4) == {"slices": 4, "stacks": 2}
    assert level_args("torus", 256) == {"rings": 256, "sides": 128}
    assert level_args("cone", 3) == {"slices": 3, "stacks": 1}
    assert level_args("cube", 64) == {}


def test_auto_chooses_the_fewest_that_pass_and_explains(off):
    s = scene_of(SPHERE, shading="smooth")
    args, text, meas = choose_tessellation(s, 0, offscreen=off)
    assert meas[-1]["ok"] and not any(m["ok"] for m in meas[:-1])
    assert dict(args)["slices"] == meas[-1]["level"]
    assert "slices" in text and "pixels" in text and "shininess 30" in text
    # shinier: more slices; smaller on screen: no more (the criterion is mostly angular, see tessellation.py)
    from tutor.render.headless import Offscreen

    small = Offscreen(48, 36)
    try:
        args_small, _, _ = choose_tessellation(dc.replace(s, size=(48, 36)), 0, offscreen=small)
    finally:
        small.release()
    assert dict(args_small)["slices"] <= dict(args)["slices"]
    args_dull, _, _ = choose_tessellation(scene_of(SPHERE, shininess=5.0, shading="smooth"), 0, offscreen=off)
    assert dict(args_dull)["slices"] < dict(args)["slices"]
    fixed, text, meas = choose_tessellation(scene_of(SHAPES["cube"]), 0, offscreen=off)
    assert meas == [] and "fixed" in text


def test_the_truth_computed_once_for_both_shadings_is_the_one_each_would_compute(off):
    """choose_setting and the sweep ray-cast an object's ground truth once (alone_truth) for both
    shadings; given it, choose_tessellation chooses exactly as when it casts its own."""
    from tutor.accuracy.tessellation import alone_truth

    # two objects: the truth is of the measured one alone (the cube must not be in it)
    cube = dc.replace(SHAPES["cube"], transform=(Transform("translate", (1.5, 0.0, 0.0)),))
    s = scene_of(SPHERE, cube, shininess=40.0, shading="smooth")
    truth = alone_truth(s, 0)
    assert truth.object_id.max() == 0  # the sphere alone
    for method in ("smooth", "per-pixel"):
        own = choose_tessellation(s, 0, method=method, offscreen=off)
        given = choose_tessellation(s, 0, method=method, offscreen=off, truth=truth)
        assert given == own


def test_auto_setting_takes_the_faster_shading_that_meets_the_threshold(off, monkeypatch):
    """choose_setting (the app's auto): each shading's own fewest slices, then the faster;
    the times are injected here, so the choice is checked for both outcomes."""
    from tutor.accuracy import tessellation as tess

    s = scene_of(SPHERE, shininess=60.0, shading="smooth")
    own = {m: choose_tessellation(s, 0, method=m, offscreen=off)[0] for m in ("smooth", "per-pixel")}
    assert dict(own["per-pixel"])["slices"] < dict(own["smooth"])["slices"]  # per pixel needs fewer slices

    def timed(ms):
        monkeypatch.setattr(tess, "frame_ms", lambda o, scene, **k: ms["per-pixel" if scene.state.shading == "per-pixel" else "smooth"])

    timed({"smooth": 1.0, "per-pixel": 2.0})
    method, args, text, meas = tess.choose_setting(s, 0, offscreen=off)
    assert (method, args) == ("smooth", own["smooth"])
    assert text.startswith("Smooth shading.") and "Per-pixel shading would need" in text and "auto takes it" in text
    timed({"smooth": 3.0, "per-pixel": 2.0})
    method, args, text, meas = tess.choose_setting(s, 0, offscreen=off)
    assert (method, args) == ("per-pixel", own["per-pixel"])
    assert set(meas) == {"smooth", "per-pixel"} and meas["per-pixel"][0] == 2.0
    # a shading that never meets the threshold is not chosen, however fast: with levels
    # only up to per-pixel's own, Gouraud (which needs more slices) never gets there
    levels = tuple(n for n in tess.AUTO_LEVELS if n <= dict(own["per-pixel"])["slices"])
    timed({"smooth": 1.0, "per-pixel": 9.0})
    method, args, text, meas = tess.choose_setting(s, 0, offscreen=off, levels=levels)
    assert not meas["smooth"][1][-1]["ok"] and meas["per-pixel"][1][-1]["ok"]
    assert method == "per-pixel" and "Smooth shading never got within the threshold" in text


def _run(steps) -> tuple[list, object]:
    """What a generator yields, and what it returns."""
    seen = []
    while True:
        try:
            seen.append(next(steps))
        except StopIteration as end:
            return seen, end.value


def test_ground_truth_in_bands_is_the_one_cast_at_once():
    """ground_truth_steps casts a band of rows a step (the window's auto, a slice a frame): whatever
    the band, the picture and what each pixel shows are the same, bit for bit."""
    from tutor.accuracy.groundtruth import ground_truth_steps

    cube = dc.replace(SHAPES["cube"], transform=(Transform("translate", (1.2, 0.0, -0.5)),))
    s = scene_of(SHAPES["torus"], cube, shininess=40.0)
    _, whole = _run(ground_truth_steps(s, band_rays=10**9))
    done, banded = _run(ground_truth_steps(s, band_rays=7 * 160 + 3))  # 7 rows a band
    assert done == [(min(120, k), 120) for k in range(7, 127, 7)] + [(120, 120)] * 4  # then the silhouettes
    assert (whole.object_id == 0).any() and (whole.object_id == 1).any()
    for truth in (banded, ground_truth(s)):
        for f in ("image", "color", "object_id", "edge", "point_eye"):
            assert np.array_equal(getattr(truth, f), getattr(whole, f), equal_nan=True), f


def test_choose_setting_in_steps_yields_after_each_unit_and_returns_its_choice(off, monkeypatch):
    """choose_setting_steps (the window's auto, a slice a frame): a Step after each band of the ground
    truth (cast once), each level measured and each shading's timing, in that order; run to its end,
    it answers what choose_setting answers (the times injected, so both answer alike)."""
    from tutor.accuracy import tessellation as tess

    monkeypatch.setattr(tess, "frame_ms", lambda o, scene, **k: 2.0 if scene.state.shading == "per-pixel" else 3.0)
    s = scene_of(SPHERE, shininess=60.0, shading="smooth")
    seen, result = _run(tess.choose_setting_steps(s, 0, offscreen=off))
    assert result == tess.choose_setting(s, 0, offscreen=off)
    meas = result[3]
    n = {m: len(meas[m][1]) for m in meas}
    truth = [st for st in seen if st.stage == "truth"]
    assert len(truth) > 1 and truth[-1].done == truth[-1].total == 120
    assert [(st.stage, st.method) for st in seen] == [("truth", None)] * len(truth) + [("level", "smooth")] * n[
        "smooth"] + [("timing", "smooth")] + [("level", "per-pixel")] * n["per-pixel"] + [("timing", "per-pixel")]
    assert [st.level for st in seen if st.stage == "level"] == [m["level"] for k in ("smooth", "per-pixel")
                                                                for m in meas[k][1]]


def test_pareto_front_and_verdict():
    rows = [dict(ms=1.0, e=0.5), dict(ms=2.0, e=0.1), dict(ms=1.5, e=0.6), dict(ms=3.0, e=0.1), dict(ms=4.0, e=0.0)]
    front = sweep.pareto_front(rows, "e")
    assert [r["ms"] for r in front] == [1.0, 2.0, 4.0]
    ok, fastest, ratio = sweep.pareto_verdict(rows, rows[3], "e")
    assert not ok and fastest is rows[1] and ratio == pytest.approx(1.5)
    assert sweep.pareto_verdict(rows, rows[1], "e")[0]


def test_verdict_uses_the_side_by_side_times_when_there_are_some():
    rival = dict(ms=1.0, over2_interior=0.001, method="per-pixel", level=64)
    auto = dict(ms=3.0, over2_interior=0.005, paired={"ms": 1.05, "rivals": [(rival, 1.0)]})
    ok, fastest, ratio = sweep.pareto_verdict([rival, auto], auto)
    assert ok and fastest is rival and ratio == pytest.approx(1.05)  # not 3.0: the paired run decides
    auto["paired"] = {"ms": 1.3, "rivals": [(rival, 1.0)]}
    assert not sweep.pareto_verdict([rival, auto], auto)[0]
    auto["paired"] = {"ms": 0.9, "rivals": [(rival, 1.0)]}
    assert sweep.pareto_verdict([rival, auto], auto) == (True, auto, 1.0)


def test_choose_auto_takes_the_fastest_that_meets_the_threshold():
    from tutor.accuracy.tessellation import AUTO_SHARE

    slow_good = dict(ms=5.0, over2_interior=AUTO_SHARE / 2)
    fast_good = dict(ms=2.0, over2_interior=AUTO_SHARE)
    fast_bad = dict(ms=1.0, over2_interior=AUTO_SHARE * 3)
    assert sweep.choose_auto([slow_good, fast_good, fast_bad]) is fast_good
    assert sweep.choose_auto([slow_good, fast_bad]) is slow_good  # never one that misses the threshold
    assert sweep.choose_auto([dict(ms=3.0, over2_interior=0.5), fast_bad]) is fast_bad  # none meets it: the fastest


def test_rows_have_every_field_and_are_finite(off):
    from tutor.scene.model import SHADINGS as METHODS

    bench = sweep.Bench((160, 120))
    try:
        rows = list(sweep.iter_rows(scene_of(SPHERE), levels=(4, 16), frames=2, bench=bench, auto=True))
    finally:
        bench.release()
    assert [(r["method"], r["level"]) for r in rows[:6]] == [(m, n) for n in (4, 16) for m in METHODS]
    autos = rows[6:]
    assert sorted(r["label"] for r in autos) == ["auto", "auto-alone"]  # one per shading, one chosen
    assert {r["method"] for r in autos} == {"smooth", "per-pixel"}
    assert sweep.choose_auto(autos)["label"] == "auto"
    for r in rows:
        assert set(sweep.FIELDS) <= set(r)
        assert all(np.isfinite(r[k]) for k in sweep.FIELDS if isinstance(r[k], float))
    by = {(r["method"], r["level"]): r for r in rows}
    assert by[("per-pixel", 16)]["mean_interior"] < by[("smooth", 16)]["mean_interior"] < by[("flat", 16)]["mean_interior"]


def test_cli_writes_csv_and_chart(tmp_path, capsys):
    from PIL import Image

    from tutor.cli import main

    c, p = tmp_path / "a.csv", tmp_path / "a.png"
    rc = main(["bench", "accuracy", "--no-tunables", "--size", "96x72", "--frames", "2", "--levels", "4,8",
               "--csv", str(c), "--png", str(p), "fails-highlight"])
    assert rc == 0
    out = capsys.readouterr().out
    assert "Pareto" in out and "per-pixel" in out
    rows = list(csv.DictReader(open(c)))
    assert len(rows) == 8 and rows[0]["scene"] == "fails-highlight"
    assert Image.open(p).size[0] >= 1000


ROOT = Path(__file__).resolve().parent.parent


def run_cli(tmp_path, *argv: str) -> subprocess.CompletedProcess:
    """``tutor bench accuracy ARGV`` in a subprocess, tiny: 64 x 48, level 4, one frame, no auto."""
    return subprocess.run([sys.executable, "-m", "tutor", "bench", "accuracy", "--size", "64x48", "--levels", "4",
                           "--frames", "1", "--no-auto", "--csv", str(tmp_path / "a.csv"),
                           "--png", str(tmp_path / "a.png"), *argv],
                          cwd=ROOT, capture_output=True, text=True, timeout=120, env={**os.environ, "PYTHONPATH": str(ROOT)})


def big_triangles_scene(tmp_path) -> Path:
    """A scene file with one triangle list of 4,097 triangles, one over what the ray-cast truth draws."""
    k = 4097
    xs = np.linspace(-1.0, 1.0, k + 1)
    verts = ", ".join(f"[{x0:.6f}, -0.5, 0.0], [{x1:.6f}, -0.5, 0.0], [{x0:.6f}, 0.5, 0.0]"
                      for x0, x1 in zip(xs[:-1], xs[1:]))
    path = tmp_path / "big.toml"
    path.write_text(f'format = 1\nsize = [64, 48]\n[[objects]]\nshape = "triangles"\nvertices = [{verts}]\n')
    return path


def test_cli_says_in_one_line_each_scene_it_cannot_measure(tmp_path):
    big = str(big_triangles_scene(tmp_path))
    r = run_cli(tmp_path, big, big)  # GLIBC_TUNABLES re-run included: its child prints
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert r.stderr.splitlines() == [f"tutor bench accuracy: {big}: objects[0] has 4097 triangles; the ray-cast "
                                     f"ground truth draws at most 4096"] * 2, r.stderr


def test_cli_measures_the_other_scenes_and_exits_1_if_one_was_skipped(tmp_path, off):
    big = str(big_triangles_scene(tmp_path))
    r = run_cli(tmp_path, "--no-tunables", big, "light")
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert r.stderr.splitlines()[0].startswith(f"tutor bench accuracy: {big}: objects[0] has 4097 triangles")
    rows = list(csv.DictReader(open(tmp_path / "a.csv")))
    assert len(rows) == 3 and {r["scene"] for r in rows} == {"light"}  # light: 3 shadings at level 4
    r = run_cli(tmp_path, "--no-tunables", "light")
    assert r.returncode == 0 and r.stderr.count("tutor bench accuracy:") == 0 and "Traceback" not in r.stderr


def test_a_scene_that_fails_while_measured_is_one_line_and_the_others_go_on(tmp_path, monkeypatch, capsys):
    real = accuracy.iter_rows

    def failing(scene, name, *args):
        if name == "light":
            raise RuntimeError("GL_OUT_OF_MEMORY")
        return real(scene, name, *args)

    monkeypatch.setattr(accuracy, "iter_rows", failing)
    rc = accuracy.run(["light", "fails-highlight"], (4,), 1, (64, 48), tmp_path / "a.csv", tmp_path / "a.png",
                      auto=False, conv=False)
    err = capsys.readouterr().err
    assert rc == 1 and "tutor bench accuracy: light: GL_OUT_OF_MEMORY\n" in err
    assert {r["scene"] for r in csv.DictReader(open(tmp_path / "a.csv"))} == {"fails-highlight"}


def test_cli_help_names_the_three_shadings_as_the_scene_field_does(capsys):
    with pytest.raises(SystemExit):
        accuracy.main(["--help"])
    assert "flat, smooth (Gouraud) and per-pixel shading" in " ".join(capsys.readouterr().out.split())


def test_interrupt_keeps_the_rows_measured_so_far(tmp_path, monkeypatch, capsys):
    calls = []

    class Interrupting(accuracy.Progress):
        def __call__(self, done, total, what=""):
            calls.append(done)
            if done == 2:
                raise KeyboardInterrupt

    monkeypatch.setattr(accuracy, "Progress", Interrupting)
    c, p = tmp_path / "a.csv", tmp_path / "a.png"
    rc = accuracy.run(["shiny-sphere"], (4, 8, 16), 2, (96, 72), c, p, auto=False, conv=False)
    assert rc == 130
    rows = list(csv.DictReader(open(c)))
    assert len(rows) == 6 and {r["level"] for r in rows} == {"4", "8"}  # two levels, all three methods
    assert p.exists()
    assert "interrupted: 6 rows kept" in capsys.readouterr().err


def test_progress_bar_is_plain_text(capsys):
    import io

    buf = io.StringIO()
    bar = accuracy.Progress(stream=buf, after=0.0, width=10)
    bar(3, 10, "level 8")
    bar(10, 10, "done")
    text = buf.getvalue()
    assert "\r[###.......] 3/10 level 8" in text and text.endswith("\n")
