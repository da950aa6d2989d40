"""Phong's (V.R)^n against GL's Blinn (N.H)^s: the Blinn exponent that best matches, and how well.

``tutor bench highlight [--grid N] [--exponents ...] [--angles ...]`` prints,
for each Phong exponent n and each angle between the light and the eye, on a
unit sphere seen from +z (GL's infinite viewer, a directional light): the
Blinn exponent whose highlight is nearest Phong's over the sphere's pixels
(least squares), its ratio to n, the largest difference of the two specular
factors left with it, with 4 n and with n itself (1 is a highlight's peak),
and the best ratio along the plane of L, N, V and across it, beside
4 cos^2(theta), the narrow-highlight limit across it; and the area of Phong's
highlight over Blinn's with the same exponent (where the factor is >= 1/2).  See
:mod:`tutor.lighting.highlight` for the method; numpy only, no GL.
"""

from __future__ import annotations

import time

from ..lighting import highlight as hl

HEADER = ("n_Phong", "L to V", "best n_Blinn", "ratio", "err best", "err 4n", "err n", "ratio along", "ratio across",
          "4cos^2", "area P/B")


def rows(matches) -> list[tuple[str, ...]]:
    """The table's rows, as text."""
    return [(f"{m.n_phong:g}", f"{m.light_angle:g} deg", f"{m.n_blinn:.1f}", f"{m.ratio:.2f}", f"{m.error_best:.3f}",
             f"{m.error_4n:.3f}", f"{m.error_same:.3f}", f"{m.ratio_in_plane:.2f}", f"{m.ratio_across:.2f}",
             f"{m.ratio_across_theory:.2f}", f"{m.area_same:.2f}") for m in matches]


def format_table(matches) -> str:
    body = rows(matches)
    widths = [max(len(r[k]) for r in [HEADER, *body]) for k in range(len(HEADER))]
    return "\n".join("  ".join(cell.rjust(w) for cell, w in zip(r, widths)) for r in [HEADER, *body])


def main(argv: list[str] | None = None) -> int:
    from ..cliargs import Parser, float_arg, int_arg

    ap = Parser(prog="tutor bench highlight", description=__doc__.splitlines()[0])
    ap.add_argument("--grid", type=int_arg(16, 2000), default=hl.GRID, help="pixels across the sphere (default %(default)s)")
    ap.add_argument("--exponents", type=float_arg(0.0, 1000.0), nargs="+", default=list(hl.EXPONENTS), metavar="N")
    ap.add_argument("--angles", type=float_arg(0.0, 180.0), nargs="+", default=list(hl.LIGHT_ANGLES), metavar="DEG")
    args = ap.parse_args(argv)
    for n in args.exponents:
        if not 0.0 < n <= 1000.0:
            ap.error(f"--exponents: {n:g} is outside (0, 1000]")
    for a in args.angles:
        if not 0.0 <= a < 180.0:
            ap.error(f"--angles: {a:g} is outside 0..180 (exclusive)")
    start = time.perf_counter()
    nrm = hl.sphere_normals(args.grid)
    matches = [hl.match(n, a, nrm) for n in args.exponents for a in args.angles]
    print(f"Phong (V.R)^n vs Blinn (N.H)^s on a unit sphere, {len(nrm):,} pixels, infinite viewer, "
          "a directional light; errors are the largest |Phong - Blinn| specular factor (peak 1)")
    print(format_table(matches))
    print(f"({time.perf_counter() - start:.1f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
