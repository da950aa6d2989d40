"""The C++ lowering's fourth pass: references, default arguments, overloading by the number of arguments."""

from __future__ import annotations

from dataclasses import dataclass, field

from .bounds import MAX_NESTING
from .cxx_tokens import Lowering, Tok, find, find_any, is_function, joined, match, split_top, tok, typeish
from .cxx_objects import is_lvalue


@dataclass
class _Signature:
    count: int
    defaults: list[list[Tok] | None]
    refs: set[int]
    types: dict[int, list[Tok]] = field(default_factory=dict)  #: a reference parameter -> the type it refers to
    defined: bool = False  #: a definition (not only a prototype) was read
    variadic: bool = False  #: ``...`` ends the parameters (``count`` includes it)
    returns_ref: bool = False  #: ``T &f(...)``: lowered to return a pointer, each call dereferenced

    def takes(self, n: int) -> bool:
        if self.variadic:
            return n >= self.count - 1
        return self.count - sum(d is not None for d in self.defaults) <= n <= self.count


def _body_follows(toks: list[Tok], close: int) -> bool:
    k = close + 1
    while k < len(toks) and toks[k].text in ("const", "noexcept"):
        k += 1
    return k < len(toks) and toks[k].text == "{"


def functions(lo: Lowering, toks: list[Tok]) -> list[Tok]:
    out: list[Tok] = []
    sigs: dict[str, list[_Signature]] = {}
    sites: list[tuple[int, str, int]] = []  # (index in out of a declarator's name, name, count)
    bodies: dict[int, set[str]] = {}  # index in out of a definition's '{' -> its reference parameters
    ref_returns: set[int] = set()  # index in out of the '{' of a function that returns a reference
    depth = 0
    i, n = 0, len(toks)
    while i < n:
        t = toks[i]
        if depth == 0 and t.kind == "id" and i + 1 < n and toks[i + 1].text == "(" and out and \
                (out[-1].kind == "id" and out[-1].text not in ("return", "sizeof") or out[-1].text in ("*", "&")) \
                and is_function(lo, toks, i):
            returns_ref = out[-1].text == "&"
            if returns_ref:  # T &f(): a pointer returned (return &(e);), each call (*f(...))
                out[-1] = tok("*", out[-1])
            close = match(toks, i + 1)
            sig, params, refs = _parameters(lo, toks[i + 2 : close], t)
            sig.returns_ref = returns_ref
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
                same.returns_ref |= returns_ref
            sites.append((len(out), t.text, sig.count))
            out.extend([t, toks[i + 1], *params, toks[close]])
            i = close + 1
            while i < n and toks[i].text in ("const", "noexcept"):
                i += 1
            if i < n and toks[i].text == "{":
                bodies[len(out)] = refs
                if returns_ref:
                    ref_returns.add(len(out))
            continue
        depth += t.text == "{"
        depth -= t.text == "}"
        out.append(t)
        i += 1
    overloaded = {name for name, s in sigs.items() if len(s) > 1}
    for k, name, count in sites:
        if name in overloaded:
            out[k] = tok(f"{name}__{count}", out[k], "id")
    declarators = {id(out[k]) for k, _, _ in sites}
    out = _references(lo, out, bodies, ref_returns)
    return _calls(lo, out, 0, len(out), sigs, overloaded, declarators)


def _parameters(lo: Lowering, params: list[Tok], at: Tok) -> tuple[_Signature, list[Tok], set[str]]:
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
        eq = find(part, 0, "=")
        decl, default = part[:eq], (part[eq + 1 :] if eq < len(part) else None)
        if default is not None and not default:
            raise lo.fail(part[eq], "a default argument without a value")
        if any(t.text == "&&" for t in decl):
            raise lo.refuse(decl[0], "an rvalue reference (&&)")
        amp = next((m for m, t in enumerate(decl) if t.text == "&"), None)
        if amp is not None:
            decl = [*decl[:amp], tok("*", decl[amp]), *decl[amp + 1 :]]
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


def _references(lo: Lowering, toks: list[Tok], bodies: dict[int, set[str]], ref_returns: set[int]) -> list[Tok]:
    """Uses of reference parameters and locals as ``(*x)``; a local ``T &r = e;`` as ``T *r = &(e);``; in a
    function returning a reference, ``return e;`` as ``return &(e);``."""
    out: list[Tok] = []
    active: list[tuple[str, int]] = []
    returning = 0  # the depth of the body of a function returning a reference (0: not in one)
    depth = 0
    i, n = 0, len(toks)
    while i < n:
        t = toks[i]
        x = t.text
        if x == "{":
            depth += 1
            for name in sorted(bodies.get(i, ())):
                active.append((name, depth))
            if i in ref_returns:
                returning = depth
        elif x == "}":
            active = [(a, d) for a, d in active if d < depth]
            returning = 0 if returning == depth else returning
            depth -= 1
        elif x == "return" and returning:
            end = find(toks, i + 1, ";")
            out.extend([t, tok("&", t), tok("(", t), *_deref(toks[i + 1 : end], {a for a, _ in active}), tok(")", t)])
            i = end
            continue
        elif x == "&" and depth > 0 and i + 2 < n and toks[i + 1].kind == "id" and toks[i + 2].text == "=" and \
                out and (typeish(lo, out[-1]) or out[-1].kind == "id" and out[-1].text in lo.classes):
            end = find_any(toks, i + 3, (",", ";"))
            out.extend([tok("*", t), toks[i + 1], toks[i + 2], tok("&", t), tok("(", t)])
            out.extend(_deref(toks[i + 3 : end], {a for a, _ in active}))
            out.append(tok(")", t))
            active.append((toks[i + 1].text, depth))
            i = end
            continue
        if t.kind == "id" and active and (not out or out[-1].text not in (".", "->")) and \
                any(a == x for a, _ in active):
            out.extend([tok("(", t), tok("*", t), t, tok(")", t)])
            i += 1
            continue
        out.append(t)
        i += 1
    return out


def _deref(toks: list[Tok], names: set[str]) -> list[Tok]:
    out: list[Tok] = []
    for t in toks:
        if t.kind == "id" and t.text in names and (not out or out[-1].text not in (".", "->")):
            out.extend([tok("(", t), tok("*", t), t, tok(")", t)])
        else:
            out.append(t)
    return out


def _calls(lo: Lowering, toks: list[Tok], start: int, end: int, sigs, overloaded, declarators,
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
                out.extend([tok("(", t), *_calls(lo, args[0], 0, len(args[0]), sigs, overloaded, declarators,
                                                  nesting + 1), tok(")", t)])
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
                if k in sig.refs and is_lvalue(arg):
                    arg = [tok("&", t), tok("(", t), *arg, tok(")", t)]
                elif k in sig.refs:  # a value: bound to a variable that holds it, as C++ binds a const T &
                    temp = f"__temporary_{len(lo.temporaries)}"
                    first = tok(temp, t, "id")
                    lo.temporaries.append((sig.types[k], temp, first))
                    arg = [tok("(", t), first, tok("=", t), *arg, tok(",", t), tok("&", t),
                           tok(temp, t, "id"), tok(")", t)]
                lowered.append(arg)
            name = f"{t.text}__{sig.count}" if t.text in overloaded else t.text
            call = [tok(name, t, "id"), toks[i + 1], *joined(lowered, t), toks[close] if close < end else tok(")", t)]
            out.extend([tok("(", t), tok("*", t), *call, tok(")", t)] if sig.returns_ref else call)
            i = close + 1
            continue
        out.append(t)
        i += 1
    return out
