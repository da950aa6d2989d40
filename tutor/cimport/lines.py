"""Where a program says what its scene holds: the source line of each object's draw call, of each light's
``glLightfv`` / ``glEnable(GL_LIGHTn)`` and of each ``glEnable`` of the scene's state.

A side table beside the scene (the scene format has no place for source lines): ``objects[i]`` of the
imported scene was drawn at ``objects[i]``'s line; ``lights[id]`` maps a light field (``diffuse``,
``position``, ``enabled``...) to the line that last set it; ``state`` maps a state field (``lighting``)
the same way, ``camera`` its ``view`` (gluLookAt) and ``projection`` (gluPerspective, glOrtho, glFrustum).  A line 0 means the program does not say it (a GL default).
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class SourceLines:
    objects: tuple[int, ...] = ()
    lights: dict[int, dict[str, int]] = field(default_factory=dict)
    state: dict[str, int] = field(default_factory=dict)
    camera: dict[str, int] = field(default_factory=dict)   # "view" (gluLookAt), "projection" (gluPerspective...)

    def object(self, index: int) -> int:
        """The line of the call that drew ``objects[index]`` (0: unknown)."""
        return self.objects[index] if 0 <= index < len(self.objects) else 0

    def light(self, light_id: int, name: str | None = None) -> int:
        """The line that set the light's field ``name`` (None: the first line that set any of it; 0: none)."""
        fields = self.lights.get(light_id, {})
        if name is not None:
            return fields.get(name, 0)
        return min(fields.values(), default=0)


def source_lines(gl) -> SourceLines:
    """The side table of the GL state machine ``gl`` (tutor.cimport.gl.GL) after the first frame."""
    lights: dict[int, dict[str, int]] = {}
    state: dict[str, int] = {}
    for key, line in gl.lines.items():
        if key[0] == "light":
            lights.setdefault(key[1], {})[key[2]] = line
        elif key[0] == "state":
            state[key[1]] = line
    camera = {key[1]: line for key, line in gl.lines.items() if key[0] == "camera"}
    return SourceLines(objects=tuple(d.line for d in gl.draws), lights=lights, state=state, camera=camera)
