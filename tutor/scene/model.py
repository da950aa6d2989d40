"""The OpenGL 1.x lighting state as plain, immutable data.

Every class here is a frozen dataclass whose fields are named as OpenGL names
the parameter (snake_case) and whose defaults are OpenGL's defaults, exactly as
``docs/scene-format.md`` specifies.  Vectors and colors are tuples of floats, so
a scene is hashable, comparable with ``==`` and safe to share: an edit makes a
new scene (``dataclasses.replace`` or :func:`tutor.scene.edit.set_path`).

This module imports nothing of the tutor, and nothing of GL.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from . import fields
from .fields import NON_NEGATIVE, POSITIVE, FieldInfo, N_, Range, described, gl_field, info
from .quadrics import GLU_ARG_INFO, GLU_MIN_TESSELLATION, GLU_SHAPE_ARGS

Color = tuple[float, float, float, float]
Vec3 = tuple[float, float, float]
Vec4 = tuple[float, float, float, float]

FORMAT_VERSION = 1

MAX_LIGHTS = 8
MAX_CLIP_PLANES = 6

WHITE: Color = (1.0, 1.0, 1.0, 1.0)
BLACK: Color = (0.0, 0.0, 0.0, 1.0)
# GL holds its defaults as float32, as it holds a value a file gives (tutor.scene.numbers):
F32_0_2 = 0.20000000298023224  # the float32 nearest 0.2
F32_0_8 = 0.800000011920929  # the float32 nearest 0.8


_COLOR_SPEED = 0.005


@dataclass(frozen=True)
class LookAt:
    """gluLookAt(eye, center, up)."""

    eye: Vec3 = gl_field(
        (0.0, 0.0, 0.0), kind="vec3", gl="gluLookAt eye", label="eye", no_default=N_("(0, 0, 0) (no gluLookAt)"),
        help=N_("gluLookAt eye: where the camera is, in world coordinates."))
    center: Vec3 = gl_field(
        (0.0, 0.0, -1.0), kind="vec3", gl="gluLookAt center", label="center",
        help=N_("gluLookAt center: the point the camera looks at."))
    up: Vec3 = gl_field(
        (0.0, 1.0, 0.0), kind="vec3", gl="gluLookAt up", label="up",
        help=N_("gluLookAt up: which way is up on the screen."))


@dataclass(frozen=True)
class Perspective:
    """gluPerspective(fovy, width/height, near, far).  GL has no default projection of this
    kind: the defaults here are the tutor's, for a new one."""

    fovy: float = gl_field(
        60.0, kind="number", gl="gluPerspective fovy", label="fovy", speed=0.25, no_default=N_("(the program's)"),
        range=Range(lo=0.0, hi=180.0, lo_open=True, hi_open=True, text=N_("0..180 (exclusive)")),
        help=N_("gluPerspective fovy: the vertical field of view in degrees."))
    near: float = gl_field(
        0.5, kind="number", gl="gluPerspective zNear", label="near", range=POSITIVE, no_default=N_("(the program's)"),
        help=N_("gluPerspective zNear: the near clipping distance."))
    far: float = gl_field(
        50.0, kind="number", gl="gluPerspective zFar", label="far", range=POSITIVE, no_default=N_("(the program's)"),
        help=N_("gluPerspective zFar: the far clipping distance, beyond zNear."))


ORTHO_NAMES = ("left", "right", "bottom", "top", "near", "far")


@dataclass(frozen=True)
class Camera:
    """The viewing transform and the projection.

    ``look_at`` None means an identity viewing transform.  With neither
    ``perspective`` nor ``ortho`` the projection is ``ortho = (-1, 1, -1, 1,
    -1, 1)``; an ortho box is widened to the viewport's aspect as the
    lecture's ``reshape()`` does.
    """

    look_at: LookAt | None = None
    perspective: Perspective | None = None
    ortho: tuple[float, float, float, float, float, float] | None = gl_field(
        None, kind="vec6", gl="glOrtho", label="ortho", no_default=N_("(-1, 1, -1, 1, -1, 1)"),
        help=N_("glOrtho(left, right, bottom, top, near, far): a parallel projection."))

    def ortho_box(self) -> tuple[float, float, float, float, float, float]:
        """The glOrtho arguments before widening (the default when none)."""
        return self.ortho if self.ortho is not None else (-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)


