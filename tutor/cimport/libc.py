"""The few C library functions a GLUT program's start-up uses: math, strings, output that goes nowhere.

Anything that reads input or asks the clock or the random generator stops the
import: the scene must be what the program draws at start-up, known without
running it.
"""

from __future__ import annotations

import math

from .values import SIZEOF, CArray, EvalError, Ptr, convert, describe, f32


def _math1(fn, single: bool):
    def call(args, line):
        if len(args) != 1 or not isinstance(args[0], (int, float)):
            raise EvalError("needs one number")
        try:
            value = fn(float(args[0]))
        except (ValueError, OverflowError):
            value = math.nan
        return f32(value) if single else value
    return call


def _math2(fn, single: bool):
    def call(args, line):
        if len(args) != 2 or not all(isinstance(a, (int, float)) for a in args):
            raise EvalError("needs two numbers")
        try:
            value = fn(float(args[0]), float(args[1]))
        except (ValueError, OverflowError, ZeroDivisionError):
            value = math.nan
        return f32(value) if single else value
    return call


_ONE = {"sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin, "acos": math.acos, "atan": math.atan,
        "sqrt": math.sqrt, "fabs": math.fabs, "floor": math.floor, "ceil": math.ceil, "exp": math.exp,
        "log": math.log, "log10": math.log10, "sinh": math.sinh, "cosh": math.cosh, "tanh": math.tanh,
        "round": lambda x: float(math.copysign(math.floor(abs(x) + 0.5), x)), "trunc": math.trunc}
_TWO = {"atan2": math.atan2, "pow": math.pow, "fmod": math.fmod, "hypot": math.hypot, "fmin": min, "fmax": max}
_INPUT = ("scanf", "fscanf", "sscanf", "getchar", "gets", "fgets", "fgetc", "getc", "fopen", "fread", "read",
          "getline", "getenv",
          "_getch", "getch", "_getche", "getche", "_kbhit", "kbhit")  # <conio.h>: a key pressed
_RUNTIME = ("time", "clock", "gettimeofday", "clock_gettime", "GetTickCount", "timeGetTime")
#: Refused rather than taken from glibc's sequence (seed 1): the same program draws another picture with MSVC's
#: rand() on Windows, and a program seeded with time(NULL) another one each run.
_RANDOM = ("rand", "random", "drand48")
_SILENT = ("printf", "fprintf", "puts", "fputs", "putchar", "fputc", "fflush", "perror", "free", "srand",
           "srandom", "srand48", "fclose", "sprintf", "snprintf", "vsprintf", "vsnprintf", "vprintf", "vfprintf",
           "Sleep", "sleep", "usleep",  # <windows.h>, <unistd.h>: nothing to wait for in the first frame
           "glewInit",  # <GL/glew.h>: GLEW_OK (0), there is nothing to load
           "_putch", "putch", "_cprintf", "cprintf", "_cputs", "cputs", "clrscr")  # <conio.h>: the console


def _text(v) -> str:
    if isinstance(v, Ptr) and v.arr.kind in ("char", "int"):  # char name[] = "..." (held as ints): up to its 0
        items = v.arr.items[v.idx:]
        end = next((k for k, c in enumerate(items) if c == 0), None)
        if end is None:
            raise EvalError("reads a char array with no terminating 0")
        return "".join(chr(int(c) & 0xFF) for c in items[:end])
    if not isinstance(v, str):
        raise EvalError("needs a string")
    return v


def _strcmp(args, line):
    a, b = _text(args[0]), _text(args[1])
    return (a > b) - (a < b)


def _abs(args, line):
    return abs(int(args[0]))


def _atof(args, line):
    if args[0] is None:
        raise EvalError("reads a NULL string (a command-line argument the program is not given?)")
    try:
        return float(_text(args[0]).strip() or 0)
    except ValueError:
        return 0.0


def _atoi(args, line):
    return int(_atof(args, line))


