"""The C++ lowering's second pass: structs and classes with member functions as C structures and free
functions."""

from __future__ import annotations

from dataclasses import dataclass, field

from .cxx_tokens import (OPEN, QUALIFIERS, TYPE_WORDS, Lowering, Tok, arity, find, match, split_top, tok,
                         toks_of, typeish)


@dataclass
class Method:
    name: str  #: the C++ name (the class's name for a constructor)
    ret: list[Tok]
    params: list[Tok]
    body: list[Tok] | None  #: with its braces; None: declared only (defined outside the class)
    inits: list[Tok] = field(default_factory=list)  #: a constructor's member-initializer list
    ctor: bool = False


@dataclass
class Class:
    name: str
    fields: dict[str, str | None] = field(default_factory=dict)  #: name -> its class (None: not a class)
    field_inits: list[tuple[str, list[Tok]]] = field(default_factory=list)
    methods: dict[str, Method] = field(default_factory=dict)
    ctors: list[Method] = field(default_factory=list)
    overloads: list[Method] = field(default_factory=list)  #: a member function's others, of other arities

    def member_functions(self) -> list[Method]:
        return [*self.methods.values(), *self.overloads]

    @property
    def constructed(self) -> bool:
        return bool(self.ctors or self.field_inits)

    @property
    def trivial(self) -> bool:
        """Whether making an object without arguments does nothing (no constructor, or an empty one)."""
        empty = [c for c in self.ctors if arity(c.params) == 0 and not c.inits and c.body is not None and
                 len(c.body) == 2]
        return not self.field_inits and (not self.ctors or bool(empty))


def classes(lo: Lowering, toks: list[Tok]) -> list[Tok]:
    """Each ``struct``/``class`` with member functions as a C structure and free functions; the methods
    defined outside a class (``void C::m() {...}``) too."""
    # the names first: a class's body may name a class defined after it
    for i, t in enumerate(toks[:-2]):
        if t.text in ("struct", "class") and toks[i + 1].kind == "id" and toks[i + 2].text in ("{", ":"):
            lo.classes.setdefault(toks[i + 1].text, Class(toks[i + 1].text))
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
        if t.text in ("struct", "class") and i + 2 < n and toks[i + 1].kind == "id" and toks[i + 2].text == ";" \
                and (not out or out[-1].text not in ("typedef", "friend")):
            name = toks[i + 1].text  # class Planet; : in C++ the name is a type from here on
            out.extend(toks_of(f"typedef struct {name} {name}", t))  # (the interpreter reads no bare struct B;)
            i += 2
            continue
        if t.text == "class" and i + 1 < n and toks[i + 1].kind == "id":
            out.append(tok("struct", t, "id"))  # class Planet *p: the structure's tag
            i += 1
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


def _class(lo: Lowering, toks: list[Tok], i: int, out: list[Tok], typedef: bool) -> int:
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
    end = find(toks, close_at + 1, ";")
    declarators = toks[close_at + 1 : end]
    at = toks[i]
    if typedef or not cls.methods and not cls.ctors:
        if not cls.methods and not cls.ctors and not cls.field_inits and not typedef:
            out.extend([toks[i] if toks[i].text == "struct" else tok("struct", at, "id"), name_tok,
                        toks[open_at], *fields, toks[close_at], tok(";", toks[close_at])])
            out.extend(toks_of(f"typedef struct {cls.name} {cls.name}", toks[close_at]))
            if declarators:
                out.extend([tok(";", toks[close_at]), tok(cls.name, toks[close_at], "id"), *declarators])
            return end
        if typedef and (cls.methods or cls.ctors):
            raise lo.refuse(at, f"typedef struct {cls.name} with member functions")
        out.extend([tok("struct", at, "id"), name_tok, toks[open_at], *fields, toks[close_at], *declarators])
        return end
    out.extend([tok("struct", at, "id"), name_tok, toks[open_at], *fields, toks[close_at], tok(";", at)])
    out.extend(toks_of(f"typedef struct {cls.name} {cls.name} ;", toks[close_at]))
    _class_functions(lo, cls, out, toks[close_at])
    if declarators:
        out.extend([tok(cls.name, toks[close_at], "id"), *declarators])
        return end
    return end + 1


