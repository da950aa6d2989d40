"""Issue 24's budget for hostile OBJ/MTL files and command-line numbers: each case of
tests/bounded_cases.py runs as `python -m tutor ...` in a child process and must end within
10 s (20 s for a scene over the triangle budget) and 500 MB of peak resident memory, with rc 0
or 1, at most 6 lines naming the file, line or field, the value and the limit, and no traceback.

`python tests/bounded_cases.py` prints the same cases as a table of seconds and megabytes.
"""

from __future__ import annotations

import os
import sys

import pytest

from bounded_cases import Case, cases, run_case

POSIX = hasattr(os, "wait4")


def _needs(case: Case):
    marks = []
    if "FIFO" in case.name and not hasattr(os, "mkfifo"):
        marks.append(pytest.mark.skip(reason="no FIFOs here"))
    if "/dev/zero" in case.name and not os.path.exists("/dev/zero"):
        marks.append(pytest.mark.skip(reason="no /dev/zero here"))
    return marks


@pytest.mark.parametrize("case", [pytest.param(c, id=c.name, marks=_needs(c)) for c in cases()])
def test_case_ends_within_the_budget_with_a_short_answer(case, tmp_path):
    r = run_case(case, tmp_path)
    assert not r.problems, f"{case.name}: {'; '.join(r.problems)} ({r.wall_s:.1f} s, {r.rss_mb} MB)\n{r.output[-2000:]}"


# -- the harness itself finds each way a command can break the budget ------------------------------


@pytest.mark.parametrize("code,limit,problem", [
    ("import sys; sys.exit(2)", 10.0, "rc 2"),
    ("raise SystemExit('Traceback (most recent call last):')", 10.0, "a traceback"),
    ("print('\\n'.join(map(str, range(7))))", 10.0, "7 lines"),
    ("import time; time.sleep(1.5)", 1.0, "s"),
    pytest.param("x = bytearray(600_000_000); x[::4096] = b'1' * len(x[::4096])", 10.0, "MB",
                 marks=pytest.mark.skipif(not POSIX, reason="peak RSS is measured with os.wait4 (POSIX)")),
])
def test_the_harness_reports_a_broken_budget(tmp_path, code, limit, problem):
    r = run_case(Case("self-test", [], 0, wall_s=limit, program=("-c", code)), tmp_path)
    assert any(p.endswith(problem) or p.startswith(problem) for p in r.problems), r.problems


def test_the_harness_measures_a_childs_own_memory_not_ours(tmp_path):
    """Linux charges an exec()ed child with its parent's peak RSS; the launcher in between keeps
    a small command small however large this test process has grown."""
    if not POSIX:
        pytest.skip("peak RSS is measured with os.wait4 (POSIX)")
    ballast = bytearray(700_000_000)
    ballast[::4096] = b"1" * len(ballast[::4096])
    r = run_case(Case("small", [], 0, program=("-c", "pass")), tmp_path)
    del ballast
    assert r.rss_mb is not None and r.rss_mb < 100, r.rss_mb
    assert sys.executable
