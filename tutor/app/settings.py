"""Where the window keeps its settings and autosave, and what it does when it cannot.

The config directory is platformdirs' user config directory for the tutor
(``$GL_TUTOR_CONFIG_DIR`` overrides it).  Nothing here raises on a config
directory that is a file, sits under a file, or cannot be written: the caller
gets a one-line reason and runs on with autosave off.

Each window autosaves to a slot of its own (``autosave.toml``,
``autosave-2.toml``, ...), claimed with an advisory lock on ``SLOT.lock``
that the operating system drops when the window's process ends, so a crashed
window's autosave is offered to the next window that claims its slot and two
windows never write one file.  The lock is ``msvcrt.locking`` on Windows and
``fcntl.flock`` elsewhere; nothing here is POSIX-only.

No imgui, no GL here.
"""

from __future__ import annotations

import os
import stat
import tempfile
import time
from pathlib import Path
from typing import IO

from ..i18n import _

APP_NAME = "gl-lighting-tutor"
MAX_SLOTS = 16
MAX_SETTINGS_BYTES = 1 << 20  # recent.json and layout.ini are a few KB


def config_dir() -> Path:
    """``$GL_TUTOR_CONFIG_DIR``, or platformdirs' user config directory for the tutor (not created here)."""
    d = os.environ.get("GL_TUTOR_CONFIG_DIR")
    if d:
        return Path(d)
    import platformdirs

    return Path(platformdirs.user_config_dir(APP_NAME, appauthor=False))


def _reason(e: Exception) -> str:
    return getattr(e, "strerror", None) or str(e) or type(e).__name__


def settings_file_problem(path: Path) -> str:
    """Why the settings file ``path`` must not be read ("" if it is missing or a small regular file).

    A FIFO would block the window for ever, a device or a huge file would fill memory.
    """
    try:
        st = os.stat(path)
    except (OSError, ValueError):
        return ""
    if not stat.S_ISREG(st.st_mode):
        return _("{path} is not a regular file").format(path=path)
    if st.st_size > MAX_SETTINGS_BYTES:
        return _("{path} is {size} bytes; the limit is {limit}").format(path=path, size=st.st_size, limit=MAX_SETTINGS_BYTES)
    return ""


def read_settings_text(path: Path) -> str | None:
    """The text of a small regular settings file, or None (missing, unreadable, not a regular file, too big)."""
    if settings_file_problem(path):
        return None
    try:
        with open(path, "rb") as f:
            return f.read(MAX_SETTINGS_BYTES).decode("utf-8", errors="replace")
    except OSError:
        return None


def prepare(path: Path) -> str:
    """Create ``path`` and check that a file can be written in it: "" if so, else why not (one line)."""
    try:
        path.mkdir(parents=True, exist_ok=True)
    except (OSError, ValueError) as e:  # a file there or above it, a read-only file system, no permission
        return _("the config directory {path} cannot be created ({error})").format(path=path, error=_reason(e))
    if not path.is_dir():
        return _("the config directory {path} is not a directory").format(path=path)
    try:
        fd, probe = tempfile.mkstemp(prefix=".probe.", dir=path)
        os.close(fd)
        os.unlink(probe)
    except OSError as e:
        return _("the config directory {path} cannot be written ({error})").format(path=path, error=_reason(e))
    return ""


def _lock(f: IO[bytes]) -> bool:
    """Take a non-blocking exclusive lock on the open file ``f``; False if another holds it."""
    try:
        if os.name == "nt":
            import msvcrt

            f.seek(0)
            msvcrt.locking(f.fileno(), msvcrt.LK_NBLCK, 1)
        else:
            import fcntl

            fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        return True
    except OSError:
        return False


class AutosaveSlot:
    """This window's autosave file, held for as long as the window lives (see the module's docstring)."""

    def __init__(self, path: Path, lock: IO[bytes] | None) -> None:
        self.path = path
        self._lock = lock

    def release(self) -> None:
        """Give the slot back (closing the lock file drops the lock)."""
        if self._lock is not None:
            self._lock.close()
            self._lock = None


def slot_name(n: int) -> str:
    return "autosave.toml" if n == 1 else f"autosave-{n}.toml"


def claim_slot(config: Path) -> AutosaveSlot | None:
    """The first autosave slot in ``config`` no other window holds; None if none can be locked."""
    for n in range(1, MAX_SLOTS + 1):
        path = config / slot_name(n)
        try:
            f = open(path.with_suffix(".lock"), "ab")
        except OSError:  # a directory or an unreadable file at SLOT.lock: try the next slot
            continue
        if _lock(f):
            return AutosaveSlot(path, f)
        f.close()
    return None


def move_aside(path: Path) -> Path:
    """Rename an unreadable autosave to ``STEM.broken-DATE.toml`` beside it; the new path."""
    stamp = time.strftime("%Y%m%d-%H%M%S")
    target = path.with_name(f"{path.stem}.broken-{stamp}{path.suffix}")
    n = 2
    while target.exists():
        target = path.with_name(f"{path.stem}.broken-{stamp}-{n}{path.suffix}")
        n += 1
    os.replace(path, target)
    return target


LANGUAGE_FILE = "language.txt"  # the language chosen in View > Language ("zh_CN" or "en")


def read_language(config: Path) -> str:
    """The language last chosen in the window ("" if none was, or the file is unusable)."""
    text = read_settings_text(config / LANGUAGE_FILE)
    return (text or "").strip()[:16]


def write_language(config: Path, lang: str) -> str:
    """Remember ``lang`` for the next window: "" if written, else why not (one line)."""
    from ..scene import atomic_write

    try:
        atomic_write(config / LANGUAGE_FILE, (lang + "\n").encode("ascii"))
    except (OSError, UnicodeEncodeError) as e:
        return _("{path} cannot be written ({error})").format(path=config / LANGUAGE_FILE, error=_reason(e))
    return ""
