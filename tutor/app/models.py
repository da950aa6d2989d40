""""The models the screen view's right-click menu offers, and what picking one does to the scene.

:func:`model_entries` is the one list of them: GLUT's solids and GLU's quadrics, then the OBJ
models the tutor ships (:func:`tutor.geometry.shipped_models`).  File > Import
model takes any .obj through :func:`use_model`, which reads it first so that a
bad file is one message and the scene stays.  No imgui here.
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path

from ..geometry import object_model, shipped_models
from ..scene import Object, Scene
from ..scene.model import SHAPE_ARGS, ArgValue
from ..scene.quadrics import GLU_CALLS
from .state import Edit


@dataclasses.dataclass(frozen=True)
class ModelEntry:
    """One item of the Models menu: its label, and the object's shape and arguments (GLUT's
    defaults for the arguments not given)."""

    label: str
    shape: str
    args: tuple[tuple[str, ArgValue], ...] = ()


# Sizes that fit the lightmaterial / lightposition views where GLUT's default is larger.
_SIZES: dict[str, tuple[tuple[str, float | int], ...]] = {"teapot": (("size", 0.6),)}


def model_entries() -> tuple[ModelEntry, ...]:
    """The Models menu, in order: GLUT's solids, then the shipped OBJ models (by file name)."""
    glut = tuple(ModelEntry(GLU_CALLS.get(name, f"glutSolid{''.join(w.capitalize() for w in name.split('_'))}"), name,
                            _SIZES.get(name, ()))
                 for name in SHAPE_ARGS if name not in ("triangles", "obj", "lines"))  # GLU's quadrics named by their call
    return glut + tuple(ModelEntry(f"{name}.obj", "obj", (("path", str(path)),)) for name, path in shipped_models())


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


def use_model(scene: Scene, index: int, path: str | os.PathLike) -> tuple[Edit, tuple[str, ...]]:
    """File > Import model: the edit that draws the .obj at ``path`` as ``objects[index]`` (as
    :func:`model_edit` does), and the model's warnings (a missing .mtl).

    Raises
    ------
    tutor.geometry.GeometryError
        The file cannot be read as an OBJ model (one line, ``FILE:LINE: what``).
    """
    path = os.path.abspath(Path(path).expanduser())
    edit = model_edit(scene, index, ModelEntry(os.path.basename(path), "obj", (("path", path),)))
    new = edit.new[0] if edit.path == "objects" else edit.new
    return edit, object_model(new).warnings
