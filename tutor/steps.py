"""Work done in steps: a generator that yields after each unit and returns its result.

The window runs such a generator a slice of each frame (so it keeps drawing
and answering); :func:`finish` runs one to its end, for the CLI and the tests.
"""

from __future__ import annotations

import time

#: The most time a window's frame spends on work done in steps (each step whole): it keeps drawing meanwhile.
SLICE_S = 0.03


def run_for(steps, seconds: float = SLICE_S) -> tuple[bool, object]:
    """Run the generator ``steps`` for up to ``seconds``, each step whole: ``(True, its return value)``
    when it ended, else ``(False, what it yielded last)`` (None if no step ran)."""
    end = time.perf_counter() + seconds
    last = None
    try:
        while time.perf_counter() < end:
            last = next(steps)
    except StopIteration as done:
        return True, done.value
    return False, last


def finish(steps):
    """Run the generator ``steps`` to its end; its return value."""
    while True:
        try:
            next(steps)
        except StopIteration as done:
            return done.value
