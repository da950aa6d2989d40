"""Work done in steps: a generator that yields after each unit and returns its result.

The window runs such a generator a slice of each frame (so it keeps drawing
and answering); :func:`finish` runs one to its end, for the CLI and the tests.
"""

from __future__ import annotations


def finish(steps):
    """Run the generator ``steps`` to its end; its return value."""
    while True:
        try:
            next(steps)
        except StopIteration as done:
            return done.value
