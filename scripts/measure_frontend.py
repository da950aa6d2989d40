"""Measure import-c's two candidate front ends on real programs (issue 22, Deliver 1).

  B: pcpp + pycparser, what tutor/cimport uses (C only);
  A: libclang (the `libclang` wheel; C and C++, its own preprocessor), in two set-ups:
     A1 with only the importer's stand-in headers (-nostdinc: what a student's laptop has), and
     A2 with this machine's system headers (glibc, libstdc++, Mesa's GL, gcc's builtin headers).

For each program: does it parse (B: preprocess + pycparser; A: no diagnostic of severity error),
the first message when it does not, the median time of --repeat runs, and for B whether the whole
import (the interpreter too) succeeds.  Then the median import time of tests/c_programs with the
system's `cpp` (the front end before pcpp, run here as it was) beside pcpp, interleaved.

  .venv/bin/python scripts/measure_frontend.py --clang-python /path/to/venv-with-libclang/bin/python \
      [DIR ...] [--repeat 3] [--json out.json]

DIRs default to tests/c_programs and tests/c_corpus.  A program is a .c/.cpp/.cc file that defines
main(); a folder's other files are its headers.  libclang is not a dependency of the tutor: give the
interpreter of a scratch venv that has it (pip install libclang==18.1.1), or A is left out.
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
INCLUDE_DIR = ROOT / "tutor" / "cimport" / "include"
_MAIN = re.compile(rb"\bmain\s*\(")
_SYSTEM_BUILTINS = sorted(Path("/usr/lib/gcc").glob("*/*/include"))  # gcc's stddef.h, stdarg.h ...


def programs(dirs: list[Path]) -> list[Path]:
    out = []
    for d in dirs:
        for p in sorted(d.rglob("*")):
            if p.suffix in (".c", ".cpp", ".cc") and p.is_file() and _MAIN.search(p.read_bytes()):
                out.append(p)
    return out


def _label(p: Path) -> str:
    try:
        return p.relative_to(ROOT).as_posix()
    except ValueError:
        return p.as_posix()


# -- A: libclang (run in the interpreter that has it) -----------------------------------------------


def clang_args(path: Path, system: bool) -> list[str]:
    cxx = path.suffix in (".cpp", ".cc")
    args = ["-x", "c++", "-std=c++17"] if cxx else ["-x", "c", "-std=gnu99", "-Wno-implicit-function-declaration"]
    args += ["-I", str(path.parent)]
    if system:
        args += [f"-isystem{d}" for d in _SYSTEM_BUILTINS]
    else:
        args += ["-nostdinc", "-nostdinc++", "-I", str(INCLUDE_DIR)]
    return args


def measure_clang(paths: list[Path], repeat: int) -> dict:
    import clang.cindex as ci

    index = ci.Index.create()
    out = {}
    for setup, system in (("A1", False), ("A2", True)):
        for path in paths:
            times, errors = [], []
            for _ in range(repeat):
                t0 = time.perf_counter()
                tu = index.parse(str(path), args=clang_args(path, system))
                errors = [d for d in tu.diagnostics if d.severity >= ci.Diagnostic.Error]
                times.append(time.perf_counter() - t0)
            first = ""
            if errors:
                d = errors[0]
                loc = d.location
                where = f"{Path(loc.file.name).name}:{loc.line}:{loc.column}" if loc.file else "?"
                first = f"{where}: {d.spelling}"
            out[f"{setup} {_label(path)}"] = {"ok": not errors, "errors": len(errors), "first": first,
                                              "time": statistics.median(times)}
    return out


# -- B: pcpp + pycparser ------------------------------------------------------------------------------------


def measure_pcpp(paths: list[Path], repeat: int) -> dict:
    from pycparser import c_parser

    from tutor.cimport import CImportError, cplusplus, import_c
    from tutor.cimport.preprocess import preprocess

    out = {}
    for path in paths:
        times, first, ok = [], "", True
        for _ in range(repeat):
            t0 = time.perf_counter()
            try:
                text = preprocess(path, path.name).text
                if cplusplus.is_cplusplus(path.name):  # the C++ subset lowered to C, as import_c does
                    text = cplusplus.lower(text, path.name)
                c_parser.CParser().parse(text, filename=path.name)
            except CImportError as e:
                ok, first = False, str(e)
            except c_parser.ParseError as e:
                ok, first = False, f"{e}"
            times.append(time.perf_counter() - t0)
        try:
            import_c(path, shown=path.name)
            imported, why = True, ""
        except CImportError as e:
            imported, why = False, str(e)
        out[f"B {_label(path)}"] = {"ok": ok, "first": first, "time": statistics.median(times),
                                    "imports": imported, "import_error": why}
    return out


# -- system cpp beside pcpp, on the shipped programs ------------------------------------------------------


def cpp_preprocess(path: Path, shown: str):
    """The front end before pcpp: the system's cpp, run exactly as tutor/cimport ran it."""
    from tutor.cimport.preprocess import Preprocessed, read_source, strip_comments

    source = read_source(path, shown)
    text = f'#line 1 "{shown}"\n' + strip_comments(source)
    cmd = [shutil.which("cpp"), "-nostdinc", "-undef", "-w", "-std=gnu99", "-I", str(INCLUDE_DIR), "-iquote",
           str(path.resolve().parent), "-"]
    done = subprocess.run(cmd, input=text.encode("utf-8"), capture_output=True, timeout=20, check=True)
    return Preprocessed(done.stdout.decode("utf-8", "replace"), source, ())


