"""Reading a program's source or one of its headers: a regular file of bounded size, or a one-line refusal.

A FIFO, a device (``/dev/zero``, a terminal) or a directory named as a source
or an ``#include`` would block the reader for ever or feed it without end; the
file type is checked with ``os.stat`` before the file is opened, and again on
the open file (``os.fstat``: the name may have been swapped in between).  The
file is opened without blocking where the system has ``O_NONBLOCK``, so even a
FIFO swapped in after the check cannot hang the open.  Nothing here is
POSIX-only: on Windows the flags it lacks are 0.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from .errors import CImportError

#: The largest source or header read (an exported scene with 30,000 vertices is about 3 MB).
MAX_SOURCE_BYTES = 20_000_000


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def _refuse_unless_regular(mode: int, size: int, shown: str, line: int, limit: int) -> None:
    if not stat.S_ISREG(mode):
        kind = _kind(mode)
        raise CImportError(shown, line, kind if kind == "not a regular file" else f"not a regular file ({kind})")
    if size > limit:
        raise CImportError(shown, line, f"{size:,} bytes, over the limit of {limit:,} bytes for a program or header")


def read_source(path: str | Path, shown: str, line: int = 0, limit: int = MAX_SOURCE_BYTES) -> str:
    """The text of ``path`` (UTF-8, bad bytes replaced), if it is a regular file of at most ``limit``
    bytes; otherwise :class:`CImportError` ``SHOWN[:LINE]: what`` (``line``: where an include names it)."""
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise CImportError(shown, line, "no such file") from None
    except OSError as e:
        raise CImportError(shown, line, f"cannot read it: {e.strerror or e}") from None
    _refuse_unless_regular(st.st_mode, st.st_size, shown, line, limit)
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0)
    try:
        fd = os.open(path, flags)
    except OSError as e:
        raise CImportError(shown, line, f"cannot read it: {e.strerror or e}") from None
    try:
        st = os.fstat(fd)
        _refuse_unless_regular(st.st_mode, st.st_size, shown, line, limit)
        with os.fdopen(fd, "rb", closefd=False) as f:
            data = f.read(limit + 1)  # a file that grew since the check is still read only this far
    except OSError as e:
        raise CImportError(shown, line, f"cannot read it: {e.strerror or e}") from None
    finally:
        os.close(fd)
    if len(data) > limit:
        raise CImportError(shown, line, f"over the limit of {limit:,} bytes for a program or header")
    text = data.decode("utf-8", errors="replace")
    return text.replace("\r\n", "\n").replace("\r", "\n")  # as text mode reads it (universal newlines)
