"""Why a picture is what it is, for a hint a student understands: causes the criteria can name.

``glScalef`` scales an object's normals by the inverse transpose of the modelview: a table top scaled
to 0.1 high gets normals 10 long, and without ``glEnable(GL_NORMALIZE)`` GL lights it ten times as bright
(the GL spec, 2.12.3 "Normal Transformation"; GL_RESCALE_NORMAL only fixes a uniform scale).
"""

from __future__ import annotations

import numpy as np

from ..lighting.transforms import transform_matrix
from ..scene import Scene

LONGER = 1.25  # a normal made this many times longer (or more) brightens the object visibly


def _normalized(scene: Scene, o) -> bool:
    own = getattr(o, "normalize", None)
    return bool(scene.state.normalize if own is None else own)


def scaled_unnormalized(scene: Scene) -> int | None:
    """The index of the lit object whose normals its transform lengthens most (at least :data:`LONGER`
    times) while GL_NORMALIZE is off; None if there is none."""
    if not scene.state.lighting:
        return None
    best, best_k = None, LONGER
    for i, o in enumerate(scene.objects):
        if _normalized(scene, o):
            continue
        m = transform_matrix(o.transform)[:3, :3]
        try:
            k = float(np.linalg.svd(np.linalg.inv(m).T, compute_uv=False).max())
        except np.linalg.LinAlgError:
            continue
        if k >= best_k:
            best, best_k = i, k
    return best
