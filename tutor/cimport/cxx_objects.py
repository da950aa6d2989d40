"""The C++ lowering's third pass: objects made by constructors, temporaries, member function calls."""

from __future__ import annotations

from .cxx_tokens import (EXPR_BEFORE, OPEN, Lowering, Tok, find, find_any, is_function, joined, match, split_top, tok,
                         toks_of)


def _variables(lo: Lowering, toks: list[Tok]) -> dict[str, str | None]:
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
                j = find_any(toks, j, (",", ";", ")"))
                if j >= len(toks) or toks[j].text != ",":
                    break
                j += 1
                while j < len(toks) and toks[j].text in ("*", "&"):
                    j += 1
    return found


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


def _class_of(lo: Lowering, toks: list[Tok], start: int, dot: int, variables) -> str | None:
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


def objects(lo: Lowering, toks: list[Tok]) -> tuple[list[Tok], list[Tok]]:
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
            if nxt in ("(", "{") and prev in EXPR_BEFORE and prev != "{" or nxt == "(" and prev == "{":
                out.extend([tok(f"{t.text}__make", t, "id"), tok("(", toks[i + 1])])
                close = match(toks, i + 1)
                out.extend(toks[i + 2 : close])
                out.append(tok(")", toks[close] if close < n else t))
                i = close + 1
                continue
            if prev in (";", "{", "}", "const", "static") and i + 1 < n and toks[i + 1].kind == "id":
                if is_function(lo, toks, i + 1):
                    out.extend(toks[i : i + 2])
                    i += 2
                    continue
                i = _declaration(lo, toks, i, out, hoisted if depth == 0 else None)
                continue
        if t.kind == "id" and t.text in lo.classes and prev in (";", "{", "}", "const", "static") and \
                i + 2 < n and toks[i + 1].kind == "id" and toks[i + 2].text == "{":
            out.extend([t, toks[i + 1], tok("=", toks[i + 2])])  # Vec3 v{1, 2, 3}: the aggregate's initializer
            i += 2
            continue
        depth += t.text == "{"
        depth -= t.text == "}"
        out.append(t)
        i += 1
    return out, hoisted


def _method_call(lo: Lowering, toks: list[Tok], i: int, out: list[Tok], methods, variables) -> int:
    """``recv.m(args)`` (``toks[i]`` is the ``.``; ``recv`` already in ``out``) as ``C__m(&(recv), args)``."""
    name = toks[i + 1]
    start = _receiver_start(out, len(out))
    receiver = out[start:]
    classes = methods[name.text]
    cls = classes[0] if len(classes) == 1 else _class_of(lo, out, start, len(out), variables)
    if cls is None:
        raise lo.refuse(name, f".{name.text}(): which class's {name.text} this calls (several classes have one)")
    del out[start:]
    close = match(toks, i + 2)
    args = toks[i + 3 : close]
    at = toks[i]
    out.extend([tok(f"{cls}__{name.text}", name, "id"), tok("(", at)])
    if at.text == "." and _is_call(receiver) and not _returns_reference(lo, receiver):
        # a call's result has no address: it is kept in a variable of its own (one a call site)
        temp = f"__temporary_{len(lo.temporaries)}"
        first = tok(temp, at, "id")
        lo.temporaries.append(([tok(cls, at, "id")], temp, first))
        out[-2:-1] = [tok("(", at), first, tok("=", at), *receiver, tok(",", at), out[-2]]
        out.extend([tok("&", at), tok(temp, at, "id")])
        close = match(toks, i + 2)
        args = toks[i + 3 : close]
        if args:
            out.append(tok(",", at))
            out.extend(_objects_inside(lo, args, methods, variables))
        out.extend([tok(")", toks[close] if close < len(toks) else at), tok(")", at)])
        return close + 1
    if at.text == ".":
        out.extend([tok("&", at), tok("(", at), *receiver, tok(")", at)])
    else:
        out.extend(receiver)
    if args:
        out.append(tok(",", at))
        out.extend(_objects_inside(lo, args, methods, variables))
    out.append(tok(")", toks[close] if close < len(toks) else at))
    return close + 1


def _returns_reference(lo: Lowering, receiver: list[Tok]) -> bool:
    """Whether ``receiver`` calls a member function that returns a reference (``v.normalize().length()``: an
    object, as ``*this``, not a value to keep)."""
    cls, _, member = receiver[0].text.partition("__")
    m = lo.classes[cls].methods.get(member) if cls in lo.classes else None
    return m is not None and any(t.text == "&" for t in m.ret)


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


