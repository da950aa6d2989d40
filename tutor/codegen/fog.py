"""export-c's calls for the scene's fog and depth function: glEnable(GL_FOG), glFog*, glDepthFunc.

GL's defaults write nothing (a scene without fog, with GL_LESS, is exported as before); any
other value writes every glFog parameter.  The calls are plain data, each argument an enum's
name, a :class:`Number` or a :class:`Floats` array, with the scene field it shows; emit.py
writes them as C.
"""

from __future__ import annotations

from typing import NamedTuple

from ..scene.fields import described, info
from ..scene.model import Fog, State


class Number(NamedTuple):
    value: float
    field: str


class Floats(NamedTuple):
    """A GLfloat array declared in a block of its own around the call: ``{ GLfloat name[] = {...}; call; }``."""

    name: str
    values: tuple
    field: str


def fog_and_depth_calls(scene) -> list[tuple[str, tuple]]:
    """init()'s glDepthFunc and fog calls as (function, arguments) (none for GL's defaults)."""
    calls: list[tuple[str, tuple]] = []
    st = scene.state
    if st.depth_func != State().depth_func:
        calls.append(("glDepthFunc", (info(State, "depth_func").gl_choice(st.depth_func),)))
    fog = scene.fog
    if fog == Fog():
        return calls
    for d in described(Fog):
        value = getattr(fog, d.name)
        if d.info.call == "glEnable":
            calls.append(("glEnable" if value else "glDisable", (d.info.gl,)))
        elif d.info.kind == "choice":
            calls.append((d.info.call, (d.info.gl, d.info.gl_choice(value))))
        elif d.info.kind == "color":
            calls.append((d.info.call, (d.info.gl, Floats("fog_color", value, f"fog.{d.name}"))))
        else:
            calls.append((d.info.call, (d.info.gl, Number(value, f"fog.{d.name}"))))
    return calls
