"""Compile a C program of tests/c_programs/ as it is, run it under Xvfb and grab its window.

The program is linked with ``grab.c`` and ``-Wl,--wrap=glutSwapBuffers
-Wl,--wrap=glFlush``: its first glutSwapBuffers (double-buffered) or glFlush
(single-buffered) writes the window's pixels as a PPM and exits, so the
program's own source needs no ``--dump`` option.  The X server and the PPM
reader are codegen_harness's.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np

import codegen_harness as harness

PROGRAMS = Path(__file__).resolve().parent / "c_programs"
WRAP = ["-Wl,--wrap=glutSwapBuffers", "-Wl,--wrap=glFlush"]


def build(program: Path, workdir: Path) -> Path:
    exe = Path(workdir) / program.stem
    proc = subprocess.run(
        ["gcc", "-std=gnu99", str(program), str(PROGRAMS / "grab.c"), "-o", str(exe), *WRAP, *harness.LIBS],
        capture_output=True, text=True, timeout=120, env={**os.environ, "LC_ALL": "C"},
    )
    if proc.returncode != 0:
        raise harness.CompileError(f"gcc {program} (rc {proc.returncode}):\n{proc.stdout}{proc.stderr}")
    return exe


def grab(exe: Path, display: str, timeout: float = 60) -> np.ndarray:
    """Run ``exe`` on ``display`` until its first frame; that frame, (H, W, 3) uint8, top row first."""
    out = exe.with_suffix(".ppm")
    env = {**os.environ, "DISPLAY": display, "TUTOR_GRAB": str(out)}
    for attempt in range(harness.RETRIES + 1):
        proc = subprocess.run([str(exe)], cwd=exe.parent, capture_output=True, text=True, timeout=timeout, env=env)
        if proc.returncode == 0 and out.is_file():
            return harness.read_ppm(out)
        if "cannot open display" not in proc.stderr.lower() or attempt == harness.RETRIES:
            raise harness.DumpError(f"{exe} (rc {proc.returncode}): {proc.stderr.strip()}")
        harness.retried.append((str(exe), attempt))
    raise harness.DumpError(f"{exe}: no frame")


def build_cpp(program: Path, workdir: Path) -> Path:
    """A C++ program built with g++ (``grab.c`` compiled as C by gcc, the whole linked by g++)."""
    workdir = Path(workdir)
    exe = workdir / program.stem
    env = {**os.environ, "LC_ALL": "C"}
    grab_o = workdir / "grab.o"
    for cmd in (["gcc", "-std=gnu99", "-c", str(PROGRAMS / "grab.c"), "-o", str(grab_o)],
                ["g++", "-std=c++17", str(program), str(grab_o), "-o", str(exe), *WRAP, *harness.LIBS]):
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=env)
        if proc.returncode != 0:
            raise harness.CompileError(f"{cmd[0]} {program} (rc {proc.returncode}):\n{proc.stdout}{proc.stderr}")
    return exe
