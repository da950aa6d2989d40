"""import-c's C++ lowering (:mod:`.cplusplus`): its tokens, and what every pass shares."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..scene.numtext import parse_int
from .errors import CImportError

if TYPE_CHECKING:
    from .cxx_classes import Class


@dataclass(slots=True)
class Tok:
    text: str
    kind: str  #: "id", "num", "str", "op", "raw" (a directive line passed on)
    file: str
    line: int


TOKEN = re.compile(r"""
    (?P<ws>[ \t\f\v\r]+)
  | (?P<str>(?:u8|[uUL])?"(?:[^"\\\n]|\\.)*"|(?:u8|[uUL])?'(?:[^'\\\n]|\\.)*')
  | (?P<num>\.?\d(?:[eEpP][+-]|[\w.'])*)
  | (?P<id>[A-Za-z_$][\w$]*)
  | (?P<op>::|->|<<=|>>=|\.\.\.|[-+*/%&|^!=<>]=|&&|\|\||\+\+|--|<<|>>|\#\#|\S)
""", re.X)
_MARKER = re.compile(r'#\s*(?:line\s+)?(\d+)(?:\s+"((?:[^"\\]|\\.)*)")?')


def tokens(text: str, first_file: str) -> list[Tok]:
    """The tokens of preprocessed ``text``, each with the file and line its ``#line`` markers give it."""
    out: list[Tok] = []
    file, line = first_file, 1
    for raw in text.split("\n"):
        stripped = raw.lstrip()
        if stripped.startswith("#"):
            m = _MARKER.match(stripped)
            if m:
                line = parse_int(m.group(1), 0)  # the preprocessor's own marker (preprocess.py checked #line)
                file = m.group(2) if m.group(2) is not None else file
                continue
            out.append(Tok(stripped, "raw", file, line))
        else:
            for m in TOKEN.finditer(raw):
                if m.lastgroup != "ws":
                    out.append(Tok(m.group(), m.lastgroup, file, line))
        line += 1
    return out


def text_of(toks: list[Tok]) -> str:
    """The tokens as text, each on its own file's line (a ``#line`` marker where the position jumps)."""
    out: list[str] = []
    file, line = None, 0
    for t in toks:
        if t.file != file or t.line < line or t.line - line > 8:
            out.append(f'\n#line {t.line} "{t.file}"\n')
            file, line = t.file, t.line
        elif t.line > line:
            out.append("\n" * (t.line - line))
            line = t.line
        if t.kind == "raw":
            out.append(f"\n{t.text}\n")
            file = None
            continue
        out.append(t.text)
        out.append(" ")
    out.append("\n")
    return "".join(out)


OPEN = {"(": ")", "[": "]", "{": "}"}


TYPE_WORDS = {"void", "char", "short", "int", "long", "float", "double", "signed", "unsigned", "_Bool", "bool"}


QUALIFIERS = {"const", "volatile", "static", "extern", "inline", "register", "struct", "enum", "unsigned",
               "signed", "long", "short"}
#: The standard library's names that only C++ has (after ``std::`` is dropped): used as a type, refused.


EXPR_BEFORE = {"(", ",", "=", "return", "[", "?", ":", "+", "-", "*", "/", "%", "<", ">", "<=", ">=", "==",
                "!=", "&&", "||", "!", "+=", "-=", "*=", "/=", "{", "<<", ">>", "&", "|", "^", "~"}


class Lowering:
    def __init__(self, toks: list[Tok], shown: str, marker: str):
        self.toks = toks
        self.shown, self.marker = shown, marker
        self.classes: dict[str, Class] = {}
        self.typedefs: set[str] = set()
        self.methods: dict[str, list[str]] = {}
        self.variables: dict[str, str | None] = {}
        self.temporaries: list[tuple[list[Tok], str, Tok]] = []  #: (type, variable, the token using it)

    def fail(self, t: Tok, what: str) -> CImportError:
        return CImportError(self.shown if t.file == self.marker else t.file, t.line, what)

    def cxx_name(self, name: str) -> str:
        """A lowered function's name as the program wrote it: ``Planet::draw``, ``Planet::Planet``."""
        cls, _, member = name.partition("__")
        if cls in self.classes and member:
            return f"{cls}::{cls if member == 'make' else member}"
        return name

    def refuse(self, t: Tok, construct: str) -> CImportError:
        return self.fail(t, f"C++ construct {construct} is not read (import-c reads C and the C++ subset in "
                            "docs/import-c.md)")


def match(toks: list[Tok], i: int) -> int:
    """The index of the bracket that closes the one at ``i`` (len(toks) when it is never closed)."""
    close, depth = OPEN[toks[i].text], 0
    opening = toks[i].text
    for j in range(i, len(toks)):
        x = toks[j].text
        if x == opening:
            depth += 1
        elif x == close:
            depth -= 1
            if depth == 0:
                return j
    return len(toks)


def split_top(toks: list[Tok], sep: str = ",") -> list[list[Tok]]:
    """``toks`` split at each ``sep`` outside brackets."""
    parts: list[list[Tok]] = [[]]
    depth = 0
    for t in toks:
        if t.text in OPEN:
            depth += 1
        elif t.text in (")", "]", "}"):
            depth -= 1
        if t.text == sep and depth == 0:
            parts.append([])
        else:
            parts[-1].append(t)
    return parts if parts != [[]] else []


def joined(parts: list[list[Tok]], at: Tok) -> list[Tok]:
    out: list[Tok] = []
    for k, p in enumerate(parts):
        if k:
            out.append(tok(",", at))
        out.extend(p)
    return out


def tok(text: str, at: Tok, kind: str = "op") -> Tok:
    return Tok(text, kind, at.file, at.line)


def toks_of(text: str, at: Tok) -> list[Tok]:
    return [tok(m.group(), at, m.lastgroup) for m in TOKEN.finditer(text) if m.lastgroup != "ws"]


def find(toks: list[Tok], i: int, text: str) -> int:
    """The first ``text`` at bracket depth 0 from ``i`` (len(toks) if none)."""
    depth = 0
    for j in range(i, len(toks)):
        x = toks[j].text
        if x in OPEN:
            depth += 1
        elif x in (")", "]", "}"):
            depth -= 1
        elif x == text and depth == 0:
            return j
    return len(toks)


def find_any(toks: list[Tok], i: int, texts: tuple[str, ...]) -> int:
    depth = 0
    for j in range(i, len(toks)):
        x = toks[j].text
        if x in texts and depth == 0:
            return j
        if x in OPEN:
            depth += 1
        elif x in (")", "]", "}"):
            depth -= 1
            if depth < 0:
                return j
    return len(toks)


def typeish(lo: Lowering, t: Tok) -> bool:
    return t.kind == "id" and (t.text in TYPE_WORDS or t.text in lo.typedefs or t.text in lo.classes or
                               t.text.startswith("GL") and t.text[2:3].islower())


def is_function(lo: Lowering, toks: list[Tok], k: int) -> bool:
    """Whether the name at ``toks[k]`` (after a type) declares a function: ``f(int x)``, ``f()``, ``f(...) {``."""
    if k + 1 >= len(toks) or toks[k + 1].text != "(":
        return False
    close = match(toks, k + 1)
    inside = toks[k + 2 : close]
    after = toks[close + 1].text if close + 1 < len(toks) else ";"
    return not inside or after == "{" or typeish(lo, inside[0]) or inside[0].text in ("const", "struct")


def arity(params: list[Tok]) -> int:
    parts = split_top(params)
    return 0 if not parts or len(parts) == 1 and [t.text for t in parts[0]] == ["void"] else len(parts)


def typedef_names(toks: list[Tok]) -> set[str]:
    """The names the program's typedefs declare."""
    names: set[str] = set()
    for i, t in enumerate(toks):
        if t.text == "typedef":
            end = find(toks, i, ";")
            ids = [u for u in toks[i:end] if u.kind == "id"]
            if ids:
                names.add(ids[-1].text)
    return names
