"""Hostile files from grammars (hypothesis), and the budget every load must keep, as a property.

Three grammars: TOML scenes (a valid scene with fields replaced by hostile values, or a few bytes
damaged), OBJ models with their MTL files (hostile numbers, indices, many faces, many ``mtllib``
lines, long lines), and GLUT C programs (hostile numbers in GL calls, loops, recursion, deep
nesting, long expressions, macro chains).  Each case is written to a folder and loaded as the
commands load it; :func:`check_case` then holds it to the budget:

- it ends within :data:`BUDGET_S` (counted here: a :class:`tutor.scene.progress.Progress` with
  that deadline runs around it, so a loader's own checks stop it there, and the time is measured);
- it raises only the tutor's own errors (SceneError, GeometryError, CImportError), each problem
  one line; no other exception;
- it loses nothing: a scene that loads is written and read back equal, and its export runs;
  an OBJ model has one triangle per fan triangle of its faces, all of its numbers finite.

:data:`PROFILES`: ``ci`` (fixed seed, few examples: tests/test_fuzz.py) and ``long``
(``tutor bench fuzz [--seconds S]``: batches of random cases until the time is up, then cases
per second and the slowest case).  :data:`KNOWN_GAPS` lists the kinds of case the ``ci``
profile would leave out because the tutor does not bound them yet (none now); the long profile
keeps every kind and reports each failure.

Needs hypothesis (the ``test`` extra).
"""

from __future__ import annotations

import json
import math
import tempfile
import time
from dataclasses import dataclass, fields as dc_fields
from pathlib import Path

from hypothesis import HealthCheck, Phase, settings
from hypothesis import strategies as st

#: Seconds one load may take (the issue's budget for a command).
BUDGET_S = 10.0

_COMMON = dict(deadline=None, database=None, suppress_health_check=list(HealthCheck))
settings.register_profile("ci", derandomize=True, max_examples=60, print_blob=False, **_COMMON)
# long: no shrinking (a case over the budget costs the whole budget each time it is tried again)
settings.register_profile("long", derandomize=False, max_examples=25, phases=[Phase.generate], **_COMMON)
PROFILES = ("ci", "long")

#: Cases the ``ci`` profile does not generate, and why (the long profile does): remove an entry
#: once the branch that bounds it is merged.
KNOWN_GAPS: dict[str, str] = {}  # none since import-c's and the OBJ reader's limits (issue 24)


# -- TOML scenes ------------------------------------------------------------------------------


class Raw(str):
    """TOML text written as it is (nesting too deep to build as Python values)."""


