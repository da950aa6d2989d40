"""How many C programs import-c draws as their own window draws: each program compiled with gcc and
freeglut (tests/c_grab.py: its first frame grabbed under Xvfb), imported, drawn with `tutor render`,
and the share of pixels within 1/255 printed (99.9% or more is a match), or why there is none.

  .venv/bin/python scripts/measure_windows.py [DIR ...]

DIRs default to tests/c_corpus and tests/c_programs/object_state (the .c files directly in them).
To compare with another revision, run it with PYTHONPATH at a copy of that revision's tutor/
(git archive REV tutor | tar -x -C /tmp/rev) from the repository root.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

import c_grab  # noqa: E402 - the tests' own harness
import codegen_harness as harness  # noqa: E402

from tutor.cimport import CImportError, import_c  # noqa: E402
from tutor.render.headless import render_scene  # noqa: E402


def measure(program: Path, workdir: Path, display: str) -> str:
    try:
        window = c_grab.grab(c_grab.build(program, workdir), display, timeout=20)
    except (harness.CompileError, harness.DumpError, OSError) as e:
        return f"no window ({type(e).__name__})"
    try:
        mine = render_scene(import_c(program).scene)
    except CImportError as e:
        return f"refused: {str(e).splitlines()[0][:100]}"
    if mine.shape != window.shape:
        return f"size {mine.shape[1]} x {mine.shape[0]}, the window's {window.shape[1]} x {window.shape[0]}"
    close = float((np.abs(window.astype(int) - mine.astype(int)).max(axis=2) <= 1).mean())
    return f"{close:.4%}" + ("  match" if close >= 0.999 else "")


def main(argv: list[str]) -> int:
    dirs = [Path(a) for a in argv] or [ROOT / "tests" / "c_corpus", ROOT / "tests" / "c_programs" / "object_state"]
    missing = harness.missing_tools()
    if missing:
        print(f"needs {', '.join(missing)}")
        return 2
    programs = sorted(p for d in dirs for p in d.glob("*.c"))
    matches = 0
    with harness.Xvfb() as display, tempfile.TemporaryDirectory() as tmp:
        for program in programs:
            result = measure(program, Path(tmp), display)
            matches += result.endswith("match")
            print(f"{program.relative_to(ROOT) if program.is_relative_to(ROOT) else program}: {result}", flush=True)
    print(f"{matches} of {len(programs)} match their window (99.9% of pixels within 1/255)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
