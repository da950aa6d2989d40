"""The CPU time of `tutor import-c` on tests/c_programs/*_style.c, this tree against another commit's.

    python scripts/measure_import_time.py --base b205bfd [--runs 2]

Each import runs in a fresh process (as `tutor import-c` does): the module import and the first
``import_c`` are timed apart, with ``time.process_time``; the two trees take turns, program by program,
and the medians are printed with their ratio (this machine is shared and noisy: ratios, not times).
The other tree is ``git archive BASE tutor`` in a temporary folder.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
_CODE = ("import sys, time; t0 = time.process_time(); import tutor.cimport as c; t1 = time.process_time(); "
         "assert c.__file__.startswith(sys.argv[2]), c.__file__; "
         "c.import_c(sys.argv[1]); t2 = time.process_time(); print(t1 - t0, t2 - t1)")


def _time(tree: Path, program: Path) -> tuple[float, float]:
    out = subprocess.run([sys.executable, "-c", _CODE, str(program), str(tree)], cwd=tree, capture_output=True,
                         text=True, env={**os.environ, "PYTHONPATH": str(tree)}, timeout=300)
    if out.returncode != 0:
        raise SystemExit(f"{tree}: {program.name}: {out.stderr.strip()[-500:]}")
    a, b = out.stdout.split()
    return float(a), float(b)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--base", help="a commit to compare with (its tutor/ is archived into a temporary folder)")
    ap.add_argument("--runs", type=int, default=2, help="imports of each program in each tree (default 2)")
    args = ap.parse_args(argv)
    programs = sorted((ROOT / "tests" / "c_programs").glob("*_style.c"))
    with tempfile.TemporaryDirectory() as tmp:
        trees = {"this tree": ROOT}
        if args.base:
            archive = subprocess.run(["git", "-C", str(ROOT), "archive", args.base, "tutor"], capture_output=True,
                                     check=True).stdout
            subprocess.run(["tar", "-x", "-C", tmp], input=archive, check=True)
            trees = {args.base: Path(tmp), **trees}
        times: dict[str, list[tuple[float, float]]] = {name: [] for name in trees}
        for _ in range(args.runs):
            for program in programs:
                for name, tree in trees.items():
                    times[name].append(_time(tree, program))
        for name, t in times.items():
            print(f"{name}: module import {statistics.median(a for a, _ in t) * 1000:.0f} ms, first import_c "
                  f"{statistics.median(b for _, b in t) * 1000:.0f} ms (CPU, median of {len(t)})")
        if args.base:
            new, old = times["this tree"], times[args.base]
            ratio = statistics.median(b for _, b in new) / statistics.median(b for _, b in old)
            both = statistics.median(a + b for a, b in new) / statistics.median(a + b for a, b in old)
            print(f"ratio this tree / {args.base}: first import_c {ratio:.2f}; module import + first import_c {both:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
