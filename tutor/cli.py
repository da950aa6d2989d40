"""The `tutor` command line.

Every failure a user can cause (a bad file, a bad argument) ends in one clear
line on stderr and exit status 1, never a traceback.
"""

from __future__ import annotations

import argparse
import sys

from .cliargs import Parser, parse_size


#: Options whose value may start with "-" (``--size -5x5`` is a bad size, not a missing one).
_VALUE_OPTIONS = ("--size", "--frames")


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
    lines = [f"{_shown(name)}: {p}" for p in e.problems[:MAX_PROBLEM_LINES]]
    more = len(e.problems) - MAX_PROBLEM_LINES
    if more > 0:
        lines.append(f"{_shown(name)}: ... and {more:,} more problems")
    return lines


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
        print(f"tutor {command}: cannot write {_shown(path)}: {e.strerror or e}", file=sys.stderr)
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
                print(f"{name}: warning: {w}")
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
            print(f"{name}: warning: {w}")
        lights = sum(1 for L in scene.lights if L.enabled)
        summaries.append(f"{_shown(name)}: ok ({len(scene.objects)} objects, {lights} lights on)")
    if bad:
        return 1
    if len(summaries) == 1:
        print(summaries[0])
    else:
        print(f"{len(summaries)} scenes ok: " + ", ".join(_shown(f) for f in args.files))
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

        image = render_scene(scene, size=args.size, view=args.view)
    except RenderError as e:
        print(f"tutor render: {e}", file=sys.stderr)
        return 1
    if not _write_output("render", args.output, png_bytes(image)):
        return 1
    h, w = image.shape[:2]
    about = f"{w} x {h}, {args.view} view of {_shown(scene.title or args.scene)}"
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
    print(f"tutor bench: unknown benchmark {args.what!r}", file=sys.stderr)
    return 1


def _cmd_export_c(args: argparse.Namespace) -> int:
    from .codegen import program_text, snippet_text

    scene = _load(args.scene)
    if scene is None or not _model_warnings(scene, "export-c"):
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
        print("tutor: --stats needs --frames N", file=sys.stderr)
        return 1
    if args.frames is not None and args.frames < 1:
        print("tutor: --frames must be at least 1", file=sys.stderr)
        return 1
    return run(args.scene, frames=args.frames, stats=args.stats, lang=args.lang)


def _cmd_lesson(args: argparse.Namespace) -> int:
    from .lessons import commands

    if args.what == "list":
        return commands.list_lessons()
    from .lessons.catalog import LESSONS

    if not args.what.isdigit() or not 1 <= int(args.what) <= len(LESSONS):
        print(f"tutor lesson: {args.what!r} is not 'list' or a lesson number 1..{len(LESSONS)}", file=sys.stderr)
        return 1
    from .app import run

    return run(lesson=int(args.what))


def _cmd_exercise(args: argparse.Namespace) -> int:
    from .lessons import commands

    if args.what == "list":
        return commands.list_exercises()
    if args.what == "measure":
        return commands.measure(args.per_field, args.seed)
    if len(args.args) < 2:
        print("tutor exercise check: give the exercise's NAME and at least one SCENE file", file=sys.stderr)
        return 1
    return commands.check(args.args[0], args.args[1:])


def _add_window_options(c: argparse.ArgumentParser) -> None:
    c.add_argument("--frames", type=int, default=None, metavar="N",
                   help="replay a scripted drag for N frames at 1280x800 and print frame times and their "
                        "ratios to the same window showing nothing (the floor), then exit")
    c.add_argument("--stats", action="store_true",
                   help="with --frames: also print the floor, the views' and the UI's shares, compiles and re-renders")
    c.add_argument("--lang", choices=["zh_CN", "en"], default=None,
                   help="the window's language (default: the one chosen in View > Language, else the system "
                        "locale's); this command line's own messages stay English")


def build_parser() -> argparse.ArgumentParser:
    p = Parser(prog="tutor", description="The OpenGL lighting tutor.")
    sub = p.add_subparsers(dest="command", parser_class=Parser)

    c = sub.add_parser("check", help="validate scene files (or preset names); one line per problem")
    c.add_argument("files", nargs="+", metavar="FILE")
    c.set_defaults(func=_cmd_check)

    c = sub.add_parser("presets", help="list the shipped scenes and materials")
    c.set_defaults(func=_cmd_presets)

    c = sub.add_parser("render", help="render a scene (file or preset name) to PNG, headless")
    c.add_argument("scene", metavar="SCENE")
    c.add_argument("-o", "--output", required=True, metavar="OUT.png", help="the PNG file, or - for stdout")
    c.add_argument("--size", type=parse_size, default=None, metavar="WxH", help="default: the scene's size")
    c.add_argument("--view", choices=["screen", "world"], default="screen")
    c.set_defaults(func=_cmd_render)

    c = sub.add_parser("bench", help="benchmarks that print figures (speed, window, lighting, geometry, accuracy, limits)")
    c.add_argument("what", choices=["speed", "window", "lighting", "geometry", "accuracy", "limits"])
    c.add_argument("rest", nargs=argparse.REMAINDER)
    c.set_defaults(func=_cmd_bench)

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
    c.set_defaults(func=_cmd_lesson)

    c = sub.add_parser("exercise", help="list the exercises; check NAME SCENE...: grade saved scenes (exit 1 on a fail)")
    c.add_argument("what", choices=["list", "check", "measure"])
    c.add_argument("args", nargs="*", metavar="NAME SCENE")
    c.add_argument("--per-field", type=int, default=2, help="measure: perturbations of each editable value")
    c.add_argument("--seed", type=int, default=16, help="measure: the random seed")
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


def _console_safe() -> None:
    """stdout never raises UnicodeEncodeError: a character its encoding cannot show (Chinese on
    a cp1252 console or in output redirected to a file) is written as a ``\\uXXXX`` escape.

    What the tutor prints that is not English is the user's own (file names, scene titles) or
    the lecture's (slide names): there is no English to fall back to, and the escape keeps it
    exact.  A console that can show it (UTF-8, cp936) shows it as it is.  stderr escapes so
    already (Python's default); the files the commands write are UTF-8 whatever the console."""
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None and getattr(stream, "errors", "strict") == "strict":
            try:
                reconfigure(errors="backslashreplace")
            except (ValueError, OSError):  # a closed or detached stream: nothing to protect
                pass


def main(argv: list[str] | None = None) -> int:
    _console_safe()
    parser = build_parser()
    args = parser.parse_args(_join_option_values(_window_argv(list(sys.argv[1:] if argv is None else argv))))
    if args.command is None:
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("tutor: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `tutor export-c x | head`: the reader has what it wanted
        _drop_stdout()
        return 0
    except OSError as e:  # stdout itself failed: a full disk (/dev/full), a closed descriptor
        _drop_stdout()
        print(f"tutor: cannot write the output: {e.strerror or e}", file=sys.stderr)
        return 1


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
