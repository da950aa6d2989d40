"""The `tutor` command line.

Every failure a user can cause (a bad file, a bad argument) ends in one clear
line on stderr and exit status 1, never a traceback.

Its messages are in the language of ``--lang`` (zh_CN or en), else of the locale
(LANGUAGE, LC_ALL, LC_MESSAGES, LANG), through the window's catalog; each line's
start stays ASCII for scripts (``FILE: FIELD_PATH:``, ``hint: FIELD_PATH:``,
``SCENE: score``, ``tutor COMMAND:``). A console that cannot show Chinese gets
English (see :func:`console_language`). The benchmarks' figures stay English.
"""

from __future__ import annotations

import argparse
import sys

from .cliargs import Parser, int_arg, parse_size
from .i18n import _


#: The most frames a `--frames N` replay draws.
MAX_FRAMES = 1_000_000

#: Options whose value may start with "-" (``--size -5x5`` is a bad size, not a missing one).
_VALUE_OPTIONS = ("--size", "--frames", "--per-field", "--seed")


def _join_option_values(argv: list[str]) -> list[str]:
    """``--size -5x5`` as ``--size=-5x5``, so that argparse reads the value and parse_size judges it."""
    out: list[str] = []
    i = 0
    while i < len(argv):
        if argv[i] in _VALUE_OPTIONS and i + 1 < len(argv) and argv[i + 1].startswith("-") and argv[i + 1] != "-":
            out.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
            continue
        out.append(argv[i])
        i += 1
    return out


#: Problems printed for one file; a file can hold hundreds of thousands (every key unknown).
MAX_PROBLEM_LINES = 100


def _problem_lines(name: str, e) -> list[str]:
    """``FILE: problem`` lines for a SceneError: the first MAX_PROBLEM_LINES, then how many more."""
    lines = [_problem(f"{_shown(name)}: {p}") for p in e.problems[:MAX_PROBLEM_LINES]]
    more = len(e.problems) - MAX_PROBLEM_LINES
    if more > 0:
        lines.append(f"{_shown(name)}: " + _("... and {more} more problems").format(more=f"{more:,}"))
    return lines


def _problem(line: str) -> str:
    """A loader's ``FILE: FIELD_PATH: problem`` line with the problem in the current language."""
    from .app.messages import problem

    return problem(line)


def _shown(path: str) -> str:
    from .scene.files import shown_name

    return shown_name(path)


def _write_output(command: str, path: str, data: bytes) -> bool:
    """``data`` to the file ``path`` (atomically) or, for ``-``, to stdout; False after one line on stderr."""
    from .scene import atomic_write

    if path == "-":
        sys.stdout.flush()
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
        return True
    try:
        atomic_write(path, data)
    except OSError as e:
        print(f"tutor {command}: " + _("cannot write {path}: {error}").format(path=_shown(path), error=e.strerror or e),
              file=sys.stderr)
        return False
    return True


def _cmd_check(args: argparse.Namespace) -> int:
    from .geometry import GeometryError, model_warnings
    from .scene import SceneError, load_scene, warnings

    bad = 0
    summaries = []
    for name in args.files:
        try:
            scene = load_scene(name)
            for w in model_warnings(scene):  # the OBJ models are read too
                print(f"{name}: warning: {_problem(str(w))}")
        except SceneError as e:
            bad += 1
            for line in _problem_lines(name, e):
                print(line)
            continue
        except GeometryError as e:
            bad += 1
            print(f"{name}: {e}")
            continue
        for w in warnings(scene):  # GL accepts these, but leaves the result undefined: not a failure
            print(f"{name}: warning: {_problem(str(w))}")
        lights = sum(1 for L in scene.lights if L.enabled)
        # "FILE: ok (" stays ASCII (scripts read it); what is inside the parentheses is in the CLI's language
        counts = _("{objects} objects, {lights} lights on").format(objects=len(scene.objects), lights=lights)
        summaries.append(f"{_shown(name)}: ok ({counts})")
    if bad:
        return 1
    if len(summaries) == 1:
        print(summaries[0])
    else:
        print(_("{n} scenes ok: {files}").format(n=len(summaries), files=", ".join(_shown(f) for f in args.files)))
    return 0


