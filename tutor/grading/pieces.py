"""A table drawn as one object: the separate pieces of a glBegin/glEnd object.

A student may draw the whole table, top and legs, between one ``glBegin(GL_QUADS)`` and its ``glEnd``:
import-c reads that as one ``triangles`` object, whose box is top and legs at once.  Here such an object
is split into its pieces, the sets of triangles that share vertex positions (exactly: positions are
compared as the floats the program gave), and the table is looked for among the pieces as among objects
(:func:`tutor.grading.placement.find_table`, its rules unchanged).  A piece found as the top or a leg
names its object.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import geometry
from ..lighting.transforms import transform_matrix
from ..scene import Scene
from . import placement

SPLIT_SHAPES = ("triangles",)
MAX_PIECES = 64  # more pieces than this: the object is taken whole (a mesh, not a few boxes)


def piece_labels(indices: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """(M,) int: for each triangle the piece it belongs to (triangles sharing a vertex position are one piece)."""
    _, vertex = np.unique(np.asarray(positions, dtype=np.float32), axis=0, return_inverse=True)
    vertex = vertex.reshape(-1)
    parent = np.arange(int(vertex.max()) + 1 if len(vertex) else 0)

    def root(a: int) -> int:
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for tri in vertex[np.asarray(indices, dtype=np.int64)]:
        ra = root(int(tri[0]))
        for b in tri[1:]:
            rb = root(int(b))
            if rb != ra:
                parent[rb] = ra
    tris = vertex[np.asarray(indices, dtype=np.int64)]
    roots = np.array([root(int(t[0])) for t in tris], dtype=np.int64)
    return np.unique(roots, return_inverse=True)[1].reshape(-1)


def piece_boxes(scene: Scene, index: int, rows: np.ndarray) -> list[placement.Box]:
    """The boxes (in the frame of ``rows``) of ``objects[index]``'s pieces; one box when it is one piece."""
    mesh = geometry.object_mesh(scene.objects[index])
    idx = np.asarray(mesh.indices, dtype=np.int64)
    if not len(idx):
        return []
    labels = piece_labels(idx, mesh.positions)
    m = transform_matrix(scene.objects[index].transform)
    p = np.asarray(mesh.positions, dtype=np.float64) @ m[:3, :3].T + m[:3, 3]
    p = p @ rows.T
    out = []
    for k in range(int(labels.max()) + 1):
        q = p[idx[labels == k].reshape(-1)]
        out.append(placement.Box(q.min(axis=0), q.max(axis=0)))
    return out


@dataclass(frozen=True)
class _Shape:
    shape: str


@dataclass(frozen=True)
class _Entries:
    objects: tuple


def find_table(scene: Scene, bx: list, rows: np.ndarray, top_shapes, leg_shapes, flat: float, tall: float,
               tolerance: float) -> tuple[placement.Table | None, placement.Box | None]:
    """(the table, its top's box): as :func:`placement.find_table` with each object of
    :data:`SPLIT_SHAPES` of 2..:data:`MAX_PIECES` pieces standing as its pieces."""
    owner, boxes_ = [], []
    for i, o in enumerate(scene.objects):
        split = piece_boxes(scene, i, rows) if o.shape in SPLIT_SHAPES and bx[i] is not None else []
        for b in split if 1 < len(split) <= MAX_PIECES else [bx[i]]:
            owner.append(i)
            boxes_.append(b)
    entries = _Entries(tuple(_Shape(scene.objects[i].shape) for i in owner))
    t = placement.find_table(entries, boxes_, top_shapes, leg_shapes, flat, tall, tolerance)
    if t is None:
        return None, None
    return placement.Table(owner[t.top], tuple(owner[j] for j in t.legs)), boxes_[t.top]
