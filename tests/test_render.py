"""The renderer on its own: variants and their caching, per-pixel shading against
the numpy equation, term pictures, headless `tutor render`, and its errors.
(The comparison with Mesa's pictures is in test_render_vs_mesa.py.)"""

from __future__ import annotations

import dataclasses as dc
import subprocess
import sys

import numpy as np
import pytest

from tutor.lighting import shade, transforms
from tutor.render.headless import NoGLError, Offscreen
from tutor.render.renderer import RenderError
from tutor.scene import (
    Camera, Light, LightModel, LookAt, Material, Object, Perspective, Scene, State, load_scene, set_path,
)
from tutor.shaders import variants


@pytest.fixture(scope="module")
def off():
    o = Offscreen(200, 150)
    yield o
    o.release()


# -- variants: structure only ---------------------------------------------------------


def test_key_holds_structure_not_numbers():
    s = load_scene("hw5")
    k = variants.key_for(s)
    for path, value in (("lights[0].diffuse", (0.1, 0.2, 0.3, 1.0)), ("light_model.ambient", (0.5, 0.5, 0.5, 1.0)),
                        ("lights[1].spot_exponent", 3.0), ("objects[0].color", (1, 0, 0, 1))):
        assert variants.key_for(set_path(s, path, value)) == k, path
    # structural changes do change it
    assert variants.key_for(set_path(s, "light_model.two_side", True)) != k
    assert variants.key_for(set_path(s, "lights[0].enabled", False)) != k
    assert variants.key_for(set_path(s, "lights[0].position", (1.0, 1.0, 1.0, 0.0))) != k
    assert variants.key_for(set_path(s, "state.shading", "per-pixel")).shading == "per-pixel"


def test_sources_are_the_chunks_with_defines():
    key = variants.ProgramKey(lighting=True, lights=(variants.LightKind(True, False, False),
                                                     variants.LightKind(False, True, True)), two_side=True)
    vs, fs = variants.sources(key)
    assert vs.startswith("#version 330 core\n")
    for text in (vs, fs):
        assert "#define NUM_LIGHTS 2\n" in text and "#define TWO_SIDE 1\n" in text
        assert "add_light(0, f, true, false, false, n, n_unit, p, e, m, sums); add_light(1, f, false, true, true" in text
        for chunk in ("uniforms.glsl", "material.glsl", "light.glsl", "shade.glsl"):
            assert f"// ---- {chunk}" in text
    assert "// ---- vertex.glsl" in vs and "// ---- fragment.glsl" in fs


def test_compile_error_shows_the_failing_line():
    source = "#version 330 core\nvoid main() {\n    float x = ;\n}\n"
    log = "0:3(15): error: syntax error, unexpected ';'"
    text = variants.explain_compile_error(source, log)
    assert "--- line 3:" in text and ">    3|     float x = ;" in text and "     2| void main() {" in text


def test_a_broken_shader_raises_with_the_source_lines(off, monkeypatch):
    original = variants.chunk
    broken = original("light.glsl").replace("float n_dot_l = dot(n, l);", "float n_dot_l = dot(n, l) +;")
    monkeypatch.setattr(variants, "chunk", lambda name: broken if name == "light.glsl" else original(name))
    variants.sources.cache_clear()
    try:
        scene = load_scene("light")
        scene = set_path(scene, "light_model.local_viewer", True)  # a variant not compiled yet
        with pytest.raises(RenderError) as e:
            Offscreen(8, 8, ctx=off.ctx).render(scene)
        assert "float n_dot_l = dot(n, l) +;" in str(e.value) and "--- line" in str(e.value)
    finally:
        variants.sources.cache_clear()


def test_dragging_a_number_never_recompiles_or_rebuilds(off):
    scene = load_scene("lightmaterial")
    off.render(scene)
    before = off.renderer.stats()
    pictures = set()
    for k in range(40):
        scene = set_path(scene, "objects[0].material.shininess", float(1 + 3 * k))
        scene = set_path(scene, "lights[0].position[0]", -2.0 + 0.1 * k)
        pictures.add(off.render(scene).tobytes())
    assert off.renderer.stats() == before
    assert len(pictures) == 40  # and every frame showed the new numbers
    # a structural edit compiles exactly one new variant
    off.render(set_path(scene, "light_model.local_viewer", True))
    assert off.renderer.stats()["compiles"] == before["compiles"] + 1


