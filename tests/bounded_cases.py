"""Hostile OBJ/MTL files and command-line numbers, each run as `python -m tutor ...` in a child
process whose wall time and peak resident memory are measured (issue 24's budget).

    python tests/bounded_cases.py [NAME...]    # print a table: case, rc, seconds, MB, lines, verdict

tests/test_bounded.py runs the same cases and asserts the budget.  The peak RSS comes from
``os.wait4`` (POSIX only; elsewhere it is not measured).
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from measured import run_measured

ROOT = Path(__file__).resolve().parent.parent
#: The budget of every command (issue 24).
WALL_S, BIG_WALL_S, RSS_MB, MAX_LINES = 10.0, 20.0, 500.0, 6


@dataclass
class Case:
    name: str
    argv: list[str]  # after `python -m tutor`; "{d}" is the case's folder
    expect_rc: int  # 0 or 1
    needles: tuple[str, ...] = ()  # what the output must say (file:line, the value, the limit)
    wall_s: float = WALL_S
    setup: object = None  # callable(folder) that writes the files
    cwd: str = "."  # relative to the case's folder
    program: tuple[str, ...] = ("-m", "tutor")  # what the Python child runs (the harness's own test: -c CODE)


@dataclass
class Result:
    case: Case
    rc: int
    wall_s: float
    rss_mb: float | None
    output: str
    problems: list[str] = field(default_factory=list)


def _scene(d: Path, name: str, paths: list[str]) -> None:
    objs = "".join(f'[[objects]]\nshape = "obj"\npath = "{p}"\n' for p in paths)
    (d / name).write_text(f"format = 1\nsize = [64, 48]\n{objs}")


TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"


def _obj(d: Path, name: str, body: str, scene: str = "s.toml") -> None:
    (d / name).write_text(body)
    _scene(d, scene, [name])


def big_obj(path: Path, quads_per_side: int) -> int:
    """A grid of quads, ``2 * quads_per_side**2`` triangles; written with numpy, fast."""
    import numpy as np

    n = quads_per_side + 1
    ij = np.indices((n, n)).reshape(2, -1).T
    with open(path, "w") as f:
        f.write("".join(f"v {i} {j} 0\n" for i, j in ij.tolist()))
        k = np.arange(quads_per_side)
        a = (k[:, None] * n + k[None, :]).reshape(-1) + 1
        quads = np.stack([a, a + n, a + n + 1, a + 1], axis=1)
        np.savetxt(f, quads, fmt="f %d %d %d %d")
    return 2 * quads_per_side * quads_per_side


def _setup_fifo(d):
    os.mkfifo(d / "x.obj")
    _scene(d, "s.toml", ["x.obj"])


def _setup_dir(d):
    (d / "d.obj").mkdir()
    _scene(d, "s.toml", ["d.obj"])


def _setup_devzero(d):
    _scene(d, "s.toml", ["/dev/zero"])


def _setup_mtllib_5000(d):
    (d / "m.mtl").write_text("newmtl red\nKd 1 0 0\n")
    _obj(d, "m.obj", "mtllib m.mtl\n" * 5000 + TRI + "usemtl red\nf 1 2 3\n")


def _setup_mtllib_missing(d):
    _obj(d, "m.obj", "".join(f"mtllib gone{i}.mtl\n" for i in range(5000)) + TRI + "f 1 2 3\n")


def _setup_mtllib_few_missing(d):
    _obj(d, "m.obj", "".join(f"mtllib gone{i}.mtl\n" for i in range(50)) + TRI + "f 1 2 3\n")


def _setup_mtllib_fifo(d):
    os.mkfifo(d / "p.mtl")
    _obj(d, "m.obj", "mtllib p.mtl\n" + TRI + "f 1 2 3\n")


def _setup_materials(d):
    (d / "m.mtl").write_text("".join(f"newmtl m{i}\nKd 1 0 0\n" for i in range(200_000)))
    _obj(d, "m.obj", "mtllib m.mtl\n" + TRI + "f 1 2 3\n")


def _setup_groups(d):
    _obj(d, "m.obj", TRI + "".join(f"g g{i}\nf 1 2 3\n" for i in range(200_000)))


def _setup_usemtl(d):
    _obj(d, "m.obj", TRI + "".join(f"usemtl u{i}\nf 1 2 3\n" for i in range(200_000)))


def _setup_long_line(d):
    _obj(d, "m.obj", TRI + "f " + "1 2 3 " * 400_000 + "\n")


def _setup_not_utf8(d):
    (d / "m.obj").write_bytes(TRI.encode() + b"f 1 2 3 \xff\n")
    _scene(d, "s.toml", ["m.obj"])


def _setup_many_vertices(d):
    with open(d / "m.obj", "w") as f:
        f.write("v 0 0 0\n" * 6_000_001)
    _scene(d, "s.toml", ["m.obj"])


def _value(text):
    def setup(d):
        _obj(d, "m.obj", text)
    return setup


def _setup_mtl_value(d):
    (d / "m.mtl").write_text("newmtl red\nKd 1e39 0 0\n")
    _obj(d, "m.obj", "mtllib m.mtl\n" + TRI + "usemtl red\nf 1 2 3\n")


def _setup_three_big(d):
    big_obj(d / "a.obj", 866)  # 1,499,912 triangles
    for name in ("b.obj", "c.obj"):
        os.link(d / "a.obj", d / name)  # three files (a hard link each): three models to read
    _scene(d, "s.toml", ["a.obj", "b.obj", "c.obj"])


def _setup_two_models(d):
    big_obj(d / "a.obj", 448)  # 401,408 triangles each: 802,816 together, over the models' 750,000
    os.link(d / "a.obj", d / "b.obj")
    _scene(d, "s.toml", ["a.obj", "b.obj"])


def _setup_export_too_big(d):
    big_obj(d / "a.obj", 361)  # 260,642 triangles: over what a program holds as C arrays (250,000)
    _scene(d, "s.toml", ["a.obj"])


def _setup_one_too_big(d):
    big_obj(d / "a.obj", 1001)  # 2,004,002 triangles: over one object's 2,000,000
    _scene(d, "s.toml", ["a.obj"])


def _setup_relative(d):
    (d / "sub").mkdir()
    (d / "sub" / "m.mtl").write_text("newmtl red\nKd 1 0 0\n")
    (d / "sub" / "m.obj").write_text("mtllib m.mtl\n" + TRI + "usemtl red\nf 1 2 3\n")
    _scene(d / "sub", "s.toml", ["m.obj"])
    (d / "elsewhere").mkdir()


BIG = "9" * 5000


def cases() -> list[Case]:
    s = ["{d}/s.toml"]
    render = ["render", *s, "-o", "{d}/o.png"]
    out = [
        Case("obj is a FIFO", render, 1, ("x.obj", "FIFO"), setup=_setup_fifo),
        Case("obj is a folder", render, 1, ("d.obj", "folder"), setup=_setup_dir),
        Case("obj is /dev/zero", render, 1, ("/dev/zero", "character device"), setup=_setup_devzero),
        Case("5,000 mtllib of one file", render, 0, (), setup=_setup_mtllib_5000),
        Case("5,000 mtllib, none there", render, 1, ("m.obj:101", "100", "mtllib"), setup=_setup_mtllib_missing),
        Case("50 mtllib, none there", render, 0, ("m.obj:1", "gone0.mtl", "47 more"), setup=_setup_mtllib_few_missing),
        Case("mtllib is a FIFO", render, 0, ("m.obj:1", "p.mtl", "FIFO"), setup=_setup_mtllib_fifo),
        Case("200,000 materials", render, 1, ("m.mtl:", "materials", "1,000"), setup=_setup_materials),
        Case("200,000 groups", render, 1, ("m.obj:20002", "groups", "10,000"), setup=_setup_groups),
        Case("200,000 usemtl names", render, 1, ("m.obj:2004", "usemtl", "1,000"), setup=_setup_usemtl),
        Case("a line of 2.4 MB", render, 1, ("m.obj:4", "1,048,576 bytes"), setup=_setup_long_line),
        Case("not UTF-8", render, 1, ("m.obj:4", "UTF-8"), setup=_setup_not_utf8),
        Case("6,000,001 v lines", ["check", *s], 1, ("m.obj:6000001", "6,000,000"), BIG_WALL_S, _setup_many_vertices),
    ]
    for label, text in (("v 1e39", "v 1e39 0 0\n"), ("v inf", "v inf 0 0\n"), ("v nan", "v nan 0 0\n"),
                        ("vn -1e39", "vn -1e39 0 0\n")):
        body = TRI + text + "f 1 2 3\n"
        value = text.split()[1]
        commands = [render, ["export-c", *s, "-o", "{d}/o.c"], ["check", *s]]
        for command in commands if label == "v 1e39" else commands[-1:]:
            out.append(Case(f"{label}: {command[0]}", command, 1, ("m.obj:4", value, "float32"), setup=_value(body)))
    out += [
        Case("Kd 1e39 in the .mtl: render", render, 1, ("m.mtl:2", "1e39", "float32"), setup=_setup_mtl_value),
        Case("3 OBJs of 1.5M triangles: render", render, 1, ("750,000", "c.obj"), BIG_WALL_S, _setup_three_big),
        Case("3 OBJs of 1.5M triangles: export-c", ["export-c", *s], 1, ("750,000", "c.obj"), BIG_WALL_S,
             _setup_three_big),
        Case("2 OBJs of 400k triangles: check", ["check", *s], 1, ("802,816", "750,000 for models", "b.obj"), BIG_WALL_S,
             _setup_two_models),
        Case("OBJ of 260k triangles: export-c", ["export-c", *s, "-o", "{d}/o.c"], 1, ("260,642", "250,000"),
             setup=_setup_export_too_big),
        Case("OBJ of 260k triangles: export-c --snippet", ["export-c", *s, "--snippet", "-o", "{d}/o.c"], 0, (),
             setup=_setup_export_too_big),
        Case("1 OBJ of 2.0M triangles", ["check", *s], 1, ("a.obj:", "2,000,000"), BIG_WALL_S, _setup_one_too_big),
        Case("relative paths, other cwd", ["render", "../sub/s.toml", "-o", "o.png"], 0, (),
             setup=_setup_relative, cwd="elsewhere"),
        Case("lesson ²", ["lesson", "²"], 1, ("lesson", "²")),
        Case("lesson of 5,000 digits", ["lesson", BIG], 1, ("lesson", "5,000 digits")),
        Case("lesson 0", ["lesson", "0"], 1, ("lesson", "0", "1..")),
        Case("render --size 5000 digits", ["render", "light", "-o", "{d}/o.png", "--size", f"{BIG}x1"], 1,
             ("--size", "16384")),
        Case("render --size ²x1", ["render", "light", "-o", "{d}/o.png", "--size", "²x1"], 1, ("--size", "²")),
        Case("open --frames ²", ["open", "--frames", "²"], 1, ("--frames", "²")),
        Case("--frames 5000 digits", ["--frames", BIG], 1, ("--frames", "5,000 digits")),
        Case("exercise --per-field big", ["exercise", "measure", "--per-field", BIG], 1, ("--per-field", "5,000 digits")),
        Case("exercise --seed ²", ["exercise", "measure", "--seed", "²"], 1, ("--seed", "²")),
        Case("bench lighting --vertices big", ["bench", "lighting", "--vertices", BIG], 1, ("--vertices",)),
        Case("bench lighting --repeat -1", ["bench", "lighting", "--repeat", "-1"], 1, ("--repeat", "-1")),
        Case("bench window --runs ²", ["bench", "window", "--runs", "²"], 1, ("--runs", "²")),
        Case("bench speed --frames 0", ["bench", "speed", "--frames", "0"], 1, ("--frames", "0")),
        Case("bench accuracy --levels ²", ["bench", "accuracy", "--levels", "²"], 1, ("--levels", "²")),
        Case("bench accuracy --levels big", ["bench", "accuracy", "--levels", BIG], 1, ("--levels",)),
    ]
    return out


def _spawn(argv: list[str], folder: Path, timeout: float, **kw) -> tuple[int, float | None, str]:
    """The command's return code, peak RSS in MB (None where os.wait4 is missing: not POSIX) and its
    output and errors together (tests/measured.py)."""
    m = run_measured(argv, cwd=kw["cwd"], env=kw["env"], timeout=timeout)
    return m.rc, None if m.peak_bytes is None else m.peak_bytes / 1e6, m.stdout + m.stderr


def run_case(case: Case, folder: Path) -> Result:
    folder.mkdir(parents=True, exist_ok=True)
    if case.setup is not None:
        case.setup(folder)
    argv = [a.replace("{d}", str(folder)) for a in case.argv]
    env = {**os.environ, "PYTHONPATH": str(ROOT), "GL_TUTOR_CONFIG_DIR": str(folder / "config")}
    env.pop("DISPLAY", None)  # a window command must refuse its argument before it opens anything
    start = time.perf_counter()
    rc, rss, text = _spawn([sys.executable, *case.program, *argv], folder, case.wall_s * 3 + 30, cwd=folder / case.cwd,
                           env=env)
    wall = time.perf_counter() - start
    r = Result(case, rc, wall, rss, text)
    lines = text.strip().splitlines()
    if rc != case.expect_rc:
        r.problems.append(f"rc {rc}, expected {case.expect_rc}")
    if "Traceback" in text:
        r.problems.append("a traceback")
    if len(lines) > MAX_LINES:
        r.problems.append(f"{len(lines)} lines")
    if any(len(line) > 1000 for line in lines):
        r.problems.append("a line over 1,000 characters")
    r.problems += [f"no {n!r}" for n in case.needles if n.replace("{d}", str(folder)) not in text]
    if wall > case.wall_s:
        r.problems.append(f"{wall:.1f} s")
    if rss is not None and rss > RSS_MB:
        r.problems.append(f"{rss:.0f} MB")
    return r


def main(names: list[str]) -> int:
    import tempfile

    chosen = [c for c in cases() if not names or any(n in c.name for n in names)]
    print(f"{'case':34} {'rc':>3} {'s':>6} {'MB':>6} {'lines':>5}  verdict")
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        for i, c in enumerate(chosen):
            r = run_case(c, Path(tmp) / str(i))
            mb = "-" if r.rss_mb is None else f"{r.rss_mb:.0f}"
            lines = len(r.output.strip().splitlines())
            print(f"{c.name:34} {r.rc:>3} {r.wall_s:>6.2f} {mb:>6} {lines:>5}  {'; '.join(r.problems) or 'ok'}",
                  flush=True)
            bad += bool(r.problems)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
