"""Rendering: the fixed-function-emulating renderer, the world view's glyphs, headless output.

Never imports imgui.
"""

from .glyphs import WorldCamera, world_camera
from .renderer import Renderer, RenderError

__all__ = ["Renderer", "RenderError", "WorldCamera", "world_camera"]
