"""One program of a collected set against its own window (issue 22, Deliver 6).

:func:`compare` takes a program as it was found (a ``.c``/``.cpp`` file that defines ``main``; in a
folder of the set, the folder's other ``.c``/``.cpp`` files are compiled with it), and

1. builds it with gcc (C) or g++ (C++) and freeglut, linked with ``corpus_grab.c``, which freezes
   time at t = 0 and writes the first frame as a PPM (see that file); a header that only a Windows
   or macOS toolchain has (``<windows.h>``, ``"stdafx.h"``, ``<gl/glut.h>``, ``<GL\\glut.h>``,
   ``<GLUT/glut.h>``, ``<GL/glew.h>``, ...) is answered by a small stand-in written under the
   exact name the program spells, and gcc is run again; the program's text is never changed;
2. runs it under X (``display``) in a copy of its folder, with no input, until its first frame;
3. imports it with ``tutor import-c`` and renders the scene with ``tutor render`` at the window's size;
4. compares: the fraction of pixels whose channels all differ by at most 1/255 (a match is 99.9%).

Every step is a process of its own with a timeout; :func:`compare` returns a :class:`Row` whatever
happens (a step that fails or hangs is said in its ``why``).  ``scripts/corpus_report.py`` runs it
over a whole set, each program in a process of its own.
"""

from __future__ import annotations

import atexit
import dataclasses
import functools
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
GRAB_C = Path(__file__).resolve().parent / "corpus_grab.c"
WRAPPED = ("glutSwapBuffers", "glFlush", "glFinish", "glutGet", "glutIdleFunc", "glutTimerFunc", "time", "clock",
           "gettimeofday")
LIBS = ["-lglut", "-lGLU", "-lGL", "-lm"]
SOURCES = (".c", ".cpp", ".cc", ".cxx")
MATCH = 0.999
_MAIN = re.compile(rb"\bmain\s*\(")
_COMMENT = re.compile(rb"/\*.*?\*/|//[^\n]*", re.S)
_MISSING = re.compile(r"fatal error: (.+?): No such file or directory")

#: seconds each step may take
TIMEOUTS = {"gcc": 120, "run": 20, "import": 120, "render": 120}

_GLUT = "#include <GL/glut.h>\n"
_WINDOWS = """/* stand-in for a Windows header (tests/corpus_harness.py): what GLUT programs use of it */
#ifndef CORPUS_WINDOWS_STANDIN
#define CORPUS_WINDOWS_STANDIN
#define WINAPI
#define CALLBACK
#define APIENTRY
#define WINGDIAPI
typedef unsigned long DWORD;
typedef int BOOL;
#include <unistd.h>
#define Sleep(ms) usleep((ms) * 1000u)
/* memcpy/memset: a Windows program that includes <windows.h> and <iostream> has them from MSVC's headers */
#include <string.h>
/* the Windows SDK's types and macros that homework uses (as tutor/cimport/include/windows.h has them) */
#define TRUE 1
#define FALSE 0
typedef unsigned char BYTE;
typedef unsigned short WORD;
typedef unsigned char UCHAR;
typedef unsigned short USHORT;
typedef unsigned int UINT;
typedef unsigned long ULONG;
typedef long LONG;
typedef float FLOAT;
typedef void *HANDLE;
typedef HANDLE HWND;
typedef HANDLE HDC;
typedef struct tagBITMAPFILEHEADER {
    WORD bfType; DWORD bfSize; WORD bfReserved1; WORD bfReserved2; DWORD bfOffBits;
} BITMAPFILEHEADER;
typedef struct tagBITMAPINFOHEADER {
    DWORD biSize; LONG biWidth; LONG biHeight; WORD biPlanes; WORD biBitCount; DWORD biCompression;
    DWORD biSizeImage; LONG biXPelsPerMeter; LONG biYPelsPerMeter; DWORD biClrUsed; DWORD biClrImportant;
} BITMAPINFOHEADER;
#define ZeroMemory(dest, length) memset((dest), 0, (length))
#define CopyMemory(dest, src, length) memcpy((dest), (src), (length))
#endif
"""
_GLEW = """/* stand-in for GLEW (tests/corpus_harness.py): GL's declarations; glewInit succeeds */
#ifndef CORPUS_GLEW_STANDIN
#define CORPUS_GLEW_STANDIN
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#define GLEW_OK 0
static unsigned char glewExperimental;
static int glewInit(void) { return GLEW_OK; }
#endif
"""
_CONIO = """/* stand-in for <conio.h> (tests/corpus_harness.py): a key is never pressed; the console is stdout */
#ifndef CORPUS_CONIO_STANDIN
#define CORPUS_CONIO_STANDIN
#include <stdio.h>
static int getch(void) { return 0; }
static int _getch(void) { return 0; }
static int getche(void) { return 0; }
static int _getche(void) { return 0; }
static int kbhit(void) { return 0; }
static int _kbhit(void) { return 0; }
#define cprintf printf
#define _cprintf printf
#endif
"""
#: headers a Windows or macOS toolchain has and this one lacks, by their name in lower case with
#: ``/`` for ``\\`` and no spaces: the stand-in's text
STANDINS = {
    "gl/glut.h": _GLUT, "glut/glut.h": _GLUT, "glut.h": _GLUT, "gl/freeglut.h": _GLUT, "freeglut.h": _GLUT,
    "gl/gl.h": "#include <GL/gl.h>\n", "opengl/gl.h": "#include <GL/gl.h>\n", "gl.h": "#include <GL/gl.h>\n",
    "gl/glu.h": "#include <GL/glu.h>\n", "opengl/glu.h": "#include <GL/glu.h>\n", "glu.h": "#include <GL/glu.h>\n",
    "windows.h": _WINDOWS, "stdafx.h": "", "pch.h": "", "gl/glew.h": _GLEW, "glew.h": _GLEW,
    "conio.h": _CONIO,
}


