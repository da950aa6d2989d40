"""Write import-c's GL, GLU and freeglut stand-ins (tutor/cimport/include/GL/) from the system's headers.

The declarations are facts: every enum, type and function of GL 1.1 through 1.5, GLU 1.3 and freeglut
(glut.h, freeglut_std.h, freeglut_ext.h, freeglut_ucall.h), with the values of Mesa's and freeglut's
headers, transcribed here from ``/usr/include/GL`` (the Debian packages libgl-dev, libglu1-mesa-dev,
freeglut3-dev / libglut-dev).  The program is read for Linux with freeglut, so a header's
``#if`` takes the branch gcc takes there (no ``_WIN32``, ``__APPLE__``, ``__cplusplus``).

    python scripts/make_gl_headers.py           # write the stand-ins
    python scripts/make_gl_headers.py --check   # exit 1 when a committed stand-in differs

The output depends only on the headers' text (each stand-in names its sources and their SHA-256):
the same on every machine.  What is left out, to keep the stand-ins small (they are preprocessed with
every program): comments, the headers' system-specific macros (GLAPI, APIENTRY, FGAPI...), GL's
extensions (gl.h's GL_ARB_multitexture and later, glext.h beyond its GL_VERSION_1_4/1_5 sections) and
glext.h's ``PFNGL...PROC`` function-pointer types.
"""

from __future__ import annotations

import argparse
import hashlib
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "tutor" / "cimport" / "include" / "GL"
SYSTEM = Path("/usr/include/GL")

#: Macros that are the headers' machinery, not GL's names: never transcribed.
_MACHINERY = re.compile(r"(GLAPI|GLAPIENTRY|GLAPIENTRYP|APIENTRY|APIENTRYP|FGAPI|FGAPIENTRY|FGUNUSED|WINGDIAPI|"
                        r"__\w+|WIN32_LEAN_AND_MEAN|NOMINMAX|FREEGLUT_LIB_PRAGMAS|GL_GLEXT_\w+|"
                        r"glutInit|glutCreateWindow|glutCreateMenu)$")
#: The target's macros for the headers' #if (Linux, gcc, C): anything else is undefined.
_TARGET = {"__linux__": "1", "__unix__": "1", "__GNUC__": "4", "GL_GLEXT_PROTOTYPES": "1"}
#: glext.h's types through <KHR/khrplatform.h>, as it defines them for an LP64 Linux (64-bit gcc).
KHRONOS = {"khronos_ssize_t": "signed long int", "khronos_intptr_t": "signed long int"}
_DROP_WORDS = re.compile(r"\b(GLAPI|GLAPIENTRY|APIENTRY|FGAPI|FGAPIENTRY|extern)\b\s*")


