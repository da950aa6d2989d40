"""tutor.scene.numtext, the one place the tutor turns text into numbers, and a check over
tutor/**/*.py with ``ast`` that no other module calls int() or float() on text (issue 24)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from tutor.scene import numtext
from tutor.scene.numtext import NumberTextError, fast_float, parse_float, parse_int, plain_ints

ROOT = Path(__file__).resolve().parent.parent
PARSING_MODULE = "tutor/scene/numtext.py"


@pytest.mark.parametrize("text,lo,hi,words", [
    ("²", 1, 13, "'²' is not a whole number; expected a whole number within 1..13"),
    ("١٢", None, None, "is not a whole number"),  # int() would say 12
    ("1_000", 1, 10**6, "is not a whole number"),  # int() would say 1000
    (" 7", 1, 9, "is not a whole number"),
    ("9" * 5000, 1, 13, "'99999'...'99999' (5,000 digits) has too many digits; expected a whole number within 1..13"),
    ("0", 1, 13, "'0' is outside 1..13"),
    ("-1", 0, None, "'-1' is outside >= 0"),
    ("1.5", 1, 9, "is not a whole number"),
    ("", 1, 9, "'' is not a whole number"),
])
def test_parse_int_refuses_with_the_text_and_the_range(text, lo, hi, words):
    with pytest.raises(NumberTextError) as e:
        parse_int(text, lo, hi)
    assert words in str(e.value) and len(str(e.value)) < 200


def test_parse_int_takes_plain_decimals():
    assert parse_int("12", 1, 13) == 12 and parse_int("-3") == -3 and parse_int("+4") == 4
    assert plain_ints(["1", "22", "333"]) == [1, 22, 333]
    assert plain_ints(["1", "²"]) is None and plain_ints(["1", "-2"]) is None and plain_ints(["9" * 19]) is None


@pytest.mark.parametrize("text", ["1_0", "١", "0x10", "1e", "--1", "", "in f", "9" * 401])
def test_floats_are_plain_ascii_decimals(text):
    with pytest.raises(NumberTextError):
        parse_float(text)
    with pytest.raises(NumberTextError):
        fast_float(text)


def test_floats():
    assert parse_float("-.5e1") == -5.0 and fast_float("1e39") == 1e39 and fast_float("nan") != fast_float("nan")
    with pytest.raises(NumberTextError, match="not a finite number"):
        parse_float("inf")
    assert parse_float("-inf", finite=False) == float("-inf")
    with pytest.raises(NumberTextError, match=r"outside 0..1"):
        parse_float("2", 0.0, 1.0)


# -- no int() or float() of text outside the parsing module -------------------------------------------

#: Calls whose result is text (str methods, a regex match's groups, reading a file or the environment).
TEXT_METHODS = {"split", "rsplit", "splitlines", "strip", "lstrip", "rstrip", "group", "groups", "lower", "upper",
                "replace", "read", "readline", "decode", "partition", "rpartition", "removeprefix", "removesuffix",
                "getenv", "input", "read_text", "format", "join"}
TEXT_ANNOTATIONS = {"str", "str | None", "list[str]", "tuple[str, ...]", "Sequence[str]", "Iterable[str]"}


def _is_text(node: ast.AST, names: set[str]) -> bool:
    if isinstance(node, ast.Constant):
        return isinstance(node.value, str)
    if isinstance(node, ast.JoinedStr):
        return True
    if isinstance(node, ast.Name):
        return node.id in names
    if isinstance(node, ast.Attribute):  # args.what (an argparse namespace), sys.argv, os.environ
        root = node
        while isinstance(root, ast.Attribute):
            root = root.value
        return (isinstance(root, ast.Name) and root.id == "args") or node.attr in ("argv", "environ")
    if isinstance(node, ast.Subscript):
        return _is_text(node.value, names)
    if isinstance(node, ast.Call):
        f = node.func
        if isinstance(f, ast.Name):
            return f.id in ("input", "str", "repr")
        return isinstance(f, ast.Attribute) and (f.attr in TEXT_METHODS or (f.attr == "get" and _is_text(f.value, names)))
    if isinstance(node, ast.BinOp):
        return _is_text(node.left, names) or _is_text(node.right, names)
    if isinstance(node, ast.IfExp):
        return _is_text(node.body, names) or _is_text(node.orelse, names)
    return False


def _targets(node: ast.AST) -> list[str]:
    return [n.id for n in ast.walk(node) if isinstance(n, ast.Name)]


def _text_names(fn: ast.AST) -> set[str]:
    """The names in ``fn`` that hold text: parameters annotated as text, and names assigned (or
    looped over) from text, to a fixed point."""
    names: set[str] = set()
    if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
        for a in fn.args.args + fn.args.kwonlyargs + fn.args.posonlyargs:
            if a.annotation is not None and ast.unparse(a.annotation) in TEXT_ANNOTATIONS:
                names.add(a.arg)
    while True:
        before = len(names)
        for node in ast.walk(fn):
            if isinstance(node, ast.Assign) and _is_text(node.value, names):
                for t in node.targets:
                    names.update(_targets(t))
            elif isinstance(node, (ast.AnnAssign, ast.NamedExpr)) and node.value is not None and _is_text(node.value, names):
                names.update(_targets(node.target))
            elif isinstance(node, (ast.For, ast.comprehension)) and _is_text(node.iter, names):
                names.update(_targets(node.target))
        if len(names) == before:
            return names


#: A line that converts text the tutor itself printed (a float32's shortest decimal) says so.
OWN_TEXT = "# own text"


def conversions_of_text(source: str, filename: str = "<test>") -> list[tuple[int, str]]:
    """``(line, code)`` of every int()/float() applied to text, ``map(int, text)``, and argparse
    ``type=int`` / ``type=float`` (argparse calls int() on the raw argument); a line marked
    :data:`OWN_TEXT` is left out."""
    tree = ast.parse(source, filename)
    lines = source.splitlines()
    scopes = [tree] + [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))]
    found = set()
    for scope in scopes:
        names = _text_names(scope) if scope is not tree else set()
        for node in ast.walk(scope):
            if not isinstance(node, ast.Call):
                continue
            f = node.func
            if isinstance(f, ast.Name) and f.id in ("int", "float") and node.args and _is_text(node.args[0], names):
                found.add((node.lineno, ast.unparse(node)))
            elif (isinstance(f, ast.Name) and f.id == "map" and len(node.args) == 2 and isinstance(node.args[0], ast.Name)
                  and node.args[0].id in ("int", "float") and _is_text(node.args[1], names)):
                found.add((node.lineno, ast.unparse(node)))
            for kw in node.keywords:
                if kw.arg == "type" and isinstance(kw.value, ast.Name) and kw.value.id in ("int", "float"):
                    found.add((node.lineno, ast.unparse(node)[:80]))
    return sorted((n, code) for n, code in found if OWN_TEXT not in lines[n - 1])


def test_no_module_of_the_tutor_converts_text_with_int_or_float():
    bad = []
    for path in sorted((ROOT / "tutor").rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        if rel == PARSING_MODULE:
            continue
        bad += [f"{rel}:{line}: {code}" for line, code in conversions_of_text(path.read_text(encoding="utf-8"), rel)]
    assert not bad, "use tutor.scene.numtext:\n" + "\n".join(bad)


@pytest.mark.parametrize("code", [
    "def f(args):\n    return int(args.what)\n",
    "def f(text: str):\n    return int(text)\n",
    "def f(line):\n    parts = line.split()\n    return float(parts[1])\n",
    "def f(words: list[str]):\n    return [float(w) for w in words]\n",
    "def f(m):\n    return int(m.group(1), 0)\n",
    "def f(s):\n    w, h = s.lower().split('x')\n    return int(w)\n",
    "def f(s):\n    return tuple(int(x) for x in s.split(','))\n",
    "def f(ap):\n    ap.add_argument('--n', type=int)\n",
    "def f(s):\n    return list(map(float, s.split()))\n",
    "import os\ndef f():\n    return int(os.environ.get('N', '1'))\n",
    "import sys\ndef f():\n    return int(sys.argv[1])\n",
])
def test_the_check_finds_each_form(code):
    assert conversions_of_text(code), code


@pytest.mark.parametrize("code", [
    "def f(x: float):\n    return int(x)\n",
    "def f(a):\n    return float(a.max())\n",
    "def f(size):\n    return int(size[0])\n",
    "def f(n: int):\n    return float(n) / 2\n",
    "def f(x):\n    return float(f'{x:.9g}')  # own text: printed here\n",
])
def test_the_check_leaves_numbers_alone(code):
    assert not conversions_of_text(code), code


def test_the_check_is_not_empty_on_the_tutor_before_it_was_fixed():
    """The code this issue fixed, as it was: the check names both lines."""
    old = ("def _cmd_lesson(args):\n"
           "    if not args.what.isdigit() or not 1 <= int(args.what) <= 13:\n        return 1\n"
           "    return run(lesson=int(args.what))\n")
    assert [line for line, _ in conversions_of_text(old)] == [2, 4]
    assert numtext.MAX_INT_DIGITS < 4300  # Python's own digit limit is never reached
