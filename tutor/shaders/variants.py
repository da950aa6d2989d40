"""Program variants: the structural state as a key, the key as ``#define``s.

As in Mesa's fixed-function emulation, a program is keyed only by structural
facts (which lights are on and of what kind, local viewer, two-sided, separate
specular, color material, shading, normal handling, clip planes, and the
tutor's specular model, GL's Blinn or the lecture's Phong); every color
and number travels as a uniform.  Dragging a number never changes the key, so
it never compiles a program.

No GL here: :func:`sources` returns text; tutor.render compiles and caches it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from ..lighting.equation import MAX_SPECULAR_FACTOR, MIN_ATTENUATION_DENOMINATOR
from ..scene import Scene
from ..scene.model import FOG_MODES
from ..scene.numtext import NumberTextError, parse_int
from .layout import glsl_declaration

SHADER_DIR = Path(__file__).resolve().parent
GLSL_VERSION = "#version 330 core"


#: What a picture can show: the whole equation, or one of its terms alone.
TERMS = ("all", "emission", "ambient", "diffuse", "specular", "attenuation", "spot")


@dataclass(frozen=True)
class LightKind:
    """One enabled light's structure: what its code path is."""

    directional: bool
    spot: bool
    attenuated: bool


@dataclass(frozen=True)
class ProgramKey:
    """Everything a fixed-function program variant depends on, and nothing else."""

    lighting: bool = False
    lights: tuple[LightKind, ...] = ()
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False
    # color material: bit 0 the front face tracks glColor for this term, bit 1 the back
    cm_ambient: int = 0
    cm_diffuse: int = 0
    cm_specular: int = 0
    cm_emission: int = 0
    shading: str = "smooth"  # "smooth" | "flat" | "per-pixel"
    specular_model: str = "blinn"  # "blinn" (GL's (n.H)^s) | "phong" (the lecture's (R.E)^s, a teaching option)
    normalize: bool = False
    rescale_normal: bool = False
    vertex_colors: bool = False
    clip_planes: int = 0
    term: str = "all"  # or one of TERMS[1:]: that term alone, as a picture
    term_light: int = 0  # the light slot whose attenuation / spot factor is shown
    fog: str = ""  # "" (no GL_FOG) or the fog mode, one of FOG_MODES (its numbers are uniforms)

    def defines(self) -> dict[str, str]:
        """The ``#define``s of this variant, in a stable order."""
        d = {
            "LIGHTING": int(self.lighting),
            "NUM_LIGHTS": max(len(self.lights), 1),
            "LOCAL_VIEWER": int(self.local_viewer),
            "TWO_SIDE": int(self.two_side),
            "SEPARATE_SPECULAR": int(self.separate_specular),
            "CM_AMBIENT": self.cm_ambient,
            "CM_DIFFUSE": self.cm_diffuse,
            "CM_SPECULAR": self.cm_specular,
            "CM_EMISSION": self.cm_emission,
            "PER_PIXEL": int(self.shading == "per-pixel"),
            "SHADE": "flat" if self.shading == "flat" else "smooth",
            "SPECULAR_PHONG": int(self.specular_model == "phong"),
            "NORMALIZE": int(self.normalize),
            "RESCALE_NORMAL": int(self.rescale_normal),
            "VERTEX_COLORS": int(self.vertex_colors),
            "NUM_CLIP_PLANES": self.clip_planes,
            "TERM": TERMS.index(self.term),
            "TERM_LIGHT": self.term_light,
            "FOG": FOG_MODES.index(self.fog) + 1 if self.fog else 0,
            # the numpy equation's own constants (tutor.lighting.equation), so both cap alike
            "MAX_SPECULAR_FACTOR": repr(MAX_SPECULAR_FACTOR),
            "MIN_ATTENUATION_DENOMINATOR": repr(MIN_ATTENUATION_DENOMINATOR),
        }
        calls = " ".join(
            f"add_light({i}, f, {_b(k.directional)}, {_b(k.spot)}, {_b(k.attenuated)}, n, n_unit, p, e, m, sums);"
            for i, k in enumerate(self.lights)
        )
        d["APPLY_LIGHTS(f, n, n_unit, p, e, m, sums)"] = calls
        return {k: str(v) for k, v in d.items()}


def _b(x: bool) -> str:
    return "true" if x else "false"


