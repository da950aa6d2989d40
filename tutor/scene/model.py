"""The OpenGL 1.x lighting state as plain, immutable data.

Every class here is a frozen dataclass whose fields are named as OpenGL names
the parameter (snake_case) and whose defaults are OpenGL's defaults, exactly as
``docs/scene-format.md`` specifies.  Vectors and colors are tuples of floats, so
a scene is hashable, comparable with ``==`` and safe to share: an edit makes a
new scene (``dataclasses.replace`` or :func:`tutor.scene.edit.set_path`).

This module imports nothing of the tutor, and nothing of GL.
"""

from __future__ import annotations

from dataclasses import dataclass, field

Color = tuple[float, float, float, float]
Vec3 = tuple[float, float, float]
Vec4 = tuple[float, float, float, float]

FORMAT_VERSION = 1

SHADE_MODELS = ("smooth", "flat")
CULL_FACES = ("none", "back", "front", "front_and_back")
FACES = ("front", "back", "front_and_back")
COLOR_MATERIAL_MODES = ("ambient", "diffuse", "specular", "emission", "ambient_and_diffuse")
COLOR_CONTROLS = ("single_color", "separate_specular_color")
FRAMES = ("world", "eye")
FRONT_FACES = ("ccw", "cw")
MAX_LIGHTS = 8
MAX_CLIP_PLANES = 6

WHITE: Color = (1.0, 1.0, 1.0, 1.0)
BLACK: Color = (0.0, 0.0, 0.0, 1.0)
# GL holds its defaults as float32, as it holds a value a file gives (tutor.scene.numbers):
F32_0_2 = 0.20000000298023224  # the float32 nearest 0.2
F32_0_8 = 0.800000011920929  # the float32 nearest 0.8


@dataclass(frozen=True)
class LookAt:
    """gluLookAt(eye, center, up)."""

    eye: Vec3 = (0.0, 0.0, 0.0)
    center: Vec3 = (0.0, 0.0, -1.0)
    up: Vec3 = (0.0, 1.0, 0.0)


@dataclass(frozen=True)
class Perspective:
    """gluPerspective(fovy, width/height, near, far)."""

    fovy: float = 60.0
    near: float = 0.5
    far: float = 50.0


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
    ortho: tuple[float, float, float, float, float, float] | None = None

    def ortho_box(self) -> tuple[float, float, float, float, float, float]:
        """The glOrtho arguments before widening (the default when none)."""
        return self.ortho if self.ortho is not None else (-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)


@dataclass(frozen=True)
class ColorMaterial:
    """glColorMaterial(face, mode) with GL_COLOR_MATERIAL enabled."""

    face: str = "front_and_back"
    mode: str = "ambient_and_diffuse"


@dataclass(frozen=True)
class State:
    """glEnable/glDisable state and the shade model."""

    lighting: bool = False
    shade_model: str = "smooth"
    normalize: bool = False
    rescale_normal: bool = False
    depth_test: bool = False
    cull_face: str = "none"
    color_material: ColorMaterial | None = None
    clip_planes: tuple[Vec4, ...] = ()
    per_pixel: bool = False


