"""`tutor bench speed` (or the window's drag) of two commits side by side, in one run: before and after a change.

    .venv/bin/python scripts/bench_before_after.py BASE [--rounds 3] [-- BENCH-SPEED-ARGS...]
    .venv/bin/python scripts/bench_before_after.py BASE --window [--frames 150] [--rounds 3] [-- SCENE...]

Checks BASE out into a temporary git worktree, then runs ``python -m tutor bench
speed ARGS`` alternately from that worktree and from this one, ``--rounds``
times each (so both see the same machine state), and prints each scene's median
"ours" ms and ours/fixed of both, with the ratio after/before.  Milliseconds do
not carry between machines; the ratio in one run does.

With ``--window`` it runs ``python -m tutor --frames N SCENE`` instead (the real
window replaying its scripted drag; needs a display, e.g. Xvfb) and prints each
scene's median drag p50 before and after.
"""

from __future__ import annotations

import argparse
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ROW = re.compile(r"^(\S+)\s+(\d+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)")


def run_bench(tree: Path, args: list[str]) -> dict[str, tuple[float, float]]:
    """{scene: (ours ms, ours/fixed)} of one `tutor bench speed` run from ``tree``."""
    r = subprocess.run([sys.executable, "-m", "tutor", "bench", "speed", *args], cwd=tree,
                       capture_output=True, text=True, timeout=1800)
    if r.returncode != 0:
        raise SystemExit(f"bench speed failed in {tree}:\n{r.stderr}")
    out = {}
    for line in r.stdout.splitlines():
        m = ROW.match(line)
        if m:
            out[m.group(1)] = (float(m.group(3)), float(m.group(6)))
    return out


DRAG = re.compile(r"^(\S+): \d+ frames at .* p50 ([\d.]+) ms")


def run_window(tree: Path, scenes: list[str], frames: int) -> dict[str, tuple[float, float]]:
    """{scene: (drag p50 ms, nan)} of one `tutor --frames N SCENE` run per scene from ``tree``."""
    out = {}
    for scene in scenes:
        r = subprocess.run([sys.executable, "-m", "tutor", "--frames", str(frames), scene], cwd=tree,
                           capture_output=True, text=True, timeout=1800)
        m = next((DRAG.match(line) for line in r.stdout.splitlines() if DRAG.match(line)), None)
        if r.returncode != 0 or m is None:
            raise SystemExit(f"tutor --frames failed in {tree} on {scene}:\n{r.stderr or r.stdout}")
        out[scene] = (float(m.group(2)), float("nan"))
    return out


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    bench_args = argv[argv.index("--") + 1:] if "--" in argv else []
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("base", help="the commit to compare with (e.g. a hash, or main~3)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--window", action="store_true", help="time the window's drag (tutor --frames N SCENE) instead")
    ap.add_argument("--frames", type=int, default=150, help="with --window: drag frames a run")
    opts = ap.parse_args(argv[: argv.index("--")] if "--" in argv else argv)
    if opts.window:
        scenes = bench_args or ["light", "lightmaterial", "lightposition", "hw5", "teapots"]

        def bench(tree):
            return run_window(tree, scenes, opts.frames)
    else:
        def bench(tree):
            return run_bench(tree, bench_args)
    with tempfile.TemporaryDirectory(prefix="tutor-bench-base-") as tmp:
        base_tree = Path(tmp) / "base"
        subprocess.run(["git", "worktree", "add", "-q", "--detach", str(base_tree), opts.base], cwd=ROOT, check=True)
        try:
            runs: dict[str, list[dict]] = {"before": [], "after": []}
            for k in range(opts.rounds):
                print(f"round {k + 1}/{opts.rounds} ...", file=sys.stderr, flush=True)
                runs["before"].append(bench(base_tree))
                runs["after"].append(bench(ROOT))
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(base_tree)], cwd=ROOT, check=False)
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    what = f"tutor --frames {opts.frames} (drag p50)" if opts.window else f"tutor bench speed {' '.join(bench_args)}"
    print(f"{what}: before = {opts.base}, after = {head} (working tree); medians of {opts.rounds} alternating runs")
    fixed = "" if opts.window else f" {'before /fixed':>14s} {'after /fixed':>13s}"
    print(f"{'scene':20s} {'before ms':>10s} {'after ms':>10s} {'after/before':>13s}{fixed}")
    for scene in runs["before"][0]:
        b = [r[scene] for r in runs["before"] if scene in r]
        a = [r[scene] for r in runs["after"] if scene in r]
        if not a:
            continue
        bms, ams = statistics.median(x[0] for x in b), statistics.median(x[0] for x in a)
        bfx, afx = statistics.median(x[1] for x in b), statistics.median(x[1] for x in a)
        fixed = "" if opts.window else f" {bfx:14.2f} {afx:13.2f}"
        print(f"{scene:20s} {bms:10.2f} {ams:10.2f} {ams / bms:13.2f}{fixed}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
