"""Preprocess a program with the system's ``cpp``, reading only what it may read.

A classmate's file is data, not code: before ``cpp`` sees it, every
``#include`` of the program (and of the headers of its own folder that it
includes) is checked here.  ``<GL/gl.h>``, ``<GL/glu.h>``, ``<GL/glut.h>``,
freeglut's headers and a few C library headers come from the importer's own
declarations (``include/``); ``"name.h"`` must be a file inside the program's
folder; anything else (an absolute path, ``..``, a header the importer does not
have, an include named by a macro) is refused with ``PROGRAM.c:LINE: what``.
``cpp`` runs with ``-nostdinc``, so it finds nothing else either.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

from ..scene.numtext import NumberTextError, parse_int
from .errors import CImportError

INCLUDE_DIR = Path(__file__).resolve().parent / "include"
#: Bytes of preprocessed text the importer reads at most (a macro bomb stops here).
MAX_OUTPUT = 20_000_000
CPP_TIMEOUT_S = 20

_DIRECTIVE = re.compile(r"^[ \t]*(?:#|%:)[ \t]*(\w+)[ \t]*(.*)$")


def strip_comments(text: str) -> str:
    """C and C++ comments replaced by a space (newlines kept, so line numbers stay),
    string and character literals left alone, backslash-newlines joined with a newline
    kept after the joined line."""
    out: list[str] = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == "/" and text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(" " + "\n" * text.count("\n", i, end))
            i = end
        elif c == "/" and text.startswith("//", i):
            end = text.find("\n", i)
            i = n if end < 0 else end
            out.append(" ")
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(text[i : j + 1])
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def _logical_lines(text: str) -> list[tuple[int, str]]:
    """(first line number, text) of each line with its backslash continuations joined."""
    out: list[tuple[int, str]] = []
    lines = text.split("\n")
    k = 0
    while k < len(lines):
        start, buf = k + 1, lines[k]
        while buf.endswith("\\") and k + 1 < len(lines):
            k += 1
            buf = buf[:-1] + lines[k]
        out.append((start, buf))
        k += 1
    return out


def known_headers() -> set[str]:
    return {p.relative_to(INCLUDE_DIR).as_posix() for p in INCLUDE_DIR.rglob("*.h")}


def check_includes(source: Path, shown: str, folder: Path, seen: set[Path] | None = None) -> None:
    """Refuse any #include that would read outside the program's folder and the importer's headers."""
    seen = set() if seen is None else seen
    seen.add(source.resolve())
    text = strip_comments(source.read_text(encoding="utf-8", errors="replace"))
    headers = known_headers()
    for line, logical in _logical_lines(text):
        m = _DIRECTIVE.match(logical)
        if m is None:
            continue
        word, rest = m.group(1), m.group(2).strip()
        if word in ("include_next", "import", "embed"):
            raise CImportError(shown, line, f"#{word} is not followed (only #include of GL/GLU/GLUT and the program's folder)")
        if word != "include":
            continue
        angle = re.fullmatch(r"<([^<>]+)>", rest)
        quoted = re.fullmatch(r'"([^"]+)"', rest)
        if angle and angle.group(1) in headers:
            continue
        if quoted and quoted.group(1) in headers:
            continue
        name = (angle or quoted).group(1) if (angle or quoted) else rest
        local = _local_file(folder, name) if quoted else None
        if local is None:
            raise CImportError(
                shown, line,
                f"#include {rest}: refused; the importer reads only GL/GLU/GLUT, a few C library headers "
                "and files of the program's own folder")
        if local.resolve() not in seen:
            check_includes(local, name, folder, seen)


def _local_file(folder: Path, name: str) -> Path | None:
    if name.startswith("/") or "\\" in name or ".." in Path(name).parts or ":" in name:
        return None
    path = folder / name
    try:
        if not path.resolve().is_relative_to(folder.resolve()) or not path.is_file():
            return None
    except OSError:
        return None
    return path


def preprocess(path: Path, shown: str) -> str:
    """The program after ``cpp`` (line markers kept, named ``shown``), its includes checked first."""
    cpp = shutil.which("cpp")
    if cpp is None:
        raise CImportError(shown, 0, "no C preprocessor: import-c needs `cpp` (gcc's) on the PATH")
    folder = path.resolve().parent
    check_includes(path, shown, folder)
    text = strip_comments(path.read_text(encoding="utf-8", errors="replace"))
    marker = shown.replace("\\", "/").replace('"', "")
    text = f'#line 1 "{marker}"\n' + text
    cmd = [cpp, "-nostdinc", "-undef", "-w", "-std=gnu99", "-I", str(INCLUDE_DIR), "-iquote", str(folder), "-"]
    try:
        done = subprocess.run(cmd, input=text.encode("utf-8"), capture_output=True, timeout=CPP_TIMEOUT_S, cwd=folder)
    except subprocess.TimeoutExpired:
        raise CImportError(shown, 0, f"the preprocessor ran over {CPP_TIMEOUT_S} s (a macro that never ends?)") from None
    if done.returncode != 0:
        raise CImportError(shown, *_cpp_error(done.stderr.decode("utf-8", "replace"), marker))
    if len(done.stdout) > MAX_OUTPUT:
        raise CImportError(shown, 0, f"the preprocessed program is over {MAX_OUTPUT // 1_000_000} MB")
    return done.stdout.decode("utf-8", "replace")


def _cpp_error(stderr: str, marker: str) -> tuple[int, str]:
    for line in stderr.splitlines():
        m = re.match(r"(?:.*?):(\d+):(?:\d+:)?\s*(?:fatal )?error:\s*(.*)", line)
        if m:
            try:
                return parse_int(m.group(1)), m.group(2).strip()
            except NumberTextError:  # a line number of 40 digits or more: no line
                return 0, m.group(2).strip()
    first = stderr.strip().splitlines()
    return 0, "the preprocessor failed: " + (first[0] if first else "no message")