@dataclass(frozen=True)
class LightModel:
    """glLightModel parameters."""

    ambient: Color = (F32_0_2, F32_0_2, F32_0_2, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    color_control: str = "single_color"


def default_light_diffuse(light_id: int) -> Color:
    """GL_DIFFUSE default: white for GL_LIGHT0, black for the others."""
    return WHITE if light_id == 0 else BLACK


@dataclass(frozen=True)
class Light:
    """One of GL_LIGHT0..GL_LIGHT7.

    ``diffuse`` and ``specular`` default to GL's per-light defaults (white for
    light 0, black otherwise) when left as None.
    """

    id: int = 0
    enabled: bool = True
    frame: str = "world"
    position: Vec4 = (0.0, 0.0, 1.0, 0.0)
    ambient: Color = (0.0, 0.0, 0.0, 1.0)
    diffuse: Color = None  # type: ignore[assignment]
    specular: Color = None  # type: ignore[assignment]
    spot_direction: Vec3 = (0.0, 0.0, -1.0)
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    constant_attenuation: float = 1.0
    linear_attenuation: float = 0.0
    quadratic_attenuation: float = 0.0

    def __post_init__(self) -> None:
        if self.diffuse is None:
            object.__setattr__(self, "diffuse", default_light_diffuse(self.id))
        if self.specular is None:
            object.__setattr__(self, "specular", default_light_diffuse(self.id))

    @property
    def directional(self) -> bool:
        return self.position[3] == 0.0

    @property
    def spot(self) -> bool:
        return self.spot_cutoff != 180.0

    @property
    def attenuated(self) -> bool:
        return (self.constant_attenuation, self.linear_attenuation, self.quadratic_attenuation) != (
            1.0,
            0.0,
            0.0,
        )


@dataclass(frozen=True)
class Material:
    """glMaterial parameters for one face."""

    ambient: Color = (F32_0_2, F32_0_2, F32_0_2, 1.0)
    diffuse: Color = (F32_0_8, F32_0_8, F32_0_8, 1.0)
    specular: Color = (0.0, 0.0, 0.0, 1.0)
    emission: Color = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0


@dataclass(frozen=True)
class Transform:
    """One of glTranslatef(x, y, z), glRotatef(angle, x, y, z), glScalef(x, y, z)."""

    kind: str  # "translate" | "rotate" | "scale"
    values: tuple[float, ...]


# Shape name -> ordered (argument, default) pairs, as GLUT names them.
SHAPE_ARGS: dict[str, tuple[tuple[str, float | int], ...]] = {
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
}
INT_ARGS = frozenset({"slices", "stacks", "sides", "rings"})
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
MAX_TESSELLATION = 4096
#: The largest window width or height (pixels) a scene or `render --size` may ask for.
MAX_SIZE = 16384


@dataclass(frozen=True)
class Object:
    """One glutSolid* call (or a triangle list) with its transforms and materials.

    ``args`` holds the GLUT arguments as ``(name, value)`` pairs in GLUT's
    order (see :data:`SHAPE_ARGS`); :meth:`arg` reads one.  ``material`` and
    ``back_material`` are a name (the scene's ``[materials]`` or a preset) or an
    inline :class:`Material`; ``material`` None means GL's default material.
    """

    shape: str = "sphere"
    args: tuple[tuple[str, float | int], ...] = ()
    transform: tuple[Transform, ...] = ()
    material: str | Material | None = None
    back_material: str | Material | None = None
    color: Color = (1.0, 1.0, 1.0, 1.0)
    front_face: str = None  # type: ignore[assignment]
    # shape = "triangles" only:
    vertices: tuple[Vec3, ...] = ()
    normals: tuple[Vec3, ...] | None = None
    colors: tuple[Color, ...] | None = None

    def __post_init__(self) -> None:
        if self.front_face is None:
            object.__setattr__(self, "front_face", "cw" if self.shape == "teapot" else "ccw")
        # Fill in defaults for arguments not given, in GLUT's order.
        given = dict(self.args)
        if self.shape in SHAPE_ARGS:
            full = tuple((name, given.get(name, default)) for name, default in SHAPE_ARGS[self.shape])
            object.__setattr__(self, "args", full)

    def arg(self, name: str) -> float | int:
        for key, value in self.args:
            if key == name:
                return value
        raise KeyError(f"{self.shape} has no argument {name!r}")

    @property
    def arg_dict(self) -> dict[str, float | int]:
        return dict(self.args)


@dataclass(frozen=True)
class Scene:
    """A whole scene: what one GLUT program's init() and display() set up."""

    format: int = FORMAT_VERSION
    title: str = ""
    notes: str = ""
    size: tuple[int, int] = (500, 500)
    clear_color: Color = (0.0, 0.0, 0.0, 0.0)
    camera: Camera = field(default_factory=Camera)
    state: State = field(default_factory=State)
    light_model: LightModel = field(default_factory=LightModel)
    lights: tuple[Light, ...] = ()
    materials: tuple[tuple[str, Material], ...] = ()
    objects: tuple[Object, ...] = ()

    def light(self, light_id: int) -> Light | None:
        for light in self.lights:
            if light.id == light_id:
                return light
        return None

    @property
    def material_dict(self) -> dict[str, Material]:
        return dict(self.materials)
