"""Make the OBJ models the tutor ships (presets/models/*.obj and .mtl).

    python scripts/make_models.py            # rewrite presets/models/
    python scripts/make_models.py --check    # exit 1 if the files differ from what this makes

Every model is built here from numbers, so the files are the project's own
work under the project's licence (no model is copied from anywhere):

- soccerball: a truncated icosahedron (12 pentagons, 20 hexagons) blown up
  onto a sphere, each panel subdivided, its seams pressed in a little; two
  materials, black pentagons and white hexagons.
- goblet: a profile turned about y (quads, as polygons).
- torusknot: a tube along the (2, 3) torus knot.
- fish: a low-poly fish, a lofted body with a tail and fins.
- car: a car body extruded from a side profile, with windows and four wheels.

Faces are written as polygons (quads where the surface has them) so the
tutor's reader triangulates them as glm does; no normals are written
(the tutor computes them as glmVertexNormals does).

The files are the same bytes on every machine: a vertex is shared by an exact key
that says how it was made (a ring's index and a step, a panel's corners and
integer weights), never by its rounded coordinates, where a last-bit difference
between two CPUs' float kernels would merge a vertex on one and not on the other;
the arithmetic is plain Python float64 (each sum a math.fsum), no numpy or BLAS.
"""
from __future__ import annotations

import argparse
import itertools
import math
import sys
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "presets" / "models"
HEADER = "# {name}: made by scripts/make_models.py (the project's own model, under the project's licence)\n"


# --- plain float64 vectors: every sum a math.fsum, so no result depends on a CPU's kernels -------


def add(*vs):
    return tuple(math.fsum(c) for c in zip(*vs))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def scale(a, k):
    return tuple(x * k for x in a)


def dot(a, b):
    return math.fsum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    return scale(a, 1.0 / norm(a))


def mean(points):
    return tuple(math.fsum(c) / len(points) for c in zip(*points))


def matmul(m, v):
    return tuple(dot(row, v) for row in m)


def combine(weighted):
    """``sum(w * p for p, w in weighted)``, each coordinate one math.fsum."""
    return tuple(math.fsum(w * p[i] for p, w in weighted) for i in range(3))


class Builder:
    """Vertices (shared where their keys are equal) and faces grouped by material."""

    def __init__(self) -> None:
        self.vertices: list[tuple[float, float, float]] = []
        self.index: dict[object, int] = {}
        self.faces: list[tuple[str, str, list[int]]] = []  # (group, material, 1-based indices)

    def vertex(self, key, p) -> int:
        """The vertex ``key`` (an exact key: ints and strings), at ``p`` when it is first made."""
        if key not in self.index:
            self.vertices.append(tuple(round(float(c), 6) + 0.0 for c in p))  # + 0.0: no "-0.000000"
            self.index[key] = len(self.vertices)
        return self.index[key]

    def face(self, group: str, material: str, corners) -> None:
        """A polygon of ``(key, point)`` corners."""
        ids = []
        for i in (self.vertex(key, p) for key, p in corners):  # a corner repeated (a pole) is one corner
            if i not in ids:
                ids.append(i)
        if len(ids) >= 3:
            self.faces.append((group, material, ids))

    def obj(self, name: str, mtl: str) -> str:
        lines = [HEADER.format(name=name), f"mtllib {mtl}\n"]
        lines += [f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in self.vertices]
        group = material = None
        for g, m, ids in self.faces:
            if g != group:
                lines.append(f"g {g}\n")
                group = g
            if m != material:
                lines.append(f"usemtl {m}\n")
                material = m
            lines.append("f " + " ".join(str(i) for i in ids) + "\n")
        return "".join(lines)


def flip(points: list) -> list:
    """The same polygon wound the other way, from the same first corner: glm fans a polygon out
    from its first corner, and a concave polygon is drawn right only from a corner it is
    star-shaped from."""
    return [points[0]] + points[:0:-1]


def mtl(name: str, materials: dict[str, dict[str, tuple]]) -> str:
    out = [HEADER.format(name=name)]
    for key, m in materials.items():
        out.append(f"\nnewmtl {key}\n")
        for k, v in m.items():
            out.append(f"{k} " + " ".join(f"{x:g}" for x in v) + "\n")
    return "".join(out)


# --- soccer ball ---------------------------------------------------------------------


