"""import-c's front end: the preprocessor is Python's (pcpp), so no system compiler or `cpp` is needed,
and a program reads into the same scene whichever system it was written on.

- Run with an empty PATH (no cpp, no gcc), the CLI and the library import the shipped programs to the
  scenes they give here.
- Windows and macOS spellings (a UTF-8 BOM, CRLF, GBK comments, <Windows.h>, "stdafx.h", <GL\\glut.h>,
  <gl/glut.h>, <GLUT/glut.h>, `# include < GL/glut.h >`, <GL/glew.h>, an indented #ifdef __APPLE__) import
  to the same scene file, byte for byte, as the plain Linux program.
- Anything else included is refused with one line FILE:LINE: what; so are a FIFO or folder as an include
  and bytes that are neither UTF-8 nor GBK.
- A macro bomb ends within the command budget (10 s, 500 MB) with one line naming the expansion-size limit.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from measured import run_measured

from tutor.cimport import CImportError, import_c
from tutor.scene import dumps_scene, load_scene

ROOT = Path(__file__).resolve().parent.parent
PROGRAMS = sorted((ROOT / "tests" / "c_programs").glob("*_style.c"))

# -- the plain Linux program and its spellings elsewhere ---------------------------------------------

LINUX = """\
/* 作业五：光照 (homework 5: lighting) */
#include <GL/glut.h>
#include <stdlib.h>

// 光源的位置 (the light's position)
static GLfloat light_position[] = { 1.0f, 1.0f, 1.0f, 0.0f };
static GLfloat gold[] = { 0.75f, 0.6f, 0.2f, 1.0f };
#define SIZE 1.0

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, gold);
    glutSolidTeapot(SIZE);
    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLdouble) w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("hw5");
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
"""
INCLUDE = "#include <GL/glut.h>\n"


def _spelled(include: str) -> bytes:
    return LINUX.replace(INCLUDE, include).encode("utf-8")


APPLE = """\
  #ifdef __APPLE__
    #include <GLUT/glut.h>
    #define SIZE 2.0
  #else
    #include <GL/glut.h>
    #define SIZE 1.0
  #endif
