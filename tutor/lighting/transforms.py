"""The scene's matrices: its projection, viewing transform and modelview (float64, column vectors).

GL's matrix calls themselves (translate, rotate, scale, look_at, ortho,
perspective) are written once, in tutor.scene.matrices, and are named here
too for the callers of ``transforms.translate`` and the like.  A transform
list applies in order, like the GL calls that follow gluLookAt.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from ..scene.matrices import look_at, ortho, perspective, rotate, scale, translate  # noqa: F401 (GL's calls, kept here by name)
from ..scene.model import Camera, Object, Scene, Transform


def widened_ortho(box, width: int, height: int) -> tuple[float, ...]:
    """The lecture's reshape(): widen the ortho box to the viewport's aspect.

    For w <= h, bottom and top are multiplied by h/w, else left and right by
    w/h: ``glOrtho(-1.5, 1.5, -1.5*h/w, 1.5*h/w, ...)`` in the lecture, and
    ``gluOrtho2D(0, 30, 0, 30*h/w)`` in the redbook's smooth.c, both come out
    of the same rule.
    """
    left, right, bottom, top, near, far = box
    if width <= height:
        k = height / width
        return (left, right, bottom * k, top * k, near, far)
    k = width / height
    return (left * k, right * k, bottom, top, near, far)


def projection(camera: Camera, width: int, height: int) -> np.ndarray:
    """The projection matrix the scene's reshape() sets for a width x height viewport."""
    if camera.perspective is not None:
        p = camera.perspective
        return perspective(p.fovy, width / height, p.near, p.far)
    return ortho(*widened_ortho(camera.ortho_box(), width, height))


def frozen_cache(fn):
    """Cache a one-argument pure function of frozen (hashable) values; the matrices
    it returns are read-only, so a caller cannot change the cached copy.  Dragging
    one number builds a new scene that shares every other part, so the same
    camera and transform lists come back frame after frame."""

    def frozen(arg):
        m = fn(arg)
        m.flags.writeable = False
        return m

    cached = functools.lru_cache(maxsize=512)(frozen)

    @functools.wraps(fn)
    def wrapper(arg):
        try:
            return cached(arg)
        except TypeError:  # not hashable (a list from a caller): compute it
            return fn(arg)

    return wrapper


@frozen_cache
def view_matrix(camera: Camera) -> np.ndarray:
    """The viewing transform: gluLookAt, or the identity when there is none."""
    la = camera.look_at
    return np.eye(4) if la is None else look_at(la.eye, la.center, la.up)


@frozen_cache
def transform_matrix(steps: tuple[Transform, ...]) -> np.ndarray:
    """The product of an object's transform list, in order (first call leftmost)."""
    m = np.eye(4)
    for t in steps:
        if t.kind == "translate":
            m = m @ translate(*t.values)
        elif t.kind == "rotate":
            m = m @ rotate(*t.values)
        elif t.kind == "scale":
            m = m @ scale(*t.values)
        else:
            raise ValueError(f"unknown transform {t.kind!r}")
    return m


def modelview(scene: Scene, obj: Object) -> np.ndarray:
    """The modelview matrix in force when the object is drawn."""
    return view_matrix(scene.camera) @ transform_matrix(obj.transform)