def _member(lo: Lowering, cls: Class, toks: list[Tok], j: int, close_at: int, fields: list[Tok]) -> int:
    """Read one member at ``toks[j]``: a field (appended to ``fields``) or a member function."""
    k = j
    depth = 0
    paren = None
    while k < close_at:
        x = toks[k].text
        if x in ("(", "[") and depth == 0 and x == "(" and paren is None:
            paren = k
        if x in OPEN:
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
    end = find(toks, j, ";")
    if end >= close_at:
        raise lo.fail(toks[j], f"syntax error: a member of {cls.name} without its ';'")
    decl = toks[j:end]
    if any(t.text == "static" for t in decl):
        raise lo.refuse(toks[j], f"a static member of {cls.name}")
    kept = _field_declaration(lo, cls, decl)
    fields.extend(kept)
    fields.append(toks[end])
    return end + 1


def _is_function_head(head: list[Tok]) -> bool:
    return bool(head) and head[-1].kind == "id"


def _field_declaration(lo: Lowering, cls: Class, decl: list[Tok]) -> list[Tok]:
    """A field declaration without its initializers (kept in ``cls.field_inits``); its names recorded."""
    type_end, named = 0, False
    while type_end < len(decl) and decl[type_end].kind == "id":
        word = decl[type_end].text
        if word in QUALIFIERS or word in TYPE_WORDS:
            named |= word in TYPE_WORDS
        elif named:
            break
        else:
            named = True  # a type's name (a typedef, a class)
        type_end += 1
    base = [t.text for t in decl[:type_end] if t.text not in QUALIFIERS]
    of_class = base[0] if base and base[0] in lo.classes else None
    out = list(decl[:type_end])
    for k, part in enumerate(split_top(decl[type_end:])):
        if not part:
            raise lo.fail(decl[0], f"a member of {cls.name} without a name")
        if k:
            out.append(tok(",", part[0]))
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


def _method(lo: Lowering, cls: Class, toks: list[Tok], j: int, paren: int, close_at: int) -> int:
    head = toks[j:paren]
    words = [t.text for t in head]
    if "static" in words:
        raise lo.refuse(head[0], f"a static member function of {cls.name}")
    if "~" in words:
        end = match(toks, paren)
        k = end + 1
        return match(toks, k) + 1 if k < close_at and toks[k].text == "{" else find(toks, k, ";") + 1
    if not head:
        raise lo.refuse(toks[j], f"this member of {cls.name}")
    name = head[-1].text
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
        body, after = None, find(toks, k, ";") + 1
    _add_method(lo, cls, Method(name, ret, params, body, inits, ctor=name == cls.name and not ret), head[-1])
    return after


def _add_method(lo: Lowering, cls: Class, m: Method, at: Tok) -> None:
    if m.ctor:
        same = [c for c in cls.ctors if arity(c.params) == arity(m.params)]
        if same and same[0].body is None:
            same[0].body, same[0].inits = m.body, m.inits
            return
        if same:
            raise lo.refuse(at, f"two constructors of {cls.name} with {arity(m.params)} parameters "
                                "(overloading by type)")
        cls.ctors.append(m)
        return
    if not m.ret:
        raise lo.fail(at, f"{cls.name}::{m.name} has no return type")
    same = [o for o in cls.member_functions() if o.name == m.name and arity(o.params) == arity(m.params)]
    if same and same[0].body is None:
        same[0].body = m.body
    elif same:
        raise lo.refuse(at, f"two member functions {cls.name}::{m.name} with {arity(m.params)} parameters "
                            "(overloading by type)")
    elif m.name in cls.methods:
        cls.overloads.append(m)  # renamed by the number of its parameters, as free functions are
    else:
        cls.methods[m.name] = m


def _outside_method(lo: Lowering, toks: list[Tok], i: int, out: list[Tok]) -> int:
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
    m = Method(name.text, ret, params, toks[j : end + 1], inits, ctor=ctor)
    target = next((c for c in (cls.ctors if ctor else cls.member_functions())
                   if c.name == name.text and arity(c.params) == arity(params)), None)
    if target is None:
        raise lo.fail(name, f"{cls.name}::{name.text} is not declared in {cls.name}")
    target.body, target.inits = m.body, m.inits
    _emit_function(lo, cls, Method(target.name, target.ret, params, m.body, m.inits, ctor), out, name)
    return end + 1


