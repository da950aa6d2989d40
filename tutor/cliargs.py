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


def int_arg(lo: int, hi: int):
    """An argparse ``type`` for a whole number within ``lo..hi``: any other text (``²``, 5,000
    digits, ``1.5``) is one line naming it and the range, never a traceback."""

    def parse(text: str) -> int:
        from .scene.numtext import NumberTextError, parse_int  # here: building a parser loads no scene code

        try:
            return parse_int(text, lo, hi)
        except NumberTextError as e:
            raise argparse.ArgumentTypeError(str(e)) from None

    parse.__name__ = f"whole number {lo}..{hi}"  # argparse names the type in some messages
    return parse


def float_arg(lo: float, hi: float):
    """An argparse ``type`` for a number within ``lo..hi`` (as :func:`int_arg`)."""

    def parse(text: str) -> float:
        from .scene.numtext import NumberTextError, parse_float

        try:
            return parse_float(text, lo, hi)
        except NumberTextError as e:
            raise argparse.ArgumentTypeError(str(e)) from None

    parse.__name__ = f"number {lo:g}..{hi:g}"
    return parse


def parse_size(text: str) -> tuple[int, int]:
    """``"800x600"`` -> ``(800, 600)``; each within 1..16384 and at most 4096 x 4096 pixels, else an ArgumentTypeError saying so."""
    from .scene.io import MAX_PIXELS, MAX_SIZE
    from .scene.numtext import NumberTextError, parse_int, shown

    parts = text.lower().split("x")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"{shown(text)} is not WIDTHxHEIGHT (e.g. 800x600)")
    try:
        w, h = (parse_int(x, 1, MAX_SIZE) for x in parts)
    except NumberTextError as e:
        raise argparse.ArgumentTypeError(f"{shown(text)}: width and height must be within 1..{MAX_SIZE} ({e})") from None
    if w * h > MAX_PIXELS:
        raise argparse.ArgumentTypeError(f"{text!r} is {w * h:,} pixels, more than the limit of {MAX_PIXELS:,} (4096 x 4096)")
    return w, h