def toml_value(v) -> str:
    if isinstance(v, Raw):
        return str(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{json.dumps(k)} = {toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def toml_text(doc: dict) -> str:
    return "".join(f"{json.dumps(k)} = {toml_value(v)}\n" for k, v in doc.items())


def _keys() -> list[str]:
    from ..scene import Camera, Light, LightModel, LookAt, Material, Object, Perspective, Scene, State
    from ..scene import io as scene_io
    from ..scene.model import SHAPE_ARGS

    return sorted(
        {f.name for cls in (Scene, Camera, LookAt, Perspective, State, LightModel, Light, Material, Object)
         for f in dc_fields(cls)}
        | {name for args in SHAPE_ARGS.values() for name, _ in args}
        | set(scene_io.TOP_KEYS) | {"ambient_and_diffuse", "face", "mode", "rotate", "scale", "translate", "x"}
    )


KEYS = _keys()
NUMBERS = [0, -0.0, 1e-320, 5e-324, 1e-45, 1e-38, 3.4028234e38, 3.5e38, 1e39, 1e308, -1e308, math.inf, -math.inf,
           math.nan, 10**30, 2**63, -(2**63), -1, 1, 2, 4096, 4097, 10**6, 90.0001, 180, 128.5, 0.5]


def hostile() -> st.SearchStrategy:
    depth = st.integers(200, 1500)
    leaf = st.one_of(
        st.sampled_from(NUMBERS), st.floats(allow_nan=True, allow_infinity=True), st.integers(-(10**40), 10**40),
        st.booleans(), st.text(max_size=30), st.sampled_from(["INFINITY", "a\nb", "\x00", "sphere", "triangles", "x" * 5000]),
        st.just(Raw("1979-05-27T07:32:00Z")), st.just(Raw("9" * 5000)), st.just({}), st.just([]),
    )
    deep = st.one_of(depth.map(lambda d: Raw("[" * d + "]" * d)), depth.map(lambda d: Raw("{a=" * d + "1" + "}" * d)))
    small = st.recursive(leaf, lambda inner: st.lists(inner, max_size=6) | st.dictionaries(st.sampled_from(KEYS), inner, max_size=4),
                         max_leaves=12)
    return st.one_of(small, deep, st.lists(st.sampled_from(NUMBERS), min_size=2, max_size=6))


def like(value) -> st.SearchStrategy:
    """Values of ``value``'s own type, hostile within it."""
    if isinstance(value, bool):
        return st.booleans()
    if isinstance(value, (int, float)):
        return st.one_of(st.sampled_from(NUMBERS), st.floats(-1e6, 1e6), st.floats(width=32), st.integers(-3, 5000))
    if isinstance(value, str):
        return st.one_of(st.text(max_size=40), st.sampled_from(["INFINITY", "main", "two\nlines", "*/ int x; /*", '"\\']))
    if isinstance(value, list) and value and all(isinstance(x, (int, float)) for x in value):
        return st.lists(like(0.0), min_size=len(value), max_size=len(value))
    return hostile()


BASES = ["light", "hw5", "teapots", "two-side", "spotlight", "fails-poles"]


@st.composite
def hostile_docs(draw) -> dict:
    """A shipped scene as a dict with one to three of its fields (or new keys) hostile."""
    from ..scene import load_scene, scene_to_dict

    doc = scene_to_dict(load_scene(draw(st.sampled_from(BASES))))
    if draw(st.booleans()):
        doc.setdefault("objects", []).append({"shape": "triangles", "vertices": [[0, 0], [1, 0], [0, 1]]})
    for _ in range(draw(st.integers(1, 3))):
        node = doc
        while True:  # walk down to a container, then replace or add one of its items
            if isinstance(node, dict):
                known = node and draw(st.integers(0, 9))  # mostly a key the file has
                key = draw(st.sampled_from(sorted(node) if known else KEYS))
                child = node.get(key)
            elif isinstance(node, list) and node:
                key = draw(st.integers(0, len(node) - 1))
                child = node[key]
            else:
                break
            if isinstance(child, (dict, list)) and child and draw(st.integers(0, 4)):
                node = child
                continue
            if draw(st.integers(0, 9)) == 0 and isinstance(child, list):
                node[key] = child * draw(st.integers(2, 1200))  # many objects, lights, vertices...
            elif draw(st.integers(0, 3)):
                node[key] = draw(like(child))  # the same type: mostly still a scene, at its edges
            else:
                node[key] = draw(hostile())
            break
    return doc


def toml_scenes() -> st.SearchStrategy:
    """Scene files: ``{"scene.toml": text}``."""
    return hostile_docs().map(lambda doc: {"scene.toml": toml_text(doc)})


# -- OBJ and MTL ------------------------------------------------------------------------------

OBJ_NUMBERS = ["0", "1", "-1", "0.5", "-0", "1e-45", "1e-320", "nan", "inf", "-inf", "1e", "--1",
               "0x10", "1_0", "\u0663", "9" * 400, "+2", ".5", "5.", "1,5", "", "1e-7"]
BEYOND_FLOAT32 = ["1e39", "-1e39", "3.5e38", "1e308", "3.4028234e38", "-3.4028234e38", "1e20"]


def _obj_number(beyond: bool, hostile: bool) -> st.SearchStrategy:
    fine = st.one_of(st.floats(-1e3, 1e3, allow_nan=False).map(repr), st.integers(-5, 5).map(str),
                     st.sampled_from(["-0", "1e-45", "1e-320", "+2", ".5", "5.", "1e-7", "1e15"]))
    if not hostile:  # a model that should load: numbers at float32's edges, none wrong
        return fine
    plain = st.one_of(fine, fine, fine, st.sampled_from(OBJ_NUMBERS))
    return st.one_of(plain, st.sampled_from(BEYOND_FLOAT32)) if beyond else plain


def _index(nv: int, hostile: bool) -> st.SearchStrategy:
    valid = st.integers(1, max(1, nv)).map(str)
    back = st.integers(-max(1, nv), -1).map(str)
    forms = st.sampled_from(["1//1", "1/1", "1/1/1", "-1/-1/-1"]) if nv else valid
    if not hostile:
        return st.one_of(valid, valid, back, forms)
    bad = st.sampled_from(["0", str(nv + 1), str(10**30), "a", "1/", "/1", "1/1/1/1", "1.5", "1/2/99"])
    return st.one_of(valid, valid, valid, valid, back, forms, bad)


@st.composite
def obj_models(draw, beyond_float32: bool = False, max_faces: int = 3000, max_mtllibs: int = 60) -> dict:
    """An OBJ model, its MTL file and a scene that draws it: ``{"scene.toml", "m.obj", "m.mtl"}``;
    ``"faces"`` holds the fan triangles its f lines make, for the check."""
    hostile = draw(st.booleans())  # half the models hostile in their numbers and indices, half at their edges
    number = _obj_number(beyond_float32, hostile)
    nv = draw(st.integers(0 if hostile else 3, 12))
    lines = [f"v {draw(number)} {draw(number)} {draw(number)}" + (f" {draw(number)}" if draw(st.booleans()) else "")
             for _ in range(nv)]
    lines += [f"vn {draw(number)} {draw(number)} {draw(number)}" for _ in range(draw(st.integers(0 if hostile else 1, 3)))]
    lines += [f"vt {draw(number)}" for _ in range(draw(st.integers(0 if hostile else 1, 2)))]
    if not hostile:
        lines.append("f 1 2 3")
    for _ in range(draw(st.integers(0, 12))):
        kind = draw(st.sampled_from(["f", "f", "f", "usemtl", "g", "mtllib", "#", "long", "many", "strip", "junk"]))
        if kind == "f":
            lines.append("f " + " ".join(draw(st.lists(_index(nv, hostile), max_size=7,
                                                       min_size=3 if not hostile or draw(st.integers(0, 5)) else 0))))
        elif kind == "usemtl":
            lines.append("usemtl " + draw(st.sampled_from(["a", "b", "missing", "", "a b"])))
        elif kind == "g":
            lines.append("g " + draw(st.sampled_from(["one", "two", "", "g" * 300])))
        elif kind == "mtllib":
            name = draw(st.sampled_from(["m.mtl", "none.mtl", "m.mtl m.mtl", "../m.mtl", "/dev/zero", "."]))
            lines += ["mtllib " + name] * draw(st.integers(1, max_mtllibs))
        elif kind == "#":
            lines.append("# " + "x" * draw(st.integers(0, 100_000)))
        elif kind == "long":
            count = draw(st.integers(4, 20_000))
            lines.append("v " + " ".join(["1"] * count) if hostile else "f " + " ".join(["1", "2", "3"] * (count // 3)))
        elif kind == "many" and nv >= 3:
            lines += ["f 1 2 3"] * draw(st.integers(1, max_faces))
        elif kind == "strip" and nv >= 3:
            lines.append("f " + " ".join(str(1 + k % nv) for k in range(draw(st.integers(3, max_faces)))))
        elif hostile:
            lines.append(draw(st.sampled_from(["vx 1 2 3", "f", "v", "\x00", "s off", "o name", "f 1 2 3 \\"])))
        else:
            lines.append(draw(st.sampled_from(["vx 1 2 3", "s off", "o name", "\t", "l 1 2", "p 1"])))
    mtl = []
    for name in draw(st.lists(st.sampled_from(["a", "b", "a", ""]), max_size=4)):
        mtl.append(f"newmtl {name}")
        for key in draw(st.lists(st.sampled_from(["Ka", "Kd", "Ks", "Ke", "Ns", "d", "Tr", "illum"]), max_size=5)):
            count = draw(st.integers(0, 4)) if hostile else 3 if key[0] == "K" else 1
            mtl.append(f"{key} " + " ".join(draw(number) for _ in range(count)))
    options = ["", 'normals = "facet"\n', 'normals = "file"\n', 'unitize = false\n', 'materials = "object"\n',
               'smoothing_angle = 0\n']
    options += ['smoothing_angle = 1e39\n', 'smoothing_angle = -5\n', 'normals = "flat"\n'] if hostile else []
    options = draw(st.sampled_from(options))
    scene = f'format = 1\n[[objects]]\nshape = "obj"\npath = "m.obj"\n{options}'
    return {"scene.toml": scene, "m.obj": "\n".join(lines) + "\n", "m.mtl": "\n".join(mtl) + "\n"}


# -- C programs -------------------------------------------------------------------------------

C_NUMBERS = ["0", "1", "-1", "0.5f", "2.0", "1e39", "-1e39f", "3.4028235e38", "1e-45f", "2147483647", "-2147483648",
             "4294967296", "0x7fffffff", "1e308", "(0.0/0.0)", "(1.0/0.0)", "9223372036854775807", "128.5",
             "90.0001", "180", "-0.0", "1e-320", "'a'", "(1 << 31)", "(1 << 40)", "(2147483647 + 1)"]
C_COUNTS = ["0", "1", "3", "8", "-1", "100", "1000", "100000", "2000000000"]
LIGHTS = ["GL_LIGHT0", "GL_LIGHT1", "GL_LIGHT7", "GL_LIGHT0 + 8", "GL_LIGHT0 + 100000", "0"]
PARAMS = ["GL_POSITION", "GL_DIFFUSE", "GL_AMBIENT", "GL_SPECULAR", "GL_SPOT_DIRECTION", "GL_SPOT_CUTOFF",
          "GL_SPOT_EXPONENT", "GL_CONSTANT_ATTENUATION", "GL_SHININESS", "GL_EMISSION", "12345"]


def _c_statement(draw, depth: int, endless: bool) -> str:
    n = lambda: draw(st.sampled_from(C_NUMBERS))  # noqa: E731
    # loop counts: in ci, nested loops stay small (a nest of big ones is an endless loop in effect)
    k = lambda: draw(st.sampled_from(C_COUNTS if endless else C_COUNTS[:5] if depth else C_COUNTS[:7]))  # noqa: E731
    choices = ["rotate", "translate", "scale", "light", "lightv", "material", "materialv", "enable", "sphere",
               "torus", "teapot", "cube", "push", "attrib", "list", "for", "call", "expr", "paren", "block",
               "div", "index", "pop"]
    if endless:  # loops of 2e9 steps and for (;;): import-c's step limit stops them
        choices += ["forever", "while"]
    kind = draw(st.sampled_from(choices))
    inner = (lambda: _c_statement(draw, depth + 1, endless)) if depth < 3 else (lambda: "glRotatef(1, 0, 0, 1);")
    if kind == "rotate":
        return f"glRotatef({n()}, {n()}, {n()}, {n()});"
    if kind == "translate":
        return f"glTranslatef({n()}, {n()}, {n()});"
    if kind == "scale":
        return f"glScalef({n()}, {n()}, {n()});"
    if kind == "light":
        return f"glLightf({draw(st.sampled_from(LIGHTS))}, {draw(st.sampled_from(PARAMS))}, {n()});"
    if kind == "lightv":
        return (f"{{ GLfloat v[] = {{{n()}, {n()}, {n()}, {n()}}}; "
                f"glLightfv({draw(st.sampled_from(LIGHTS))}, {draw(st.sampled_from(PARAMS))}, v); }}")
    if kind == "material":
        return f"glMaterialf(GL_FRONT, {draw(st.sampled_from(PARAMS))}, {n()});"
    if kind == "materialv":
        return f"{{ GLfloat m[4] = {{{n()}, {n()}, {n()}, {n()}}}; glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m); }}"
    if kind == "enable":
        return f"glEnable({draw(st.sampled_from(LIGHTS + ['GL_LIGHTING', 'GL_DEPTH_TEST', 'GL_NORMALIZE', '99999']))});"
    if kind == "sphere":
        return f"glutSolidSphere({n()}, {draw(st.sampled_from(C_COUNTS))}, {draw(st.sampled_from(C_COUNTS))});"
    if kind == "torus":
        return f"glutSolidTorus({n()}, {n()}, {draw(st.sampled_from(C_COUNTS))}, {draw(st.sampled_from(C_COUNTS))});"
    if kind == "teapot":
        return f"glutSolidTeapot({n()});"
    if kind == "cube":
        return f"glutSolidCube({n()});"
    if kind == "push":
        return f"glPushMatrix(); {inner()} glPopMatrix();"
    if kind == "pop":
        return "glPopMatrix();"
    if kind == "attrib":
        return f"glPushAttrib(GL_LIGHTING_BIT); {inner()} glPopAttrib();"
    if kind == "list":
        return f"glNewList(1, GL_COMPILE); {inner()} glEndList(); glCallList(1);"
    if kind == "for":
        return f"for (i = 0; i < {k()}; i++) {{ {inner()} }}"
    if kind == "call":
        return f"depth({draw(st.sampled_from(['0', '10', '99', '100', '101', '100000', '-5']))});"
    if kind == "expr":
        return f"x = {' + '.join(['1'] * draw(st.integers(1, 3000)))};"
    if kind == "paren":
        d = draw(st.integers(1, 600))
        return f"x = {'(' * d}1{')' * d};"
    if kind == "block":
        d = draw(st.integers(1, 400))
        return "{" * d + inner() + "}" * d
    if kind == "div":
        return f"x = {n()} / {draw(st.sampled_from(['0', 'x - x', '1']))};"
    if kind == "index":
        return f"{{ int a[4]; a[{draw(st.sampled_from(['0', '3', '4', '-1', '100000000']))}] = 1; }}"
    if kind == "forever":
        return f"for (;;) {{ {inner()} }}"
    return "while (1) glRotatef(1, 0, 0, 1);"


@st.composite
def c_programs(draw, endless: bool = False) -> dict:
    """A GLUT program: ``{"prog.c": text}``; its display callback a few hostile statements."""
    body = " ".join(_c_statement(draw, 0, endless) for _ in range(draw(st.integers(0, 6))))
    macros = ""
    if draw(st.integers(0, 4)) == 0:  # a macro chain: each level doubles the one below
        levels = draw(st.integers(1, 40 if endless else 14))  # over 14: the preprocessor's expansion limit
        macros = "#define a0 x\n" + "".join(f"#define a{i} a{i - 1} + a{i - 1}\n" for i in range(1, levels + 1))
        body += f" x = a{levels};"
    header = draw(st.sampled_from(["#include <GL/glut.h>\n", "#include <GL/glut.h>\n#include <math.h>\n",
                                   "#include <GL/glut.h>\n#include \"missing.h\"\n", "#include </etc/passwd>\n", ""]))
    line = draw(st.sampled_from(["", "/*" + "x" * 200_000 + "*/\n", "int " + "y" * 5000 + ";\n"]))
    return {"prog.c": (
        f"{header}{macros}{line}static int i; static double x;\n"
        "static int depth(int n) { return n <= 0 ? 0 : depth(n - 1) + 1; }\n"
        f"static void display(void) {{ {body} }}\n"
        "int main(int argc, char **argv) { glutInit(&argc, argv); glutInitWindowSize(300, 300); "
        "glutCreateWindow(\"fuzz\"); glutDisplayFunc(display); glutMainLoop(); return 0; }\n")}


def grammars(profile: str = "ci") -> dict[str, st.SearchStrategy]:
    """Each kind of case and its strategy; ``ci`` leaves out :data:`KNOWN_GAPS` and keeps sizes small."""
    ci = profile == "ci"
    return {
        "toml": toml_scenes(),
        "obj": obj_models(beyond_float32=True, max_faces=3000 if ci else 2_500_000, max_mtllibs=600 if ci else 6000),
        "c": c_programs(endless=True),
    }


# -- the budget, checked ----------------------------------------------------------------------


@dataclass
class Outcome:
    kind: str
    result: str  # "loaded" or "refused"
    seconds: float
    first_line: str  # the first problem or warning, for the report


def _one_line(text: str, what: str) -> None:
    assert text and "\n" not in text and "\r" not in text, f"{what} is not one line: {text!r}"


def _write(folder: Path, case: dict) -> None:
    for name, text in case.items():
        (folder / name).write_text(text, encoding="utf-8", errors="surrogatepass")


def _expected_triangles(obj_text: str) -> int:
    return sum(max(0, len(line.split()) - 3) for line in obj_text.splitlines() if line.split()[:1] == ["f"])


def _load_scene(folder: Path, case: dict) -> tuple[str, str]:
    import numpy as np

    from ..codegen import ExportError, program_text, snippet_text
    from ..geometry import GeometryError, model_warnings, object_model
    from ..scene import SceneError, dumps_scene, load_scene, parse_scene

    try:
        scene = load_scene(folder / "scene.toml")
        warnings = model_warnings(scene)
    except SceneError as e:
        assert e.problems, "a SceneError with no problem"
        for p in e.problems:
            _one_line(str(p), "a problem")
        return "refused", str(e.problems[0])
    except GeometryError as e:
        _one_line(str(e), "a model's error")
        return "refused", str(e)
    for w in warnings:
        _one_line(w, "a warning")
    again = parse_scene(dumps_scene(scene, base_dir=folder), "again.toml", base_dir=folder)
    assert again == scene, "the scene written and read back is not the scene"
    for o in scene.objects:
        if o.shape == "obj":
            mesh = object_model(o).mesh
            if "m.obj" in case:
                assert len(mesh.indices) == _expected_triangles(case["m.obj"]), "triangles lost or made up"
            assert np.isfinite(mesh.positions).all() and np.isfinite(mesh.normals).all(), "a number not finite"
    try:
        program_text(scene)
    except ExportError as e:  # too large a model to write as C arrays: export-c's one line
        _one_line(str(e), "export-c's refusal")
    snippet_text(scene)
    return "loaded", warnings[0] if warnings else ""


def _import_c(folder: Path) -> tuple[str, str]:
    from ..cimport import CImportError, import_c
    from ..scene import dumps_scene, parse_scene

    try:
        result = import_c(folder / "prog.c", "prog.c")
    except CImportError as e:
        _one_line(str(e), "import-c's error")
        assert str(e).startswith("prog.c"), f"import-c's error does not name the program: {e}"
        return "refused", str(e)
    for w in result.warnings:
        _one_line(w, "a warning")
    assert parse_scene(dumps_scene(result.scene), "again.toml") == result.scene, "the imported scene does not read back"
    return "loaded", result.warnings[0] if result.warnings else ""


def check_case(kind: str, case: dict, budget_s: float = BUDGET_S) -> Outcome:
    """Load ``case`` (file name -> text) as the commands do, holding it to the budget (see the module)."""
    from ..scene import progress

    with tempfile.TemporaryDirectory(prefix="tutor-fuzz-") as tmp:
        folder = Path(tmp)
        _write(folder, case)
        t0 = time.perf_counter()
        try:
            with progress.running(progress.Progress(deadline_s=budget_s)):
                result, line = _import_c(folder) if kind == "c" else _load_scene(folder, case)
        except progress.Cancelled as e:
            raise AssertionError(f"over the budget: {e}") from None
        seconds = time.perf_counter() - t0
    assert seconds <= budget_s, f"took {seconds:.1f} s, over the budget of {budget_s:g} s"
    return Outcome(kind, result, seconds, line)


# -- tutor bench fuzz -------------------------------------------------------------------------


def _batch(kind: str, strategy, stats: dict) -> str | None:
    """One hypothesis run of the long profile over ``kind``; the failure's text, or None."""
    from hypothesis import given

    @settings(settings.get_profile("long"))
    @given(case=strategy)
    def run(case):
        t0 = time.perf_counter()
        try:
            out = check_case(kind, case)
        except BaseException:
            stats["failed_case"] = _summary(case)
            raise
        finally:
            stats["cases"] += 1
            took = time.perf_counter() - t0
            if took > stats["slowest"][0]:
                stats["slowest"] = (took, kind, sorted(case), _summary(case))
        stats[out.result] += 1

    try:
        run()
    except AssertionError as e:
        return str(e).splitlines()[0] if str(e) else "AssertionError"
    except Exception as e:  # noqa: BLE001 - the exception a load let out: what the fuzzer is for
        return f"{type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''}"
    return None


def _summary(case: dict) -> str:
    sizes = ", ".join(f"{name} {len(text):,} chars" for name, text in sorted(case.items()))
    text = case.get("prog.c") or case.get("m.obj") or case.get("scene.toml", "")
    lines = [line for line in text.splitlines() if line.startswith(("static void display", "#define", "f ", "v "))]
    shown = " | ".join(lines)[:300] if lines else text[:160]
    return f"{sizes}: {shown!r}"


def main(argv: list[str] | None = None) -> int:
    from ..cliargs import Parser, float_arg

    ap = Parser(prog="tutor bench fuzz", description="hostile files from grammars, held to the budget")
    ap.add_argument("--seconds", type=float_arg(1.0, 86400.0), default=60.0, metavar="S", help="how long to fuzz (default 60)")
    ap.add_argument("--kind", choices=["toml", "obj", "c"], action="append", help="only these kinds (repeatable)")
    args = ap.parse_args(argv)
    kinds = {k: s for k, s in grammars("long").items() if not args.kind or k in args.kind}
    print(f"tutor bench fuzz: the long profile for {args.seconds:g} s; budget {BUDGET_S:g} s a case; "
          f"known gaps kept in: {', '.join(KNOWN_GAPS) or 'none'}")
    per = {k: {"cases": 0, "loaded": 0, "refused": 0, "seconds": 0.0, "slowest": (0.0, k, [], ""), "failures": []}
           for k in kinds}
    end = time.monotonic() + args.seconds
    while time.monotonic() < end:
        for kind, strategy in kinds.items():
            if time.monotonic() >= end:
                break
            t0 = time.monotonic()
            failure = _batch(kind, strategy, per[kind])
            per[kind]["seconds"] += time.monotonic() - t0
            if failure:
                per[kind]["failures"].append(failure)
                print(f"  {kind}: FAILED: {failure} -- the case: {per[kind].get('failed_case', '?')}")
    bad = 0
    for kind, s in per.items():
        rate = s["cases"] / s["seconds"] if s["seconds"] else 0.0
        took, _, names, summary = s["slowest"]
        print(f"{kind:5s} {s['cases']:6d} cases in {s['seconds']:6.1f} s = {rate:7.1f} cases/s; "
              f"{s['loaded']} loaded, {s['refused']} refused, {len(s['failures'])} failed; "
              f"slowest {took:.2f} s ({summary})")
        bad += len(s["failures"])
    return 1 if bad else 0
