"""The README's dependency rules, checked over the import graph of tutor/**/*.py.

Every file is parsed with ``ast``; nothing is imported or run.  An import
inside a function counts as much as one at the top of a module.  Each rule is
a predicate over one import (or one attribute read through an imported
module); the tests at the bottom run the same checker over small synthetic
trees to show that each rule does fail when it is broken.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
GL = {"moderngl", "OpenGL", "glfw"}
IMGUI = {"imgui_bundle", "imgui"}


@dataclass(frozen=True)
class Use:
    """One module's use of another: ``importer`` imports ``target`` (dotted, absolute); ``name`` is the
    name taken from it (``from target import name``, or ``target.name`` read off an imported module)."""

    importer: str
    target: str
    name: str | None
    line: int


def module_name(path: Path, root: Path) -> str:
    parts = list(path.relative_to(root).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _resolve(importer: str, is_package: bool, module: str | None, level: int) -> str:
    if level == 0:
        return module or ""
    base = importer.split(".") if is_package else importer.split(".")[:-1]
    base = base[: len(base) - (level - 1)]
    return ".".join(base + ([module] if module else []))


def uses_of(path: Path, root: Path, modules: set[str]) -> list[Use]:
    """What ``path`` imports, and the attributes it reads off the tutor modules it imports."""
    me = module_name(path, root)
    is_package = path.name == "__init__.py"
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    out: list[Use] = []
    bound: dict[str, str] = {}  # local name -> tutor module it names
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                out.append(Use(me, a.name, None, node.lineno))
                if a.name in modules:
                    bound[a.asname or a.name] = a.name
        elif isinstance(node, ast.ImportFrom):
            base = _resolve(me, is_package, node.module, node.level)
            for a in node.names:
                sub = f"{base}.{a.name}"
                if sub in modules:  # `from .. import geometry`: the module itself
                    out.append(Use(me, sub, None, node.lineno))
                    bound[a.asname or a.name] = sub
                else:
                    out.append(Use(me, base, a.name, node.lineno))
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in bound:
            out.append(Use(me, bound[node.value.id], node.attr, node.lineno))
    return out


def import_graph(root: Path, package: str = "tutor") -> list[Use]:
    files = sorted((root / package).rglob("*.py"))
    modules = {module_name(p, root) for p in files}
    return [u for p in files for u in uses_of(p, root, modules)]


def part(module: str, package: str = "tutor") -> str | None:
    """``tutor.scene.io`` -> ``scene``, ``tutor.cli`` -> ``cli``, ``tutor`` -> ``""``; None outside the tutor."""
    parts = module.split(".")
    if parts[0] != package:
        return None
    return parts[1] if len(parts) > 1 else ""


def _private(name: str | None) -> bool:
    """A leading underscore, except dunders and gettext's ``_`` (tutor.i18n's public translate function)."""
    return bool(name) and name != "_" and name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _only(importer_part: str, allowed: set[str]):
    def rule(u: Use) -> bool:
        p = part(u.target)
        return part(u.importer) == importer_part and p is not None and p not in allowed | {importer_part}

    return rule


RULES = {
    "scene imports nothing of the tutor": _only("scene", set()),
    "lighting imports only scene": _only("lighting", {"scene"}),
    "geometry imports only scene": _only("geometry", {"scene"}),
    # the C export prints the face normals tutor.geometry.triangles computes for the renderer
    "codegen imports only scene and geometry": _only("codegen", {"scene", "geometry"}),
    # the C import reads a program into a scene; triangle lists' face normals come from tutor.geometry
    "cimport imports only scene and geometry": _only("cimport", {"scene", "geometry"}),
    "render imports only shaders, geometry, lighting and scene": _only("render", {"shaders", "geometry", "lighting", "scene"}),
    # lessons score pictures with the headless renderer: GL only through tutor.render, never imgui
    "lessons imports only scene, render, lighting, i18n and steps": _only("lessons", {"scene", "render", "lighting", "i18n", "steps"}),
    "lessons imports no GL": lambda u: part(u.importer) == "lessons" and u.target.split(".")[0] in GL,
    # grading reads programs through import-c and grades them with the lessons' painter and the geometry
    "grading imports only lessons, cimport, scene, geometry, lighting, render and i18n": _only(
        "grading", {"lessons", "cimport", "scene", "geometry", "lighting", "render", "i18n"}),
    "grading imports no GL": lambda u: part(u.importer) == "grading" and u.target.split(".")[0] in GL,
    "nothing below app imports imgui": lambda u: part(u.importer) != "app" and u.target.split(".")[0] in IMGUI,
    "lighting imports no GL": lambda u: part(u.importer) == "lighting" and u.target.split(".")[0] in GL,
    "nothing imports cli": lambda u: u.target == "tutor.cli" and u.importer != "tutor.__main__",
    "only cli imports the benchmarks": lambda u: part(u.target) == "bench" and part(u.importer) not in ("bench", "cli"),
    "no module takes another's private names": lambda u: part(u.target) is not None and u.target != u.importer and (
        _private(u.name) or any(_private(s) for s in u.target.split("."))),
}


def violations(graph: list[Use]) -> list[tuple[str, Use]]:
    return [(rule, u) for u in graph for rule, broken in RULES.items() if broken(u)]


def _show(found) -> str:
    return "\n".join(f"{rule}: {u.importer} line {u.line} uses {u.target}{'.' + u.name if u.name else ''}"
                     for rule, u in found)


@pytest.mark.parametrize("rule", list(RULES))
def test_tutor_keeps_the_rule(rule):
    found = [(r, u) for r, u in violations(import_graph(ROOT)) if r == rule]
    assert not found, _show(found)


def test_the_graph_sees_the_tutor():
    graph = import_graph(ROOT)
    source = (ROOT / "tutor" / "render" / "renderer.py").read_text(encoding="utf-8").splitlines()
    line = source.index("from ..shaders import variants") + 1
    assert Use("tutor.render.renderer", "tutor.shaders.variants", None, line) in graph
    assert any(u.importer == "tutor.app.main" and u.target == "tutor.app.view_targets" for u in graph)  # in a method
    assert any(u.importer.startswith("tutor.app.panels") and u.target.startswith("imgui_bundle") for u in graph)


# --- the checker itself, on synthetic trees ---------------------------------------------------------------


def _tree(tmp_path: Path, files: dict[str, str]) -> list[Use]:
    for rel, text in files.items():
        p = tmp_path / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    for d in {p.parent for p in tmp_path.rglob("*.py")} | {tmp_path / "tutor"}:
        (d / "__init__.py").touch()
    return import_graph(tmp_path)


def test_relative_imports_resolve(tmp_path):
    graph = _tree(tmp_path, {
        "tutor/geometry/__init__.py": "from .mesh import Mesh\n",
        "tutor/geometry/mesh.py": "Mesh = 1\n",
        "tutor/codegen/emit.py": "def f():\n    from .. import geometry\n    return geometry._rule\n",
    })
    assert Use("tutor.geometry", "tutor.geometry.mesh", "Mesh", 1) in graph
    assert Use("tutor.codegen.emit", "tutor.geometry", None, 2) in graph
    assert Use("tutor.codegen.emit", "tutor.geometry", "_rule", 3) in graph


BROKEN = {  # file -> (its text, the rule it breaks)
    "tutor/scene/model.py": ("from ..render import Renderer\n", "scene imports nothing of the tutor"),
    "tutor/lighting/equation.py": ("from ..geometry import mesh_for\n", "lighting imports only scene"),
    "tutor/lighting/transforms.py": ("import moderngl\n", "lighting imports no GL"),
    "tutor/geometry/glut.py": ("from ..lighting import shade\n", "geometry imports only scene"),
    "tutor/codegen/emit.py": ("from ..render import glyphs\n", "codegen imports only scene and geometry"),
    "tutor/cimport/build.py": ("from ..codegen import program_text\n", "cimport imports only scene and geometry"),
    "tutor/render/glyphs.py": ("from ..app import state\n", "render imports only shaders, geometry, lighting and scene"),
    "tutor/accuracy/sweep.py": ("from imgui_bundle import imgui\n", "nothing below app imports imgui"),
    "tutor/bench/speed.py": ("from ..cli import main\n", "nothing imports cli"),
    "tutor/app/measure.py": ("from ..bench import speed\n", "only cli imports the benchmarks"),
    "tutor/scene/presets.py": ("from .io import _Reader\n", "no module takes another's private names"),
    "tutor/lessons/hints.py": ("from ..app import state\n", "lessons imports only scene, render, lighting, i18n and steps"),
    "tutor/lessons/scoring.py": ("import moderngl\n", "lessons imports no GL"),
    "tutor/grading/criteria.py": ("from ..app import state\n",
                                  "grading imports only lessons, cimport, scene, geometry, lighting, render and i18n"),
    "tutor/grading/placement.py": ("import moderngl\n", "grading imports no GL"),
    "tutor/app/view_targets.py": ("from ..render import uniforms\nuniforms._mat4\n", "no module takes another's private names"),
}


def test_each_rule_fails_when_broken(tmp_path):
    graph = _tree(tmp_path, {"tutor/render/uniforms.py": "def _mat4(m):\n    return m\n",
                             **{f: text for f, (text, _) in BROKEN.items()}})
    found = {(rule, u.importer) for rule, u in violations(graph)}
    expected = {(rule, module_name(tmp_path / f, tmp_path)) for f, (_, rule) in BROKEN.items()}
    assert found == expected
    assert {rule for rule, _ in found} == set(RULES)  # every rule has a case that breaks it


def test_what_the_rules_allow(tmp_path):
    graph = _tree(tmp_path, {
        "tutor/__main__.py": "from .cli import main\n",
        "tutor/cli.py": "from .bench import speed\nfrom .cliargs import Parser\n",
        "tutor/app/panels/chart.py": "from imgui_bundle import imgui\nfrom ...scene import Scene\n",
        "tutor/codegen/emit.py": "from .. import geometry\nfrom . import cfmt\n",
        "tutor/cimport/build.py": "from .. import geometry\nfrom ..scene import presets\nfrom .gl import GL\n",
        "tutor/geometry/__init__.py": "from . import teapot_bezier as _teapot\n",
        "tutor/render/renderer.py": "import moderngl\nfrom ..shaders import variants\n",
        "tutor/scene/io.py": "from . import presets\nfrom .model import Material\n",
    })
    assert violations(graph) == [], _show(violations(graph))


# --- GL's matrix calls are written once ---------------------------------------------------------------------

#: GL's and GLU's matrix calls: only tutor.scene.matrices defines them (at a module's top level; a helper
#: nested in a function, like export-c's ortho() line builder, writes no matrix).
MATRIX_CALLS = {"translate", "rotate", "scale", "frustum", "ortho", "perspective", "look_at"}
MATRIX_MODULE = "tutor.scene.matrices"


def matrix_writers(root: Path, package: str = "tutor") -> list[tuple[str, str, int]]:
    """(module, function, line) for each top-level function named like a GL matrix call outside the matrix module."""
    found = []
    for path in sorted((root / package).rglob("*.py")):
        me = module_name(path, root)
        if me == MATRIX_MODULE:
            continue
        for node in ast.parse(path.read_text(encoding="utf-8"), str(path)).body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name in MATRIX_CALLS:
                found.append((me, node.name, node.lineno))
    return found


def test_only_the_matrix_module_writes_gl_matrices():
    assert (ROOT / "tutor" / "scene" / "matrices.py").is_file()
    assert not matrix_writers(ROOT), "\n".join(f"{m} line {n}: def {f}() (GL's matrix calls live in {MATRIX_MODULE})"
                                               for m, f, n in matrix_writers(ROOT))


def test_matrix_rule_fails_when_broken(tmp_path):
    _tree(tmp_path, {
        "tutor/scene/matrices.py": "def look_at(eye, center, up):\n    pass\n",
        "tutor/cimport/matrices.py": "from ..scene.matrices import look_at\n\ndef look_at(eye, center, up):\n    pass\n",
        "tutor/lighting/transforms.py": "import numpy\n\ndef perspective(fovy, aspect, near, far):\n    pass\n",
        "tutor/codegen/emit.py": "def emit():\n    def ortho(a, b):\n        return a\n    return ortho\n",
    })
    assert matrix_writers(tmp_path) == [("tutor.cimport.matrices", "look_at", 3),
                                        ("tutor.lighting.transforms", "perspective", 3)]
