"""glRect{s,i,f,d}{,v}: the polygon GL draws for it.

The GL spec (1.5, section 2.9) defines ``glRect(x1, y1, x2, y2)`` as
``glBegin(GL_POLYGON)`` with the vertices (x1, y1), (x2, y1), (x2, y2),
(x1, y2) at z = 0, then ``glEnd()``.  Mesa draws the same four vertices as
``glBegin(GL_QUADS)`` (its ``_mesa_Rectf``), so a flat-shaded rectangle
takes its color from the fourth corner, a GL_QUADS quad's provoking vertex,
not from the first, a polygon's.  The importer draws what Mesa draws: a
triangle list of the quad's two triangles (as its glBegin(GL_QUADS)), with
the current normal and color.
"""
from __future__ import annotations

from ..scene.io import MAX_TRIANGLE_VERTICES
from .values import EvalError, f32

#: The quad's two triangles, each ending on its last corner (x1, y2): flat shading takes the color
#: of that corner for the whole rectangle, as Mesa 22.3 draws it (tests/test_glu_shapes.py compares
#: with the real window); the spec's GL_POLYGON would take the first corner's.
RECT_TRIANGLES = (0, 1, 3, 1, 2, 3)


class RectCalls:
    """The glRect functions of :class:`tutor.cimport.gl.GL` (a mixin: it uses GL's glBegin path)."""

    def _rect(self, name: str, corners: list, line) -> None:
        x1, y1, x2, y2 = (f32(self.number(v, name)) for v in corners)
        self.do(self._rect_polygon, name, (x1, y1, x2, y2), line)

    def _rect_polygon(self, name: str, xy: tuple, line) -> None:
        if self.begin is not None:
            self.warn(line, f"{name} inside glBegin/glEnd (GL_INVALID_OPERATION); ignored")
            return
        x1, y1, x2, y2 = xy
        zero = f32(0.0)
        corners = ((x1, y1, zero), (x2, y1, zero), (x2, y2, zero), (x1, y2, zero))
        self.triangle_vertices += len(RECT_TRIANGLES)
        if self.triangle_vertices > MAX_TRIANGLE_VERTICES:
            raise EvalError(f"the triangle lists drawn have {self.triangle_vertices:,} vertices, over the scene's "
                            f"limit of {MAX_TRIANGLE_VERTICES:,}")
        n = len(RECT_TRIANGLES)
        self.draw(line, "triangles", (), tuple(corners[k] for k in RECT_TRIANGLES), (self.normal,) * n,
                  (self.color,) * n, self.color)

    def _rect_v(self, name: str, v1, v2, line) -> None:
        self._rect(name, self.vector(v1, 2, name) + self.vector(v2, 2, name), line)

    def c_glRects(self, x1, y1, x2, y2, line):
        self._rect("glRects", [x1, y1, x2, y2], line)

    def c_glRecti(self, x1, y1, x2, y2, line):
        self._rect("glRecti", [x1, y1, x2, y2], line)

    def c_glRectf(self, x1, y1, x2, y2, line):
        self._rect("glRectf", [x1, y1, x2, y2], line)

    def c_glRectd(self, x1, y1, x2, y2, line):
        self._rect("glRectd", [x1, y1, x2, y2], line)

    def c_glRectsv(self, v1, v2, line):
        self._rect_v("glRectsv", v1, v2, line)

    def c_glRectiv(self, v1, v2, line):
        self._rect_v("glRectiv", v1, v2, line)

    def c_glRectfv(self, v1, v2, line):
        self._rect_v("glRectfv", v1, v2, line)

    def c_glRectdv(self, v1, v2, line):
        self._rect_v("glRectdv", v1, v2, line)
