"""Plain C the evaluator follows beyond its first cases (issue 22): a typedef'd array (``typedef float
point[4]; point v[] = {{...}, ...};``), a function's address (``glutDisplayFunc(&display)``), a variadic
function, and a 3-number color array where GL reads 4.  (A string walked by a pointer: values.string_array.)"""

from __future__ import annotations

from pycparser import c_ast

from .values import CArray, FuncRef, Ptr, convert


def array_type(ev, t: c_ast.Node) -> c_ast.Node:
    """``t``, or the array type its typedef names (``point`` -> ``float[4]``), so that a typedef'd array is
    declared and initialized as the array it is."""
    seen = 0
    while (isinstance(t, c_ast.TypeDecl) and isinstance(t.type, c_ast.IdentifierType)
           and len(t.type.names) == 1 and t.type.names[0] in ev.typedefs and seen < 64):
        target = ev.typedefs[t.type.names[0]]
        if not isinstance(target, (c_ast.ArrayDecl, c_ast.TypeDecl)):
            return t
        if isinstance(target, c_ast.ArrayDecl):
            return target
        t, seen = target, seen + 1
    return t


def function_address(ev, expr: c_ast.Node) -> FuncRef | None:
    """``&name`` of a function (the program's or GL's): the function itself, as C has it; None otherwise."""
    if not isinstance(expr, c_ast.ID):
        return None
    try:
        ev.lookup(expr.name, expr)
        return None  # a variable: its address
    except KeyError:
        pass
    if expr.name in ev.functions or ev.library.get(expr.name) is not None:
        return FuncRef(expr.name)
    return None


def padded_color(gl, p, n: int, what: str, line: int):
    """A color array of 3 numbers where GL reads 4 (``GLfloat amb[] = {0.2, 0.2, 0.2};`` to glMaterialfv):
    in C the 4th is whatever memory follows, which no reading of the program can know; the tutor takes 1.0
    (GL's alpha of every default color), says so on the call's line, and goes on.  Anything else: ``p``."""
    arr, idx = (p, 0) if isinstance(p, CArray) else (p.arr, p.idx) if isinstance(p, Ptr) else (None, 0)
    if n != 4 or arr is None or len(arr.items) - idx != 3:
        return p
    items = arr.items[idx:]
    if any(not isinstance(x, (int, float)) for x in items):
        return p
    gl.warn(line, f"{what}: the array holds 3 numbers and GL reads 4; C leaves the 4th undefined (the memory "
                  "after the array); the tutor takes 1.0")
    return Ptr(CArray(arr.kind, [*items, convert(1.0, arr.kind)]), 0)


def variadic(fn: c_ast.FuncDef) -> bool:
    """Whether the program's function takes ``...`` (its extra arguments are passed and not read: va_arg gives 0)."""
    plist = fn.decl.type.args
    return plist is not None and any(isinstance(p, c_ast.EllipsisParam) for p in plist.params)

