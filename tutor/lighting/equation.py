"""The fixed-function lighting equation, evaluated per vertex in numpy.

This is OpenGL 2.1 section 2.14.1 (the lecture's reflection formula)::

    c = e_cm + a_cm * a_cs
        + sum_i att_i * spot_i * ( a_cm * a_cli
                                   + max(n . L_i, 0) * d_cm * d_cli
                                   + f_i * max(n . H_i, 0) ** s_rm * s_cm * s_cli )

evaluated in eye coordinates, with the choices Mesa's fixed-function
emulation makes where the specification leaves room (each one is tested
against Mesa itself in tests/test_lighting_oracle.py):

* attenuation applies to positional lights only (a directional light, w = 0,
  has att = 1); a spot cone applies to both, with L the light's direction for
  a directional light (as the specification says; Mesa agrees);
* f_i = 1 only where n . L_i > 0 (no highlight on the unlit side) and
  0 ** 0 = 1, so shininess 0 gives a flat specular term where n . L > 0;
* the spot direction and a directional light's direction are normalized;
* inside the cone means ``-L . s >= cos(cutoff)``, and the spot factor is
  ``(-L . s) ** spot_exponent``;
* the alpha of the lit color is the material's diffuse alpha; the secondary
  color (separate specular) has alpha 0; both are clamped to [0, 1].

Where the equation divides by zero the tutor chooses, and documents (README,
"Edge cases"): a positional light exactly at a vertex (d = 0) lights it along
its own normal (L = n) at distance 0; an attenuation denominator below 1e-12
(constant attenuation 0 at d = 0, or all three coefficients 0) is taken as
1e-12, so every channel that light touches saturates instead of becoming
infinite; a half vector of zero length (L = -E) gives n . H = 0.  No NaN or
infinity ever comes out.

Nothing here imports GL.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..scene import Light, Material, Object, Scene, object_materials
from . import transforms

MIN_ATTENUATION_DENOMINATOR = 1e-12


@dataclass
class LightTerms:
    """One light's share of one face's color, per vertex.

    Arrays have N rows (one per vertex).  ``*_product`` arrays are the light x
    material products (shape (1, 4), or (N, 4) where color material makes the
    material vary per vertex).
    """

    id: int
    attenuation: np.ndarray  # (N,)
    spot: np.ndarray  # (N,)
    n_dot_l: np.ndarray  # (N,) n . L, unclamped
    n_dot_h: np.ndarray  # (N,) n . H, unclamped
    specular_factor: np.ndarray  # (N,) f * max(n . H, 0) ** shininess
    l_eye: np.ndarray  # (N, 3) unit vector from the vertex to the light
    h_eye: np.ndarray  # (N, 3) unit half vector
    ambient_product: np.ndarray
    diffuse_product: np.ndarray
    specular_product: np.ndarray

    @property
    def scale(self) -> np.ndarray:
        """att * spot, (N,)."""
        return self.attenuation * self.spot

    @property
    def ambient(self) -> np.ndarray:
        """att * spot * a_cm * a_cl, (N, 4)."""
        return self.scale[:, None] * self.ambient_product

    @property
    def diffuse(self) -> np.ndarray:
        """att * spot * max(n . L, 0) * d_cm * d_cl, (N, 4)."""
        return (self.scale * np.maximum(self.n_dot_l, 0.0))[:, None] * self.diffuse_product

    @property
    def specular(self) -> np.ndarray:
        """att * spot * f * max(n . H, 0) ** s * s_cm * s_cl, (N, 4)."""
        return (self.scale * self.specular_factor)[:, None] * self.specular_product


@dataclass
class FaceTerms:
    """The breakdown of one face's color: every term of the equation."""

    n_eye: np.ndarray  # (N, 3) the normal the equation used (negated for the back face)
    emission: np.ndarray  # (N, 4) e_cm
    scene_ambient: np.ndarray  # (N, 4) a_cm * a_cs
    lights: list[LightTerms] = field(default_factory=list)
    material: Material | None = None


@dataclass
class Shading:
    """The lit colors of N vertices.

    ``front``/``back``: (N, 4) float64 primary RGBA, clamped to [0, 1].
    ``front_secondary``/``back_secondary``: (N, 4), the specular sum when the
    light model's color control is separate_specular_color, else zeros.
    Without two-sided lighting the back face shows the front color, as in GL.
    ``front_terms``/``back_terms``: the per-term breakdown (None with
    lighting off; ``back_terms`` is None without two-sided lighting).
    ``p_eye``/``n_eye``: the eye-space positions and transformed normals.
    """

    front: np.ndarray
    back: np.ndarray
    front_secondary: np.ndarray
    back_secondary: np.ndarray
    p_eye: np.ndarray
    n_eye: np.ndarray
    front_terms: FaceTerms | None = None
    back_terms: FaceTerms | None = None


