"""Draw a scene into a framebuffer with the fixed-function-emulating programs.

``Renderer(ctx).draw(scene, fbo, view="screen")`` draws what the scene's
camera sees; ``view="world"`` adds the glyphs (lights, spot cones, the eye and
its frustum, axes) seen from outside.  GPU objects are owned here and released
by :meth:`Renderer.release`.  Every cache is keyed by what its function is
given, never by a hand-kept copy: programs by ProgramKey, meshes by shape and
arguments, folded uniforms by their :class:`~.uniforms.ObjectInputs`, draw lists
by the (immutable) scene; so a frame whose scene did not change does no numpy
work and no compile, and a drag refolds only the objects that read the number.
"""

from __future__ import annotations

import dataclasses
import time

import moderngl
import numpy as np

from ..geometry import GeometryError, object_mesh, object_model
from ..geometry import obj as obj_file
from ..lighting import transforms
from ..scene import Object, Scene
from ..scene import object_state
from ..shaders import variants
from . import glyphs
from . import polygon_faces
from .glflush import gl_flush
from .uniforms import ObjectInputs, mat4_bytes, object_inputs, object_uniforms, scene_inputs, scene_uniforms

#: Triangles drawn between two glFlush calls (see tutor.render.glflush): 24
#: teapots (3,136 triangles each) flushed every 4 teapots drew fastest.
FLUSH_TRIANGLES = 12000

GL_CLIP_DISTANCE0 = 0x3000
#: glDepthFunc's functions as moderngl names them (State.depth_func's choices).
DEPTH_FUNCS = {"less": "<", "lequal": "<=", "equal": "==", "greater": ">", "gequal": ">=", "notequal": "!=",
               "never": "0", "always": "1"}


class RenderError(RuntimeError):
    """A scene the renderer cannot draw, or a GL failure; the message says which."""


def _mesh_inputs(obj: Object) -> tuple:
    """What an object's mesh is built from, (shape, ((argument, value), ...)): the
    mesh cache's key, and all that :meth:`Renderer.gpu_mesh` builds the mesh from (an
    OBJ model's also its file's stamp, so that a changed file makes a new mesh)."""
    if obj.shape in ("triangles", "lines"):
        return obj.shape, (("vertices", obj.vertices), ("normals", obj.normals), ("colors", obj.colors))
    if obj.shape == "obj":
        return obj.shape, obj.args + (("stamp", obj_file.file_stamp(obj.arg("path"))),)
    if obj.wire:
        return obj.shape, obj.args + (("wire", True),)
    if obj.draw_style not in (None, "fill"):
        return obj.shape, obj.args + (("draw_style", obj.draw_style),)
    return obj.shape, obj.args


def _parts(obj: Object, inputs: ObjectInputs, count: int) -> list[tuple[ObjectInputs, int, int]]:
    """(its uniforms' inputs, first triangle, triangles) for each part of an object drawn with
    its own material: an OBJ model's .mtl groups (glmDraw's GL_FRONT_AND_BACK materials)."""
    if obj.shape != "obj" or obj.arg("materials") != "mtl" or inputs.materials is None:
        return [(inputs, 0, count)]
    return [(inputs if g.material is None else dataclasses.replace(inputs, materials=(g.material, g.material)),
             g.first, g.count) for g in object_model(obj).groups]


def render_flushed(vao: moderngl.VertexArray, triangles: int, unflushed: int = 0, first: int = 0) -> int:
    """Draw an indexed triangle list (from triangle ``first``), with a glFlush every
    FLUSH_TRIANGLES triangles (a big mesh in runs of that many, in order: the same
    picture).  ``unflushed`` counts the triangles drawn since the last flush; the
    new count is returned."""
    if triangles <= 2 * FLUSH_TRIANGLES:
        vao.render(moderngl.TRIANGLES, vertices=3 * triangles, first=3 * first)
        unflushed += triangles
        if unflushed >= FLUSH_TRIANGLES:  # let llvmpipe rasterize these while the next are binned
            gl_flush()
            unflushed = 0
        return unflushed
    for start in range(0, triangles, FLUSH_TRIANGLES):
        n = min(FLUSH_TRIANGLES, triangles - start)
        vao.render(moderngl.TRIANGLES, vertices=3 * n, first=3 * (first + start))
        gl_flush()
    return 0


