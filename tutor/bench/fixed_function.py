"""A scene drawn by Mesa's own fixed-function pipeline, through PyOpenGL.

The GL 1.x calls a student's display() makes, one function per part:
:func:`set_lighting` (light model, the lights before or after gluLookAt by
their frame, the enables), :func:`set_object` (materials, color material,
glColor, the object's transforms).  :class:`FixedFunctionFrame` records a
whole frame (projection, view, lights, every object with freeglut-identical
geometry from tutor.geometry) into one display list, so that drawing it costs
Mesa's time only, not Python's: the fairest fixed-function reference for the
speed benchmark.  tests/gl_oracle.py uses the same functions.
"""

from __future__ import annotations

import numpy as np

from ..geometry import object_mesh
from ..lighting import transforms
from ..scene import Object, Scene, object_materials
from ..scene.fields import described, info
from ..scene.model import ColorMaterial, Fog, Light, LightModel, Material, State


def _enum(GL, name: str) -> int:
    return getattr(GL, name)


def _set_material(GL, face, m) -> None:
    for d in described(Material):
        value = getattr(m, d.name)
        if d.info.kind == "color":
            GL.glMaterialfv(face, _enum(GL, d.info.gl), value)
        else:
            GL.glMaterialf(face, _enum(GL, d.info.gl), value)


def _set_light_model(GL, lm) -> None:
    for d in described(LightModel):
        value = getattr(lm, d.name)
        if d.info.kind == "color":
            GL.glLightModelfv(_enum(GL, d.info.gl), value)
        elif d.info.kind == "bool":
            GL.glLightModeli(_enum(GL, d.info.gl), int(value))
        else:
            GL.glLightModeli(_enum(GL, d.info.gl), _enum(GL, d.info.gl_choice(value)))


def _set_light(GL, L) -> None:
    lid = GL.GL_LIGHT0 + L.id
    for d in described(Light):
        if d.info.call == "glLightfv":
            GL.glLightfv(lid, _enum(GL, d.info.gl), getattr(L, d.name))
        elif d.info.call == "glLightf":
            GL.glLightf(lid, _enum(GL, d.info.gl), getattr(L, d.name))
    (GL.glEnable if L.enabled else GL.glDisable)(lid)


def set_fog(GL, scene: Scene) -> None:
    """glEnable(GL_FOG) or glDisable, and every glFog parameter."""
    fog = scene.fog
    for d in described(Fog):
        value = getattr(fog, d.name)
        if d.info.call == "glEnable":
            (GL.glEnable if value else GL.glDisable)(_enum(GL, d.info.gl))
        elif d.info.kind == "choice":
            GL.glFogi(_enum(GL, d.info.gl), _enum(GL, d.info.gl_choice(value)))
        elif d.info.kind == "color":
            GL.glFogfv(_enum(GL, d.info.gl), value)
        else:
            GL.glFogf(_enum(GL, d.info.gl), value)


def set_lighting(GL, GLU, scene: Scene) -> None:
    """Light model, lights and enables; leaves the modelview at the viewing transform."""
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    for i in range(8):
        GL.glDisable(GL.GL_LIGHT0 + i)
    st = scene.state
    for d in described(State):  # depth test and culling are the frame's, set where it draws
        if d.info.call == "glEnable" and d.name != "depth_test":
            (GL.glEnable if getattr(st, d.name) else GL.glDisable)(_enum(GL, d.info.gl))
    GL.glShadeModel(_enum(GL, info(State, "shading").gl_choice(st.shading)))
    set_fog(GL, scene)
    _set_light_model(GL, scene.light_model)
    for frame in ("eye", "world"):  # eye-frame lights before gluLookAt, world-frame ones after
        if frame == "world":
            la = scene.camera.look_at
            if la is not None:
                GLU.gluLookAt(*la.eye, *la.center, *la.up)
        for L in scene.lights:
            if L.frame != frame:
                continue
            _set_light(GL, L)


