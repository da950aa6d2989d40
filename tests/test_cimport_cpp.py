"""import-c reads the C++ that GLUT homework writes (tutor/cimport/cplusplus.py, docs/import-c.md "C++").

- Each construct of the subset in a small C++ program: the scene holds the numbers the C++ means
  (g++ first checks that each program is C++ it accepts, so the subset is real C++).
- What is not read is refused with one line, ``FILE:LINE: what``, naming the construct and its line.
- Two programs of our own in the style of C++ homework (tests/cpp_programs/) are built with g++ and
  freeglut, run under Xvfb and grabbed, and their windows compared with ``tutor render`` of the import:
  at least 99.9% of pixels within 1/255 (skipped without g++, Xvfb or the GLUT headers).
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import codegen_harness as harness
from tutor.cimport import CImportError, import_c

ROOT = Path(__file__).resolve().parent.parent
PROGRAMS = sorted((ROOT / "tests" / "cpp_programs").glob("*.cpp"))

HEAD = "#include <GL/glut.h>\n"
MAIN = """
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutCreateWindow("t");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""


def _gxx_accepts(path: Path) -> None:
    """The program is C++ that g++ accepts (skipped where there is no g++ or no GL headers)."""
    if shutil.which("g++") is None or not Path("/usr/include/GL/glut.h").is_file():
        return
    proc = subprocess.run(["g++", "-std=c++17", "-fsyntax-only", str(path)], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr


def _program(tmp_path: Path, text: str, name: str = "prog.cpp", check: bool = True) -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    if check:
        _gxx_accepts(path)
    return path


def _scene(tmp_path: Path, text: str, name: str = "prog.cpp"):
    return import_c(_program(tmp_path, text, name), name).scene


def _refusal(tmp_path: Path, text: str, name: str = "prog.cpp", check: bool = True) -> str:
    with pytest.raises(CImportError) as e:
        import_c(_program(tmp_path, text, name, check), name)
    message = str(e.value)
    assert "\n" not in message
    return message


def _spheres(scene) -> list:
    return [o for o in scene.objects if o.shape == "sphere"]


def _translation(obj) -> tuple:
    return next(t.values for t in obj.transform if t.kind == "translate")


# -- 1. headers, using namespace std, std:: ------------------------------------------------------------------

def test_cpp_headers_using_namespace_and_std_names(tmp_path):
    text = """#include <iostream>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>
#include <algorithm>
#include <GL/glut.h>
using namespace std;
using std::cout;
void display() { glutSolidSphere(std::sqrt(4.0) + ::fabs(-0.5), (int)std::floor(12.7), 8); }
""" + MAIN
    (sphere,) = _spheres(_scene(tmp_path, text))
    assert sphere.arg_dict["radius"] == 2.5 and sphere.arg_dict["slices"] == 12


def test_gccs_all_in_one_header(tmp_path):
    text = "#include <bits/stdc++.h>\n" + HEAD + "void display() { glutSolidSphere(sqrt(2.25), abs(-7), 4); }\n" + MAIN
    (sphere,) = _spheres(_scene(tmp_path, text))
    assert sphere.arg_dict["radius"] == 1.5 and sphere.arg_dict["slices"] == 7


def test_cpp_header_in_a_c_program_is_still_refused(tmp_path):
    message = _refusal(tmp_path, "#include <iostream>\nint main(void) { return 0; }\n", "prog.c", check=False)
    assert message.startswith("prog.c:1: #include <iostream>: refused (a C++ header")


def test_a_cpp_header_the_importer_does_not_have(tmp_path):
    message = _refusal(tmp_path, HEAD + "#include <memory>\nvoid display() {}\n" + MAIN)
    assert message.startswith("prog.cpp:2: #include <memory>: refused (a C++ library header the importer does not "
                              "have: docs/import-c.md lists those it reads)")


# -- 2. output and input statements ----------------------------------------------------------------------------

def test_cout_is_evaluated_for_its_side_effects_only(tmp_path):
    text = HEAD + """#include <iostream>
#include <iomanip>
using namespace std;
int slices = 10;
int more() { slices += 2; return slices; }
void display() {
    cout << "slices " << setw(4) << slices++ << std::endl;
    std::cerr << more() << '\\n';
    glutSolidSphere(1.0, slices, 8);
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    cout << "argument " << argv[1] << endl;  // argv[1] is not known: printed, never needed
    glutCreateWindow("t");
    glutDisplayFunc(display);
    glutMainLoop();
}
"""
    (sphere,) = _spheres(_scene(tmp_path, text))
    assert sphere.arg_dict["slices"] == 13  # 10, ++ -> 11, more() -> 13


def test_the_programs_own_type_of_a_library_name_is_its_own(tmp_path):
    """``struct list``, ``typedef ... stack``: the program's types, though std:: has classes of those names."""
    text = HEAD + """struct list { float r; struct list *next; };
typedef struct list stack;
void display() {
    struct list second = { 0.5f, 0 };
    list first = { 1.0f, &second };
    stack top = first;
    glutSolidSphere(top.r + top.next->r, 10, 10);
}
""" + MAIN
    (sphere,) = _spheres(_scene(tmp_path, text))
    assert sphere.arg_dict["radius"] == 1.5


def test_cin_is_refused_with_its_line(tmp_path):
    text = HEAD + "#include <iostream>\nusing namespace std;\nint n;\nvoid display() {}\n" \
                  "int main() {\n    cin >> n;\n    return 0;\n}\n"
    assert _refusal(tmp_path, text) == "prog.cpp:7: cin >> reads input at run time: refused (the scene must be " \
                                       "known at start-up)"


# -- 3. bool, nullptr, const sizes, casts, declarations anywhere ---------------------------------------------

def test_bool_nullptr_const_sizes_and_casts(tmp_path):
    text = HEAD + """const int N = 3;
float radii[N] = { 0.25f, 0.5f, 0.75f };
bool big = false;
const char *name = nullptr;
void display() {
    if (name == nullptr && !big) big = true;
    for (int i = 0; i < N; i++) {
        float r = static_cast<float>(radii[i]) * float(2);
        int slices = int(r * 10.9f);
        if (big) glutSolidSphere(r, slices, reinterpret_cast<int>(8));
    }
}
""" + MAIN
    spheres = _spheres(_scene(tmp_path, text))
    assert [s.arg_dict["radius"] for s in spheres] == [0.5, 1.0, 1.5]
    assert [s.arg_dict["slices"] for s in spheres] == [5, 10, 16]


# -- 4. references ------------------------------------------------------------------------------------------

def test_reference_parameters_and_locals(tmp_path):
    text = HEAD + """struct Ball { float x, r; };
Ball balls[2] = { { 1.0f, 0.5f }, { -1.0f, 0.25f } };
void grow(float &r, const float &by) { r = r + by; }
void move(Ball &b, float dx) { b.x += dx; grow(b.r, 0.5f); }
void display() {
    float &first = balls[0].r;
    first = 2.0f;
    Ball &second = balls[1];
    move(second, 3.0f);
    for (int i = 0; i < 2; i++) {
        glPushMatrix();
        glTranslatef(balls[i].x, 0, 0);
        glutSolidSphere(balls[i].r, 10, 10);
        glPopMatrix();
    }
}
""" + MAIN
    spheres = _spheres(_scene(tmp_path, text))
    assert [s.arg_dict["radius"] for s in spheres] == [2.0, 0.75]
    assert [_translation(s)[0] for s in spheres] == [1.0, 2.0]


# -- 5. default arguments, 7. overloading by arity -------------------------------------------------------------

def test_default_arguments_are_filled_in(tmp_path):
    text = HEAD + """void ball(float r = 1.0f, int slices = 16, int stacks = 8);
void display() {
    ball();
    ball(2.0f);
    ball(3.0f, 20);
}
void ball(float r, int slices, int stacks) { glutSolidSphere(r, slices, stacks); }
""" + MAIN
    spheres = _spheres(_scene(tmp_path, text))
    assert [(s.arg_dict["radius"], s.arg_dict["slices"], s.arg_dict["stacks"]) for s in spheres] == \
        [(1.0, 16, 8), (2.0, 16, 8), (3.0, 20, 8)]


def test_overloading_by_the_number_of_arguments(tmp_path):
    text = HEAD + """void shape(float r) { glutSolidSphere(r, 10, 10); }
void shape(float r, float h) { glutSolidCone(r, h, 10, 10); }
void shape() { glutSolidCube(1.0); }
void display() { shape(); shape(0.5f); shape(0.5f, 2.0f); }
""" + MAIN
    assert [o.shape for o in _scene(tmp_path, text).objects] == ["cube", "sphere", "cone"]


def test_a_variadic_function_is_what_it_is_in_c(tmp_path):
    """``f(int, ...)`` called with more arguments than it names, and ``g()``: the lowering passes them on
    as they are, so the .cpp file meets the interpreter exactly as the .c file does."""
    text = HEAD + """#include <stdarg.h>
int lines = 0;
int slices() { return 6 + lines; }
void say(int row, const char *fmt, ...) { lines += row; }
void display() { glutSolidSphere(1.0, slices(), 4); say(2, "%d %d", 1, 2); }
""" + MAIN
    as_c = import_c(_program(tmp_path, text, "prog.c", False), "prog.c").scene
    as_cpp = _scene(tmp_path, text)
    assert as_c.objects == as_cpp.objects  # the interpreter follows variadic functions (tests/test_cimport_decl.py)
    assert [(o.shape, o.arg("slices")) for o in as_c.objects] == [("sphere", 6)]


def test_overloading_by_type_is_refused(tmp_path):
    text = HEAD + "void f(int a) {}\nvoid f(float a) {}\nvoid display() { f(1); }\n" + MAIN
    # both have one parameter: which one a call means depends on the type, which the lowering does not follow
    message = _refusal(tmp_path, text)
    assert message.startswith("prog.cpp:") and "\n" not in message


# -- 6. classes and structs with member functions -----------------------------------------------------------

CLASSES = HEAD + """#include <cmath>
struct Vec3 {
    float x, y, z;
    Vec3() : x(0), y(0), z(0) {}
    Vec3(float a, float b, float c) : x(a), y(b), z(c) {}
    float length() const { return std::sqrt(x * x + y * y + z * z); }
    Vec3 scaled(float s) const { return Vec3(x * s, y * s, z * s); }
};
class Planet {
public:
    Planet(float r, Vec3 at);
    void draw();
    float radius() const { return r; }
    int slices = 12;
private:
    float r;
    Vec3 pos;
    void place() { glTranslatef(pos.x, pos.y, this->pos.z); }
};
Planet::Planet(float radius, Vec3 at) : r(radius), pos(at) {}
void Planet::draw() {
    glPushMatrix();
    place();
    glutSolidSphere(radius(), slices, 8);
    glPopMatrix();
}
Planet sun(1.0f, Vec3(0, 0, 0));
Planet *current = &sun;
void display() {
    Vec3 v(3, 4, 0);
    Planet earth(0.5f, v.scaled(0.5f));
    earth.slices = int(v.length()) * 4;
    sun.draw();
    earth.draw();
    current->draw();
}
""" + MAIN


def test_classes_with_constructors_and_member_functions(tmp_path):
    spheres = _spheres(_scene(tmp_path, CLASSES))
    assert [s.arg_dict["radius"] for s in spheres] == [1.0, 0.5, 1.0]
    assert [s.arg_dict["slices"] for s in spheres] == [12, 20, 12]  # the member's initializer; |(3,4,0)| * 4
    assert _translation(spheres[1]) == (1.5, 2.0, 0.0)


def test_member_functions_overloaded_by_the_number_of_arguments(tmp_path):
    text = HEAD + """struct Shape {
    float size;
    Shape(float s) : size(s) {}
    void draw() { glutSolidCube(size); }
    void draw(int slices);
};
void Shape::draw(int slices) { glutSolidSphere(size, slices, slices); }
void display() { Shape s(2.0f); s.draw(); s.draw(6); }
""" + MAIN
    objects = _scene(tmp_path, text).objects
    assert [o.shape for o in objects] == ["cube", "sphere"] and objects[1].arg_dict["slices"] == 6


def test_a_call_with_the_wrong_count_names_the_member_function(tmp_path):
    text = HEAD + """struct Ball {
    float r;
    Ball(float radius) { r = radius; }
    void draw(int slices) { glutSolidSphere(r, slices, slices); }
};
void display() {
    Ball b(1.0f);
    b.draw();
}
""" + MAIN
    assert _refusal(tmp_path, text, check=False) == "prog.cpp:9: Ball::draw() takes 1 arguments, called with 0"
    wrong = text.replace("b.draw();", "b.draw(8);").replace("Ball b(1.0f);", "Ball b(1.0f, 2.0f);")
    assert _refusal(tmp_path, wrong, check=False) == "prog.cpp:8: Ball::Ball() takes 1 arguments, called with 2"


def test_a_forward_declared_class_and_brace_initialized_aggregates(tmp_path):
    text = HEAD + """class Ball;
void drawBall(const Ball *b);
struct Place { float x, y, z; };
class Ball {
public:
    float r;
    Place at;
};
void drawBall(const Ball *b) {
    glPushMatrix();
    glTranslatef(b->at.x, b->at.y, b->at.z);
    glutSolidSphere(b->r, 10, 10);
    glPopMatrix();
}
Ball ball{0.5f, {1.0f, 2.0f, 3.0f}};
void display() { Place p{4, 5, 6}; ball.at = p; drawBall(&ball); }
""" + MAIN
    (sphere,) = _spheres(_scene(tmp_path, text))
    assert sphere.arg_dict["radius"] == 0.5 and _translation(sphere) == (4.0, 5.0, 6.0)


def test_functions_returning_references(tmp_path):
    text = HEAD + """struct Vec3 {
    float x, y, z;
    Vec3 &scale(float s) { x *= s; y *= s; z *= s; return *this; }
    float &at(int i) { if (i == 0) return x; if (i == 1) return y; return z; }
    float sum() const { return x + y + z; }
};
float radii[3] = { 0.5f, 1.0f, 1.5f };
float &radius(int i) { return radii[i]; }
void display() {
    Vec3 v = { 1, 2, 3 };
    v.scale(2).scale(0.5f).at(2) = 0.25f;   // both scales on v itself, then its z set
    radius(1) += v.scale(1).sum();          // 1 + (1 + 2 + 0.25)
    glutSolidSphere(radius(1), 10, 10);
    glutSolidSphere(v.at(2), 10, 10);
}
""" + MAIN
    assert [s.arg_dict["radius"] for s in _spheres(_scene(tmp_path, text))] == [4.25, 0.25]


def test_a_global_object_is_made_before_main(tmp_path):
    text = HEAD + """float made = 0;
struct Counter { int n; Counter(int start) { n = start; made += 1; } };
Counter counter(5);
void display() { glutSolidSphere(made + counter.n, 10, 10); }
""" + MAIN
    (sphere,) = _spheres(_scene(tmp_path, text))
    assert sphere.arg_dict["radius"] == 6.0


@pytest.mark.parametrize("text, line, what", [
    ("template <typename T> T twice(T x) { return x + x; }", 2, "C++ construct templates is not read"),
    ("float *p = new float[3];", 2, "C++ construct new (dynamic memory) is not read"),
    ("struct V { float x; V operator+(V o); };", 2, "C++ construct operator overloading is not read"),
    ("struct A { int a; };\nstruct B : public A { int b; };", 3, "C++ construct struct B : base (inheritance)"),
    ("#include <vector>\nstd::vector<float> sizes;", 3, "C++ construct std::vector is not read"),
    ("class Shape { public: virtual void draw() {} };", 2, "C++ construct virtual functions is not read"),
    ("namespace solar { int n; }", 2, "C++ construct namespaces is not read"),
    ("#include <string>\nstd::string title = \"t\";", 3, "C++ construct std::string is not read"),
    ("enum class Mode { solid, wire };", 2, "C++ construct enum class (a scoped enumeration) is not read"),
    ("float r[3];\nfloat sum() {\n  float s = 0;\n  for (float x : r) s += x;\n  return s;\n}", 5,
     "C++ construct a range-based for is not read"),
    ("auto r = 1.0f;", 2, "C++ construct auto (type deduction) is not read"),
    ("struct P { static int count; };", 2, "C++ construct a static member of P is not read"),
])
def test_what_is_not_read_is_one_line_naming_it(tmp_path, text, line, what):
    program = HEAD + text + "\nvoid display() {}\n" + MAIN
    message = _refusal(tmp_path, program)
    assert message.startswith(f"prog.cpp:{line}: {what}"), message


def test_a_later_error_names_the_programs_own_line(tmp_path):
    text = HEAD + """#include <cstdlib>
struct Star {
    float r;
    Star() { r = 1; }
    void draw() {
        glutSolidSphere(r + rand(), 10, 10);
    }
};
void display() { Star s; s.draw(); }
""" + MAIN
    assert _refusal(tmp_path, text).startswith("prog.cpp:7: rand: a value known only at run time")


def test_an_unclosed_bracket_is_named_with_its_line(tmp_path):
    text = HEAD + "struct Ball {\n    float r;\n    void draw() { glutSolidSphere(r, 8, 8);\n};\n"
    assert _refusal(tmp_path, text, check=False) == "prog.cpp:2: syntax error: this '{' is never closed"
    text = HEAD + "void display() {\n    glFlush());\n}\n" + MAIN
    assert _refusal(tmp_path, text, check=False) == "prog.cpp:3: syntax error: ')' closes the '{' of line 2"


def test_a_cut_program_is_refused_in_one_line(tmp_path):
    """Every prefix of a C++ program, cut at a token: imported or refused in one line, never a traceback."""
    text = PROGRAMS[0].read_text(encoding="utf-8")
    cuts = sorted({text.find(mark) for mark in ("class Planet", "    Planet(float", "void setColor", "const;",
                                                 "void Planet::draw", "Planet sun", "void orbit", "float &moon",
                                                 "orbit(moonAngle", "cout <<", "moon.draw", "int main")})
    for cut in cuts:
        with pytest.raises(CImportError) as e:
            import_c(_program(tmp_path, text[:cut] + "\n", check=False), "prog.cpp")
        assert "\n" not in str(e.value) and str(e.value).startswith("prog.cpp")


# -- C is read the same through the lowering ------------------------------------------------------------------

C_PROGRAMS = sorted((ROOT / "tests" / "c_programs").glob("*_style.c"))


@pytest.mark.parametrize("program", C_PROGRAMS, ids=lambda p: p.stem)
def test_a_c_program_saved_as_cpp_is_the_same_scene(program, tmp_path):
    """Most homework in a .cpp file is C: the lowering must leave it as it is (all 38 C programs of
    tests/c_programs and tests/c_corpus were checked so; these 7 stand for them here)."""
    cpp = tmp_path / (program.stem + ".cpp")
    cpp.write_bytes(program.read_bytes())
    assert import_c(cpp, program.name) == import_c(program, program.name)


# -- the real pipeline: g++ + freeglut + Mesa against tutor render ----------------------------------------------

@pytest.fixture(scope="module")
def display():
    missing = harness.missing_tools() + ([] if shutil.which("g++") else ["g++"])
    if missing:
        pytest.skip(f"needs {', '.join(missing)}")
    with harness.Xvfb() as d:
        yield d


@pytest.mark.parametrize("program", PROGRAMS, ids=lambda p: p.stem)
def test_cpp_program_window_equals_tutor_render(program, display, tmp_path):
    import c_grab
    from tutor.render.headless import render_scene

    window = c_grab.grab(c_grab.build_cpp(program, tmp_path), display)
    result = import_c(program)
    scene = result.scene
    mine = render_scene(scene)
    assert mine.shape == window.shape
    background = np.round(np.array(scene.clear_color[:3]) * 255)
    drawn = np.any(np.abs(window.astype(int) - background) > 8, axis=2).mean()
    assert drawn > 0.05, f"{program.name}: the window shows almost nothing ({drawn:.1%} drawn)"
    close = (np.abs(window.astype(int) - mine.astype(int)).max(axis=2) <= 1).mean()
    assert close >= 0.999, f"{program.name}: {close:.4%} of pixels within 1/255"


def test_the_window_programs_use_the_subset():
    text = "\n".join(p.read_text(encoding="utf-8") for p in PROGRAMS)
    for construct in ("class ", "using namespace std", "cout <<", "static_cast<", "float &", "const Vec3 &",
                      "= 0.0f)", "nullptr", "bool "):
        assert construct in text, construct


def test_the_window_opens_a_cpp_program(tmp_path):
    """File -> Open reads a .cpp file as import-c does (tutor/app/reading.py's read_scene)."""
    from tutor.app.reading import is_c_program, read_scene
    from tutor.cimport import cplusplus

    assert all(is_c_program("hw" + s) for s in cplusplus.SUFFIXES) and is_c_program("HW5.CPP")
    assert not is_c_program("scene.toml")
    scene, problems = read_scene(str(PROGRAMS[0]))
    assert scene is not None and problems == [] and scene == import_c(PROGRAMS[0]).scene
