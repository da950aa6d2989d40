"""How close a student's picture is to the target's: the share of pixels within 2/255.

Both scenes are drawn by the tutor's own renderer (headless, or in the window's
GL context) at one size made from the scene's (its longer side
:data:`SCORE_SIDE` pixels), so the score does not depend on the window.  The
pixels counted are those where either picture shows something: where both
show the clear color exactly, nothing was drawn and nothing can differ, and a
small object on a large background would otherwise always score near 1.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..render.headless import Offscreen
from ..scene import Scene

TOLERANCE = 2  # of 255, per channel
SCORE_SIDE = 192


def score_size(scene: Scene, side: int = SCORE_SIDE) -> tuple[int, int]:
    """The picture size for scoring ``scene``: its aspect, its longer side ``side`` pixels."""
    w, h = scene.size
    k = side / max(w, h)
    return max(8, round(w * k)), max(8, round(h * k))


class Painter:
    """Pictures of scenes, whole or one term of the equation, at the scoring size (one framebuffer a size)."""

    def __init__(self, ctx=None) -> None:
        self.ctx = ctx
        self._off: dict[tuple[int, int], Offscreen] = {}

    def picture(self, scene: Scene, size: tuple[int, int], term: str = "all") -> np.ndarray:
        """(H, W, 3) uint8, top row first."""
        off = self._off.get(size)
        if off is None:
            off = self._off[size] = Offscreen(size[0], size[1], ctx=self.ctx)
        off.renderer.draw(scene, off.fbo, term=term)
        w, h = size
        data = off.fbo.read(components=3, alignment=1)
        return np.frombuffer(data, dtype=np.uint8).reshape(h, w, 3)[::-1].copy()

    def release(self) -> None:
        for off in self._off.values():
            off.release()
        self._off.clear()


def drawn_mask(a: np.ndarray, b: np.ndarray, clear: tuple[float, ...]) -> np.ndarray:
    """(H, W) bool: where either picture is not the clear color."""
    bg = np.round(np.clip(np.asarray(clear[:3], dtype=np.float64), 0.0, 1.0) * 255.0).astype(np.int16)
    return (np.abs(a.astype(np.int16) - bg).max(axis=2) > 0) | (np.abs(b.astype(np.int16) - bg).max(axis=2) > 0)


def differs(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(H, W) bool: pixels more than :data:`TOLERANCE` apart in some channel."""
    return np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2) > TOLERANCE


@dataclass(frozen=True)
class Match:
    """A comparison: the score, the pixels counted, and the mask of those that differ."""

    score: float
    counted: int
    differ: np.ndarray  # (H, W) bool


def compare(student: np.ndarray, target: np.ndarray, clear: tuple[float, ...]) -> Match:
    mask = drawn_mask(student, target, clear)
    bad = differs(student, target) & mask
    counted = int(mask.sum())
    score = 1.0 if counted == 0 else 1.0 - float(bad.sum()) / counted
    return Match(score, counted, bad)


def score(painter: Painter, student: Scene, target: Scene) -> Match:
    """The student's scene against the target, at the target's scoring size."""
    size = score_size(target)
    return compare(painter.picture(student, size), painter.picture(target, size), target.clear_color)
