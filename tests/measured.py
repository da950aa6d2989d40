"""One way for the tests to run a command and measure what the budget bounds (issue 24): its exit status,
output, wall seconds and peak resident memory.

The peak is read with ``os.wait4`` in a small launcher process between the test and the command: Linux
keeps the peak RSS of the process that exec()s across the exec, so a command started straight from a
large test process (the suite grows past 500 MB) would be charged with the test process's memory.
``resource.getrusage(RUSAGE_CHILDREN)`` is no better: it is the largest of every child so far.  Where
``os.wait4`` is missing (Windows) the peak is None and only the time is measured.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

#: Runs argv[2:] and writes "RC MAXRSS" to argv[1].
LAUNCHER = """
import os, subprocess, sys
p = subprocess.Popen(sys.argv[2:])
_, status, usage = os.wait4(p.pid, 0)
open(sys.argv[1], "w").write(f"{os.waitstatus_to_exitcode(status)} {usage.ru_maxrss}")
"""


@dataclass
class Measured:
    rc: int
    stdout: str
    stderr: str
    wall_s: float
    peak_bytes: int | None  #: None where it cannot be measured (no os.wait4)


def run_measured(argv: list[str], *, cwd, env=None, timeout: float = 120.0) -> Measured:
    """``argv`` run with no standard input; killed (rc -9) after ``timeout`` seconds."""
    with tempfile.TemporaryDirectory() as tmp, open(Path(tmp) / "out", "w+b") as out, \
            open(Path(tmp) / "err", "w+b") as err:
        report = Path(tmp) / "rc-rss.txt"
        posix = hasattr(os, "wait4")
        cmd = [sys.executable, "-c", LAUNCHER, str(report), *argv] if posix else argv
        start = time.perf_counter()
        p = subprocess.Popen(cmd, cwd=cwd, env=env, stdin=subprocess.DEVNULL, stdout=out, stderr=err,
                             start_new_session=posix)
        try:
            p.wait(timeout)
        except subprocess.TimeoutExpired:
            if posix:
                os.killpg(p.pid, 9)
            else:
                p.kill()
            p.wait()
        wall = time.perf_counter() - start
        rc, peak = p.returncode, None
        if posix and report.is_file():
            text_rc, kib = report.read_text().split()
            rc = int(text_rc)
            peak = int(kib) * (1 if sys.platform == "darwin" else 1024)  # ru_maxrss: bytes on macOS, KiB on Linux
        elif posix:
            rc = -9
        out.seek(0)
        err.seek(0)
        return Measured(rc, out.read().decode("utf-8", "replace"), err.read().decode("utf-8", "replace"), wall, peak)