def _icosahedron() -> tuple[list[tuple[float, float, float]], list[tuple[int, int, int]]]:
    phi = (1 + math.sqrt(5)) / 2
    v = []
    for a, b in itertools.product((-1, 1), repeat=2):
        v += [(0.0, float(a), b * phi), (float(a), b * phi, 0.0), (b * phi, 0.0, float(a))]
    edge = 2.0
    faces = [f for f in itertools.combinations(range(12), 3)
             if all(abs(norm(sub(v[i], v[j])) - edge) < 1e-9 for i, j in itertools.combinations(f, 2))]
    # turn it so that one face (a hexagon of the ball) faces +z, toward the default eye, with a
    # pentagon above it, as in Nate's picture
    c = unit(mean([v[i] for i in faces[0]]))
    axis = cross(c, (0.0, 0.0, 1.0))
    s, cos = norm(axis), c[2]
    k = [[0.0, -axis[2] / s, axis[1] / s], [axis[2] / s, 0.0, -axis[0] / s], [-axis[1] / s, axis[0] / s, 0.0]]
    kk = [[dot(k[i], [k[r][j] for r in range(3)]) for j in range(3)] for i in range(3)]
    turn = [[(1.0 if i == j else 0.0) + s * k[i][j] + (1 - cos) * kk[i][j] for j in range(3)] for i in range(3)]
    rot = [[-x for x in turn[0]], [-x for x in turn[1]], turn[2]]  # then half a turn about z
    return [matmul(rot, p) for p in v], faces


def _ccw(corners: list) -> list:
    """``(key, point)`` corners of a convex face on a sphere, sorted counter-clockwise seen from outside."""
    points = [p for _, p in corners]
    c = mean(points)
    n = unit(c)
    u = unit(sub(points[0], c))
    w = cross(n, u)

    def angle(kp):
        # in (-pi, pi]: the corner opposite the first one (a hexagon's) is at pi, whichever sign the
        # last bit of its sine has on this CPU (atan2 says -pi or pi; the ring would start there or end)
        a = math.atan2(dot(sub(kp[1], c), w), dot(sub(kp[1], c), u))
        return a + 2 * math.pi if a < -math.pi + 1e-9 else a

    return sorted(corners, key=angle)


def _truncated_icosahedron() -> list[tuple[str, list]]:
    """The 32 panels: (kind, ccw corners), each corner ``(("cut", i, j), point)``: a third of
    the way along the icosahedron's edge from vertex i to vertex j."""
    v, faces = _icosahedron()
    edges = sorted({tuple(sorted(e)) for f in faces for e in itertools.combinations(f, 2)})
    edge_set = set(edges)
    cut = {}
    for i, j in edges:
        cut[(i, j)] = (("cut", i, j), add(v[i], scale(sub(v[j], v[i]), 1 / 3)))
        cut[(j, i)] = (("cut", j, i), add(v[j], scale(sub(v[i], v[j]), 1 / 3)))
    panels = []
    for i in range(12):  # a pentagon around each icosahedron vertex
        panels.append(("pentagon", _ccw([cut[(i, j)] for j in range(12) if (min(i, j), max(i, j)) in edge_set])))
    for f in faces:  # a hexagon inside each icosahedron face
        panels.append(("hexagon", _ccw([cut[(a, b)] for a in f for b in f if a != b])))
    return panels


def soccerball(steps: int = 4, seam: float = 0.025) -> Builder:
    b = Builder()
    for number, (kind, ring) in enumerate(_truncated_icosahedron()):
        center = (("center", number), mean([p for _, p in ring]))
        material = "black" if kind == "pentagon" else "white"
        for k in range(len(ring)):
            a, e = ring[k], ring[(k + 1) % len(ring)]
            grid = {}
            for i in range(steps + 1):  # rows from the edge a-e (i = 0) to the center (i = steps)
                for j in range(steps + 1 - i):
                    weights = {}  # the point c*s + a*(1-s-t) + e*t, s = i/steps, t = j/steps: integer weights
                    for (key, p), w in ((center, i), (a, steps - i - j), (e, j)):
                        if w:
                            weights[key] = (p, weights.get(key, (p, 0))[1] + w)
                    exact = tuple(sorted((key, w) for key, (_, w) in weights.items()))
                    p = combine([(p, w / steps) for p, w in weights.values()])
                    grid[i, j] = (exact, scale(p, (1.0 - seam if i == 0 else 1.0) / norm(p)))  # onto the ball
            for i in range(steps):
                for j in range(steps - i):
                    b.face(kind, material, [grid[i, j], grid[i, j + 1], grid[i + 1, j]])
                    if j + 1 < steps - i:
                        b.face(kind, material, [grid[i, j + 1], grid[i + 1, j + 1], grid[i + 1, j]])
    return b


# --- goblet, torus knot, fish, car ------------------------------------------------------