@dataclass(frozen=True)
class ColorMaterial:
    """glColorMaterial(face, mode) with GL_COLOR_MATERIAL enabled."""

    face: str = gl_field(
        "front_and_back", kind="choice", gl="glColorMaterial face", label="face",
        choices=((N_("front"), "GL_FRONT"), (N_("back"), "GL_BACK"), (N_("front_and_back"), "GL_FRONT_AND_BACK")),
        help=N_("glColorMaterial face: which faces' material follows glColor."))
    mode: str = gl_field(
        "ambient_and_diffuse", kind="choice", gl="glColorMaterial mode", label="mode",
        choices=((N_("ambient"), "GL_AMBIENT"), (N_("diffuse"), "GL_DIFFUSE"), (N_("specular"), "GL_SPECULAR"),
                 (N_("emission"), "GL_EMISSION"), (N_("ambient_and_diffuse"), "GL_AMBIENT_AND_DIFFUSE")),
        help=N_("glColorMaterial mode: which material colors glColor sets while GL_COLOR_MATERIAL is on."))


SHADINGS = ("flat", "smooth", "per-pixel")


@dataclass(frozen=True)
class State:
    """glEnable/glDisable state and the shading."""

    lighting: bool = gl_field(
        False, kind="bool", gl="GL_LIGHTING", call="glEnable", label="GL_LIGHTING",
        help=N_("glEnable(GL_LIGHTING): compute each vertex's color from the lights and the material; "
             "off, the vertex takes glColor as it is."))
    shading: str = gl_field(
        "smooth", kind="choice", gl="glShadeModel", call="glShadeModel", label=N_("shading"),
        choices=((N_("flat"), "GL_FLAT"), (N_("smooth"), "GL_SMOOTH"), (N_("per-pixel"), "GL_SMOOTH")),
        help=N_("glShadeModel: flat gives each triangle its last vertex's color; smooth (Gouraud) "
             "interpolates the vertices' colors. per-pixel evaluates the same equation at every pixel "
             "(Phong shading), which GL 1.x cannot: the exported C draws it smooth."))
    specular_model: str = gl_field(
        "blinn", kind="choice", gl="the tutor's specular model", label=N_("specular model"),
        choices=((N_("blinn"), "(N.H)^shininess"), (N_("phong"), "(V.R)^shininess")),
        default_note=N_("GL's own"),
        help=N_("The highlight's formula, a teaching option (not GL state): blinn is what OpenGL computes, "
             "max(N.H, 0)^shininess with H = normalize(L + V); phong is the lecture's max(V.R, 0)^shininess "
             "with R = 2 (N.L) N - L, the light reflected about the normal. For the same exponent Blinn's "
             "highlight is the wider one (with the light near the eye, n_Blinn = 4 n_Phong gives about the same). "
             "The exported C always draws GL's (blinn)."))
    normalize: bool = gl_field(
        False, kind="bool", gl="GL_NORMALIZE", call="glEnable", label="GL_NORMALIZE",
        help=N_("glEnable(GL_NORMALIZE): rescale every normal to length 1 after the modelview matrix, "
             "so glScale does not brighten or darken the lighting."))
    rescale_normal: bool = gl_field(
        False, kind="bool", gl="GL_RESCALE_NORMAL", call="glEnable", label="GL_RESCALE_NORMAL",
        help=N_("glEnable(GL_RESCALE_NORMAL): undo a uniform glScale on the normals (cheaper than "
             "GL_NORMALIZE, exact only for uniform scales and unit normals)."))
    depth_test: bool = gl_field(
        False, kind="bool", gl="GL_DEPTH_TEST", call="glEnable", label="GL_DEPTH_TEST",
        help=N_("glEnable(GL_DEPTH_TEST): hide what is behind something nearer."))
    cull_face: str = gl_field(
        "none", kind="choice", gl="GL_CULL_FACE", call="glCullFace", label=N_("cull face"),
        choices=((N_("none"), ""), (N_("back"), "GL_BACK"), (N_("front"), "GL_FRONT"), (N_("front_and_back"), "GL_FRONT_AND_BACK")),
        help=N_("glCullFace + glEnable(GL_CULL_FACE): skip the triangles that face away (back) or toward "
             "(front) the eye; none: glDisable(GL_CULL_FACE)."))
    color_material: ColorMaterial | None = None
    clip_planes: tuple[Vec4, ...] = gl_field(
        (), kind="planes", gl="glClipPlane", label=N_("clip planes"), no_default=N_("(0, 0, 0, 0)"),
        help=N_("glClipPlane(a, b, c, d): keeps the points where ax + by + cz + d >= 0 (eye space of the "
             "modelview matrix current at the call)."))
    depth_func: str = gl_field(
        "less", kind="choice", gl="glDepthFunc", call="glDepthFunc", label="glDepthFunc",
        choices=((N_("less"), "GL_LESS"), (N_("lequal"), "GL_LEQUAL"), (N_("equal"), "GL_EQUAL"),
                 (N_("greater"), "GL_GREATER"), (N_("gequal"), "GL_GEQUAL"), (N_("notequal"), "GL_NOTEQUAL"),
                 (N_("never"), "GL_NEVER"), (N_("always"), "GL_ALWAYS")),
        help=N_("glDepthFunc: with GL_DEPTH_TEST on, a fragment is drawn when its depth compares so with the "
             "depth already there: less (GL's default) keeps the nearer one, lequal also an equal one."))


