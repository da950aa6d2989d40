"""The models the screen view's right-click menu offers, and what picking one does to the scene.

:func:`model_entries` is the one list of them.  Today it is GLUT's solids;
the OBJ models (shape "obj", another branch) are to be added there.  No imgui here.
"""

from __future__ import annotations

import dataclasses

from ..scene import Object, Scene
from ..scene.model import SHAPE_ARGS
from .state import Edit


@dataclasses.dataclass(frozen=True)
class ModelEntry:
    """One item of the Models menu: its label, and the object's shape and arguments (GLUT's
    defaults for the arguments not given)."""

    label: str
    shape: str
    args: tuple[tuple[str, float | int], ...] = ()


# Sizes that fit the lightmaterial / lightposition views where GLUT's default is larger.
_SIZES: dict[str, tuple[tuple[str, float | int], ...]] = {"teapot": (("size", 0.6),)}


def model_entries() -> tuple[ModelEntry, ...]:
    """The Models menu, in order.

    OBJ MODELS GO HERE: the OBJ branch appends one ModelEntry per shipped
    model (shape "obj", its path and options as the object's arguments).
    """
    glut = tuple(ModelEntry(f"glutSolid{''.join(w.capitalize() for w in name.split('_'))}", name, _SIZES.get(name, ()))
                 for name in SHAPE_ARGS if name != "triangles")
    return glut


def model_edit(scene: Scene, index: int, entry: ModelEntry) -> Edit:
    """Replace ``objects[index]``'s shape by ``entry`` (its transforms, materials and color kept);
    with no objects, add one."""
    if not scene.objects:
        return Edit("objects", scene.objects, (Object(shape=entry.shape, args=entry.args),))
    index = min(max(index, 0), len(scene.objects) - 1)
    obj = scene.objects[index]
    new = dataclasses.replace(obj, shape=entry.shape, args=entry.args, vertices=(), normals=None, colors=None,
                              front_face=None)  # None: the shape's own winding (cw for the teapot)
    return Edit(f"objects[{index}]", obj, new)
