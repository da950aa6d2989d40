"""glPolygonMode with a mode of its own for the back faces, drawn as GL draws it: two passes with culling.

GL rasterizes each polygon in the mode of the face it turns to the eye.  Core
GL has only one glPolygonMode for both faces, so an object whose front and back
faces differ (``Object.polygon_mode`` for the front, ``polygon_mode_back`` for
the back) is drawn twice: its front faces alone (back faces culled) in the
front's mode, then its back faces alone (front faces culled) in the back's.
Measured on this machine's Mesa: a program drawing glPolygonMode(GL_FRONT,
GL_LINE) + glPolygonMode(GL_BACK, GL_FILL) and the same program drawing the
two culled passes give the same window, pixel for pixel (tests/test_lines_points.py
checks the tutor's render against such a window).

The object's own culling still holds: a face it culls is not drawn in either pass.
"""
from __future__ import annotations

#: cull_face -> the faces GL draws
_DRAWN = {"none": ("front", "back"), "back": ("front",), "front": ("back",), "front_and_back": ()}


def face_passes(front_mode: str | None, back_mode: str | None, cull_face: str) -> list[tuple[str, bool]] | None:
    """The passes, (the cull face of the pass, wireframe), that draw an object with ``front_mode`` on its
    front faces and ``back_mode`` on its back ones (None: fill; ``back_mode`` None: as the front), culling
    ``cull_face``; None where the two faces are drawn alike (one ordinary draw)."""
    front = front_mode or "fill"
    back = front if back_mode is None else back_mode
    if front == back:
        return None
    culls = {"front": "back", "back": "front"}  # the face drawn -> the face culled in its pass
    passes = [(culls[face], (front if face == "front" else back) == "line") for face in _DRAWN[cull_face]]
    return sorted(passes, key=lambda p: not p[1])  # the lines first