def strip_comments(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def _condition(expr: str, defined: dict[str, str]) -> bool:
    """A header's ``#if`` expression for the target (the few forms these headers use)."""
    expr = re.sub(r"defined\s*\(\s*(\w+)\s*\)|defined\s+(\w+)",
                  lambda m: " 1 " if (m.group(1) or m.group(2)) in defined else " 0 ", expr)
    expr = expr.replace("&&", " and ").replace("||", " or ")
    expr = re.sub(r"!(?!=)", " not ", expr)
    expr = re.sub(r"\b[A-Za-z_]\w*\b", lambda m: m.group(0) if m.group(0) in ("and", "or", "not")
                  else defined.get(m.group(0), "0"), expr)
    if not re.fullmatch(r"[\s\d()<>=!andortx]*", expr):
        raise SystemExit(f"make_gl_headers: cannot evaluate #if {expr!r}")
    return bool(eval(expr, {"__builtins__": {}}))  # noqa: S307 - digits, parentheses and and/or/not only


def read_header(text: str, defined: dict[str, str]) -> tuple[list[tuple[str, str]], list[str]]:
    """(the macros ``(name, value)`` and the declarations, in the header's order) of the branches the
    target takes.  ``defined`` holds the target's macros and grows with the header's own."""
    text = strip_comments(text).replace("\\\n", " ")
    macros: list[tuple[str, str]] = []
    decls: list[str] = []
    stack: list[tuple[bool, bool]] = []  # (this branch is read, a branch of this #if was taken)
    pending = ""
    for raw in text.split("\n"):
        line = raw.strip()
        active = all(s[0] for s in stack)
        m = re.match(r"#\s*(\w+)\s*(.*)", line)
        if m:
            word, rest = m.group(1), m.group(2).strip()
            if word in ("if", "ifdef", "ifndef"):
                if not active:
                    stack.append((False, True))
                    continue
                ok = (rest in defined) if word == "ifdef" else (rest not in defined) if word == "ifndef" \
                    else _condition(rest, defined)
                stack.append((ok, ok))
            elif word == "elif":
                read, taken = stack.pop()
                outer = all(s[0] for s in stack)
                ok = outer and not taken and _condition(rest, defined)
                stack.append((ok, taken or ok))
            elif word == "else":
                read, taken = stack.pop()
                stack.append((not taken, True))
            elif word == "endif":
                stack.pop()
            elif word == "define" and active:
                dm = re.match(r"(\w+)(\(?)\s*(.*)", rest)
                name, paren, value = dm.group(1), dm.group(2), dm.group(3)
                if paren:
                    raise SystemExit(f"make_gl_headers: a function-like macro {name}")
                defined[name] = value.strip() or "1"
                if not _MACHINERY.match(name):
                    macros.append((name, " ".join(value.split())))
            continue
        if not active or not line:
            continue
        pending += " " + line
        while ";" in pending or "{" in pending:
            if "{" in pending and ("extern \"C\"" in pending or pending.strip().startswith("}")):
                pending = ""
                break
            head, _, pending = pending.partition(";")
            decl = " ".join(_DROP_WORDS.sub("", re.sub(r"\b(GLAPIENTRYP|APIENTRYP)\b", "*", head)).split())
            decl = decl.lstrip("} ").strip()
            if decl and not re.search(r"\bPFN\w*PROC\b", decl):
                decls.append(re.sub(r"\s*([(),*\[\]])\s*", r"\1", decl).replace(",", ", ") + ";")
        if pending.strip() == "}":
            pending = ""
    return macros, decls


def region(text: str, start: str, end: str) -> str:
    """The lines of ``text`` from the one that starts with ``start`` up to the one that starts with ``end``."""
    lines = text.split("\n")
    a = next(k for k, ln in enumerate(lines) if ln.startswith(start))
    b = next(k for k, ln in enumerate(lines) if k > a and ln.startswith(end))
    return "\n".join(lines[a:b])


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16]


#: The packages the headers come from on the machine the committed stand-ins were made on (Debian 12).
PACKAGES = {"gl.h": "libgl-dev 1.6.0 (Mesa's gl.h, as libglvnd ships it)", "glext.h": "libgl-dev 1.6.0",
            "glu.h": "libglu1-mesa-dev 9.0.2 (Mesa's GLU)", "freeglut_std.h": "freeglut 3.4.0",
            "freeglut_ext.h": "freeglut 3.4.0", "freeglut_ucall.h": "freeglut 3.4.0"}


def _head(name: str, sources: list[tuple[str, str]], guard: str, what: str) -> list[str]:
    out = [f"/* {name} for `tutor import-c`: {what}",
           " * Generated by scripts/make_gl_headers.py from:"]
    for header, part in sources:
        out.append(f" *   <GL/{header}> {part}, {PACKAGES[header]}, sha256 {_sha(SYSTEM / header)}...")
    out += [" * Do not edit: run `python scripts/make_gl_headers.py` (tests/test_cimport_decl.py checks it). */",
            f"#ifndef {guard}", f"#define {guard}"]
    return out


def _body(macros, decls) -> list[str]:
    return [f"#define {n} {v}" for n, v in macros] + decls