class _GpuMesh:
    def __init__(self, ctx: moderngl.Context, mesh) -> None:
        data = np.hstack([mesh.positions, mesh.normals]).astype("f4")
        self.vbo = ctx.buffer(data.tobytes())
        self.ibo = ctx.buffer(np.ascontiguousarray(mesh.indices, dtype="u4").tobytes())
        self.cbo = ctx.buffer(np.ascontiguousarray(mesh.colors, dtype="f4").tobytes()) if mesh.colors is not None else None
        self.count = int(mesh.indices.size)
        self.vaos: dict[int, moderngl.VertexArray] = {}
        self.lines = getattr(mesh, "primitive", "triangles") == "lines"  # a glutWire* shape's segments
        self.points = getattr(mesh, "primitive", "triangles") == "points"  # GLU_POINT (tutor.geometry.glu_points)

    def vao(self, ctx: moderngl.Context, prog: moderngl.Program) -> moderngl.VertexArray:
        vao = self.vaos.get(prog.glo)
        if vao is None:
            content = [(self.vbo, "3f 3f", "in_position", "in_normal")]
            if self.cbo is not None:
                content.append((self.cbo, "4f", "in_color"))
            vao = ctx.vertex_array(prog, content, index_buffer=self.ibo, index_element_size=4, skip_errors=True)
            self.vaos[prog.glo] = vao
        return vao

    def release(self) -> None:
        for vao in self.vaos.values():
            vao.release()
        self.vaos.clear()
        for b in (self.vbo, self.ibo, self.cbo):
            if b is not None:
                b.release()


class _Item:
    """One object's draw: its vertex array, its program's uniforms and the values to write."""

    __slots__ = ("vao", "uniforms", "values", "front_face", "triangles", "first", "scene", "scene_values", "cull_face",
                 "lines", "wireframe", "points")

    def __init__(self, vao, uniforms, values, front_face, triangles: int = 0, first: int = 0) -> None:
        self.vao, self.uniforms, self.values, self.front_face = vao, uniforms, values, front_face
        self.triangles, self.first = triangles, first
        # the scene as GL sees it for this object (tutor.scene.object_state), its shared uniforms, its culling
        self.scene, self.scene_values, self.cull_face = None, {}, "none"
        self.lines, self.wireframe = False, False  # GL_LINES segments (``triangles`` counts them); glPolygonMode GL_LINE
        self.points = False  # GL_POINTS (``triangles`` counts them)


def _face_items(item: _Item, obj: Object) -> list[_Item]:
    """The item, or its passes where the object's front and back faces have polygon modes of their own
    (tutor.render.polygon_faces): copies that differ in culling and wireframe."""
    passes = None if item.lines or item.points else \
        polygon_faces.face_passes(obj.polygon_mode, obj.polygon_mode_back, item.cull_face)
    if passes is None:
        return [item]
    out = []
    for cull, wireframe in passes:
        copy = _Item(item.vao, item.uniforms, item.values, item.front_face, item.triangles, item.first)
        copy.scene, copy.scene_values, copy.lines, copy.points = item.scene, item.scene_values, False, False
        copy.cull_face, copy.wireframe = cull, wireframe
        out.append(copy)
    return out


def _render_strokes(item: _Item) -> None:
    """Draw an item of GL_LINES segments or of GL_POINTS (``item.triangles`` counts them)."""
    if item.points:
        item.vao.render(moderngl.POINTS, vertices=item.triangles, first=item.first)
    else:
        item.vao.render(moderngl.LINES, vertices=2 * item.triangles, first=2 * item.first)


class _Uniforms:
    """A program's active uniforms, looked up once (``name in prog`` is a linear scan)."""

    def __init__(self, prog: moderngl.Program) -> None:
        self.scene = None  # the scene whose shared uniforms were written last
        self.last = None  # the draw item whose values the program holds now
        self.slots: dict[str, tuple[moderngl.Uniform, int]] = {}
        for name in prog:
            member = prog[name]
            if isinstance(member, moderngl.Uniform):
                self.slots[name] = (member, member.array_length * member.dimension * 4)

    def write(self, values: dict[str, bytes]) -> None:
        """Write each value the program uses (the compiler drops unused uniforms, and
        trims an array to the highest element it reads, e.g. the back face's [1])."""
        slots = self.slots
        for name, data in values.items():
            slot = slots.get(name)
            if slot is not None:
                u, n = slot
                u.write(data[:n] if len(data) > n else data)