_CM_TERMS = {
    "ambient": ("ambient",),
    "diffuse": ("diffuse",),
    "specular": ("specular",),
    "emission": ("emission",),
    "ambient_and_diffuse": ("ambient", "diffuse"),
}
_CM_FACES = {"front": 1, "back": 2, "front_and_back": 3}


def key_for(scene: Scene, vertex_colors: bool = False, term: str = "all", term_light: int = 0) -> ProgramKey:
    """The program key for drawing an object of ``scene`` (``vertex_colors``: its mesh
    has per-vertex colors; ``term``: see :data:`TERMS`).  Only the scene's state, light
    model and lights decide it: every object of a scene with the same kind of mesh
    gets the same program."""
    if term not in TERMS:
        raise ValueError(f"term {term!r} is not one of {', '.join(TERMS)}")
    st, lm = scene.state, scene.light_model
    shading = st.shading
    common = dict(
        shading=shading,
        normalize=st.normalize,
        rescale_normal=st.rescale_normal and not st.normalize,
        vertex_colors=vertex_colors,
        clip_planes=len(st.clip_planes),
        fog=scene.fog.mode if scene.fog.enabled else "",
    )
    if not st.lighting:
        return ProgramKey(lighting=False, **common)
    common.update(term=term, term_light=term_light)
    lights = tuple(
        LightKind(L.directional, L.spot, L.attenuated and not L.directional)
        for L in sorted(scene.lights, key=lambda L: L.id)
        if L.enabled
    )
    cm = {"ambient": 0, "diffuse": 0, "specular": 0, "emission": 0}
    if st.color_material is not None:
        for term in _CM_TERMS[st.color_material.mode]:
            cm[term] = _CM_FACES[st.color_material.face]
    return ProgramKey(
        lighting=True,
        lights=lights,
        local_viewer=lm.local_viewer,
        two_side=lm.two_side,
        specular_model=st.specular_model,
        separate_specular=lm.color_control == "separate_specular_color",
        cm_ambient=cm["ambient"],
        cm_diffuse=cm["diffuse"],
        cm_specular=cm["specular"],
        cm_emission=cm["emission"],
        **common,
    )


@cache
def chunk(name: str) -> str:
    """One GLSL file of tutor/shaders."""
    return (SHADER_DIR / name).read_text(encoding="utf-8")


_COMMON = ("uniforms.glsl", "material.glsl", "light.glsl", "shade.glsl")


@cache
def sources(key: ProgramKey) -> tuple[str, str]:
    """(vertex, fragment) GLSL source for a variant."""
    header = GLSL_VERSION + "\n" + "".join(f"#define {k} {v}\n" for k, v in key.defines().items())
    layout = glsl_declaration(len(key.lights) if key.lighting else None)
    common = "// ---- u_object (tutor/shaders/layout.py)\n" + layout
    common += "".join(f"// ---- {name}\n{chunk(name)}" for name in _COMMON)
    vs = header + common + "// ---- vertex.glsl\n" + chunk("vertex.glsl")
    fs = header + common + "// ---- fog.glsl\n" + chunk("fog.glsl") + "// ---- fragment.glsl\n" + chunk("fragment.glsl")
    return vs, fs


def line_sources() -> tuple[str, str]:
    """(vertex, fragment) source of the glyphs' line program."""
    return GLSL_VERSION + "\n" + chunk("lines.vert"), GLSL_VERSION + "\n" + chunk("lines.frag")


_LOCATION = re.compile(r"(?:^|\s)(\d+):(\d+)(?:\((\d+)\))?")


def explain_compile_error(source: str, log: str, context: int = 2) -> str:
    """A compiler log with each failing line of ``source`` shown with context."""
    lines = source.splitlines()
    out = [log.strip()]
    seen = set()
    for m in _LOCATION.finditer(log):
        try:
            n = parse_int(m.group(2))
        except NumberTextError:  # a line number of 40 digits or more: no line of ours
            continue
        if n in seen or not (1 <= n <= len(lines)):
            continue
        seen.add(n)
        out.append(f"--- line {n}:")
        for k in range(max(1, n - context), min(len(lines), n + context) + 1):
            out.append(f"{'>' if k == n else ' '}{k:5d}| {lines[k - 1]}")
    return "\n".join(out)