"""

SPELLINGS = {
    "utf8-bom": b"\xef\xbb\xbf" + LINUX.encode("utf-8"),
    "crlf": LINUX.replace("\n", "\r\n").encode("utf-8"),
    "bom-crlf": b"\xef\xbb\xbf" + LINUX.replace("\n", "\r\n").encode("utf-8"),
    "gbk-comments": LINUX.encode("gbk"),
    "gbk-crlf": LINUX.replace("\n", "\r\n").encode("gbk"),
    "utf16-bom": LINUX.encode("utf-16"),
    "Windows.h": LINUX.replace(INCLUDE, "#include <Windows.h>\n" + INCLUDE)
    .replace("void display(void)", "void CALLBACK display(void)")
    .replace("    glutMainLoop();", "    Sleep(100);\n    glutMainLoop();").encode("utf-8"),
    "windows.h": _spelled("#include <windows.h>\n" + INCLUDE),
    "stdafx.h": _spelled('#include "stdafx.h"\n' + INCLUDE),
    "GL-backslash": _spelled("#include <GL\\glut.h>\n"),
    "gl-lower": _spelled("#include <gl/glut.h>\n"),
    "GL-upper": _spelled("#include <GL/GLUT.H>\n"),
    "quoted-backslash": _spelled('#include "GL\\glut.h"\n'),
    "GLUT-macos": _spelled("#include <GLUT/glut.h>\n"),
    "bare-glut": _spelled("#include <glut.h>\n"),
    "project-copy": _spelled('#include "Dependencies\\freeglut\\include\\GL\\freeglut.h"\n'),
    "glew-copy": _spelled('#include "glew.h"\n#include "freeglut_std.h"\n'),
    "drive-glut": _spelled('#include "C:\\glut\\glut.h"\n'),
    "visual-studio-spaces": _spelled("# include < GL/glut.h >\n"),
    "glew": LINUX.replace(INCLUDE, "#include <GL/glew.h>\n" + INCLUDE)
    .replace("    glutCreateWindow(\"hw5\");", "    glutCreateWindow(\"hw5\");\n    glewExperimental = GL_TRUE;\n"
             "    if (glewInit() != GLEW_OK)\n        exit(1);").encode("utf-8"),
    "glew-only-freeglut": _spelled("#include <GL/glew.h>\n#include <GL/freeglut.h>\n"),
    "apple-indented": LINUX.replace(INCLUDE + "#include <stdlib.h>\n", APPLE + "#include <stdlib.h>\n")
    .replace("#define SIZE 1.0\n\n", "\n").encode("utf-8"),
    "gl-version": LINUX.replace("    glEnable(GL_LIGHTING);\n", "#ifdef GL_VERSION_1_1\n    glEnable(GL_LIGHTING);\n#endif\n")
    .encode("utf-8"),
}


def _write(tmp_path: Path, name: str, data: bytes) -> Path:
    folder = tmp_path / name
    folder.mkdir()
    path = folder / "hw5.c"
    path.write_bytes(data)
    return path


def _scene_file(path: Path):
    result = import_c(path, shown="hw5.c")
    return dumps_scene(result.scene), result.warnings


def test_the_linux_program_imports(tmp_path):
    result = import_c(_write(tmp_path, "linux", LINUX.encode("utf-8")), shown="hw5.c")
    assert result.warnings == ()
    (teapot,) = result.scene.objects
    assert teapot.shape == "teapot" and teapot.material.diffuse == pytest.approx((0.75, 0.6, 0.2, 1.0))
    assert result.scene.light(0).enabled and result.scene.title == "hw5"


@pytest.mark.parametrize("name", list(SPELLINGS))
def test_each_spelling_reads_into_the_same_scene_file(name, tmp_path):
    want, _ = _scene_file(_write(tmp_path, "linux", LINUX.encode("utf-8")))
    got, warnings = _scene_file(_write(tmp_path, name, SPELLINGS[name]))
    assert got == want
    if name == "stdafx.h":
        assert warnings == ('hw5.c:2: warning: #include "stdafx.h": Visual Studio\'s precompiled header, read as empty',)
    else:
        assert warnings == ()


def test_the_apple_branch_is_not_taken_and_windows_names_stay_undefined(tmp_path):
    """The target is Linux with freeglut on every system: the #else of __APPLE__, no _WIN32."""
    body = ("#include <GL/glut.h>\nvoid d(void) {\n"
            "#if defined(__APPLE__) || defined(_WIN32) || defined(_MSC_VER) || defined(__cplusplus)\n"
            "  glutSolidCube(1.0);\n#endif\n"
            "#if defined(__linux__) && defined(__unix__) && defined(FREEGLUT) && __STDC_VERSION__ == 199901L\n"
            "  glutSolidSphere(1.0, 8, 6);\n#endif\n}\n"
            "int main(void) { glutDisplayFunc(d); glutMainLoop(); return 0; }\n")
    objects = import_c(_write(tmp_path, "t", body.encode()), shown="t.c").scene.objects
    assert [o.shape for o in objects] == ["sphere"]


def test_a_local_header_is_found_in_any_case_and_slash(tmp_path):
    folder = tmp_path / "p"
    (folder / "inc").mkdir(parents=True)
    (folder / "inc" / "colors.h").write_bytes("// 颜色\r\n#define RED 0.75\r\n".encode("gbk"))
    source = LINUX.replace(INCLUDE, INCLUDE + '#include "Inc\\Colors.h"\n').replace("0.75f, 0.6f", "RED, 0.6f")
    (folder / "hw5.c").write_text(source, encoding="utf-8")
    got, _ = _scene_file(folder / "hw5.c")
    want, _ = _scene_file(_write(tmp_path, "linux", LINUX.encode("utf-8")))
    assert got == want


def test_an_include_in_a_branch_not_taken_is_not_read(tmp_path):
    source = LINUX.replace(INCLUDE, "#ifdef _MSC_VER\n#include <crtdbg.h>\n#pragma comment(lib, \"glut32.lib\")\n#endif\n"
                           + INCLUDE)
    got, _ = _scene_file(_write(tmp_path, "msvc", source.encode()))
    assert got == _scene_file(_write(tmp_path, "linux", LINUX.encode("utf-8")))[0]


# -- refusals: one line FILE:LINE: what ------------------------------------------------------------