def set_object(GL, scene: Scene, obj: Object) -> None:
    """An object's materials, color material, glColor, front face and transforms."""
    GL.glDisable(GL.GL_COLOR_MATERIAL)
    front, back = object_materials(scene, obj)
    if obj.back_material is None:
        _set_material(GL, GL.GL_FRONT_AND_BACK, front)
    else:
        _set_material(GL, GL.GL_FRONT, front)
        _set_material(GL, GL.GL_BACK, back)
    cm = scene.state.color_material
    if cm is not None:
        GL.glColorMaterial(_enum(GL, info(ColorMaterial, "face").gl_choice(cm.face)),
                           _enum(GL, info(ColorMaterial, "mode").gl_choice(cm.mode)))
        GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glColor4fv(obj.color)
    GL.glFrontFace(_enum(GL, info(Object, "front_face").gl_choice(obj.front_face)))
    for t in obj.transform:
        if t.kind == "translate":
            GL.glTranslated(*t.values)
        elif t.kind == "rotate":
            GL.glRotated(*t.values)
        else:
            GL.glScaled(*t.values)


def unbind_shader_state(GL) -> None:
    """Back to plain fixed function: no program, no vertex array, no buffers bound.

    moderngl (sharing the context) leaves its last program and buffers bound; a
    bound program would replace the fixed-function pipeline, and a bound buffer
    would turn client-array pointers into offsets.
    """
    GL.glUseProgram(0)
    GL.glBindVertexArray(0)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, 0)


class FixedFunctionFrame:
    """One frame of ``scene`` as a display list (``draw()`` replays it)."""

    def __init__(self, GL, GLU, scene: Scene, width: int, height: int) -> None:
        self.GL = GL
        unbind_shader_state(GL)
        self.list = GL.glGenLists(1)
        self._keep = []  # client arrays must live until glEndList has copied them
        GL.glNewList(self.list, GL.GL_COMPILE)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixd(transforms.projection(scene.camera, width, height).T)
        set_lighting(GL, GLU, scene)
        st = scene.state
        (GL.glEnable if st.depth_test else GL.glDisable)(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(_enum(GL, info(State, "depth_func").gl_choice(st.depth_func)))
        if st.cull_face == "none":
            GL.glDisable(GL.GL_CULL_FACE)
        else:
            GL.glCullFace(_enum(GL, info(State, "cull_face").gl_choice(st.cull_face)))
            GL.glEnable(GL.GL_CULL_FACE)
        for i, plane in enumerate(st.clip_planes):
            GL.glClipPlane(GL.GL_CLIP_PLANE0 + i, plane)
            GL.glEnable(GL.GL_CLIP_PLANE0 + i)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        for obj in scene.objects:
            GL.glPushMatrix()
            set_object(GL, scene, obj)
            mesh = object_mesh(obj)
            pos = np.ascontiguousarray(mesh.positions, dtype=np.float32)
            nrm = np.ascontiguousarray(mesh.normals, dtype=np.float32)
            idx = np.ascontiguousarray(mesh.indices, dtype=np.uint32)
            self._keep += [pos, nrm, idx]
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
            GL.glNormalPointer(GL.GL_FLOAT, 0, nrm)
            if mesh.colors is not None:
                col = np.ascontiguousarray(mesh.colors, dtype=np.float32)
                self._keep.append(col)
                GL.glEnableClientState(GL.GL_COLOR_ARRAY)
                GL.glColorPointer(4, GL.GL_FLOAT, 0, col)
            GL.glDrawElements(GL.GL_TRIANGLES, idx.size, GL.GL_UNSIGNED_INT, idx)
            if mesh.colors is not None:
                GL.glDisableClientState(GL.GL_COLOR_ARRAY)
            GL.glPopMatrix()
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
        for i in range(len(st.clip_planes)):
            GL.glDisable(GL.GL_CLIP_PLANE0 + i)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glFrontFace(GL.GL_CCW)
        GL.glDepthFunc(GL.GL_LESS)
        GL.glEndList()
        self._keep.clear()

    def draw(self) -> None:
        unbind_shader_state(self.GL)
        self.GL.glCallList(self.list)

    def release(self) -> None:
        self.GL.glDeleteLists(self.list, 1)
