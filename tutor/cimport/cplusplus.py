"""The C++ that GLUT homework writes, lowered to the C that pycparser parses.

A ``.cpp`` program is preprocessed as a C one (its C++ headers are the
importer's stand-ins, ``include/cxx/``), then :func:`lower` rewrites the
preprocessed text, token by token (:func:`tokens`: a real tokenizer, so a
string or character constant is never touched), into C with the same meaning
for the first frame, keeping every token's file and line (``#line`` markers),
so that a later message still names the program's own line:

- ``using namespace std;`` and ``using std::x;`` are dropped, ``std::`` and a
  leading ``::`` too;
- ``bool``/``true``/``false``/``nullptr`` are ``_Bool``/``1``/``0``/``0``;
- ``static_cast<T>(e)`` (and ``const_``/``reinterpret_cast``) and the
  functional cast ``float(e)`` are the C cast ``((T)(e))``;
- ``cout << a << endl;`` (``cerr``, ``clog``) is ``(void)(a);``: the operands that
  may change something (a call, ``++``, an assignment) are evaluated, the others
  dropped, and the output is ignored; ``cin`` is input and is refused;
- a reference ``T &x`` (a parameter or a local bound to an object) is a pointer
  ``T *x``: its uses are ``(*x)``, the argument bound to it is ``&(arg)``;
- default arguments are dropped from the declaration and written into each
  call that leaves them out; functions overloaded by the number of their
  parameters are renamed ``f__N`` and each call picks by its count;
- a ``struct``/``class`` with member functions is a C structure and free
  functions ``CLASS__method(struct CLASS *this, ...)``: a member named inside
  is ``this->member``, ``obj.method(a)`` is ``CLASS__method(&(obj), a)``; a
  constructor is a function ``CLASS__make(...)`` returning the object (fields'
  initializers and the member-initializer list included); a global object's
  constructor runs at the start of ``main`` (before it, as in C++); a
  destructor is dropped (the first frame ends before any object dies).

Anything else that C lacks (templates, ``new``, operators, inheritance,
``std::vector``/``string``/streams, exceptions, namespaces, lambdas) stops the
import with one line, ``FILE:LINE: C++ construct X is not read``.  The pass is
linear in the program's tokens (a few passes over them), so the importer's
token limit bounds it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from .bounds import MAX_NESTING
from .errors import CImportError

#: File names read as C++ (with the C++ header stand-ins and this lowering).
SUFFIXES = (".cpp", ".cc", ".cxx", ".c++", ".hpp")
INCLUDE_DIR = Path(__file__).resolve().parent / "include" / "cxx"
#: The C++ standard headers the importer answers (include/cxx/: the C ones are their C headers).
HEADERS = ("iostream", "cmath", "cstdio", "cstdlib", "cstring", "cstddef", "cstdint", "ctime", "climits",
           "cfloat", "cassert", "cctype", "string", "vector", "algorithm", "iomanip", "fstream", "sstream")


def is_cplusplus(name: str) -> bool:
    return name.lower().endswith(SUFFIXES)


def header(key: str) -> Path | None:
    """The stand-in of a C++ standard header (``key``: its lower-case name), or None."""
    return INCLUDE_DIR / key if key in HEADERS else None


# -- tokens ------------------------------------------------------------------------------------------

@dataclass(slots=True)
class Tok:
    text: str
    kind: str  #: "id", "num", "str", "op", "raw" (a directive line passed on)
    file: str
    line: int


_TOKEN = re.compile(r"""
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
                line = int(m.group(1))
                file = m.group(2) if m.group(2) is not None else file
                continue
            out.append(Tok(stripped, "raw", file, line))
        else:
            for m in _TOKEN.finditer(raw):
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


# -- helpers -----------------------------------------------------------------------------------------

_OPEN = {"(": ")", "[": "]", "{": "}"}
_TYPE_WORDS = {"void", "char", "short", "int", "long", "float", "double", "signed", "unsigned", "_Bool", "bool"}
_QUALIFIERS = {"const", "volatile", "static", "extern", "inline", "register", "struct", "enum", "unsigned",
               "signed", "long", "short"}
#: The standard library's names that only C++ has (after ``std::`` is dropped): used as a type, refused.
_LIBRARY_TYPES = {"string", "vector", "map", "list", "set", "deque", "array", "pair", "ifstream", "ofstream",
                  "fstream", "stringstream", "istringstream", "ostringstream", "thread", "unique_ptr",
                  "shared_ptr", "queue", "stack", "unordered_map"}
_REFUSED_WORDS = {"template": "templates", "typename": "templates", "new": "new (dynamic memory)",
                  "delete": "delete (dynamic memory)", "operator": "operator overloading",
                  "try": "exceptions", "catch": "exceptions", "throw": "exceptions", "namespace": "namespaces",
                  "friend": "friend declarations", "virtual": "virtual functions", "auto": "auto (type deduction)",
                  "decltype": "decltype", "typeid": "typeid", "dynamic_cast": "dynamic_cast",
                  "constexpr": "constexpr", "mutable": "mutable", "explicit": None, "this": None,
                  "public": None, "private": None, "protected": None, "class": None}
_MANIPULATORS = {"endl", "flush", "ends", "fixed", "scientific", "left", "right", "hex", "dec", "oct",
                 "boolalpha", "noboolalpha", "showpoint", "setw", "setprecision", "setfill"}
_STREAMS = {"cout", "cerr", "clog", "wcout"}
_EXPR_BEFORE = {"(", ",", "=", "return", "[", "?", ":", "+", "-", "*", "/", "%", "<", ">", "<=", ">=", "==",
                "!=", "&&", "||", "!", "+=", "-=", "*=", "/=", "{", "<<", ">>", "&", "|", "^", "~"}


class _Lowering:
    def __init__(self, toks: list[Tok], shown: str, marker: str):
        self.toks = toks
        self.shown, self.marker = shown, marker
        self.classes: dict[str, _Class] = {}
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
    close, depth = _OPEN[toks[i].text], 0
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
        if t.text in _OPEN:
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
            out.append(_new(",", at))
        out.extend(p)
    return out


def _new(text: str, at: Tok, kind: str = "op") -> Tok:
    return Tok(text, kind, at.file, at.line)


def _news(text: str, at: Tok) -> list[Tok]:
    return [_new(m.group(), at, m.lastgroup) for m in _TOKEN.finditer(text) if m.lastgroup != "ws"]


def _is_open(t: Tok) -> bool:
    return t.text in _OPEN


# -- pass 1: names, keywords, casts, output statements ----------------------------------------------

