"""GLU's quadric objects and their drawing calls, as import-c follows them.

A quadric is GLU's client state, not GL's: ``gluNewQuadric`` makes one (a
handle here), ``gluQuadricNormals`` / ``gluQuadricOrientation`` /
``gluQuadricDrawStyle`` set it at once, even while a display list is being
compiled.  ``gluSphere``, ``gluCylinder``, ``gluDisk`` and
``gluPartialDisk`` draw with the quadric's state as it is at the call (a
display list keeps what GLU sent then) and become the scene's ``glu_*``
shapes (tutor.scene.quadrics), drawn as libGLU draws them
(tutor.geometry.glu).

GLU_LINE, GLU_SILHOUETTE and GLU_POINT become the object's ``draw_style``,
drawn as the lines and points libGLU draws (tutor.geometry.glu_lines,
glu_points).  Where GLU draws nothing (fewer than 2
slices, a negative radius...), or draws what a scene does not hold (a
radius or height of 0), the call warns and nothing is drawn.  More than 239
slices (and a sphere's stacks) are written as 239, what GLU draws.  GL's
current normal after the call is the one GLU set last, as in GL.
"""
from __future__ import annotations

from ..scene.model import MAX_TESSELLATION, SHAPE_ARG_INFO
from ..scene.quadrics import GLU_MAX_SLICES, GLU_SHAPE_ARGS, nothing_drawn
from .values import f32

#: GLU 1.3's quadric enums (their values are in the importer's GL/glu.h).
_NORMALS = {"GLU_SMOOTH": "smooth", "GLU_FLAT": "flat", "GLU_NONE": "none"}
_ORIENTATIONS = {"GLU_OUTSIDE": "outside", "GLU_INSIDE": "inside"}
_STYLES = {"GLU_FILL": "fill", "GLU_LINE": "line", "GLU_SILHOUETTE": "silhouette", "GLU_POINT": "points"}
_NEW = {"normals": "smooth", "orientation": "outside", "style": "fill"}


def _as_glu_draws(shape: str, arg: str, value):
    """GLU draws more than 239 slices (and a sphere's stacks) as 239: the scene holds what it draws."""
    if arg == "slices" or (shape == "glu_sphere" and arg == "stacks"):
        return min(value, GLU_MAX_SLICES)
    return value


