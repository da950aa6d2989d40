"""C values as the evaluator holds them, and C's arithmetic on them.

An ``int`` is a C integer, a ``float`` a C double, :class:`F32` a C float
(every operation on floats is rounded to float32, as C does); a pointer is a
:class:`Ptr` into a :class:`CArray` (a scalar variable is an array of one),
``None`` the null pointer, a ``str`` a string literal, a :class:`FuncRef` a
function's name.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass

import numpy as np

SIZEOF = {"int": 4, "char": 1, "float": 4, "double": 8, "ptr": 8}


class F32(float):
    """A C float: a float64 that holds a float32 value."""

    __slots__ = ()


_FLOAT = struct.Struct("f")


def f32(x: float) -> F32:
    """``x`` rounded to float32 (round to nearest even; beyond the range, infinity), as C's ``(float) x``."""
    try:
        return F32(_FLOAT.unpack(_FLOAT.pack(x))[0])
    except OverflowError:  # struct refuses what does not fit; numpy rounds it as C does
        with np.errstate(over="ignore"):
            return F32(float(np.float32(x)))


class CArray:
    """Storage: ``kind`` of each item ("int", "float", "double", "ptr" or "array" for a row);
    ``scalar``: a scalar variable (an array of one that its name reads as a value)."""

    __slots__ = ("kind", "items", "scalar")

    def __init__(self, kind: str, items: list, scalar: bool = False):
        self.kind, self.items, self.scalar = kind, items, scalar


class CStruct:
    """A structure's storage: each field a :class:`CArray` (a scalar field is an array of one)."""

    __slots__ = ("fields",)

    def __init__(self, fields: dict[str, CArray]):
        self.fields = fields

    def copy(self) -> "CStruct":
        return CStruct({name: copy_array(arr) for name, arr in self.fields.items()})


def string_array(text: str) -> CArray:
    """A string's characters as C has them, the terminating 0 included (``for (p = s; *p; p++)``); a fresh
    array each time: nothing a program writes into a string constant (undefined in C) outlives the access."""
    return CArray("char", [ord(c) for c in text] + [0])


def copy_array(arr: CArray) -> CArray:
    items = [copy_array(x) if isinstance(x, CArray) else (x.copy() if isinstance(x, CStruct) else x) for x in arr.items]
    return CArray(arr.kind, items, arr.scalar)


@dataclass(frozen=True)
class Ptr:
    arr: CArray
    idx: int


@dataclass(frozen=True)
class FuncRef:
    name: str


class EvalError(Exception):
    """Something C would do that the evaluator does not follow (the caller adds the line)."""


def convert(value, kind: str):
    """``value`` stored into a ``kind`` (C's implicit conversion on assignment; a structure is copied)."""
    if kind == "struct":
        if not isinstance(value, CStruct):
            raise EvalError(f"a structure was expected, not {describe(value)}")
        return value.copy()
    if value is None and kind in ("float", "double", "int", "char"):
        value = 0  # NULL stored into a number: C++'s NULL is 0; C's null pointer converts to 0 (gcc warns)
    if kind == "float":
        return f32(_number(value))
    if kind == "double":
        return float(_number(value))
    if kind in ("int", "char"):
        if isinstance(value, float):
            if not math.isfinite(value):
                raise EvalError(f"{value} does not fit an integer")
            return fits_64(int(value))
        return fits_64(int(_number(value)))
    return None if value == 0 and isinstance(value, int) else value


def _number(value):
    if isinstance(value, (int, float)):
        return value
    raise EvalError(f"a number was expected, not {describe(value)}")


def describe(value) -> str:
    if isinstance(value, (Ptr, CArray)):
        return "a pointer"
    if value is None:
        return "NULL"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, FuncRef):
        return f"the function {value.name}"
    if isinstance(value, CStruct):
        return "a structure"
    return repr(value)