@dataclass(frozen=True)
class LightModel:
    """glLightModel parameters."""

    ambient: Color = gl_field(
        (F32_0_2, F32_0_2, F32_0_2, 1.0), kind="color", gl="GL_LIGHT_MODEL_AMBIENT", call="glLightModelfv",
        label=N_("global ambient"), speed=_COLOR_SPEED,
        help=N_("GL_LIGHT_MODEL_AMBIENT: the global ambient light, added to every lit vertex as material "
             "ambient x this color, whether or not any light is on."))
    local_viewer: bool = gl_field(
        False, kind="bool", gl="GL_LIGHT_MODEL_LOCAL_VIEWER", call="glLightModeli", label=N_("local viewer"),
        help=N_("GL_LIGHT_MODEL_LOCAL_VIEWER: true takes the direction to the eye from each vertex "
             "(highlights as a near eye sees them); false takes it as (0, 0, 1), faster."))
    two_side: bool = gl_field(
        False, kind="bool", gl="GL_LIGHT_MODEL_TWO_SIDE", call="glLightModeli", label=N_("two-sided"),
        help=N_("GL_LIGHT_MODEL_TWO_SIDE: true lights back faces with the back material and the normal "
             "reversed; false lights every face as a front face."))
    color_control: str = gl_field(
        "single_color", kind="choice", gl="GL_LIGHT_MODEL_COLOR_CONTROL", call="glLightModeli",
        label=N_("color control"),
        choices=((N_("single_color"), "GL_SINGLE_COLOR"), (N_("separate_specular_color"), "GL_SEPARATE_SPECULAR_COLOR")),
        help=N_("GL_LIGHT_MODEL_COLOR_CONTROL: separate specular adds the highlight after texturing, "
             "as a second color; single color sums everything into one."))


LIGHT_KINDS = (N_("directional"), N_("point"), N_("spot"))
NEW_SPOT_CUTOFF = 30.0  # the cone a light switched to "spot" starts with (the tutor's choice, not GL's)


def default_light_color(light_id: int) -> Color:
    """GL_DIFFUSE's and GL_SPECULAR's default: white for GL_LIGHT0, black for the others."""
    return WHITE if light_id == 0 else BLACK