@dataclasses.dataclass
class Row:
    program: str
    language: str
    imports: bool | None = None  # None: the import was not reached (it always is, unless it hung)
    match: float | None = None  # the fraction of pixels within 1/255; None: no comparison
    why: str = ""

    @property
    def matches(self) -> bool:
        return self.match is not None and self.match >= MATCH


def programs(folder: Path) -> list[Path]:
    """The programs of a set: every source file that defines main(), sorted by its path."""
    folder = Path(folder)
    out = [p for p in folder.rglob("*") if p.is_file() and p.suffix.lower() in SOURCES and _defines_main(p)]
    return sorted(out, key=lambda p: p.relative_to(folder).as_posix())


def _defines_main(path: Path) -> bool:
    """Whether the file has main( outside its comments (a file whose code is all commented out is no program)."""
    return bool(_MAIN.search(_COMMENT.sub(b" ", path.read_bytes())))


def label(program: Path, folder: Path) -> str:
    return Path(program).relative_to(folder).as_posix()


def language(program: Path) -> str:
    return "C" if program.suffix.lower() == ".c" else "C++"


def units(program: Path, folder: Path) -> list[Path]:
    """The files compiled: the program, and in a folder of the set its folder's sources without main()."""
    program = Path(program)
    if program.parent.resolve() == Path(folder).resolve():
        return [program]
    others = [p for p in sorted(program.parent.iterdir()) if p.is_file() and p.suffix.lower() in SOURCES
              and p != program and not _defines_main(p)]
    return [program, *others]


def _short(text: str, limit: int = 160) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _run(cmd: list[str], timeout: float, **kw) -> subprocess.CompletedProcess | None:
    """The finished process, or None when it ran past ``timeout`` (it is killed)."""
    try:
        return subprocess.run(cmd, capture_output=True, timeout=timeout, stdin=subprocess.DEVNULL, **kw)
    except subprocess.TimeoutExpired:
        return None


def _text(data: bytes) -> str:
    return data.decode("utf-8", "replace")


def _standin(name: str, shims: Path) -> bool:
    """Write the stand-in for the missing header ``name`` (as the program spells it); False if none."""
    key = name.strip().replace("\\", "/").replace(" ", "").lower()
    if key not in STANDINS or ".." in name or name.strip().startswith("/"):
        return False
    path = shims / name
    if path.exists():
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(STANDINS[key], encoding="utf-8")
    return True


@functools.lru_cache(maxsize=1)
def _grab_object() -> Path | None:
    """corpus_grab.c compiled once a process (removed at exit); None if gcc refuses it."""
    folder = Path(tempfile.mkdtemp(prefix="corpus-grab-"))
    atexit.register(shutil.rmtree, folder, True)
    obj = folder / "corpus_grab.o"
    done = _run(["gcc", "-c", str(GRAB_C), "-o", str(obj)], TIMEOUTS["gcc"], env={**os.environ, "LC_ALL": "C"})
    return obj if done is not None and done.returncode == 0 else None


