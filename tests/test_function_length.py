"""No function in tutor/ is longer than 80 lines (the project's standard), counted with ``ast``.

A function's length is from its ``def`` line (decorators not counted) to its last line, nested
functions included; each nested function is checked on its own as well.
"""

from __future__ import annotations

import ast
from pathlib import Path

MAX_LINES = 80
PACKAGE = Path(__file__).resolve().parents[1] / "tutor"

def long_functions(source: str, max_lines: int = MAX_LINES) -> list[tuple[str, int]]:
    """(qualified name, lines) of every def in ``source`` longer than ``max_lines``."""
    out: list[tuple[str, int]] = []

    def visit(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                name = prefix + child.name
                lines = child.end_lineno - child.lineno + 1
                if lines > max_lines:
                    out.append((name, lines))
                visit(child, name + ".")
            elif isinstance(child, ast.ClassDef):
                visit(child, prefix + child.name + ".")
            else:
                visit(child, prefix)

    visit(ast.parse(source), "")
    return out


def test_the_counter_counts_def_to_last_line():
    body = "".join(f"        x{i} = {i}\n" for i in range(5))
    src = f"def short():\n{body}\nclass C:\n    def m(self):\n{body}{body}"
    assert long_functions(src, max_lines=6) == [("C.m", 11)]
    assert long_functions(src, max_lines=5) == [("short", 6), ("C.m", 11)]


def test_no_function_over_80_lines():
    too_long = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).as_posix()
        for name, lines in long_functions(path.read_text(encoding="utf-8")):
            too_long.append(f"{rel}: {name} is {lines} lines (at most {MAX_LINES})")
    assert not too_long, "\n".join(too_long)
