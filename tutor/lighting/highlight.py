"""How the lecture's Phong highlight compares with GL's Blinn highlight: n_Blinn ~ 4 n_Phong, measured.

The lecture's local-viewer slide writes Phong's specular term ``(V . R)^n``,
``R = 2 (N . L) N - L``; OpenGL computes Blinn's ``(N . H)^shininess``,
``H = normalize(L + V)``.  The angle between V and R is (up to) twice the
angle between N and H, so for the same exponent Blinn's highlight is the
wider one (Phong's is a quarter to a half of its area: ``area_same``), and
the textbook rule is that ``n_Blinn = 4 n_Phong`` gives about the same
highlight.  This module measures that rule on the picture a student sees: a
unit sphere seen from +z (V = (0, 0, 1) everywhere, GL's default infinite
viewer), a directional light at an angle from the eye in the x-z plane, each
pixel's normal the sphere's.  For a Phong exponent it finds the Blinn exponent
whose highlight is nearest (least squares over the sphere's pixels) and says
how far apart the two highlights still are.  Two cuts through the highlight
show why: along the plane of L, N and V, R is H's angle doubled exactly, so
the ratio is 4 (for a narrow highlight); across it, the angle between R and V
is only ``2 cos(theta) x`` that of N and H (theta half the angle between L and
V), so the ratio there is ``4 cos^2(theta)``, and 4 overshoots as the light
moves away from the eye.

Pure numpy; no GL.  ``tutor bench highlight`` prints the table.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

V = np.array([0.0, 0.0, 1.0])  # the direction to the eye: GL's infinite viewer

#: The Phong exponents and the light's angles from the eye (degrees) of the table.
EXPONENTS = (1.0, 4.0, 10.0, 32.0, 100.0)
LIGHT_ANGLES = (0.0, 30.0, 60.0, 90.0, 120.0, 150.0)
GRID = 401  # pixels across the sphere's picture


def light_at(angle_deg: float) -> np.ndarray:
    """The unit direction to a light ``angle_deg`` from the eye, toward +x."""
    a = math.radians(angle_deg)
    return np.array([math.sin(a), 0.0, math.cos(a)])


def blinn(normals: np.ndarray, l_dir: np.ndarray, exponent: float) -> np.ndarray:
    """GL's specular factor per row of ``normals`` (unit): f max(N.H, 0)^s, f = [N.L > 0]."""
    h = l_dir + V
    h = h / np.linalg.norm(h)
    base = np.maximum(normals @ h, 0.0)
    return np.where(normals @ l_dir > 0.0, base**exponent, 0.0)


def phong(normals: np.ndarray, l_dir: np.ndarray, exponent: float) -> np.ndarray:
    """The lecture's specular factor: f max(V.R, 0)^n, R = 2 (N.L) N - L, f = [N.L > 0]."""
    n_dot_l = normals @ l_dir
    r = 2.0 * n_dot_l[:, None] * normals - l_dir
    base = np.maximum(r @ V, 0.0)
    return np.where(n_dot_l > 0.0, base**exponent, 0.0)


def sphere_normals(grid: int = GRID) -> np.ndarray:
    """The normals of a unit sphere's pixels seen from +z (orthographic), one row a pixel."""
    c = (np.arange(grid) + 0.5) / grid * 2.0 - 1.0
    x, y = np.meshgrid(c, c)
    inside = x * x + y * y < 1.0
    x, y = x[inside], y[inside]
    return np.stack([x, y, np.sqrt(1.0 - x * x - y * y)], axis=1)


def cut_normals(l_dir: np.ndarray, across: bool, samples: int = 721) -> np.ndarray:
    """Unit normals turned from H by -90..90 degrees, in the plane of L and V (``across`` False) or
    across it (True, about the axis in that plane perpendicular to H); those facing the eye."""
    h = l_dir + V
    h = h / np.linalg.norm(h)
    side = np.array([0.0, 1.0, 0.0]) if across else np.cross(np.array([0.0, 1.0, 0.0]), h)
    t = np.radians(np.linspace(-90.0, 90.0, samples))
    out = np.cos(t)[:, None] * h + np.sin(t)[:, None] * side
    return out[out @ V > 0.0]  # the ones the sphere's picture shows