@dataclass(frozen=True)
class Light:
    """One of GL_LIGHT0..GL_LIGHT7.

    ``diffuse`` and ``specular`` default to GL's per-light defaults (white for
    light 0, black otherwise) when left as None.
    """

    id: int = gl_field(
        0, kind="int", gl="GL_LIGHTi", label="id", range=Range(lo=0, hi=MAX_LIGHTS - 1),
        help=N_("Which light: GL_LIGHT0 + id."))
    enabled: bool = gl_field(
        True, kind="bool", gl="GL_LIGHTi", call="glEnable", label=N_("on (glEnable)"),
        help=N_("glEnable(GL_LIGHTi): a disabled light adds nothing."))
    frame: str = gl_field(
        "world", kind="choice", gl="glLightfv(GL_POSITION) order", label=N_("frame"),
        choices=((N_("world"), "after gluLookAt"), (N_("eye"), "before gluLookAt")),
        help=N_("world: GL_POSITION is set after gluLookAt, so the light is fixed in the scene; eye: "
             "before it, so the light moves with the eye."))
    position: Vec4 = gl_field(
        (0.0, 0.0, 1.0, 0.0), kind="vec4", gl="GL_POSITION", call="glLightfv", label=N_("position"),
        modelview=True, default_note=N_("directional, from +z"),
        component_help=((3, N_("GL_POSITION w: 0 makes a directional light (x, y, z is the direction it comes "
                               "from, attenuation and spot do nothing); 1 makes a positional light at (x, y, z)."),
                         N_("0 (directional)")),),
        component_steps=((3, (0.0, 1.0)),),
        help=N_("GL_POSITION: where the light is (w = 1) or where it shines from (w = 0). It is transformed "
             "by the modelview matrix current when glLightfv is called: after gluLookAt it is fixed in the "
             "world, before it moves with the eye."))
    ambient: Color = gl_field(
        (0.0, 0.0, 0.0, 1.0), kind="color", gl="GL_AMBIENT", call="glLightfv", label=N_("ambient"),
        speed=_COLOR_SPEED,
        help=N_("GL_AMBIENT of the light: light that reaches every surface from every direction; multiplied "
             "by the material's ambient."))
    diffuse: Color = gl_field(
        None, kind="color", gl="GL_DIFFUSE", call="glLightfv", label=N_("diffuse"), speed=_COLOR_SPEED,
        per_light_default=True, start=WHITE,
        help=N_("GL_DIFFUSE of the light: scattered equally in all directions, scaled by max(N.L, 0); "
             "multiplied by the material's diffuse."))
    specular: Color = gl_field(
        None, kind="color", gl="GL_SPECULAR", call="glLightfv", label=N_("specular"), speed=_COLOR_SPEED,
        per_light_default=True, start=WHITE,
        help=N_("GL_SPECULAR of the light: the highlight, scaled by max(N.H, 0)^shininess; multiplied by "
             "the material's specular."))
    spot_direction: Vec3 = gl_field(
        (0.0, 0.0, -1.0), kind="vec3", gl="GL_SPOT_DIRECTION", call="glLightfv", label=N_("spot direction"),
        modelview=True,
        help=N_("GL_SPOT_DIRECTION: the axis of the spot cone (transformed by the modelview matrix like the "
             "position; w is always 0). Only used when the cutoff is below 180."))
    spot_exponent: float = gl_field(
        0.0, kind="number", gl="GL_SPOT_EXPONENT", call="glLightf", label=N_("spot exponent"),
        range=Range(lo=0.0, hi=128.0), speed=0.25, default_note=N_("uniform inside the cone"),
        help=N_("GL_SPOT_EXPONENT: how the light falls off from the cone's axis, "
             "spot factor = max(-L.D, 0)^exponent."))
    spot_cutoff: float = gl_field(
        180.0, kind="number", gl="GL_SPOT_CUTOFF", call="glLightf", label=N_("spot cutoff"),
        range=Range(lo=0.0, hi=90.0, also=(180.0,), text=N_("0..90 (or 180)")), speed=0.25,
        default_note=N_("not a spot light"),
        help=N_("GL_SPOT_CUTOFF: half the cone's opening angle in degrees; 180 for no spot light at all. "
             "Outside the cone the light contributes nothing."))
    constant_attenuation: float = gl_field(
        1.0, kind="number", gl="GL_CONSTANT_ATTENUATION", call="glLightf", label=N_("constant att."),
        range=NON_NEGATIVE, speed=0.005,
        help=N_("GL_CONSTANT_ATTENUATION k_c: attenuation = 1 / (k_c + k_l d + k_q d^2), d the distance "
             "to the light; positional lights only."))
    linear_attenuation: float = gl_field(
        0.0, kind="number", gl="GL_LINEAR_ATTENUATION", call="glLightf", label=N_("linear att."),
        range=NON_NEGATIVE, speed=0.005,
        help=N_("GL_LINEAR_ATTENUATION k_l: attenuation = 1 / (k_c + k_l d + k_q d^2); positional lights only."))
    quadratic_attenuation: float = gl_field(
        0.0, kind="number", gl="GL_QUADRATIC_ATTENUATION", call="glLightf", label=N_("quadratic att."),
        range=NON_NEGATIVE, speed=0.005,
        help=N_("GL_QUADRATIC_ATTENUATION k_q: attenuation = 1 / (k_c + k_l d + k_q d^2), the physically "
             "right fall-off; positional lights only."))

    def __post_init__(self) -> None:
        if self.diffuse is None:
            object.__setattr__(self, "diffuse", default_light_color(self.id))
        if self.specular is None:
            object.__setattr__(self, "specular", default_light_color(self.id))

    @property
    def directional(self) -> bool:
        return self.position[3] == 0.0

    @property
    def kind(self) -> str:
        """"directional", "point" or "spot" (one of :data:`LIGHT_KINDS`)."""
        return "directional" if self.directional else ("spot" if self.spot else "point")

    def as_kind(self, kind: str) -> "Light":
        """This light made ``kind``: GL_POSITION's w 0 or 1, and a spot cone of
        :data:`NEW_SPOT_CUTOFF` degrees (or GL's no-spot default)."""
        if kind not in LIGHT_KINDS:
            raise ValueError(f"{kind!r} is not one of {', '.join(LIGHT_KINDS)}")
        if kind == self.kind:
            return self
        w = 0.0 if kind == "directional" else 1.0
        cutoff = NEW_SPOT_CUTOFF if kind == "spot" else fields.default_of(Light, "spot_cutoff")
        return dataclasses.replace(self, position=(*self.position[:3], w), spot_cutoff=cutoff)

    @property
    def spot(self) -> bool:
        return self.spot_cutoff != 180.0

    @property
    def attenuated(self) -> bool:
        return any(getattr(self, d.name) != d.default for d in described(Light) if d.name.endswith("_attenuation"))


