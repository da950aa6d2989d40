"""Where a scene's objects are: world-space bounding boxes from each object's mesh and transforms, in the
rubric's frame (two horizontal axes and its up), the table found among them, and what the camera cuts.

Every box is of the transformed vertices themselves (the mesh the renderer draws: freeglut's solids as
tutor.geometry builds them), so a rotated teapot's box is its own, not a rotated box's.  No GL here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import geometry
from ..lighting.transforms import modelview, projection, transform_matrix
from ..scene import Scene


@dataclass(frozen=True)
class Box:
    """An axis-aligned box in the rubric's frame: coordinates (across, up, along)."""

    lo: np.ndarray
    hi: np.ndarray

    @property
    def size(self) -> np.ndarray:
        return self.hi - self.lo

    @property
    def center(self) -> np.ndarray:
        return (self.lo + self.hi) / 2.0

    @property
    def sides(self) -> tuple[float, float]:
        """The horizontal sides, shorter first."""
        a, b = float(self.size[0]), float(self.size[2])
        return (min(a, b), max(a, b))

    @property
    def height(self) -> float:
        return float(self.size[1])

    def over(self, point: np.ndarray, grow: float = 0.0) -> bool:
        """Whether ``point``'s horizontal position lies within this box's footprint (grown by ``grow``)."""
        return bool(self.lo[0] - grow <= point[0] <= self.hi[0] + grow and self.lo[2] - grow <= point[2] <= self.hi[2] + grow)


def frame(up) -> np.ndarray:
    """Rows: a horizontal axis, the unit up, the other horizontal axis (right-handed)."""
    u = np.asarray(up, dtype=np.float64)
    u = u / np.linalg.norm(u)
    a = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
    e1 = a - (a @ u) * u
    e1 /= np.linalg.norm(e1)
    return np.stack([e1, u, np.cross(e1, u)])


def world_points(scene: Scene, index: int) -> np.ndarray:
    """(N, 3) float64: the vertices of ``objects[index]`` in world space."""
    o = scene.objects[index]
    p = np.asarray(geometry.object_mesh(o).positions, dtype=np.float64)
    m = transform_matrix(o.transform)
    return p @ m[:3, :3].T + m[:3, 3]


def boxes(scene: Scene, up, rows: np.ndarray | None = None) -> list[Box | None]:
    """Each object's box in the rubric's frame (None for an object with no vertices); ``rows``: that
    frame's axes if not ``frame(up)``'s (tutor.grading.camera_steps)."""
    f = frame(up) if rows is None else rows
    out: list[Box | None] = []
    for i in range(len(scene.objects)):
        p = world_points(scene, i) @ f.T
        out.append(Box(p.min(axis=0), p.max(axis=0)) if len(p) else None)
    return out


@dataclass(frozen=True)
class Table:
    top: int        # the index of the top's object
    legs: tuple[int, ...]

    @property
    def parts(self) -> frozenset[int]:
        return frozenset((self.top, *self.legs))


def find_table(scene: Scene, bx: list, top_shapes, leg_shapes, flat: float, tall: float, tolerance: float) -> Table | None:
    """The table: of the flat objects of ``top_shapes`` (thickness at most ``flat`` times the shorter
    side), the one with the most legs under it (then the largest): objects of ``leg_shapes`` at least
    ``tall`` times as high as wide, standing below the top, reaching it within ``tolerance`` times the
    top's longer side, under its footprint.  None when no object is a flat top."""
    best, best_key = None, None
    for i, o in enumerate(scene.objects):
        b = bx[i]
        if o.shape not in top_shapes or b is None or b.sides[0] <= 0.0 or b.height > flat * b.sides[0]:
            continue
        tol = tolerance * b.sides[1]
        legs = tuple(j for j, q in enumerate(scene.objects) if j != i and q.shape in leg_shapes and bx[j] is not None
                     and _leg_of(bx[j], b, tall, tol))
        key = (len(legs), b.sides[0] * b.sides[1])
        if best_key is None or key > best_key:
            best, best_key = Table(i, legs), key
    return best


def _leg_of(leg: Box, top: Box, tall: float, tol: float) -> bool:
    return (leg.height >= tall * leg.sides[1] and top.lo[1] - tol <= leg.hi[1] <= top.hi[1] + tol
            and leg.lo[1] < top.lo[1] - tol and top.over(leg.center, tol))


SIDES = ("left", "right", "bottom", "top", "near", "far")


def cut_sides(scene: Scene, index: int, margin: float = 0.0) -> tuple[float, tuple[str, ...]]:
    """(the share of the object's vertices outside the first frame, the sides of the view volume they
    leave by): each vertex through the scene's modelview and projection at its window size, outside when
    behind the eye or past a clip plane (x and y past ``1 - margin`` of the half-width)."""
    o = scene.objects[index]
    p = np.asarray(geometry.object_mesh(o).positions, dtype=np.float64)
    if not len(p):
        return 0.0, ()
    w, h = scene.size
    m = projection(scene.camera, w, h) @ modelview(scene, o)
    c = np.c_[p, np.ones(len(p))] @ m.T
    cw = c[:, 3]
    k = 1.0 - margin
    tests = (c[:, 0] < -k * cw, c[:, 0] > k * cw, c[:, 1] < -k * cw, c[:, 1] > k * cw, c[:, 2] < -cw, c[:, 2] > cw)
    behind = cw <= 0.0
    out = behind.copy()
    for t in tests:
        out |= t
    sides = tuple(s for s, t in zip(SIDES, tests) if np.any(t & ~behind)) + (("behind",) if behind.any() else ())
    return float(out.mean()), sides
