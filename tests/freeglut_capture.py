"""Capture what freeglut's ``glutSolid*`` functions really draw (test oracle).

Run as a subprocess (freeglut exits the whole process on misuse)::

    DISPLAY=:N python tests/freeglut_capture.py cases.json out.npz [meshes.npz]

``cases.json`` is a list of ``{"key": str, "shape": str, "args": [numbers]}``.
For every case the script draws ``glutSolid<Shape>(*args)`` in GL feedback
mode (``GL_3D_COLOR``) on a fixed-function compatibility context (a GLUT
window's GLX context; no vertex attributes are registered with freeglut, so
freeglut takes its OpenGL 1.1 vertex-array path) and stores, per case:

``<key>/pos``  float64 (T, 3, 3): object-space positions of the vertices of
               every triangle GL emitted, in the order GL emitted them.
``<key>/nrm``  float64 (T, 3, 3): the normal GL used for each of those
               vertices, recovered by lighting (see below).
``<key>/flat_glut``, ``<key>/flat_mesh`` uint8 (2, H, W, 4): only for cases
               whose key is in the optional meshes file (third argument, an
               .npz with ``<key>/positions``, ``<key>/normals``,
               ``<key>/indices``): two views, flat shaded (GL_FLAT) with the
               same lights, depth tested, of freeglut's solid and of that
               mesh drawn with glDrawElements(GL_TRIANGLES). Mesa's feedback
               mode ignores GL_FLAT (it reports each vertex's own color), so
               the provoking vertex is checked through these pictures.
``<key>/count`` int (T,): vertices per feedback polygon (all 3 for triangles).
``<key>/scale`` float: the ortho half-size S used.

Positions: identity modelview, ``glOrtho(-S, S, -S, S, -S, S)`` with ``S`` a
power of two (exact scale), and ``glViewport(-1, -1, 2, 2)`` so that the
window coordinate is the normalized device coordinate itself (viewport scale
1, translate 0: no rounding); depth is ``0.5 * z_ndc + 0.5`` and is inverted
in float64.

Normals: three directional lights along +x, +y and +z with diffuse colors
red, green and blue, every other lighting term zero and material diffuse
white, so each vertex's color is ``(max(n.x, 0), max(n.y, 0), max(n.z, 0))``.
A second pass with the lights along -x, -y, -z gives the negative parts, and
``n = pass1 - pass2``.  GL_NORMALIZE is off, so the normal is freeglut's as
given.

Also stores ``info/renderer``, ``info/version`` and ``info/glut_version``.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import json
import sys

import numpy as np

from OpenGL import GL
from OpenGL.raw.GL.VERSION import GL_1_0 as rawgl

_FLOATS_PER_VERTEX = 7  # GL_3D_COLOR in RGBA mode: x, y, z, r, g, b, a


def _load_glut() -> ctypes.CDLL:
    names = [ctypes.util.find_library("glut"), "libglut.so.3", "libglut.so"]
    for name in names:
        if not name:
            continue
        try:
            return ctypes.CDLL(name)
        except OSError:
            continue
    raise SystemExit("freeglut library not found")


GLUT = _load_glut()
_D = ctypes.c_double
_I = ctypes.c_int

# glutSolid* signatures: argument ctypes per shape.
SIGNATURES: dict[str, tuple] = {
    "Sphere": (_D, _I, _I),
    "Cube": (_D,),
    "Cone": (_D, _D, _I, _I),
    "Torus": (_D, _D, _I, _I),
    "Cylinder": (_D, _D, _I, _I),
    "Teapot": (_D,),
    "Tetrahedron": (),
    "Octahedron": (),
    "Dodecahedron": (),
    "Icosahedron": (),
    "RhombicDodecahedron": (),
}


def _init_window() -> None:
    argc = ctypes.c_int(1)
    argv = (ctypes.c_char_p * 2)(b"freeglut_capture", None)
    GLUT.glutInit(ctypes.byref(argc), argv)
    GLUT.glutInitDisplayMode(0x0000 | 0x0002 | 0x0010)  # RGBA | DOUBLE | DEPTH
    GLUT.glutInitWindowSize(64, 64)
    GLUT.glutCreateWindow.restype = ctypes.c_int
    GLUT.glutCreateWindow(b"capture")


def _draw(shape: str, args: list) -> None:
    types = SIGNATURES[shape]
    fn = getattr(GLUT, "glutSolid" + shape)
    fn.restype = None
    fn.argtypes = list(types)
    fn(*[t(a) for t, a in zip(types, args)])


def _setup_lights(sign: float) -> None:
    GL.glEnable(GL.GL_LIGHTING)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 0.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_FALSE)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_FALSE)
    GL.glDisable(GL.GL_COLOR_MATERIAL)
    GL.glDisable(GL.GL_NORMALIZE)
    GL.glDisable(GL.GL_RESCALE_NORMAL)
    zero = (0.0, 0.0, 0.0, 0.0)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT, zero)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, zero)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_EMISSION, zero)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 0.0)
    for k in range(8):
        GL.glDisable(GL.GL_LIGHT0 + k)
    for k in range(3):
        light = GL.GL_LIGHT0 + k
        direction = [0.0, 0.0, 0.0, 0.0]
        direction[k] = sign
        color = [0.0, 0.0, 0.0, 1.0]
        color[k] = 1.0
        GL.glEnable(light)
        GL.glLightfv(light, GL.GL_POSITION, direction)  # identity modelview
        GL.glLightfv(light, GL.GL_DIFFUSE, color)
        GL.glLightfv(light, GL.GL_AMBIENT, zero)
        GL.glLightfv(light, GL.GL_SPECULAR, zero)
        GL.glLightf(light, GL.GL_SPOT_CUTOFF, 180.0)


def _feedback(shape: str, args: list, scale: float, capacity: int):
    """Draw once in feedback mode; return (counts, vertices (V, 7) float32)."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-scale, scale, -scale, scale, -scale, scale)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    while True:
        buf = np.zeros(capacity, dtype=np.float32)
        rawgl.glFeedbackBuffer(capacity, GL.GL_3D_COLOR, buf.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
        rawgl.glRenderMode(GL.GL_FEEDBACK)
        _draw(shape, args)
        used = rawgl.glRenderMode(GL.GL_RENDER)
        if used >= 0:
            break
        capacity *= 4  # overflow: glRenderMode returned -1
    counts: list[int] = []
    verts: list[np.ndarray] = []
    i = 0
    while i < used:
        token = int(buf[i])
        if token == GL.GL_POLYGON_TOKEN:
            n = int(buf[i + 1])
            block = buf[i + 2 : i + 2 + n * _FLOATS_PER_VERTEX].reshape(n, _FLOATS_PER_VERTEX)
            counts.append(n)
            verts.append(block.copy())
            i += 2 + n * _FLOATS_PER_VERTEX
        elif token == GL.GL_PASS_THROUGH_TOKEN:
            i += 2
        else:
            raise SystemExit(f"unexpected feedback token {token:#x} for {shape}{args}")
    allv = np.concatenate(verts) if verts else np.zeros((0, _FLOATS_PER_VERTEX), np.float32)
    return np.asarray(counts, dtype=np.int64), allv, capacity


IMAGE_SIZE = 96
VIEWS = ((0.0, 0.0), (35.0, -50.0))  # (rotation about x, then about y), degrees


def _draw_mesh(positions: np.ndarray, normals: np.ndarray, indices: np.ndarray) -> None:
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, positions)
    GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
    GL.glDrawElements(GL.GL_TRIANGLES, indices.size, GL.GL_UNSIGNED_INT, indices)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)


