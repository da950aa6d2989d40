"""How much of an object the camera sees: an id picture of the first frame (lighting off, each object drawn
in its own exact color, so every pixel names the object in front there), against the same object drawn alone.

Unlit, GL draws an object's glColor as it is; with one 8-bit red/green pair per object (index + 1; 0 is the
cleared background) the picture is exact on every pixel.  The renderer draws it (tutor.lessons.scoring's
painter), so what is hidden is what the tutor's picture hides.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..scene import Scene

ID_SIDE = 256  # the id picture: the scene's aspect, its longer side at most this many pixels


def _ids(scene: Scene, keep: int | None) -> Scene:
    objects = []
    for i, o in enumerate(scene.objects):
        if keep is not None and i != keep:
            continue
        n = i + 1
        objects.append(dataclasses.replace(o, color=((n % 256) / 255.0, (n // 256) / 255.0, 0.0, 1.0),
                                           colors=None if o.shape == "triangles" else o.colors))
    return dataclasses.replace(scene, objects=tuple(objects), clear_color=(0.0, 0.0, 0.0, 1.0),
                               state=dataclasses.replace(scene.state, lighting=False, color_material=None))


def id_picture(painter, scene: Scene, keep: int | None = None) -> np.ndarray:
    """(H, W) int: at each pixel the index + 1 of the object in front (0: none); only ``keep`` if given."""
    w, h = scene.size
    k = min(1.0, ID_SIDE / max(w, h))
    size = (max(8, round(w * k)), max(8, round(h * k)))
    p = painter.picture(_ids(scene, keep), size).astype(np.int64)
    return p[:, :, 0] + 256 * p[:, :, 1]


def visible_share(painter, scene: Scene, index: int, whole: np.ndarray | None = None) -> tuple[float, int]:
    """(the share of the pixels ``objects[index]`` covers alone that it still covers in the whole frame,
    the pixels it covers alone)."""
    whole = id_picture(painter, scene) if whole is None else whole
    alone = int((id_picture(painter, scene, index) == index + 1).sum())
    if alone == 0:
        return 0.0, 0
    return float((whole == index + 1).sum()) / alone, alone
