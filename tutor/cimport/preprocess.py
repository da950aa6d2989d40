"""Preprocess a program in Python (pcpp), reading only what it may read.

A classmate's file is data, not code, and no system compiler or ``cpp`` is
needed: pcpp, a C preprocessor written in Python, expands the program the same
way on Linux, Windows and macOS.  The target is always Linux with freeglut:
``__linux__`` and ``__unix__`` are defined, ``_WIN32``, ``_MSC_VER``,
``__APPLE__`` and ``__cplusplus`` are not, whatever system the tutor runs on, so
``#ifdef __APPLE__`` takes its ``#else`` branch everywhere.

Every ``#include`` the program reaches is resolved here, never by pcpp's search:

- ``<GL/gl.h>``, ``<GL/glu.h>``, ``<GL/glut.h>``, freeglut's and GLEW's headers,
  their macOS names, ``<windows.h>`` and a few C library headers are the
  importer's own small stand-ins (``include/``), found in any letter case, with
  ``\\`` or ``/`` and with spaces inside the brackets (``# include < GL\\glut.h >``,
  as Visual Studio takes it); GL's, GLUT's and GLEW's headers also by file name
  in any folder (``<glut.h>``, ``"Dependencies/glew/glew.h"``): a program's own
  copy of them is never read;
- ``"stdafx.h"`` and ``"pch.h"`` (Visual Studio's precompiled headers) are read
  as empty, with a notice;
- ``"name.h"`` must be a regular file inside the program's folder;
- anything else (an absolute path, ``..``, a header the importer does not have,
  ``#include_next``) is refused with ``FILE:LINE: what``.  An include named by a
  macro is resolved, after expansion, by the same rules.

Files are read as bytes after a check of their type (a FIFO, device or folder is
refused before it is opened) and decoded as UTF-8 (a BOM is dropped), else
UTF-16 with a BOM, else GBK; CRLF and CR line ends are read as LF.  The
expansion is bounded in our own code: macro expansion produces at most
:data:`MAX_EXPANSION` tokens, the output at most :data:`MAX_OUTPUT`
characters, and at most :data:`MAX_INCLUDES` files are opened.
"""

from __future__ import annotations

import gc
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

from pcpp import Preprocessor
from pcpp.parser import Macro, trigraph

from . import cplusplus, standins
from .errors import CImportError
from .sourcefile import read_bytes

INCLUDE_DIR = Path(__file__).resolve().parent / "include"
#: Characters of preprocessed text the importer writes at most.
MAX_OUTPUT = 20_000_000
#: Tokens that macro expansion may produce in one program, counted over every expansion, nested ones
#: included.  The largest of 45 real programs (tests/c_programs, tests/c_corpus) produces 1,366; a macro
#: bomb (``#define a1 a0 a0`` ... ``#define a39 a38 a38``) stops here in under a second and a few MB.
MAX_EXPANSION = 100_000
#: Files that may be opened, the program included (a header that includes itself stops here).
MAX_INCLUDES = 200

#: The target the program is read for, whatever system the tutor runs on: Linux, freeglut, C99.
PREDEFINED = {
    "__STDC__": "1", "__STDC_VERSION__": "199901L", "__STDC_HOSTED__": "1",
    "__linux__": "1", "__linux": "1", "__gnu_linux__": "1", "__unix__": "1", "__unix": "1",
    "__DATE__": '"Jan  1 1970"', "__TIME__": '"00:00:00"',  # the program's first frame is t = 0
}
#: GL's, GLU's, GLUT's and GLEW's headers by file name: found in whatever folder a program names them
#: (``<glut.h>``, ``"Dependencies\\glew\\glew.h"``, a copy beside the program); the importer's own answer them.
GL_HEADER_NAMES = {"gl.h": "GL/gl.h", "glu.h": "GL/glu.h", "glut.h": "GL/glut.h", "freeglut.h": "GL/freeglut.h",
                   "freeglut_std.h": "GL/freeglut_std.h", "freeglut_ext.h": "GL/freeglut_ext.h", "glew.h": "GL/glew.h",
                   "glext.h": "GL/glext.h", "freeglut_ucall.h": "GL/freeglut_ucall.h"}
