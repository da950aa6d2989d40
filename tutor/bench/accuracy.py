"""Benchmark: what flat, smooth (Gouraud) and per-pixel shading cost and what they get wrong (prints figures).

    tutor bench accuracy [SCENE ...] [--all-presets] [--levels 4,8,...,256] [--frames N] [--size WxH]
                         [--csv OUT.csv] [--png OUT.png] [--no-auto] [--convergence]
                         [--truth-convergence] [--fit]

For each scene (default: ``shiny-sphere``, a built-in 800 x 600 sphere of
shininess 50 under a directional and a point light) and each tessellation
level (see :mod:`tutor.accuracy.tessellation`: slices = n, stacks = n / 2) it draws
the scene flat, smooth (Gouraud) and per pixel, interleaved frame by frame, and
reports:

* **ms**: the median time of ``--frames`` frames (>= 30 by default), each
  timed from ctx.finish() to ctx.finish() around ``Renderer.draw``, as
  ``tutor bench speed`` times them;
* the **error** against the ground truth (:mod:`tutor.accuracy.groundtruth`:
  the equation per pixel on the exact surfaces), per channel in 0..255 over
  the pixels an object covers in either picture: the mean, the max and the
  share of pixels off by more than 2/255, all pixels and "interior" (the
  pixels within 1 px of the exact silhouette left out).

Then ``auto``, the coarsest model that is good enough: for Gouraud and for
per-pixel shading the fewest slices that meet the threshold
(:func:`tutor.accuracy.tessellation.choose_tessellation`), measured the same way; auto
takes the faster of the two (:func:`tutor.accuracy.sweep.choose_auto`, as
:func:`tutor.accuracy.tessellation.choose_setting` does in the app), and the report
says whether it lands on the Pareto front: within 10% of the fastest setting
that reaches the same error (share of interior pixels off by more than
2/255).  The shading not chosen is reported too ("auto-alone").

Rows go to the CSV as they are measured (an interrupted sweep keeps them);
the chart (error against ms per frame, log scales, the Pareto front drawn,
auto marked) is a PNG.  The measuring is :mod:`tutor.accuracy.sweep`, which
the app uses too.  A sweep longer than a couple of seconds shows a progress bar on
stderr; Ctrl+C stops it, keeping what was measured.

``--all-presets`` measures every shipped preset (presets/scenes: hw5, the
teapots and the OBJ model included; every shape has a ground truth).  A scene
with no curved GLUT solid (only teapots, OBJ models, cubes...) has nothing a
level changes, so it is measured at the first level only.
``--fit`` adds, per scene, the row of ``tutor fit``'s choice
(:mod:`tutor.accuracy.fit`: each curved solid's fewest slices and the cheaper
shading that keep the whole scene within 2/255 of its truth on 98% of its
pixels), labelled ``fit`` and drawn as a diamond on the chart.
``--truth-convergence`` prints, for a scene with a teapot, how much its truth
changes as the seed grid of its patches doubles
(:func:`tutor.accuracy.teapot_truth.convergence`).

A scene the ground truth cannot draw (:func:`tutor.accuracy.groundtruth.cannot_trace`,
the check the app's tab makes too; a triangle list over its limit) is one line on
stderr, and so is a scene that fails while it is measured; the other scenes go on,
and the exit status is 1.
"""

from __future__ import annotations

import argparse
import csv
import os
import subprocess
import sys
import time
from pathlib import Path

from ..accuracy.sweep import DEFAULT_LEVELS, ERROR_KEY, FIELDS, Bench, iter_rows, pareto_verdict


def shiny_sphere():
    """The default scene: one sphere, shininess 50, a directional key light and a point fill light
    (presets/bench/shiny-sphere.toml)."""
    from ..scene import load_scene, presets

    return load_scene(presets.bench_scene_path("shiny-sphere"))


def load(name: str):
    from ..scene import load_scene

    if name == "shiny-sphere":
        return shiny_sphere()
    return load_scene(name)


# --- output -------------------------------------------------------------------------