def _fdiv(a: float, b: float) -> float:
    if b == 0.0:
        if a == 0.0 or math.isnan(a):
            return math.nan
        return math.copysign(math.inf, a) * math.copysign(1.0, b)
    return a / b


_FLOAT_OPS = {"+": float.__add__, "-": float.__sub__, "*": float.__mul__, "/": _fdiv}
_COMPARE = {"<": lambda a, b: a < b, ">": lambda a, b: a > b, "<=": lambda a, b: a <= b,
            ">=": lambda a, b: a >= b, "==": lambda a, b: a == b, "!=": lambda a, b: a != b}


#: C's widest integers: what a signed or unsigned 64-bit integer holds.  The evaluator's integers are
#: Python's, which grow without end (x = x * x in a loop would fill the memory): past these it stops.
INT_MIN, INT_LIMIT = -(1 << 63), 1 << 64


def fits_64(v: int) -> int:
    if not INT_MIN <= v < INT_LIMIT:
        raise EvalError(f"an integer of {v.bit_length()} bits, beyond C's 64 (the limit): C would overflow here")
    return v


def _int_op(op: str, a: int, b: int) -> int:
    if op in ("/", "%") and b == 0:
        raise EvalError("division by zero")
    if op == "/":
        q = abs(a) // abs(b)
        return q if (a >= 0) == (b >= 0) else -q
    if op == "%":
        return a - b * _int_op("/", a, b)
    table = {"+": a + b, "-": a - b, "*": a * b, "<<": a << b if 0 <= b < 64 else 0,
             ">>": a >> b if 0 <= b < 64 else 0, "&": a & b, "|": a | b, "^": a ^ b}
    if op not in table:
        raise EvalError(f"operator {op} is not followed")
    return fits_64(table[op])


def binary(op: str, a, b):
    """``a op b`` with C's usual arithmetic conversions (pointers: + and - with an integer)."""
    if op in _COMPARE:
        if isinstance(a, (Ptr, str, FuncRef)) or a is None or isinstance(b, (Ptr, str, FuncRef)) or b is None:
            return int(_COMPARE[op](_ptr_key(a), _ptr_key(b))) if op in ("==", "!=") else _ptr_cmp(op, a, b)
        return int(_COMPARE[op](a, b))
    if isinstance(a, str) and isinstance(b, int) and op in "+-":  # s + 1, p++ of a string: into its characters
        a = Ptr(string_array(a), 0)
    if isinstance(a, Ptr) and isinstance(b, int) and op in "+-":
        return Ptr(a.arr, a.idx + b if op == "+" else a.idx - b)
    if isinstance(b, Ptr) and isinstance(a, int) and op == "+":
        return Ptr(b.arr, b.idx + a)
    if isinstance(a, Ptr) and isinstance(b, Ptr) and op == "-" and a.arr is b.arr:
        return a.idx - b.idx
    a, b = _number(a), _number(b)
    if isinstance(a, int) and isinstance(b, int):
        return _int_op(op, a, b)
    if op not in _FLOAT_OPS:
        if op == "%":
            raise EvalError("% of a floating-point number is not C")
        raise EvalError(f"operator {op} needs integers")
    result = _FLOAT_OPS[op](float(a), float(b))
    if (isinstance(a, F32) or isinstance(a, int)) and (isinstance(b, F32) or isinstance(b, int)):
        return f32(result)
    return result


def _ptr_key(v):
    if isinstance(v, Ptr):
        return (id(v.arr), v.idx)
    if v == 0 and isinstance(v, int):
        return None
    return v


def _ptr_cmp(op: str, a, b) -> int:
    if isinstance(a, Ptr) and isinstance(b, Ptr) and a.arr is b.arr:
        return int(_COMPARE[op](a.idx, b.idx))
    raise EvalError("comparing unrelated pointers")


def truth(v) -> bool:
    if isinstance(v, (Ptr, str, FuncRef)):
        return True
    if v is None:
        return False
    return v != 0