#: Headers read as empty, with a notice: Visual Studio's precompiled headers.
EMPTY_WITH_NOTICE = ("stdafx.h", "pch.h")
_CPP_HEADERS = {"iostream", "cmath", "cstdlib", "cstdio", "cstring", "string", "vector", "fstream", "sstream",
                "iomanip", "algorithm", "ctime", "climits", "cassert", "cfloat", "map", "list", "memory"}
_DROPPED_DIRECTIVES = ("pragma", "ident", "sccs")
_REFUSED_DIRECTIVES = ("include_next", "import", "embed")


@dataclass(frozen=True)
class Preprocessed:
    text: str  #: the program after preprocessing, with ``#line`` markers
    source: str  #: the program itself, decoded, line ends as LF
    warnings: tuple[str, ...] = ()


def read_source(path: Path, shown: str, line: int = 0, what: str = "") -> str:
    """The text of a regular file, decoded (see the module's docstring); refused with one line otherwise
    (:func:`.sourcefile.read_bytes`: the type checked before it is opened, the size bounded).

    ``shown``/``line`` name where the file was asked for (the program itself: line 0); ``what``
    (``#include "x.h"``) starts the message of an include."""
    data = read_bytes(path, shown, line, lead=f"{what}: " if what else "")
    return decode(data, shown if not what else _include_name(what))


def decode(data: bytes, shown: str) -> str:
    """UTF-8 (its BOM dropped), UTF-16 with a BOM, else GBK (Chinese Windows' code page 936); LF line ends."""
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        encodings = ("utf-16",)
    elif data.startswith(b"\xef\xbb\xbf"):
        data, encodings = data[3:], ("utf-8",)
    else:
        encodings = ("utf-8", "gbk")
    first_error = None
    for encoding in encodings:
        try:
            text = data.decode(encoding)
            break
        except UnicodeDecodeError as e:
            first_error = first_error or e
    else:
        at = first_error.start
        line = data.count(b"\n", 0, at) + 1
        names = " nor ".join({"utf-8": "UTF-8", "gbk": "GBK", "utf-16": "UTF-16"}[e] for e in encodings)
        raise CImportError(shown, line, f"the file is neither {names} text (byte 0x{data[at]:02X}); "
                                        "save it as UTF-8" if len(encodings) > 1 else
                           f"the file is not {names} text as its byte-order mark says (byte 0x{data[at]:02X})")
    return text.replace("\r\n", "\n").replace("\r", "\n")


def _include_name(what: str) -> str:
    return what.split(" ", 1)[1].strip('"<> ') if " " in what else what


def strip_comments(text: str) -> str:
    """C and C++ comments replaced by a space (newlines kept, so line numbers stay),
    string and character literals left alone."""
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


_DIGRAPH_DIRECTIVE = re.compile(r"^([ \t]*)%:", re.M)


def _prepared(text: str) -> str:
    """Comments out, and a digraph ``%:`` that starts a directive read as ``#``."""
    return _DIGRAPH_DIRECTIVE.sub(r"\1#", strip_comments(text))


def _standins() -> dict[str, str]:
    """The importer's headers: lower-case name with ``/`` -> the name in ``include/``."""
    return {p.relative_to(INCLUDE_DIR).as_posix().lower(): p.relative_to(INCLUDE_DIR).as_posix()
            for p in INCLUDE_DIR.rglob("*.h")}


def _header_key(name: str) -> str:
    """A header's name as the importer looks it up: any case, ``\\`` as ``/``, no spaces round it."""
    return re.sub(r"/+", "/", name.strip().replace("\\", "/")).lower()


def known_headers() -> set[str]:
    return set(_standins().values())


@dataclass
class _Include:
    path: Path
    shown: str
    notice: str = ""