def _cmd_presets(args: argparse.Namespace) -> int:
    from .scene import presets

    names = presets.scene_names()
    width = max(map(len, names), default=0)
    print("scenes:")
    for name in names:
        print(f"  {name:{width}}  {presets.scene_title(name)}")
    print("materials:")
    materials = presets.material_names()
    width = max(map(len, materials), default=0)
    for i in range(0, len(materials), 4):
        print("  " + "  ".join(f"{m:{width}}" for m in materials[i : i + 4]).rstrip())
    return 0


def _load(name: str):
    """The scene ``name`` (a file or preset), or None after one line per problem on stderr."""
    from .scene import SceneError, load_scene

    try:
        return load_scene(name)
    except SceneError as e:
        for line in _problem_lines(name, e):
            print(line, file=sys.stderr)
        return None


def _model_warnings(scene, command: str) -> bool:
    """Print the warnings of the scene's OBJ models (a missing .mtl); False, after one line, if
    a model cannot be read."""
    from .geometry import GeometryError, model_warnings

    try:
        for w in model_warnings(scene):
            print(f"tutor {command}: warning: {w}", file=sys.stderr)
    except GeometryError as e:
        print(f"tutor {command}: {e}", file=sys.stderr)
        return False
    return True


def _cmd_render(args: argparse.Namespace) -> int:
    from .render import RenderError

    scene = _load(args.scene)
    if scene is None or not _model_warnings(scene, "render"):
        return 1
    try:
        from .render.headless import png_bytes, render_scene

        if args.truth:
            from .accuracy.render_truth import truth_image

            image = truth_image(scene, args.size, args.view)
        else:
            image = render_scene(scene, size=args.size, view=args.view)
    except RenderError as e:
        print(f"tutor render: {e}", file=sys.stderr)
        return 1
    if not _write_output("render", args.output, png_bytes(image)):
        return 1
    h, w = image.shape[:2]
    about = f"{w} x {h}, {args.view} view of {_shown(scene.title or args.scene)}"
    if args.truth:
        about = f"{w} x {h}, the ray-cast ground truth of {_shown(scene.title or args.scene)}"
    if args.output == "-":
        print(f"tutor render: {about}", file=sys.stderr)
    else:
        print(f"{_shown(args.output)}: {about}")
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    if args.what == "lighting":
        from .bench import lighting

        return lighting.main(args.rest)
    if args.what == "speed":
        from .bench import speed

        return speed.main(args.rest)
    if args.what == "geometry":
        from .bench import geometry

        return geometry.main(args.rest) or 0
    if args.what == "accuracy":
        from .bench import accuracy

        return accuracy.main(args.rest)
    if args.what == "limits":
        from .bench import limits

        return limits.main(args.rest)
    if args.what == "window":
        from .bench import window

        return window.main(args.rest)
    if args.what == "highlight":
        from .bench import highlight

        return highlight.main(args.rest)
    if args.what == "import":
        from .bench import import_c

        return import_c.main(args.rest)
    if args.what == "grade":
        from .bench import grade

        return grade.main(args.rest)
    if args.what == "fuzz":
        try:
            from .bench import fuzz
        except ImportError as e:  # hypothesis is in the test extra
            print(f"tutor bench fuzz: needs hypothesis (pip install 'gl-lighting-tutor[test]'): {e}", file=sys.stderr)
            return 1
        return fuzz.main(args.rest)
    print(f"tutor bench: unknown benchmark {args.what!r}", file=sys.stderr)
    return 1


def _cmd_fit(args: argparse.Namespace) -> int:
    from .accuracy.fit_cli import run_fit

    scene = _load(args.scene)
    if scene is None or not _model_warnings(scene, "fit"):
        return 1
    return run_fit(scene, args, _shown(args.scene), lambda path, data: _write_output("fit", path, data))


def _cmd_export_c(args: argparse.Namespace) -> int:
    from .codegen import export_problem, program_text, snippet_text

    scene = _load(args.scene)
    if scene is None:
        return 1
    problem = None if args.snippet else export_problem(scene)
    if problem is not None:  # before the models are read: they would be read only to be refused
        print(f"tutor export-c: {_shown(args.scene)}: {problem}", file=sys.stderr)
        return 1
    if not _model_warnings(scene, "export-c"):
        return 1
    text = snippet_text(scene) if args.snippet else program_text(scene)
    data = text.encode("utf-8")
    return 0 if _write_output("export-c", "-" if args.output is None else args.output, data) else 1