REFUSED = {
    "iostream": ("#include <iostream>\n", 2, "#include <iostream>: refused (a C++ header: import-c reads C)"),
    "cmath": ("#include <cmath>\n", 2, "#include <cmath>: refused (a C++ header"),
    "unknown-system": ("#include <sys/socket.h>\n", 2, "#include <sys/socket.h>: refused (the importer has no such header)"),
    "missing-local": ('#include "model.h"\n', 2, '#include "model.h": refused (no such file in the program\'s folder)'),
    "parent": ('#include "..\\secret.h"\n', 2, "refused (outside the program's folder)"),
    "drive": ('#include "C:\\Users\\me\\model.h"\n', 2, "refused (outside the program's folder)"),
    "absolute": ('#include "/etc/passwd"\n', 2, "refused (outside the program's folder)"),
    "include-next": ("#include_next <GL/glut.h>\n", 2, "#include_next <GL/glut.h>: refused"),
    "malformed": ("#include GL/glut.h\n", 2, "#include GL/glut.h: refused (not <name> or \"name\")"),
    "error-directive": ("#error this needs Windows\n", 2, "#error this needs Windows"),
    "unknown-directive": ("#frobnicate\n", 2, "#frobnicate: not a preprocessing directive"),
}


@pytest.mark.parametrize("name", list(REFUSED))
def test_anything_else_is_refused_in_one_line(name, tmp_path):
    line_text, _, what = REFUSED[name]
    line = 3  # just after LINUX's #include <GL/glut.h>, its line 2
    source = LINUX.replace(INCLUDE, INCLUDE + line_text)
    with pytest.raises(CImportError) as caught:
        import_c(_write(tmp_path, name, source.encode()), shown="hw5.c")
    message = str(caught.value)
    assert "\n" not in message and message.startswith(f"hw5.c:{line}: ") and what in message, message


PREPROCESSOR_ERRORS = {
    "unterminated-if": ("int main(void) { return 0; }\n#if 1\nint x;\n", 2, "unterminated #if 1"),
    "stray-else": ("#else\nint main(void) { return 0; }\n", 1, "misplaced #else"),
    "macro-arguments": ("#define F(a, b) a\nint x = F(1);\nint main(void) { return 0; }\n", 2,
                        "macro F requires 2 arguments but was passed 1"),
    "empty-define": ("#define\nint main(void) { return 0; }\n", 1, "#define without a macro name"),
    "bad-if": ("#if 1 +\n#endif\nint main(void) { return 0; }\n", 1, "could not evaluate expression"),
    "spliced-include": ("#include \\\n  junk \\\n  more\nint main(void) { return 0; }\n", 1,
                        "#include junk more: refused"),
}


@pytest.mark.parametrize("name", list(PREPROCESSOR_ERRORS))
def test_a_preprocessor_error_is_one_line(name, tmp_path):
    source, line, what = PREPROCESSOR_ERRORS[name]
    with pytest.raises(CImportError) as caught:
        import_c(_write(tmp_path, name, source.encode()), shown="p.c")
    message = str(caught.value)
    assert "\n" not in message and message.startswith(f"p.c:{line}: ") and what in message, message


def test_a_syntax_error_in_a_header_names_the_header_and_cpp_says_so(tmp_path):
    folder = tmp_path / "p"
    folder.mkdir()
    (folder / "shape.h").write_text("#pragma once\nclass Shape {\npublic:\n  void draw() { glFlush() }\n};\n",
                                    encoding="utf-8")
    (folder / "hw5.cpp").write_text(LINUX.replace(INCLUDE, INCLUDE + '#include "shape.h"\n'), encoding="utf-8")
    with pytest.raises(CImportError) as caught:
        import_c(folder / "hw5.cpp", shown="hw5.cpp")
    assert str(caught.value).startswith("shape.h:4: syntax error"), str(caught.value)
    assert str(caught.value).endswith(" (the program is C++: import-c reads C and the C++ subset in "
                                      "docs/import-c.md)")


