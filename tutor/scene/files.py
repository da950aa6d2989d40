"""Reading and writing the tutor's files safely, whatever is at the path.

:func:`read_limited` reads at most a given number of bytes and never blocks
on a FIFO or a device that nobody writes to.  :func:`atomic_write` only ever
replaces a regular file (a symlink is written through to its target), and
removes the temp files that a killed save of the same file left behind.
"""

from __future__ import annotations

import errno
import os
import re
import stat
import tempfile
from pathlib import Path

try:  # POSIX: a save holds a lock on its temp file, so a later save knows it is live
    import fcntl
except ImportError:  # Windows: an open file cannot be deleted, which tells the same
    fcntl = None  # type: ignore[assignment]

#: How long a read from a FIFO or a device may wait for more bytes.
READ_WAIT_S = 5.0


def shown_name(name: str | os.PathLike) -> str:
    """A file name for one line of output: control characters escaped, quoted if any were."""
    s = str(name)
    if s and s.isprintable():
        return s
    return repr(s)


def _kind_of(mode: int) -> str:
    for test, what in (
        (stat.S_ISDIR, "a folder"),
        (stat.S_ISFIFO, "a FIFO (named pipe)"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    ):
        if test(mode):
            return what
    return "not a regular file"


def read_limited(path: str | os.PathLike, limit: int) -> bytes:
    """The file's bytes, at most ``limit + 1`` of them (so a caller sees "too large").

    A regular file is read as usual.  A FIFO or a character device is read
    without blocking: with no writer (or nothing at all to read), or when no
    byte comes for :data:`READ_WAIT_S` seconds, it raises OSError saying which.
    """
    if not hasattr(os, "O_NONBLOCK"):  # Windows has no FIFOs that open() would block on
        with open(path, "rb") as f:
            return f.read(limit + 1)
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    try:
        mode = os.fstat(fd).st_mode
        if stat.S_ISREG(mode):
            os.set_blocking(fd, True)
            with os.fdopen(os.dup(fd), "rb") as f:
                return f.read(limit + 1)
        return _read_stream(fd, limit, _kind_of(mode))
    finally:
        os.close(fd)


def describe(path: str | os.PathLike) -> str | None:
    """What is at ``path`` when it is not a regular file (``"a FIFO (named pipe)"``); None for a
    regular file.  OSError if there is nothing (or it cannot be stat-ed)."""
    mode = os.stat(path).st_mode
    return None if stat.S_ISREG(mode) else _kind_of(mode)


def open_regular(path: str | os.PathLike):
    """``path`` open for reading in binary, only if it is a regular file: a FIFO, a device, a
    folder or a socket is refused with OSError saying which, without waiting on it.

    The type is checked on the open descriptor (opened without blocking), so a file swapped
    for a FIFO after a stat cannot block the reader.
    """
    what = describe(path)  # a folder cannot be opened on Windows: say so first
    if what is not None:
        raise OSError(errno.EINVAL, f"is {what}, not a regular file")
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0))
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            raise OSError(errno.EINVAL, f"is {_kind_of(mode)}, not a regular file")
        if hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)
        return os.fdopen(fd, "rb")
    except BaseException:
        os.close(fd)
        raise


class TextError(ValueError):
    """A text file that is not what :func:`text_lines` reads; ``line`` is 1-based (0: the whole file)."""

    def __init__(self, line: int, message: str):
        super().__init__(message)
        self.line = line


def text_blocks(path: str | os.PathLike, max_bytes: int, max_line_bytes: int):
    """The UTF-8 text file ``path`` streamed as ``(number of lines before, text)`` blocks of whole
    lines (about a MiB each; never the whole file in memory), a leading byte-order mark dropped.

    Only a regular file is read (:func:`open_regular`).  Raises OSError (cannot be read) or
    :class:`TextError`: more than ``max_bytes``, a line longer than ``max_line_bytes``, not UTF-8.
    """
    size = os.stat(path).st_size
    if size > max_bytes:
        raise TextError(0, f"the file is {size:,} bytes; the limit is {max_bytes:,}")
    number, offset, done, tail = 0, 0, 0, b""  # offset: where in the file ``tail`` starts
    with open_regular(path) as f:
        while True:
            block = f.read(1 << 20)
            done += len(block)
            if done > max_bytes:
                raise TextError(0, f"the file is more than {max_bytes:,} bytes, the limit")
            data = tail + block
            cut = data.rfind(b"\n") + 1 if block else len(data)
            chunk, tail = data[:cut], data[cut:]
            if len(tail) > max_line_bytes:
                raise TextError(number + 1, f"a line of more than {max_line_bytes:,} bytes, the limit")
            if chunk:
                try:
                    text = chunk.decode("utf-8-sig" if offset == 0 else "utf-8")
                except UnicodeDecodeError as e:
                    line = number + chunk.count(b"\n", 0, e.start) + 1
                    raise TextError(line, f"not UTF-8 text (byte {offset + e.start})") from None
                offset += len(chunk)
                yield number, text
                number += len(text.splitlines()) if _odd_breaks(chunk) else chunk.count(b"\n") + (not chunk.endswith(b"\n"))
            if not block:
                return


def text_lines(path: str | os.PathLike, max_bytes: int, max_line_bytes: int):
    """The lines of :func:`text_blocks` as ``(number, line)``, as ``str.splitlines`` cuts them."""
    for before, text in text_blocks(path, max_bytes, max_line_bytes):
        for number, line in enumerate(text.splitlines(), before + 1):
            if len(line) > max_line_bytes:
                raise TextError(number, f"a line of more than {max_line_bytes:,} bytes, the limit")
            yield number, line


