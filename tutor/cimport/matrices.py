"""The matrices of the matrix calls the importer records (float64, column vectors; the calls in tutor.scene.matrices).

The importer keeps every matrix call as an operation (so that a scene's
transforms come back exactly as written) and also multiplies them out here,
for what it must compute: a light or a clip plane set under a transform the
scene has no place for.
"""

from __future__ import annotations

import numpy as np

from ..scene.matrices import frustum, look_at, ortho, perspective, rotate, scale, translate


def of_op(op: tuple) -> np.ndarray:
    """The matrix of one recorded operation ``(kind, values)``."""
    kind, v = op
    if kind == "matrix":
        return np.asarray(v, dtype=float).reshape(4, 4).T  # GL's column-major order
    if kind == "look_at":
        return look_at(v[0:3], v[3:6], v[6:9])
    return {"translate": translate, "rotate": rotate, "scale": scale, "ortho": ortho, "frustum": frustum,
            "perspective": perspective}[kind](*v)


def safe_inverse(m: np.ndarray) -> np.ndarray | None:
    try:
        return np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return None
