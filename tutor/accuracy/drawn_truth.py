"""The truth of the meshes as drawn: every object's own triangles, lit per pixel (for checking shading).

:func:`tutor.accuracy.groundtruth.ground_truth` draws each shape's exact
surface, so a picture's difference from it is the tessellation's error plus
the shading's.  :func:`drawn_truth` draws instead the very mesh the renderer
draws (:func:`tutor.geometry.object_mesh`: freeglut's sphere of those slices,
freeglut's 8 x 8 teapot, the OBJ model), each pixel's ray meeting its
triangles (:mod:`tutor.accuracy.meshcast`) with the corner normals blended
as per-pixel shading blends them (:func:`tutor.accuracy.obj_truth.blend_normals`)
and the equation (:func:`tutor.lighting.shade`, numpy) evaluated there: what
a ``per-pixel`` render must show, within GL's rasterization, so that the
shading alone is measured (``tests/test_truth.py`` compares every preset).
Everything else (depth, culling, two-sided lighting, clip planes) is the
ground truth's own code.  Nothing here needs GL.
"""

from __future__ import annotations

import contextvars
from contextlib import contextmanager

from ..scene import Scene

DRAWN = contextvars.ContextVar("drawn_meshes", default=False)


@contextmanager
def drawn_meshes():
    """Within the block, :func:`tutor.accuracy.groundtruth.ground_truth` casts the drawn meshes."""
    token = DRAWN.set(True)
    try:
        yield
    finally:
        DRAWN.reset(token)


def drawn_truth(scene: Scene, size: tuple[int, int] | None = None):
    """The :class:`tutor.accuracy.groundtruth.GroundTruth` of ``scene``'s meshes as the renderer draws them."""
    from .groundtruth import ground_truth

    with drawn_meshes():
        return ground_truth(scene, size)


def candidates(scene: Scene, index: int, o_obj, d_obj):
    """The candidates of ``scene.objects[index]``'s drawn mesh (see :mod:`tutor.accuracy.obj_truth`)."""
    import numpy as np

    from ..geometry import object_mesh, object_model
    from ..lighting import transforms
    from .obj_truth import mesh_candidates, triangle_parts

    obj = scene.objects[index]
    mesh = object_mesh(obj)
    parts = triangle_parts(obj, object_model(obj)) if obj.shape == "obj" else None
    mv = np.ascontiguousarray(transforms.modelview(scene, obj), dtype=np.float64)
    return mesh_candidates(scene, obj, mesh, parts, mv, scene.camera.perspective is not None, o_obj, d_obj)
