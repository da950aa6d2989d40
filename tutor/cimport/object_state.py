"""Each object's own GL state, from the state GL had at its draw (tutor.scene.object_state).

The scene keeps the state of one draw (build.py: the first lit object's); an object
drawn under other state of the kinds an Object can hold (GL_LIGHTING, the lights
enabled, glShadeModel, glCullFace with GL_CULL_FACE) says so in its own fields.  The
scene's lights are every light enabled at any draw: the chosen draw's lights, and
after them each light first enabled at a later draw, as GL had it there.
"""

from __future__ import annotations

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
