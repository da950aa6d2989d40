"""Limits on a program's size and shape, checked before it is evaluated.

- :func:`check_tokens`: the preprocessed text has at most :data:`MAX_TOKENS`
  tokens (counted with one regular expression, before pycparser builds a tree
  of them: parsing costs time and memory in proportion to the tokens).
- :func:`nesting`: no function body or file-scope declaration nests its
  statements, expressions and declarators more than :data:`MAX_NESTING` deep
  (a sum of 10^5 terms is a tree 10^5 deep; the evaluator walks it
  recursively), counted without recursion; it gives each function's depth, so
  the evaluator can bound the nesting of a chain of calls too.

Each limit stops the import with ``PROGRAM.c:LINE: what``, naming the limit.
"""

from __future__ import annotations

import re

from pycparser import c_ast

from .errors import CImportError

#: Tokens of the preprocessed program.  pycparser parses about 20,000 tokens a second on a 2-core
#: machine with 10 processes on it (the whole import of 57,000 tokens took 9 s there); the largest
#: export of a shipped preset (lightposition, a 1,442-vertex OBJ) is 46,216 tokens; an exported
#: triangle list with normals and colors costs 29 tokens a vertex (2,000 vertices here).
MAX_TOKENS = 60_000
#: Syntax-tree levels below a function or a file-scope declaration (C99 asks a compiler for 127
#: nested blocks and 63 nested parentheses).
MAX_NESTING = 256

_TOKEN = re.compile(r"""[A-Za-z_]\w*|\.?\d(?:[eEpP][+-]|[\w.])*|"(?:[^"\\\n]|\\.)*"|'(?:[^'\\\n]|\\.)*'|\S""")
_MARKER = re.compile(r'^#\s*(?:line\s+)?(\d+)(?:\s+"((?:[^"\\]|\\.)*)")?', re.M)


def source_line(text: str, pos: int, shown: str) -> int:
    """The program's line of offset ``pos`` of preprocessed ``text`` (its ``# N "file"`` line markers
    followed); 0 when it is in a header."""
    line, name, start = 1, shown, 0
    for m in _MARKER.finditer(text, 0, pos):
        line, start = int(m.group(1)), text.find("\n", m.end()) + 1  # own text: a line marker the preprocessor wrote
        if m.group(2) is not None:
            name = m.group(2)
    if name != shown.replace("\\", "/").replace('"', ""):
        return 0
    return line + text.count("\n", start, pos)


def check_tokens(text: str, shown: str) -> None:
    """Refuse a preprocessed program of more than :data:`MAX_TOKENS` tokens."""
    n = 0  # the few line markers' tokens are counted too
    for m in _TOKEN.finditer(text):
        n += 1
        if n > MAX_TOKENS:
            raise CImportError(shown, source_line(text, m.start(), shown),
                               f"the program is over {MAX_TOKENS:,} tokens (the limit of what the importer "
                               "reads; an exported scene of over about 2,000 triangle-list vertices)")


def nesting(ast: c_ast.FileAST, shown: str) -> dict[str, int]:
    """Each function's nesting depth (its body's deepest node below the function); refuses any function
    or file-scope declaration nested over :data:`MAX_NESTING` deep, naming the line."""
    depths: dict[str, int] = {}
    for ext in ast.ext:
        deepest = 0
        stack: list[tuple[c_ast.Node, int]] = [(ext, 0)]
        while stack:
            node, depth = stack.pop()
            if depth > MAX_NESTING:
                line = node.coord.line if node.coord is not None else (ext.coord.line if ext.coord else 0)
                raise CImportError(shown, line, f"statements and expressions nested over {MAX_NESTING} deep "
                                                "(the limit)")
            deepest = max(deepest, depth)
            for _, child in node.children():
                stack.append((child, depth + 1))
        if isinstance(ext, c_ast.FuncDef):
            depths[ext.decl.name] = deepest
    return depths
