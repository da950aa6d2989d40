"""The few C library functions a GLUT program's start-up uses: math, strings, output that goes nowhere.

Anything that reads input or asks the clock or the random generator stops the
import: the scene must be what the program draws at start-up, known without
running it.
"""

from __future__ import annotations

import math

from .values import EvalError, f32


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
          "getline", "getenv")
_RUNTIME = ("rand", "random", "drand48", "time", "clock", "gettimeofday", "clock_gettime")
_SILENT = ("printf", "fprintf", "puts", "fputs", "putchar", "fputc", "fflush", "perror", "free", "srand",
           "srandom", "srand48", "fclose", "sprintf", "snprintf", "vsprintf", "vsnprintf", "vprintf", "vfprintf",
           "Sleep", "sleep", "usleep",  # <windows.h>, <unistd.h>: nothing to wait for in the first frame
           "glewInit")  # <GL/glew.h>: GLEW_OK (0), there is nothing to load


def _text(v) -> str:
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
    out["strncmp"] = lambda args, line: _strcmp([_text(args[0])[: int(args[2])], _text(args[1])[: int(args[2])]], line)
    for name in _SILENT:
        out[name] = lambda args, line: 0
    for name in _INPUT:
        out[name] = _refuse(name, "input read at run time: the scene must be known at start-up")
    for name in _RUNTIME:
        out[name] = _refuse(name, "a value known only at run time (the clock or a random number)")
    for name in ("malloc", "calloc", "realloc"):
        out[name] = _refuse(name, "dynamic memory is not followed (use an array)")
    return out