def _cmd_import_c(args: argparse.Namespace) -> int:
    from .cimport import CImportError, import_c
    from .scene import atomic_write, dumps_scene

    try:
        result = import_c(args.program)
    except CImportError as e:
        print(e, file=sys.stderr)
        return 1
    for warning in result.warnings:
        print(warning, file=sys.stderr)
    print(f"{args.program}: {result.summary}", file=sys.stderr)
    data = dumps_scene(result.scene).encode("utf-8")
    if args.output is None:
        sys.stdout.flush()
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
        return 0
    try:
        atomic_write(args.output, data)
    except OSError as e:
        print(f"tutor import-c: cannot write {args.output}: {e.strerror or e}", file=sys.stderr)
        return 1
    return 0


def _cmd_open(args: argparse.Namespace) -> int:
    from .app import run

    if args.stats and args.frames is None:
        print("tutor: " + _("--stats needs --frames N"), file=sys.stderr)
        return 1
    return run(args.scene, frames=args.frames, stats=args.stats, lang=args.lang)


def _cmd_lesson(args: argparse.Namespace) -> int:
    from .lessons import commands

    if args.what == "list":
        return commands.list_lessons()
    from .lessons.catalog import LESSONS

    from .scene.numtext import NumberTextError, parse_int, shown

    try:
        number = parse_int(args.what, 1, len(LESSONS))
    except NumberTextError:
        print("tutor lesson: " + _("{what} is not 'list' or a lesson number 1..{n}").format(
            what=shown(args.what), n=len(LESSONS)), file=sys.stderr)
        return 1
    from .app import run

    return run(lesson=number, lang=args.lang)


def _cmd_exercise(args: argparse.Namespace) -> int:
    from .lessons import commands

    if args.what == "list":
        from .grading.programs import list_rubrics

        return commands.list_exercises() or list_rubrics()
    if args.what == "measure":
        return commands.measure(args.per_field, args.seed)
    if len(args.args) < 2:
        print("tutor exercise check: " + _("give the exercise's NAME and at least one SCENE file"), file=sys.stderr)
        return 1
    from .grading import programs

    return programs.check(args.args[0], args.args[1:], _problem, args.csv)


def _add_window_options(c: argparse.ArgumentParser) -> None:
    c.add_argument("--frames", type=int_arg(1, MAX_FRAMES), default=None, metavar="N",
                   help="replay a scripted drag for N frames at 1280x800 and print frame times and their "
                        "ratios to the same window showing nothing (the floor), then exit")
    c.add_argument("--stats", action="store_true",
                   help="with --frames: also print the floor, the views' and the UI's shares, compiles and re-renders")
    c.add_argument("--lang", choices=LANG_CHOICES, default=None,
                   help="the window's and these messages' language (default: the one chosen in View > Language, "
                        "else the system locale's)")


LANG_CHOICES = ["zh_CN", "en"]


def _add_lang_option(c: argparse.ArgumentParser) -> None:
    c.add_argument("--lang", choices=LANG_CHOICES, default=None,
                   help="the language of what this command prints (default: the locale's: LC_ALL, LANG)")


