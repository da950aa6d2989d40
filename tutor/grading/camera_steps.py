"""The rubric's frame when the program's camera is in the objects' transforms.

A student who sets the camera with ``glTranslatef`` + ``glRotatef`` on the modelview (no ``gluLookAt``)
has import-c read those calls as the first steps of every object's transform: the scene's "world" is then
the eye's frame, and the rubric's up (the world's) is tilted in it.  The steps every object shares, from
the first, while they are translations and rotations (a rigid motion: a camera, or a whole scene turned),
are taken as the camera's: the rubric's axes are those steps' rotation of its own.  A scene whose objects
share no rotation keeps the rubric's axes as they are.
"""

from __future__ import annotations

import numpy as np

from ..lighting.transforms import transform_matrix
from ..scene import Scene

RIGID = ("translate", "rotate")


def shared_rigid_steps(scene: Scene) -> tuple:
    """The longest run of translate/rotate steps every object's transform starts with (() for no objects)."""
    lists = [tuple(o.transform) for o in scene.objects]
    if not lists:
        return ()
    out = []
    for steps in zip(*lists):
        first = steps[0]
        if first.kind not in RIGID or any(s != first for s in steps[1:]):
            break
        out.append(first)
    return tuple(out)


def axes(scene: Scene, frame_rows: np.ndarray) -> np.ndarray:
    """``frame_rows`` (the rubric's three axes, one a row) carried by the objects' shared rigid steps."""
    r = transform_matrix(shared_rigid_steps(scene))[:3, :3]
    return frame_rows @ r.T