class QuadricCalls:
    """The GLU quadric functions of :class:`tutor.cimport.gl.GL` (a mixin: it uses GL's state and helpers)."""

    def _quadric(self, handle, line) -> dict:
        quadrics = self.__dict__.setdefault("quadrics", {})
        if handle not in quadrics:
            self.warn(line, "a quadric that gluNewQuadric did not make; the tutor takes GLU's initial quadric state")
            quadrics[handle] = dict(_NEW)
        return quadrics[handle]

    def c_gluNewQuadric(self, line):
        quadrics = self.__dict__.setdefault("quadrics", {})
        handle = len(quadrics) + 1
        quadrics[handle] = dict(_NEW)
        return handle

    def _quadric_enum(self, what: str, table: dict, quadric, value, line) -> None:
        from .gl import NAMES, enum_name  # gl imports this module

        hit = next((table[n] for n in NAMES.get(value, ()) if n in table), None)
        if hit is None:
            self.warn(line, f"glu{what}: {enum_name(value)} is not one of {', '.join(table)} (GLU_INVALID_ENUM); "
                            "ignored")
            return
        self._quadric(quadric, line)[{"QuadricNormals": "normals", "QuadricOrientation": "orientation",
                                      "QuadricDrawStyle": "style"}[what]] = hit

    def c_gluQuadricNormals(self, quadric, value, line):
        self._quadric_enum("QuadricNormals", _NORMALS, quadric, value, line)

    def c_gluQuadricOrientation(self, quadric, value, line):
        self._quadric_enum("QuadricOrientation", _ORIENTATIONS, quadric, value, line)

    def c_gluQuadricDrawStyle(self, quadric, value, line):
        self._quadric_enum("QuadricDrawStyle", _STYLES, quadric, value, line)

    def c_gluSphere(self, quadric, radius, slices, stacks, line):
        self._glu_draw("gluSphere", "glu_sphere", quadric, (radius, slices, stacks), line)

    def c_gluCylinder(self, quadric, base, top, height, slices, stacks, line):
        self._glu_draw("gluCylinder", "glu_cylinder", quadric, (base, top, height, slices, stacks), line)

    def c_gluDisk(self, quadric, inner, outer, slices, loops, line):
        self._glu_draw("gluDisk", "glu_disk", quadric, (inner, outer, slices, loops), line)

    def c_gluPartialDisk(self, quadric, inner, outer, slices, loops, start, sweep, line):
        self._glu_draw("gluPartialDisk", "glu_partial_disk", quadric, (inner, outer, slices, loops, start, sweep),
                       line)

    def _glu_draw(self, name: str, shape: str, quadric, numbers: tuple, line) -> None:
        state = self._quadric(quadric, line)
        spec = GLU_SHAPE_ARGS[shape][: len(numbers)]
        args = []
        for (arg, default), value in zip(spec, numbers):
            value = self.number(value, name)
            args.append((arg, int(value) if isinstance(default, int) else float(value)))
        if shape == "glu_partial_disk" and abs(args[-1][1]) > 360.0:
            args[-1] = ("sweep", 360.0)  # GLU takes a sweep past +-360 as 360
        args = [(arg, _as_glu_draws(shape, arg, value)) for arg, value in args]
        for arg, value in args:
            rng = SHAPE_ARG_INFO[arg].range
            problem = rng.problem(value) if rng is not None else None
            if isinstance(value, int) and value > MAX_TESSELLATION:
                problem = f"{value} is over the scene's {MAX_TESSELLATION}"
            if problem is not None:
                self.warn(line, f"{name}: {arg} {problem}; not drawn")
                return
        args += [("quadric_normals", state["normals"]), ("orientation", state["orientation"])]
        why = nothing_drawn(shape, dict(args))
        if why is not None:
            self.warn(line, f"{name}: {why}; not drawn")
            return
        from ..geometry import GeometryError, glu_lines, mesh_for  # here: a program without quadrics loads no geometry

        try:
            mesh = mesh_for(shape, **dict(args))
        except GeometryError as e:
            self.warn(line, f"{name}: {e}; not drawn")
            return
        style = state["style"]
        if style in glu_lines.STYLES:
            why = glu_lines.undefined(shape, style, state["normals"])
            if why is not None:
                self.warn(line, f"{name}: {why}; the tutor draws GLU_SMOOTH's normals")
                args = [(a, "smooth" if a == "quadric_normals" else v) for a, v in args]
            mesh = glu_lines.quadric_lines(shape, tuple(v for _, v in args), style)
        if state["normals"] == "none" or (state["normals"] == "flat" and shape == "glu_sphere" and style == "fill"):
            self.do(self._check_current_normal, name, line)
        self.do(self._draw_styled, line, shape, tuple(args), style if style in glu_lines.STYLES else "fill")
        if state["normals"] != "none" and len(mesh.normals):
            last = tuple(f32(float(x)) for x in mesh.normals[-1])
            self.do(setattr, self, "normal", last)

    def _draw_styled(self, line, shape: str, args: tuple, style: str) -> None:
        self.draw(line, shape, args)
        self.draws[-1].draw_style = style

    def _check_current_normal(self, name: str, line) -> None:
        from ..geometry import glu as glu_geometry

        if tuple(float(x) for x in self.normal) != glu_geometry.INITIAL_NORMAL:
            self.warn(line, f"{name}: with this quadric's normals GLU leaves vertices on the current normal "
                            f"{tuple(float(x) for x in self.normal)}; the scene takes GL's initial (0, 0, 1)")

