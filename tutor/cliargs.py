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
    """An ArgumentParser that reports a bad argument as usage + one line on stderr and exits 1 (argparse exits 2)."""

    def error(self, message: str) -> None:
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(1)


def parse_size(text: str) -> tuple[int, int]:
    """``"800x600"`` -> ``(800, 600)``; each within 1..16384, else an ArgumentTypeError saying so."""
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not WIDTHxHEIGHT (e.g. 800x600)") from None
    if not (1 <= w <= 16384 and 1 <= h <= 16384):
        raise argparse.ArgumentTypeError(f"{text!r}: width and height must be within 1..16384")
    return w, h