def generate() -> dict[str, str]:
    """File name under include/GL/ -> its text."""
    defined = dict(_TARGET)
    gl = (SYSTEM / "gl.h").read_text()
    # gl.h's GL 1.0 .. 1.3 (up to its first extension); glext.h's 1.4 and 1.5 sections
    gl_core = region(gl, "#define GL_VERSION_1_1", "#ifndef GL_ARB_multitexture")
    m1, d1 = read_header(gl_core, defined)
    glext = (SYSTEM / "glext.h").read_text()
    for version in ("1_4", "1_5"):
        part = region(glext, f"#ifndef GL_VERSION_{version}", f"#endif /* GL_VERSION_{version} */")
        m, d = read_header(part + "\n#endif", defined)
        m1 += m
        d1 += [re.sub(r"\bkhronos_\w+", lambda k: KHRONOS[k.group(0)], x) for x in d]
    out = {}
    gl_decls = [d for d in d1 if d.startswith("typedef")] + [d for d in d1 if not d.startswith("typedef")]
    out["gl.h"] = "\n".join(
        _head("<GL/gl.h>", [("gl.h", "GL 1.0-1.3 (up to GL_ARB_multitexture)"),
                            ("glext.h", "its GL_VERSION_1_4 and GL_VERSION_1_5 sections")],
              "TUTOR_GL_H", "OpenGL 1.1 through 1.5, every enum, type and function.")
        + _body(m1, gl_decls) + ["#endif", ""])
    glu_text = region((SYSTEM / "glu.h").read_text(), "#ifndef GLAPIENTRY", "#endif /* __glu_h__ */")
    m, d = read_header(glu_text, defined)
    out["glu.h"] = "\n".join(_head("<GL/glu.h>", [("glu.h", "all of it")], "TUTOR_GLU_H",
                                   "GLU 1.3, every enum, type and function.")
                             + ["#include <GL/gl.h>"] + _body(m, d) + ["#endif", ""])
    std = (SYSTEM / "freeglut_std.h").read_text()
    std = std.replace("#   include <GL/gl.h>", "").replace("#   include <GL/glu.h>", "")
    m, d = read_header(std.replace("#include <stdlib.h>", ""), defined)
    out["freeglut_std.h"] = "\n".join(
        _head("<GL/freeglut_std.h>", [("freeglut_std.h", "all of it")], "TUTOR_FREEGLUT_STD_H",
              "GLUT's API as freeglut declares it, every enum and function.")
        + ["#include <GL/gl.h>", "#include <GL/glu.h>", "#include <stdlib.h>"] + _body(m, d) + ["#endif", ""])
    ext = (SYSTEM / "freeglut_ext.h").read_text()
    ext = ext.replace("#include <stdarg.h>", "").replace('#include "freeglut_ucall.h"', "")
    m, d = read_header(ext, defined)
    out["freeglut_ext.h"] = "\n".join(
        _head("<GL/freeglut_ext.h>", [("freeglut_ext.h", "all of it")], "TUTOR_FREEGLUT_EXT_H",
              "freeglut's extensions to GLUT, every enum and function.")
        + ["#include <GL/freeglut_std.h>", "#include <stdarg.h>"] + _body(m, d)
        + ["#include <GL/freeglut_ucall.h>", "#endif", ""])
    m, d = read_header((SYSTEM / "freeglut_ucall.h").read_text(), defined)
    out["freeglut_ucall.h"] = "\n".join(
        _head("<GL/freeglut_ucall.h>", [("freeglut_ucall.h", "all of it")], "TUTOR_FREEGLUT_UCALL_H",
              "freeglut's callbacks with a user argument.")
        + ["#include <GL/freeglut_std.h>"] + _body(m, d) + ["#endif", ""])
    # freeglut's glut.h and freeglut.h only include the others (GL/glut.h: freeglut_std.h; GL/freeglut.h: both)
    for name, includes in (("glut.h", ["freeglut_std.h"]), ("freeglut.h", ["freeglut_std.h", "freeglut_ext.h"])):
        out[name] = "\n".join([f"/* <GL/{name}> for `tutor import-c`: as freeglut 3.4.0's, it includes "
                                f"{' and '.join(includes)}. Generated by scripts/make_gl_headers.py. */"]
                               + [f"#include <GL/{i}>" for i in includes] + [""])
    out["glext.h"] = ("/* <GL/glext.h> for `tutor import-c`: GL 1.2 through 1.5 are in <GL/gl.h> (from Mesa's glext.h's "
                      "GL_VERSION_1_4 and GL_VERSION_1_5 sections); the extensions beyond them are not declared. "
                      "Generated by scripts/make_gl_headers.py. */\n#include <GL/gl.h>\n")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="exit 1 when a committed stand-in differs")
    args = ap.parse_args(argv)
    missing = [h for h in PACKAGES if not (SYSTEM / h).is_file()]
    if missing:
        print(f"make_gl_headers: no {', '.join(missing)} in {SYSTEM} (install freeglut3-dev)", file=sys.stderr)
        return 2
    stale = []
    for name, text in generate().items():
        path = OUT / name
        if args.check:
            if not path.is_file() or path.read_text() != text:
                stale.append(name)
        else:
            path.write_text(text)
    if stale:
        print(f"make_gl_headers: out of date: {', '.join(stale)}; run python scripts/make_gl_headers.py",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