def _words(lo: _Lowering, toks: list[Tok]) -> list[Tok]:
    out: list[Tok] = []
    i, n = 0, len(toks)
    drop_close: set[int] = set()
    while i < n:
        t = toks[i]
        x = t.text
        nxt = toks[i + 1].text if i + 1 < n else ""
        if i in drop_close:
            i += 1
            continue
        if t.kind == "id":
            if x == "using":
                end = _find(toks, i, ";")
                if any(u.text == "=" for u in toks[i:end]):
                    raise lo.refuse(t, "using X = ... (a type alias)")
                i = end + 1
                continue
            if x == "std" and nxt == "::":
                i += 2
                continue
            if x == "extern" and i + 1 < n and toks[i + 1].text in ('"C"', '"C++"'):
                if i + 2 < n and toks[i + 2].text == "{":
                    drop_close.add(match(toks, i + 2))
                    i += 3
                else:
                    i += 2
                continue
            if x in _REFUSED_WORDS and _REFUSED_WORDS[x] is not None:
                raise lo.refuse(t, _REFUSED_WORDS[x])
            if x == "cin" or x == "getline" and nxt == "(" and i + 2 < n and toks[i + 2].text == "cin":
                raise lo.fail(t, "cin >> reads input at run time: refused (the scene must be known at start-up)")
            if x in _LIBRARY_TYPES and (nxt == "<" or i + 1 < n and toks[i + 1].kind == "id") and \
                    (not out or out[-1].text not in (".", "->")):
                raise lo.refuse(t, f"std::{x}")
            if x in ("static_cast", "const_cast", "reinterpret_cast"):
                out.extend(_cxx_cast(lo, toks, i))
                i = _cast_end(lo, toks, i) + 1
                continue
            if x in _STREAMS and nxt == "<<":
                end = _find(toks, i, ";")
                out.extend(_output(toks[i + 2 : end], t))
                i = end
                continue
            replaced = {"bool": "_Bool", "true": "1", "false": "0", "nullptr": "0"}.get(x)
            if replaced is not None:
                out.append(Tok(replaced, "num" if replaced != "_Bool" else "id", t.file, t.line))
                i += 1
                continue
        if x == "::" and (not out or out[-1].kind != "id"):
            i += 1  # ::name, the global one
            continue
        out.append(t)
        i += 1
    return out


def _find(toks: list[Tok], i: int, text: str) -> int:
    """The first ``text`` at bracket depth 0 from ``i`` (len(toks) if none)."""
    depth = 0
    for j in range(i, len(toks)):
        x = toks[j].text
        if x in _OPEN:
            depth += 1
        elif x in (")", "]", "}"):
            depth -= 1
        elif x == text and depth == 0:
            return j
    return len(toks)


def _cast_end(lo: _Lowering, toks: list[Tok], i: int) -> int:
    if i + 1 >= len(toks) or toks[i + 1].text != "<":
        raise lo.refuse(toks[i], toks[i].text)
    j = i + 2
    while j < len(toks) and toks[j].text != ">":
        j += 1
    if j + 1 >= len(toks) or toks[j + 1].text != "(":
        raise lo.refuse(toks[i], toks[i].text)
    return match(toks, j + 1)


def _cxx_cast(lo: _Lowering, toks: list[Tok], i: int) -> list[Tok]:
    """``static_cast<T>(e)`` as ``((T)(e))``."""
    end = _cast_end(lo, toks, i)
    j = i + 2
    while toks[j].text != ">":
        j += 1
    t = toks[i]
    return [_new("(", t), _new("(", t), *toks[i + 2 : j], _new(")", t), _new("(", t), *toks[j + 2 : end],
            _new(")", t), _new(")", t)]


def _output(operands: list[Tok], at: Tok) -> list[Tok]:
    """``cout << a << b`` (after ``cout <<``) as ``(void)(a), (void)(b)``: evaluated, the output ignored."""
    out: list[Tok] = []
    plain = [t for k, t in enumerate(operands) if not (t.text == "std" and k + 1 < len(operands) and
                                                         operands[k + 1].text == "::" or t.text == "::")]
    for part in split_top(plain, "<<"):
        if not part or part[0].text in _MANIPULATORS and (len(part) == 1 or part[1].text == "(") or \
                not _side_effects(part):
            continue
        if out:
            out.append(_new(",", part[0]))
        out.extend([_new("(", part[0]), _new("void", part[0], "id"), _new(")", part[0]), _new("(", part[0]),
                    *part, _new(")", part[0])])
    return out


_ASSIGNMENTS = {"=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>=", "++", "--"}


def _side_effects(part: list[Tok]) -> bool:
    """Whether an output operand may change something (an assignment, ``++``, a call): only those are
    evaluated (``cout << argv[1]`` prints what the import cannot know and changes nothing)."""
    return any(t.text in _ASSIGNMENTS or t.kind == "id" and k + 1 < len(part) and part[k + 1].text == "("
               for k, t in enumerate(part))


# -- pass 2: classes ------------------------------------------------------------------------------------

@dataclass
class _Method:
    name: str  #: the C++ name (the class's name for a constructor)
    ret: list[Tok]
    params: list[Tok]
    body: list[Tok] | None  #: with its braces; None: declared only (defined outside the class)
    inits: list[Tok] = field(default_factory=list)  #: a constructor's member-initializer list
    ctor: bool = False


@dataclass
class _Class:
    name: str
    fields: dict[str, str | None] = field(default_factory=dict)  #: name -> its class (None: not a class)
    field_inits: list[tuple[str, list[Tok]]] = field(default_factory=list)
    methods: dict[str, _Method] = field(default_factory=dict)
    ctors: list[_Method] = field(default_factory=list)

    @property
    def constructed(self) -> bool:
        return bool(self.ctors or self.field_inits)

    @property
    def trivial(self) -> bool:
        """Whether making an object without arguments does nothing (no constructor, or an empty one)."""
        empty = [c for c in self.ctors if _arity(c.params) == 0 and not c.inits and c.body is not None and
                 len(c.body) == 2]
        return not self.field_inits and (not self.ctors or bool(empty))


def _classes(lo: _Lowering, toks: list[Tok]) -> list[Tok]:
    """Each ``struct``/``class`` with member functions as a C structure and free functions; the methods
    defined outside a class (``void C::m() {...}``) too."""
    # the names first: a class's body may name a class defined after it
    for i, t in enumerate(toks[:-2]):
        if t.text in ("struct", "class") and toks[i + 1].kind == "id" and toks[i + 2].text in ("{", ":"):
            lo.classes.setdefault(toks[i + 1].text, _Class(toks[i + 1].text))
    out: list[Tok] = []
    i, n = 0, len(toks)
    depth = 0
    while i < n:
        t = toks[i]
        if t.text in ("struct", "class") and out and out[-1].text == "enum":
            raise lo.refuse(t, f"enum {t.text} (a scoped enumeration)")
        if t.text in ("struct", "class") and i + 2 < n and toks[i + 1].kind == "id" and \
                toks[i + 2].text in ("{", ":"):
            if toks[i + 2].text == ":":
                raise lo.refuse(toks[i + 2], f"{t.text} {toks[i + 1].text} : base (inheritance)")
            i = _class(lo, toks, i, out, typedef=bool(out) and out[-1].text == "typedef")
            continue
        if t.text == "class":
            raise lo.refuse(t, "class (this form)")
        if depth == 0 and t.kind == "id" and t.text in lo.classes and i + 2 < n and toks[i + 1].text == "::":
            i = _outside_method(lo, toks, i, out)
            continue
        if t.text in ("public", "private", "protected") and i + 1 < n and toks[i + 1].text == ":":
            raise lo.refuse(t, f"{t.text}: outside a class")
        depth += t.text == "{"
        depth -= t.text == "}"
        out.append(t)
        i += 1
    return out


