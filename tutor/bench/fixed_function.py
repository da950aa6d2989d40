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

from ..geometry import mesh_for
from ..lighting import transforms
from ..scene import Object, Scene, object_materials

_FACE = {"front": "GL_FRONT", "back": "GL_BACK", "front_and_back": "GL_FRONT_AND_BACK"}
_MODE = {
    "ambient": "GL_AMBIENT",
    "diffuse": "GL_DIFFUSE",
    "specular": "GL_SPECULAR",
    "emission": "GL_EMISSION",
    "ambient_and_diffuse": "GL_AMBIENT_AND_DIFFUSE",
}
_CULL = {"back": "GL_BACK", "front": "GL_FRONT", "front_and_back": "GL_FRONT_AND_BACK"}


def _set_material(GL, face, m) -> None:
    GL.glMaterialfv(face, GL.GL_AMBIENT, m.ambient)
    GL.glMaterialfv(face, GL.GL_DIFFUSE, m.diffuse)
    GL.glMaterialfv(face, GL.GL_SPECULAR, m.specular)
    GL.glMaterialfv(face, GL.GL_EMISSION, m.emission)
    GL.glMaterialf(face, GL.GL_SHININESS, m.shininess)


def set_lighting(GL, GLU, scene: Scene) -> None:
    """Light model, lights and enables; leaves the modelview at the viewing transform."""
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    for i in range(8):
        GL.glDisable(GL.GL_LIGHT0 + i)
    st, lm = scene.state, scene.light_model
    (GL.glEnable if st.lighting else GL.glDisable)(GL.GL_LIGHTING)
    (GL.glEnable if st.normalize else GL.glDisable)(GL.GL_NORMALIZE)
    (GL.glEnable if st.rescale_normal else GL.glDisable)(GL.GL_RESCALE_NORMAL)
    GL.glShadeModel(GL.GL_FLAT if st.shade_model == "flat" else GL.GL_SMOOTH)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, lm.ambient)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, int(lm.local_viewer))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(lm.two_side))
    GL.glLightModeli(
        GL.GL_LIGHT_MODEL_COLOR_CONTROL,
        GL.GL_SEPARATE_SPECULAR_COLOR if lm.color_control == "separate_specular_color" else GL.GL_SINGLE_COLOR,
    )
    for frame in ("eye", "world"):  # eye-frame lights before gluLookAt, world-frame ones after
        if frame == "world":
            la = scene.camera.look_at
            if la is not None:
                GLU.gluLookAt(*la.eye, *la.center, *la.up)
        for L in scene.lights:
            if L.frame != frame:
                continue
            lid = GL.GL_LIGHT0 + L.id
            GL.glLightfv(lid, GL.GL_POSITION, L.position)
            GL.glLightfv(lid, GL.GL_AMBIENT, L.ambient)
            GL.glLightfv(lid, GL.GL_DIFFUSE, L.diffuse)
            GL.glLightfv(lid, GL.GL_SPECULAR, L.specular)
            GL.glLightfv(lid, GL.GL_SPOT_DIRECTION, L.spot_direction)
            GL.glLightf(lid, GL.GL_SPOT_EXPONENT, L.spot_exponent)
            GL.glLightf(lid, GL.GL_SPOT_CUTOFF, L.spot_cutoff)
            GL.glLightf(lid, GL.GL_CONSTANT_ATTENUATION, L.constant_attenuation)
            GL.glLightf(lid, GL.GL_LINEAR_ATTENUATION, L.linear_attenuation)
            GL.glLightf(lid, GL.GL_QUADRATIC_ATTENUATION, L.quadratic_attenuation)
            (GL.glEnable if L.enabled else GL.glDisable)(lid)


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
        GL.glColorMaterial(getattr(GL, _FACE[cm.face]), getattr(GL, _MODE[cm.mode]))
        GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glColor4fv(obj.color)
    GL.glFrontFace(GL.GL_CW if obj.front_face == "cw" else GL.GL_CCW)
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
        if st.cull_face == "none":
            GL.glDisable(GL.GL_CULL_FACE)
        else:
            GL.glCullFace(getattr(GL, _CULL[st.cull_face]))
            GL.glEnable(GL.GL_CULL_FACE)
        for i, plane in enumerate(st.clip_planes):
            GL.glClipPlane(GL.GL_CLIP_PLANE0 + i, plane)
            GL.glEnable(GL.GL_CLIP_PLANE0 + i)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        for obj in scene.objects:
            GL.glPushMatrix()
            set_object(GL, scene, obj)
            if obj.shape == "triangles":
                mesh = mesh_for("triangles", vertices=obj.vertices, normals=obj.normals, colors=obj.colors)
            else:
                mesh = mesh_for(obj.shape, **obj.arg_dict)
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
        GL.glEndList()
        self._keep.clear()

    def draw(self) -> None:
        unbind_shader_state(self.GL)
        self.GL.glCallList(self.list)

    def release(self) -> None:
        self.GL.glDeleteLists(self.list, 1)