@dataclass(frozen=True)
class Material:
    """glMaterial parameters for one face."""

    ambient: Color = gl_field(
        (F32_0_2, F32_0_2, F32_0_2, 1.0), kind="color", gl="GL_AMBIENT", call="glMaterialfv", label=N_("ambient"),
        speed=_COLOR_SPEED,
        help=N_("GL_AMBIENT of the material: how much ambient light (global and per light) it reflects."))
    diffuse: Color = gl_field(
        (F32_0_8, F32_0_8, F32_0_8, 1.0), kind="color", gl="GL_DIFFUSE", call="glMaterialfv", label=N_("diffuse"),
        speed=_COLOR_SPEED,
        help=N_("GL_DIFFUSE of the material: its color under direct light; the alpha of the lit color is "
             "the diffuse alpha."))
    specular: Color = gl_field(
        (0.0, 0.0, 0.0, 1.0), kind="color", gl="GL_SPECULAR", call="glMaterialfv", label=N_("specular"),
        speed=_COLOR_SPEED, default_note=N_("no highlight"),
        help=N_("GL_SPECULAR of the material: the color of its highlight."))
    emission: Color = gl_field(
        (0.0, 0.0, 0.0, 1.0), kind="color", gl="GL_EMISSION", call="glMaterialfv", label=N_("emission"),
        speed=_COLOR_SPEED,
        help=N_("GL_EMISSION of the material: light the surface gives off itself, added unchanged; it does "
             "not light anything else."))
    shininess: float = gl_field(
        0.0, kind="number", gl="GL_SHININESS", call="glMaterialfv", label=N_("shininess"),
        range=Range(lo=0.0, hi=128.0), speed=0.25,
        help=N_("GL_SHININESS: the specular exponent. Higher is a smaller, sharper highlight."))


@dataclass(frozen=True)
class Transform:
    """One of glTranslatef(x, y, z), glRotatef(angle, x, y, z), glScalef(x, y, z)."""

    kind: str  # "translate" | "rotate" | "scale"
    values: tuple[float, ...]


# Shape name -> ordered (argument, default) pairs, as GLUT names them.
ArgValue = float | int | str | bool
SHAPE_ARGS: dict[str, tuple[tuple[str, ArgValue], ...]] = {
    "sphere": (("radius", 1.0), ("slices", 20), ("stacks", 16)),
    "cube": (("size", 1.0),),
    "cone": (("base", 1.0), ("height", 1.0), ("slices", 20), ("stacks", 16)),
    "torus": (("inner_radius", 0.25), ("outer_radius", 0.75), ("sides", 28), ("rings", 28)),
    "cylinder": (("radius", 1.0), ("height", 1.0), ("slices", 20), ("stacks", 16)),
    "teapot": (("size", 1.0),),
    "tetrahedron": (),
    "octahedron": (),
    "dodecahedron": (),
    "icosahedron": (),
    "rhombic_dodecahedron": (),
    "triangles": (),
    # A Wavefront OBJ model, prepared as Nate Robins' glm.c prepares it (tutor.geometry.obj).
    "obj": (("path", ""), ("normals", "smooth"), ("smoothing_angle", 90.0), ("unitize", True), ("materials", "mtl")),
    # Line segments, two vertices each, as glBegin(GL_LINES) draws them (strips and loops as their segments).
    "lines": (),
}
#: The shapes that hold their own vertices (and normals and colors) in the object.
VERTEX_SHAPES = ("triangles", "lines")
SHAPE_ARGS.update(GLU_SHAPE_ARGS)  # GLU's quadrics (tutor.scene.quadrics)
#: The arguments of shape = "obj" that are file-level choices, not GLUT numbers.
OBJ_ARGS = tuple(name for name, _ in SHAPE_ARGS["obj"])
INT_ARGS = frozenset({"slices", "stacks", "sides", "rings"})
_TESSELLATION_HELP = N_("GLUT tessellation: more pieces, smoother silhouettes and highlights (Gouraud "
                         "shading interpolates between the vertices).")
_GLUT_ARG_HELP = {"radius": N_("GLUT's radius argument."), "size": N_("GLUT's size argument."),
                  "base": N_("GLUT's base argument."), "height": N_("GLUT's height argument."),
                  "inner_radius": N_("GLUT's inner radius argument."), "outer_radius": N_("GLUT's outer radius argument.")}
