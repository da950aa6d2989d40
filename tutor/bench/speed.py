"""Benchmark: the tutor's renderer against Mesa's fixed-function pipeline (prints figures).

    tutor bench speed [--frames N] [--size WxH] [SCENE ...]

For each scene (default: every preset and two stress scenes, a 64 x 64 and a
256 x 256 sphere under 8 lights of mixed types) it draws, in one process and
one GL context, interleaved frame by frame:

* **ours**: ``Renderer.draw`` (the fixed-function-emulating programs);
* **fixed**: Mesa's fixed-function pipeline drawing the same geometry (the
  same freeglut-identical meshes) from a display list, so that the time is
  Mesa's, not PyOpenGL's;
* **pass**: a pass-through program (transform only, normal as color) drawing
  the same vertex buffers: the limit of any shader.

Each frame is timed from the clear to glFinish.  It prints the median ms per
frame of each, the ratios ours/fixed and ours/pass (medians of the paired
per-frame ratios), and the Python share of our frame (the time in
``Renderer.draw`` outside the draw calls).  Goals (issue 4): ours/fixed <= 1.0
on every scene, ours/pass <= 1.5 on the 256 x 256 stress scene, Python's
share under 1 ms.

llvmpipe's per-frame buffers sometimes go through mmap/munmap, which slows
every renderer alike; the benchmark re-runs itself with GLIBC_TUNABLES set to
keep them in the heap (see shared pitfalls), unless --no-tunables.
"""

from __future__ import annotations

import dataclasses
import os
import statistics
import subprocess
import sys
import time

import numpy as np

TUNABLES = "glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=1073741824:glibc.malloc.top_pad=67108864"

PASS_VS = """#version 330 core
uniform mat4 u_mvp;
in vec3 in_position;
in vec3 in_normal;
out vec3 v_n;
void main() { gl_Position = u_mvp * vec4(in_position, 1.0); v_n = in_normal; }
"""
PASS_FS = """#version 330 core
in vec3 v_n;
out vec4 frag_color;
void main() { frag_color = vec4(abs(v_n), 1.0); }
"""


def stress_scene(slices: int):
    """A sphere of slices x slices under 8 lights: directional, point, spot, attenuated, both frames
    (presets/bench/stress.toml)."""
    from ..scene import load_scene, presets, set_path

    scene = load_scene(presets.bench_scene_path("stress"))
    for arg in ("slices", "stacks"):
        scene = set_path(scene, f"objects[0].{arg}", slices)
    return dataclasses.replace(scene, title=f"stress: sphere {slices} x {slices}, 8 lights")


def _scenes(names: list[str]):
    from ..scene import load_scene, presets

    if not names:
        names = presets.scene_names() + ["stress64", "stress256"]
    out = []
    for name in names:
        if name.startswith("stress"):
            out.append((name, stress_scene(int(name[6:] or 64))))
        else:
            out.append((name, load_scene(name)))
    return out