def _class_functions(lo: Lowering, cls: Class, out: list[Tok], at: Tok) -> None:
    """After the structure: a prototype of each member function and constructor, then those defined inside."""
    if cls.field_inits and not cls.ctors:
        cls.ctors.append(Method(cls.name, [], [], [tok("{", at), tok("}", at)], ctor=True))
    for m in [*cls.ctors, *cls.member_functions()]:
        out.extend(_head(cls, m, m.params, at))
        out.append(tok(";", at))
    for m in [*cls.ctors, *cls.member_functions()]:
        if m.body is not None:
            _emit_function(lo, cls, m, out, at)


def _head(cls: Class, m: Method, params: list[Tok], at: Tok) -> list[Tok]:
    void = not params or [t.text for t in params] == ["void"]
    if m.ctor:
        return [tok(cls.name, at, "id"), tok(f"{cls.name}__make", at, "id"), tok("(", at),
                *(params if not void else [tok("void", at, "id")]), tok(")", at)]
    return [*m.ret, tok(f"{cls.name}__{m.name}", at, "id"), *toks_of(f"( struct {cls.name} * this", at),
            *([] if void else [tok(",", at), *params]), tok(")", at)]


def _emit_function(lo: Lowering, cls: Class, m: Method, out: list[Tok], at: Tok) -> None:
    out.extend(_head(cls, m, m.params, at))
    body = m.body or []
    own = _declared(lo, m.params) | _declared(lo, body)
    inner = _member_body(lo, cls, body[1:-1], own)
    if not m.ctor:
        out.extend([body[0], *inner, body[-1]])
        return
    b = body[0]
    out.extend([b, *toks_of(f"struct {cls.name} __self ; struct {cls.name} * this = & __self ;", b)])
    for fname, init in cls.field_inits:
        out.extend([*toks_of(f"this -> {fname} = (", init[0] if init else b),
                    *_member_body(lo, cls, init, own), tok(")", b), tok(";", b)])
    for part in split_top(m.inits):
        if len(part) < 3 or part[0].kind != "id" or part[1].text not in ("(", "{"):
            raise lo.refuse(part[0] if part else b, "this member initializer")
        fname = part[0].text
        args = part[2:-1]
        of = cls.fields.get(fname, "?")
        if of == "?":
            raise lo.fail(part[0], f"{cls.name} has no member {fname} to initialize")
        value = [tok(of, part[0], "id"), tok("(", part[0]), *args, tok(")", part[0])] \
            if of is not None and lo.classes[of].constructed else [tok("(", part[0]), *args, tok(")", part[0])]
        out.extend([*toks_of(f"this -> {fname} =", part[0]), *_member_body(lo, cls, value, own), tok(";", part[0])])
    out.extend([*inner, *toks_of("return __self ;", body[-1]), body[-1]])


def _declared(lo: Lowering, toks: list[Tok]) -> set[str]:
    """Names that ``toks`` declare (a parameter or local: a name after a type, ``*`` or ``&``)."""
    names: set[str] = set()
    for k in range(1, len(toks)):
        if toks[k].kind != "id":
            continue
        p = k - 1
        while p > 0 and toks[p].text in ("*", "&", "const"):
            p -= 1
        if typeish(lo, toks[p]) and (k + 1 >= len(toks) or toks[k + 1].text != "("):
            names.add(toks[k].text)
    return names


def _member_body(lo: Lowering, cls: Class, toks: list[Tok], own: set[str]) -> list[Tok]:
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
                out.extend([tok(f"{cls.name}__{t.text}", t, "id"), tok("(", t), tok("this", t, "id")])
                if not empty:
                    out.append(tok(",", t))
                k += 2
                continue
            if t.text in cls.fields and t.text not in own:
                out.extend([tok("this", t, "id"), tok("->", t), t])
                k += 1
                continue
        out.append(t)
        k += 1
    return out
