"""The GL calls that draw one object with its own state (tutor.scene.object_state) and give the
scene's back after it: glEnable/glDisable of GL_LIGHTING and of the lights, glShadeModel,
glCullFace with GL_CULL_FACE, and glPolygonMode.  Each call is (function, argument, ...) in text; emit.py writes them."""

from __future__ import annotations

from ..scene import Object, Scene
from ..scene.fields import info
from ..scene.model import State
from ..scene.object_state import object_scene


def _state_calls(state: State, lights: dict[int, bool], old: State, old_lights: dict[int, bool]) -> list[tuple]:
    """The calls that take GL from ``old`` (and the lights on in ``old_lights``) to ``state``."""
    calls: list[tuple] = []
    if state.lighting != old.lighting:
        calls.append(("glEnable" if state.lighting else "glDisable", "GL_LIGHTING"))
    for light_id in sorted(lights):
        if lights[light_id] != old_lights[light_id]:
            calls.append(("glEnable" if lights[light_id] else "glDisable", f"GL_LIGHT{light_id}"))
    shading = info(State, "shading")
    if shading.gl_choice(state.shading) != shading.gl_choice(old.shading):
        calls.append(("glShadeModel", shading.gl_choice(state.shading)))
    if state.cull_face != old.cull_face:
        cull = info(State, "cull_face")
        if state.cull_face == "none":
            calls.append(("glDisable", cull.gl))
        else:
            calls.append(("glCullFace", cull.gl_choice(state.cull_face)))
            if old.cull_face == "none":
                calls.append(("glEnable", cull.gl))
    return calls


def calls(scene: Scene, obj: Object) -> tuple[list[tuple], list[tuple]]:
    """(the calls before ``obj`` is drawn, the calls after it that restore the scene's state)."""
    line = [("glPolygonMode", "GL_FRONT_AND_BACK", "GL_LINE")] if obj.polygon_mode == "line" else []
    if obj.polygon_mode_back not in (None, obj.polygon_mode or "fill"):  # a mode for each face
        line = [("glPolygonMode", "GL_FRONT", "GL_LINE" if obj.polygon_mode == "line" else "GL_FILL"),
                ("glPolygonMode", "GL_BACK", "GL_LINE" if obj.polygon_mode_back == "line" else "GL_FILL")]
    fill = [("glPolygonMode", "GL_FRONT_AND_BACK", "GL_FILL")] if line else []
    seen = object_scene(scene, obj)
    if seen is scene:
        return line, fill
    on = {L.id: L.enabled for L in scene.lights}
    on_here = {L.id: L.enabled for L in seen.lights}
    return (_state_calls(seen.state, on_here, scene.state, on) + line,
            fill + _state_calls(scene.state, on, seen.state, on_here))


def own_per_pixel(scene: Scene, obj: Object) -> bool:
    """Whether ``obj`` is shaded per pixel by its own shading in a scene that is not (the exported C draws it
    smooth, as the scene-wide per-pixel, and says so)."""
    return obj.shading == "per-pixel" and scene.state.shading != "per-pixel"
