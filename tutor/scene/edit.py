"""Read and replace one field of a scene by its path, as the file names it.

Paths are the ones that validation messages and the code panel use:
``light_model.ambient``, ``lights[1].spot_cutoff``, ``lights[0].diffuse[2]``,
``objects[0].slices`` (a GLUT argument), ``objects[2].material.diffuse[0]``
(an inline material), ``materials.wood.diffuse``.  ``set_path`` returns a new
scene; the old one is untouched (undo keeps it).

``lights[i]`` is the i-th entry of ``scene.lights`` (not GL_LIGHTi); use
:meth:`Scene.light` to find a light by id.
"""

from __future__ import annotations

import dataclasses
import functools
import re
from typing import Any

from .model import Object, Scene

_TOKEN = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)|\[(\d+)\]")
#: a name, then any number of ``.name`` and ``[index]``: ``lights[0].diffuse[2]``
_PATH = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*|\[\d+\])*")


@functools.lru_cache(maxsize=4096)
def _parse(path: str) -> tuple[str | int, ...]:
    """The keys of a path (cached: the code panel looks up every number's field)."""
    if not _PATH.fullmatch(path):
        raise KeyError(f"bad field path {path!r}: expected a name, then .name or [index] parts, "
                       f"as in 'lights[0].diffuse[2]'")
    return tuple(name if name else int(index) for name, index in _TOKEN.findall(path))


def _get(node: Any, key: str | int) -> Any:
    if isinstance(key, int):
        return node[key]
    if isinstance(node, Object) and key in node.arg_dict:
        return node.arg(key)
    if isinstance(node, tuple) and node and isinstance(node[0], tuple) and len(node[0]) == 2 and isinstance(node[0][0], str):
        # a (name, value) table such as Scene.materials
        for name, value in node:
            if name == key:
                return value
        raise KeyError(key)
    if not dataclasses.is_dataclass(node) or key not in _field_names(node):
        raise KeyError(key)
    return getattr(node, key)


def _field_names(node: Any) -> frozenset[str]:
    return _type_field_names(type(node))


@functools.lru_cache(maxsize=None)
def _type_field_names(cls: type) -> frozenset[str]:
    return frozenset(f.name for f in dataclasses.fields(cls))


def _set(node: Any, key: str | int, value: Any) -> Any:
    if isinstance(key, int):
        items = list(node)
        items[key] = value
        return tuple(items)
    if isinstance(node, Object) and key in node.arg_dict:
        return dataclasses.replace(node, args=tuple((k, value if k == key else v) for k, v in node.args))
    if isinstance(node, tuple):
        if key not in (name for name, _ in node):
            raise KeyError(key)
        return tuple((name, value if name == key else v) for name, v in node)
    if not dataclasses.is_dataclass(node) or key not in _field_names(node):
        raise KeyError(key)
    return dataclasses.replace(node, **{key: value})


def get_path(scene: Scene, path: str) -> Any:
    """The value at ``path``; KeyError or IndexError if there is none."""
    node: Any = scene
    for key in _parse(path):
        node = _get(node, key)
    return node


def set_path(scene: Scene, path: str, value: Any) -> Scene:
    """A copy of ``scene`` with the field at ``path`` replaced by ``value``.

    The value is stored as given (no validation here: the app validates an
    edit before applying it, see :func:`tutor.scene.io.scene_from_dict`).
    """
    keys = _parse(path)
    if not keys:
        raise KeyError("empty field path")
    chain = [scene]
    for key in keys[:-1]:
        chain.append(_get(chain[-1], key))
    new = value
    for node, key in zip(reversed(chain), reversed(keys)):
        if isinstance(key, int) and isinstance(new, int) and not isinstance(new, bool) and isinstance(node, tuple) and node and isinstance(node[0], float):
            new = float(new)
        new = _set(node, key, new)
    return new