class _PassThrough:
    """The same vertex buffers through a transform-only program: the limit of any shader."""

    def __init__(self, ctx, renderer) -> None:
        self.ctx, self.renderer = ctx, renderer
        self.prog = ctx.program(vertex_shader=PASS_VS, fragment_shader=PASS_FS)
        self._scene = None
        self._items: list = []

    def draw(self, scene, fbo) -> None:
        import moderngl

        from ..lighting import transforms
        from ..render.renderer import render_flushed
        from ..render.uniforms import mat4_bytes

        w, h = fbo.size
        if scene is not self._scene:  # prepared once, as the renderer prepares its draw list
            proj = transforms.projection(scene.camera, w, h)
            self._items = [(self.renderer.gpu_mesh(o).vao(self.ctx, self.prog), mat4_bytes(proj @ transforms.modelview(scene, o)),
                            self.renderer.gpu_mesh(o).count // 3) for o in scene.objects]
            self._scene = scene
        fbo.use()
        fbo.clear(*scene.clear_color, depth=1.0)
        self.ctx.enable(moderngl.DEPTH_TEST) if scene.state.depth_test else self.ctx.disable(moderngl.DEPTH_TEST)
        mvp = self.prog["u_mvp"]
        unflushed = 0
        for vao, m, triangles in self._items:
            mvp.write(m)
            unflushed = render_flushed(vao, triangles, unflushed)  # flushed as the renderer flushes


def _per_pixel_ms(ctx, renderer, scene, fbo, frames: int) -> float:
    """Median ms of ``frames`` draws of ``scene`` as it is set (the first 3 not counted)."""
    pp = []
    for f in range(frames):
        ctx.finish()
        t0 = time.perf_counter()
        renderer.draw(scene, fbo)
        ctx.finish()
        if f >= 3:
            pp.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(pp)


def _interleaved(ctx, renderer, runs: dict, frames: int) -> tuple[dict[str, list[float]], list[float]]:
    """Each run's ms per frame over ``frames`` rounds (after 5 warm-up rounds), the runs taking
    turns in a rotating order; and our renderer's Python time (its frame less its GL calls)."""
    times: dict[str, list[float]] = {k: [] for k in runs}
    python_ms = []
    for f in range(frames + 5):
        order = list(runs)[f % 3:] + list(runs)[: f % 3]
        for k in order:
            ctx.finish()
            t0 = time.perf_counter()
            if k == "ours":
                renderer.gl_seconds = 0.0
            runs[k]()
            t1 = time.perf_counter()
            ctx.finish()
            t2 = time.perf_counter()
            if f >= 5:  # the first frames warm caches up
                times[k].append((t2 - t0) * 1e3)
                if k == "ours":
                    python_ms.append((t1 - t0 - renderer.gl_seconds) * 1e3)
    return times, python_ms


def run(frames: int, size: tuple[int, int], names: list[str]) -> int:
    import moderngl

    from ..render.renderer import Renderer
    from .compat_gl import compat_context, moderngl_on_current
    from .fixed_function import FixedFunctionFrame

    GL, GLU = compat_context()
    ctx = moderngl_on_current()
    w, h = size
    fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((w, h))], depth_attachment=ctx.depth_renderbuffer((w, h)))
    renderer = Renderer(ctx)
    passthrough = _PassThrough(ctx, renderer)
    print(f"tutor bench speed: {w} x {h}, {frames} frames per renderer, interleaved; median ms per frame")
    print(f"GL: {ctx.info['GL_RENDERER']} / {ctx.info['GL_VERSION']}; GLIBC_TUNABLES {'set' if os.environ.get('GLIBC_TUNABLES') else 'not set'}")
    print(f"{'scene':16s} {'tris':>8s} {'ours':>8s} {'fixed':>8s} {'pass':>8s} {'ours/fixed':>11s} {'ours/pass':>10s} {'python':>8s}")
    worst = 0.0
    per_pixel_notes = []
    for name, scene in _scenes(names):
        if scene.state.shading == "per-pixel":
            # GL 1.x cannot shade per pixel: compare like with like (the per-vertex
            # equivalent, which is what the C export draws), and time per-pixel apart.
            per_pixel_scene = scene
            scene = dataclasses.replace(scene, state=dataclasses.replace(scene.state, shading="smooth"))
            pp = _per_pixel_ms(ctx, renderer, per_pixel_scene, fbo, frames // 4 + 3)
            per_pixel_notes.append(f"{name}: per-pixel (as the preset is set) {pp:.2f} ms")
            name += "*"
        ff = FixedFunctionFrame(GL, GLU, scene, w, h)
        tris = sum(renderer.gpu_mesh(o).count // 3 for o in scene.objects)

        def ours():
            renderer.draw(scene, fbo)

        def fixed():
            fbo.use()
            fbo.clear(*scene.clear_color, depth=1.0)
            ff.draw()
            ctx.disable(moderngl.DEPTH_TEST)  # leave moderngl's state as it thinks it is

        def passing():
            passthrough.draw(scene, fbo)

        times, python_ms = _interleaved(ctx, renderer, {"ours": ours, "fixed": fixed, "pass": passing}, frames)
        med = {k: statistics.median(v) for k, v in times.items()}
        r_fixed = statistics.median(np.array(times["ours"]) / np.array(times["fixed"]))
        r_pass = statistics.median(np.array(times["ours"]) / np.array(times["pass"]))
        worst = max(worst, r_fixed)
        print(f"{name:16s} {tris:8d} {med['ours']:8.2f} {med['fixed']:8.2f} {med['pass']:8.2f} "
              f"{r_fixed:11.2f} {r_pass:10.2f} {statistics.median(python_ms):8.3f}")
        ff.release()
        renderer.forget_unused_meshes(scene)
    if per_pixel_notes:
        print("* set to per-pixel shading, which GL 1.x cannot do: timed here per vertex, as the C export draws it;")
        for note in per_pixel_notes:
            print("  " + note)
    print(f"worst ours/fixed: {worst:.2f} (goal <= 1.0); compiles: {renderer.compiles}")
    return 0


def main(argv: list[str] | None = None) -> int:
    from ..cliargs import Parser, int_arg, parse_size

    ap = Parser(prog="tutor bench speed", description=__doc__.splitlines()[0])
    ap.add_argument("scenes", nargs="*", metavar="SCENE", help="preset names or files; stress64, stress256")
    ap.add_argument("--frames", type=int_arg(1, 100_000), default=200, help="1..100,000 (default 200)")
    ap.add_argument("--size", type=parse_size, default=(800, 600))
    ap.add_argument("--no-tunables", action="store_true", help="do not re-run with GLIBC_TUNABLES set")
    args = ap.parse_args(argv)
    if not args.no_tunables and not os.environ.get("GLIBC_TUNABLES"):
        env = {**os.environ, "GLIBC_TUNABLES": TUNABLES}
        cmd = [sys.executable, "-m", "tutor.bench.speed", *(argv if argv is not None else sys.argv[1:])]
        return subprocess.call(cmd, env=env)
    return run(args.frames, args.size, args.scenes)


if __name__ == "__main__":
    raise SystemExit(main())
