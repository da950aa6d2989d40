"""``tutor fit``'s command line part: its --tolerance type, progress on stderr, the report, the file.

The fit itself is :mod:`tutor.accuracy.fit`; ``tutor/cli.py`` parses the
arguments and loads the scene.
"""

from __future__ import annotations

import argparse
import sys

TOLERANCE_RANGE = (0.5, 64.0)  # in 1/255: below half a step of 8 bits nothing can pass; above 64 nothing is measured


def tolerance_arg(text: str) -> float:
    """--tolerance: a number of 1/255 steps within :data:`TOLERANCE_RANGE`, else one line saying so."""
    from ..scene.numtext import NumberTextError, parse_float

    try:
        return parse_float(text, *TOLERANCE_RANGE)
    except NumberTextError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


tolerance_arg.__name__ = "tolerance in 1/255"


class _Progress:
    """One line on stderr each time the fit moves to another stage (a bounded count of lines)."""

    def __init__(self, scene, stream=None) -> None:
        self.scene, self.stream, self.last = scene, stream or sys.stderr, None

    def __call__(self, step) -> None:
        key = (step.stage, step.method)
        if key == self.last:
            return
        self.last = key
        what = {"truth": "casting the ray-cast truth", "level": f"choosing each curved object's fewest, {step.method}",
                "whole": f"verifying the whole scene, {step.method}",
                "cost": "timing each curved object smooth and per pixel, alone",
                "timing": "timing the scene and the fit side by side"}.get(step.stage, step.stage)
        print(f"tutor fit: {what}...", file=self.stream, flush=True)


def run_fit(scene, args, name: str, write) -> int:
    """Fit ``scene`` (``args``: size, tolerance, output), print the report, write the fitted scene through
    ``write(path, bytes)``; the exit status (1 when there is no truth, nothing passes or the file fails)."""
    from ..render import RenderError
    from ..scene import dumps_scene
    from .fit import fit_steps, report_lines
    from .groundtruth import GroundTruthError

    progress = _Progress(scene)
    steps = fit_steps(scene, args.size, args.tolerance)
    try:
        while True:
            try:
                progress(next(steps))
            except StopIteration as end:
                result = end.value
                break
    except (GroundTruthError, RenderError) as e:
        print(f"tutor fit: cannot fit {name}: {e}", file=sys.stderr)
        return 1
    out = sys.stderr if args.output == "-" else sys.stdout
    for line in report_lines(result, name):
        print(line, file=out)
    if not result.passed:
        return 1
    base = None if args.output == "-" else _parent(args.output)
    if not write(args.output, dumps_scene(result.scene, base).encode("utf-8")):
        return 1
    if args.output != "-":
        print(f"{args.output}: the fitted scene ({result.method} shading, "
              f"{result.triangles_after:,} triangles)", file=out)
    return 0


def _parent(path: str) -> str:
    import os

    return os.path.dirname(os.path.abspath(path))
