"""`tutor render` against Mesa's fixed-function pipeline, picture for picture.

The reference is the C program `tutor export-c` writes, compiled with gcc and
run under Xvfb with --dump: freeglut's own glutSolid* geometry lit by Mesa's
own fixed-function pipeline, i.e. what the student's program draws.  The bar
(issue 4, and the C export's promise in issue 5): at least 99.9% of pixels
within 1/255 in every channel, the rest within 2/255 except along
silhouettes.  A failing comparison writes reference | ours | difference as a
PNG and names it.
"""

from __future__ import annotations

import dataclasses as dc
import os
from pathlib import Path

import numpy as np
import pytest

import codegen_harness as ch
from random_render_scenes import random_render_scene
from tutor.render.headless import Offscreen, save_png
from tutor.scene import load_scene, parse_scene, presets

ARTIFACTS = Path(os.environ.get("TUTOR_TEST_ARTIFACTS", "/tmp/tutor-test-artifacts"))


@pytest.fixture(scope="module")
def display():
    missing = ch.missing_tools()
    if missing:
        if os.environ.get("CI"):
            pytest.fail(f"the image oracle must run in CI; missing: {missing}")
        pytest.skip(f"missing {missing}")
    with ch.Xvfb() as d:
        yield d


def silhouette_mask(ref: np.ndarray) -> np.ndarray:
    """Pixels on an edge of the reference picture (a jump of > 24/255 to a neighbor)."""
    img = ref.astype(np.int16)
    edge = np.zeros(img.shape[:2], dtype=bool)
    for dy, dx in ((0, 1), (1, 0), (1, 1), (1, -1)):
        a = img[max(dy, 0):, max(dx, 0): img.shape[1] + min(dx, 0)]
        b = img[: img.shape[0] - dy, max(-dx, 0): img.shape[1] - max(dx, 0)]
        jump = np.abs(a - b).max(axis=2) > 24
        edge[max(dy, 0):, max(dx, 0): img.shape[1] + min(dx, 0)] |= jump
        edge[: img.shape[0] - dy, max(-dx, 0): img.shape[1] - max(dx, 0)] |= jump
    return edge


def compare(ref: np.ndarray, ours: np.ndarray, name: str) -> dict:
    assert ref.shape == ours.shape, (ref.shape, ours.shape)
    diff = np.abs(ref.astype(np.int16) - ours.astype(np.int16)).max(axis=2)
    n = diff.size
    edge = silhouette_mask(ref)  # Mesa's edges only: an edge only ours has must not exempt itself
    stats = {
        "within_1": float((diff <= 1).sum() / n),
        "max": int(diff.max()),
        "over_2_off_edges": int(((diff > 2) & ~edge).sum()),
    }
    ok = stats["within_1"] >= 0.999 and stats["over_2_off_edges"] == 0
    if not ok:
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        path = ARTIFACTS / f"diff-{name}.png"
        amp = np.minimum(diff * 32, 255).astype(np.uint8)[..., None].repeat(3, axis=2)
        save_png(np.concatenate([ref, ours, amp], axis=1), path)
        stats["diff_image"] = str(path)
    stats["ok"] = ok
    return stats


@pytest.fixture(scope="module")
def offscreen_cache():
    cache: dict = {}
    yield cache
    for off in cache.values():
        off.release()


def _ours(cache, scene):
    w, h = scene.size
    off = cache.get((w, h))
    if off is None:
        off = cache[(w, h)] = Offscreen(w, h)
    return off.render(scene)


@pytest.mark.parametrize("name", presets.scene_names())
def test_preset_matches_mesa(display, offscreen_cache, tmp_path, name):
    scene = load_scene(name)
    ref = ch.compile_and_dump(scene, tmp_path, display=display)
    if scene.state.shading == "per-pixel":
        # GL 1.x has no per-pixel lighting: the export writes the per-vertex
        # equivalent (and says so), so that is what must match. Per-pixel
        # shading itself is checked against the numpy equation (test_render.py).
        scene = dc.replace(scene, state=dc.replace(scene.state, shading="smooth"))
    stats = compare(ref, _ours(offscreen_cache, scene), name)
    print(name, stats)
    assert stats["ok"], stats
    assert (ref != ref[0, 0]).any(), "the reference picture is empty"