def build(program: Path, folder: Path, work: Path) -> tuple[Path | None, str]:
    """(the executable, "") or (None, why gcc failed).  Builds in ``work`` from a copy of the folder."""
    work = Path(work)
    shims = work / "standins"
    shims.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, "LC_ALL": "C"}
    grab_o = _grab_object()
    if grab_o is None:
        return None, "the grab harness does not compile"
    sources = units(program, folder)
    cxx = any(language(s) == "C++" for s in sources)
    exe = work / "program"
    cmd = ["g++" if cxx else "gcc", "-w", "-I", str(program.parent), "-I", str(shims),
           *map(str, sources), str(grab_o), "-o", str(exe), "-Wl," + ",".join(f"--wrap={n}" for n in WRAPPED), *LIBS]
    for _ in range(len(STANDINS) + 1):
        done = _run(cmd, TIMEOUTS["gcc"], env=env, cwd=work)
        if done is None:
            return None, f"gcc ran over {TIMEOUTS['gcc']} s"
        out = _text(done.stdout + done.stderr)
        if done.returncode == 0:
            return exe, ""
        missing = _MISSING.search(out)
        if missing is None or not _standin(missing.group(1), shims):
            break
    errors = [line for line in out.splitlines() if "error" in line] or out.splitlines() or ["(no message)"]
    first = errors[0]
    for s in sources:
        first = first.replace(str(s.parent) + "/", "")
    return None, "does not build with " + ("g++" if cxx else "gcc") + ": " + _short(first)


_READS = re.compile(rb"\b(fopen|ifstream|fstream|freopen|scanf|getchar|fgets|cin\s*>>|getline)\b")


def reads_input(sources: list[Path]) -> str:
    """What the program calls that reads a file or its input (the first such name in its sources), or ""."""
    for s in sources:
        m = _READS.search(_COMMENT.sub(b" ", Path(s).read_bytes()))
        if m:
            return m.group(1).decode()
    return ""


def grab(exe: Path, run_dir: Path, display: str) -> tuple[np.ndarray | None, str]:
    """(the first frame, "") or (None, why there is none)."""
    from codegen_harness import read_ppm  # noqa: PLC0415 - tests/ is on the path where this runs

    out = Path(run_dir).parent / "window.ppm"
    env = {**os.environ, "DISPLAY": display, "TUTOR_GRAB": str(out)}
    for _ in range(3):
        done = _run([str(exe)], TIMEOUTS["run"], cwd=run_dir, env=env)
        if done is None:
            return None, f"draws no frame in {TIMEOUTS['run']} s (it waits for input or a file?)"
        err = _text(done.stderr).strip()
        if done.returncode == 0 and out.is_file():
            return read_ppm(out), ""
        if "display" not in err.lower():
            break
    last = err.splitlines()[-1] if err else "no message"
    return None, f"exits (status {done.returncode}) before its first frame: {_short(last)}"