def _class(lo: _Lowering, toks: list[Tok], i: int, out: list[Tok], typedef: bool) -> int:
    """Lower the class at ``toks[i]`` (``struct``/``class``) into ``out``; the index after it."""
    name_tok = toks[i + 1]
    cls = lo.classes[name_tok.text]
    open_at = i + 2
    close_at = match(toks, open_at)
    if close_at >= len(toks):
        raise lo.fail(name_tok, f"{toks[i].text} {cls.name}: its '}}' is missing")
    fields: list[Tok] = []
    j = open_at + 1
    while j < close_at:
        t = toks[j]
        if t.text in ("public", "private", "protected") and toks[j + 1].text == ":":
            j += 2
            continue
        if t.text == ";":
            j += 1
            continue
        j = _member(lo, cls, toks, j, close_at, fields)
    end = _find(toks, close_at + 1, ";")
    declarators = toks[close_at + 1 : end]
    at = toks[i]
    if typedef or not cls.methods and not cls.ctors:
        if not cls.methods and not cls.ctors and not cls.field_inits and not typedef:
            out.extend([toks[i] if toks[i].text == "struct" else _new("struct", at, "id"), name_tok,
                        toks[open_at], *fields, toks[close_at], _new(";", toks[close_at])])
            out.extend(_news(f"typedef struct {cls.name} {cls.name}", toks[close_at]))
            if declarators:
                out.extend([_new(";", toks[close_at]), _new(cls.name, toks[close_at], "id"), *declarators])
            return end
        if typedef and (cls.methods or cls.ctors):
            raise lo.refuse(at, f"typedef struct {cls.name} with member functions")
        out.extend([_new("struct", at, "id"), name_tok, toks[open_at], *fields, toks[close_at], *declarators])
        return end
    out.extend([_new("struct", at, "id"), name_tok, toks[open_at], *fields, toks[close_at], _new(";", at)])
    out.extend(_news(f"typedef struct {cls.name} {cls.name} ;", toks[close_at]))
    _class_functions(lo, cls, out, toks[close_at])
    if declarators:
        out.extend([_new(cls.name, toks[close_at], "id"), *declarators])
        return end
    return end + 1


def _member(lo: _Lowering, cls: _Class, toks: list[Tok], j: int, close_at: int, fields: list[Tok]) -> int:
    """Read one member at ``toks[j]``: a field (appended to ``fields``) or a member function."""
    k = j
    depth = 0
    paren = None
    while k < close_at:
        x = toks[k].text
        if x in ("(", "[") and depth == 0 and x == "(" and paren is None:
            paren = k
        if x in _OPEN:
            if x == "{" and depth == 0 and paren is not None:
                break
            depth += 1
        elif x in (")", "]", "}"):
            depth -= 1
        elif x in (";", "=") and depth == 0:
            break
        k += 1
    head = toks[j:paren] if paren is not None else []
    if paren is not None and (k >= close_at or toks[k].text != "=" or _is_function_head(head)):
        return _method(lo, cls, toks, j, paren, close_at)
    end = _find(toks, j, ";")
    decl = toks[j:end]
    if any(t.text == "static" for t in decl):
        raise lo.refuse(toks[j], f"a static member of {cls.name}")
    kept = _field_declaration(lo, cls, decl)
    fields.extend(kept)
    fields.append(toks[end])
    return end + 1


def _is_function_head(head: list[Tok]) -> bool:
    return bool(head) and head[-1].kind == "id"


def _field_declaration(lo: _Lowering, cls: _Class, decl: list[Tok]) -> list[Tok]:
    """A field declaration without its initializers (kept in ``cls.field_inits``); its names recorded."""
    type_end, named = 0, False
    while type_end < len(decl) and decl[type_end].kind == "id":
        word = decl[type_end].text
        if word in _QUALIFIERS or word in _TYPE_WORDS:
            named |= word in _TYPE_WORDS
        elif named:
            break
        else:
            named = True  # a type's name (a typedef, a class)
        type_end += 1
    base = [t.text for t in decl[:type_end] if t.text not in _QUALIFIERS]
    of_class = base[0] if base and base[0] in lo.classes else None
    out = list(decl[:type_end])
    for k, part in enumerate(split_top(decl[type_end:])):
        if k:
            out.append(_new(",", part[0]))
        eq = next((m for m, t in enumerate(part) if t.text == "="), None)
        names = [t for t in part[: eq] if t.kind == "id"]
        if any(t.text == "&" for t in part[:eq]):
            raise lo.refuse(part[0], f"a reference member of {cls.name}")
        if not names:
            raise lo.fail(part[0] if part else decl[0], f"a member of {cls.name} without a name")
        cls.fields[names[0].text] = of_class
        if eq is not None:
            cls.field_inits.append((names[0].text, part[eq + 1 :]))
        out.extend(part[:eq])
    return out


def _method(lo: _Lowering, cls: _Class, toks: list[Tok], j: int, paren: int, close_at: int) -> int:
    head = toks[j:paren]
    words = [t.text for t in head]
    if "static" in words:
        raise lo.refuse(head[0], f"a static member function of {cls.name}")
    if "~" in words:
        end = match(toks, paren)
        k = end + 1
        return match(toks, k) + 1 if k < close_at and toks[k].text == "{" else _find(toks, k, ";") + 1
    name = head[-1].text if head else ""
    ret = [t for t in head[:-1] if t.text not in ("inline", "explicit")]
    close = match(toks, paren)
    params = toks[paren + 1 : close]
    k = close + 1
    while k < close_at and toks[k].text in ("const", "override", "noexcept"):
        k += 1
    inits: list[Tok] = []
    if k < close_at and toks[k].text == ":":
        s = k + 1
        while k < close_at and toks[k].text != "{":
            k = match(toks, k) if toks[k].text == "(" and k > s else k
            k += 1
        inits = toks[s:k]
    if k < close_at and toks[k].text == "=":
        raise lo.refuse(toks[k], f"{name}() = ... (a pure, defaulted or deleted function)")
    if k < close_at and toks[k].text == "{":
        end = match(toks, k)
        body, after = toks[k : end + 1], end + 1
    else:
        body, after = None, _find(toks, k, ";") + 1
    _add_method(lo, cls, _Method(name, ret, params, body, inits, ctor=name == cls.name and not ret), head[-1])
    return after


