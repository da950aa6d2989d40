"""Compile an exported scene with gcc and run it under Xvfb with ``--dump``.

``compile_and_dump(scene, workdir, size)`` is the round trip the C export
promises: the program ``tutor export-c`` writes for ``scene`` (at ``size``),
compiled with ``gcc -Wall -Wextra -std=c99 ... -lglut -lGLU -lGL -lm`` (any
compiler output at all, warning or error, raises :class:`CompileError`), run
as ``./scene --dump out.ppm`` on an X display, and the PPM it writes read back
as an (H, W, 3) uint8 array, top row first.  The tests compare it with known
pixels; the CI comparison with ``tutor render`` uses the same function.

The display is the one passed in, else a private Xvfb that this module
starts on first use (``-displayfd`` picks a free display
number; the screen is 2048 x 2048 so that the window is never clipped) and
stops at exit.  Tests start their own with :class:`Xvfb` in a session fixture.
"""

from __future__ import annotations

import atexit
import dataclasses
import os
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np

from tutor.codegen import program_text
from tutor.scene import Scene

CFLAGS = ["-Wall", "-Wextra", "-std=c99"]
LIBS = ["-lglut", "-lGLU", "-lGL", "-lm"]


RETRIES = 5
#: (executable, attempt) of every run retried because the display refused it (for diagnosis).
retried: list[tuple[str, int]] = []


class CompileError(RuntimeError):
    """gcc failed, or printed anything (a warning counts)."""


class DumpError(RuntimeError):
    """The program did not exit 0 or wrote no valid PPM."""


def missing_tools() -> list[str]:
    """What the round trip needs and this machine lacks."""
    out = []
    for tool in ("gcc", "Xvfb"):
        if shutil.which(tool) is None:
            out.append(tool)
    for header in ("/usr/include/GL/glut.h", "/usr/include/GL/glu.h"):
        if not Path(header).is_file():
            out.append(header)
    return out


class Xvfb:
    """A private X server (``with Xvfb() as display: ...``)."""

    def __init__(self, screen: str = "2048x2048x24"):
        self.screen = screen
        self.proc: subprocess.Popen | None = None
        self.display: str | None = None

    def start(self) -> str:
        read_fd, write_fd = os.pipe()
        try:
            self.proc = subprocess.Popen(
                ["Xvfb", "-displayfd", str(write_fd), "-screen", "0", self.screen, "-nolisten", "tcp"],
                pass_fds=(write_fd,),
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
        finally:
            os.close(write_fd)
        with os.fdopen(read_fd) as pipe:
            number = pipe.readline().strip()  # Xvfb picks a free display and reports it
        if not number:
            self.stop()
            raise RuntimeError("Xvfb did not start")
        self.display = ":" + number
        return self.display

    def stop(self) -> None:
        if self.proc is not None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
            self.proc = None

    def __enter__(self) -> str:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()


_default_xvfb: Xvfb | None = None


def default_display() -> str:
    global _default_xvfb
    if _default_xvfb is None:
        _default_xvfb = Xvfb()
        _default_xvfb.start()
        atexit.register(_default_xvfb.stop)
    assert _default_xvfb.display is not None
    return _default_xvfb.display


def compile_c(source: str, workdir: Path, name: str = "scene") -> Path:
    """Write ``name.c`` in ``workdir`` and build it; the executable's path."""
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    src = workdir / f"{name}.c"
    exe = workdir / name
    src.write_bytes(source.encode("utf-8"))
    proc = subprocess.run(
        ["gcc", *CFLAGS, src.name, "-o", exe.name, *LIBS],
        cwd=workdir,
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "LC_ALL": "C"},
    )
    if proc.returncode != 0 or proc.stdout.strip() or proc.stderr.strip():
        raise CompileError(f"gcc {src} (rc {proc.returncode}):\n{proc.stdout}{proc.stderr}")
    return exe


def read_ppm(path: Path) -> np.ndarray:
    """A binary PPM (P6, maxval 255) as (H, W, 3) uint8."""
    data = Path(path).read_bytes()
    fields: list[bytes] = []
    pos = 0
    while len(fields) < 4:
        while pos < len(data) and data[pos : pos + 1].isspace():
            pos += 1
        if data[pos : pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while end < len(data) and not data[end : end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    pos += 1  # the single whitespace byte after maxval
    magic, w, h, maxval = fields[0], int(fields[1]), int(fields[2]), int(fields[3])
    if magic != b"P6" or maxval != 255:
        raise DumpError(f"{path}: not a P6 PPM with maxval 255")
    pixels = np.frombuffer(data, dtype=np.uint8, count=w * h * 3, offset=pos)
    if len(data) != pos + w * h * 3:
        raise DumpError(f"{path}: {len(data) - pos} pixel bytes for {w} x {h}")
    return pixels.reshape(h, w, 3)


def run_dump(exe: Path, display: str | None = None, timeout: float = 60) -> np.ndarray:
    """Run ``exe --dump`` on ``display``; the frame it draws."""
    exe = Path(exe)
    out = exe.with_suffix(".ppm")
    if out.exists():
        out.unlink()
    env = {**os.environ, "DISPLAY": display or default_display()}
    for attempt in range(RETRIES + 1):
        proc = subprocess.run(
            [str(exe), "--dump", str(out)], cwd=exe.parent, capture_output=True, text=True, timeout=timeout, env=env
        )
        # An X server that other test sessions start and stop beside ours can, for a moment,
        # refuse a connection; that is the machine, not the program: try again.
        if proc.returncode == 0 or "failed to open display" not in proc.stderr:
            break
        retried.append((str(exe), attempt))
        time.sleep(0.2 * (attempt + 1))
    if proc.returncode != 0:
        raise DumpError(f"{exe} --dump exited {proc.returncode}:\n{proc.stdout}{proc.stderr}")
    if not out.is_file():
        raise DumpError(f"{exe} --dump wrote no {out}")
    return read_ppm(out)


def compile_and_dump(
    scene: Scene, workdir: Path, size: tuple[int, int] | None = None, display: str | None = None, name: str = "scene"
) -> np.ndarray:
    """Export ``scene`` at ``size`` (default: its own), compile, run with --dump: (H, W, 3) uint8."""
    if size is not None:
        scene = dataclasses.replace(scene, size=(int(size[0]), int(size[1])))
    exe = compile_c(program_text(scene), Path(workdir), name)
    image = run_dump(exe, display)
    w, h = scene.size
    if image.shape != (h, w, 3):
        raise DumpError(f"{exe}: dumped {image.shape}, expected {(h, w, 3)}")
    return image
