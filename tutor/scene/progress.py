"""Progress and Cancel for work that may be long: a load in the window's worker thread, a fuzz case.

Whoever starts the work makes a :class:`Progress` and runs the work inside
``with running(p):``; the loaders call :func:`check` every so many steps, lines
or faces (cheap: a lookup and a compare).  :func:`check` records how far the
work is and raises :class:`Cancelled` once ``p.cancel()`` was called (the
window's Cancel button, from another thread) or the deadline passed.  With no
Progress running on the thread (the CLI, the tests), :func:`check` does
nothing.

The Progress is found per thread, not passed as an argument, so that the
loaders' signatures (and their caches, keyed by their arguments) stay as they
are, and a limit deep in a loader (the C interpreter's steps, the OBJ reader's
faces) calls the same one-line check.

:class:`Cancelled` derives from BaseException (as ``asyncio.CancelledError``
does): no loader's ``except Exception`` turns a Cancel into a problem report.
"""

from __future__ import annotations

import threading
import time
from contextlib import contextmanager

__all__ = ["Cancelled", "Progress", "check", "current", "running"]


class Cancelled(BaseException):
    """The work was cancelled, or ran past its deadline; ``str()`` says which, and where it was."""


class Progress:
    """How far one piece of work is, and whether it should stop.

    ``stage`` says what is being done (``"reading model.obj"``), ``done`` of
    ``total`` how far (``total`` 0: not known); ``checks`` counts the calls of
    :func:`check` (the fuzz harness's measure of work done).  ``deadline_s``:
    :class:`Cancelled` once that many seconds have passed since it was made.
    Only the working thread writes the fields; any thread may read them or
    call :meth:`cancel`.
    """

    def __init__(self, deadline_s: float | None = None) -> None:
        self.stage = ""
        self.done = 0
        self.total = 0
        self.checks = 0
        self.cancelled = False
        self.started = time.monotonic()
        self.deadline = None if deadline_s is None else self.started + deadline_s

    def cancel(self) -> None:
        """Ask the work to stop at its next check (safe from any thread)."""
        self.cancelled = True

    @property
    def fraction(self) -> float | None:
        """``done / total`` of the current stage in 0..1, or None when the total is not known."""
        return min(1.0, self.done / self.total) if self.total > 0 else None

    def check(self, stage: str | None = None, done: int | None = None, total: int | None = None) -> None:
        """Note how far the work is; raise :class:`Cancelled` if it should stop."""
        self.checks += 1
        if stage is not None and stage != self.stage:
            self.stage, self.done, self.total = stage, 0, 0
        if done is not None:
            self.done = done
        if total is not None:
            self.total = total
        if self.cancelled:
            raise Cancelled(f"cancelled while {self.stage or 'working'}")
        if self.deadline is not None and time.monotonic() > self.deadline:
            self.cancelled = True
            raise Cancelled(f"over its {self.deadline - self.started:g} s deadline while {self.stage or 'working'}")


_local = threading.local()


def current() -> Progress | None:
    """The Progress running on this thread, if any."""
    return getattr(_local, "progress", None)


@contextmanager
def running(p: Progress):
    """Make ``p`` the Progress that :func:`check` reports to on this thread, for the ``with`` block."""
    before = current()
    _local.progress = p
    try:
        yield p
    finally:
        _local.progress = before


def check(stage: str | None = None, done: int | None = None, total: int | None = None) -> None:
    """What a loader calls every so often: see :meth:`Progress.check`; nothing with no Progress running."""
    p = getattr(_local, "progress", None)
    if p is not None:
        p.check(stage, done, total)