def temporaries(lo: Lowering, toks: list[Tok]) -> list[Tok]:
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
            out[start:start] = [tok("static", t, "id"), *type_, tok(name, t, "id"), tok(";", t)]
        out.append(t)
        depth += t.text in OPEN
        depth -= t.text in (")", "]", "}")
        if depth == 0 and t.text in (";", "}"):
            start = len(out)
    return out


def is_lvalue(arg: list[Tok]) -> bool:
    """Whether ``arg`` names an object (a name, ``*p``, ``a[i]``, ``s.f``, ``p->f``): one a reference binds to."""
    if not arg:
        return False
    if arg[0].text == "*":
        return True
    if arg[0].text == "(":
        k = match(arg, 0) + 1
        if not is_lvalue(arg[1 : k - 1]):
            return False
    elif arg[0].kind != "id" or arg[0].text in _NOT_OBJECTS:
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
_NOT_OBJECTS = {"sizeof"}


def _objects_inside(lo: Lowering, toks: list[Tok], methods, variables) -> list[Tok]:
    """Member function calls and temporaries inside an argument list."""
    out: list[Tok] = []
    i = 0
    while i < len(toks):
        t = toks[i]
        if t.text in (".", "->") and i + 2 < len(toks) and toks[i + 1].text in methods and toks[i + 2].text == "(":
            i = _method_call(lo, toks, i, out, methods, variables)
            continue
        if t.kind == "id" and t.text in lo.classes and lo.classes[t.text].constructed and i + 1 < len(toks) and \
                toks[i + 1].text == "(" and (not out or out[-1].text in EXPR_BEFORE):
            out.append(tok(f"{t.text}__make", t, "id"))
            i += 1
            continue
        out.append(t)
        i += 1
    return out


def _array_of_objects(lo: Lowering, cls: str, name: Tok, rest: list[Tok], out: list[Tok],
                      hoisted: list[Tok] | None) -> None:
    """``C a[N] = { {1, 2}, C(3, 4) };``: each element made by ``C__make`` (a global array's at the start of
    main); ``C a[N];`` only when C's constructor without arguments does nothing."""
    eq = find(rest, 0, "=")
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
            part = [tok(f"{cls}__make", part[0], "id"), tok("(", part[0]), *part[1:-1], tok(")", part[-1])]
        values.append(_objects_inside(lo, part, lo.methods, lo.variables))
    if len(dims) == 2:  # a[]: its size from the initializer
        dims = [dims[0], tok(str(len(values)), dims[0], "num"), dims[1]]
    out.extend([name, *dims])
    if hoisted is None:
        out.extend([tok("=", name), tok("{", init[0]), *joined(values, init[0]), tok("}", init[-1])])
        return
    for k, value in enumerate(values):
        hoisted.extend([name, tok("[", name), tok(str(k), name, "num"), tok("]", name), tok("=", name),
                        *value, tok(";", name)])


def _declaration(lo: Lowering, toks: list[Tok], i: int, out: list[Tok], hoisted: list[Tok] | None) -> int:
    """``C a(1), b, c = C(2);`` with C's constructors: each object made by ``C__make`` (a global one at the
    start of main)."""
    cls = toks[i].text
    end = find(toks, i, ";")
    out.append(toks[i])
    for k, part in enumerate(split_top(toks[i + 1 : end])):
        if k:
            out.append(tok(",", part[0]))
        if part[0].text in ("*", "&"):
            out.extend(part)
            continue
        name = part[0]
        rest = part[1:]
        if rest and rest[0].text == "[":
            _array_of_objects(lo, cls, name, rest, out, hoisted)
            continue
        if not rest:
            value = toks_of(f"{cls}__make ( )", name)
        elif rest[0].text in ("(", "{") and match(rest, 0) == len(rest) - 1:
            value = [tok(f"{cls}__make", name, "id"), tok("(", rest[0]), *rest[1:-1], tok(")", rest[-1])]
        elif rest[0].text == "=":
            value = rest[1:]
            if value and value[0].text == cls:
                value = [tok(f"{cls}__make", value[0], "id"), *value[1:]]
        else:
            raise lo.refuse(name, f"this declaration of a {cls}")
        out.append(name)
        value = _objects_inside(lo, value, lo.methods, lo.variables)
        if hoisted is not None:
            hoisted.extend([name, tok("=", name), *value, tok(";", name)])
        else:
            out.extend([tok("=", name), *value])
    out.append(toks[end] if end < len(toks) else tok(";", toks[i]))
    return end + 1
