"""Numbers read from text: the one place the tutor turns a string into an int or a float.

Everything a user or a file hands the tutor as text (a command-line argument,
a word of an OBJ or MTL file, a digit string of a C program) goes through
here, so that every such number has a range and every bad one one message
naming the text (shortened: ``'99999...99999' (5,000 digits)``), the range,
and nothing else.  Python's own ``int()`` and ``float()`` take more than
the formats say (``int('١٢')`` is 12, ``float('1_0')`` is 10.0) and raise
``ValueError`` past 4,300 digits; tests/test_numtext.py checks with ``ast``
that no other module of tutor/ calls them on text.

Imports nothing of the tutor.
"""

from __future__ import annotations

import math
import re

#: More digits than any range here needs; a longer integer is refused before it is converted.
MAX_INT_DIGITS = 40
#: A decimal floating-point word longer than this is refused (a float32 needs 9 significant digits).
MAX_FLOAT_CHARS = 400

_INT = re.compile(r"[+-]?[0-9]+")
_UINT_C = re.compile(r"(0[xX][0-9a-fA-F]+|0[0-7]*|[1-9][0-9]*)")
_FLOAT = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?|[+-]?(?:inf|infinity|nan)", re.I)


class NumberTextError(ValueError):
    """Text that is not a number in range; the message names the text and what is allowed."""


def shown(text: str) -> str:
    """``text`` for a message: quoted, shortened if long, with its length."""
    if len(text) <= 24:
        return repr(text)
    digits = "digits" if text.lstrip("+-").isdigit() else "characters"
    return f"{text[:5]!r}...{text[-5:]!r} ({len(text):,} {digits})"


def _range(lo: int | float | None, hi: int | float | None) -> str:
    if lo is not None and hi is not None:
        return f"{lo:,}..{hi:,}" if isinstance(lo, int) else f"{lo:g}..{hi:g}"
    if lo is not None:
        return f">= {lo:,}" if isinstance(lo, int) else f">= {lo:g}"
    return f"<= {hi:,}" if isinstance(hi, int) else f"<= {hi:g}"


def parse_int(text: str, lo: int | None = None, hi: int | None = None) -> int:
    """A decimal integer (ASCII digits, an optional sign) within ``lo..hi`` (either may be None)."""
    bounded = "" if lo is None and hi is None else f"; expected a whole number within {_range(lo, hi)}"
    if not _INT.fullmatch(text):
        raise NumberTextError(f"{shown(text)} is not a whole number{bounded or ''}")
    if len(text.lstrip("+-")) > MAX_INT_DIGITS:
        raise NumberTextError(f"{shown(text)} has too many digits{bounded or f' (at most {MAX_INT_DIGITS})'}")
    k = int(text)
    if (lo is not None and k < lo) or (hi is not None and k > hi):
        raise NumberTextError(f"{shown(text)} is outside {_range(lo, hi)}")
    return k


def parse_c_uint(text: str) -> int:
    """A C integer constant's digits, its suffix already removed: hex ``0x1F``, octal ``017``, decimal."""
    if not _UINT_C.fullmatch(text):
        raise NumberTextError(f"{shown(text)} is not a C integer constant")
    if len(text) > MAX_INT_DIGITS:
        raise NumberTextError(f"{shown(text)} has more than {MAX_INT_DIGITS} digits")
    if text[:2] in ("0x", "0X"):
        return int(text, 16)
    return int(text, 8) if text.startswith("0") else int(text)


def plain_ints(words: list[str]) -> list[int] | None:
    """Words that are all plain positive decimal integers (``f 1 2 3``), converted; else None.

    The fast path of the OBJ reader: 18 digits at most, so never a huge int.
    """
    joined = "".join(words)
    if joined.isascii() and joined.isdigit() and max(map(len, words)) <= 18:
        return list(map(int, words))
    return None


def plain_floats(words: list[str]) -> list[float] | None:
    """:func:`fast_float` of each word (``inf`` and ``nan`` included), or None if one is not a
    number (then :func:`fast_float` word by word says which)."""
    joined = "".join(words)
    if not joined.isascii() or "_" in joined or max(map(len, words), default=0) > MAX_FLOAT_CHARS:
        return None
    try:
        return list(map(float, words))
    except ValueError:
        return None


def parse_float(text: str, lo: float | None = None, hi: float | None = None, finite: bool = True) -> float:
    """A decimal number (``1``, ``-0.5``, ``.5e3``; ``inf`` and ``nan`` only when ``finite`` is False)
    within ``lo..hi``."""
    if len(text) > MAX_FLOAT_CHARS or not _FLOAT.fullmatch(text):
        raise NumberTextError(f"{shown(text)} is not a number")
    x = float(text)
    if finite and not math.isfinite(x):
        raise NumberTextError(f"{shown(text)} is not a finite number")
    if (lo is not None and x < lo) or (hi is not None and x > hi):
        raise NumberTextError(f"{shown(text)} is outside {_range(lo, hi)}")
    return x


def fast_float(text: str) -> float:
    """:func:`parse_float` (``inf`` and ``nan`` allowed) for many short words: Python's own float()
    once the word is known to be plain ASCII without the underscores Python allows."""
    if len(text) > MAX_FLOAT_CHARS or not text.isascii() or "_" in text:
        raise NumberTextError(f"{shown(text)} is not a number")
    try:
        return float(text)
    except ValueError:
        raise NumberTextError(f"{shown(text)} is not a number") from None


__all__ = ["MAX_INT_DIGITS", "NumberTextError", "fast_float", "parse_c_uint", "parse_float", "parse_int", "plain_floats",
           "plain_ints", "shown"]