# The GLUT arguments are no dataclass fields (Object.args holds them): their descriptions.
SHAPE_ARG_INFO: dict[str, FieldInfo] = {
    **{name: FieldInfo(kind="int", gl=f"glutSolid* {name}", label=name, speed=0.2, no_default=N_("(the program's)"),
                       help=_TESSELLATION_HELP) for name in sorted(INT_ARGS)},
    **{name: FieldInfo(kind="number", gl=f"glutSolid* {name}", label=name.replace("_", " "), range=POSITIVE,
                       no_default=N_("(the program's)"), help=_GLUT_ARG_HELP[name])
       for name in ("radius", "size", "base", "height", "inner_radius", "outer_radius")},
    "path": FieldInfo(kind="text", gl="glmReadOBJ", label="path", no_default="(required)",
                      help="The .obj file, relative to the scene file (or absolute). Its .mtl files (mtllib) "
                           "are read from beside it."),
    "normals": FieldInfo(kind="choice", gl="glmFacetNormals / glmVertexNormals", label="normals",
                         choices=(("file", "the file's vn"), ("facet", "glmFacetNormals"),
                                  ("smooth", "glmVertexNormals")),
                         help="file: the normals the file gives (vn); facet: each triangle's own normal "
                              "(glmFacetNormals, faceted whatever the shade model); smooth: each corner averages "
                              "the facet normals around its vertex within the smoothing angle (glmVertexNormals)."),
    "smoothing_angle": FieldInfo(kind="number", gl="glmVertexNormals angle", label="smoothing angle",
                                 range=Range(lo=0.0, hi=180.0), speed=0.5,
                                 help="glmVertexNormals(model, angle): facets meeting at more than this angle "
                                      "(degrees) keep a hard edge; Nate's tutors use 90."),
    "unitize": FieldInfo(kind="bool", gl="glmUnitize", label="unitize",
                         help="glmUnitize: move the model's bounding box to the origin and scale it to fit "
                              "[-1, 1], as Nate's tutors do; off, the file's coordinates are drawn as they are."),
    "materials": FieldInfo(kind="choice", gl="glmDraw GLM_MATERIAL", label="materials",
                           choices=(("mtl", "GLM_MATERIAL"), ("object", "")),
                           help="mtl: each usemtl group is drawn with its .mtl material (Ka, Kd, Ks, Ke, Ns, d as "
                                "glMaterialfv(GL_FRONT_AND_BACK, ...), Ns / 1000 * 128 as GL_SHININESS); "
                                "object: the whole model takes this object's material."),
}
SHAPE_ARG_INFO.update(GLU_ARG_INFO)
# GLUT's smallest accepted tessellation per argument and shape: freeglut 3.x
# generates nothing for a sphere with slices == 0 or stacks < 2, a cone or a
# cylinder with slices == 0 or stacks < 1, a torus with sides < 2 or rings < 2.
MIN_TESSELLATION: dict[tuple[str, str], int] = {
    ("sphere", "slices"): 1,
    ("sphere", "stacks"): 2,
    ("cone", "slices"): 1,
    ("cone", "stacks"): 1,
    ("cylinder", "slices"): 1,
    ("cylinder", "stacks"): 1,
    ("torus", "sides"): 2,
    ("torus", "rings"): 2,
}
MIN_TESSELLATION.update(GLU_MIN_TESSELLATION)
MAX_TESSELLATION = 4096
#: The largest window width or height (pixels) a scene or `render --size` may ask for.
MAX_SIZE = 16384