def test_meshes_are_shared_and_released(off):
    scene = load_scene("teapots")  # 24 teapots of one size: one mesh
    off.render(scene)
    assert sum(1 for k in off.renderer.meshes if k[0] == "teapot") == 1
    off.renderer.forget_unused_meshes(load_scene("light"))
    assert not any(k[0] == "teapot" for k in off.renderer.meshes)


# -- per-pixel shading is the same equation per pixel ------------------------------------


def _plane_scene(per_pixel: bool, shininess=60.0, local_viewer=True) -> Scene:
    """One big cube face filling the view, a positional spot light close to it."""
    return Scene(
        size=(200, 150),
        camera=Camera(look_at=LookAt((0.0, 0.0, 3.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)), perspective=Perspective(40.0, 1.0, 10.0)),
        state=State(lighting=True, depth_test=True, shading="per-pixel" if per_pixel else "smooth"),
        light_model=LightModel(ambient=(0.1, 0.1, 0.1, 1.0), local_viewer=local_viewer),
        lights=(Light(id=0, position=(0.3, 0.2, 0.8, 1.0), spot_direction=(-0.2, -0.1, -1.0), spot_cutoff=40.0,
                      spot_exponent=4.0, linear_attenuation=0.4),),
        objects=(Object(shape="cube", args=(("size", 4.0),), transform=(dc.replace(_T, values=(0.0, 0.0, -2.0)),),
                        material=Material(specular=(1, 1, 1, 1), shininess=shininess)),),
    )


from tutor.scene import Transform as _Tr  # noqa: E402

_T = _Tr("translate", (0.0, 0.0, 0.0))


def _pixel_points_on_plane(scene: Scene, z_obj: float) -> tuple[np.ndarray, np.ndarray]:
    """Object-space points where each pixel center's ray meets the plane z = z_obj."""
    w, h = scene.size
    obj = scene.objects[0]
    proj = transforms.projection(scene.camera, w, h)
    mv = transforms.modelview(scene, obj)
    inv = np.linalg.inv(proj @ mv)
    ys, xs = np.mgrid[0:h, 0:w]
    ndc_x = (xs + 0.5) / w * 2 - 1
    ndc_y = 1 - (ys + 0.5) / h * 2  # image rows go down
    near = np.stack([ndc_x, ndc_y, -np.ones_like(ndc_x), np.ones_like(ndc_x)], -1) @ inv.T
    far = np.stack([ndc_x, ndc_y, np.ones_like(ndc_x), np.ones_like(ndc_x)], -1) @ inv.T
    a, b = near[..., :3] / near[..., 3:], far[..., :3] / far[..., 3:]
    t = (z_obj - a[..., 2]) / (b[..., 2] - a[..., 2])
    return (a + t[..., None] * (b - a)).reshape(-1, 3), np.tile([0.0, 0.0, 1.0], (w * h, 1))


def test_per_pixel_is_the_equation_at_each_pixel(off):
    scene = _plane_scene(per_pixel=True)
    img = off.render(scene)
    pts, nrm = _pixel_points_on_plane(scene, 2.0)  # the cube's front face, z = size / 2
    want = np.round(shade(scene, 0, pts, nrm).front[:, :3] * 255).reshape(img.shape)
    diff = np.abs(img.astype(int) - want)
    assert (diff.max(axis=2) <= 1).mean() >= 0.999, np.percentile(diff, [50, 99, 100])
    # ...while Gouraud on the same 4-vertex face is far from it (the spot lies inside the face)
    gouraud = off.render(_plane_scene(per_pixel=False))
    assert np.abs(gouraud.astype(int) - want).max() > 60


def test_term_pictures_add_up_to_the_whole(off):
    scene = _plane_scene(per_pixel=True, shininess=20.0)
    whole = off.render(scene).astype(int)
    parts = {}
    for term in ("emission", "ambient", "diffuse", "specular"):
        off.renderer.draw(scene, off.fbo, term=term)
        parts[term] = np.frombuffer(off.fbo.read(components=3, alignment=1), np.uint8).reshape(150, 200, 3)[::-1].astype(int)
    total = sum(parts.values())
    unsaturated = whole.max(axis=2) < 250
    assert np.abs(total - whole)[unsaturated].max() <= 4  # four roundings
    assert parts["specular"].max() > 100 and parts["emission"].max() == 0
    off.renderer.draw(scene, off.fbo, term="spot")
    spot = np.frombuffer(off.fbo.read(components=3, alignment=1), np.uint8).reshape(150, 200, 3)[::-1]
    assert spot.min() == 0 and spot.max() > 200  # the cone's edge is in the picture
    with pytest.raises(ValueError):
        off.renderer.draw(scene, off.fbo, term="glow")