def _flat_images(draw, scale: float) -> np.ndarray:
    """Flat-shaded, lit pictures of ``draw()`` from each of VIEWS: (views, H, W, 4) uint8."""
    _setup_lights(1.0)
    GL.glShadeModel(GL.GL_FLAT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glViewport(0, 0, IMAGE_SIZE, IMAGE_SIZE)
    images = []
    for ax, ay in VIEWS:
        GL.glClearColor(0.5, 0.5, 0.5, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glOrtho(-scale, scale, -scale, scale, -scale, scale)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glRotated(ax, 1.0, 0.0, 0.0)
        GL.glRotated(ay, 0.0, 1.0, 0.0)
        draw()
        GL.glFinish()
        pixels = GL.glReadPixels(0, 0, IMAGE_SIZE, IMAGE_SIZE, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        images.append(np.frombuffer(pixels, dtype=np.uint8).reshape(IMAGE_SIZE, IMAGE_SIZE, 4))
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glViewport(-1, -1, 2, 2)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    return np.stack(images)


def capture(cases: list[dict], meshes: dict | None = None) -> dict[str, np.ndarray]:
    _init_window()
    # Draw into a framebuffer object: a window-system framebuffer is stored
    # upside down by Mesa, which reports feedback y as (height - y) and loses
    # precision; an FBO has no flip.
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    rbo = GL.glGenRenderbuffers(1)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rbo)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, IMAGE_SIZE, IMAGE_SIZE)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, rbo)
    depth = GL.glGenRenderbuffers(1)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH_COMPONENT24, IMAGE_SIZE, IMAGE_SIZE)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT, GL.GL_RENDERBUFFER, depth)
    GL.glViewport(-1, -1, 2, 2)  # window coordinate == NDC, exactly
    GL.glDepthRange(0.0, 1.0)
    GL.glDisable(GL.GL_CULL_FACE)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    out: dict[str, np.ndarray] = {
        "info/renderer": np.array(GL.glGetString(GL.GL_RENDERER).decode()),
        "info/version": np.array(GL.glGetString(GL.GL_VERSION).decode()),
    }
    GLUT.glutGet.restype = ctypes.c_int
    out["info/glut_version"] = np.array(GLUT.glutGet(0x01FC))  # GLUT_VERSION
    capacity = 1 << 16
    for case in cases:
        key, shape, args = case["key"], case["shape"], case["args"]
        # Pass 0: find the extent, then pick a power-of-two ortho box.
        _setup_lights(1.0)
        counts, v, capacity = _feedback(shape, args, 1024.0, capacity)
        probe = v[:, :3].astype(np.float64)
        probe[:, 2] = (probe[:, 2] - 0.5) * 2.0
        extent = float(np.abs(probe).max()) * 1024.0 if len(v) else 1.0
        scale = 2.0 ** np.ceil(np.log2(max(extent, 1e-3) * 1.25))
        counts, vpos, capacity = _feedback(shape, args, scale, capacity)
        _setup_lights(-1.0)
        counts2, vneg, capacity = _feedback(shape, args, scale, capacity)
        if not np.array_equal(counts, counts2) or not np.array_equal(vpos[:, :3], vneg[:, :3]):
            raise SystemExit(f"feedback not reproducible for {key}")
        win = vpos[:, :3].astype(np.float64)
        ndc = win.copy()
        ndc[:, 2] = (win[:, 2] - 0.5) * 2.0
        obj = ndc * scale
        # glOrtho maps z_eye -> -z_eye/S, and z_eye == z_obj (identity modelview)
        obj[:, 2] = -obj[:, 2]
        nrm = vpos[:, 3:6].astype(np.float64) - vneg[:, 3:6].astype(np.float64)
        out[f"{key}/count"] = counts
        if len(counts) and np.all(counts == 3):
            out[f"{key}/pos"] = obj.reshape(-1, 3, 3)
            out[f"{key}/nrm"] = nrm.reshape(-1, 3, 3)
        else:
            out[f"{key}/pos"] = obj
            out[f"{key}/nrm"] = nrm
        out[f"{key}/scale"] = np.array(scale)
        if meshes is not None and f"{key}/indices" in meshes:
            pos = np.ascontiguousarray(meshes[f"{key}/positions"], dtype=np.float32)
            nrm_ = np.ascontiguousarray(meshes[f"{key}/normals"], dtype=np.float32)
            idx = np.ascontiguousarray(meshes[f"{key}/indices"], dtype=np.uint32)
            out[f"{key}/flat_glut"] = _flat_images(lambda: _draw(shape, args), scale)
            out[f"{key}/flat_mesh"] = _flat_images(lambda: _draw_mesh(pos, nrm_, idx), scale)
    return out


def main(argv: list[str]) -> int:
    if len(argv) not in (3, 4):
        print(__doc__)
        return 2
    with open(argv[1]) as fh:
        cases = json.load(fh)
    meshes = dict(np.load(argv[3])) if len(argv) == 4 else None
    result = capture(cases, meshes)
    np.savez(argv[2], **result)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
