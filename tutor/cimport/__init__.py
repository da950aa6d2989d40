"""``tutor import-c``: read a GLUT C program into a scene, without compiling or running it.

:func:`import_c` preprocesses the program (:mod:`.preprocess`, in Python: only
its own folder and the importer's GL/GLU/GLUT declarations), parses it with
pycparser, and evaluates what it does to GL's state as it starts
(:mod:`.interp`, :mod:`.gl`): ``main()`` up to ``glutMainLoop``, then the
reshape callback with the window's size, then the display callback once.
:mod:`.build` turns the state it leaves into a scene.  A program it cannot
follow raises :class:`CImportError` (``PROGRAM.c:LINE: what``); state the tutor
does not model is a warning, and the import goes on.  Every import is bounded
(docs/import-c.md lists the limits): the file is a regular one
(:mod:`.sourcefile`), its size and shape are checked before it is evaluated
(:mod:`.bounds`), and the evaluator counts its steps, calls and allocations.

Imports only the scene and geometry packages.
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass, replace
from pathlib import Path

from pycparser import c_ast, c_parser

from ..scene.io import scene_from_dict, scene_to_dict
from ..scene.model import Scene
from ..scene.numtext import parse_int
from . import cplusplus, libc
from .build import build
from .errors import CImportError
from .gl import GL, MainLoop, library
from .interp import Evaluator
from .lines import SourceLines, source_lines
from .numeric import numeric_guard
from .unmodelled import check_arguments
from . import bounds
from .preprocess import preprocess
from .values import CArray, EvalError, FuncRef, Ptr

__all__ = ["CImportError", "Imported", "import_c"]

#: Evaluation steps one GL call costs (decoding its arguments and applying it: about 5 steps' time).
GL_CALL_COST = 4
#: Warnings kept (a loop that warns with a new value each pass would print without end).
MAX_WARNINGS = 50
#: Python frames the evaluator may nest (C calls, nested expressions); its own limits stop C first.
_RECURSION = 20_000


@dataclass(frozen=True)
class Imported:
    scene: Scene
    warnings: tuple[str, ...]
    lines: SourceLines = SourceLines()  # source lines per object and light (tutor.cimport.lines)
    #: How much of the picture the scene holds: "modelled: 12 of 14 draws; not modelled: blending (line 42), ..."
    summary: str = ""


def import_c(path: str | Path, shown: str | None = None) -> Imported:
    """The scene a GLUT program draws at start-up, and the warnings for what the tutor does not model.

    ``shown`` names the program in messages (default: ``path`` as given)."""
    path = Path(path)
    shown = str(path) if shown is None else shown
    pre = preprocess(path, shown)  # reads the program: a FIFO, device or folder is refused before it is opened
    raw = pre.source
    bounds.check_tokens(pre.text, shown)
    if cplusplus.is_cplusplus(path.name):
        pre = replace(pre, text=cplusplus.lower(pre.text, shown))
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, _RECURSION))
    try:
        ast = _parse(pre.text, shown, raw)
        depths = bounds.nesting(ast, shown)
        with numeric_guard(shown) as at:  # a numpy RuntimeWarning never reaches the student (numeric.py)
            done = _evaluate(ast, shown, raw, depths, at)
        return Imported(done.scene, pre.warnings + done.warnings, done.lines, done.summary)
    except (ArithmeticError, ValueError, TypeError, IndexError, KeyError, AttributeError, EvalError) as e:
        # a program that reaches a case the importer does not handle: still one line, never a traceback
        raise CImportError(shown, 0, f"the importer cannot follow this program ({type(e).__name__}: {e})") from None
    finally:
        sys.setrecursionlimit(old)


def _parse(text: str, shown: str, raw: str) -> c_ast.FileAST:
    parser = c_parser.CParser()
    try:
        return parser.parse(text, filename=shown)
    except c_parser.ParseError as e:
        where, parts = _error_file(str(e), shown)
        if len(parts) == 4 and parts[1].isascii() and parts[1].isdigit() and len(parts[1]) < 20:
            line, what = parse_int(parts[1]), parts[3].strip()
        else:
            line, what = _parse_position(parser, raw), str(e).rsplit(": ", 1)[-1]
        what = f"syntax error before '{what[len('before:'):].strip()}'" if what.startswith("before:") else \
            f"syntax error: {what[0].lower() + what[1:]}"
        if shown.lower().endswith((".cpp", ".cc", ".cxx")):
            what += " (the program is C++: import-c reads C and the C++ subset in docs/import-c.md)"
        raise CImportError(where, line, what) from None
    except RecursionError:
        raise CImportError(shown, _parse_position(parser, raw), f"nested too deeply to parse (over {_RECURSION:,} "
                                                                "Python frames, the limit)") from None


def _error_file(message: str, shown: str) -> tuple[str, list[str]]:
    """(the file pycparser's message names: the program as ``shown`` names it, or a header of its folder as
    it was included; the message split at its first three colons after that file's name)."""
    marker = shown.replace("\\", "/").replace('"', "")  # the program's name in the preprocessor's #line markers
    if message.startswith(marker + ":"):
        return shown, ["", *message[len(marker) + 1:].split(":", 2)]
    parts = message.split(":", 3)
    return (parts[0] if len(parts) == 4 and parts[1].isdigit() and parts[0] else shown), parts


def _parse_position(parser: c_parser.CParser, raw: str) -> int:
    """The line of the token pycparser stopped at (its message has none for some errors); the
    last line at the end of the input."""
    try:
        token = parser._peek()  # pycparser's own parser state
    except Exception:  # noqa: BLE001 - a private detail of pycparser; the message is still given without it
        token = None
    return token.lineno if token is not None else max(1, raw.count("\n"))


def _evaluate(ast: c_ast.FileAST, shown: str, raw: str, depths: dict[str, int], at: dict | None = None) -> Imported:
    warnings: dict[str, None] = {}  # in order, each once

    def warn(line: int, what: str) -> None:
        text = f"{shown}:{line}: warning: {what}" if line else f"{shown}: warning: {what}"
        if len(warnings) < MAX_WARNINGS:
            warnings.setdefault(text)
        elif text not in warnings:
            warnings.setdefault(f"{shown}: warning: more warnings left out ({MAX_WARNINGS} shown, the limit)")

    names: dict[int, str] = {}
    gl = GL(warn, lambda p: names.get(id(p.arr)) if isinstance(p, Ptr) and p.idx == 0 else None)
    functions = {**libc.library()}
    gl_functions = library(gl)
    ev = Evaluator(ast, shown, _Both(functions, gl_functions, gl), depths)
    ev.array_names = names
    if at is not None:
        at["line"] = lambda: gl.line or ev.line  # where a numeric problem is named
    gl.charge = ev.charge
    ev.load()
    if "main" not in ev.functions:
        raise CImportError(shown, 0, "no main(): not a GLUT program")
    argv = CArray("ptr", [shown.rsplit("/", 1)[-1], None])
    main_args = [1, Ptr(argv, 0), None][: len(ev.parameters("main"))]
    try:
        try:
            ev.call("main", main_args)
        except MainLoop:
            pass
        _callbacks(ev, gl, shown)
    except libc.Exit:
        raise CImportError(shown, ev.line, "the program exits before glutMainLoop: its window never draws") from None
    except RecursionError:  # the limits of the evaluator stop a program first; this is the last guard
        raise CImportError(shown, ev.line, f"nested too deeply to follow (over {_RECURSION:,} Python frames, "
                                           "the limit)") from None
    if gl.begin is not None:
        warn(gl.begin[2], "glBegin without glEnd; not drawn")
    scene = _checked(build(gl, shown, raw, warn), gl, shown)
    return Imported(scene, tuple(warnings), source_lines(gl), gl.unmodelled.summary(len(gl.draws)))


def _checked(scene: Scene, gl: GL, shown: str) -> Scene:
    """The scene as a file holding it loads: checked as the scene reader checks a file (a value no
    scene may hold, a sphere of 10^9 slices, stops the import, naming the line that drew it), its
    numbers as the reader keeps them."""
    again, problems = scene_from_dict(scene_to_dict(scene))
    if again is not None and not problems:
        return again
    first = problems[0]
    m = re.match(r"objects\[(\d+)\]", first.path)
    index = parse_int(m.group(1)) if m else len(gl.draws)  # a path the scene reader wrote: objects[3]
    line = gl.draws[index].line if index < len(gl.draws) else 0
    raise CImportError(shown, line, f"the scene cannot hold this: {first}")


def _callbacks(ev: Evaluator, gl: GL, shown: str) -> None:
    """GLUT's first frame: the reshape callback with the window's size, then the display callback."""
    display = gl.window["display"]
    if not isinstance(display, FuncRef):
        raise CImportError(shown, ev.line, "no glutDisplayFunc before glutMainLoop: nothing is drawn")
    w, h = gl.window["size"] or (300, 300)
    gl.viewport = (0, 0, w, h)
    try:
        if isinstance(gl.window["reshape"], FuncRef):
            ev.call(gl.window["reshape"].name, [w, h])
        ev.call(display.name, [])
    except libc.Exit:
        pass  # exit() in the display callback: the frame so far is the scene
    except MainLoop:
        raise CImportError(shown, ev.line, "glutMainLoop called from a callback") from None


class _Both(dict):
    """C library and GL functions, as one table for the evaluator (GL calls see the current line)."""

    def __init__(self, functions: dict, gl_functions, gl: GL):
        super().__init__(functions)
        self.gl_functions, self.gl = gl_functions, gl
        self._resolved: dict[str, object] = {}  # name -> the GL call (a GL name is matched once, not each call)

    def get(self, name: str, default=None):
        fn = super().get(name)
        if fn is not None:
            return fn
        if name not in self._resolved:
            self._resolved[name] = self._gl_call(name)
        fn = self._resolved[name]
        return default if fn is None else fn

    def _gl_call(self, name: str):
        gl_fn = self.gl_functions.get(name)
        if gl_fn is None:
            return None
        gl = self.gl

        def call(args, line):
            gl.line = line
            gl.charge(GL_CALL_COST)
            check_arguments(name, args)  # as many as its declaration says (unmodelled.py)
            return gl_fn(args, line)

        return call