def _add_method(lo: _Lowering, cls: _Class, m: _Method, at: Tok) -> None:
    if m.ctor:
        same = [c for c in cls.ctors if _arity(c.params) == _arity(m.params)]
        if same and same[0].body is None:
            same[0].body, same[0].inits = m.body, m.inits
            return
        if same:
            raise lo.refuse(at, f"two constructors of {cls.name} with {_arity(m.params)} parameters "
                                "(overloading by type)")
        cls.ctors.append(m)
        return
    if not m.ret:
        raise lo.fail(at, f"{cls.name}::{m.name} has no return type")
    old = cls.methods.get(m.name)
    if old is not None:
        if old.body is None and _arity(old.params) == _arity(m.params):
            old.body = m.body
            return
        raise lo.refuse(at, f"two member functions {cls.name}::{m.name} (overloaded member functions)")
    cls.methods[m.name] = m


def _arity(params: list[Tok]) -> int:
    parts = split_top(params)
    return 0 if not parts or len(parts) == 1 and [t.text for t in parts[0]] == ["void"] else len(parts)


def _outside_method(lo: _Lowering, toks: list[Tok], i: int, out: list[Tok]) -> int:
    """``RET C::m(params) {body}`` (the return type already in ``out``) or ``C::C(...) : inits {body}``."""
    cls = lo.classes[toks[i].text]
    k = i + 2
    destructor = k < len(toks) and toks[k].text == "~"
    k += destructor
    name = toks[k] if k < len(toks) else toks[i]
    if name.kind != "id" or k + 1 >= len(toks) or toks[k + 1].text != "(":
        raise lo.refuse(toks[i], f"{cls.name}::{name.text} (a static member)")
    ret: list[Tok] = []
    while out and (out[-1].kind == "id" or out[-1].text in ("*", "&")):
        ret.insert(0, out.pop())  # the return type, written again from the class's declaration
    close = match(toks, k + 1)
    params = toks[k + 2 : close]
    j = close + 1
    while j < len(toks) and toks[j].text in ("const", "override", "noexcept"):
        j += 1
    inits: list[Tok] = []
    if j < len(toks) and toks[j].text == ":":
        s = j + 1
        while j < len(toks) and toks[j].text != "{":
            j = match(toks, j) if toks[j].text == "(" else j
            j += 1
        inits = toks[s:j]
    if j >= len(toks) or toks[j].text != "{":
        raise lo.fail(name, f"{cls.name}::{name.text}: its body is missing")
    end = match(toks, j)
    if destructor:
        return end + 1
    ctor = name.text == cls.name
    m = _Method(name.text, ret, params, toks[j : end + 1], inits, ctor=ctor)
    target = next((c for c in cls.ctors if _arity(c.params) == _arity(params)), None) if ctor \
        else cls.methods.get(name.text)
    if target is None:
        raise lo.fail(name, f"{cls.name}::{name.text} is not declared in {cls.name}")
    target.body, target.inits = m.body, m.inits
    _emit_function(lo, cls, _Method(target.name, target.ret, params, m.body, m.inits, ctor), out, name)
    return end + 1


def _class_functions(lo: _Lowering, cls: _Class, out: list[Tok], at: Tok) -> None:
    """After the structure: a prototype of each member function and constructor, then those defined inside."""
    if cls.field_inits and not cls.ctors:
        cls.ctors.append(_Method(cls.name, [], [], [_new("{", at), _new("}", at)], ctor=True))
    for m in [*cls.ctors, *cls.methods.values()]:
        out.extend(_head(cls, m, m.params, at))
        out.append(_new(";", at))
    for m in [*cls.ctors, *cls.methods.values()]:
        if m.body is not None:
            _emit_function(lo, cls, m, out, at)


def _head(cls: _Class, m: _Method, params: list[Tok], at: Tok) -> list[Tok]:
    void = not params or [t.text for t in params] == ["void"]
    if m.ctor:
        return [_new(cls.name, at, "id"), _new(f"{cls.name}__make", at, "id"), _new("(", at),
                *(params if not void else [_new("void", at, "id")]), _new(")", at)]
    return [*m.ret, _new(f"{cls.name}__{m.name}", at, "id"), *_news(f"( struct {cls.name} * this", at),
            *([] if void else [_new(",", at), *params]), _new(")", at)]


def _emit_function(lo: _Lowering, cls: _Class, m: _Method, out: list[Tok], at: Tok) -> None:
    out.extend(_head(cls, m, m.params, at))
    body = m.body or []
    own = _declared(lo, m.params) | _declared(lo, body)
    inner = _member_body(lo, cls, body[1:-1], own)
    if not m.ctor:
        out.extend([body[0], *inner, body[-1]])
        return
    b = body[0]
    out.extend([b, *_news(f"struct {cls.name} __self ; struct {cls.name} * this = & __self ;", b)])
    for fname, init in cls.field_inits:
        out.extend([*_news(f"this -> {fname} = (", init[0] if init else b),
                    *_member_body(lo, cls, init, own), _new(")", b), _new(";", b)])
    for part in split_top(m.inits):
        if len(part) < 3 or part[0].kind != "id" or part[1].text not in ("(", "{"):
            raise lo.refuse(part[0] if part else b, "this member initializer")
        fname = part[0].text
        args = part[2:-1]
        of = cls.fields.get(fname, "?")
        if of == "?":
            raise lo.fail(part[0], f"{cls.name} has no member {fname} to initialize")
        value = [_new(of, part[0], "id"), _new("(", part[0]), *args, _new(")", part[0])] \
            if of is not None and lo.classes[of].constructed else [_new("(", part[0]), *args, _new(")", part[0])]
        out.extend([*_news(f"this -> {fname} =", part[0]), *_member_body(lo, cls, value, own), _new(";", part[0])])
    out.extend([*inner, *_news("return __self ;", body[-1]), body[-1]])


def _typeish(lo: _Lowering, t: Tok) -> bool:
    return t.kind == "id" and (t.text in _TYPE_WORDS or t.text in lo.typedefs or t.text in lo.classes or
                               t.text.startswith("GL") and t.text[2:3].islower())


def _declared(lo: _Lowering, toks: list[Tok]) -> set[str]:
    """Names that ``toks`` declare (a parameter or local: a name after a type, ``*`` or ``&``)."""
    names: set[str] = set()
    for k in range(1, len(toks)):
        if toks[k].kind != "id":
            continue
        p = k - 1
        while p > 0 and toks[p].text in ("*", "&", "const"):
            p -= 1
        if _typeish(lo, toks[p]) and (k + 1 >= len(toks) or toks[k + 1].text != "("):
            names.add(toks[k].text)
    return names


