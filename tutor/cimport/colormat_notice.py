"""import-c's notice where a program's picture depends on how GL_COLOR_MATERIAL starts tracking.

The GL specification (2.1, section 2.14.3) says that with GL_COLOR_MATERIAL enabled the material
tracks the current color at all times, so glEnable(GL_COLOR_MATERIAL) takes the current glColor
at once.  Mesa 22.3 does not: the material keeps its old value (glGetMaterialfv reads it, and an
object drawn with no glColor of its own shows it) until the next glColor, or a glColorMaterial
call that changes its face or mode, updates it (tests/test_color_material_notice.py measures it).  The tutor draws the specification.  A program depends on the difference where an object is
drawn lit after the enable with no glColor in between, and the current color differs from the
material it replaces: it gets one line, at that draw.

A mixin of :class:`tutor.cimport.gl.GL`.
"""

from __future__ import annotations

from ..scene.model import Material

_TERMS = {"ambient": ("ambient",), "diffuse": ("diffuse",), "specular": ("specular",),
          "emission": ("emission",), "ambient_and_diffuse": ("ambient", "diffuse")}
_FACES = {"front": ("front",), "back": ("back",), "front_and_back": ("front", "back")}


class ColorMaterialNotice:
    """Watches glColor, glEnable(GL_COLOR_MATERIAL) and glColorMaterial (``self`` is a GL)."""

    cm_enabled_at: int | None = None  # the line of a glEnable(GL_COLOR_MATERIAL) no glColor has followed yet
    cm_noticed: bool = False

    def set_color(self, color: tuple) -> None:
        self.color = color
        self.cm_enabled_at = None

    def set_color_material(self, values: dict) -> None:
        changed = values != self.cm
        self.cm.update(values)
        if changed and "GL_COLOR_MATERIAL" in self.enabled:  # Mesa takes the current color on a change only
            self.cm_enabled_at = None

    def color_material_enabled(self, on: bool, line: int) -> None:
        """Called before glEnable/glDisable(GL_COLOR_MATERIAL) changes ``self.enabled``."""
        if on and "GL_COLOR_MATERIAL" not in self.enabled:
            self.cm_enabled_at = line
        elif not on:
            self.cm_enabled_at = None

    def notice_color_material(self, line: int) -> None:
        """At a draw: the one line, if this draw's picture differs between the spec and Mesa."""
        if self.cm_enabled_at is None or self.cm_noticed or not self.state.get("lighting", False):
            return
        default = Material()
        differs = [f"{face} {term}" for face in _FACES[self.cm["face"]] for term in _TERMS[self.cm["mode"]]
                   if tuple(self.material[face].get(term, getattr(default, term))) != tuple(self.color)]
        if not differs:
            return
        self.cm_noticed = True
        color = ", ".join(f"{float(c):g}" for c in self.color)
        self.warn(line, f"drawn with no glColor since glEnable(GL_COLOR_MATERIAL) at line {self.cm_enabled_at}: "
                        f"the GL spec has the material ({', '.join(differs)}) take the current color ({color}) at "
                        "once, and the tutor draws that; Mesa keeps the old material until the next glColor")