@pytest.mark.parametrize("seed", range(40))
def test_random_scene_matches_mesa(display, offscreen_cache, tmp_path, seed):
    scene = random_render_scene(np.random.default_rng(1000 + seed))
    ref = ch.compile_and_dump(scene, tmp_path, display=display)
    stats = compare(ref, _ours(offscreen_cache, scene), f"random-{seed}")
    print(seed, stats)
    assert stats["ok"], (stats, scene)


_LIGHT = "position = [1.0, 1.0, 1.0, 0.0]"
_SPHERE = 'shape = "sphere"'
#: Numbers at GL's float32 edges that the loader accepts (issue 13): the tutor must compute what GL computes.
GL_EDGES = {
    "w-1e-320": (_LIGHT, "position = [1.0, 1.0, 1.0, 1e-320]"),  # 0 in float32: directional, as in GL
    "w-1e-30": (_LIGHT, "position = [1.0, 1.0, 1.0, 1e-30]"),  # positional, 1e30 away
    "position-3e38": (_LIGHT, "position = [3e38, 3e38, 3e38, 1]"),
    "diffuse-3.4e38": ("diffuse = [1.0, 1.0, 1.0, 1.0]", "diffuse = [3.4e38, 1, 1, 1]"),
    "attenuation-1e-30": (_LIGHT, "position = [1, 1, 1, 1]\nconstant_attenuation = 0\nquadratic_attenuation = 1e-30"),
    "all-attenuation-0-directional": (_LIGHT, _LIGHT + "\nconstant_attenuation = 0"),
    "axis-1e19": (_SPHERE, _SPHERE + "\ntransform = [{ rotate = [40, 1e19, 1e19, 0] }, { scale = [1, 0.5, 1] }]"),
    "scales-1e8-1e-8": (_SPHERE, _SPHERE + "\ntransform = [{ scale = [1e8, 1e8, 1e8] }, { rotate = [30, 1, 1, 0] }, "
                                           "{ scale = [1e-8, 1e-8, 1e-8] }]"),
}


@pytest.mark.parametrize("case", sorted(GL_EDGES))
def test_float32_edges_match_mesa(display, offscreen_cache, tmp_path, case):
    old, new = GL_EDGES[case]
    text = (presets.scene_path("light")).read_text(encoding="utf-8")
    assert old in text
    scene = parse_scene(text.replace(old, new, 1))
    ref = ch.compile_and_dump(scene, tmp_path, display=display)
    stats = compare(ref, _ours(offscreen_cache, scene), f"edge-{case}")
    print(case, stats)
    assert stats["ok"], stats


def test_comparison_catches_a_wrong_picture(display, offscreen_cache, tmp_path):
    """Negative control: one light's diffuse a little off must fail the bar."""
    import dataclasses as dc

    scene = load_scene("lightmaterial")
    ref = ch.compile_and_dump(scene, tmp_path, display=display)
    L = scene.lights[0]
    wrong = dc.replace(scene, lights=(dc.replace(L, diffuse=(0.97, 0.97, 0.97, 1.0)),) + scene.lights[1:])
    stats = compare(ref, _ours(offscreen_cache, wrong), "negative-control")
    assert not stats["ok"], stats


def test_random_scenes_show_something(offscreen_cache):
    """The random comparisons above mean something only if there is a picture to compare."""
    shown = 0
    for seed in range(40):
        scene = random_render_scene(np.random.default_rng(1000 + seed))
        img = _ours(offscreen_cache, scene)
        clear = np.round(np.clip(scene.clear_color[:3], 0, 1) * 255)
        covered = (np.abs(img.astype(np.int16) - clear).max(axis=2) > 2).mean()
        shown += covered > 0.01
    assert shown >= 32, f"only {shown} of 40 random scenes cover more than 1% of the picture"