def _member_body(lo: _Lowering, cls: _Class, toks: list[Tok], own: set[str]) -> list[Tok]:
    """A member function's tokens with its class's members named through ``this``."""
    out: list[Tok] = []
    k = 0
    while k < len(toks):
        t = toks[k]
        prev = out[-1].text if out else ""
        nxt = toks[k + 1].text if k + 1 < len(toks) else ""
        if t.kind == "id" and prev not in (".", "->"):
            if t.text == "this" and nxt == "->" and k + 3 < len(toks) and toks[k + 3].text == "(" and \
                    toks[k + 2].text in cls.methods:
                t, k, nxt = toks[k + 2], k + 2, "("
            if t.text in cls.methods and nxt == "(" and t.text not in own:
                empty = k + 2 < len(toks) and toks[k + 2].text == ")"
                out.extend([_new(f"{cls.name}__{t.text}", t, "id"), _new("(", t), _new("this", t, "id")])
                if not empty:
                    out.append(_new(",", t))
                k += 2
                continue
            if t.text in cls.fields and t.text not in own:
                out.extend([_new("this", t, "id"), _new("->", t), t])
                k += 1
                continue
        out.append(t)
        k += 1
    return out


# -- pass 3: objects: declarations with a constructor, temporaries, member function calls ----------------

def _variables(lo: _Lowering, toks: list[Tok]) -> dict[str, str | None]:
    """Each name declared with a class type -> the class (None where two declarations disagree)."""
    found: dict[str, str | None] = {}
    for k, t in enumerate(toks):
        if t.kind == "id" and t.text in lo.classes and (k == 0 or toks[k - 1].text not in (".", "->")):
            j = k + 1
            while j < len(toks) and toks[j].text in ("*", "&", "const"):
                j += 1
            while j < len(toks) and toks[j].kind == "id":
                name = toks[j].text
                found[name] = t.text if found.get(name, t.text) == t.text else None
                j = _find_any(toks, j, (",", ";", ")"))
                if j >= len(toks) or toks[j].text != ",":
                    break
                j += 1
                while j < len(toks) and toks[j].text in ("*", "&"):
                    j += 1
    return found


def _find_any(toks: list[Tok], i: int, texts: tuple[str, ...]) -> int:
    depth = 0
    for j in range(i, len(toks)):
        x = toks[j].text
        if x in texts and depth == 0:
            return j
        if x in _OPEN:
            depth += 1
        elif x in (")", "]", "}"):
            depth -= 1
            if depth < 0:
                return j
    return len(toks)


def _receiver_start(toks: list[Tok], dot: int) -> int:
    """The first token of the postfix expression that ends just before ``toks[dot]``."""
    k = dot - 1
    while k >= 0:
        x = toks[k].text
        if x in (")", "]"):
            depth = 0
            while k >= 0:
                depth += toks[k].text in (")", "]")
                depth -= toks[k].text in ("(", "[")
                if depth == 0:
                    break
                k -= 1
            k -= 1
            continue
        if toks[k].kind == "id":
            if k > 0 and toks[k - 1].text in (".", "->"):
                k -= 2
                continue
            return k
        return k + 1
    return 0


def _class_of(lo: _Lowering, toks: list[Tok], start: int, dot: int, variables) -> str | None:
    """The class of the receiver ``toks[start:dot]`` (its first name's declared class, then its members')."""
    root = toks[start]
    cls = variables.get(root.text) if root.kind == "id" else None
    k = start + 1
    while cls is not None and k < dot:
        x = toks[k].text
        if x in ("[", "("):
            k = match(toks, k) + 1
            continue
        if x in (".", "->") and k + 1 < dot:
            cls = lo.classes[cls].fields.get(toks[k + 1].text)
            k += 2
            continue
        return None
    return cls


def _objects(lo: _Lowering, toks: list[Tok]) -> tuple[list[Tok], list[Tok]]:
    """(the program with objects lowered; the constructions of global objects, for the start of main)."""
    lo.variables = variables = _variables(lo, toks)
    lo.methods = methods = {}
    for cls in lo.classes.values():
        for m in cls.methods:
            methods.setdefault(m, []).append(cls.name)
    out: list[Tok] = []
    hoisted: list[Tok] = []
    depth = 0
    i, n = 0, len(toks)
    while i < n:
        t = toks[i]
        prev = out[-1].text if out else ";"
        nxt = toks[i + 1].text if i + 1 < n else ""
        if t.text in (".", "->") and i + 2 < n and toks[i + 1].text in methods and toks[i + 2].text == "(":
            i = _method_call(lo, toks, i, out, methods, variables)
            continue
        if t.text in ("struct", "union") and i + 2 < n and toks[i + 2].text == "{":
            close = match(toks, i + 2)  # a structure's fields: declarations, never objects made
            out.extend(toks[i : close + 1])
            i = close + 1
            continue
        if t.kind == "id" and t.text in lo.classes and lo.classes[t.text].constructed:
            if nxt in ("(", "{") and prev in _EXPR_BEFORE and prev != "{" or nxt == "(" and prev == "{":
                out.extend([_new(f"{t.text}__make", t, "id"), _new("(", toks[i + 1])])
                close = match(toks, i + 1)
                out.extend(toks[i + 2 : close])
                out.append(_new(")", toks[close] if close < n else t))
                i = close + 1
                continue
            if prev in (";", "{", "}", "const", "static") and i + 1 < n and toks[i + 1].kind == "id":
                if _is_function(lo, toks, i + 1):
                    out.extend(toks[i : i + 2])
                    i += 2
                    continue
                i = _declaration(lo, toks, i, out, hoisted if depth == 0 else None)
                continue
        depth += t.text == "{"
        depth -= t.text == "}"
        out.append(t)
        i += 1
    return out, hoisted


def _method_call(lo: _Lowering, toks: list[Tok], i: int, out: list[Tok], methods, variables) -> int:
    """``recv.m(args)`` (``toks[i]`` is the ``.``; ``recv`` already in ``out``) as ``C__m(&(recv), args)``."""
    name = toks[i + 1]
    start = _receiver_start(out + [toks[i]], len(out))
    receiver = out[start:]
    classes = methods[name.text]
    cls = classes[0] if len(classes) == 1 else _class_of(lo, out, start, len(out), variables)
    if cls is None:
        raise lo.refuse(name, f".{name.text}(): which class's {name.text} this calls (several classes have one)")
    del out[start:]
    close = match(toks, i + 2)
    args = toks[i + 3 : close]
    at = toks[i]
    out.extend([_new(f"{cls}__{name.text}", name, "id"), _new("(", at)])
    if at.text == "." and _is_call(receiver):
        # a call's result has no address: it is kept in a variable of its own (one a call site)
        temp = f"__temporary_{len(lo.temporaries)}"
        first = _new(temp, at, "id")
        lo.temporaries.append(([_new(cls, at, "id")], temp, first))
        out[-2:-1] = [_new("(", at), first, _new("=", at), *receiver, _new(",", at), out[-2]]
        out.extend([_new("&", at), _new(temp, at, "id")])
        close = match(toks, i + 2)
        args = toks[i + 3 : close]
        if args:
            out.append(_new(",", at))
            out.extend(_objects_inside(lo, args, methods, variables))
        out.extend([_new(")", toks[close] if close < len(toks) else at), _new(")", at)])
        return close + 1
    if at.text == ".":
        out.extend([_new("&", at), _new("(", at), *receiver, _new(")", at)])
    else:
        out.extend(receiver)
    if args:
        out.append(_new(",", at))
        out.extend(_objects_inside(lo, args, methods, variables))
    out.append(_new(")", toks[close] if close < len(toks) else at))
    return close + 1