@dataclass(frozen=True)
class Object:
    """One glutSolid* or glutWire* call (or a triangle or line list, or an OBJ model) with its transforms,
    materials and the GL state it is drawn with where that is its own.

    ``args`` holds the GLUT arguments as ``(name, value)`` pairs in GLUT's
    order (see :data:`SHAPE_ARGS`), or an OBJ model's path and options
    (:data:`OBJ_ARGS`: the path as the file was read, resolved against the
    scene file's folder by the reader); :meth:`arg` reads one.  ``material`` and
    ``back_material`` are a name (the scene's ``[materials]`` or a preset) or an
    inline :class:`Material`; ``material`` None means GL's default material.
    """

    shape: str = "sphere"
    args: tuple[tuple[str, ArgValue], ...] = ()
    transform: tuple[Transform, ...] = ()
    material: str | Material | None = None
    back_material: str | Material | None = None
    color: Color = gl_field(
        (1.0, 1.0, 1.0, 1.0), kind="color", gl="glColor4f", call="glColor4fv", label=N_("color"), speed=_COLOR_SPEED,
        help=N_("glColor: the vertex color. Unlit it is the color drawn; lit, it matters only through "
             "GL_COLOR_MATERIAL."))
    front_face: str = gl_field(
        None, kind="choice", gl="glFrontFace", call="glFrontFace", label=N_("front face"),
        choices=((N_("ccw"), "GL_CCW"), (N_("cw"), "GL_CW")), no_default=N_("ccw (cw for the teapot, as GLUT draws it)"),
        help=N_("glFrontFace: which winding faces the eye on a front face: counter-clockwise (GL's default) "
             "or clockwise."))
    # shape = "triangles" or "lines" only:
    vertices: tuple[Vec3, ...] = ()
    normals: tuple[Vec3, ...] | None = None
    colors: tuple[Color, ...] | None = None
    # The GL state this object is drawn with where it is not the scene's (None: the scene's);
    # tutor/scene/object_state.py says how they combine with the scene's state and lights.
    lighting: bool | None = gl_field(
        None, kind="bool", gl="GL_LIGHTING", call="glEnable", label="GL_LIGHTING", no_default=N_("(the scene's)"),
        help=N_("glEnable(GL_LIGHTING) or glDisable(GL_LIGHTING) while this object is drawn: off, it takes "
             "glColor as it is (a sun drawn unlit beside a lit planet)."))
    lights: tuple[int, ...] | None = gl_field(
        None, kind="ids", gl="GL_LIGHTi", call="glEnable", label=N_("lights on"), no_default=N_("(the scene's)"),
        range=Range(lo=0, hi=MAX_LIGHTS - 1),
        help=N_("The lights enabled (glEnable(GL_LIGHTi)) while this object is drawn, by id; each must be one "
             "of the scene's lights. The others add nothing to it."))
    shading: str | None = gl_field(
        None, kind="choice", gl="glShadeModel", call="glShadeModel", label=N_("shading"),
        choices=((N_("flat"), "GL_FLAT"), (N_("smooth"), "GL_SMOOTH"), (N_("per-pixel"), "GL_SMOOTH")),
        no_default=N_("(the scene's)"),
        help=N_("glShadeModel while this object is drawn: flat gives each triangle its last vertex's color; "
             "smooth interpolates the vertices' colors. per-pixel evaluates the equation at each of this "
             "object's pixels (Phong shading), which GL 1.x cannot: the exported C draws it smooth."))
    cull_face: str | None = gl_field(
        None, kind="choice", gl="GL_CULL_FACE", call="glCullFace", label=N_("cull face"),
        choices=((N_("none"), ""), (N_("back"), "GL_BACK"), (N_("front"), "GL_FRONT"), (N_("front_and_back"), "GL_FRONT_AND_BACK")),
        no_default=N_("(the scene's)"),
        help=N_("glCullFace + glEnable(GL_CULL_FACE) while this object is drawn: skip its triangles that face "
             "away (back) or toward (front) the eye; none: glDisable(GL_CULL_FACE)."))
    # How it is drawn (None: filled, GL's default):
    wire: bool | None = gl_field(
        None, kind="bool", gl="glutWire*", label=N_("wire"), no_default=N_("solid (glutSolid*)"),
        help=N_("glutWire* in place of glutSolid*: the lines freeglut draws for the shape (a sphere's "
             "meridians and rings, a cube's edges), lit at each vertex as GL lights lines."))
    polygon_mode: str | None = gl_field(
        None, kind="choice", gl="glPolygonMode", call="glPolygonMode", label=N_("polygon mode"),
        choices=((N_("fill"), "GL_FILL"), (N_("line"), "GL_LINE")), no_default=N_("fill"),
        help=N_("glPolygonMode(GL_FRONT_AND_BACK, mode) while this object is drawn: line draws only the "
             "edges of its triangles, as lines."))
    # GLU quadrics (shape glu_*) only: gluQuadricDrawStyle (None: GLU_FILL); tutor/geometry/glu_lines.py draws it
    draw_style: str | None = gl_field(
        None, kind="choice", gl="gluQuadricDrawStyle", call="gluQuadricDrawStyle", label=N_("draw style"),
        choices=((N_("fill"), "GLU_FILL"), (N_("line"), "GLU_LINE"), (N_("silhouette"), "GLU_SILHOUETTE"),
                 (N_("points"), "GLU_POINT")),
        no_default=N_("fill (GLU_FILL)"),
        help=N_("gluQuadricDrawStyle for a GLU quadric: line draws GLU's lines (a sphere's rings and meridians), "
             "silhouette only its outline (a cylinder's end rings and side lines, a disk's rims), points its "
             "vertices as 1-pixel points; lit at each vertex as GL lights lines and points."))
    # glPolygonMode(GL_BACK, ...) where it is not the front's (None: polygon_mode, for both faces);
    # tutor/render/polygon_faces.py draws it
    polygon_mode_back: str | None = gl_field(
        None, kind="choice", gl="glPolygonMode GL_BACK", call="glPolygonMode", label=N_("back faces"),
        choices=((N_("fill"), "GL_FILL"), (N_("line"), "GL_LINE")), no_default=N_("(as the front faces)"),
        help=N_("glPolygonMode(GL_BACK, mode) where the back faces are drawn otherwise than the front ones: "
             "polygon mode is then glPolygonMode(GL_FRONT, mode) only."))

    def __post_init__(self) -> None:
        if self.front_face is None:
            object.__setattr__(self, "front_face", "cw" if self.shape == "teapot" else "ccw")
        # Fill in defaults for arguments not given, in GLUT's order.
        given = dict(self.args)
        if self.shape in SHAPE_ARGS:
            full = tuple((name, given.get(name, default)) for name, default in SHAPE_ARGS[self.shape])
            object.__setattr__(self, "args", full)

    def arg(self, name: str) -> ArgValue:
        for key, value in self.args:
            if key == name:
                return value
        raise KeyError(f"{self.shape} has no argument {name!r}")

    @property
    def arg_dict(self) -> dict[str, ArgValue]:
        return dict(self.args)