def test_flat_shading_uses_the_last_vertex(off):
    """GL_FLAT: each triangle takes its last vertex's color (checked per triangle)."""
    verts = ((-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (0.0, 1.0, 0.0))
    scene = Scene(size=(64, 64), state=State(shading="flat"),
                  objects=(Object(shape="triangles", vertices=verts,
                                  colors=((1.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0))),))
    img = Offscreen(64, 64, ctx=off.ctx).render(scene)
    inside = img[40, 32]
    assert tuple(inside) == (0, 0, 255)


# -- headless CLI ---------------------------------------------------------------------


def test_tutor_render_writes_a_png(tmp_path):
    from PIL import Image

    out = tmp_path / "light.png"
    r = subprocess.run([sys.executable, "-m", "tutor", "render", "light", "-o", str(out), "--size", "120x90"],
                       capture_output=True, text=True, env={"PATH": "/usr/bin:/bin", "HOME": str(tmp_path)})
    assert r.returncode == 0, r.stderr
    img = np.asarray(Image.open(out))
    assert img.shape == (90, 120, 3) and img[45, 60].max() > 80
    r = subprocess.run([sys.executable, "-m", "tutor", "render", "light", "-o", str(out), "--view", "world"],
                       capture_output=True, text=True)
    assert r.returncode == 0 and np.asarray(Image.open(out)).shape == (500, 500, 3)


def test_tutor_render_bad_input_is_one_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[[lights]]\nspot_cutoff = 95\n")
    for args in (["render", str(bad), "-o", str(tmp_path / "x.png")],
                 ["render", "nope", "-o", str(tmp_path / "x.png")],
                 ["render", "light", "-o", str(tmp_path / "no" / "x.png")],
                 ["render", "light", "-o", str(tmp_path / "x.png"), "--size", "0x5"]):
        r = subprocess.run([sys.executable, "-m", "tutor", *args], capture_output=True, text=True)
        assert r.returncode == 1, (args, r)
        assert "Traceback" not in r.stderr and r.stderr.strip(), args
    r = subprocess.run([sys.executable, "-m", "tutor", "render", str(bad), "-o", str(tmp_path / "x.png")],
                       capture_output=True, text=True)
    assert "lights[0].spot_cutoff: 95 is outside 0..90 (or 180)" in r.stderr


def test_no_gl_gives_a_clear_error(monkeypatch):
    import moderngl

    import tutor.render.headless as headless

    monkeypatch.setattr(headless, "_CONTEXT", None)
    monkeypatch.setattr(moderngl, "create_standalone_context", lambda **kw: (_ for _ in ()).throw(Exception("no EGL")))
    with pytest.raises(NoGLError) as e:
        headless.standalone_context()
    assert "libegl-mesa0" in str(e.value)


def test_gl_errors_are_not_swallowed(off):
    scene = load_scene("light")
    off.ctx.enable_direct(0xFFFF)  # an invalid enum: GL_INVALID_ENUM is now pending
    with pytest.raises(RenderError, match="GL_INVALID_ENUM"):
        off.renderer.draw(scene, off.fbo)
    off.render(scene)  # and the next frame is clean


def test_unknown_view_is_an_error(off):
    with pytest.raises(RenderError, match="not 'screen' or 'world'"):
        off.renderer.draw(load_scene("light"), off.fbo, view="side")


def test_flushing_in_runs_draws_the_same_picture(off, monkeypatch):
    """A mesh bigger than two flush runs is drawn in runs with a glFlush between
    them (llvmpipe rasterizes one run while it bins the next): not one pixel changes,
    for one big mesh and for many small ones."""
    from tutor.render import renderer
    from tutor.render.glflush import gl_flush

    big = dc.replace(load_scene("lightmaterial"),
                     objects=(Object(shape="sphere", args=(("radius", 1.0), ("slices", 128), ("stacks", 96)),
                                     material=Material(specular=(1, 1, 1, 1), shininess=40.0)),))
    calls = []
    monkeypatch.setattr(renderer, "gl_flush", lambda: calls.append(1) or gl_flush())
    for scene in (big, load_scene("teapots")):
        monkeypatch.setattr(renderer, "FLUSH_TRIANGLES", 10**9)
        off.renderer._list_scene = None
        whole = off.render(scene)
        assert not calls
        monkeypatch.setattr(renderer, "FLUSH_TRIANGLES", 1000)
        off.renderer._list_scene = None
        runs = off.render(scene)
        assert len(calls) >= 10
        assert np.array_equal(whole, runs)
        calls.clear()