#: The UTF-8 bytes of the line breaks that ``str.splitlines`` cuts at besides "\n" and "\r\n" (a lone "\r" aside).
_ODD_BREAK_BYTES = (b"\x0b", b"\x0c", b"\x1c", b"\x1d", b"\x1e", "\x85".encode(), "\u2028".encode(), "\u2029".encode())


def _odd_breaks(data: bytes) -> bool:
    """Whether the UTF-8 ``data`` has a line break other than "\n" and "\r\n" (a few fast scans)."""
    return data.count(b"\r") != data.count(b"\r\n") or any(b in data for b in _ODD_BREAK_BYTES)


def _read_stream(fd: int, limit: int, what: str) -> bytes:
    import select

    chunks: list[bytes] = []
    size = 0
    while size <= limit:
        try:
            chunk = os.read(fd, min(1 << 20, limit + 1 - size))
        except BlockingIOError:  # a writer, but no byte yet
            ready, _, _ = select.select([fd], [], [], READ_WAIT_S)
            if not ready:
                raise OSError(errno.EAGAIN, f"{what} with nothing written to it for {READ_WAIT_S:g} s") from None
            continue
        if not chunk:  # end of file; on a FIFO that no one has opened for writing, at once
            break
        chunks.append(chunk)
        size += len(chunk)
    if not chunks:
        raise OSError(errno.ENODATA, f"{what} with nothing to read (no writer)")
    return b"".join(chunks)


def _target(path: Path) -> Path:
    """Where a write to ``path`` lands: a symlink's final target; OSError if not a regular file."""
    real = Path(os.path.realpath(path)) if path.is_symlink() else path
    try:
        mode = real.stat().st_mode
    except FileNotFoundError:
        return real
    if not stat.S_ISREG(mode):
        raise OSError(errno.EEXIST, f"is {_kind_of(mode)}; only a regular file is ever replaced")
    return real


_TMP_TAIL = re.compile(r"[A-Za-z0-9_]{4,16}\.tmp")


def _remove_stale_temps(directory: Path, name: str) -> None:
    """Remove ``.NAME.XXXX.tmp`` files that no live save holds (left by a killed save)."""
    prefix = f".{name}."
    try:
        entries = list(os.scandir(directory))
    except OSError:
        return
    for entry in entries:
        if not (entry.name.startswith(prefix) and _TMP_TAIL.fullmatch(entry.name[len(prefix):])):
            continue
        try:
            if not entry.is_file(follow_symlinks=False):
                continue
            if fcntl is None:
                os.unlink(entry.path)  # refused while another save has it open
                continue
            fd = os.open(entry.path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NONBLOCK", 0))
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)  # held by a live save: BlockingIOError
                os.unlink(entry.path)
            finally:
                os.close(fd)
        except OSError:
            continue


def _locked_temp(directory: Path, name: str):
    """A new ``.NAME.XXXX.tmp`` beside the file, open for writing and (POSIX) flock-ed until closed.

    Another save's cleanup may remove the temp between its creation and the
    lock; then it is made again (a few times).
    """
    for _ in range(8):
        fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".tmp", dir=directory)
        f = os.fdopen(fd, "wb")
        if fcntl is None:
            return f, tmp
        fcntl.flock(f.fileno(), fcntl.LOCK_EX)  # held until the rename: see _remove_stale_temps
        try:
            if os.stat(tmp).st_ino == os.fstat(f.fileno()).st_ino:
                return f, tmp
        except FileNotFoundError:
            pass
        f.close()
    raise OSError(errno.EAGAIN, "another save keeps removing the temp files beside it")


def _new_file_mode() -> int:
    umask = os.umask(0o022)
    os.umask(umask)
    return 0o666 & ~umask


def atomic_write(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically: a temp file beside it, fsync, rename.

    Either the old file or the complete new one is on disk, never half of one;
    the file keeps the old file's permissions (or a new file's usual ones).
    Only a regular file (or a new name) is ever replaced: anything else at the
    path (a device, a FIFO, a folder, a socket) is refused with OSError.  A
    symlink is written through: its target is replaced and the link stays.
    Temp files left by a killed save of the same file are removed first.
    Every file the tutor writes goes through here (scenes, PNGs, C, settings).
    """
    if os.fspath(path) == "":  # Path("") would be the current folder
        raise OSError(errno.ENOENT, "an empty file name")
    path = _target(Path(path))
    directory = path.parent if str(path.parent) else Path(".")
    try:
        mode = path.stat().st_mode & 0o7777
    except OSError:
        mode = _new_file_mode()
    _remove_stale_temps(directory, path.name)
    f, tmp = _locked_temp(directory, path.name)
    try:
        if fcntl is not None:  # mkstemp makes the file 0600: give it the old file's mode, or a new file's usual one
            os.fchmod(f.fileno(), mode)
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
        _target(path)  # what is at the path may have changed while we wrote
        if fcntl is None:
            f.close()  # Windows renames only a closed file
        os.replace(tmp, path)
    except BaseException:
        f.close()
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    f.close()
    _fsync_directory(directory)


def _fsync_directory(directory: Path) -> None:
    """Make the rename itself durable (POSIX; Windows cannot open a folder for fsync)."""
    if os.name != "posix":
        return
    try:
        dfd = os.open(directory, os.O_RDONLY)
        try:
            os.fsync(dfd)
        finally:
            os.close(dfd)
    except OSError:
        pass


__all__ = ["READ_WAIT_S", "TextError", "atomic_write", "describe", "open_regular", "read_limited", "shown_name", "text_blocks",
           "text_lines"]
