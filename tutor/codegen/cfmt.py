"""C literals, comments and identifiers that are safe whatever a scene file holds.

Numbers are printed so that the C compiler produces exactly the value the
tutor uses: a ``GLfloat`` argument gets the shortest decimal that rounds back
to the scene value's float32 (``0.1f``), a ``GLdouble`` argument the shortest
decimal that rounds back to the float64 (``repr``), or to its float32 when it
is one (``0.1``: GL converts it to a float).  A value beyond the float32
range becomes ``INFINITY`` (what GL receives from ``(GLfloat) 1e39``), a value
below it ``0.0f``, again what the float32 conversion gives; neither makes the
compiler warn.

Text from the scene (title, notes, material names) only ever reaches C as a
comment (:func:`comment_text`), a string literal (:func:`string_literal`) or
part of an identifier (:func:`identifier`), each of which neutralizes
everything that could end the comment or string early, splice lines, form
trigraphs, or make the compiler warn.
"""

from __future__ import annotations

import functools
import math
import re
import unicodedata

import numpy as np

__all__ = ["c_double", "c_float", "c_int", "comment_lines", "comment_text", "identifier", "needs_math_h", "string_literal"]


def c_float(x: float) -> str:
    """A GLfloat literal for ``np.float32(x)``: shortest round trip, ``f`` suffix."""
    # cached: the command panel writes the whole snippet again for every frame of
    # a drag, and nearly all of its numbers are the same as in the last frame
    # (the sign is part of the key: -0.0 == 0.0, but they print differently)
    return _c_float(float(x), math.copysign(1.0, x) < 0)


@functools.lru_cache(maxsize=8192)
def _c_float(x: float, negative: bool) -> str:
    with np.errstate(over="ignore", under="ignore"):
        f = np.float32(x)
    if np.isnan(f):
        raise ValueError("NaN cannot be exported")
    if np.isinf(f):
        return "INFINITY" if f > 0 else "-INFINITY"
    s = str(f)  # numpy's shortest repr that round-trips in float32 (Dragon4, unique)
    if "e" not in s and "." not in s:
        s += ".0"
    return s + "f"


def c_double(x: float) -> str:
    """A GLdouble literal: the shortest decimal that round-trips in float64.

    A value that is a float32 (every float the loader reads is) is written as
    the shortest decimal that gives that float32 back through ``(GLfloat)``, as
    GL converts it (``0.1``, not ``0.10000000149011612``).
    """
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"{x!r} cannot be exported")
    s = repr(x)
    with np.errstate(over="ignore", under="ignore"):
        f = np.float32(x)
    if float(f) == x:
        short = str(f)
        if len(short) < len(s) and np.float32(float(short)) == f:  # own text (numpy's); strtod, then the cast GL makes
            s = short
    if "e" not in s and "." not in s:
        s += ".0"
    return s


def c_int(n: int) -> str:
    return str(int(n))


# comments and string literals, skipped left to right so that a quote in a comment is no string
_NOT_CODE = re.compile(r'/\*.*?\*/|"(?:[^"\\\n]|\\.)*"', re.S)
_INFINITY_TOKEN = re.compile(r"(?<![A-Za-z0-9_])INFINITY(?![A-Za-z0-9_])")


def needs_math_h(text: str) -> bool:
    """Whether the C code uses the INFINITY macro (not a name, a comment or a string holding it)."""
    return _INFINITY_TOKEN.search(_NOT_CODE.sub(" ", text)) is not None


# -- text -----------------------------------------------------------------------


def _safe_char(ch: str) -> str:
    if ch == "\t":
        return " "
    o = ord(ch)
    if 0x20 <= o < 0x7F:
        return ch
    if o < 0x80:
        return f"<U+{o:04X}>"
    cat = unicodedata.category(ch)
    # C*: control, format (bidi overrides, zero-width), surrogates, private, unassigned;
    # Zl/Zp: line and paragraph separators.  Everything else is a visible character.
    if cat[0] == "C" or cat in ("Zl", "Zp"):
        return f"<U+{o:04X}>"
    return ch


@functools.lru_cache(maxsize=4096)  # pure, and the command panel asks again every frame of a drag
def comment_text(text: str) -> str:
    """One line of text that is safe inside ``/* ... */`` (no newline in the result).

    No ``*/`` or ``/*`` (-Wcomment), no ``??`` (trigraphs), no control or
    bidi characters (-Wbidi-chars), no trailing backslash (line splice).
    """
    s = "".join(_safe_char(ch) for ch in text.replace("\r\n", " ").replace("\n", " ").replace("\r", " "))
    while "??" in s:
        s = s.replace("??", "? ?")
    while "*/" in s or "/*" in s:
        s = s.replace("*/", "* /").replace("/*", "/ *")
    s = s.rstrip()
    if s.endswith("\\"):
        s += "."  # a backslash at the end of a line would splice the next line in
    return s


def comment_lines(text: str, width: int = 76) -> list[str]:
    """Text as safe comment lines, split at newlines and wrapped at ``width``."""
    out: list[str] = []
    for raw in re.split(r"\r\n|\r|\n", text):
        line = comment_text(raw)
        while len(line) > width:
            cut = line.rfind(" ", 0, width)
            if cut <= 0:
                cut = width
            head, line = line[:cut].rstrip(), line[cut:].lstrip()
            out.append(comment_text(head))
        out.append(line)
    while out and not out[-1]:
        out.pop()
    return out


def string_literal(text: str, limit: int = 200) -> str:
    """A C string literal of ``text`` (UTF-8 bytes; anything unusual as octal escapes)."""
    data = text[:limit].encode("utf-8", "replace")
    parts = ['"']
    for b in data:
        ch = chr(b)
        if 0x20 <= b < 0x7F and ch not in '"\\?/':  # no quote, escape, trigraph or comment
            parts.append(ch)
        else:
            parts.append(f"\\{b:03o}")  # three digits: never swallows a following digit
    parts.append('"')
    return "".join(parts)


_C_KEYWORDS = frozenset(
    "auto break case char const continue default do double else enum extern float for goto if inline "
    "int long register restrict return short signed sizeof static struct switch typedef union unsigned "
    "void volatile while _Bool _Complex _Imaginary".split()
)


def identifier(name: str, fallback: str = "mat", limit: int = 40) -> str:
    """A C identifier made from ``name``: ASCII letters, digits and single underscores.

    Never empty, never starts with a digit or underscore, never a keyword.
    """
    s = re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_")[:limit].strip("_")
    if not s:
        return fallback
    if s[0].isdigit():
        s = f"{fallback}_{s}"
    if s in _C_KEYWORDS:
        s = f"{fallback}_{s}"
    return s
