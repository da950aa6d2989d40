"""``tutor render SCENE --truth -o truth.png``: the ground truth as a picture.

The ray-cast ground truth (:mod:`tutor.accuracy.groundtruth`: the equation
per pixel on each shape's exact surface, the teapot's Bezier patches, an OBJ
model's own triangles) at the scene's size or ``--size``, rounded to 8 bits
as GL rounds.  It draws what the scene's camera sees (the screen view); the
world view's helper drawings (axes, light markers) have no truth.
"""

from __future__ import annotations

import numpy as np

from ..scene import Scene


def truth_image(scene: Scene, size: tuple[int, int] | None = None, view: str = "screen") -> np.ndarray:
    """The (H, W, 3) uint8 ground truth of ``scene``.  Raises :class:`tutor.render.RenderError` (as
    ``tutor render`` reports it) for the world view and for a scene the ground truth cannot trace
    (its :class:`tutor.accuracy.groundtruth.GroundTruthError` sentence)."""
    from ..render import RenderError
    from .groundtruth import GroundTruthError, ground_truth

    if view != "screen":
        raise RenderError(f"--truth draws the screen view only (the camera's), not --view {view}")
    try:
        return ground_truth(scene, size).image
    except GroundTruthError as e:
        raise RenderError(str(e)) from None
