"""Values GL accepts but whose result the specification leaves undefined.

A scene holding one loads, renders and exports: these are warnings, not
problems.  ``tutor check`` prints them, and the window shows them beside the
field.  Each names the field path, as a :class:`Problem` does; the messages are
English (``tutor check``'s), marked for the window's catalog, which shows them
translated.
"""

from __future__ import annotations

from .fields import N_
from .io import Problem
from .model import Scene


def warnings(scene: Scene) -> list[Problem]:
    """Every field of ``scene`` whose value GL accepts but the specification does not define the result of."""
    out: list[Problem] = []
    for i, light in enumerate(scene.lights):
        if light.spot and not any(light.spot_direction):
            out.append(Problem(f"lights[{i}].spot_direction", N_("is [0, 0, 0]: GL normalizes the spot direction, "
                               "dividing by zero, so the spot factor is undefined (the specification does not say)")))
        if light.directional and not any(light.position[:3]):
            out.append(Problem(f"lights[{i}].position", N_("is [0, 0, 0, 0]: a directional light with no direction; "
                               "GL normalizes it, dividing by zero, so its diffuse and specular terms are undefined")))
    for i, obj in enumerate(scene.objects):
        for j, t in enumerate(obj.transform):
            if t.kind == "rotate" and t.values[0] != 0.0 and not any(t.values[1:]):
                out.append(Problem(f"objects[{i}].transform[{j}].rotate", N_("has the axis [0, 0, 0]: the "
                                   "specification leaves glRotate about no axis undefined (Mesa and the tutor skip it)")))
        if scene.state.normalize and obj.normals is not None:
            k = next((k for k, n in enumerate(obj.normals) if not any(n)), None)
            if k is not None:
                out.append(Problem(f"objects[{i}].normals[{k}]", N_("is [0, 0, 0] under GL_NORMALIZE: GL divides it by "
                                   "its length, 0, so the lighting there is undefined")))
    return out


def warnings_at(found: list[Problem], path: str) -> list[str]:
    """Of the warnings ``found``, those about the field ``path`` or a part of it
    (``lights[0].spot_direction[2]``), for the field's tooltip."""
    return [w.message for w in found if path == w.path or path.startswith(w.path + "[")]
