"""export-c's calls for the scene's fog and depth function: glEnable(GL_FOG), glFog*, glDepthFunc.

GL's defaults write nothing (a scene without fog, with GL_LESS, is exported as before); any
other value writes every glFog parameter, each number a span of its scene field.
"""

from __future__ import annotations

from ..scene.fields import described, info
from ..scene.model import Fog, State


def fog_and_depth_lines(scene) -> list:
    """init()'s glDepthFunc and fog calls (an empty list for GL's defaults)."""
    from .emit import _call, _enable, _f, _join, _t  # emit imports this module; its builders are its own

    lines = []
    st = scene.state
    if st.depth_func != State().depth_func:
        lines.append(_call("glDepthFunc", info(State, "depth_func").gl_choice(st.depth_func)))
    fog = scene.fog
    if fog == Fog():
        return lines
    for d in described(Fog):
        value = getattr(fog, d.name)
        if d.info.call == "glEnable":
            lines.append(_enable(d.info.gl, value))
        elif d.info.kind == "choice":
            lines.append(_call(d.info.call, d.info.gl, d.info.gl_choice(value)))
        elif d.info.kind == "color":
            nums = [_f(v, f"fog.{d.name}[{k}]") for k, v in enumerate(value)]
            lines.append([_t("{ GLfloat fog_color[] = { ")] + _join(nums) +
                         [_t(f" }}; {d.info.call}({d.info.gl}, fog_color); }}")])
        else:
            lines.append(_call(d.info.call, d.info.gl, _f(value, f"fog.{d.name}")))
    return lines
