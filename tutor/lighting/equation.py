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

The scene's ``state.specular_model = "phong"`` (a teaching option, not GL
state) replaces ``max(n . H_i, 0)`` by the lecture's ``max(R_i . E, 0)``,
``R_i = 2 (n . L_i) n - L_i``; everything else stays GL's.  Both factors are
kept for the inspector (:attr:`LightTerms.blinn_factor`, ``phong_factor``).

Nothing here imports GL.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..scene import Light, Material, Object, Scene, object_materials
from ..scene.object_state import object_scene
from . import transforms

MIN_ATTENUATION_DENOMINATOR = 1e-12
# (n.H)^s can overflow for normals far longer than 1 (no GL_NORMALIZE under a
# small glScale); capped here and in the shader (tutor.shaders.variants passes
# this constant, and MIN_ATTENUATION_DENOMINATOR, to it as a #define) so that a
# zero color channel times it stays 0 instead of inf x 0 = NaN.  1e18 x the
# largest attenuation (1e12) still fits float32.
MAX_SPECULAR_FACTOR = 1e18


class _LightGeometry:
    """What one light's share depends on that is the same for both faces.

    Kept as scalars per vertex (the dot products the equation needs); the
    vectors L and H are rebuilt only when asked for (the inspector).
    """

    __slots__ = ("light_pos", "direction", "p_eye", "n_eye", "dist", "e_eye", "at_vertex", "factors", "l_dot_e", "l_sq")

    def __init__(self, light_pos, direction, p_eye, n_eye, dist, e_eye, at_vertex, factors, l_dot_e, l_sq=1.0):
        self.light_pos, self.direction, self.p_eye, self.n_eye = light_pos, direction, p_eye, n_eye
        self.dist, self.e_eye, self.at_vertex = dist, e_eye, at_vertex
        self.factors = factors  # (attenuation, spot, attenuation * spot), each (N,)
        self.l_dot_e = l_dot_e
        self.l_sq = l_sq  # |L|^2: 1, or 0 where L is the zero vector

    def l_eye(self, n: int) -> np.ndarray:
        if self.light_pos is None:
            return np.broadcast_to(self.direction, (n, 3))
        out, _ = _normalize_rows(self.light_pos - self.p_eye)
        if self.at_vertex is not None:
            out[self.at_vertex] = _normalize_rows(self.n_eye[self.at_vertex])[0]
        return out

    def h_eye(self, n: int) -> np.ndarray:
        h, _ = _normalize_rows(self.l_eye(n) + self.e_eye)
        return h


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
    light: Light
    material: dict
    _geometry: _LightGeometry
    shininess: float = 0.0
    n_dot_e: np.ndarray | None = None  # (N,) n . E, E the unit direction to the eye (negated with n)
    specular_model: str = "blinn"  # the scene's state.specular_model: which of the two below the color uses

    @property
    def specular_factor(self) -> np.ndarray:
        """(N,) the specular factor the color uses: :attr:`blinn_factor` (GL's) or :attr:`phong_factor`."""
        return self.phong_factor if self.specular_model == "phong" else self.blinn_factor

    @property
    def blinn_factor(self) -> np.ndarray:
        """(N,) GL's f * max(n . H, 0) ** shininess: 0 where n . L <= 0, and 0^0 = 1."""
        return _specular_factor(self.n_dot_l, self.n_dot_h, self.shininess)

    @property
    def r_dot_e(self) -> np.ndarray:
        """(N,) R . E, R = 2 (n . L) n - L the light's direction reflected about n (the lecture's V . R)."""
        return _r_dot_e(self.n_dot_l, self.n_dot_e, self._geometry.l_dot_e)

    @property
    def phong_factor(self) -> np.ndarray:
        """(N,) the lecture's f * max(R . E, 0) ** shininess, with GL's f and 0^0 = 1."""
        return _specular_factor(self.n_dot_l, self.r_dot_e, self.shininess)

    @property
    def l_eye(self) -> np.ndarray:
        """(N, 3) unit vector from the vertex to the light."""
        return self._geometry.l_eye(self.n_dot_l.shape[0])

    @property
    def h_eye(self) -> np.ndarray:
        """(N, 3) unit half vector, normalize(L + E)."""
        return self._geometry.h_eye(self.n_dot_l.shape[0])

    @property
    def ambient_product(self) -> np.ndarray:
        return self.material["ambient"] * np.asarray(self.light.ambient, dtype=np.float64)

    @property
    def diffuse_product(self) -> np.ndarray:
        return self.material["diffuse"] * np.asarray(self.light.diffuse, dtype=np.float64)

    @property
    def specular_product(self) -> np.ndarray:
        return self.material["specular"] * np.asarray(self.light.specular, dtype=np.float64)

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


