"""How long ``tutor import-c`` takes on a program of about 300 lines, beside ``gcc -fsyntax-only`` on it.

``tutor bench import [PROGRAM.c] [--repeat N]`` runs, interleaved (so that the
machine's noise falls on all alike), N times each:

- ``import_c(PROGRAM)`` in this process (preprocess, parse, evaluate, build the scene),
- ``tutor import-c PROGRAM`` as a user runs it (a new Python process: start-up included),
- ``gcc -fsyntax-only PROGRAM`` (gcc's preprocessor and parser with the system's GL headers),

and prints each one's median and the ratios to gcc's.  The default program is
``tests/c_corpus/redbook_material.c`` of a source checkout (306 lines: the red
book's material.c, twelve lit spheres, as Mesa keeps it), the size issue 22 names.
Issue 22's goal is an import of at most 1 s median on the project's machine; the
line printed last says whether this run met it.  A figure, not a test.
"""

from __future__ import annotations

import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: issue 22's goal for the median import of a 300-line program (seconds)
GOAL_S = 1.0
DEFAULT_PROGRAM = Path(__file__).resolve().parents[2] / "tests" / "c_corpus" / "redbook_material.c"


def _time_import(path: Path) -> float:
    from ..cimport import import_c

    start = time.perf_counter()
    import_c(path, shown=path.name)
    return time.perf_counter() - start


def _time_process(cmd: list[str], cwd: Path) -> float:
    start = time.perf_counter()
    here = str(Path(__file__).resolve().parents[2])  # the child runs this tutor, not another one installed
    env = {**os.environ, "LC_ALL": "C", "PYTHONPATH": os.pathsep.join([here, os.environ.get("PYTHONPATH", "")])}
    done = subprocess.run(cmd, cwd=cwd, capture_output=True, timeout=120, stdin=subprocess.DEVNULL, env=env)
    took = time.perf_counter() - start
    if done.returncode != 0:
        first = (done.stderr or done.stdout).decode("utf-8", "replace").strip().splitlines()[:1]
        raise RuntimeError(f"{cmd[0]} failed (status {done.returncode}): {first[0] if first else 'no message'}")
    return took


def measure(path: Path, repeat: int) -> dict[str, list[float]]:
    """Seconds of each run, by what was run; the three interleaved, after one untimed run of each."""
    path = Path(path).resolve()
    gcc = shutil.which("gcc")
    scratch = Path(tempfile.mkdtemp(prefix="tutor-bench-import-"))
    cli = [sys.executable, "-m", "tutor", "import-c", str(path), "-o", str(scratch / "scene.toml")]
    runs: dict[str, object] = {"import_c in-process": lambda: _time_import(path),
                               "tutor import-c (new process)": lambda: _time_process(cli, path.parent)}
    if gcc is not None:
        syntax = [gcc, "-fsyntax-only", "-w", "-x", "c++" if path.suffix != ".c" else "c", "-I", str(path.parent),
                  str(path)]
        runs["gcc -fsyntax-only"] = lambda: _time_process(syntax, path.parent)
    try:
        for run in runs.values():  # warm: modules imported, files in the page cache
            run()
        times: dict[str, list[float]] = {name: [] for name in runs}
        for _ in range(repeat):
            for name, run in runs.items():
                times[name].append(run())
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return times


def report(path: Path, times: dict[str, list[float]]) -> str:
    lines = sum(1 for _ in Path(path).open(encoding="utf-8", errors="replace"))
    out = [f"import-c on {Path(path).name} ({lines} lines), median of {len(next(iter(times.values())))} interleaved runs:"]
    gcc = statistics.median(times["gcc -fsyntax-only"]) if "gcc -fsyntax-only" in times else None
    for name, ts in times.items():
        med = statistics.median(ts)
        ratio = f"  {med / gcc:6.1f} x gcc" if gcc and name != "gcc -fsyntax-only" else ""
        out.append(f"  {name:30s} {med * 1000:8.1f} ms  (min {min(ts) * 1000:.1f}, max {max(ts) * 1000:.1f}){ratio}")
    if gcc is None:
        out.append("  gcc not found: no gcc -fsyntax-only beside it")
    med = statistics.median(times["import_c in-process"])
    out.append(f"goal (issue 22): the import at most {GOAL_S:g} s median: {'met' if med <= GOAL_S else 'NOT met'} "
               f"({med:.3f} s in-process, {statistics.median(times['tutor import-c (new process)']):.3f} s as a command)")
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    from ..cliargs import Parser, int_arg

    ap = Parser(prog="tutor bench import", description=__doc__.splitlines()[0])
    ap.add_argument("program", nargs="?", type=Path, help="a GLUT program (default: tests/c_corpus/redbook_material.c "
                                                          "of a source checkout)")
    ap.add_argument("--repeat", type=int_arg(1, 200), default=15, help="timed runs of each (default %(default)s)")
    args = ap.parse_args(argv)
    path = args.program or DEFAULT_PROGRAM
    if not path.is_file():
        print(f"tutor bench import: {path}: no such file (give a program: tutor bench import PROGRAM.c)", file=sys.stderr)
        return 1
    try:
        times = measure(path, args.repeat)
    except Exception as e:  # noqa: BLE001 - the program does not import, or gcc refuses it: one line
        print(f"tutor bench import: {path.name}: {e}", file=sys.stderr)
        return 1
    print(report(path, times))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
