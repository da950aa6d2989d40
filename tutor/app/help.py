"""What each number in the command panel means, and its OpenGL default (plain text, no imgui)."""

from __future__ import annotations

import re

# (regex on the field path, what it is, its GL default)
_HELP: list[tuple[str, str, str]] = [
    (r"^light_model\.ambient", "GL_LIGHT_MODEL_AMBIENT: the global ambient light, added to every lit vertex as "
     "material ambient x this color, whether or not any light is on.", "(0.2, 0.2, 0.2, 1.0)"),
    (r"^lights\[\d+\]\.position\[3\]", "GL_POSITION w: 0 makes a directional light (x, y, z is the direction it "
     "comes from, attenuation and spot do nothing); 1 makes a positional light at (x, y, z).", "0 (directional)"),
    (r"^lights\[\d+\]\.position", "GL_POSITION: where the light is (w = 1) or where it shines from (w = 0). It is "
     "transformed by the modelview matrix current when glLightfv is called: after gluLookAt it is fixed in the "
     "world, before it moves with the eye.", "(0, 0, 1, 0): directional, from +z"),
    (r"^lights\[\d+\]\.ambient", "GL_AMBIENT of the light: light that reaches every surface from every direction; "
     "multiplied by the material's ambient.", "(0, 0, 0, 1)"),
    (r"^lights\[\d+\]\.diffuse", "GL_DIFFUSE of the light: scattered equally in all directions, scaled by "
     "max(N.L, 0); multiplied by the material's diffuse.", "(1, 1, 1, 1) for GL_LIGHT0, (0, 0, 0, 1) for the others"),
    (r"^lights\[\d+\]\.specular", "GL_SPECULAR of the light: the highlight, scaled by max(N.H, 0)^shininess; "
     "multiplied by the material's specular.", "(1, 1, 1, 1) for GL_LIGHT0, (0, 0, 0, 1) for the others"),
    (r"^lights\[\d+\]\.spot_direction", "GL_SPOT_DIRECTION: the axis of the spot cone (transformed by the "
     "modelview matrix like the position; w is always 0). Only used when the cutoff is below 180.", "(0, 0, -1)"),
    (r"^lights\[\d+\]\.spot_exponent", "GL_SPOT_EXPONENT: how the light falls off from the cone's axis, "
     "spot factor = max(-L.D, 0)^exponent. 0..128.", "0 (uniform inside the cone)"),
    (r"^lights\[\d+\]\.spot_cutoff", "GL_SPOT_CUTOFF: half the cone's opening angle in degrees; 0..90, or 180 "
     "for no spot light at all. Outside the cone the light contributes nothing.", "180 (not a spot light)"),
    (r"^lights\[\d+\]\.constant_attenuation", "GL_CONSTANT_ATTENUATION k_c: attenuation = 1 / (k_c + k_l d + "
     "k_q d^2), d the distance to the light; positional lights only. >= 0.", "1"),
    (r"^lights\[\d+\]\.linear_attenuation", "GL_LINEAR_ATTENUATION k_l: attenuation = 1 / (k_c + k_l d + k_q d^2); "
     "positional lights only. >= 0.", "0"),
    (r"^lights\[\d+\]\.quadratic_attenuation", "GL_QUADRATIC_ATTENUATION k_q: attenuation = 1 / (k_c + k_l d + "
     "k_q d^2), the physically right fall-off; positional lights only. >= 0.", "0"),
    (r"\.ambient", "GL_AMBIENT of the material: how much ambient light (global and per light) it reflects.",
     "(0.2, 0.2, 0.2, 1.0)"),
    (r"\.diffuse", "GL_DIFFUSE of the material: its color under direct light; the alpha of the lit color is the "
     "diffuse alpha.", "(0.8, 0.8, 0.8, 1.0)"),
    (r"\.specular", "GL_SPECULAR of the material: the color of its highlight.", "(0, 0, 0, 1): no highlight"),
    (r"\.emission", "GL_EMISSION of the material: light the surface gives off itself, added unchanged; it does "
     "not light anything else.", "(0, 0, 0, 1)"),
    (r"\.shininess", "GL_SHININESS: the specular exponent, 0..128. Higher is a smaller, sharper highlight.", "0"),
    (r"^camera\.look_at\.eye", "gluLookAt eye: where the camera is, in world coordinates.", "(0, 0, 0) (no gluLookAt)"),
    (r"^camera\.look_at\.center", "gluLookAt center: the point the camera looks at.", "(0, 0, -1)"),
    (r"^camera\.look_at\.up", "gluLookAt up: which way is up on the screen.", "(0, 1, 0)"),
    (r"^camera\.perspective\.fovy", "gluPerspective fovy: the vertical field of view in degrees.", "(the program's)"),
    (r"^camera\.perspective\.near", "gluPerspective zNear: the near clipping distance, > 0.", "(the program's)"),
    (r"^camera\.perspective\.far", "gluPerspective zFar: the far clipping distance, > zNear.", "(the program's)"),
    (r"^camera\.ortho", "glOrtho(left, right, bottom, top, near, far): a parallel projection.", "(-1, 1, -1, 1, -1, 1)"),
    (r"^state\.clip_planes", "glClipPlane(a, b, c, d): keeps the points where ax + by + cz + d >= 0 (eye space "
     "of the modelview matrix current at the call).", "(0, 0, 0, 0)"),
    (r"^objects\[\d+\]\.(slices|stacks|sides|rings)", "GLUT tessellation: more pieces, smoother silhouettes and "
     "highlights (Gouraud shading interpolates between the vertices).", "(the program's)"),
]
_COMPILED = [(re.compile(p), what, default) for p, what, default in _HELP]
_COMPONENT = ("red", "green", "blue", "alpha")
_XYZW = ("x", "y", "z", "w")


def help_text(path: str) -> tuple[str, str]:
    """(what this field means, its GL default) for a field path; ("", "") if unknown."""
    for rx, what, default in _COMPILED:
        if rx.search(path):
            return what, default
    return "", ""


def component_name(path: str) -> str:
    """'red' for a color's [0], 'x' for a position's [0], '' otherwise."""
    m = re.search(r"\.(\w+)\[(\d)\]$", path)
    if not m:
        return ""
    name, i = m.group(1), int(m.group(2))
    if name in ("ambient", "diffuse", "specular", "emission") and i < 4:
        return _COMPONENT[i]
    if i < 4:
        return _XYZW[i]
    return ""


def drag_speed(path: str) -> float:
    """How much one pixel of drag changes the value."""
    if re.search(r"\.(ambient|diffuse|specular|emission)\[", path):
        return 0.005
    if path.endswith("shininess") or path.endswith("spot_exponent"):
        return 0.25
    if path.endswith("spot_cutoff") or path.endswith("fovy"):
        return 0.25
    if path.endswith("attenuation"):
        return 0.005
    if "position[3]" in path:
        return 0.01
    return 0.02


def value_range(path: str) -> tuple[float, float]:
    """The drag's soft range (typing can still give any value; validation decides)."""
    if path.endswith("shininess") or path.endswith("spot_exponent"):
        return 0.0, 128.0
    if path.endswith("attenuation"):
        return 0.0, 0.0  # >= 0, unbounded above: checked by validation
    return 0.0, 0.0
