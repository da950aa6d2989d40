"""High-DPI screens: window coordinates, framebuffer pixels and the UI's scale.

Two things differ between systems (hello_imgui's "Handling screens with high DPI"):

- On a Retina Mac (and on Linux with a scaled display) a window coordinate is several
  framebuffer pixels: the framebuffer is twice the window (``io.display_framebuffer_scale`` is
  (2, 2)).  imgui lays out in window coordinates; a view's picture drawn at its size in window
  coordinates would be magnified, and blurred, twice.  So each view renders at its size in
  framebuffer pixels (:func:`view_pixels`), and a click, taken in window coordinates, becomes
  the same fraction of the view (:func:`view_uv`): picking needs no scale at all.
- On Windows at 150% a window coordinate is one pixel, and glfw's content scale is 1.5:
  hello_imgui turns it into ``dpi_window_size_factor`` and scales the fonts
  (``style.font_scale_dpi``, rasterized at that size by imgui's dynamic atlas) and the widgets.
  Fonts are loaded at their nominal size (:func:`font_size` is what they are drawn at).

No imgui here: pure functions of sizes and scales.
"""

from __future__ import annotations

import math


def framebuffer_scale(window_size: tuple[float, float], framebuffer_size: tuple[float, float]) -> tuple[float, float]:
    """Framebuffer pixels per window coordinate, in x and y (1 where the window has no size yet)."""
    return tuple(f / w if w > 0 and f > 0 else 1.0 for w, f in zip(window_size, framebuffer_size))


def view_pixels(size: tuple[float, float], scale: tuple[float, float]) -> tuple[int, int]:
    """A view ``size`` window coordinates large, in framebuffer pixels (at least 1 x 1)."""
    return tuple(max(1, int(round(n * s))) for n, s in zip(size, scale))


def view_uv(point: tuple[float, float], origin: tuple[float, float], size: tuple[float, float]) -> tuple[float, float]:
    """A point in window coordinates as a fraction of the view at ``origin``, ``size`` (v down):
    the same fraction of its picture whatever the picture's resolution."""
    return ((point[0] - origin[0]) / size[0], (point[1] - origin[1]) / size[1])


def uv_pixel(uv: tuple[float, float], pixels: tuple[int, int]) -> tuple[int, int]:
    """The (column, row from the top) of the picture's pixel under ``uv``."""
    return tuple(min(n - 1, max(0, math.floor(f * n))) for f, n in zip(uv, pixels))


def font_size(nominal: float, dpi_window_size_factor: float) -> float:
    """The size (in window coordinates) a font loaded at ``nominal`` is drawn at: hello_imgui scales it
    by the DPI factor (Windows, Linux: the content scale; macOS: 1) and imgui rounds it to a whole
    size (15 at 150% is 23).  imgui rasterizes it at this times the framebuffer scale (Retina: 2),
    so it is sharp there too."""
    return float(math.floor(nominal * dpi_window_size_factor + 0.5))
