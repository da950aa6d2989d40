"""OBJ models in the window: the shipped ones, and the edit that puts one in the scene.

The Models menu (the screen view's right-click menu) lists :func:`shipped_models`;
File > Import model takes any .obj. Both go through :func:`use_model`: the model
replaces the selected object's shape, keeping its transforms and materials, as
Nate's Models menu swaps the model drawn; a scene with no object gets a new one.
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path

from ..geometry import object_model, shipped_models
from ..scene import Object, Scene
from .state import Edit

__all__ = ["shipped_models", "use_model"]


def use_model(scene: Scene, index: int, path: str | os.PathLike) -> tuple[Edit, tuple[str, ...]]:
    """The edit that draws the model at ``path`` as object ``index`` (appended when the
    scene has none), and the model's warnings (a missing .mtl).

    Raises
    ------
    tutor.geometry.GeometryError
        The file cannot be read as an OBJ model (one line, ``FILE:LINE: what``).
    """
    path = os.path.abspath(Path(path).expanduser())
    if not scene.objects:
        new = Object(shape="obj", args=(("path", path),))
        return Edit("objects", scene.objects, (new,)), object_model(new).warnings
    index = min(max(index, 0), len(scene.objects) - 1)
    old = scene.objects[index]
    keep = dict(old.args) if old.shape == "obj" else {}
    args = tuple((k, path if k == "path" else keep.get(k, v)) for k, v in Object(shape="obj").args)
    new = dataclasses.replace(old, shape="obj", args=args, vertices=(), normals=None, colors=None,
                              front_face="ccw")
    return Edit(f"objects[{index}]", old, new), object_model(new).warnings