def build_parser() -> argparse.ArgumentParser:
    from .accuracy.fit_cli import tolerance_arg as fit_tolerance_arg

    p = Parser(prog="tutor", description="The OpenGL lighting tutor.")
    sub = p.add_subparsers(dest="command", parser_class=Parser)

    c = sub.add_parser("check", help="validate scene files (or preset names); one line per problem")
    c.add_argument("files", nargs="+", metavar="FILE")
    _add_lang_option(c)
    c.set_defaults(func=_cmd_check)

    c = sub.add_parser("presets", help="list the shipped scenes and materials")
    c.set_defaults(func=_cmd_presets)

    c = sub.add_parser("render", help="render a scene (file or preset name) to PNG, headless")
    c.add_argument("scene", metavar="SCENE")
    c.add_argument("-o", "--output", required=True, metavar="OUT.png", help="the PNG file, or - for stdout")
    c.add_argument("--size", type=parse_size, default=None, metavar="WxH", help="default: the scene's size")
    c.add_argument("--view", choices=["screen", "world"], default="screen")
    c.add_argument("--truth", action="store_true",
                   help="draw the ground truth instead: the lighting equation per pixel on the exact surfaces (no GL)")
    c.set_defaults(func=_cmd_render)

    c = sub.add_parser("bench", help="benchmarks that print figures (speed, window, lighting, geometry, accuracy, limits, "
                                     "highlight, fuzz, import, grade)")
    c.add_argument("what", choices=["speed", "window", "lighting", "geometry", "accuracy", "limits", "highlight", "fuzz",
                                    "import", "grade"])
    c.add_argument("rest", nargs=argparse.REMAINDER)
    c.set_defaults(func=_cmd_bench)

    c = sub.add_parser("fit", help="the fewest triangles and the cheapest shading that keep the whole scene within "
                                   "a tolerance of its ray-cast truth; writes the fitted scene")
    c.add_argument("scene", metavar="SCENE")
    c.add_argument("-o", "--output", required=True, metavar="FITTED.toml", help="the fitted scene (TOML), or - for stdout")
    c.add_argument("--size", type=parse_size, default=None, metavar="WxH", help="default: the scene's size")
    c.add_argument("--tolerance", type=fit_tolerance_arg, default=2.0, metavar="T",
                   help="in 1/255, within 0.5..64 (default 2): at least 98%% of the object pixels within it")
    c.set_defaults(func=_cmd_fit)

    c = sub.add_parser("export-c", help="write the scene as a C program (or, with --snippet, the command panel's code)")
    c.add_argument("scene", metavar="SCENE", help="a scene file or a preset name")
    c.add_argument("-o", "--output", metavar="FILE", help="write here instead of to stdout (- is stdout)")
    c.add_argument("--snippet", action="store_true", help="only the state-setting code the command panel shows")
    c.set_defaults(func=_cmd_export_c)

    c = sub.add_parser("import-c", help="read a GLUT C program into a scene (never compiles or runs it)")
    c.add_argument("program", metavar="PROGRAM.c")
    c.add_argument("-o", "--output", metavar="scene.toml", help="write here instead of to stdout")
    c.set_defaults(func=_cmd_import_c)

    c = sub.add_parser("open", help="open the tutor's window on a scene file or preset (default: lightmaterial)")
    c.add_argument("scene", metavar="SCENE", nargs="?", default="lightmaterial")
    _add_window_options(c)
    c.set_defaults(func=_cmd_open)

    c = sub.add_parser("lesson", help="list the lessons, or open the window at lesson N")
    c.add_argument("what", metavar="list|N")
    _add_lang_option(c)
    c.set_defaults(func=_cmd_lesson)

    c = sub.add_parser("exercise", help="list the exercises; check NAME FILE...: grade saved scenes, C programs or "
                                        "folders of them against an exercise or a rubric (hw5) (exit 1 on a fail)")
    c.add_argument("what", choices=["list", "check", "measure"])
    c.add_argument("args", nargs="*", metavar="NAME FILE")
    c.add_argument("--per-field", type=int_arg(1, 100), default=2, help="measure: perturbations of each editable value (1..100)")
    c.add_argument("--seed", type=int_arg(0, 2**32 - 1), default=16, help="measure: the random seed (0..4294967295)")
    c.add_argument("--csv", metavar="FILE", default=None,
                   help="check: also write one row per program (file, exercise, score, result, problems) to FILE")
    _add_lang_option(c)
    c.set_defaults(func=_cmd_exercise)
    return p


_WINDOW_OPTIONS = ("--frames", "--stats", "--lang")


def _window_argv(argv: list[str]) -> list[str]:
    """Bare `tutor`, `tutor --lang zh_CN` and `tutor --frames N --stats [SCENE]` mean `tutor open ...`."""
    if not argv:
        return ["open"]
    if argv[0].split("=", 1)[0] in _WINDOW_OPTIONS:
        return ["open", *argv]
    return argv


