"""``tutor import-c``: read a GLUT C program into a scene, without compiling or running it.

:func:`import_c` preprocesses the program (:mod:`.preprocess`: only its own
folder and the importer's GL/GLU/GLUT declarations), parses it with
pycparser, and evaluates what it does to GL's state as it starts
(:mod:`.interp`, :mod:`.gl`): ``main()`` up to ``glutMainLoop``, then the
reshape callback with the window's size, then the display callback once.
:mod:`.build` turns the state it leaves into a scene.  A program it cannot
follow raises :class:`CImportError` (``PROGRAM.c:LINE: what``); state the tutor
does not model is a warning, and the import goes on.

Imports only the scene and geometry packages.
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass
from pathlib import Path

from pycparser import c_ast, c_parser

from ..scene.io import scene_from_dict, scene_to_dict
from ..scene.model import Scene
from ..scene.numtext import parse_int
from . import libc
from .build import build
from .errors import CImportError
from .gl import GL, MainLoop, library
from .interp import Evaluator
from .preprocess import preprocess
from .values import CArray, FuncRef, Ptr

__all__ = ["CImportError", "Imported", "import_c"]

#: The largest program file read (an exported scene with 100,000 triangles is about 10 MB).
MAX_PROGRAM_BYTES = 20_000_000
#: Python frames the evaluator may nest (C calls, nested expressions); its own limits stop C first.
_RECURSION = 20_000


@dataclass(frozen=True)
class Imported:
    scene: Scene
    warnings: tuple[str, ...]


def import_c(path: str | Path, shown: str | None = None) -> Imported:
    """The scene a GLUT program draws at start-up, and the warnings for what the tutor does not model.

    ``shown`` names the program in messages (default: ``path`` as given)."""
    path = Path(path)
    shown = str(path) if shown is None else shown
    try:
        if not path.is_file():  # a FIFO would block the reader for ever
            raise CImportError(shown, 0, "not a regular file" if path.exists() else "no such file")
        if path.stat().st_size > MAX_PROGRAM_BYTES:
            raise CImportError(shown, 0, f"over {MAX_PROGRAM_BYTES // 1_000_000} MB: not a program to read")
        raw = path.read_text(encoding="utf-8", errors="replace")
    except OSError as e:
        raise CImportError(shown, 0, f"cannot read it: {e.strerror or e}") from None
    text = preprocess(path, shown)
    ast = _parse(text, shown, raw)
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, _RECURSION))
    try:
        return _evaluate(ast, shown, raw)
    except (ArithmeticError, ValueError, TypeError, IndexError, KeyError, AttributeError) as e:
        # a program that reaches a case the importer does not handle: still one line, never a traceback
        raise CImportError(shown, 0, f"the importer cannot follow this program ({type(e).__name__}: {e})") from None
    finally:
        sys.setrecursionlimit(old)


def _parse(text: str, shown: str, raw: str) -> c_ast.FileAST:
    parser = c_parser.CParser()
    try:
        return parser.parse(text, filename=shown)
    except c_parser.ParseError as e:
        parts = str(e).split(":", 3)
        if len(parts) == 4 and parts[1].isascii() and parts[1].isdigit() and len(parts[1]) < 20:
            line, what = parse_int(parts[1]), parts[3].strip()
        else:
            line, what = _parse_position(parser, raw), str(e).rsplit(": ", 1)[-1]
        what = f"syntax error before '{what[len('before:'):].strip()}'" if what.startswith("before:") else \
            f"syntax error: {what[0].lower() + what[1:]}"
        raise CImportError(shown, line, what) from None
    except RecursionError:
        raise CImportError(shown, 0, "nested too deeply to parse") from None


def _parse_position(parser: c_parser.CParser, raw: str) -> int:
    """The line of the token pycparser stopped at (its message has none for some errors); the
    last line at the end of the input."""
    try:
        token = parser._peek()  # pycparser's own parser state
    except Exception:  # noqa: BLE001 - a private detail of pycparser; the message is still given without it
        token = None
    return token.lineno if token is not None else max(1, raw.count("\n"))


def _evaluate(ast: c_ast.FileAST, shown: str, raw: str) -> Imported:
    warnings: list[str] = []

    def warn(line: int, what: str) -> None:
        text = f"{shown}:{line}: warning: {what}" if line else f"{shown}: warning: {what}"
        if text not in warnings:
            warnings.append(text)

    names: dict[int, str] = {}
    gl = GL(warn, lambda p: names.get(id(p.arr)) if isinstance(p, Ptr) and p.idx == 0 else None)
    functions = {**libc.library()}
    gl_functions = library(gl)
    ev = Evaluator(ast, shown, _Both(functions, gl_functions, gl))
    ev.array_names = names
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
    except RecursionError:
        raise CImportError(shown, ev.line, "nested too deeply to follow") from None
    if gl.begin is not None:
        warn(gl.begin[2], "glBegin without glEnd; not drawn")
    return Imported(_checked(build(gl, shown, raw, warn), gl, shown), tuple(warnings))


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

    def get(self, name: str, default=None):
        fn = super().get(name)
        if fn is not None:
            return fn
        gl_fn = self.gl_functions.get(name)
        if gl_fn is None:
            return default

        def call(args, line):
            self.gl.line = line
            return gl_fn(args, line)

        return call