@dataclass
class _Reader:
    """Where each #include may lead: the importer's stand-ins and the program's own folder."""

    folder: Path
    standins: dict[str, str] = field(default_factory=_standins)
    cplusplus: bool = False  #: a C++ program: its standard headers are the stand-ins of include/cxx/

    def resolve(self, spelled: str, angle: bool, here: Path, shown: str, line: int) -> _Include:
        what = _spelling(spelled, angle)
        key = _header_key(spelled)
        if key in EMPTY_WITH_NOTICE:
            return _Include(INCLUDE_DIR / "tutor_empty.h", key,
                            f"{shown}:{line}: warning: {what}: Visual Studio's precompiled header, read as empty")
        name = self.standins.get(key) or GL_HEADER_NAMES.get(key.rsplit("/", 1)[-1])
        if name is not None:
            return _Include(INCLUDE_DIR / name, name)
        if self.cplusplus and cplusplus.header(key) is not None:
            return _Include(cplusplus.header(key), f"<{key}>")
        outside = False
        if not angle:
            local, outside = self._local(spelled, here)
            if local is not None:
                return _Include(local, local.relative_to(self.folder).as_posix())
        if key in _CPP_HEADERS and self.cplusplus:
            why = "a C++ library header the importer does not have: docs/import-c.md lists those it reads"
        elif key in _CPP_HEADERS:
            why = "a C++ header: import-c reads C"
        elif angle:
            why = "the importer has no such header"
        elif outside:
            why = "outside the program's folder"
        else:
            why = "no such file in the program's folder"
        raise CImportError(shown, line, f"{what}: refused ({why}); the importer reads only GL/GLU/GLUT, a few C "
                                        "library headers and files of the program's own folder")

    def _local(self, spelled: str, here: Path) -> tuple[Path | None, bool]:
        """(the file of the program's folder that ``"spelled"`` names, or None; whether it points outside)."""
        name = spelled.strip().replace("\\", "/")
        parts = [p for p in name.split("/") if p not in ("", ".")]
        if not parts or name.startswith("/") or ":" in name or ".." in parts:
            return None, True
        outside = False
        for base in (here, self.folder):
            path = _case_insensitive(base, parts)
            try:
                if path is not None:
                    if path.resolve().is_relative_to(self.folder):
                        return path.resolve(), False
                    outside = True  # a link that leads out of the folder
            except OSError:
                return None, False
        return None, outside


def _case_insensitive(base: Path, parts: list[str]) -> Path | None:
    """``base/parts``, each part matched exactly or else by its one case-insensitive match (a program
    written on Windows names ``"Model.h"`` for ``model.h``); None when there is none."""
    path = base
    for part in parts:
        exact = path / part
        if os.path.lexists(exact):
            path = exact
            continue
        try:
            matches = [e for e in os.listdir(path) if e.lower() == part.lower()]
        except OSError:
            return None
        if len(matches) != 1:
            return None
        path = path / matches[0]
    return path


def _spelling(spelled: str, angle: bool) -> str:
    """``#include <name>`` or ``#include "name"`` as the program wrote it, for a message."""
    name = _one_line(spelled)
    return f"#include <{name}>" if angle else f'#include "{name}"'


def _one_line(text: str, most: int = 120) -> str:
    """``text`` for a one-line message: its whitespace (line splices too) as single spaces, cut at ``most``."""
    text = " ".join(text.replace("\\\n", " ").split())
    return text if len(text) <= most else text[: most - 3] + "..."


class _Sink:
    """A text stream that refuses to hold more than MAX_OUTPUT characters."""

    def __init__(self, shown: str):
        self.parts: list[str] = []
        self.size = 0
        self.shown = shown

    def write(self, s: str) -> None:
        self.size += len(s)
        if self.size > MAX_OUTPUT:
            raise CImportError(self.shown, 0, f"the preprocessed program is over {MAX_OUTPUT:,} characters "
                                              "(the preprocessor's output limit)")
        self.parts.append(s)


