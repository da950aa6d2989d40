"""The window's default layout: how wide the views, the command panel and the editors start.

The command panel is given the width of the widest code line of the scene the
window opens on (its comments wrap to the panel, see ``panels/code.py``), as
far as the views and the editors keep their smallest useful widths; the views
and the editors share what is left.  "Why this color" sits under the code, as
wide as it.  :func:`docking_splits` turns the numbers into hello_imgui's splits.
"""

from __future__ import annotations

from ..codegen import snippet_text
from ..scene import Scene

# Renamed when the default layout changes: hello_imgui keeps a saved layout per name in
# layout.ini, and one saved by an older tutor would be restored over the new default.
NAME = "tutor-2"
CODE_CHAR_PX = 8.0  # Inconsolata at 16 px: every character is half an em wide
CODE_MARGIN_PX = 40.0  # the window's padding and the scroll bar
MIN_VIEWS_PX = 300.0
MIN_EDITORS_PX = 330.0
MAX_EDITORS_PX = 460.0  # beyond this the code panel takes the width
VIEWS_SHARE = 0.52  # of what the code leaves, the views' part (the editors get the rest)
INSPECTOR_RATIO = 0.42  # of the center column's height
LESSONS_RATIO = 0.45  # of the right column's height: the Lessons panel above the editors


def code_columns(scene: Scene) -> int:
    """The widest line of the scene's code that is not a comment, in characters."""
    lines = [line for line in snippet_text(scene).splitlines() if not line.lstrip().startswith("/*")]
    return max(map(len, lines), default=0)


def column_widths(width: float, columns: int) -> tuple[float, float, float]:
    """(views, code, editors) in pixels for a window ``width`` wide and code ``columns`` wide."""
    want = columns * CODE_CHAR_PX + CODE_MARGIN_PX
    rest = max(width - want, MIN_VIEWS_PX + MIN_EDITORS_PX)
    views = max(MIN_VIEWS_PX, rest * VIEWS_SHARE)
    editors = min(max(MIN_EDITORS_PX, rest - views), MAX_EDITORS_PX)
    return views, width - views - editors, editors


def split_ratios(width: float, scene: Scene) -> tuple[float, float]:
    """The docking splits' ratios: the views' share of the window, then the editors' share of
    what the views leave."""
    views, code, editors = column_widths(width, code_columns(scene))
    return views / width, editors / (code + editors)


def docking_splits(width: float, scene: Scene) -> list:
    """hello_imgui's splits: the views left (the world view under the screen view), the
    editors right, "Why this color" under the code."""
    from imgui_bundle import hello_imgui, imgui

    views, editors = split_ratios(width, scene)
    return [
        hello_imgui.DockingSplit("MainDockSpace", "LeftSpace", imgui.Dir.left, views),
        hello_imgui.DockingSplit("LeftSpace", "WorldSpace", imgui.Dir.down, 0.5),
        hello_imgui.DockingSplit("MainDockSpace", "RightSpace", imgui.Dir.right, editors),
        hello_imgui.DockingSplit("MainDockSpace", "InspectorSpace", imgui.Dir.down, INSPECTOR_RATIO),
        hello_imgui.DockingSplit("RightSpace", "LessonSpace", imgui.Dir.up, LESSONS_RATIO),
    ]
