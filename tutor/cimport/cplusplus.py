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
  ``T *x``: its uses are ``(*x)``, the argument bound to it is ``&(arg)`` (a value
  bound to a ``const T &`` is kept in a variable of its own); a function returning
  ``T &`` returns ``&(e)`` and each call is ``(*f(...))``;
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

The passes, one module each: :mod:`.cxx_words` (names, keywords, casts, output),
:mod:`.cxx_classes`, :mod:`.cxx_objects` (constructors, temporaries, member calls),
:mod:`.cxx_functions` (references, defaults, overloads), then this module's last
pass (functional casts, global constructors into ``main``, what is left);
:mod:`.cxx_tokens` holds the tokens and what the passes share.

Anything else that C lacks (templates, ``new``, operators, inheritance,
``std::vector``/``string``/streams, exceptions, namespaces, lambdas) stops the
import with one line, ``FILE:LINE: C++ construct X is not read``.  The pass is
linear in the program's tokens (a few passes over them), so the importer's
token limit bounds it.
"""

from __future__ import annotations

from pathlib import Path

from .bounds import MAX_NESTING
from .cxx_classes import classes
from .cxx_functions import functions
from .cxx_objects import objects, temporaries
from .cxx_tokens import EXPR_BEFORE, Lowering, Tok, find, match, text_of, tok, tokens, typedef_names, typeish
from .cxx_words import words
from .errors import CImportError

#: File names read as C++ (with the C++ header stand-ins and this lowering).
SUFFIXES = (".cpp", ".cc", ".cxx", ".c++")
INCLUDE_DIR = Path(__file__).resolve().parent / "include" / "cxx"
#: The C++ standard headers the importer answers (include/cxx/: the C ones are their C headers).
HEADERS = ("iostream", "cmath", "cstdio", "cstdlib", "cstring", "cstddef", "cstdint", "ctime", "climits",
           "cfloat", "cassert", "cctype", "string", "vector", "algorithm", "iomanip", "fstream", "sstream",
           "bits/stdc++.h")


def is_cplusplus(name: str) -> bool:
    return name.lower().endswith(SUFFIXES)


def header(key: str) -> Path | None:
    """The stand-in of a C++ standard header (``key``: its lower-case name), or None."""
    return INCLUDE_DIR / key if key in HEADERS else None


def _casts(lo: Lowering, toks: list[Tok], nesting: int = 0) -> list[Tok]:
    """``float(e)`` (a type named by one word, in an expression) as ``((float)(e))``."""
    if nesting > MAX_NESTING and toks:
        raise lo.fail(toks[0], f"casts nested over {MAX_NESTING} deep (the limit)")
    out: list[Tok] = []
    i, n = 0, len(toks)
    while i < n:
        t = toks[i]
        if t.kind == "id" and t.text not in lo.classes and typeish(lo, t) and i + 1 < n and \
                toks[i + 1].text == "(" and out and out[-1].text in EXPR_BEFORE and out[-1].text != "{" and \
                i + 2 < n and toks[i + 2].text not in ("*", "&", ")"):
            close = match(toks, i + 1)
            inner = _casts(lo, toks[i + 2 : close], nesting + 1)
            out.extend([tok("(", t), tok("(", t), t, tok(")", t), tok("(", t), *inner, tok(")", t),
                        tok(")", t)])
            i = close + 1
            continue
        out.append(t)
        i += 1
    return out


def _into_main(lo: Lowering, toks: list[Tok], hoisted: list[Tok]) -> list[Tok]:
    if not hoisted:
        return toks
    for i in range(len(toks) - 2):
        if toks[i].text == "main" and toks[i + 1].text == "(":
            close = match(toks, i + 1)
            if close + 1 < len(toks) and toks[close + 1].text == "{":
                return [*toks[: close + 2], *hoisted, *toks[close + 2 :]]
    raise lo.refuse(hoisted[0], "a global object with a constructor in a program without main()")


def _leftovers(lo: Lowering, toks: list[Tok]) -> None:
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
            if find(inside, 0, ";") == len(inside) and find(inside, 0, ":") < len(inside):
                raise lo.refuse(t, "a range-based for")


def _balanced(lo: Lowering, toks: list[Tok]) -> None:
    """Every bracket closed by its own kind (the passes rely on it); else one line naming the first that is
    not."""
    opened: list[Tok] = []
    for t in toks:
        if t.text in ("(", "[", "{"):
            opened.append(t)
        elif t.text in (")", "]", "}"):
            if not opened or {"(": ")", "[": "]", "{": "}"}[opened[-1].text] != t.text:
                raise lo.fail(t, f"syntax error: '{t.text}' closes nothing" if not opened else
                              f"syntax error: '{t.text}' closes the '{opened[-1].text}' of line {opened[-1].line}")
            opened.pop()
    if opened:
        raise lo.fail(opened[-1], f"syntax error: this '{opened[-1].text}' is never closed")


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
    lo = Lowering(toks, shown, marker)
    _balanced(lo, toks)
    toks = words(lo, toks)
    lo.typedefs = typedef_names(toks)
    toks = classes(lo, toks)
    toks, hoisted = objects(lo, toks)
    toks = _into_main(lo, toks, hoisted)
    toks = functions(lo, toks)
    toks = _casts(lo, toks)
    toks = temporaries(lo, toks)
    _leftovers(lo, toks)
    return text_of(toks)
