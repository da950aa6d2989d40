"""Rendering with no display: moderngl's standalone EGL context, to arrays and PNG files."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..scene import Scene
from .renderer import Renderer, RenderError


class NoGLError(RenderError):
    """No OpenGL 3.3 context could be made (no EGL, no Mesa, no GPU driver)."""


_CONTEXT = None


def standalone_context():
    """The process's headless GL context (made once): EGL, no display needed."""
    global _CONTEXT
    if _CONTEXT is None:
        import moderngl

        errors = []
        for kwargs in ({"backend": "egl"}, {}):
            try:
                _CONTEXT = moderngl.create_standalone_context(require=330, **kwargs)
                break
            except Exception as e:  # moderngl raises plain Exceptions here
                errors.append(f"{kwargs.get('backend', 'default')}: {e}")
        else:
            raise NoGLError(
                "no OpenGL 3.3 context could be created (" + "; ".join(errors) + "). "
                "Install Mesa's EGL and GL drivers (Debian: libegl-mesa0 libgl1-mesa-dri)."
            )
    else:
        # Current again on this thread: another context made current since (the test suite's
        # fixed-function oracle, tutor.bench.compat_gl, does) would otherwise take this one's draws.
        _CONTEXT.mglo.__enter__()
    return _CONTEXT


_PARKING = {}


def _parking_framebuffer(ctx):
    """A 1 x 1 framebuffer kept bound while others are released."""
    fbo = _PARKING.get(id(ctx))
    if fbo is None:
        fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((1, 1), components=4)])
        _PARKING[id(ctx)] = fbo
    return fbo


class Offscreen:
    """A renderer with its own color + depth framebuffer of one size."""

    def __init__(self, width: int, height: int, ctx=None) -> None:
        self.ctx = ctx or standalone_context()
        self.renderer = Renderer(self.ctx)
        self.fbo = self.ctx.framebuffer(
            color_attachments=[self.ctx.renderbuffer((width, height), components=4)],
            depth_attachment=self.ctx.depth_renderbuffer((width, height)),
        )
        self.size = (width, height)

    def render(self, scene: Scene, view: str = "screen", world_camera=None) -> np.ndarray:
        """The picture as an (H, W, 3) uint8 array, top row first."""
        self.renderer.draw(scene, self.fbo, view=view, world_camera=world_camera)
        data = self.fbo.read(components=3, alignment=1)
        w, h = self.size
        return np.frombuffer(data, dtype=np.uint8).reshape(h, w, 3)[::-1].copy()

    def release(self) -> None:
        self.renderer.release()
        # moderngl re-binds the last framebuffer used when it makes the next one;
        # bind a live one first, or that re-bind of a deleted name is an error.
        _parking_framebuffer(self.ctx).use()
        for att in self.fbo.color_attachments:
            att.release()
        self.fbo.depth_attachment.release()
        self.fbo.release()


def render_scene(scene: Scene, size: tuple[int, int] | None = None, view: str = "screen") -> np.ndarray:
    """Render ``scene`` headless at ``size`` (default: the scene's own size)."""
    w, h = size or scene.size
    off = Offscreen(w, h)
    try:
        return off.render(scene, view=view)
    finally:
        off.release()


def png_bytes(image: np.ndarray) -> bytes:
    """An (H, W, 3) uint8 image as the bytes of a PNG file."""
    import io

    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(image, "RGB").save(buf, format="PNG")
    return buf.getvalue()


def save_png(image: np.ndarray, path: str | Path) -> None:
    """Write an (H, W, 3) uint8 image as PNG, atomically."""
    from ..scene import atomic_write

    atomic_write(path, png_bytes(image))
