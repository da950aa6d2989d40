"""The GL state one object is drawn with: the scene's, with the object's own where it has one.

A program may change GL's state between two draws: glDisable(GL_LIGHTING) for a
sun drawn with glColor, glEnable(GL_LIGHT1) for one object only, glShadeModel or
glCullFace per object.  An :class:`~.model.Object` says so in its optional fields
``lighting``, ``lights`` (the ids of the lights on), ``shading`` and ``cull_face``
(None: the scene's).  :func:`object_scene` gives the scene as GL sees it while the
object is drawn, so everything that draws one scene-wide state (the program key,
the lights' uniforms, the exported C) draws each object by the same rules.

This module imports nothing of the tutor outside the scene.
"""

from __future__ import annotations

import dataclasses

from .model import Object, Scene

#: The Object fields that override the scene's GL state, in declaration order.
OVERRIDES = ("lighting", "lights", "shading", "cull_face")


def overrides(obj: Object) -> tuple:
    """The object's own state, (lighting, lights, shading, cull_face), None where it is the scene's."""
    return tuple(getattr(obj, name) for name in OVERRIDES)


def has_own_state(obj: Object) -> bool:
    return any(v is not None for v in overrides(obj))


def state_scene(scene: Scene, own: tuple) -> Scene:
    """``scene`` with the state ``own`` (as :func:`overrides` gives it) in place of its own: the
    scene itself when ``own`` overrides nothing, so that objects without state of their own
    share it."""
    lighting, lights, shading, cull_face = own
    if lighting is None and lights is None and shading is None and cull_face is None:
        return scene
    state = scene.state
    changes = {k: v for k, v in (("lighting", lighting), ("shading", shading), ("cull_face", cull_face))
               if v is not None and getattr(state, k) != v}
    # "per-pixel" is the scene's way of drawing smooth: an object's "smooth" keeps it
    if changes.get("shading") == "smooth" and state.shading == "per-pixel":
        del changes["shading"]
    new_lights = scene.lights
    if lights is not None:
        on = frozenset(lights)
        new_lights = tuple(L if L.enabled == (L.id in on) else dataclasses.replace(L, enabled=L.id in on)
                           for L in scene.lights)
    if not changes and new_lights == scene.lights:
        return scene
    return dataclasses.replace(scene, state=dataclasses.replace(state, **changes) if changes else state,
                               lights=new_lights)


def object_scene(scene: Scene, obj: Object) -> Scene:
    """The scene as GL sees it while ``obj`` is drawn."""
    return state_scene(scene, overrides(obj))


def check(scene: Scene) -> list[tuple[str, str]]:
    """(field path, what is wrong) for each object that enables a light the scene does not have, or
    asks for the wire form of a shape that has none."""
    ids = sorted(L.id for L in scene.lights)
    out = []
    for i, obj in enumerate(scene.objects):
        if obj.wire and obj.shape in ("triangles", "obj"):
            out.append((f"objects[{i}].wire", f"a {obj.shape} object has no glutWire form (the GLUT shapes have); "
                                              "polygon_mode = \"line\" draws its edges"))
        problem = draw_style_problem(obj)
        if problem is not None:
            out.append((f"objects[{i}].draw_style", problem))
        for light_id in obj.lights or ():
            if light_id not in ids:
                have = ", ".join(str(k) for k in ids) if ids else "none"
                out.append((f"objects[{i}].lights", f"{light_id} is not one of the scene's lights (their ids: {have})"))
    return out


def draw_style_problem(obj: Object) -> str | None:
    """What is wrong with the object's gluQuadricDrawStyle (draw_style), or None: only GLU's quadrics have
    one, and GLU_SILHOUETTE or GLU_POINT with GLU_FLAT normals is undefined for a sphere and a cylinder."""
    if obj.draw_style in (None, "fill"):
        return None
    if not obj.shape.startswith("glu_"):
        return f"only GLU's quadrics (glu_*) have a draw style; a {obj.shape} object is drawn by its own shape"
    if obj.draw_style in ("silhouette", "points") and obj.arg("quadric_normals") == "flat" and \
            obj.shape in ("glu_sphere", "glu_cylinder"):
        return (f"{obj.draw_style} with quadric_normals = \"flat\": GLU reads normal tables it never fills "
                "(undefined); take smooth or none")
    return None
