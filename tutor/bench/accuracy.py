"""Benchmark: what flat, Gouraud and per-pixel shading cost and what they get wrong (prints figures).

    tutor bench accuracy [SCENE ...] [--levels 4,8,...,256] [--frames N] [--size WxH]
                         [--csv OUT.csv] [--png OUT.png] [--no-auto] [--convergence]

For each scene (default: ``shiny-sphere``, a built-in 800 x 600 sphere of
shininess 50 under a directional and a point light) and each tessellation
level (see :mod:`tutor.tessellation`: slices = n, stacks = n / 2) it draws
the scene flat, Gouraud and per pixel, interleaved frame by frame, and
reports:

* **ms**: the median time of ``--frames`` frames (>= 30 by default), each
  timed from ctx.finish() to ctx.finish() around ``Renderer.draw``, as
  ``tutor bench speed`` times them;
* the **error** against the ground truth (:mod:`tutor.bench.groundtruth`:
  the equation per pixel on the exact surfaces), per channel in 0..255 over
  the pixels an object covers in either picture: the mean, the max and the
  share of pixels off by more than 2/255, all pixels and "interior" (the
  pixels within 1 px of the exact silhouette left out).

Then ``auto``, the coarsest model that is good enough: for Gouraud and for
per-pixel shading the fewest slices that meet the threshold
(:func:`tutor.tessellation.choose_tessellation`), measured the same way; auto
takes the faster of the two (:func:`choose_auto`, as
:func:`tutor.tessellation.choose_setting` does in the app), and the report
says whether it lands on the Pareto front: within 10% of the fastest setting
that reaches the same error (share of interior pixels off by more than
2/255).  The shading not chosen is reported too ("auto-alone").

Rows go to the CSV as they are measured (an interrupted sweep keeps them);
the chart (error against ms per frame, log scales, the Pareto front drawn,
auto marked) is a PNG.  :func:`accuracy_rows` returns the same rows for the
app.  A sweep longer than a couple of seconds shows a progress bar on
stderr; Ctrl+C stops it, keeping what was measured.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

DEFAULT_LEVELS = (4, 8, 16, 32, 64, 128, 256)
PARETO_SLACK = 1.10
FIELDS = ("scene", "method", "level", "label", "args", "triangles", "ms", "ms_p10", "ms_p90", "frames",
          "mean", "max", "over2", "mean_interior", "max_interior", "over2_interior", "p999_interior",
          "pixels", "interior_pixels")
METHOD_NAMES = {"flat": "flat", "gouraud": "Gouraud", "per_pixel": "per-pixel"}


def shiny_sphere():
    """The default scene: one sphere, shininess 50, a directional key light and a point fill light."""
    from ..scene import Camera, Light, LookAt, Material, Object, Perspective, Scene, State

    return Scene(
        title="shiny-sphere: one sphere, shininess 50, a directional and a point light",
        size=(800, 600),
        clear_color=(0.0, 0.0, 0.0, 1.0),
        camera=Camera(look_at=LookAt((0.0, 0.0, 4.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
                      perspective=Perspective(45.0, 1.0, 20.0)),
        state=State(lighting=True, depth_test=True),
        lights=(
            Light(id=0, position=(1.0, 1.0, 1.0, 0.0), diffuse=(0.7, 0.7, 0.7, 1.0)),
            Light(id=1, position=(-2.0, -0.5, 2.0, 1.0), diffuse=(0.3, 0.3, 0.4, 1.0),
                  specular=(0.5, 0.5, 0.5, 1.0), linear_attenuation=0.1),
        ),
        objects=(Object(shape="sphere", args=(("radius", 1.2), ("slices", 20), ("stacks", 16)),
                        material=Material(ambient=(0.1, 0.05, 0.05, 1.0), diffuse=(0.8, 0.3, 0.2, 1.0),
                                          specular=(1.0, 1.0, 1.0, 1.0), shininess=50.0)),),
    )


def load(name: str):
    from ..scene import load_scene

    if name == "shiny-sphere":
        return shiny_sphere()
    return load_scene(name)


# --- timing and measuring -----------------------------------------------------------


class Bench:
    """One GL context, one W x H target, the ground truth of each scene cached."""

    def __init__(self, size: tuple[int, int]) -> None:
        from ..render.headless import Offscreen

        self.size = size
        self.off = Offscreen(*size)
        self.ctx = self.off.ctx

    def time_frames(self, scenes: list, frames: int, warmup: int = 3) -> list[list[float]]:
        """ms per frame of each scene, drawn interleaved (frame f draws every scene once, rotating the order)."""
        times = [[] for _ in scenes]
        r, fbo, ctx = self.off.renderer, self.off.fbo, self.ctx
        k = len(scenes)
        for f in range(frames + warmup):
            for j in range(k):
                i = (j + f) % k
                ctx.finish()
                t0 = time.perf_counter()
                r.draw(scenes[i], fbo)
                ctx.finish()
                if f >= warmup:
                    times[i].append((time.perf_counter() - t0) * 1e3)
        return times

    def release(self) -> None:
        self.off.release()


def _row(name, method, level, label, scene, times, err) -> dict:
    from ..tessellation import CURVED, triangle_count

    args = ";".join(
        f"{o.shape}:" + "x".join(str(o.arg(a)) for a in CURVED[o.shape][:2]) for o in scene.objects if o.shape in CURVED
    )
    t = np.asarray(times)
    return {
        "scene": name, "method": method, "level": level, "label": label, "args": args,
        "triangles": triangle_count(scene), "ms": float(np.median(t)), "ms_p10": float(np.percentile(t, 10)),
        "ms_p90": float(np.percentile(t, 90)), "frames": len(times), **err,
    }


def iter_rows(scene, name: str = "scene", levels=DEFAULT_LEVELS, frames: int = 30, size=None, auto: bool = True,
              bench: Bench | None = None, progress=None):
    """Yield one row (a dict with :data:`FIELDS`) per (method, level), then the auto rows.

    ``progress(done, total, what)`` is called before each step.  The app can
    plot the rows as they come (a generator: stop iterating to stop).
    """
    from ..tessellation import METHODS, choose_tessellation, measure, with_level, with_method, CURVED
    from .groundtruth import ground_truth

    size = tuple(size or scene.size)
    own = bench is None
    b = bench or Bench(size)
    curved = [i for i, o in enumerate(scene.objects) if o.shape in CURVED]
    steps = len(levels) + (2 if auto and curved else 0)
    try:
        if progress:
            progress(0, steps, "ground truth")
        truth = ground_truth(scene, size)
        swept = []  # (row, scene): auto is re-timed against these
        for done, level in enumerate(levels):
            if progress:
                progress(done, steps, f"level {level}")
            variants = [with_method(with_level(scene, level), m) for m in METHODS]
            times = b.time_frames(variants, frames)
            for m, s, t in zip(METHODS, variants, times):
                row = _row(name, method=m, level=level, label="", scene=s, times=t, err=measure(b.off, truth, s))
                swept.append((row, s))
                yield row
        if auto and curved:
            # auto is the coarsest model that is good enough: each shading's own
            # fewest slices (choose_tessellation), then the faster of the two that
            # meet the threshold (as tessellation.choose_setting decides).  Both
            # rows come out; the chosen one is labelled "auto", the other
            # "auto-alone" (that shading's own tessellation, not chosen).
            found = []
            for k, method in enumerate(("gouraud", "per_pixel")):
                if progress:
                    progress(len(levels) + k, steps, f"auto {method}")
                objs = list(scene.objects)
                for i in curved:
                    args, _, _ = choose_tessellation(scene, i, size=size, method=method, offscreen=b.off)
                    objs[i] = dataclasses.replace(objs[i], args=args)
                found.append((method, with_method(dataclasses.replace(scene, objects=tuple(objs)), method)))
            times = b.time_frames([s for _, s in found], frames)  # the two interleaved: a fair choice
            autos = []
            for (method, s), t in zip(found, times):
                lvl = s.objects[curved[0]].arg(CURVED[s.objects[curved[0]].shape][0])
                autos.append((_row(name, method, lvl, "auto-alone", s, t, measure(b.off, truth, s)), s))
            chosen = choose_auto([r for r, _ in autos])
            for r, s in autos:
                r["label"] = "auto" if r is chosen else "auto-alone"
                _pair(b, r, s, swept, frames)
                yield r
        if progress:
            progress(steps, steps, "done")
    finally:
        if own:
            b.release()


def accuracy_rows(scene, **kwargs) -> list[dict]:
    """All the rows of :func:`iter_rows` for one scene, as a list (for the app's chart)."""
    return list(iter_rows(scene, **kwargs))


# --- the Pareto front ---------------------------------------------------------------

ERROR_KEY = "over2_interior"
from ..tessellation import AUTO_SHARE  # noqa: E402


def pareto_front(rows: list[dict], key: str = ERROR_KEY) -> list[dict]:
    """The rows no other row beats on both time and error (sorted by time)."""
    front = []
    best = math.inf
    for r in sorted(rows, key=lambda r: (r["ms"], r[key])):
        if r[key] < best:
            front.append(r)
            best = r[key]
    return front


def _pair(bench, auto_row: dict, auto_scene, swept: list, frames: int, rivals: int = 3) -> None:
    """Time an auto setting again, interleaved frame by frame with the fastest
    swept settings that are at least as accurate (``rivals`` of them, by their
    sweep times): the Pareto verdict compares times measured side by side, not
    minutes apart on a noisy machine.  Stores ``auto_row["paired"]``: the
    rivals' rows and the paired medians (auto's first)."""
    reach = sorted((p for p in swept if p[0][ERROR_KEY] <= auto_row[ERROR_KEY]), key=lambda p: p[0]["ms"])[:rivals]
    if not reach:
        return
    times = bench.time_frames([auto_scene] + [s for _, s in reach], frames)
    meds = [float(np.median(t)) for t in times]
    auto_row["paired"] = {"ms": meds[0], "rivals": [(r, m) for (r, _), m in zip(reach, meds[1:])]}


def choose_auto(autos: list[dict]) -> dict:
    """Of each shading's auto row, the one auto picks: the fastest of those that
    meet the threshold (at most AUTO_SHARE of interior pixels off by > 2/255),
    else the fastest of all."""
    meet = [r for r in autos if r[ERROR_KEY] <= AUTO_SHARE] or autos
    return min(meet, key=lambda r: r["ms"])


def pareto_verdict(rows: list[dict], auto_row: dict, key: str = ERROR_KEY) -> tuple[bool, dict, float]:
    """(within 10%?, the fastest row reaching auto's error, auto's ms / that row's ms).

    Where the auto row was re-timed side by side with its rivals (``paired``,
    see :func:`_pair`), those paired times decide; else the rows' own."""
    paired = auto_row.get("paired")
    if paired and key == ERROR_KEY:
        fastest, ms = min(paired["rivals"], key=lambda p: p[1])
        if paired["ms"] <= ms:  # auto itself is the fastest that accurate
            return True, auto_row, 1.0
        ratio = paired["ms"] / ms
        return ratio <= PARETO_SLACK, fastest, ratio
    reach = [r for r in rows if r[key] <= auto_row[key]]
    fastest = min(reach, key=lambda r: r["ms"])
    ratio = auto_row["ms"] / fastest["ms"]
    return ratio <= PARETO_SLACK, fastest, ratio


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
        tag = METHOD_NAMES[r["method"]] + {"auto": "*", "auto-alone": "+"}.get(r["label"], "")
        print(f"{tag:10s} {r['level']:5d} {r['args'][-18:]:>18s} {r['triangles']:7d} {r['ms']:7.2f} | "
              f"{r['mean']:6.2f} {r['max']:4.0f} {100 * r['over2']:6.2f}% | {r['mean_interior']:7.3f} "
              f"{r['max_interior']:6.0f} {100 * r['over2_interior']:6.2f}%", file=out)
    if any(r["label"].startswith("auto") for r in rows):
        print("* auto's choice (shading and slices); + the other shading at its own fewest slices", file=out)


def convergence(scene, size, levels=(16, 32, 64, 128, 256, 512), out=None) -> list[tuple[int, dict]]:
    """Per-pixel shading of finer and finer tessellations against the ray-cast truth (prints it)."""
    from ..tessellation import measure, with_level, with_method
    from ..render.headless import Offscreen
    from .groundtruth import ground_truth

    out = out or sys.stdout
    truth = ground_truth(scene, size)
    off = Offscreen(*size)
    res = []
    try:
        print("convergence: per-pixel shading of level n against the ray-cast ground truth", file=out)
        print(f"{'level':>6s} {'mean':>7s} {'max':>5s} {'>2/255':>8s} {'mean_in':>8s} {'max_in':>7s}", file=out)
        for n in levels:
            e = measure(off, truth, with_method(with_level(scene, n), "per_pixel"))
            res.append((n, e))
            print(f"{n:6d} {e['mean']:7.3f} {e['max']:5.0f} {100 * e['over2']:7.3f}% {e['mean_interior']:8.4f} "
                  f"{e['max_interior']:7.0f}", file=out)
    finally:
        off.release()
    return res


def run(names: list[str], levels, frames: int, size, csv_path: Path, png_path: Path, auto: bool, conv: bool) -> int:
    from ..scene import SceneError

    scenes = []
    for name in names or ["shiny-sphere"]:
        try:
            scenes.append((name, load(name)))
        except SceneError as e:
            print(f"{name}: {e.problems[0]}", file=sys.stderr)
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
            print(f"\n{name}: {scene.title}" if scene.title and not scene.title.startswith(name) else f"\n{scene.title or name}")
            prog = Progress()
            scene_rows = []
            try:
                for row in iter_rows(scene, name, levels, frames, size, auto, bench, prog):
                    sink.write(row)
                    rows.append(row)
                    scene_rows.append(row)
            finally:
                prog.end()
            print_table(scene_rows)
            report_pareto(scene_rows)
            if conv:
                convergence(scene, size)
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
    return 130 if interrupted else 0


def report_pareto(rows: list[dict], out=None) -> list[tuple[dict, bool, dict, float]]:
    out = out or sys.stdout
    plain = [r for r in rows if not r["label"].startswith("auto")]
    verdicts = []
    # the shading auto did not choose first, then auto itself
    for a in sorted((r for r in rows if r["label"].startswith("auto")), key=lambda r: r["label"] == "auto"):
        ok, fastest, ratio = pareto_verdict(plain + [a], a)
        verdicts.append((a, ok, fastest, ratio))
        what = ("auto (the shading and the slices)" if a["label"] == "auto"
                else f"{METHOD_NAMES[a['method']]}'s own fewest slices (not chosen)")
        paired = a.get("paired")
        if paired:
            rivals = ", ".join(f"{METHOD_NAMES[r['method']]} {r['level']} {ms:.2f} ms" for r, ms in paired["rivals"])
            timing = (f"timed side by side with the fastest settings at least as accurate: auto {paired['ms']:.2f} ms, "
                      f"{rivals}")
        else:
            timing = (f"fastest setting at least as accurate: {METHOD_NAMES[fastest['method']]} level "
                      f"{fastest['level']} {fastest['ms']:.2f} ms")
        print(f"{what}: {METHOD_NAMES[a['method']]} ({a['args']}): {a['ms']:.2f} ms, {100 * a[ERROR_KEY]:.2f}% of interior "
              f"pixels off by > 2/255; {timing}: ratio {ratio:.2f} -> "
              f"{'on the Pareto front (within 10%)' if ok else 'NOT within 10%'}", file=out)
    return verdicts


def _levels(text: str) -> tuple[int, ...]:
    try:
        out = tuple(int(x) for x in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a comma-separated list of levels") from None
    if not out or any(not 3 <= n <= 1024 for n in out):
        raise argparse.ArgumentTypeError("levels must be within 3..1024")
    return out


def main(argv: list[str] | None = None) -> int:
    from ..cliargs import Parser, parse_size
    from .speed import TUNABLES

    ap = Parser(prog="tutor bench accuracy", description=__doc__.splitlines()[0])
    ap.add_argument("scenes", nargs="*", metavar="SCENE", help="preset names or files (default: shiny-sphere)")
    ap.add_argument("--levels", type=_levels, default=DEFAULT_LEVELS, help="tessellation levels (slices), e.g. 4,8,16")
    ap.add_argument("--frames", type=int, default=30, help="frames per setting (median; default 30)")
    ap.add_argument("--size", type=parse_size, default=(800, 600), metavar="WxH")
    ap.add_argument("--csv", type=Path, default=Path("accuracy.csv"), metavar="OUT.csv")
    ap.add_argument("--png", type=Path, default=Path("accuracy.png"), metavar="OUT.png")
    ap.add_argument("--no-auto", action="store_true", help="skip auto")
    ap.add_argument("--convergence", action="store_true", help="also print per-pixel shading's convergence to the truth")
    ap.add_argument("--no-tunables", action="store_true", help="do not re-run with GLIBC_TUNABLES set")
    args = ap.parse_args(argv)
    if args.frames < 1:
        ap.error("--frames must be at least 1")
    if not args.no_tunables and not os.environ.get("GLIBC_TUNABLES"):
        env = {**os.environ, "GLIBC_TUNABLES": TUNABLES}
        cmd = [sys.executable, "-m", "tutor.bench.accuracy", *(argv if argv is not None else sys.argv[1:])]
        child = subprocess.Popen(cmd, env=env)
        while True:  # Ctrl+C reaches the child too: let it write what it has, then return its status
            try:
                return child.wait()
            except KeyboardInterrupt:
                continue
    try:
        return run(args.scenes, args.levels, args.frames, args.size, args.csv, args.png, not args.no_auto, args.convergence)
    except OSError as e:
        print(f"tutor bench accuracy: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    raise SystemExit(main())
