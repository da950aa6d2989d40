"""glRect{s,i,f,d}{,v}: the polygon GL draws for it.

The GL spec (1.5, section 2.9) defines ``glRect(x1, y1, x2, y2)`` as
``glBegin(GL_POLYGON)`` with the vertices (x1, y1), (x2, y1), (x2, y2),
(x1, y2) at z = 0, then ``glEnd()``: so the importer draws it through its
own glBegin path, a triangle list with the current normal and color.
"""
from __future__ import annotations

from .values import f32


class RectCalls:
    """The glRect functions of :class:`tutor.cimport.gl.GL` (a mixin: it uses GL's glBegin path)."""

    def _rect(self, name: str, corners: list, line) -> None:
        x1, y1, x2, y2 = (f32(self.number(v, name)) for v in corners)
        self.do(self._rect_polygon, name, (x1, y1, x2, y2), line)

    def _rect_polygon(self, name: str, xy: tuple, line) -> None:
        from .gl import ENUMS  # gl imports this module

        if self.begin is not None:
            self.warn(line, f"{name} inside glBegin/glEnd (GL_INVALID_OPERATION); ignored")
            return
        x1, y1, x2, y2 = xy
        zero = f32(0.0)
        self._begin(ENUMS["GL_POLYGON"], line)
        for x, y in ((x1, y1), (x2, y1), (x2, y2), (x1, y2)):
            self._vertex((x, y, zero), line)
        self._end(line)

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