def _revolve(b: Builder, group: str, material: str, profile, sides: int) -> None:
    """Turn the (r, y) profile about y; quads ccw seen from outside, a zero radius closes to a point.

    A vertex's key: (its profile point, its step round), the step 0 where the radius is 0."""
    def corner(n, k):
        r, y = profile[n]
        a = 2 * math.pi * k / sides
        return (n, k % sides if r != 0 else 0), (r * math.cos(a), y, -r * math.sin(a))

    for n in range(len(profile) - 1):
        for k in range(sides):
            b.face(group, material, [corner(n, k), corner(n, k + 1), corner(n + 1, k + 1), corner(n + 1, k)])


def goblet() -> Builder:
    b = Builder()
    outside = [(0.0, -1.0), (0.55, -1.0), (0.58, -0.96), (0.5, -0.9), (0.2, -0.82), (0.08, -0.7), (0.06, -0.3),
               (0.09, -0.15), (0.2, -0.08), (0.38, 0.02), (0.5, 0.2), (0.56, 0.45), (0.55, 0.7), (0.52, 1.0)]
    inside = [(0.49, 1.0), (0.52, 0.7), (0.53, 0.45), (0.47, 0.22), (0.35, 0.07), (0.18, 0.0), (0.0, -0.02)]
    _revolve(b, "goblet", "silver", outside + inside, 40)
    return b


def torusknot(p: int = 2, q: int = 3, segments: int = 180, sides: int = 14, tube: float = 0.17) -> Builder:
    b = Builder()

    def curve(t):
        r = 0.62 + 0.28 * math.cos(q * t)
        return (r * math.cos(p * t), r * math.sin(p * t), 0.28 * math.sin(q * t))

    rings = []
    for i in range(segments):
        t = 2 * math.pi * i / segments
        c = curve(t)
        tangent = unit(sub(curve(t + 1e-4), curve(t - 1e-4)))
        normal = unit(cross(tangent, (0.0, 0.0, 1.0)))
        binormal = cross(tangent, normal)
        rings.append([((i, k), combine([(c, 1.0), (normal, tube * math.cos(2 * math.pi * k / sides)),
                                         (binormal, tube * math.sin(2 * math.pi * k / sides))]))
                      for k in range(sides)])
    for i in range(segments):
        r0, r1 = rings[i], rings[(i + 1) % segments]
        for k in range(sides):
            k1 = (k + 1) % sides
            b.face("knot", "gold", [r0[k], r0[k1], r1[k1], r1[k]])
    return b


def _loft(b: Builder, group: str, material: str, sections) -> None:
    """Quads between closed cross sections along x (each a list of corners), capped at both ends."""
    for s0, s1 in zip(sections, sections[1:]):
        n = len(s0)
        for k in range(n):
            b.face(group, material, [s0[k], s0[(k + 1) % n], s1[(k + 1) % n], s1[k]])
    b.face(group, material, flip(list(sections[0])))
    b.face(group, material, list(sections[-1]))


def _literal(points) -> list:
    """Corners written as numbers in this file: each its own exact key."""
    return [(("at", *p), p) for p in points]


def fish() -> Builder:
    b = Builder()
    sides = 10
    sections = []
    for n, (x, h, w) in enumerate(((-0.62, 0.05, 0.03), (-0.5, 0.16, 0.08), (-0.25, 0.3, 0.15), (0.05, 0.36, 0.18),
                                   (0.35, 0.3, 0.15), (0.6, 0.17, 0.1), (0.78, 0.05, 0.04))):
        sections.append([(("body", n, k), (x, h * math.sin(2 * math.pi * k / sides), w * math.cos(2 * math.pi * k / sides)))
                         for k in range(sides)])
    _loft(b, "body", "scales", sections[::-1])
    for z in (0.012, -0.012):  # the tail, and the dorsal fin: thin plates, both sides
        tail = _literal([(-0.6, 0.0, z), (-1.0, 0.38, z), (-0.88, 0.0, z), (-1.0, -0.38, z)])
        fin = _literal([(-0.15, 0.28, z), (0.15, 0.33, z), (-0.25, 0.55, z)])
        for part in (tail, fin):
            b.face("fins", "fins", part if z > 0 else flip(part))
    for side in (1, -1):  # the eyes: small pyramids on each flank
        cx, cy, cz = 0.5, 0.07, side * 0.125
        ring = [(("eye", side, k), (cx + 0.04 * math.cos(2 * math.pi * k / 6), cy + 0.04 * math.sin(2 * math.pi * k / 6), cz))
                for k in range(6)]
        tip = (("eye tip", side), (cx, cy, cz + side * 0.03))
        for k in range(6):
            tri = [ring[k], ring[(k + 1) % 6], tip]
            b.face("eyes", "eye", tri if side > 0 else flip(tri))
    return b