@dataclass(frozen=True)
class WorldView:
    """Where the world view's camera looks from: the tutor's, not GL's (no GL call sets it, the
    exported C ignores it).  The default is a side view, as Nate's."""

    yaw: float = gl_field(
        90.0, kind="number", gl="world view yaw", label="yaw", speed=0.5, range=Range(lo=-360.0, hi=360.0),
        default_note="from +x: a side view",
        help="The world view camera's turn about +y, in degrees from +z: 0 looks from +z (over the "
             "eye's shoulder), 90 from +x (a side view, as Nate's).")
    pitch: float = gl_field(
        0.0, kind="number", gl="world view pitch", label="pitch", speed=0.5, range=Range(lo=-89.0, hi=89.0),
        help="The world view camera's height above the horizon, in degrees.")
    distance: float | None = gl_field(
        None, kind="number", gl="world view distance", label="distance", range=POSITIVE,
        no_default="(far enough to see the scene)",
        help="How far the world view camera is from its center.")
    center: Vec3 | None = gl_field(
        None, kind="vec3", gl="world view center", label="center", no_default="(the middle of the scene)",
        help="The point the world view camera orbits and looks at, in world coordinates.")


FOG_MODES = ("linear", "exp", "exp2")


@dataclass(frozen=True)
class Fog:
    """glFog parameters and glEnable(GL_FOG): the scene's one fog (GL's defaults)."""

    enabled: bool = gl_field(
        False, kind="bool", gl="GL_FOG", call="glEnable", label="GL_FOG",
        help=N_("glEnable(GL_FOG): blend each fragment's color toward the fog color by its distance from the "
             "eye, color = f C + (1 - f) C_fog."))
    mode: str = gl_field(
        "exp", kind="choice", gl="GL_FOG_MODE", call="glFogi", label=N_("fog mode"),
        choices=((N_("linear"), "GL_LINEAR"), (N_("exp"), "GL_EXP"), (N_("exp2"), "GL_EXP2")),
        help=N_("GL_FOG_MODE: the fog factor f from the eye distance z: linear (end - z) / (end - start), "
             "exp e^(-density z), exp2 e^(-(density z)^2); f is clamped to 0..1."))
    density: float = gl_field(
        1.0, kind="number", gl="GL_FOG_DENSITY", call="glFogf", label=N_("fog density"), range=NON_NEGATIVE,
        speed=0.005, help=N_("GL_FOG_DENSITY: how thick the exp and exp2 fog is."))
    start: float = gl_field(
        0.0, kind="number", gl="GL_FOG_START", call="glFogf", label=N_("fog start"), speed=0.05,
        help=N_("GL_FOG_START: where linear fog begins (eye distance; nearer is clear)."))
    end: float = gl_field(
        1.0, kind="number", gl="GL_FOG_END", call="glFogf", label=N_("fog end"), speed=0.05,
        help=N_("GL_FOG_END: where linear fog is complete (eye distance; farther is all fog color)."))
    color: Color = gl_field(
        (0.0, 0.0, 0.0, 0.0), kind="color", gl="GL_FOG_COLOR", call="glFogfv", label=N_("fog color"),
        speed=_COLOR_SPEED, help=N_("GL_FOG_COLOR: the color far things fade to (GL clamps it to 0..1)."))


@dataclass(frozen=True)
class Scene:
    """A whole scene: what one GLUT program's init() and display() set up."""

    format: int = FORMAT_VERSION
    title: str = ""
    notes: str = ""
    size: tuple[int, int] = (500, 500)
    clear_color: Color = gl_field(
        (0.0, 0.0, 0.0, 0.0), kind="color", gl="glClearColor", call="glClearColor", label=N_("clear color"),
        speed=_COLOR_SPEED, help=N_("glClearColor: the background, what glClear fills the window with."))
    camera: Camera = field(default_factory=Camera)
    state: State = field(default_factory=State)
    light_model: LightModel = field(default_factory=LightModel)
    lights: tuple[Light, ...] = ()
    materials: tuple[tuple[str, Material], ...] = ()
    objects: tuple[Object, ...] = ()
    world_view: WorldView = field(default_factory=WorldView)
    fog: Fog = field(default_factory=Fog)

    def light(self, light_id: int) -> Light | None:
        for light in self.lights:
            if light.id == light_id:
                return light
        return None

    @property
    def material_dict(self) -> dict[str, Material]:
        return dict(self.materials)


# The choices, as the descriptions give them (for tests and random scenes).
FACES = info(ColorMaterial, "face").choice_values
COLOR_MATERIAL_MODES = info(ColorMaterial, "mode").choice_values