def _is_call(receiver: list[Tok]) -> bool:
    if not receiver or receiver[-1].text != ")":
        return False
    depth = 0
    for k in range(len(receiver) - 1, -1, -1):
        depth += receiver[k].text == ")"
        depth -= receiver[k].text == "("
        if depth == 0:
            return k > 0 and receiver[k - 1].kind == "id"
    return False


def _temporaries(lo: _Lowering, toks: list[Tok]) -> list[Tok]:
    """The variables that hold the values a reference or a receiver is bound to (a call's result, a number):
    each declared ``static`` just before the file-scope declaration or function that uses it."""
    if not lo.temporaries:
        return toks
    uses = {id(at): (type_, name) for type_, name, at in lo.temporaries}
    out: list[Tok] = []
    start, depth = 0, 0
    for t in toks:
        found = uses.get(id(t))
        if found is not None:
            type_, name = found
            out[start:start] = [_new("static", t, "id"), *type_, _new(name, t, "id"), _new(";", t)]
        out.append(t)
        depth += t.text in _OPEN
        depth -= t.text in (")", "]", "}")
        if depth == 0 and t.text in (";", "}"):
            start = len(out)
    return out


def _is_lvalue(arg: list[Tok]) -> bool:
    """Whether ``arg`` names an object (a name, ``*p``, ``a[i]``, ``s.f``, ``p->f``): one a reference binds to."""
    if not arg:
        return False
    if arg[0].text == "*":
        return True
    if arg[0].text == "(":
        k = match(arg, 0) + 1
        if not _is_lvalue(arg[1 : k - 1]):
            return False
    elif arg[0].kind != "id" or arg[0].text in lo_keywords:
        return False
    else:
        k = 1
    while k < len(arg):
        if arg[k].text == "[":
            k = match(arg, k) + 1
        elif arg[k].text in (".", "->") and k + 1 < len(arg) and arg[k + 1].kind == "id":
            k += 2
        else:
            return False
    return True


lo_keywords = {"sizeof"}


def _objects_inside(lo: _Lowering, toks: list[Tok], methods, variables) -> list[Tok]:
    """Member function calls and temporaries inside an argument list."""
    out: list[Tok] = []
    i = 0
    while i < len(toks):
        t = toks[i]
        if t.text in (".", "->") and i + 2 < len(toks) and toks[i + 1].text in methods and toks[i + 2].text == "(":
            i = _method_call(lo, toks, i, out, methods, variables)
            continue
        if t.kind == "id" and t.text in lo.classes and lo.classes[t.text].constructed and i + 1 < len(toks) and \
                toks[i + 1].text == "(" and (not out or out[-1].text in _EXPR_BEFORE):
            out.append(_new(f"{t.text}__make", t, "id"))
            i += 1
            continue
        out.append(t)
        i += 1
    return out


def _array_of_objects(lo: _Lowering, cls: str, name: Tok, rest: list[Tok], out: list[Tok],
                      hoisted: list[Tok] | None) -> None:
    """``C a[N] = { {1, 2}, C(3, 4) };``: each element made by ``C__make`` (a global array's at the start of
    main); ``C a[N];`` only when C's constructor without arguments does nothing."""
    eq = _find(rest, 0, "=")
    dims = rest[:eq]
    if eq >= len(rest):
        if not lo.classes[cls].trivial:
            raise lo.refuse(name, f"an array of {cls} objects without initializers (its constructor runs "
                                  "for each)")
        out.extend([name, *dims])
        return
    init = rest[eq + 1 :]
    if not init or init[0].text != "{" or match(init, 0) != len(init) - 1:
        raise lo.refuse(name, f"this initializer of an array of {cls}")
    values = []
    for part in split_top(init[1:-1]):
        if part and part[0].text == "{":
            part = [_new(f"{cls}__make", part[0], "id"), _new("(", part[0]), *part[1:-1], _new(")", part[-1])]
        values.append(_objects_inside(lo, part, lo.methods, lo.variables))
    if len(dims) == 2:  # a[]: its size from the initializer
        dims = [dims[0], _new(str(len(values)), dims[0], "num"), dims[1]]
    out.extend([name, *dims])
    if hoisted is None:
        out.extend([_new("=", name), _new("{", init[0]), *joined(values, init[0]), _new("}", init[-1])])
        return
    for k, value in enumerate(values):
        hoisted.extend([name, _new("[", name), _new(str(k), name, "num"), _new("]", name), _new("=", name),
                        *value, _new(";", name)])


def _declaration(lo: _Lowering, toks: list[Tok], i: int, out: list[Tok], hoisted: list[Tok] | None) -> int:
    """``C a(1), b, c = C(2);`` with C's constructors: each object made by ``C__make`` (a global one at the
    start of main)."""
    cls = toks[i].text
    end = _find(toks, i, ";")
    out.append(toks[i])
    for k, part in enumerate(split_top(toks[i + 1 : end])):
        if k:
            out.append(_new(",", part[0]))
        if part[0].text in ("*", "&"):
            out.extend(part)
            continue
        name = part[0]
        rest = part[1:]
        if rest and rest[0].text == "[":
            _array_of_objects(lo, cls, name, rest, out, hoisted)
            continue
        if not rest:
            value = _news(f"{cls}__make ( )", name)
        elif rest[0].text in ("(", "{") and match(rest, 0) == len(rest) - 1:
            value = [_new(f"{cls}__make", name, "id"), _new("(", rest[0]), *rest[1:-1], _new(")", rest[-1])]
        elif rest[0].text == "=":
            value = rest[1:]
            if value and value[0].text == cls:
                value = [_new(f"{cls}__make", value[0], "id"), *value[1:]]
        else:
            raise lo.refuse(name, f"this declaration of a {cls}")
        out.append(name)
        value = _objects_inside(lo, value, lo.methods, lo.variables)
        if hoisted is not None:
            hoisted.extend([name, _new("=", name), *value, _new(";", name)])
        else:
            out.extend([_new("=", name), *value])
    out.append(toks[end] if end < len(toks) else _new(";", toks[i]))
    return end + 1


def _is_function(lo: _Lowering, toks: list[Tok], k: int) -> bool:
    """Whether the name at ``toks[k]`` (after a type) declares a function: ``f(int x)``, ``f()``, ``f(...) {``."""
    if k + 1 >= len(toks) or toks[k + 1].text != "(":
        return False
    close = match(toks, k + 1)
    inside = toks[k + 2 : close]
    after = toks[close + 1].text if close + 1 < len(toks) else ";"
    return not inside or after == "{" or _typeish(lo, inside[0]) or inside[0].text in ("const", "struct")