def _lang_first(argv: list[str]) -> list[str]:
    """``--lang X`` anywhere after a command moved to just after it: argparse gives a command's
    ``nargs="*"`` positionals nothing once an option comes between them (``exercise check --lang zh_CN
    NAME SCENE``)."""
    if len(argv) < 2 or argv[0] in ("bench", "open"):
        return argv
    for i in range(1, len(argv)):
        if argv[i] == "--":
            break
        if argv[i] == "--lang" and i + 1 < len(argv):
            return [argv[0], *argv[i:i + 2], *argv[1:i], *argv[i + 2:]]
        if argv[i].startswith("--lang="):
            return [argv[0], argv[i], *argv[1:i], *argv[i + 1:]]
    return argv
def _console_safe(streams=None) -> None:
    """The streams never raise UnicodeEncodeError: a character their encoding cannot show (Chinese on
    a cp1252 console or in output redirected to a file) is written as a ``\\uXXXX`` escape.

    What the tutor prints that is not English is the user's own (file names, scene titles) or
    the lecture's (slide names): there is no English to fall back to, and the escape keeps it
    exact.  A console that can show it (UTF-8, cp936) shows it as it is.  Called first in main(), so
    that argparse's messages too are safe; the files the commands write are UTF-8 whatever the console."""
    for stream in (sys.stdout, sys.stderr) if streams is None else streams:
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None and getattr(stream, "errors", "strict") == "strict":
            try:
                reconfigure(errors="backslashreplace")
            except (ValueError, OSError):  # a closed or detached stream: nothing to protect
                pass


def _csv_last(argv: list[str]) -> list[str]:
    """``exercise check``'s ``--csv FILE`` moved to the end wherever it is given, for the reason of
    :func:`_lang_first` (``exercise check --csv grades.csv hw5 FOLDER``)."""
    if not argv or argv[0] != "exercise":
        return argv
    for i in range(1, len(argv)):
        if argv[i] == "--":
            break
        if argv[i] == "--csv" and i + 1 < len(argv):
            return [*argv[:i], *argv[i + 2:], *argv[i:i + 2]]
        if argv[i].startswith("--csv="):
            return [*argv[:i], *argv[i + 1:], argv[i]]
    return argv


def main(argv: list[str] | None = None) -> int:
    _console_safe()
    parser = build_parser()
    args = parser.parse_args(_csv_last(_lang_first(_join_option_values(_window_argv(list(sys.argv[1:] if argv is None else argv))))))
    if args.command is None:
        parser.print_help()
        return 0
    console_language(getattr(args, "lang", None))
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("tutor: " + _("interrupted"), file=sys.stderr)
        return 130
    except BrokenPipeError:  # `tutor export-c x | head`: the reader has what it wanted
        _drop_stdout()
        return 0
    except OSError as e:  # stdout itself failed: a full disk (/dev/full), a closed descriptor
        _drop_stdout()
        print("tutor: " + _("cannot write the output: {error}").format(error=e.strerror or e), file=sys.stderr)
        return 1


#: A text every stream must encode to be shown Chinese (CJK and the full-width marks the catalog uses).
_CHINESE_PROBE = "中文：，（）“”……"


def console_language(lang: str | None, streams=None, environ=None) -> str:
    """Set the language of what the command line prints and return it: ``lang`` (``--lang``), else the
    locale's (tutor.i18n.system_language). Where stdout or stderr cannot encode Chinese (a Windows
    console in cp1252, ``PYTHONIOENCODING=cp1252``) it is English, and characters such a stream cannot
    encode (a slide heading, a file's name) are written as ``\\uXXXX`` escapes (_console_safe), never a
    UnicodeEncodeError. The one place the command line decides its language and its console."""
    from . import i18n

    streams = (sys.stdout, sys.stderr) if streams is None else streams
    wanted = i18n.normalize(lang) if lang else i18n.system_language(environ)
    chinese_ok = True
    for stream in streams:
        try:
            _CHINESE_PROBE.encode(getattr(stream, "encoding", None) or "ascii")
        except (UnicodeEncodeError, LookupError):
            chinese_ok = False
    _console_safe(streams)
    if wanted != i18n.ENGLISH and not chinese_ok:
        wanted = i18n.ENGLISH
    if not i18n.set_language(wanted):
        i18n.set_language(i18n.ENGLISH)
    return i18n.language()


def _drop_stdout() -> None:
    """Point stdout at the null device, so that the flush at exit cannot fail again."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


if __name__ == "__main__":
    raise SystemExit(main())
