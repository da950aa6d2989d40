"""import-c's fog: glEnable(GL_FOG) (kept with the other enables), glFog[fi]v?, glHint(GL_FOG_HINT).

A mixin of :class:`tutor.cimport.gl.GL`: each call is decoded here, checked as GL checks it (a
negative density is GL_INVALID_VALUE, a mode not linear/exp/exp2 GL_INVALID_ENUM: warned and
ignored), and applied through ``GL.do`` so that a display list records it.  ``GL.fog`` holds the
[fog] fields the program set, by name; build.py makes the scene's Fog from them.
"""

from __future__ import annotations

from ..scene.fields import described
from ..scene.model import Fog
from .values import f32

#: glFogiv's colors, as GL maps a signed integer color component to 0..1 (the largest GLint is 1.0).
_INT_COLOR_SCALE = 2147483647.0


class FogCalls:
    """The fog calls of the GL state machine (``self`` is a :class:`~tutor.cimport.gl.GL`)."""

    fog: dict

    def fog_call(self, name: str, args: list, line: int):
        from .gl import NAMES, enum_name

        pname, value = args
        names = NAMES.get(pname, set())
        d = next((d for d in described(Fog) if d.info.gl in names and d.info.call != "glEnable"), None)
        if d is None:
            what = "GL_FOG_INDEX is color-index mode" if "GL_FOG_INDEX" in names else "not a fog parameter"
            self.warn(line, f"{name}({enum_name(pname)}): {what}, not modelled by the tutor; ignored")
            return
        vector = name.endswith("v")
        if d.info.kind == "color":
            if not vector:
                self.warn(line, f"{name} cannot set the color {d.info.gl} (GL_INVALID_ENUM); ignored")
                return
            scale = _INT_COLOR_SCALE if name.startswith("glFogi") else 1.0
            self.do(self.fog.__setitem__, d.name, tuple(f32(x / scale) for x in self.vector(value, 4, name)))
            return
        x = self.vector(value, 1, name)[0] if vector else self.number(value, name)
        if d.info.kind == "choice":
            mode = next((v for v, gl in d.info.choices if gl in NAMES.get(int(x), set())), None) \
                if float(x).is_integer() else None
            if mode is None:
                self.warn(line, f"{name} {d.info.gl}: {enum_name(x)} is not GL_LINEAR, GL_EXP or GL_EXP2 "
                                "(GL_INVALID_ENUM); ignored")
                return
            self.do(self.fog.__setitem__, d.name, mode)
            return
        x = f32(x)
        problem = d.info.range.problem(x) if d.info.range is not None else None
        if problem is not None:
            self.warn(line, f"{name} {d.info.gl}: {problem} (GL_INVALID_VALUE); ignored")
            return
        self.do(self.fog.__setitem__, d.name, x)

    def c_glHint(self, target, mode, line):
        from .gl import NAMES, enum_name

        if "GL_FOG_HINT" in NAMES.get(target, set()) and "GL_FASTEST" in NAMES.get(mode, set()):
            self.warn(line, f"glHint(GL_FOG_HINT, {enum_name(mode)}): the tutor computes the fog per pixel, as "
                            "Mesa does whatever the hint (a driver may compute it per vertex)")

    def fog_fields(self, world: dict) -> Fog:
        """The scene's Fog from a world snapshot: the glFog values (as the program wrote them: 0.35,
        not its float32 0.3499999940...) and glEnable(GL_FOG)."""
        from .build import num

        values = {k: tuple(num(x) for x in v) if isinstance(v, tuple) else (num(v) if k != "mode" else v)
                  for k, v in world.get("fog", {}).items()}
        return Fog(enabled="GL_FOG" in world["enabled"], **values)
