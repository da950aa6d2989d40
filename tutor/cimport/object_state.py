"""Each object's own GL state, from the state GL had at its draw (tutor.scene.object_state).

The scene keeps the state of one draw (build.py: the first lit object's; its shade model,
culling and lights on as display() leaves them, :func:`scene_world`); an object
drawn under other state of the kinds an Object can hold (GL_LIGHTING, the lights
enabled, glShadeModel, glCullFace with GL_CULL_FACE) says so in its own fields.  The
scene's lights are every light enabled at any draw: the chosen draw's lights, and
after them each light first enabled at a later draw, as GL had it there.
"""

from __future__ import annotations

import dataclasses

from ..scene.model import State
from .gl import Draw

#: The GL state an Object holds of its own (build.py's warning about one state leaves it out).
OWN_STATE_KEYS = ("lighting", "shading")
OWN_ENABLES = ("GL_CULL_FACE",)


def _lit(world: dict) -> bool:
    return bool(world["state"].get("lighting", False))


def lights_on(world: dict) -> tuple[int, ...]:
    return tuple(sorted(k for k, ls in world["lights"].items() if ls.fields.get("enabled", False)))


def cull(world: dict) -> str:
    return world["cull_mode"] if "GL_CULL_FACE" in world["enabled"] else "none"


def scene_world(chosen: dict, end: dict) -> dict:
    """The scene's GL state: the chosen draw's (build.py), with the shade model, the culling and the
    lights on as display() leaves them (the state between draws: export-c's program gives the
    scene's back after each object with state of its own, so its import gives the same scene)."""
    world = dict(chosen, state=dict(chosen["state"]), enabled=set(chosen["enabled"]), cull_mode=end["cull_mode"])
    default = State().shading
    world["state"]["shading"] = end["state"].get("shading", default)
    (world["enabled"].add if "GL_CULL_FACE" in end["enabled"] else world["enabled"].discard)("GL_CULL_FACE")
    lights = {}
    for k, ls in chosen["lights"].items():
        on = end["lights"][k].fields.get("enabled", False) if k in end["lights"] else ls.fields.get("enabled", False)
        lights[k] = dataclasses.replace(ls, fields={**ls.fields, "enabled": on})
    world["lights"] = lights
    return world


def union_lights(draws: list[Draw], chosen: dict) -> dict:
    """id -> LightState: the chosen world's lights, then each light enabled only at a later draw."""
    lights = dict(chosen["lights"])
    for d in draws:
        if _lit(d.world):
            for k in lights_on(d.world):
                lights.setdefault(k, d.world["lights"][k])
    return lights


def own_state(d: Draw, chosen: dict) -> dict:
    """The Object fields that give ``d`` the state GL drew it with, where the scene's (``chosen``) differs."""
    w = d.world
    out: dict = {}
    if _lit(w) != _lit(chosen):
        out["lighting"] = _lit(w)
    if _lit(w) and lights_on(w) != lights_on(chosen):
        out["lights"] = lights_on(w)
    default = State().shading
    if w["state"].get("shading", default) != chosen["state"].get("shading", default):
        out["shading"] = w["state"].get("shading", default)
    if cull(w) != cull(chosen):
        out["cull_face"] = cull(w)
    return out


def drawing(d: Draw, warn) -> dict:
    """The Object fields of how ``d`` is drawn: glutWire* (``wire``), gluQuadricDrawStyle (``draw_style``)
    and glPolygonMode (``polygon_mode``, where both faces are drawn as lines; a GLUT or GLU shape's faces
    in fill and line, one each: ``polygon_mode`` for the front and ``polygon_mode_back``; other modes warn
    and are drawn filled)."""
    out: dict = {"wire": True} if d.wire else {}
    if d.draw_style != "fill":
        out["draw_style"] = d.draw_style
    modes = d.polygon_mode or {"front": "fill", "back": "fill"}
    if modes["front"] == modes["back"] == "line":
        if d.shape != "lines":  # lines are no polygons (polygons drawn as their outlines are lines already)
            out["polygon_mode"] = "line"
    elif d.shape not in ("triangles", "lines") and not d.wire and d.draw_style == "fill" and \
            {modes["front"], modes["back"]} == {"fill", "line"}:
        if modes["front"] == "line":  # one mode per face: drawn in two culled passes (tutor.render.polygon_faces)
            out["polygon_mode"] = "line"
        out["polygon_mode_back"] = modes["back"]
    elif modes != {"front": "fill", "back": "fill"}:
        warn(d.line, f"glPolygonMode: front faces {modes['front']}, back faces {modes['back']}; the tutor draws "
                     "both faces of an object alike, GL_LINE or GL_FILL: drawn filled")
    return out
