"""The C++ lowering's first pass: names (``using``, ``std::``), keywords, C++ casts, output statements."""

from __future__ import annotations

from .cxx_tokens import Lowering, Tok, find, match, split_top, tok, typedef_names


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


def words(lo: Lowering, toks: list[Tok]) -> list[Tok]:
    out: list[Tok] = []
    i, n = 0, len(toks)
    drop_close: set[int] = set()
    # the program's own types of a library name (a struct list, a typedef ... stack): never refused as std::'s
    own = {toks[k + 1].text for k in range(n - 1) if toks[k].text in ("struct", "class", "union", "enum")}
    own |= typedef_names(toks)
    while i < n:
        t = toks[i]
        x = t.text
        nxt = toks[i + 1].text if i + 1 < n else ""
        if i in drop_close:
            i += 1
            continue
        if t.kind == "id":
            if x == "using":
                end = find(toks, i, ";")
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
                    (not out or out[-1].text not in (".", "->", "struct", "class", "union", "enum")) and \
                    x not in own:
                raise lo.refuse(t, f"std::{x}")
            if x in ("static_cast", "const_cast", "reinterpret_cast"):
                out.extend(_cxx_cast(lo, toks, i))
                i = _cast_end(lo, toks, i) + 1
                continue
            if x in _STREAMS and nxt == "<<":
                end = find(toks, i, ";")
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


def _cast_end(lo: Lowering, toks: list[Tok], i: int) -> int:
    if i + 1 >= len(toks) or toks[i + 1].text != "<":
        raise lo.refuse(toks[i], toks[i].text)
    j = i + 2
    while j < len(toks) and toks[j].text != ">":
        j += 1
    if j + 1 >= len(toks) or toks[j + 1].text != "(":
        raise lo.refuse(toks[i], toks[i].text)
    return match(toks, j + 1)


def _cxx_cast(lo: Lowering, toks: list[Tok], i: int) -> list[Tok]:
    """``static_cast<T>(e)`` as ``((T)(e))``."""
    end = _cast_end(lo, toks, i)
    j = i + 2
    while toks[j].text != ">":
        j += 1
    t = toks[i]
    return [tok("(", t), tok("(", t), *toks[i + 2 : j], tok(")", t), tok("(", t), *toks[j + 2 : end],
            tok(")", t), tok(")", t)]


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
            out.append(tok(",", part[0]))
        out.extend([tok("(", part[0]), tok("void", part[0], "id"), tok(")", part[0]), tok("(", part[0]),
                    *part, tok(")", part[0])])
    return out
_ASSIGNMENTS = {"=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>=", "++", "--"}


def _side_effects(part: list[Tok]) -> bool:
    """Whether an output operand may change something (an assignment, ``++``, a call): only those are
    evaluated (``cout << argv[1]`` prints what the import cannot know and changes nothing)."""
    return any(t.text in _ASSIGNMENTS or t.kind == "id" and k + 1 < len(part) and part[k + 1].text == "("
               for k, t in enumerate(part))
