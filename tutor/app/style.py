"""The window's backgrounds: opaque wherever a window can lie over another, and no fill for a panel
docked in the main dock space, which lies over nothing but the window's own clear.

On a software renderer every pixel imgui fills costs: the docked panels' backgrounds together
cover the whole window (about 4 ms a frame at 1280 x 800 on llvmpipe here, the floor's
3 to 5 times, see README).  The window is cleared to the window background's colour (alpha 1),
so a panel docked in the main dock space is told not to fill its background
(``WindowFlags_.no_background``): what is behind it is that very colour, and the pixels are
the same.  Every other window keeps an opaque background (alpha 1): the floating ones (Help,
a panel the user undocked or docked into a floating node), popups, menus, modals, tooltips,
the status bar.  A child region of a window draws nothing of its own when its colour is its
window's: it lies over its window's opaque background, or the window's clear.

The main dock space itself fills nothing either: hello_imgui's default dock-space flag
(``PassthruCentralNode``) has imgui fill the window background over the whole dock space, under
the panels; ``App._runner_params`` turns it off.  A dock node left empty (every panel dragged out
of it) fills nothing and shows the window's clear, as the window showing nothing (the floor of
``tutor --frames --stats``) does.

Which panels are docked is read each frame before they are drawn (after imgui's NewFrame has
carried out last frame's docking and undocking requests).
"""

from __future__ import annotations

from imgui_bundle import hello_imgui, imgui

NO_BACKGROUND = int(imgui.WindowFlags_.no_background)
#: the backgrounds made opaque: windows (floating, modal, the status bar) and popups (menus, tooltips)
OPAQUE = (imgui.Col_.window_bg, imgui.Col_.popup_bg)


def setup(default_style, runner_params) -> imgui.ImVec4:
    """Apply hello_imgui's default style, then make the backgrounds opaque; returns a copy of the
    default style's window background as it was (for ``tutor --frames --stats``' "bare" window)."""
    default_style()
    style = imgui.get_style()
    bg = style.color_(imgui.Col_.window_bg)
    default = imgui.ImVec4(bg.x, bg.y, bg.z, bg.w)  # a copy: `bg` is the style's own
    for col in OPAQUE:
        c = style.color_(col)
        style.set_color_(col, imgui.ImVec4(c.x, c.y, c.z, 1.0))
    empty = style.color_(imgui.Col_.docking_empty_bg)  # an empty dock node shows the window's clear
    style.set_color_(imgui.Col_.docking_empty_bg, imgui.ImVec4(empty.x, empty.y, empty.z, 0.0))
    child = style.color_(imgui.Col_.child_bg)
    if (child.x, child.y, child.z) == (default.x, default.y, default.z):
        style.set_color_(imgui.Col_.child_bg, imgui.ImVec4(child.x, child.y, child.z, 0.0))
    runner_params.imgui_window_params.background_color = imgui.ImVec4(default.x, default.y, default.z, 1.0)
    return default


def in_main_dock_space(label: str) -> bool:
    """Whether the window ``label`` is docked in the main dock space (not floating, not in a
    floating dock node of its own)."""
    window = imgui.internal.find_window_by_name(label)
    node = window.dock_node if window is not None else None
    if node is None:
        return False
    while node.parent_node is not None:
        node = node.parent_node
    return node.is_dock_space()


def update_docked_backgrounds(runner_params) -> int:
    """Set ``no_background`` on each dockable window docked in the main dock space and clear it on
    the others; returns how many windows changed (the list is written back only then)."""
    windows = runner_params.docking_params.dockable_windows
    changed = 0
    for w in windows:
        want = in_main_dock_space(w.label)
        if want != bool(w.imgui_window_flags & NO_BACKGROUND):
            w.imgui_window_flags = w.imgui_window_flags ^ NO_BACKGROUND
            changed += 1
    if changed:
        runner_params.docking_params.dockable_windows = windows
    return changed


def current_runner_params(fallback):
    try:
        return hello_imgui.get_runner_params()
    except Exception:  # not running
        return fallback
