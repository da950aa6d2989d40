"""What a C program's triangle lists cost, command by command, at a few vertex counts (not a test: prints a table).

``python -m tutor.bench.vertices [--counts 30000,100000,300000] [--window]`` writes a GLUT program that draws
an n x m grid on a sphere, one ``glBegin(GL_QUAD_STRIP)`` a row (``glNormal3f`` and ``glVertex3f``
computed with ``sin``/``cos`` in a function called each vertex, as course homework draws spheres and
terrains; the tutor keeps 6 triangle-list vertices a quad), and for each
count runs ``tutor import-c``, then ``check``, ``render`` and ``export-c`` of the imported scene (and,
with ``--window``, ``open --frames``), each in a child process, printing seconds and peak resident
memory (``os.wait4``; POSIX only).

The children run with the scene's vertex limit, the file-size limit and the interpreter's step limit
raised far enough for the largest count, so that the table shows what each count costs, not where
today's limits refuse it.  The limits in force are printed on the first line.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: Runs ``tutor.cli.main(argv[1:])`` with the limits raised for the measurement (argv[0]: the vertex count).
CHILD = """
import sys
n = int(sys.argv[1])
from tutor.scene import io
from tutor.cimport import gl, interp, rect, sourcefile
for m in (io, gl, rect):
    m.MAX_TRIANGLE_VERTICES = max(m.MAX_TRIANGLE_VERTICES, n)
io.MAX_FILE_BYTES = max(io.MAX_FILE_BYTES, 200 * n)
sourcefile.MAX_SOURCE_BYTES = max(sourcefile.MAX_SOURCE_BYTES, 200 * n)
interp.MAX_STEPS = max(interp.MAX_STEPS, 60 * n)
from tutor.cli import main
raise SystemExit(main(sys.argv[2:]))
"""

PROGRAM = """#include <GL/glut.h>
#include <math.h>
#define N {n}
#define M {m}
static void vertex(float th, float ph)
{{
    float x = sinf(th) * cosf(ph), y = sinf(th) * sinf(ph), z = cosf(th);
    glNormal3f(x, y, z);
    glVertex3f(x, y, z);
}}
static void display(void)
{{
    int i, j;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < N; i++) {{
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= M; j++) {{
            vertex(3.14159265f * i / N, 6.2831853f * j / M);
            vertex(3.14159265f * (i + 1) / N, 6.2831853f * j / M);
        }}
        glEnd();
    }}
    glutSwapBuffers();
}}
int main(int argc, char **argv)
{{
    GLfloat pos[] = {{1, 1, 1, 0}};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutCreateWindow("grid");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}}
"""


def program(vertices: int) -> str:
    """A program drawing a grid of about ``vertices`` triangle vertices (6 a cell)."""
    cells = max(1, vertices // 6)
    n = max(1, int(math.sqrt(cells)))
    return PROGRAM.format(n=n, m=max(1, cells // n))


def grid_vertices(vertices: int) -> int:
    cells = max(1, vertices // 6)
    n = max(1, int(math.sqrt(cells)))
    return 6 * n * max(1, cells // n)


def _run(n: int, argv: list[str], env=None) -> tuple[int, float, float | None, str]:
    """(exit status, seconds, peak resident MiB or None, last line of stderr)."""
    start = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-c", CHILD, str(n), *argv], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, env=env)
    if hasattr(os, "wait4"):
        err = proc.stderr.read()
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        peak = usage.ru_maxrss / 1024  # KiB on Linux
    else:
        err = proc.communicate()[1]
        peak = None
    lines = err.decode("utf-8", "replace").strip().splitlines()
    return proc.returncode, time.perf_counter() - start, peak, (lines[-1][:90] if lines else "")


def main(argv: list[str] | None = None) -> int:
    from ..cliargs import Parser

    ap = Parser(prog="python -m tutor.bench.vertices", description=__doc__.split("\n\n")[0])
    ap.add_argument("--counts", default="30000,100000,300000", help="vertex counts, comma-separated")
    ap.add_argument("--window", action="store_true", help="also time `open --frames 30` (needs a display)")
    ap.add_argument("--keep", metavar="DIR", help="write the files here and keep them")
    args = ap.parse_args(argv)
    from ..cimport import interp
    from ..scene import io
    from ..scene.numtext import NumberTextError, parse_int
    try:
        counts = [parse_int(c.strip(), 3, 10_000_000) for c in args.counts.split(",") if c.strip()]
    except NumberTextError as e:
        ap.error(f"--counts: {e}")
    folder = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="tutor-vertices-"))
    folder.mkdir(parents=True, exist_ok=True)
    print(f"limits in force: {io.MAX_TRIANGLE_VERTICES:,} triangle-list vertices, {io.MAX_FILE_BYTES:,} "
          f"bytes a scene file, {interp.MAX_STEPS:,} interpreter steps (raised in the children below)")
    print(f"{'vertices':>9s} {'command':14s} {'exit':>4s} {'seconds':>8s} {'peak MiB':>9s} {'bytes':>11s}  note")
    try:
        for want in counts:
            n = grid_vertices(want)
            src = folder / f"grid{n}.c"
            src.write_text(program(want), encoding="utf-8")
            scene = folder / f"grid{n}.toml"
            runs = [("import-c", ["import-c", str(src), "-o", str(scene)], src),
                    ("check", ["check", str(scene)], scene),
                    ("render", ["render", str(scene), "-o", str(folder / f"grid{n}.png")], scene),
                    ("export-c", ["export-c", str(scene), "-o", str(folder / f"grid{n}-out.c")], scene)]
            if args.window:
                runs.append(("open --frames", ["open", str(scene), "--frames", "30"], scene))
            for name, cmd, sized in runs:
                rc, secs, peak, note = _run(n, cmd)
                size = sized.stat().st_size if sized.exists() else 0
                peak_s = "n/a" if peak is None else f"{peak:.0f}"
                print(f"{n:9,d} {name:14s} {rc:4d} {secs:8.2f} {peak_s:>9s} {size:11,d}  {note if rc else ''}",
                      flush=True)
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