def test_a_windows_path_with_chinese_names_the_program_in_every_message(tmp_path):
    shown = "C:\\Users\\张三\\作业\\hw5.c"
    cases = {"refused": LINUX.replace(INCLUDE, INCLUDE + "#include <iostream>\n"),
             "syntax": LINUX.replace("    glFlush();", "    glFlush(;"),
             "preprocessor": LINUX.replace(INCLUDE, INCLUDE + "#if 1\n")}
    for name, source in cases.items():
        with pytest.raises(CImportError) as caught:
            import_c(_write(tmp_path, name, source.encode("utf-8")), shown=shown)
        assert str(caught.value).startswith(shown + ":"), str(caught.value)
    result = import_c(_write(tmp_path, "ok", LINUX.encode("gbk")), shown=shown)
    assert result.scene.notes.endswith("hw5.c by tutor import-c.") and result.warnings == ()


def test_a_header_that_refuses_names_itself(tmp_path):
    folder = tmp_path / "p"
    folder.mkdir()
    (folder / "model.h").write_text("#pragma once\n\n#include <vector>\n", encoding="utf-8")
    (folder / "hw5.c").write_text(LINUX.replace(INCLUDE, INCLUDE + '#include "model.h"\n'), encoding="utf-8")
    with pytest.raises(CImportError) as caught:
        import_c(folder / "hw5.c", shown="hw5.c")
    assert str(caught.value).startswith("model.h:3: #include <vector>: refused (a C++ header"), str(caught.value)


def test_neither_utf8_nor_gbk_is_a_clear_error(tmp_path):
    data = LINUX.encode("utf-8").replace(b"(the light's position)", b"(\xff\xfe)")
    with pytest.raises(CImportError) as caught:
        import_c(_write(tmp_path, "bad", data), shown="hw5.c")
    assert str(caught.value) == "hw5.c:5: the file is neither UTF-8 nor GBK text (byte 0xFF); save it as UTF-8"


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs on this system")
def test_a_fifo_or_folder_as_an_include_is_refused_before_it_is_opened(tmp_path):
    folder = tmp_path / "p"
    folder.mkdir()
    os.mkfifo(folder / "fifo.h")
    (folder / "dir.h").mkdir()
    for name, kind in (("fifo.h", "a FIFO"), ("dir.h", "a directory")):
        (folder / "hw5.c").write_text(LINUX.replace(INCLUDE, INCLUDE + f'#include "{name}"\n'), encoding="utf-8")
        t0 = time.perf_counter()
        with pytest.raises(CImportError) as caught:
            import_c(folder / "hw5.c", shown="hw5.c")
        assert time.perf_counter() - t0 < 5
        assert str(caught.value) == f'hw5.c:3: #include "{name}": not a regular file ({kind})'


def test_a_header_that_includes_itself_stops_at_the_include_limit(tmp_path):
    folder = tmp_path / "p"
    folder.mkdir()
    (folder / "loop.h").write_text('#include "loop.h"\n', encoding="utf-8")
    (folder / "hw5.c").write_text(LINUX.replace(INCLUDE, INCLUDE + '#include "loop.h"\n'), encoding="utf-8")
    with pytest.raises(CImportError) as caught:
        import_c(folder / "hw5.c", shown="hw5.c")
    assert str(caught.value) == "loop.h:1: over 200 files included (the preprocessor's include limit)"


# -- bounds: the macro bomb ------------------------------------------------------------------------

BOMBS = {
    "doubling-39": "#define a0 x\n" + "".join(f"#define a{i} a{i - 1} a{i - 1}\n" for i in range(1, 40)) + "int y = a39;\n",
    "tenfold-9": "#define b0 x\n" + "".join(f"#define b{i} " + " ".join([f"b{i - 1}"] * 10) + "\n" for i in range(1, 10))
    + "int y = b9;\n",
    "doubling-39-late": "#define a0 x\n" + "".join(f"#define a{i} a{i - 1} a{i - 1}\n" for i in range(1, 40))
    + "int z;\n" * 300 + "int y = a39;\n",
    "function-like-39": "#define f0(x) x\n" + "".join(f"#define f{i}(x) f{i - 1}(x) f{i - 1}(x)\n" for i in range(1, 40))
    + "int y = f39(1);\n",
}


