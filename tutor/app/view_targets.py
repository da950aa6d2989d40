"""The views' GPU side: one framebuffer + texture per view, re-rendered only when needed.

A view is re-drawn when one of its inputs changed: the (immutable) scene
object, the view's size, the world camera, the term shown or the inspector's
arrows.  An idle app therefore draws nothing.  The panels only see texture
names (``UiState.textures``); all GL is here.
"""

from __future__ import annotations

import moderngl
import numpy as np

from ..lighting import transforms
from ..render import Renderer, WorldCamera, world_camera
from ..render.glyphs import ALL_GLYPHS
from ..render.uniforms import mat4_bytes
from ..shaders.variants import TERMS, line_sources


class Target:
    """A color texture + depth renderbuffer framebuffer of one size."""

    def __init__(self, ctx: moderngl.Context, size: tuple[int, int]) -> None:
        self.ctx = ctx
        self.size = size
        self.texture = ctx.texture(size, 4)
        self.texture.filter = (moderngl.LINEAR, moderngl.LINEAR)
        self.depth = ctx.depth_renderbuffer(size)
        self.fbo = ctx.framebuffer(color_attachments=[self.texture], depth_attachment=self.depth)

    def release(self) -> None:
        self.fbo.release()
        self.texture.release()
        self.depth.release()

    def read(self) -> np.ndarray:
        """The picture as (H, W, 3) uint8, top row first."""
        w, h = self.size
        data = self.fbo.read(components=3, alignment=1)
        return np.frombuffer(data, dtype=np.uint8).reshape(h, w, 3)[::-1].copy()


class Views:
    """The screen and world views of one GL context."""

    def __init__(self, ctx: moderngl.Context) -> None:
        self.ctx = ctx
        self.renderer = Renderer(ctx)
        self.targets: dict[str, Target] = {}
        self._keys: dict[str, tuple] = {}
        self.renders = {"screen": 0, "world": 0}
        vs, fs = line_sources()
        self._line_prog = ctx.program(vertex_shader=vs, fragment_shader=fs)
        self._arrow_vbo = ctx.buffer(reserve=64 * 7 * 4)
        self._arrow_vao = ctx.vertex_array(self._line_prog, [(self._arrow_vbo, "3f 4f", "in_position", "in_color")])
        self.last_error = ""

    def _target(self, name: str, size: tuple[int, int]) -> Target:
        size = (max(1, int(size[0])), max(1, int(size[1])))
        t = self.targets.get(name)
        if t is None or t.size != size:
            if t is not None:
                self.ctx.screen.use()  # never release the bound framebuffer
                t.release()
            t = self.targets[name] = Target(self.ctx, size)
            self._keys.pop(name, None)
        return t

    def update(self, scene, sizes: dict[str, tuple[int, int]], wcam: WorldCamera | None,
               term: str = "all", arrows: np.ndarray | None = None, show: frozenset = ALL_GLYPHS) -> dict[str, int]:
        """Re-draw the views whose inputs changed; their texture names by view (``show``: the
        world view's glyphs)."""
        out = {}
        drew = False
        term = term if term in TERMS else "all"
        show = ALL_GLYPHS if show is None else show
        for name in ("screen", "world"):
            size = sizes.get(name)
            if size is None or size[0] < 2 or size[1] < 2:
                continue
            target = self._target(name, size)
            cam = (wcam or world_camera(scene)) if name == "world" else None
            arrow_key = None if arrows is None or name != "world" else arrows.tobytes()
            key = (scene, target.size, cam, term, arrow_key, show if name == "world" else None)
            old = self._keys.get(name)
            if old is None or old[0] is not scene or old[1:] != key[1:]:
                self._draw(name, scene, target, cam, term, arrows if name == "world" else None, show)
                self._keys[name] = key
                self.renders[name] += 1
                drew = True
            out[name] = target.texture.glo
        if drew:
            self.ctx.screen.use()
            self.ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        return out

    def _draw(self, name, scene, target, cam, term, arrows, show=ALL_GLYPHS) -> None:
        kwargs = {}
        if name == "world":
            kwargs["world_camera"] = cam
            kwargs["show"] = show
        if term != "all":
            kwargs["term"] = term
        try:
            self.renderer.draw(scene, target.fbo, view=name, **kwargs)
            self.last_error = ""
        except Exception as e:  # a scene the renderer refuses: show it, keep running
            target.fbo.use()
            target.fbo.clear(0.3, 0.0, 0.0, 1.0)
            self.last_error = f"{name} view: {e}"
        if arrows is not None and len(arrows):
            w, h = target.size
            mvp = cam.projection(w, h) @ cam.view()
            self._line_prog["u_mvp"].write(mat4_bytes(mvp))
            data = np.ascontiguousarray(arrows[:64], dtype="f4")
            self._arrow_vbo.write(data.tobytes())
            self.ctx.disable(moderngl.DEPTH_TEST)
            self._arrow_vao.render(moderngl.LINES, vertices=len(data))

    def forget_unused(self, scene) -> None:
        self.renderer.forget_unused_meshes(scene)

    def gpu_objects(self) -> dict[str, int]:
        s = dict(self.renderer.stats())
        s["targets"] = len(self.targets)
        return s

    def release(self) -> None:
        self.ctx.screen.use()
        for t in self.targets.values():
            t.release()
        self.targets.clear()
        self.renderer.release()
        self._arrow_vao.release()
        self._arrow_vbo.release()
        self._line_prog.release()


def arrow_lines(scene, pick, shading, scale: float) -> np.ndarray:
    """Line segments (world coordinates, 7 floats a vertex) for N, L, H (R with the lecture's Phong
    specular model) at the picked point."""
    inv_view = np.linalg.inv(transforms.view_matrix(scene.camera))
    p_eye = np.append(shading.p_eye[0], 1.0)
    p = (inv_view @ p_eye)[:3]
    rows = []

    def seg(vec_eye, color, length=1.0):
        v = inv_view[:3, :3] @ np.asarray(vec_eye, dtype=np.float64)
        n = np.linalg.norm(v)
        if n < 1e-12:
            return
        q = p + v / n * scale * length
        rows.append([*p, *color])
        rows.append([*q, *color])
        # a small arrowhead
        side = np.cross(v / n, [0.0, 1.0, 0.0])
        if np.linalg.norm(side) < 1e-6:
            side = np.cross(v / n, [1.0, 0.0, 0.0])
        side = side / np.linalg.norm(side) * scale * 0.08
        back = q - v / n * scale * 0.15
        for s in (side, -side):
            rows.append([*q, *color])
            rows.append([*(back + s), *color])

    terms = shading.front_terms if pick.front_facing or shading.back_terms is None else shading.back_terms
    if terms is not None:
        seg(terms.n_eye[0], (1.0, 1.0, 0.2, 1.0))
        for lt in terms.lights:
            seg(lt.l_eye[0], (1.0, 0.55, 0.1, 1.0), 1.2)
            if lt.specular_model == "phong":  # the lecture's R = 2 (N.L) N - L instead of GL's H
                n, l_eye = terms.n_eye[0], lt.l_eye[0]
                seg(2.0 * float(n @ l_eye) * n - l_eye, (1.0, 0.4, 1.0, 1.0), 0.8)
            else:
                seg(lt.h_eye[0], (0.3, 0.9, 1.0, 1.0), 0.8)
    else:
        seg(shading.n_eye[0], (1.0, 1.0, 0.2, 1.0))
    return np.array(rows, dtype="f4").reshape(-1, 7)
