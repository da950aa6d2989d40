"""Build-time benchmark of the GLUT solids (not a test: prints a table).

Run as ``python -m tutor.bench.geometry``. Each shape is built at its default
arguments and, for the shapes that take subdivisions, at 256 x 256; the
mesh cache is bypassed, so the times are real builds (median of several).
"""
from __future__ import annotations

import statistics
import time
from typing import Callable

from tutor.geometry import DEFAULTS, Mesh, glut, platonic, teapot_bezier

_BUILDERS: dict[str, Callable[..., Mesh]] = {
    "sphere": glut.build_sphere,
    "cube": platonic.build_cube,
    "cone": glut.build_cone,
    "torus": glut.build_torus,
    "cylinder": glut.build_cylinder,
    "teapot": teapot_bezier.build_teapot,
    "tetrahedron": platonic.build_tetrahedron,
    "octahedron": platonic.build_octahedron,
    "dodecahedron": platonic.build_dodecahedron,
    "icosahedron": platonic.build_icosahedron,
    "rhombic_dodecahedron": platonic.build_rhombic_dodecahedron,
}
_SUBDIVIDED = {"sphere": ("slices", "stacks"), "cone": ("slices", "stacks"),
               "cylinder": ("slices", "stacks"), "torus": ("sides", "rings")}


def time_build(build: Callable[..., Mesh], args: tuple, repeat: int = 15) -> tuple[float, Mesh]:
    """Median seconds of ``build(*args)`` over ``repeat`` runs (after one warm-up), and the mesh."""
    mesh = build(*args)
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        build(*args)
        times.append(time.perf_counter() - start)
    return statistics.median(times), mesh


def rows() -> list[tuple[str, str, int, int, float]]:
    """(shape, arguments, vertices, triangles, milliseconds) for every benchmarked build."""
    out = []
    for shape, build in _BUILDERS.items():
        variants = [dict(DEFAULTS[shape])]
        if shape in _SUBDIVIDED:
            a, b = _SUBDIVIDED[shape]
            variants.append({**DEFAULTS[shape], a: 256, b: 256})
        for args in variants:
            seconds, mesh = time_build(build, tuple(args.values()))
            label = ", ".join(f"{k}={v}" for k, v in args.items()) or "-"
            out.append((shape, label, mesh.vertex_count, mesh.triangle_count, seconds * 1e3))
    return out


def main(argv: list[str] | None = None) -> int:
    """Print the build-time table (``argv``: no arguments are taken)."""
    from ..cliargs import Parser

    Parser(prog="tutor bench geometry", description=__doc__.splitlines()[0]).parse_args(argv)
    table = rows()
    print(f"{'shape':22s} {'arguments':58s} {'vertices':>8s} {'triangles':>9s} {'ms':>8s}")
    for shape, label, n_vert, n_tri, ms in table:
        print(f"{shape:22s} {label:58s} {n_vert:8d} {n_tri:9d} {ms:8.3f}")
    return 0


if __name__ == "__main__":
    main()