def import_and_render(program: Path, folder: Path, size: tuple[int, int] | None, work: Path) -> tuple[np.ndarray | None, bool, str]:
    """(the tutor's picture at ``size``, or None with no size, whether it imported, the refusal or the warnings)."""
    from PIL import Image

    scene = Path(work) / "scene.toml"
    picture = Path(work) / "tutor.png"
    # the tutor of this checkout, whatever is installed (the runs' working folder is the program's copy)
    env = {**os.environ, "PYTHONWARNINGS": "default", "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    env.pop("DISPLAY", None)
    done = _run([sys.executable, "-m", "tutor", "import-c", label(program, folder), "-o", str(scene)],
                TIMEOUTS["import"], cwd=folder, env=env)
    if done is None:
        return None, False, f"import-c ran over {TIMEOUTS['import']} s"
    said = _text(done.stderr).strip()
    if done.returncode != 0 or not scene.is_file():
        return None, False, said
    if size is None:
        return None, True, said
    done = _run([sys.executable, "-m", "tutor", "render", str(scene), "-o", str(picture), "--size", f"{size[0]}x{size[1]}"],
                TIMEOUTS["render"], env=env)
    if done is None or done.returncode != 0 or not picture.is_file():
        why = f"ran over {TIMEOUTS['render']} s" if done is None else _short(_text(done.stderr))
        return None, True, f"tutor render fails: {why}"
    with Image.open(picture) as im:
        return np.asarray(im.convert("RGB")), True, said


def close_fraction(window: np.ndarray, mine: np.ndarray) -> float:
    """The fraction of pixels whose three channels all differ by at most 1 (of 255)."""
    return float((np.abs(window.astype(int) - mine.astype(int)).max(axis=2) <= 1).mean())


_REGIONS = [["top left", "top", "top right"], ["left", "centre", "right"], ["bottom left", "bottom", "bottom right"]]


def where_they_differ(window: np.ndarray, mine: np.ndarray) -> str:
    """One line: how much differs, where, and whether the import lacks or adds something or colours it otherwise."""
    diff = np.abs(window.astype(int) - mine.astype(int)).max(axis=2) > 1
    colours, counts = np.unique(window.reshape(-1, 3), axis=0, return_counts=True)
    background = colours[np.argmax(counts)]
    drawn_window = np.any(window != background, axis=2)
    drawn_mine = np.any(mine != background, axis=2)
    lacks = (diff & drawn_window & ~drawn_mine).sum()
    adds = (diff & drawn_mine & ~drawn_window).sum()
    recoloured = (diff & drawn_window & drawn_mine).sum()
    kind = max((lacks, "something the import lacks"), (adds, "something the import adds"),
               (recoloured, "the same shapes in other colours"))[1]
    ys, xs = np.nonzero(diff)
    h, w = diff.shape
    cy, cx = int(ys.mean() * 3 // h), int(xs.mean() * 3 // w)
    spread = (ys.max() - ys.min()) > h / 2 and (xs.max() - xs.min()) > w / 2
    place = f"around the {_REGIONS[cy][cx]}" if spread else f"at the {_REGIONS[cy][cx]}"
    if not drawn_window.any():
        return f"the window shows only its background; the import draws {drawn_mine.mean():.1%} of the pixels"
    return f"differs in {diff.mean():.1%} of the pixels, {place}: mostly {kind}"


def _warnings_line(said: str) -> str:
    warnings = [line.split(": warning: ", 1)[-1] for line in said.splitlines() if ": warning: " in line]
    others = [line for line in said.splitlines() if line.strip() and ": warning: " not in line]
    if not warnings:
        return _short(others[0]) if others else ""
    first = "; ".join(_short(w, 90) for w in warnings[:2])
    more = f" (+{len(warnings) - 2} more)" if len(warnings) > 2 else ""
    return f"warns: {first}{more}"


def compare(program: Path, folder: Path, work: Path, display: str) -> Row:
    """The row of one program (see the module's text)."""
    program, folder, work = Path(program).resolve(), Path(folder).resolve(), Path(work)
    row = Row(label(program, folder), language(program))
    copy = work / "set"
    top = program.parent if program.parent != folder else None
    if top is not None:
        shutil.copytree(top, copy / top.relative_to(folder), dirs_exist_ok=True)
    else:
        (copy).mkdir(parents=True, exist_ok=True)
        shutil.copy2(program, copy / program.name)
    mine_program = copy / row.program
    exe, why_build = build(mine_program, copy, work)
    window, why_run = (None, why_build) if exe is None else grab(exe, mine_program.parent, display)
    reads = reads_input(units(mine_program, copy))
    if exe is not None and window is None and reads:
        why_run += f" (it reads a file or its input: {reads})"
    size = (window.shape[1], window.shape[0]) if window is not None else None  # no window: the import alone
    mine, row.imports, said = import_and_render(mine_program, copy, size, work)
    if not row.imports:
        refusal = said.splitlines()[-1] if said else "no message"
        row.why = _short(refusal, 200) if not said.count("Traceback") else "a traceback: " + _short(refusal, 180)
        if window is None:
            row.why += f"; the program {why_run}"
        return row
    if window is None:
        row.why = f"the program {why_run}"
        return row
    if mine is None:
        row.why = said
        return row
    row.match = close_fraction(window, mine)
    if row.matches:
        if np.all(window == window[0, 0]):
            row.why = "a match, but the window shows only its background"
        return row
    row.why = _warnings_line(said) or where_they_differ(window, mine)
    return row