def _cells(p, what: str) -> list[tuple[CArray, int]]:
    """The elements from ``p`` to the end of its array, rows of a 2-D array one after the other, as C lays them out."""
    if not isinstance(p, Ptr):
        raise EvalError(f"{what} must be an array, not {describe(p)}")

    def walk(arr: CArray, start: int) -> list:
        if arr.kind == "array":
            return [cell for row in arr.items[start:] for cell in walk(row, 0)]
        if arr.kind == "struct":
            raise EvalError(f"{what} is a structure: copying structures byte by byte is not followed (assign them)")
        return [(arr, k) for k in range(start, len(arr.items))]

    return walk(p.arr, p.idx)


def _count(cells: list, n, what: str) -> int:
    """How many elements ``n`` bytes are (the whole elements the bytes cover)."""
    if isinstance(n, bool) or not isinstance(n, int) or n < 0:
        raise EvalError(f"the byte count must be a whole number of bytes, not {describe(n)}")
    if n == 0:
        return 0
    kind = cells[0][0].kind if cells else "int"
    size = SIZEOF.get(kind, 8)
    if n % size:
        raise EvalError(f"{n} bytes is not a whole number of {kind} elements ({size} bytes each) in {what}")
    if n // size > len(cells):
        raise EvalError(f"{n} bytes run past the end of {what} ({len(cells) * size} bytes)")
    return n // size


def _memset(args, line):
    if len(args) != 3:
        raise EvalError("needs three arguments (array, byte, count)")
    cells = _cells(args[0], "memset's first argument")
    count = _count(cells, args[2], "memset's array")
    byte = args[1]
    if isinstance(byte, bool) or not isinstance(byte, int):
        raise EvalError(f"the byte must be a number, not {describe(byte)}")
    kinds = {arr.kind for arr, _ in cells[:count]}
    if byte & 0xFF and kinds - {"char"}:
        raise EvalError(f"sets each byte of a {'/'.join(sorted(kinds))} array to {byte}: only 0 is followed "
                        "(that value's bit pattern is not)")
    for arr, k in cells[:count]:
        arr.items[k] = convert(byte & 0xFF if arr.kind == "char" else 0, arr.kind)
    return args[0]


def _memcpy(args, line):
    if len(args) != 3:
        raise EvalError("needs three arguments (destination, source, count)")
    dst = _cells(args[0], "the destination")
    src = _cells(args[1], "the source")
    kinds = {arr.kind for arr, _ in dst[:1] + src[:1]}
    if len(kinds) > 1:
        raise EvalError(f"copies between a {src[0][0].kind} and a {dst[0][0].kind} array: "
                        "reinterpreting bytes is not followed")
    count = min(_count(src, args[2], "the source"), _count(dst, args[2], "the destination"))
    values = [arr.items[k] for arr, k in src[:count]]  # read first: memmove's overlap too
    for (arr, k), v in zip(dst[:count], values):
        arr.items[k] = v
    return args[0]


class Exit(Exception):
    """The program called exit()."""


def _exit(args, line):
    raise Exit()


def _refuse(name: str, why: str):
    def call(args, line):
        raise EvalError(why)
    return call


def library() -> dict:
    out: dict = {}
    for name, fn in _ONE.items():
        out[name] = _math1(fn, False)
        out[name + "f"] = _math1(fn, True)
    for name, fn in _TWO.items():
        out[name] = _math2(fn, False)
        out[name + "f"] = _math2(fn, True)
    out.update({"abs": _abs, "labs": _abs, "strcmp": _strcmp, "atof": _atof, "atoi": _atoi, "exit": _exit,
                "abort": _exit, "strlen": lambda args, line: len(_text(args[0]))})
    out.update({"memset": _memset, "memcpy": _memcpy, "memmove": _memcpy})
    out["strncmp"] = lambda args, line: _strcmp([_text(args[0])[: int(args[2])], _text(args[1])[: int(args[2])]], line)
    for name in _SILENT:
        out[name] = lambda args, line: 0
    for name in _INPUT:
        out[name] = _refuse(name, "input read at run time: the scene must be known at start-up")
    for name in _RUNTIME:
        out[name] = _refuse(name, "a value known only at run time (the clock or a random number)")
    for name in _RANDOM:
        out[name] = _refuse(name, "a value known only at run time: a random number (each C library has its own "
                                  "sequence, glibc's and MSVC's differ, so the picture would differ too)")
    for name in ("malloc", "calloc", "realloc"):
        out[name] = _refuse(name, "dynamic memory is not followed (use an array)")
    return out