def cpp_beside_pcpp(paths: list[Path], repeat: int) -> dict:
    import tutor.cimport as cimport
    from tutor.scene import dumps_scene

    pcpp_front = cimport.preprocess
    fronts = {"cpp": cpp_preprocess, "pcpp": pcpp_front}
    times = {name: {p.name: [] for p in paths} for name in fronts}
    scenes = {}
    try:
        for _ in range(repeat):
            for path in paths:
                for name, front in fronts.items():  # interleaved: the machine's noise falls on both
                    cimport.preprocess = front
                    t0 = time.perf_counter()
                    result = cimport.import_c(path, shown=path.name)
                    times[name][path.name].append(time.perf_counter() - t0)
                    scenes.setdefault(path.name, {})[name] = dumps_scene(result.scene)
    finally:
        cimport.preprocess = pcpp_front
    same = all(s["cpp"] == s["pcpp"] for s in scenes.values())
    return {"times": {n: {p: statistics.median(v) for p, v in t.items()} for n, t in times.items()}, "same_scene": same}


# -- report ----------------------------------------------------------------------------------------------------


def report(results: dict, paths: list[Path], versus: dict | None) -> str:
    lines = []
    setups = [s for s in ("B", "A1", "A2") if any(k.startswith(s + " ") for k in results)]
    for kind, pick in (("C", lambda p: p.suffix == ".c"), ("C++", lambda p: p.suffix != ".c"), ("all", lambda p: True)):
        chosen = [p for p in paths if pick(p)]
        if not chosen:
            continue
        row = [f"{kind} ({len(chosen)})"]
        for s in setups:
            rs = [results[f"{s} {_label(p)}"] for p in chosen]
            row.append(f"{s}: {sum(r['ok'] for r in rs)}/{len(rs)} parse, "
                       f"median {statistics.median(r['time'] for r in rs) * 1000:.0f} ms")
        if "B" in setups:
            row.append(f"B imports {sum(results[f'B {_label(p)}']['imports'] for p in chosen)}/{len(chosen)}")
        lines.append(" | ".join(row))
    lines.append("")
    for p in paths:
        cells = []
        for s in setups:
            r = results[f"{s} {_label(p)}"]
            cells.append(f"{s} {'ok' if r['ok'] else 'FAIL'} {r['time'] * 1000:.0f} ms" + ("" if r["ok"] else f" [{r['first'][:150]}]"))
        b = results.get(f"B {_label(p)}")
        if b and b["ok"] and not b["imports"]:
            cells.append(f"B import: {b['import_error'][:150]}")
        lines.append(f"{_label(p)}: " + "; ".join(cells))
    if versus:
        lines.append("")
        t = versus["times"]
        names = sorted(t["cpp"])
        for n in names:
            lines.append(f"import-c {n}: cpp {t['cpp'][n] * 1000:.0f} ms, pcpp {t['pcpp'][n] * 1000:.0f} ms, "
                         f"ratio {t['pcpp'][n] / t['cpp'][n]:.2f}")
        cpp_med = statistics.median(t["cpp"].values())
        pcpp_med = statistics.median(t["pcpp"].values())
        lines.append(f"median over the {len(names)} shipped programs: cpp {cpp_med * 1000:.0f} ms, pcpp "
                     f"{pcpp_med * 1000:.0f} ms, ratio {pcpp_med / cpp_med:.2f}; same scene files: {versus['same_scene']}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="*", type=Path)
    ap.add_argument("--repeat", type=int, default=3, choices=range(1, 21), metavar="N")
    ap.add_argument("--clang-python", help="an interpreter with the libclang wheel (candidate A)")
    ap.add_argument("--only-clang", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    dirs = args.dirs or [ROOT / "tests" / "c_programs", ROOT / "tests" / "c_corpus"]
    paths = programs(dirs)
    if args.only_clang:
        json.dump(measure_clang(paths, args.repeat), sys.stdout)
        return 0
    sys.path.insert(0, str(ROOT))
    results = measure_pcpp(paths, args.repeat)
    if args.clang_python:
        done = subprocess.run([args.clang_python, __file__, "--only-clang", "--repeat", str(args.repeat),
                               *map(str, dirs)], capture_output=True, text=True, check=True)
        results.update(json.loads(done.stdout))
    versus = None
    if shutil.which("cpp"):
        shipped = sorted((ROOT / "tests" / "c_programs").glob("*_style.c"))
        versus = cpp_beside_pcpp(shipped, max(5, args.repeat))
    if args.json:
        args.json.write_text(json.dumps({"results": results, "versus": versus}, indent=1, ensure_ascii=False),
                             encoding="utf-8")
    print(report(results, paths, versus))
    return 0


if __name__ == "__main__":
    sys.exit(main())
