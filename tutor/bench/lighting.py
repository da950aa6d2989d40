"""Benchmark: tutor.lighting.shade on a million vertices (prints figures).

    tutor bench lighting [--vertices N] [--repeat R]

The heaviest state the equation has: 8 positional spot lights with
attenuation, local viewer, two-sided lighting off, single color.  Printed
beside it, for scale, one plain numpy pass over the same arrays (an einsum of
the normals with a vector): the ratio says how many such passes ``shade``
costs.  Medians of R runs; this machine is noisy.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from ..lighting import shade
from ..scene import Scene, load_scene, presets


def heavy_scene() -> Scene:
    """The heaviest state the equation has (presets/bench/lighting-heavy.toml)."""
    return load_scene(presets.bench_scene_path("lighting-heavy"))


def main(argv: list[str] | None = None) -> int:
    from ..cliargs import Parser, int_arg

    ap = Parser(prog="tutor bench lighting", description=__doc__.splitlines()[0])
    ap.add_argument("--vertices", type=int_arg(1, 2_000_000), default=1_000_000, help="1..2,000,000 (default 1,000,000)")
    ap.add_argument("--repeat", type=int_arg(1, 100), default=7, help="1..100 (default 7)")
    args = ap.parse_args(argv)
    rng = np.random.default_rng(0)
    n = args.vertices
    p = rng.normal(0, 1, (n, 3))
    nrm = rng.normal(0, 1, (n, 3))
    nrm /= np.linalg.norm(nrm, axis=1)[:, None]
    scene = heavy_scene()
    v = np.array([0.3, 0.5, 0.8])
    shade_ms, base_ms = [], []
    shade(scene, 0, p[:1000], nrm[:1000])  # warm up
    for _ in range(args.repeat):  # interleaved, so both see the same machine state
        t0 = time.perf_counter()
        np.einsum("ij,j->i", nrm, v)
        t1 = time.perf_counter()
        shade(scene, 0, p, nrm)
        t2 = time.perf_counter()
        base_ms.append((t1 - t0) * 1e3)
        shade_ms.append((t2 - t1) * 1e3)
    s, b = statistics.median(shade_ms), statistics.median(base_ms)
    print(f"shade: {n:,} vertices, 8 positional spot lights with attenuation, local viewer")
    print(f"  shade            median {s:8.1f} ms   (min {min(shade_ms):.1f}, max {max(shade_ms):.1f}, {args.repeat} runs)")
    print(f"  einsum n.v pass  median {b:8.2f} ms")
    print(f"  ratio            {s / b:8.1f} x one numpy pass")
    print(f"  goal: shade within 1000 ms -> {'met' if s <= 1000 else 'NOT met'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