class _Preprocessor(Preprocessor):
    """pcpp with the importer's includes, directives, errors and limits."""

    def __init__(self, reader: _Reader, shown: str):
        super().__init__()
        self.reader, self.shown = reader, shown
        self.notices: list[str] = []
        self.expanded = 0
        self.opened = 1
        self.paths: dict[str, Path] = {}  # shown name of each file read -> its path
        self.line_directive = "#line"
        self.standins_fast = True  # the GL/GLU/freeglut stand-ins read by standins.py (False: by pcpp, for tests)
        self.rewrite_paths = []  # files are named as the importer names them, never by the working folder
        for name in ("__DATE__", "__TIME__", "__PCPP__"):
            self.macros.pop(name, None)
        for name, value in PREDEFINED.items():
            self.define(f"{name} {value}")

    # -- errors and directives ------------------------------------------------------------------

    def on_error(self, file, line, msg):
        msg = _one_line(str(msg), 200) or "preprocessor error"  # pcpp's messages may hold newlines
        raise CImportError(file or self.shown, line or 0, msg[0].lower() + msg[1:])

    def define(self, tokens):
        if not isinstance(tokens, str) and not self.tokenstrip(list(tokens)):
            d = self.lastdirective
            raise CImportError(d.source or self.shown, d.lineno, "#define without a macro name")
        return super().define(tokens)

    def on_directive_unknown(self, directive, toks, ifpassthru, precedingtoks):
        name, rest = directive.value, _one_line("".join(t.value for t in toks))
        where = (directive.source or self.shown, directive.lineno)
        if name in _DROPPED_DIRECTIVES:
            return True
        if name == "line":
            return None  # passed on: pycparser reads it
        if name == "error":
            raise CImportError(*where, f"#error {rest}")
        if name == "warning":
            self.notices.append(f"{where[0]}:{where[1]}: warning: #warning {rest}")
            return True
        if name in _REFUSED_DIRECTIVES:
            raise CImportError(*where, f"#{name} {rest}: refused (only #include of GL/GLU/GLUT, a few C library "
                                       "headers and the program's folder)")
        raise CImportError(*where, f"#{name}: not a preprocessing directive")

    # -- limits -----------------------------------------------------------------------------------

    def expand_macros(self, tokens, expanding_from=[]):  # noqa: B006 - pcpp's own signature
        out = super().expand_macros(tokens, expanding_from)
        if expanding_from:
            self.expanded += len(out)
            if self.expanded > MAX_EXPANSION:
                source = getattr(tokens[0], "source", None) if tokens else None
                raise CImportError(source or self.shown, self.linemacro,
                                   f"macro {expanding_from[0]} expands to over {MAX_EXPANSION:,} tokens "
                                   "(the preprocessor's expansion-size limit)")
        return out

    # -- includes -----------------------------------------------------------------------------------

    def include(self, tokens, original_line):
        directive = self.lastdirective
        shown, line = directive.source or self.shown, directive.lineno
        tokens = self.tokenstrip(list(tokens))
        if tokens and tokens[0].value == "<" and tokens[-1].value == ">":
            spelled, angle = "".join(t.value for t in tokens[1:-1]), True
        elif len(tokens) == 1 and tokens[0].type == self.t_STRING and tokens[0].value.startswith('"'):
            spelled, angle = tokens[0].value[1:-1], False
        else:
            text = _one_line("".join(t.value for t in tokens))
            raise CImportError(shown, line, f"#include {text}: refused (not <name> or \"name\")")
        here = self.paths.get(shown, self.reader.folder / "x").parent
        target = self.reader.resolve(spelled, angle, here, shown, line)
        if target.shown in self.include_once:
            return
        self.opened += 1
        if self.opened > MAX_INCLUDES:
            raise CImportError(shown, line, f"over {MAX_INCLUDES} files included (the preprocessor's include limit)")
        if target.notice and target.notice not in self.notices:
            self.notices.append(target.notice)
        fast = standins.read(target.path) if self.standins_fast and target.path.parent == INCLUDE_DIR / "GL" else None
        if fast is not None:  # a generated GL/GLU/freeglut stand-in: read without pcpp's per-token work
            yield from self._standin(target.shown, fast)
            return
        what = _spelling(spelled, angle)
        text = _prepared(read_source(target.path, shown, line, what))
        self.paths[target.shown] = target.path
        yield from self.parsegen(text, target.shown, target.shown)

    def _standin(self, name: str, fast: standins.StandIn):
        """A generated stand-in (standins.py): its macros defined, its types passed on, its includes followed,
        in its order; nothing when its guard is defined (it was included)."""
        if fast.guard in self.macros:
            return
        self.macros[fast.guard] = Macro(fast.guard, [])
        for kind, value in fast.items:
            if kind == "macros":
                self.macros.update(standins.macros(self, value, name))
            elif kind == "text":
                yield from self.parsegen(value, name, name)
            else:
                path = INCLUDE_DIR / value
                sub = standins.read(path) if path.parent == INCLUDE_DIR / "GL" else None
                if sub is not None:
                    yield from self._standin(value, sub)
                elif value not in self.include_once:
                    self.paths[value] = path
                    yield from self.parsegen(_prepared(read_source(path, name, 0, f"#include <{value}>")), value, value)