def _normalize_rows(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit rows and their lengths; zero rows stay zero."""
    length = np.sqrt(np.einsum("ij,ij->i", v, v))
    safe = np.where(length > 0.0, length, 1.0)
    return v / safe[:, None], length


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.einsum("ij,ij->i", a, b)


def eye_space(scene: Scene, obj: Object, positions: np.ndarray, normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Object-space points and normals (N x 3) to eye space, as GL transforms them.

    The normal is multiplied by the inverse transpose of the modelview's upper
    3 x 3; then GL_NORMALIZE makes it unit length, or GL_RESCALE_NORMAL scales
    it by 1 / |third row of the inverse| (GL 2.1 eq. 2.1); with neither, it is
    used as it comes out (too long or too short under a scale: the lecture's
    warning).
    """
    m = transforms.modelview(scene, obj)
    p = np.asarray(positions, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    p_eye = p @ m[:3, :3].T + m[:3, 3]
    inv = np.linalg.inv(m[:3, :3])
    n_eye = n @ inv  # row vector n times M^-1 == (M^-T) n
    if scene.state.normalize:
        n_eye, _ = _normalize_rows(n_eye)
    elif scene.state.rescale_normal:
        row = inv[2]
        length = math.sqrt(float(row @ row))
        if length > 0.0:
            n_eye = n_eye / length
    return p_eye, n_eye


def light_eye(scene: Scene, light: Light) -> tuple[np.ndarray, np.ndarray]:
    """A light's eye-space position (4,) and spot direction (3,).

    Transformed by the modelview in force at glLightfv time: the viewing
    transform for frame "world", the identity for frame "eye".
    """
    m = transforms.view_matrix(scene.camera) if light.frame == "world" else np.eye(4)
    pos = m @ np.asarray(light.position, dtype=np.float64)
    direction = m[:3, :3] @ np.asarray(light.spot_direction, dtype=np.float64)
    return pos, direction


def _material_arrays(mat: Material, face_tracked: bool, mode: str | None, colors: np.ndarray) -> dict[str, np.ndarray]:
    """The material's four colors, (1, 4) or (N, 4) where glColor tracks them."""
    out = {
        "ambient": np.asarray(mat.ambient, dtype=np.float64)[None, :],
        "diffuse": np.asarray(mat.diffuse, dtype=np.float64)[None, :],
        "specular": np.asarray(mat.specular, dtype=np.float64)[None, :],
        "emission": np.asarray(mat.emission, dtype=np.float64)[None, :],
    }
    if face_tracked and mode is not None:
        tracked = ("ambient", "diffuse") if mode == "ambient_and_diffuse" else (mode,)
        for key in tracked:
            out[key] = colors
    return out


def _face(
    scene: Scene,
    lights: list[tuple[Light, np.ndarray, np.ndarray]],
    p_eye: np.ndarray,
    n_eye: np.ndarray,
    e_eye: np.ndarray,
    mat: dict[str, np.ndarray],
    shininess: float,
    separate: bool,
) -> tuple[np.ndarray, np.ndarray, FaceTerms]:
    n = p_eye.shape[0]
    emission = np.broadcast_to(mat["emission"], (n, 4))
    scene_ambient = np.broadcast_to(mat["ambient"] * np.asarray(scene.light_model.ambient, dtype=np.float64), (n, 4))
    primary = emission + scene_ambient
    secondary = np.zeros((n, 4))
    terms = FaceTerms(n_eye=n_eye, emission=emission, scene_ambient=scene_ambient)
    ones = np.ones(n)
    for light, pos, sdir in lights:
        if pos[3] != 0.0:
            vp = pos[:3] / pos[3] - p_eye
            l_eye, dist = _normalize_rows(vp)
            at_vertex = dist == 0.0
            if at_vertex.any():
                l_eye[at_vertex] = _normalize_rows(n_eye[at_vertex])[0]
            if light.attenuated:
                denom = (
                    light.constant_attenuation
                    + light.linear_attenuation * dist
                    + light.quadratic_attenuation * dist * dist
                )
                att = 1.0 / np.maximum(denom, MIN_ATTENUATION_DENOMINATOR)
            else:
                att = ones
        else:
            d = pos[:3]
            length = np.linalg.norm(d)
            l_eye = np.broadcast_to(d / length if length > 0 else d, (n, 3))
            att = ones
        if light.spot:
            s = sdir / np.linalg.norm(sdir) if np.any(sdir) else sdir
            cos_angle = -(l_eye @ s)
            inside = cos_angle >= math.cos(math.radians(light.spot_cutoff))
            spot = np.where(inside, np.power(np.maximum(cos_angle, 0.0), light.spot_exponent), 0.0)
        else:
            spot = ones
        h, _ = _normalize_rows(l_eye + e_eye)
        n_dot_l = _dot(n_eye, l_eye)
        n_dot_h = _dot(n_eye, h)
        lit = n_dot_l > 0.0
        if shininess == 0.0:
            spec_factor = lit.astype(np.float64)
        else:
            spec_factor = np.where(lit, np.power(np.maximum(n_dot_h, 0.0), shininess), 0.0)
        lt = LightTerms(
            id=light.id,
            attenuation=np.broadcast_to(att, (n,)),
            spot=np.broadcast_to(spot, (n,)),
            n_dot_l=n_dot_l,
            n_dot_h=n_dot_h,
            specular_factor=spec_factor,
            l_eye=l_eye,
            h_eye=h,
            ambient_product=mat["ambient"] * np.asarray(light.ambient, dtype=np.float64),
            diffuse_product=mat["diffuse"] * np.asarray(light.diffuse, dtype=np.float64),
            specular_product=mat["specular"] * np.asarray(light.specular, dtype=np.float64),
        )
        terms.lights.append(lt)
        scale = att * spot
        primary = primary + scale[:, None] * lt.ambient_product
        primary = primary + (scale * np.maximum(n_dot_l, 0.0))[:, None] * lt.diffuse_product
        spec = (scale * spec_factor)[:, None] * lt.specular_product
        if separate:
            secondary = secondary + spec
        else:
            primary = primary + spec
    # GL: the lit alpha is the diffuse alpha; the secondary color's alpha is 0.
    primary = np.array(primary)
    primary[:, 3] = np.broadcast_to(mat["diffuse"][:, 3], (n,))
    secondary[:, 3] = 0.0
    return np.clip(primary, 0.0, 1.0), np.clip(secondary, 0.0, 1.0), terms


def shade(
    scene: Scene,
    object_index: int,
    positions: np.ndarray,
    normals: np.ndarray,
    colors: np.ndarray | None = None,
) -> Shading:
    """Light N vertices of ``scene.objects[object_index]`` as OpenGL does.

    ``positions`` and ``normals`` are (N, 3) in the object's own coordinates;
    ``colors`` (N, 4) are per-vertex glColor values (a ``triangles`` object's
    colors), defaulting to the object's ``color``.  See :class:`Shading`.
    """
    obj = scene.objects[object_index]
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    normals = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    n = positions.shape[0]
    if colors is None:
        colors = np.broadcast_to(np.asarray(obj.color, dtype=np.float64), (n, 4))
    else:
        colors = np.asarray(colors, dtype=np.float64).reshape(n, 4)
    p_eye, n_eye = eye_space(scene, obj, positions, normals)
    zeros = np.zeros((n, 4))
    if not scene.state.lighting:
        c = np.clip(colors, 0.0, 1.0)
        return Shading(c, c, zeros, zeros.copy(), p_eye, n_eye)

    lm = scene.light_model
    lights = [(L, *light_eye(scene, L)) for L in sorted(scene.lights, key=lambda L: L.id) if L.enabled]
    if lm.local_viewer:
        e_eye, _ = _normalize_rows(-p_eye)
    else:
        e_eye = np.broadcast_to(np.array([0.0, 0.0, 1.0]), (n, 3))
    separate = lm.color_control == "separate_specular_color"
    cm = scene.state.color_material
    mode = cm.mode if cm is not None else None
    front_mat, back_mat = object_materials(scene, obj)

    fm = _material_arrays(front_mat, cm is not None and cm.face in ("front", "front_and_back"), mode, colors)
    front, front2, fterms = _face(scene, lights, p_eye, n_eye, e_eye, fm, front_mat.shininess, separate)
    fterms.material = front_mat
    if not lm.two_side:
        return Shading(front, front, front2, front2, p_eye, n_eye, fterms, None)
    bm = _material_arrays(back_mat, cm is not None and cm.face in ("back", "front_and_back"), mode, colors)
    back, back2, bterms = _face(scene, lights, p_eye, -n_eye, e_eye, bm, back_mat.shininess, separate)
    bterms.material = back_mat
    return Shading(front, back, front2, back2, p_eye, n_eye, fterms, bterms)
