"""What every `tutor` command line shares: a parser whose errors are one line and exit 1, and WxH sizes.

Used by `tutor` itself (tutor.cli) and by the benchmarks' own parsers
(``tutor bench accuracy``, ``tutor bench speed``), which may also run as
``python -m tutor.bench.NAME``; it lives apart from tutor.cli so that no
module has to import the command line.
"""

from __future__ import annotations

import argparse
import sys


class Parser(argparse.ArgumentParser):
    """An ArgumentParser that reports a bad argument as one line on stderr, the usage in parentheses, and exits 1.

    (argparse prints a usage block, then the error, and exits 2.)
    """

    def error(self, message: str) -> None:
        usage = " ".join(self.format_usage().split())  # one line, however long
        print(f"{self.prog}: error: {' '.join(message.split())} ({usage})", file=sys.stderr)
        raise SystemExit(1)


def parse_size(text: str) -> tuple[int, int]:
    """``"800x600"`` -> ``(800, 600)``; each within 1..16384 and at most 4096 x 4096 pixels, else an ArgumentTypeError saying so."""
    from .scene.io import MAX_PIXELS, MAX_SIZE

    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not WIDTHxHEIGHT (e.g. 800x600)") from None
    if not (1 <= w <= MAX_SIZE and 1 <= h <= MAX_SIZE):
        raise argparse.ArgumentTypeError(f"{text!r}: width and height must be within 1..{MAX_SIZE}")
    if w * h > MAX_PIXELS:
        raise argparse.ArgumentTypeError(f"{text!r} is {w * h:,} pixels, more than the limit of {MAX_PIXELS:,} (4096 x 4096)")
    return w, h