# -- pass 4: functions: references, default arguments, overloading by arity ------------------------------

@dataclass
class _Signature:
    count: int
    defaults: list[list[Tok] | None]
    refs: set[int]
    types: dict[int, list[Tok]] = field(default_factory=dict)  #: a reference parameter -> the type it refers to
    defined: bool = False  #: a definition (not only a prototype) was read
    variadic: bool = False  #: ``...`` ends the parameters (``count`` includes it)

    def takes(self, n: int) -> bool:
        if self.variadic:
            return n >= self.count - 1
        return self.count - sum(d is not None for d in self.defaults) <= n <= self.count


def _body_follows(toks: list[Tok], close: int) -> bool:
    k = close + 1
    while k < len(toks) and toks[k].text in ("const", "noexcept"):
        k += 1
    return k < len(toks) and toks[k].text == "{"


def _functions(lo: _Lowering, toks: list[Tok]) -> list[Tok]:
    out: list[Tok] = []
    sigs: dict[str, list[_Signature]] = {}
    sites: list[tuple[int, str, int]] = []  # (index in out of a declarator's name, name, count)
    bodies: dict[int, set[str]] = {}  # index in out of a definition's '{' -> its reference parameters
    depth = 0
    i, n = 0, len(toks)
    while i < n:
        t = toks[i]
        if depth == 0 and t.kind == "id" and i + 1 < n and toks[i + 1].text == "(" and out and \
                (out[-1].kind == "id" and out[-1].text not in ("return", "sizeof") or out[-1].text in ("*", "&")) \
                and _is_function(lo, toks, i):
            if out[-1].text == "&":
                raise lo.refuse(out[-1], f"a function returning a reference ({lo.cxx_name(t.text)})")
            close = match(toks, i + 1)
            sig, params, refs = _parameters(lo, toks[i + 2 : close], t)
            same = next((s for s in sigs.get(t.text, []) if s.count == sig.count), None)
            body = _body_follows(toks, close)
            if same is not None and same.defined and body:
                raise lo.refuse(t, f"two functions {lo.cxx_name(t.text)}() with {sig.count} parameters "
                                   "(overloading by type)")
            sig.defined = body
            if same is None:
                sigs.setdefault(t.text, []).append(sig)
            else:
                same.defaults = [a or b for a, b in zip(same.defaults, sig.defaults)]
                same.defined |= body
                same.refs |= sig.refs
                same.types.update(sig.types)
            sites.append((len(out), t.text, sig.count))
            out.extend([t, toks[i + 1], *params, toks[close]])
            i = close + 1
            while i < n and toks[i].text in ("const", "noexcept"):
                i += 1
            if i < n and toks[i].text == "{":
                bodies[len(out)] = refs
            continue
        depth += t.text == "{"
        depth -= t.text == "}"
        out.append(t)
        i += 1
    overloaded = {name for name, s in sigs.items() if len(s) > 1}
    for k, name, count in sites:
        if name in overloaded:
            out[k] = _new(f"{name}__{count}", out[k], "id")
    declarators = {id(out[k]) for k, _, _ in sites}
    out = _references(lo, out, bodies)
    return _calls(lo, out, 0, len(out), sigs, overloaded, declarators)


def _parameters(lo: _Lowering, params: list[Tok], at: Tok) -> tuple[_Signature, list[Tok], set[str]]:
    """(the signature; the parameter list without defaults and with ``&`` as ``*``; the reference names)."""
    parts = split_top(params)
    if not parts or len(parts) == 1 and [t.text for t in parts[0]] in (["void"], []):
        return _Signature(0, [], set()), params, set()
    defaults: list[list[Tok] | None] = []
    refs: set[int] = set()
    types: dict[int, list[Tok]] = {}
    names: set[str] = set()
    kept: list[list[Tok]] = []
    for k, part in enumerate(parts):
        eq = _find(part, 0, "=")
        decl, default = part[:eq], (part[eq + 1 :] if eq < len(part) else None)
        if default is not None and not default:
            raise lo.fail(part[eq], "a default argument without a value")
        if any(t.text == "&&" for t in decl):
            raise lo.refuse(decl[0], "an rvalue reference (&&)")
        amp = next((m for m, t in enumerate(decl) if t.text == "&"), None)
        if amp is not None:
            decl = [*decl[:amp], _new("*", decl[amp]), *decl[amp + 1 :]]
            refs.add(k)
            types[k] = [t for t in decl[:amp] if t.text not in ("const", "volatile")]
            ids = [t for t in decl[amp + 1 :] if t.kind == "id" and t.text != "const"]
            if ids:
                names.add(ids[0].text)
        defaults.append(default)
        kept.append(decl)
    if any(d is None for d in defaults[next((k for k, d in enumerate(defaults) if d is not None), len(defaults)):]):
        raise lo.fail(at, f"{at.text}(): a parameter without a default after one with a default")
    variadic = [t.text for t in parts[-1]] == ["..."]
    return _Signature(len(parts), defaults, refs, types, variadic=variadic), joined(kept, at), names


def _references(lo: _Lowering, toks: list[Tok], bodies: dict[int, set[str]]) -> list[Tok]:
    """Uses of reference parameters and locals as ``(*x)``; a local ``T &r = e;`` as ``T *r = &(e);``."""
    out: list[Tok] = []
    active: list[tuple[str, int]] = []
    depth = 0
    i, n = 0, len(toks)
    while i < n:
        t = toks[i]
        x = t.text
        if x == "{":
            depth += 1
            for name in sorted(bodies.get(i, ())):
                active.append((name, depth))
        elif x == "}":
            active = [(a, d) for a, d in active if d < depth]
            depth -= 1
        elif x == "&" and depth > 0 and i + 2 < n and toks[i + 1].kind == "id" and toks[i + 2].text == "=" and \
                out and (_typeish(lo, out[-1]) or out[-1].kind == "id" and out[-1].text in lo.classes):
            end = _find_any(toks, i + 3, (",", ";"))
            out.extend([_new("*", t), toks[i + 1], toks[i + 2], _new("&", t), _new("(", t)])
            out.extend(_deref(toks[i + 3 : end], {a for a, _ in active}))
            out.append(_new(")", t))
            active.append((toks[i + 1].text, depth))
            i = end
            continue
        if t.kind == "id" and active and (not out or out[-1].text not in (".", "->")) and \
                any(a == x for a, _ in active):
            out.extend([_new("(", t), _new("*", t), t, _new(")", t)])
            i += 1
            continue
        out.append(t)
        i += 1
    return out


def _deref(toks: list[Tok], names: set[str]) -> list[Tok]:
    out: list[Tok] = []
    for t in toks:
        if t.kind == "id" and t.text in names and (not out or out[-1].text not in (".", "->")):
            out.extend([_new("(", t), _new("*", t), t, _new(")", t)])
        else:
            out.append(t)
    return out