def best_blinn_exponent(normals: np.ndarray, l_dir: np.ndarray, n_phong: float) -> float:
    """The Blinn exponent whose highlight over ``normals`` is nearest Phong's (least squares).

    A golden-section search on log(exponent) between n/20 and 20 n; the squared
    error is one-humped there (both factors fall monotonically with the exponent).
    """
    target = phong(normals, l_dir, n_phong)
    h = (l_dir + V) / np.linalg.norm(l_dir + V)
    lit = normals @ l_dir > 0.0
    base = np.maximum(normals[lit] @ h, 0.0)  # blinn(), its base computed once
    rest = float(target[~lit] @ target[~lit])  # 0: Phong's f is Blinn's

    def cost(log_m: float) -> float:
        d = base ** math.exp(log_m) - target[lit]
        return float(d @ d) + rest

    lo, hi = math.log(n_phong / 20.0), math.log(n_phong * 20.0)
    g = (math.sqrt(5.0) - 1.0) / 2.0
    a, b = hi - g * (hi - lo), lo + g * (hi - lo)
    fa, fb = cost(a), cost(b)
    for _ in range(60):
        if fa < fb:
            hi, b, fb = b, a, fa
            a = hi - g * (hi - lo)
            fa = cost(a)
        else:
            lo, a, fa = a, b, fb
            b = lo + g * (hi - lo)
            fb = cost(b)
    return math.exp((lo + hi) / 2.0)


def highlight_area(factor: np.ndarray) -> int:
    """A highlight's size on the picture: the pixels where its specular factor is at least half the peak's 1."""
    return int(np.count_nonzero(factor >= 0.5))


def max_difference(normals: np.ndarray, l_dir: np.ndarray, n_phong: float, n_blinn: float) -> float:
    """The largest |Phong - Blinn| specular factor over ``normals`` (1 is a highlight's peak)."""
    return float(np.max(np.abs(phong(normals, l_dir, n_phong) - blinn(normals, l_dir, n_blinn))))


@dataclass(frozen=True)
class Match:
    """One row of the table: a Phong exponent and a light angle."""

    n_phong: float
    light_angle: float  # degrees between L and V
    n_blinn: float  # the best Blinn exponent over the sphere
    error_best: float  # max |Phong - Blinn| over the sphere with n_blinn
    error_4n: float  # ... with 4 n_phong
    error_same: float  # ... with n_phong itself (the student's mistake)
    ratio_in_plane: float  # best n_Blinn / n_Phong along the plane of L, N, V
    ratio_across: float  # ... across it
    area_same: float  # Phong's highlight's area on the picture / Blinn's, both with exponent n_phong

    @property
    def ratio(self) -> float:
        return self.n_blinn / self.n_phong

    @property
    def ratio_across_theory(self) -> float:
        """4 cos^2(theta), theta half the light's angle: the narrow-highlight limit across the plane."""
        return 4.0 * math.cos(math.radians(self.light_angle / 2.0)) ** 2


def match(n_phong: float, light_angle: float, normals: np.ndarray | None = None) -> Match:
    """Measure one case (``normals``: the sphere's, :func:`sphere_normals`, by default)."""
    nrm = sphere_normals() if normals is None else normals
    l_dir = light_at(light_angle)
    m = best_blinn_exponent(nrm, l_dir, n_phong)
    along = best_blinn_exponent(cut_normals(l_dir, across=False), l_dir, n_phong)
    across = best_blinn_exponent(cut_normals(l_dir, across=True), l_dir, n_phong)
    area = highlight_area(phong(nrm, l_dir, n_phong)) / max(highlight_area(blinn(nrm, l_dir, n_phong)), 1)
    return Match(n_phong, light_angle, m, max_difference(nrm, l_dir, n_phong, m),
                 max_difference(nrm, l_dir, n_phong, 4.0 * n_phong), max_difference(nrm, l_dir, n_phong, n_phong),
                 along / n_phong, across / n_phong, area)


def table(exponents=EXPONENTS, angles=LIGHT_ANGLES) -> list[Match]:
    """Every case of the table, exponents outer, angles inner."""
    nrm = sphere_normals()
    return [match(n, a, nrm) for n in exponents for a in angles]