class Renderer:
    """Owns the GL objects that draw scenes in one context."""

    def __init__(self, ctx: moderngl.Context) -> None:
        self.ctx = ctx
        self.programs: dict[variants.ProgramKey, moderngl.Program] = {}
        self._uniforms: dict[int, _Uniforms] = {}
        self.meshes: dict[tuple, _GpuMesh] = {}
        self.compiles = 0  # how many programs were compiled (tests and stats read it)
        self.gl_seconds = 0.0  # time spent inside draw calls (the benchmark subtracts it)
        self._scene: Scene | None = None
        self._scene_uniforms: dict[str, bytes] = {}
        self._objects: list[tuple[bytes, np.ndarray]] = []  # per object: its folded slots, its modelview
        self._object_cache: dict[ObjectInputs, tuple[bytes, np.ndarray]] = {}
        self._line_prog: moderngl.Program | None = None
        self._list_scene: Scene | None = None
        self._list_params: tuple | None = None
        self._list: list[_Item] = []
        self._lines: tuple | None = None  # ((glyph_inputs, camera, size, shown), vbo, vao, counts)

    # -- caches -----------------------------------------------------------------
    def program(self, key: variants.ProgramKey) -> moderngl.Program:
        prog = self.programs.get(key)
        if prog is None:
            vs, fs = variants.sources(key)
            try:
                prog = self.ctx.program(vertex_shader=vs, fragment_shader=fs)
            except moderngl.Error as e:
                which = fs if "fragment" in str(e).lower() else vs
                raise RenderError("shader compile/link failed for " + repr(key) + "\n" +
                                  variants.explain_compile_error(which, str(e))) from None
            self.programs[key] = prog
            self._uniforms[prog.glo] = _Uniforms(prog)
            self.compiles += 1
        return prog

    def gpu_mesh(self, obj: Object) -> _GpuMesh:
        key = _mesh_inputs(obj)
        gm = self.meshes.get(key)
        if gm is None:
            try:
                gm = _GpuMesh(self.ctx, object_mesh(obj))
            except GeometryError as e:
                raise RenderError(f"cannot build {obj.shape}: {e}") from None
            self.meshes[key] = gm
        return gm

    def _prepare(self, scene: Scene) -> None:
        if scene is self._scene:
            return
        self._scene_uniforms = scene_uniforms(scene)
        shared = scene_inputs(scene)  # the same for every object: made once
        # the objects with GL state of their own: the scene as GL sees it for each such state, made once
        self._states = {(None,) * len(object_state.OVERRIDES): (scene, self._scene_uniforms, shared)}
        for obj in scene.objects:
            own = object_state.overrides(obj)
            if own not in self._states:
                seen = object_state.state_scene(scene, own)
                self._states[own] = (seen, scene_uniforms(seen), scene_inputs(seen)) if seen is not scene else \
                    self._states[(None,) * len(object_state.OVERRIDES)]
        self._inputs = [object_inputs(self._states[object_state.overrides(o)][0], i,
                                      self._states[object_state.overrides(o)][2]) for i, o in enumerate(scene.objects)]
        self._objects = [self._object_uniforms(inputs) for inputs in self._inputs]
        self._keys: dict[tuple, variants.ProgramKey] = {}
        self._scene = scene

    def _object_uniforms(self, inputs: ObjectInputs) -> tuple[bytes, np.ndarray]:
        """object_uniforms, remembered by its inputs (the record it reads, nothing
        else): dragging a light's position or one object's number leaves the other
        objects' values as they were, so they are not folded again (24 teapots:
        24 foldings a frame)."""
        try:
            hit = self._object_cache.get(inputs)
        except TypeError:  # a scene built with a list somewhere: not hashable, not cached
            return object_uniforms(inputs)
        if hit is None:
            hit = object_uniforms(inputs)
            if len(self._object_cache) > 1024:
                self._object_cache.clear()
            self._object_cache[inputs] = hit
        return hit

    def forget_unused_meshes(self, scene: Scene) -> None:
        """Release GPU meshes the scene no longer draws (after a structural edit)."""
        self._list_scene, self._list = None, []
        used = {_mesh_inputs(o) for o in scene.objects}
        for key in [k for k in self.meshes if k not in used]:
            self.meshes.pop(key).release()

    # -- drawing ------------------------------------------------------------------
    def draw(
        self,
        scene: Scene,
        fbo: moderngl.Framebuffer,
        view: str = "screen",
        world_camera: glyphs.WorldCamera | None = None,
        clear: bool = True,
        term: str = "all",
        term_light: int = 0,
        show: frozenset = glyphs.ALL_GLYPHS,
    ) -> None:
        """Draw ``scene`` into ``fbo`` (its whole viewport).

        ``term`` (see tutor.shaders.variants.TERMS) shows one term of the
        equation alone; ``term_light`` is the enabled light (slot, in id order)
        whose attenuation or spot factor is shown.  ``show``: the world view's
        glyphs drawn (see :data:`tutor.render.glyphs.GLYPHS`).
        """
        ctx = self.ctx
        w, h = fbo.size
        fbo.use()
        fbo.viewport = (0, 0, w, h)
        if clear:
            t0 = time.perf_counter()
            fbo.clear(*scene.clear_color, depth=1.0)
            self.gl_seconds += time.perf_counter() - t0
        if view not in ("screen", "world"):
            raise RenderError(f"view {view!r} is not 'screen' or 'world'")
        cam = (world_camera or glyphs.world_camera(scene)) if view == "world" else None
        items = self._draw_list(scene, view, cam, w, h, term, term_light)
        ctx.provoking_vertex = moderngl.LAST_VERTEX_CONVENTION
        if scene.state.depth_test or view == "world":
            ctx.enable(moderngl.DEPTH_TEST)
        else:
            ctx.disable(moderngl.DEPTH_TEST)
        ctx.depth_func = DEPTH_FUNCS[scene.state.depth_func] if scene.state.depth_test else "<"
        n_planes = len(scene.state.clip_planes)
        for i in range(n_planes):
            ctx.enable_direct(GL_CLIP_DISTANCE0 + i)
        cull = None
        front_face = None
        wireframe = False
        unflushed = 0
        for item in items:
            uniforms = item.uniforms
            if uniforms.last is not item:  # a program keeps its uniforms: write only what changed
                if uniforms.scene is not item.scene:  # the lights: the same for every object of one state
                    uniforms.write(item.scene_values)
                    uniforms.scene = item.scene
                uniforms.write(item.values)
                uniforms.last = item
            if item.front_face != front_face:
                ctx.front_face = front_face = item.front_face
            if item.cull_face != cull:
                cull = item.cull_face
                if cull == "none":
                    ctx.disable(moderngl.CULL_FACE)
                else:
                    ctx.enable(moderngl.CULL_FACE)
                    ctx.cull_face = cull
            if item.wireframe != wireframe:
                ctx.wireframe = wireframe = item.wireframe
            t0 = time.perf_counter()
            if item.lines or item.points:
                _render_strokes(item)
            else:
                unflushed = render_flushed(item.vao, item.triangles, unflushed, item.first)
            self.gl_seconds += time.perf_counter() - t0
        for i in range(n_planes):
            ctx.disable_direct(GL_CLIP_DISTANCE0 + i)
        ctx.disable(moderngl.CULL_FACE)
        ctx.front_face = "ccw"
        ctx.wireframe = False
        ctx.depth_func = "<"
        if view == "world":
            self._draw_glyphs(scene, cam, fbo, show)
        err = ctx.error
        if err != "GL_NO_ERROR":
            raise RenderError(f"OpenGL reported {err} while drawing {scene.title or 'the scene'!r}")

    def _draw_list(self, scene, view, cam, w, h, term, term_light) -> list["_Item"]:
        """What to draw for this scene and view: built once, replayed every frame."""
        params = (view, cam, w, h, term, term_light)
        if scene is self._list_scene and params == self._list_params:
            return self._list
        self._prepare(scene)
        if view == "screen":
            outer = transforms.projection(scene.camera, w, h)
        else:
            # The objects keep the scene camera's eye space for lighting; only
            # where they land on screen changes.
            outer = cam.projection(w, h) @ cam.view() @ np.linalg.inv(transforms.view_matrix(scene.camera))
        items = []
        for index, obj in enumerate(scene.objects):
            gm = self.gpu_mesh(obj)
            own = object_state.overrides(obj)
            seen, seen_values = self._states[own][:2]  # the scene as GL sees it for this object
            args = (gm.cbo is not None, term, term_light)  # key_for's arguments besides the scene
            key = self._keys.get((own, args))
            if key is None:
                key = self._keys[(own, args)] = variants.key_for(seen, *args)
            prog = self.program(key)
            for part, first, count in _parts(obj, self._inputs[index], gm.count // (2 if gm.lines else 1 if gm.points else 3)):
                slots, modelview = self._object_uniforms(part)
                item = _Item(gm.vao(self.ctx, prog), self._uniforms[prog.glo],
                             {"u_object": mat4_bytes(outer @ modelview) + slots}, obj.front_face, count, first)
                item.scene, item.scene_values, item.cull_face = seen, seen_values, seen.state.cull_face
                item.lines, item.wireframe = gm.lines, obj.polygon_mode == "line"
                item.points = gm.points
                items += _face_items(item, obj)
        self._list_scene, self._list_params, self._list = scene, params, items
        return items

    def _draw_glyphs(self, scene: Scene, cam: glyphs.WorldCamera, fbo: moderngl.Framebuffer, show: frozenset) -> None:
        """The world view's glyphs: lines and the solid far plane with the depth test, then the
        translucent near plane blended over them (without writing depth)."""
        ctx = self.ctx
        w, h = fbo.size
        if self._line_prog is None:
            vs, fs = variants.line_sources()
            self._line_prog = ctx.program(vertex_shader=vs, fragment_shader=fs)
        key = (glyphs.glyph_inputs(scene), cam, (w, h), show)
        if self._lines is None or self._lines[0] != key:
            parts = glyphs.glyph_geometry(glyphs.glyph_scene(key[0]), cam, (w, h), show)  # drawn from the key alone
            counts = tuple(len(parts[k]) for k in (0, 2, 4))
            data = np.vstack([np.hstack([parts[k], parts[k + 1]]) for k in (0, 2, 4)]).astype("f4")
            if not len(data):
                data = np.zeros((2, 7), "f4")
            if self._lines is not None and self._lines[1].size >= data.nbytes:
                vbo, vao = self._lines[1], self._lines[2]  # dragging a light: same buffer, new lines
                vbo.write(data.tobytes())
            else:
                if self._lines is not None:
                    self._lines[1].release()
                    self._lines[2].release()
                vbo = ctx.buffer(reserve=max(data.nbytes * 2, 4096))
                vbo.write(data.tobytes())
                vao = ctx.vertex_array(self._line_prog, [(vbo, "3f 4f", "in_position", "in_color")])
            self._lines = (key, vbo, vao, counts)
        self._line_prog["u_mvp"].write(mat4_bytes(cam.projection(w, h) @ cam.view()))
        vao, (lines, solid, clear) = self._lines[2], self._lines[3]
        if lines:
            vao.render(moderngl.LINES, vertices=lines)
        if solid:  # the far plane, seen from the eye's side only
            ctx.enable(moderngl.CULL_FACE)
            ctx.cull_face = "back"
            vao.render(moderngl.TRIANGLES, vertices=solid, first=lines)
            ctx.disable(moderngl.CULL_FACE)
        if clear:
            ctx.enable(moderngl.BLEND)
            ctx.blend_func = moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA, moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA
            fbo.depth_mask = False
            vao.render(moderngl.TRIANGLES, vertices=clear, first=lines + solid)
            fbo.depth_mask = True
            ctx.disable(moderngl.BLEND)

    def release(self) -> None:
        self._list_scene, self._list_params, self._list = None, None, []
        for gm in self.meshes.values():
            gm.release()
        self.meshes.clear()
        for prog in self.programs.values():
            prog.release()
        self.programs.clear()
        self._uniforms.clear()
        if self._lines is not None:
            self._lines[1].release()
            self._lines[2].release()
            self._lines = None
        if self._line_prog is not None:
            self._line_prog.release()
            self._line_prog = None

    def stats(self) -> dict[str, int]:
        return {"programs": len(self.programs), "meshes": len(self.meshes), "compiles": self.compiles}
