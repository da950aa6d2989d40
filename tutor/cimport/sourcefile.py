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

#: The largest program or header read: 4 MB (an exported scene with 30,000 triangle-list vertices is 3.2 MB,
#: and its 870,000 tokens are already over :data:`.bounds.MAX_TOKENS`; comments make up the rest).
MAX_SOURCE_BYTES = 4_000_000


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


def read_bytes(path: str | Path, shown: str, line: int = 0, limit: int = MAX_SOURCE_BYTES, lead: str = "") -> bytes:
    """The bytes of ``path``, if it is a regular file of at most ``limit`` bytes; otherwise
    :class:`CImportError` ``SHOWN[:LINE]: LEAD what`` (``line``: where an include names it; ``lead``, e.g.
    ``#include "x.h": ``, starts the message of an include)."""
    def refuse(what: str):
        return CImportError(shown, line, f"{lead}{what}")

    def check(st) -> None:
        if not stat.S_ISREG(st.st_mode):
            kind = _kind(st.st_mode)
            raise refuse(kind if kind == "not a regular file" else f"not a regular file ({kind})")
        if st.st_size > limit:
            raise refuse(f"{st.st_size:,} bytes, over the limit of {limit:,} bytes for a program or header")

    try:
        check(os.stat(path))
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0))
    except FileNotFoundError:
        raise refuse("no such file") from None
    except OSError as e:
        raise refuse(f"cannot read it: {e.strerror or e}") from None
    try:
        check(os.fstat(fd))
        with os.fdopen(fd, "rb", closefd=False) as f:
            data = f.read(limit + 1)  # a file that grew since the check is still read only this far
    except OSError as e:
        raise refuse(f"cannot read it: {e.strerror or e}") from None
    finally:
        os.close(fd)
    if len(data) > limit:
        raise refuse(f"over the limit of {limit:,} bytes for a program or header")
    return data