class CsvSink:
    """Append rows to a CSV as they come, flushed each time (an interrupted run keeps them)."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self.f = open(self.path, "w", newline="")
        self.w = csv.DictWriter(self.f, fieldnames=FIELDS, extrasaction="ignore")
        self.w.writeheader()
        self.f.flush()

    def write(self, row: dict) -> None:
        self.w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in row.items()})
        self.f.flush()

    def close(self) -> None:
        self.f.close()


class Progress:
    """``\\r[#####.....] 12/40 what`` on stderr, shown once a run has taken longer than ``after`` seconds."""

    def __init__(self, stream=None, after: float = 1.5, width: int = 30) -> None:
        self.stream = stream or sys.stderr
        self.after, self.width = after, width
        self.t0 = time.perf_counter()
        self.shown = False
        self.finished = False

    def __call__(self, done: int, total: int, what: str = "") -> None:
        if not self.shown and time.perf_counter() - self.t0 < self.after and done < total:
            return
        self.shown = True
        self.finished = done >= total
        fill = int(round(self.width * done / max(total, 1)))
        self.stream.write(f"\r[{'#' * fill}{'.' * (self.width - fill)}] {done}/{total} {what:<18s}")
        if done >= total:
            self.stream.write("\n")
        self.stream.flush()

    def end(self) -> None:  # after an interruption: end the bar's line
        if self.shown and not self.finished:
            self.stream.write("\n")
            self.stream.flush()


def print_table(rows: list[dict], out=None) -> None:
    out = out or sys.stdout
    print(f"{'method':10s} {'level':>5s} {'tessellation':>18s} {'tris':>7s} {'ms':>7s} | "
          f"{'mean':>6s} {'max':>4s} {'>2/255':>7s} | {'mean_in':>7s} {'max_in':>6s} {'>2_in':>7s}", file=out)
    for r in rows:
        tag = r["method"] + {"auto": "*", "auto-alone": "+"}.get(r["label"], "")
        print(f"{tag:10s} {r['level']:5d} {r['args'][-18:]:>18s} {r['triangles']:7d} {r['ms']:7.2f} | "
              f"{r['mean']:6.2f} {r['max']:4.0f} {100 * r['over2']:6.2f}% | {r['mean_interior']:7.3f} "
              f"{r['max_interior']:6.0f} {100 * r['over2_interior']:6.2f}%", file=out)
    if any(r["label"].startswith("auto") for r in rows):
        print("* auto's choice (shading and slices); + the other shading at its own fewest slices", file=out)


def convergence(scene, size, levels=(16, 32, 64, 128, 256, 512), out=None) -> list[tuple[int, dict]]:
    """Per-pixel shading of finer and finer tessellations against the ray-cast truth (prints it)."""
    from ..accuracy.tessellation import measure, with_level, with_shading
    from ..render.headless import Offscreen
    from ..accuracy.groundtruth import ground_truth

    out = out or sys.stdout
    truth = ground_truth(scene, size)
    off = Offscreen(*size)
    res = []
    try:
        print("convergence: per-pixel shading of level n against the ray-cast ground truth", file=out)
        print(f"{'level':>6s} {'mean':>7s} {'max':>5s} {'>2/255':>8s} {'mean_in':>8s} {'max_in':>7s}", file=out)
        for n in levels:
            e = measure(off, truth, with_shading(with_level(scene, n), "per-pixel"))
            res.append((n, e))
            print(f"{n:6d} {e['mean']:7.3f} {e['max']:5.0f} {100 * e['over2']:7.3f}% {e['mean_interior']:8.4f} "
                  f"{e['max_interior']:7.0f}", file=out)
    finally:
        off.release()
    return res


def levels_for(scene, levels):
    """The levels worth sweeping: all, or the first only for a scene with no curved GLUT solid."""
    from ..accuracy.tessellation import CURVED

    return levels if any(o.shape in CURVED for o in scene.objects) else levels[:1]


def truth_convergence(scene, size, out=None) -> list[dict]:
    """How the truth of a scene with a teapot changes as its seed grid doubles (prints it)."""
    from ..accuracy.teapot_truth import convergence

    out = out or sys.stdout
    rows = convergence(scene, size)
    print("truth convergence: the teapot's seed grid N -> 2N - 1, pixels whose truth changes (inside the outline)",
          file=out)
    print(f"{'grid':>9s} {'changed':>8s} {'> 2/255':>8s} {'max':>4s} {'inside':>7s} {'max in':>7s}", file=out)
    for r in rows:
        print(f"{r['from']:>3d} -> {r['to']:<3d} {r['changed']:8d} {r['over2']:8d} {r['max']:4d} "
              f"{r['interior_changed']:7d} {r['interior_max']:7d}", file=out)
    return rows


def _sweep_scene(name, scene, levels, frames, size, auto, conv, bench, sink, rows: list, truth_conv=False,
                 fit=False) -> None:
    """One scene: its rows (to the CSV and ``rows`` as they are measured), its table and verdicts."""
    print(f"\n{name}: {scene.title}" if scene.title and not scene.title.startswith(name) else f"\n{scene.title or name}")
    levels = levels_for(scene, levels)
    prog = Progress()
    scene_rows = []
    try:
        for row in iter_rows(scene, name, levels, frames, size, auto, bench, prog):
            sink.write(row)
            rows.append(row)
            scene_rows.append(row)
        if fit:  # tutor fit's choice, one more row: the chart marks it (tutor/bench/accuracy_fit.py)
            from .accuracy_fit import fit_rows

            for row in fit_rows(scene, name, size, frames, bench):
                sink.write(row)
                rows.append(row)
                scene_rows.append(row)
    finally:
        prog.end()
    print_table(scene_rows)
    report_pareto(scene_rows)
    if conv:
        convergence(scene, size)
    if truth_conv and any(o.shape == "teapot" for o in scene.objects):
        truth_convergence(scene, size)


def run(names: list[str], levels, frames: int, size, csv_path: Path, png_path: Path, auto: bool, conv: bool,
        truth_conv: bool = False, fit: bool = False) -> int:
    """Measure each scene (see the module).  A scene the ray-cast ground truth cannot draw
    (:func:`tutor.accuracy.groundtruth.cannot_trace`) or that fails while measured is one line on
    stderr and the others go on.  0; 1 if a scene was skipped or failed; 130 if interrupted."""
    from ..accuracy.groundtruth import cannot_trace
    from ..scene import SceneError

    scenes, skipped = [], 0
    for name in names or ["shiny-sphere"]:
        try:
            scene = load(name)
        except SceneError as e:
            print(f"{name}: {e.problems[0]}", file=sys.stderr)
            return 1
        why = cannot_trace(scene)
        if why:
            print(f"tutor bench accuracy: {name}: {why}", file=sys.stderr)
            skipped += 1
        else:
            scenes.append((name, scene))
    if not scenes:
        return 1
    sink = CsvSink(csv_path)
    bench = Bench(size)
    rows: list[dict] = []
    interrupted = False
    w, h = size
    print(f"tutor bench accuracy: {w} x {h}, {frames} frames per setting (median ms), error vs the ray-cast "
          f"ground truth in 1/255; interior = without the pixels within 1 px of the exact silhouette")
    print(f"GL: {bench.ctx.info['GL_RENDERER']}; GLIBC_TUNABLES {'set' if os.environ.get('GLIBC_TUNABLES') else 'not set'}")
    try:
        for name, scene in scenes:
            try:
                _sweep_scene(name, scene, levels, frames, size, auto, conv, bench, sink, rows, truth_conv, fit)
            except Exception as e:  # a triangle list too big to trace, a GL error: this scene stops, the others go on
                print(f"tutor bench accuracy: {name}: {str(e) or type(e).__name__}", file=sys.stderr)
                skipped += 1
    except KeyboardInterrupt:
        interrupted = True
        print(f"\ninterrupted: {len(rows)} rows kept in {csv_path}", file=sys.stderr)
    finally:
        sink.close()
        bench.release()
    if rows:
        from .accuracy_chart import save_chart

        save_chart(rows, png_path)
        print(f"\nwrote {csv_path} ({len(rows)} rows) and {png_path}")
    return 130 if interrupted else 1 if skipped else 0


def report_pareto(rows: list[dict], out=None) -> list[tuple[dict, bool, dict, float]]:
    out = out or sys.stdout
    plain = [r for r in rows if not r["label"].startswith("auto")]
    verdicts = []
    # the shading auto did not choose first, then auto itself
    for a in sorted((r for r in rows if r["label"].startswith("auto")), key=lambda r: r["label"] == "auto"):
        ok, fastest, ratio = pareto_verdict(plain + [a], a)
        verdicts.append((a, ok, fastest, ratio))
        what = ("auto (the shading and the slices)" if a["label"] == "auto"
                else f"{a['method']}'s own fewest slices (not chosen)")
        paired = a.get("paired")
        if paired:
            rivals = ", ".join(f"{r['method']} {r['level']} {ms:.2f} ms" for r, ms in paired["rivals"])
            timing = (f"timed side by side with the fastest settings at least as accurate: auto {paired['ms']:.2f} ms, "
                      f"{rivals}")
        else:
            timing = (f"fastest setting at least as accurate: {fastest['method']} level "
                      f"{fastest['level']} {fastest['ms']:.2f} ms")
        print(f"{what}: {a['method']} ({a['args']}): {a['ms']:.2f} ms, {100 * a[ERROR_KEY]:.2f}% of interior "
              f"pixels off by > 2/255; {timing}: ratio {ratio:.2f} -> "
              f"{'on the Pareto front (within 10%)' if ok else 'NOT within 10%'}", file=out)
    return verdicts


def _levels(text: str) -> tuple[int, ...]:
    from ..scene.numtext import NumberTextError, parse_int, shown

    parts = text.split(",")
    if len(parts) > 64:
        raise argparse.ArgumentTypeError(f"{len(parts):,} levels; at most 64")
    try:
        return tuple(parse_int(x, 3, 1024) for x in parts)
    except NumberTextError as e:
        raise argparse.ArgumentTypeError(f"{shown(text)} is not a comma-separated list of levels within 3..1024 ({e})") from None


def main(argv: list[str] | None = None) -> int:
    from ..cliargs import Parser, int_arg, parse_size
    from .speed import TUNABLES

    ap = Parser(prog="tutor bench accuracy", description=__doc__.splitlines()[0])
    ap.add_argument("scenes", nargs="*", metavar="SCENE", help="preset names or files (default: shiny-sphere)")
    ap.add_argument("--levels", type=_levels, default=DEFAULT_LEVELS, help="tessellation levels (slices), e.g. 4,8,16")
    ap.add_argument("--frames", type=int_arg(1, 10_000), default=30, help="frames per setting (median; 1..10,000; default 30)")
    ap.add_argument("--size", type=parse_size, default=(800, 600), metavar="WxH")
    ap.add_argument("--csv", type=Path, default=Path("accuracy.csv"), metavar="OUT.csv")
    ap.add_argument("--png", type=Path, default=Path("accuracy.png"), metavar="OUT.png")
    ap.add_argument("--no-auto", action="store_true", help="skip auto")
    ap.add_argument("--convergence", action="store_true", help="also print per-pixel shading's convergence to the truth")
    ap.add_argument("--no-tunables", action="store_true", help="do not re-run with GLIBC_TUNABLES set")
    ap.add_argument("--all-presets", action="store_true", help="also every shipped preset (hw5, teapots, OBJ models)")
    ap.add_argument("--truth-convergence", action="store_true",
                    help="also print how a teapot's truth changes as its seed grid doubles")
    ap.add_argument("--fit", action="store_true",
                    help="also tutor fit's choice for the whole scene, one row labelled fit (a diamond on the chart)")
    args = ap.parse_args(argv)
    if args.all_presets:
        from ..scene import presets

        args.scenes = list(args.scenes) + presets.scene_names()
    if not args.no_tunables and not os.environ.get("GLIBC_TUNABLES"):
        env = {**os.environ, "GLIBC_TUNABLES": TUNABLES}
        cmd = [sys.executable, "-m", "tutor.bench.accuracy", *(argv if argv is not None else sys.argv[1:])]
        child = subprocess.Popen(cmd, env=env)
        while True:  # Ctrl+C reaches the child too: let it write what it has, then return its status
            try:
                return child.wait()
            except KeyboardInterrupt:
                continue
    from ..render import RenderError

    try:
        return run(args.scenes, args.levels, args.frames, args.size, args.csv, args.png, not args.no_auto, args.convergence,
                   args.truth_convergence, args.fit)
    except (OSError, RenderError) as e:  # the CSV cannot be written, no GL context
        print(f"tutor bench accuracy: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    raise SystemExit(main())
