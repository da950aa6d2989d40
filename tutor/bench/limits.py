"""The largest files the tutor accepts, and what they cost (not a test: prints a table).

``tutor bench limits [--keep DIR]`` writes the worst files the limits of
``tutor.scene`` allow, runs ``tutor check``, ``render`` (both views) and ``export-c`` on
each in a child process, and prints each run's seconds and peak memory
(resident set, from ``os.wait4``; POSIX only), then whether gcc builds the
exported programs without a warning under ``-Wall -Wextra``:

- ``soup``: triangle lists at the vertex limit, with normals and colors,
  no two numbers alike, triangles as large as the view, padded with comments
  to the file-size limit;
- ``budget``: spheres at the scene-wide triangle budget, in the largest picture (4096 x 4096);
- ``objects``: the most objects a file may hold (cubes);
- ``materials``: the most materials, each used, and the most transform steps;
- ``parse``: a file at the size limit of the slowest TOML to read (a list of
  zeros), which ``check`` refuses.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from tutor.scene import budget, io


def _soup() -> str:
    n = io.MAX_TRIANGLE_VERTICES
    rng = np.random.default_rng(13)
    verts = rng.uniform(-1.5, 1.5, (n, 3)).round(3)
    normals = rng.uniform(-1, 1, (n, 3)).round(3)
    colors = rng.uniform(0, 1, (n, 4)).round(3)

    def rows(a: np.ndarray) -> str:
        return ",".join("[" + ",".join(repr(float(x)) for x in row) + "]" for row in a)

    text = (
        'format = 1\n[[lights]]\nid = 0\nposition = [1, 1, 1, 0]\n[[objects]]\nshape = "triangles"\n'
        f"vertices = [{rows(verts)}]\nnormals = [{rows(normals)}]\ncolors = [{rows(colors)}]\n"
    )
    return _pad(text)


def _pad(text: str) -> str:
    line = "#" + "x" * 98 + "\n"
    room = io.MAX_FILE_BYTES - len(text.encode())
    return text + line * (room // len(line))


def _budget() -> str:
    per = 1000  # 2 x 1000 x 1000 triangles a sphere
    count = budget.MAX_SCENE_TRIANGLES // (2 * per * per)
    spheres = "".join(
        f'[[objects]]\nshape = "sphere"\nslices = {per}\nstacks = {per}\ntransform = [{{ translate = [{k}, 0, 0] }}]\n'
        for k in range(count)
    )
    return "format = 1\nsize = [4096, 4096]\n[[lights]]\nid = 0\nposition = [1, 1, 1, 0]\n" + spheres


def _objects() -> str:
    cube = '[[objects]]\nshape = "cube"\nsize = 0.01\n'
    return "format = 1\n[[lights]]\nid = 0\nposition = [1, 1, 1, 0]\n" + cube * io.MAX_OBJECTS


def _materials() -> str:
    """The most materials, each of them used by one of the most objects, with the most transform steps."""
    steps = io.MAX_TRANSFORM_STEPS // io.MAX_OBJECTS
    transform = ", ".join(f"{{ rotate = [{k}, 0.6, 0.8, 0] }}" for k in range(steps))
    mats = "".join(f"[materials.m{i}]\ndiffuse = [{i / io.MAX_MATERIALS}, 0.5, 0.5, 1]\n" for i in range(io.MAX_MATERIALS))
    objs = "".join(
        f'[[objects]]\nshape = "cube"\nsize = 0.01\nmaterial = "m{i % io.MAX_MATERIALS}"\ntransform = [{transform}]\n'
        for i in range(io.MAX_OBJECTS)
    )
    return "format = 1\n[[lights]]\nid = 0\nposition = [1, 1, 1, 0]\n" + mats + objs


def _parse() -> str:
    head = "x = ["
    return head + "0," * ((io.MAX_FILE_BYTES - len(head) - 2) // 2) + "0]"


FILES = {"soup": _soup, "budget": _budget, "objects": _objects, "materials": _materials, "parse": _parse}


def _run(argv: list[str]) -> tuple[int, float, float | None, float | None]:
    """(exit status, seconds, CPU seconds, peak resident MiB) of ``python -m tutor ARGV`` (None: unknown)."""
    start = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "tutor", *argv], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if hasattr(os, "wait4"):
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        peak, cpu = usage.ru_maxrss / 1024, usage.ru_utime + usage.ru_stime  # ru_maxrss: KiB on Linux
    else:
        proc.wait()
        peak = cpu = None
    return proc.returncode, time.perf_counter() - start, cpu, peak


def _gcc(c_file: Path) -> str:
    gcc = shutil.which("gcc")
    if gcc is None:
        return "gcc not found"
    r = subprocess.run([gcc, "-Wall", "-Wextra", "-std=c99", "-c", "-o", os.devnull, str(c_file)], capture_output=True, text=True)
    if r.returncode != 0:
        return "FAILS: " + " ".join(r.stderr.split())[:200]
    return "clean" if not r.stderr.strip() else "warnings: " + " ".join(r.stderr.split())[:200]


def main(argv: list[str] | None = None) -> int:
    from ..cliargs import Parser

    ap = Parser(prog="tutor bench limits", description=__doc__.split("\n\n")[0])
    ap.add_argument("--keep", metavar="DIR", help="write the files here and keep them")
    args = ap.parse_args(argv)
    folder = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="tutor-limits-"))
    folder.mkdir(parents=True, exist_ok=True)
    print(f"limits: file {io.MAX_FILE_BYTES:,} bytes, {io.MAX_OBJECTS:,} objects, {io.MAX_MATERIALS:,} materials, "
          f"{io.MAX_TRANSFORM_STEPS:,} transform steps, {io.MAX_TRIANGLE_VERTICES:,} listed vertices, "
          f"{budget.MAX_SCENE_TRIANGLES:,} triangles a scene")
    print(f"{'file':9s} {'bytes':>10s} {'command':12s} {'exit':>4s} {'seconds':>8s} {'CPU s':>6s} {'peak MiB':>9s}")
    try:
        for name, make in FILES.items():
            path = folder / f"{name}.toml"
            path.write_text(make(), encoding="utf-8")
            commands = [("check", [str(path)])]
            if name != "parse":
                commands += [("render", [str(path), "-o", str(folder / f"{name}.png")]),
                             ("render", [str(path), "--view", "world", "-o", str(folder / f"{name}-world.png")]),
                             ("export-c", [str(path), "-o", str(folder / f"{name}.c")])]
            for command, rest in commands:
                rc, secs, cpu, peak = _run([command, *rest])
                command += " world" if "world" in rest else ""
                cpu_s = "n/a" if cpu is None else f"{cpu:.2f}"
                peak_s = "n/a" if peak is None else f"{peak:.0f}"
                print(f"{name:9s} {path.stat().st_size:10,d} {command:12s} {rc:4d} {secs:8.2f} {cpu_s:>6s} {peak_s:>9s}", flush=True)
        for name in ("soup", "budget", "objects", "materials"):
            print(f"gcc -Wall -Wextra {name}.c: {_gcc(folder / f'{name}.c')}")
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