def _calls(lo: _Lowering, toks: list[Tok], start: int, end: int, sigs, overloaded, declarators,
           nesting: int = 0) -> list[Tok]:
    """Calls of the program's functions: defaults filled in, references bound by address, overloads chosen."""
    if nesting > MAX_NESTING and start < end:
        raise lo.fail(toks[start], f"calls nested over {MAX_NESTING} deep (the limit)")
    out: list[Tok] = []
    i = start
    while i < end:
        t = toks[i]
        if t.kind == "id" and t.text in sigs and id(t) not in declarators and i + 1 < end and \
                toks[i + 1].text == "(" and (not out or out[-1].text not in (".", "->")):
            close = match(toks, i + 1)
            args = split_top(toks[i + 2 : close])
            sig = next((s for s in sigs[t.text] if s.takes(len(args))), None)
            if sig is None and len(args) == 1 and t.text.endswith("__make"):
                # C(other): the copy constructor, which copies the object as C's assignment does
                out.extend([_new("(", t), *_calls(lo, args[0], 0, len(args[0]), sigs, overloaded, declarators,
                                                  nesting + 1), _new(")", t)])
                i = close + 1
                continue
            if sig is None:
                this = int(lo.cxx_name(t.text) != t.text and not t.text.endswith("__make"))  # this, not written
                counts = " or ".join(str(s.count - this) for s in sigs[t.text])
                raise lo.fail(t, f"{lo.cxx_name(t.text)}() takes {counts} arguments, called with {len(args) - this}")
            lowered = []
            for k in range(len(args) if sig.variadic else sig.count):
                arg = args[k] if k < len(args) else list(sig.defaults[k] or [])
                arg = _calls(lo, arg, 0, len(arg), sigs, overloaded, declarators, nesting + 1)
                if k in sig.refs and _is_lvalue(arg):
                    arg = [_new("&", t), _new("(", t), *arg, _new(")", t)]
                elif k in sig.refs:  # a value: bound to a variable that holds it, as C++ binds a const T &
                    temp = f"__temporary_{len(lo.temporaries)}"
                    first = _new(temp, t, "id")
                    lo.temporaries.append((sig.types[k], temp, first))
                    arg = [_new("(", t), first, _new("=", t), *arg, _new(",", t), _new("&", t),
                           _new(temp, t, "id"), _new(")", t)]
                lowered.append(arg)
            name = f"{t.text}__{sig.count}" if t.text in overloaded else t.text
            out.extend([_new(name, t, "id"), toks[i + 1], *joined(lowered, t), toks[close] if close < end else
                        _new(")", t)])
            i = close + 1
            continue
        out.append(t)
        i += 1
    return out


# -- pass 5: functional casts, global objects' constructors, what is left --------------------------------

def _typedefs(toks: list[Tok]) -> set[str]:
    names: set[str] = set()
    for i, t in enumerate(toks):
        if t.text == "typedef":
            end = _find(toks, i, ";")
            ids = [u for u in toks[i:end] if u.kind == "id"]
            if ids:
                names.add(ids[-1].text)
    return names


def _casts(lo: _Lowering, toks: list[Tok], nesting: int = 0) -> list[Tok]:
    """``float(e)`` (a type named by one word, in an expression) as ``((float)(e))``."""
    if nesting > MAX_NESTING and toks:
        raise lo.fail(toks[0], f"casts nested over {MAX_NESTING} deep (the limit)")
    out: list[Tok] = []
    i, n = 0, len(toks)
    while i < n:
        t = toks[i]
        if t.kind == "id" and t.text not in lo.classes and _typeish(lo, t) and i + 1 < n and \
                toks[i + 1].text == "(" and out and out[-1].text in _EXPR_BEFORE and out[-1].text != "{" and \
                i + 2 < n and toks[i + 2].text not in ("*", "&", ")"):
            close = match(toks, i + 1)
            inner = _casts(lo, toks[i + 2 : close], nesting + 1)
            out.extend([_new("(", t), _new("(", t), t, _new(")", t), _new("(", t), *inner, _new(")", t),
                        _new(")", t)])
            i = close + 1
            continue
        out.append(t)
        i += 1
    return out


def _into_main(lo: _Lowering, toks: list[Tok], hoisted: list[Tok]) -> list[Tok]:
    if not hoisted:
        return toks
    for i in range(len(toks) - 2):
        if toks[i].text == "main" and toks[i + 1].text == "(":
            close = match(toks, i + 1)
            if close + 1 < len(toks) and toks[close + 1].text == "{":
                return [*toks[: close + 2], *hoisted, *toks[close + 2 :]]
    raise lo.refuse(hoisted[0], "a global object with a constructor in a program without main()")


def _leftovers(lo: _Lowering, toks: list[Tok]) -> None:
    for i, t in enumerate(toks):
        if t.text == "::":
            before = toks[i - 1].text if i else ""
            after = toks[i + 1].text if i + 1 < len(toks) else ""
            raise lo.refuse(t, f"{before}::{after} (a namespace, or a static member)")
        if t.kind == "id" and t.text in ("class", "public", "private", "protected", "explicit"):
            raise lo.refuse(t, t.text)
        if t.text == "&" and i + 1 < len(toks) and toks[i + 1].text in (")", ","):
            raise lo.refuse(t, "a reference without a name")
        if t.text == "[" and i and toks[i - 1].text in ("=", "(", ",") and i + 1 < len(toks) and \
                toks[i + 1].text in ("&", "=", "]"):
            raise lo.refuse(t, "a lambda")
        if t.text == "for" and i + 1 < len(toks) and toks[i + 1].text == "(":
            inside = toks[i + 2 : match(toks, i + 1)]
            if _find(inside, 0, ";") == len(inside) and _find(inside, 0, ":") < len(inside):
                raise lo.refuse(t, "a range-based for")


def lower(text: str, shown: str) -> str:
    """The preprocessed C++ ``text`` of program ``shown`` as C (see the module's docstring)."""
    try:
        return _lower(text, shown)
    except RecursionError:
        raise CImportError(shown, 0, "C++ nested too deeply to read") from None
    except (IndexError, KeyError, ValueError, TypeError, AttributeError) as e:
        # a shape of C++ the lowering does not expect: still one line, never a traceback
        raise CImportError(shown, 0, f"the C++ lowering cannot read this program ({type(e).__name__})") from None


def _lower(text: str, shown: str) -> str:
    marker = shown.replace("\\", "/").replace('"', "")
    toks = tokens(text, marker)
    lo = _Lowering(toks, shown, marker)
    toks = _words(lo, toks)
    lo.typedefs = _typedefs(toks)
    toks = _classes(lo, toks)
    toks, hoisted = _objects(lo, toks)
    toks = _into_main(lo, toks, hoisted)
    toks = _functions(lo, toks)
    toks = _casts(lo, toks)
    toks = _temporaries(lo, toks)
    _leftovers(lo, toks)
    return text_of(toks)