def _specular_factor(n_dot_l: np.ndarray, n_dot_h: np.ndarray, shininess: float, where=None) -> np.ndarray:
    """f * max(n.H, 0)^s, capped at MAX_SPECULAR_FACTOR; ``where`` False rows are left 0."""
    lit = n_dot_l > 0.0
    if where is not None:
        lit &= where
    if shininess == 0.0:
        return lit.astype(np.float64)
    out = np.zeros(n_dot_l.shape[0])
    base = np.maximum(n_dot_h, 0.0)
    with np.errstate(over="ignore"):
        np.power(base, shininess, out=out, where=lit)
    np.minimum(out, MAX_SPECULAR_FACTOR, out=out)
    return out


def _r_dot_e(n_dot_l: np.ndarray, n_dot_e: np.ndarray, l_dot_e: np.ndarray) -> np.ndarray:
    """R . E for R = 2 (n . L) n - L (the reflection of L about n, with n as the equation uses it:
    unit under GL_NORMALIZE), from the dot products the equation has anyway."""
    out = n_dot_l * n_dot_e
    out *= 2.0
    out -= l_dot_e
    return out


def _normalize_rows(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit rows and their lengths; zero rows stay zero."""
    length = np.sqrt(np.einsum("ij,ij->i", v, v))
    safe = np.where(length > 0.0, length, 1.0)
    return v / safe[:, None], length


def normal_inverse(m: np.ndarray) -> np.ndarray:
    """The inverse of the modelview's upper 3 x 3, which transforms normals.

    A singular modelview (glScalef(1, 1, 0), the planar-shadow trick) has no
    inverse; Mesa then uses the identity, and so does the tutor.
    """
    m3 = m[:3, :3]
    try:
        inv = np.linalg.inv(m3)
    except np.linalg.LinAlgError:
        return np.eye(3)
    return inv if np.isfinite(inv).all() else np.eye(3)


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
    inv = normal_inverse(m)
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


@dataclass
class _VertexSums:
    """Per-vertex products shared by every light (computed once per shade)."""

    p_eye: np.ndarray  # (N, 3)
    n_eye: np.ndarray  # (N, 3)
    p_sq: np.ndarray  # (N,) |p|^2
    n_dot_p: np.ndarray  # (N,) n . p
    e_eye: np.ndarray  # (N, 3), or (1, 3) for the infinite viewer
    p_len: np.ndarray | None  # (N,) |p| with a local viewer, else None


def _positional_products(lp: np.ndarray, s: np.ndarray | None, v: _VertexSums):
    """d^2 = |VP|^2, n . VP, VP . E and VP . s per vertex for a light at ``lp`` (eye space).

    Expanded (n . VP = n . P - n . V, |VP|^2 = |P|^2 - 2 P . V + |V|^2) so that
    each costs one matrix-vector product instead of an N x 3 temporary; where
    the expansion cancels (the light within 1e-4 of a vertex, relative to their
    distance from the eye) the products are recomputed directly.
    """
    p_eye, n_eye = v.p_eye, v.n_eye
    n = p_eye.shape[0]
    lp_sq = float(lp @ lp)
    q = p_eye @ lp  # P . V
    d_sq = lp_sq - 2.0 * q + v.p_sq
    n_dot_vp = n_eye @ lp - v.n_dot_p
    if v.p_len is None:
        vp_dot_e = lp[2] - p_eye[:, 2]
    else:
        vp_dot_e = (v.p_sq - q) / np.where(v.p_len > 0.0, v.p_len, 1.0)
        at_eye = v.p_len == 0.0
        if at_eye.any():
            vp_dot_e[at_eye] = lp[2] - p_eye[at_eye, 2]
    vp_dot_s = (lp @ s - p_eye @ s) if s is not None else None
    near = d_sq <= 1e-8 * (lp_sq + v.p_sq)
    if near.any():  # recompute exactly where the expansion cancels
        vp = lp - p_eye[near]
        d_sq[near] = np.einsum("ij,ij->i", vp, vp)
        n_dot_vp[near] = np.einsum("ij,ij->i", n_eye[near], vp)
        e_near = v.e_eye[near] if v.e_eye.shape[0] == n else np.broadcast_to(v.e_eye, vp.shape)
        vp_dot_e[near] = np.einsum("ij,ij->i", vp, e_near)
        if s is not None:
            vp_dot_s[near] = vp @ s
    return d_sq, n_dot_vp, vp_dot_e, vp_dot_s


def _light_at_vertex(zero: np.ndarray, s, v: _VertexSums, n_dot_l, l_dot_e, cos_spot) -> np.ndarray:
    """Where a light is exactly at a vertex (``zero``), L is taken along the normal:
    fills n . L, L . E and the spot cosine there in place; returns |L|^2 per vertex."""
    n_eye = v.n_eye
    n = n_eye.shape[0]
    l_sq = np.ones(n)
    l_sq[zero] = (np.einsum("ij,ij->i", n_eye[zero], n_eye[zero]) > 0.0).astype(np.float64)
    n_hat, _ = _normalize_rows(n_eye[zero])
    n_dot_l[zero] = np.einsum("ij,ij->i", n_eye[zero], n_hat)
    e_at = v.e_eye[zero] if v.e_eye.shape[0] == n else np.broadcast_to(v.e_eye, n_hat.shape)
    l_dot_e[zero] = np.einsum("ij,ij->i", n_hat, e_at)
    if s is not None:
        cos_spot[zero] = -(n_hat @ s)
    return l_sq


def _attenuation(light: Light, dist: np.ndarray) -> np.ndarray:
    """1 / max(kc + kl d + kq d^2, MIN_ATTENUATION_DENOMINATOR) per vertex."""
    att = dist * light.quadratic_attenuation  # in place: kc + d (kl + kq d), floored, inverted
    att += light.linear_attenuation
    att *= dist
    att += light.constant_attenuation
    np.maximum(att, MIN_ATTENUATION_DENOMINATOR, out=att)
    np.divide(1.0, att, out=att)
    return att


def _positional(light: Light, lp: np.ndarray, s: np.ndarray | None, v: _VertexSums):
    """A light at eye-space point ``lp``: (dist, n . L, L . E, spot cosine, |L|^2, at_vertex, attenuation)."""
    p_eye = v.p_eye
    n = p_eye.shape[0]
    d_sq, n_dot_vp, vp_dot_e, vp_dot_s = _positional_products(lp, s, v)
    dist = np.sqrt(np.maximum(d_sq, 0.0))
    far = dist > 0.0  # (divided, not multiplied by 1/d: 49 * (1/49) != 1)
    n_dot_l = np.divide(n_dot_vp, dist, out=np.zeros(n), where=far)
    l_dot_e = np.divide(vp_dot_e, dist, out=np.zeros(n), where=far)
    cos_spot = None
    if s is not None:
        cos_spot = np.divide(-vp_dot_s, dist, out=np.zeros(n), where=far)
        axis = cos_spot > 1.0 - 1e-6  # on the cone's axis (cutoff 0): recompute exactly
        if axis.any():
            vp = lp - p_eye[axis]
            d_axis = np.sqrt(np.einsum("ij,ij->i", vp, vp))
            cos_spot[axis] = np.divide(-(vp @ s), d_axis, out=np.zeros(len(d_axis)), where=d_axis > 0.0)
    l_sq = 1.0
    at_vertex = None
    zero = dist == 0.0
    if zero.any():
        at_vertex = zero
        l_sq = _light_at_vertex(zero, s, v, n_dot_l, l_dot_e, cos_spot)
    att = _attenuation(light, dist) if light.attenuated else None
    return dist, n_dot_l, l_dot_e, cos_spot, l_sq, at_vertex, att


def _directional(d: np.ndarray, s: np.ndarray | None, v: _VertexSums):
    """A light in direction ``d`` (eye space): (unit direction, n . L, L . E, spot cosine, |L|^2)."""
    p_eye, n_eye = v.p_eye, v.n_eye
    n = p_eye.shape[0]
    length = np.linalg.norm(d)
    direction = d / length if length > 0 else d
    l_sq = 1.0 if length > 0 else 0.0
    n_dot_l = n_eye @ direction
    if v.p_len is not None:
        l_dot_e = -(p_eye @ direction) / np.where(v.p_len > 0.0, v.p_len, 1.0)
        l_dot_e[v.p_len == 0.0] = direction[2]
    else:
        l_dot_e = np.full(n, direction[2])
    cos_spot = np.full(n, -(direction @ s)) if s is not None else None
    return direction, n_dot_l, l_dot_e, cos_spot, l_sq


def _spot_factor(light: Light, cos_spot: np.ndarray, n: int) -> np.ndarray:
    """GL's spot factor: max(cos, 0)^exponent inside the cutoff cone, 0 outside (``cos_spot`` is clamped in place)."""
    inside = cos_spot >= math.cos(math.radians(light.spot_cutoff))
    spot = np.zeros(n)
    if light.spot_exponent == 0.0:
        spot[inside] = 1.0
    else:
        np.maximum(cos_spot, 0.0, out=cos_spot)
        np.power(cos_spot, light.spot_exponent, out=spot, where=inside)
    return spot


def _light_geometry(light: Light, pos: np.ndarray, sdir: np.ndarray, v: _VertexSums) -> tuple[_LightGeometry, np.ndarray]:
    """Distance, attenuation, spot factor and L . E for one light; and n . L.

    ``pos`` and ``sdir`` are the light's eye-space position and spot direction
    (:func:`light_eye`); the positional and directional cases are
    :func:`_positional` and :func:`_directional`.
    """
    n = v.p_eye.shape[0]
    s = None
    if light.spot:
        norm = np.linalg.norm(sdir)
        s = sdir / norm if norm > 0 else sdir
    if pos[3] != 0.0:
        lp = pos[:3] / pos[3]
        direction = None
        dist, n_dot_l, l_dot_e, cos_spot, l_sq, at_vertex, att = _positional(light, lp, s, v)
    else:
        lp = dist = at_vertex = att = None
        direction, n_dot_l, l_dot_e, cos_spot, l_sq = _directional(pos[:3], s, v)
    spot = _spot_factor(light, cos_spot, n) if cos_spot is not None else None
    if att is None and spot is None:
        att_arr = spot_arr = scale = np.ones(n)
    else:
        att_arr = att if att is not None else np.ones(n)
        spot_arr = spot if spot is not None else np.ones(n)
        scale = att_arr * spot_arr
    geom = _LightGeometry(lp, direction, v.p_eye, v.n_eye, dist, v.e_eye, at_vertex, (att_arr, spot_arr, scale), l_dot_e, l_sq)
    return geom, n_dot_l


def _face(
    scene: Scene,
    lights: list[tuple[Light, _LightGeometry, np.ndarray]],
    sign: float,
    n_eye: np.ndarray,
    n_dot_e: np.ndarray,
    mat: dict[str, np.ndarray],
    shininess: float,
    separate: bool,
) -> tuple[np.ndarray, np.ndarray, FaceTerms]:
    """One face's color: ``sign`` -1 for the back face (the negated normal)."""
    n = n_eye.shape[0]
    k = len(lights)
    phong = scene.state.specular_model == "phong"
    emission = np.broadcast_to(mat["emission"], (n, 4))
    scene_ambient = np.broadcast_to(mat["ambient"] * np.asarray(scene.light_model.ambient, dtype=np.float64), (n, 4))
    terms = FaceTerms(n_eye=n_eye if sign > 0 else -n_eye, emission=emission, scene_ambient=scene_ambient)
    w_amb = np.empty((k, n))
    w_diff = np.empty((k, n))
    w_spec = np.empty((k, n))
    colors = {key: np.empty((k, 4)) for key in ("ambient", "diffuse", "specular")}
    for i, (light, geom, n_dot_l_front) in enumerate(lights):
        att, spot, scale = geom.factors
        n_dot_l = n_dot_l_front if sign > 0 else -n_dot_l_front
        # |L + E| = sqrt(|L|^2 + 2 L.E + 1) (E is unit); n.H = (n.L + n.E) / |L + E|
        half_len = geom.l_dot_e * 2.0
        half_len += geom.l_sq + 1.0
        np.maximum(half_len, 0.0, out=half_len)
        np.sqrt(half_len, out=half_len)
        n_dot_h = n_dot_l + n_dot_e
        np.divide(n_dot_h, half_len, out=n_dot_h, where=half_len > 0.0)
        n_dot_h[half_len == 0.0] = 0.0
        # the specular power only where it counts: lit, and inside the light's reach; of
        # n . H (GL's Blinn), or of R . E (the lecture's Phong, a teaching option)
        base = _r_dot_e(n_dot_l, n_dot_e, geom.l_dot_e) if phong else n_dot_h
        spec_factor = _specular_factor(n_dot_l, base, shininess, where=scale != 0.0)
        w_amb[i] = scale
        np.multiply(scale, np.maximum(n_dot_l, 0.0), out=w_diff[i])
        np.multiply(scale, spec_factor, out=w_spec[i])
        colors["ambient"][i] = light.ambient
        colors["diffuse"][i] = light.diffuse
        colors["specular"][i] = light.specular
        terms.lights.append(LightTerms(light.id, att, spot, n_dot_l, n_dot_h, light, mat, geom, shininess, n_dot_e,
                                       scene.state.specular_model))
    # Sum over lights: sum_i w_i (m * l_i) = m * (W @ L); one matrix product per term.
    primary = mat["ambient"] * (w_amb.T @ colors["ambient"])
    primary += emission
    primary += scene_ambient
    primary += mat["diffuse"] * (w_diff.T @ colors["diffuse"])
    spec = mat["specular"] * (w_spec.T @ colors["specular"])
    if separate:
        secondary = spec
    else:
        primary = primary + spec
        secondary = np.zeros((n, 4))
    # GL: the lit alpha is the diffuse alpha; the secondary color's alpha is 0.
    primary[:, 3] = np.broadcast_to(mat["diffuse"][:, 3], (n,))
    secondary[:, 3] = 0.0
    np.clip(primary, 0.0, 1.0, out=primary)
    np.clip(secondary, 0.0, 1.0, out=secondary)
    return primary, secondary, terms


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
    The object's own GL state (lighting, the lights on) is the one it is lit with.
    """
    obj = scene.objects[object_index]
    scene = object_scene(scene, obj)  # its own lighting and lights on (tutor.scene.object_state)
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
    if lm.local_viewer:
        p_len = np.sqrt(np.einsum("ij,ij->i", p_eye, p_eye))
        e_eye = -p_eye / np.where(p_len > 0.0, p_len, 1.0)[:, None]
        e_eye[p_len == 0.0] = (0.0, 0.0, 1.0)  # a vertex at the eye: E = +z, as the shader does
        n_dot_e = np.einsum("ij,ij->i", n_eye, e_eye)
    else:
        p_len = None
        e_eye = np.array([[0.0, 0.0, 1.0]])
        n_dot_e = n_eye[:, 2].copy()
    sums = _VertexSums(
        p_eye, n_eye, np.einsum("ij,ij->i", p_eye, p_eye), np.einsum("ij,ij->i", n_eye, p_eye), e_eye, p_len
    )
    lights = []
    for L in sorted(scene.lights, key=lambda L: L.id):
        if L.enabled:
            pos, sdir = light_eye(scene, L)
            geom, n_dot_l = _light_geometry(L, pos, sdir, sums)
            lights.append((L, geom, n_dot_l))
    separate = lm.color_control == "separate_specular_color"
    cm = scene.state.color_material
    mode = cm.mode if cm is not None else None
    front_mat, back_mat = object_materials(scene, obj)

    fm = _material_arrays(front_mat, cm is not None and cm.face in ("front", "front_and_back"), mode, colors)
    front, front2, fterms = _face(scene, lights, 1.0, n_eye, n_dot_e, fm, front_mat.shininess, separate)
    fterms.material = front_mat
    if not lm.two_side:
        return Shading(front, front, front2, front2, p_eye, n_eye, fterms, None)
    bm = _material_arrays(back_mat, cm is not None and cm.face in ("back", "front_and_back"), mode, colors)
    back, back2, bterms = _face(scene, lights, -1.0, n_eye, -n_dot_e, bm, back_mat.shininess, separate)
    bterms.material = back_mat
    return Shading(front, back, front2, back2, p_eye, n_eye, fterms, bterms)