def car() -> Builder:
    b = Builder()
    profile = [(-1.0, -0.25), (1.0, -0.25), (1.0, 0.05), (0.92, 0.12), (0.35, 0.16), (0.15, 0.42), (-0.45, 0.44),
               (-0.72, 0.16), (-1.0, 0.12)]  # side view (x, y), counter-clockwise
    half = 0.42
    sides = [_literal([(x, y, z) for x, y in profile]) for z in (half, -half)]
    b.face("body", "paint", sides[0])  # the profile is star-shaped from its first corner, (-1, -0.25)
    b.face("body", "paint", flip(sides[1]))
    n = len(profile)
    for k in range(n):
        quad = [sides[0][(k + 1) % n], sides[0][k], sides[1][k], sides[1][(k + 1) % n]]
        b.face("body", "glass" if k in (4, 5, 6) else "paint", quad)
    for wheel, (x, z) in enumerate(itertools.product((-0.62, 0.62), (half + 0.005, -half - 0.09))):
        ring = [(x + 0.22 * math.cos(2 * math.pi * k / 16), -0.25 + 0.22 * math.sin(2 * math.pi * k / 16)) for k in range(16)]
        front = [(("wheel", wheel, "front", k), (px, py, z + 0.085)) for k, (px, py) in enumerate(ring)]
        back = [(("wheel", wheel, "back", k), (px, py, z)) for k, (px, py) in enumerate(ring)]
        b.face("wheels", "tire", front)
        b.face("wheels", "tire", flip(back))
        for k in range(16):
            b.face("wheels", "tire", [back[k], back[(k + 1) % 16], front[(k + 1) % 16], front[k]])
    return b


MODELS = {
    # the colors Nate's soccerball.mtl gives his ball (numbers only), so the two pictures look alike
    "soccerball": (soccerball, {"white": {"Ka": (0.2, 0.2, 0.2), "Kd": (1.0, 1.0, 1.0), "Ks": (0.6, 0.6, 0.6), "Ns": (300,)},
                                "black": {"Ka": (0.1, 0.1, 0.1), "Kd": (0.1, 0.1, 0.1), "Ks": (0.6, 0.6, 0.6), "Ns": (300,)}}),
    "goblet": (goblet, {"silver": {"Ka": (0.19, 0.19, 0.19), "Kd": (0.51, 0.51, 0.51), "Ks": (0.51, 0.51, 0.51),
                                   "Ns": (400,)}}),
    "torusknot": (torusknot, {"gold": {"Ka": (0.25, 0.2, 0.07), "Kd": (0.75, 0.61, 0.23), "Ks": (0.63, 0.56, 0.37),
                                       "Ns": (400,)}}),
    "fish": (fish, {"scales": {"Ka": (0.1, 0.12, 0.2), "Kd": (0.25, 0.45, 0.8), "Ks": (0.6, 0.6, 0.6), "Ns": (300,)},
                    "fins": {"Ka": (0.2, 0.1, 0.05), "Kd": (0.9, 0.45, 0.15), "Ks": (0.2, 0.2, 0.2), "Ns": (100,)},
                    "eye": {"Ka": (0.0, 0.0, 0.0), "Kd": (0.02, 0.02, 0.02), "Ks": (0.9, 0.9, 0.9), "Ns": (800,)}}),
    "car": (car, {"paint": {"Ka": (0.15, 0.02, 0.02), "Kd": (0.7, 0.06, 0.06), "Ks": (0.8, 0.8, 0.8), "Ns": (500,)},
                  "glass": {"Ka": (0.02, 0.03, 0.05), "Kd": (0.1, 0.15, 0.25), "Ks": (1.0, 1.0, 1.0), "Ns": (900,)},
                  "tire": {"Ka": (0.02, 0.02, 0.02), "Kd": (0.06, 0.06, 0.06), "Ks": (0.1, 0.1, 0.1), "Ns": (50,)}}),
}


def files() -> dict[str, str]:
    out = {}
    for name, (build, materials) in MODELS.items():
        out[f"{name}.obj"] = build().obj(name, f"{name}.mtl")
        out[f"{name}.mtl"] = mtl(name, materials)
    return out


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="compare with presets/models/ instead of writing")
    parser.add_argument("--out", type=Path, default=OUT, help="the folder (default: presets/models)")
    args = parser.parse_args(argv)
    made = files()
    out = args.out
    if args.check:  # byte for byte
        stale = [n for n, text in made.items() if not (out / n).is_file() or (out / n).read_bytes() != text.encode()]
        print(f"{'presets/models' if out == OUT else out}/ is up to date" if not stale else f"out of date: {', '.join(stale)}")
        return 1 if stale else 0
    out.mkdir(parents=True, exist_ok=True)
    for name, text in made.items():
        (out / name).write_bytes(text.encode())
    print(f"wrote {len(made)} files to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