_IDENTIFIER = re.compile(r"\b[A-Za-z_]\w*")
_LINE_MACROS = {"__LINE__", "__COUNTER__"}


def _split_tail(text: str) -> tuple[str, list[str], int]:
    """(the program up to the end of its last directive; the lines after it, trigraphs replaced as pcpp
    replaces them; the line number of the first of those)."""
    lines = text.split("\n")
    last, continued = -1, False
    for k, line in enumerate(lines):
        if continued or line.lstrip().startswith("#"):
            last, continued = k, line.endswith("\\")
    return "\n".join(lines[: last + 1]) + "\n", trigraph("\n".join(lines[last + 1 :])).split("\n"), last + 2


def _plain_tail(pp: "_Preprocessor", tail: list[str], first_line: int, marker: str) -> str | None:
    """The lines after the last directive as pcpp would write them, without pcpp's per-token work: a
    line that names no macro is itself, a line that does has its object-like macros expanded.  None
    (pcpp must read them) when that is not exact: a function-like macro is defined (its call may span
    lines), a line is spliced, or __LINE__ is used."""
    if any(m.arglist is not None for m in pp.macros.values()):
        return None
    out = [f'#line {first_line} "{marker}"']
    for n, line in enumerate(tail, first_line):
        names = set(_IDENTIFIER.findall(line))
        if line.endswith("\\") or names & _LINE_MACROS:
            return None
        if not names.isdisjoint(pp.macros):
            tokens = pp.tokenize(line)
            for t in tokens:
                t.lineno, t.source = n, marker
            pp.linemacro = n
            line = "".join(t.value for t in pp.expand_macros(tokens))
        out.append(line)
    return "\n".join(out) + "\n"


def preprocess(path: Path, shown: str, *, fast: bool = True, standins_fast: bool = True) -> Preprocessed:
    """The program after preprocessing (``#line`` markers name ``shown``), read only as the module says.

    pcpp reads the program up to its last directive; after it, the lines pcpp would give back as they are
    (most of a generated program's arrays) are passed on by :func:`_plain_tail` (pcpp costs about 8 us a
    token).  ``fast=False`` has pcpp read all of it (the tests compare the two); ``standins_fast=False`` has pcpp
    read the GL/GLU/freeglut stand-ins too, prototypes and all (standins.py; the tests compare the two)."""
    path = Path(path)
    source = read_source(path, shown)
    marker = shown.replace("\\", "/").replace('"', "")
    pp = _Preprocessor(_Reader(path.resolve().parent, cplusplus=cplusplus.is_cplusplus(path.name)), marker)
    pp.standins_fast = standins_fast
    pp.paths[marker] = path.resolve()
    sink = _Sink(shown)
    collecting = gc.isenabled()
    gc.disable()  # pcpp makes many small objects and few cycles: the collector's passes cost a third of its time
    try:
        pp.ignore = {}
        text = _prepared(source)
        head, tail, first_line = _split_tail(text) if fast else (text, [], 0)
        pp.parser = pp.parsegen(head, marker, marker)  # pcpp's parse() would name it by its absolute path
        pp.write(sink)
        if tail:
            plain = _plain_tail(pp, tail, first_line, marker)
            if plain is not None:
                sink.write(plain)
            else:  # the same macros go on to the rest: the lines before it stand in as empty lines
                pp.parser = pp.parsegen("\n" * (first_line - 1) + "\n".join(tail), marker, marker)
                pp.write(sink)
    except CImportError as e:
        # errors inside the program are named as the caller names it
        raise CImportError(shown if e.program == marker else e.program, e.line, e.what) from None
    except RecursionError:
        raise CImportError(shown, pp.linemacro, "nested too deeply to preprocess") from None
    except Exception as e:  # noqa: BLE001 - a case pcpp itself does not handle: still one line, never a traceback
        d = pp.lastdirective
        where = (d.source or marker, d.lineno) if d is not None else (marker, 0)
        raise CImportError(shown if where[0] == marker else where[0], where[1],
                           f"the preprocessor cannot read this ({type(e).__name__}: {e})") from None
    finally:
        if collecting:
            gc.enable()
    return Preprocessed("".join(sink.parts), source, tuple(pp.notices))