@pytest.mark.parametrize("name", list(BOMBS))
def test_a_macro_bomb_ends_in_budget_with_one_line(name, tmp_path):
    path = tmp_path / "bomb.c"
    path.write_text(BOMBS[name] + "int main(void) { return 0; }\n", encoding="utf-8")
    line = BOMBS[name].count("\n")
    done = run_measured([sys.executable, "-m", "tutor", "import-c", str(path)], cwd=ROOT, timeout=60)
    assert done.rc == 1 and done.stdout == ""
    assert done.stderr.count("\n") == 1 and done.stderr.startswith(f"{path}:{line}: macro "), done.stderr
    assert "100,000 tokens (the preprocessor's expansion-size limit)" in done.stderr
    assert done.wall_s < 10, done.wall_s
    assert done.peak_bytes is None or done.peak_bytes < 500 * 2**20, done.peak_bytes  # None: no os.wait4 here


# -- pcpp's work saved after the last directive --------------------------------------------------------


def _ast_lines(text: str, name: str) -> str:
    """pycparser's tree of ``text`` with each node's file and line (columns move with whitespace)."""
    import io
    import re

    from pycparser import c_parser

    out = io.StringIO()
    c_parser.CParser().parse(text, filename=name).show(buf=out, showcoord=True)
    return re.sub(r"(\(at [^)]*:\d+):\d+\)", r"\1)", out.getvalue())


CORPUS = PROGRAMS + sorted(p for p in (ROOT / "tests" / "c_corpus").rglob("*.c*") if p.suffix in (".c", ".cpp"))


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_the_lines_after_the_last_directive_read_as_pcpp_reads_them(path):
    from tutor.cimport.preprocess import preprocess

    try:
        slow = preprocess(path, path.name, fast=False).text
    except CImportError as e:
        with pytest.raises(CImportError) as caught:
            preprocess(path, path.name)
        assert str(caught.value) == str(e)
        return
    fast = preprocess(path, path.name).text
    try:
        want = _ast_lines(slow, path.name)
    except Exception:  # noqa: BLE001 - a C++ program pycparser cannot parse: the texts must then be the same tokens
        def tokens(text):
            return [t for line in text.splitlines() if not line.startswith("#line") for t in line.split()]

        assert tokens(fast) == tokens(slow)
        return
    assert _ast_lines(fast, path.name) == want


def test_an_exported_scene_and_a_function_like_macro_read_the_same_either_way(tmp_path):
    from tutor.cimport.preprocess import preprocess
    from tutor.codegen import program_text

    exported = tmp_path / "lightposition.c"
    exported.write_text(program_text(load_scene("lightposition")), encoding="utf-8")
    spanning = tmp_path / "spanning.c"
    spanning.write_text(LINUX.replace(INCLUDE, INCLUDE + "#define TEAPOT(size) \\\n  glutSolidTeapot(size)\n")
                        .replace("glutSolidTeapot(SIZE);", "TEAPOT(\n        SIZE);"), encoding="utf-8")
    for path in (exported, spanning):
        fast, slow = preprocess(path, path.name), preprocess(path, path.name, fast=False)
        assert _ast_lines(fast.text, path.name) == _ast_lines(slow.text, path.name)
    assert import_c(spanning).scene.objects[0].shape == "teapot"


# -- no system preprocessor ----------------------------------------------------------------------------


def _no_path_env() -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("PATH",)}
    env["PATH"] = ""
    return env


def test_the_cli_imports_with_an_empty_path(tmp_path):
    """No cpp, no gcc, no program of any kind on the PATH: the scene is the one imported here."""
    program = ROOT / "tests" / "c_programs" / "light_style.c"
    out = tmp_path / "light.toml"
    done = subprocess.run([sys.executable, "-m", "tutor", "import-c", str(program), "-o", str(out)], cwd=ROOT,
                          env=_no_path_env(), capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert load_scene(out) == import_c(program).scene


def test_every_shipped_program_imports_with_an_empty_path():
    script = ("import sys\nfrom tutor.cimport import import_c\nfrom tutor.scene import dumps_scene\n"
              "for p in sys.argv[1:]:\n    sys.stdout.write(dumps_scene(import_c(p).scene) + '\\0')\n")
    done = subprocess.run([sys.executable, "-c", script, *map(str, PROGRAMS)], cwd=ROOT, env=_no_path_env(),
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    got = done.stdout.split("\0")[:-1]
    assert got == [dumps_scene(import_c(p).scene) for p in PROGRAMS]
    assert len(got) == len(PROGRAMS) >= 7
