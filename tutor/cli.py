"""The `tutor` command line.

Every failure a user can cause (a bad file, a bad argument) ends in one clear
line on stderr and exit status 1, never a traceback.
"""

from __future__ import annotations

import argparse
import sys

from .cliargs import Parser, parse_size


def _cmd_check(args: argparse.Namespace) -> int:
    from .scene import SceneError, load_scene

    bad = 0
    summaries = []
    for name in args.files:
        try:
            scene = load_scene(name)
        except SceneError as e:
            bad += 1
            for p in e.problems:
                print(f"{name}: {p}")
            continue
        lights = sum(1 for L in scene.lights if L.enabled)
        summaries.append(f"{name}: ok ({len(scene.objects)} objects, {lights} lights on)")
    if bad:
        return 1
    if len(summaries) == 1:
        print(summaries[0])
    else:
        print(f"{len(summaries)} scenes ok: " + ", ".join(args.files))
    return 0


def _cmd_presets(args: argparse.Namespace) -> int:
    from .scene import SceneError, load_scene, presets

    print("scenes:")
    for name in presets.scene_names():
        try:
            title = load_scene(name).title
        except SceneError as e:
            title = f"(broken preset: {e.problems[0]})"
        print(f"  {name:16s} {title}")
    print("materials:")
    names = presets.material_names()
    for i in range(0, len(names), 6):
        print("  " + ", ".join(names[i : i + 6]))
    return 0


def _load(name: str):
    """The scene ``name`` (a file or preset), or None after one line per problem on stderr."""
    from .scene import SceneError, load_scene

    try:
        return load_scene(name)
    except SceneError as e:
        for p in e.problems:
            print(f"{name}: {p}", file=sys.stderr)
        return None


def _cmd_render(args: argparse.Namespace) -> int:
    from .render import RenderError

    scene = _load(args.scene)
    if scene is None:
        return 1
    try:
        from .render.headless import render_scene, save_png

        image = render_scene(scene, size=args.size, view=args.view)
    except RenderError as e:
        print(f"tutor render: {e}", file=sys.stderr)
        return 1
    try:
        save_png(image, args.output)
    except OSError as e:
        print(f"tutor render: cannot write {args.output}: {e.strerror or e}", file=sys.stderr)
        return 1
    h, w = image.shape[:2]
    print(f"{args.output}: {w} x {h}, {args.view} view of {scene.title or args.scene}")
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
    if args.what == "window":
        from .bench import window

        return window.main(args.rest)
    print(f"tutor bench: unknown benchmark {args.what!r}", file=sys.stderr)
    return 1


def _cmd_export_c(args: argparse.Namespace) -> int:
    from .codegen import program_text, snippet_text
    from .scene import atomic_write

    scene = _load(args.scene)
    if scene is None:
        return 1
    text = snippet_text(scene) if args.snippet else program_text(scene)
    data = text.encode("utf-8")
    if args.output is None:
        sys.stdout.flush()
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
        return 0
    try:
        atomic_write(args.output, data)
    except OSError as e:
        print(f"tutor export-c: cannot write {args.output}: {e.strerror or e}", file=sys.stderr)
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
    return run(args.scene, frames=args.frames, stats=args.stats)


def _add_window_options(c: argparse.ArgumentParser) -> None:
    c.add_argument("--frames", type=int, default=None, metavar="N",
                   help="replay a scripted drag for N frames at 1280x800 and print frame times and their "
                        "ratios to the same window showing nothing (the floor), then exit")
    c.add_argument("--stats", action="store_true",
                   help="with --frames: also print the floor, the views' and the UI's shares, compiles and re-renders")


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
    c.add_argument("-o", "--output", required=True, metavar="OUT.png")
    c.add_argument("--size", type=parse_size, default=None, metavar="WxH", help="default: the scene's size")
    c.add_argument("--view", choices=["screen", "world"], default="screen")
    c.set_defaults(func=_cmd_render)

    c = sub.add_parser("bench", help="benchmarks that print figures (speed, window, lighting, geometry, accuracy)")
    c.add_argument("what", choices=["speed", "window", "lighting", "geometry", "accuracy"])
    c.add_argument("rest", nargs=argparse.REMAINDER)
    c.set_defaults(func=_cmd_bench)

    c = sub.add_parser("export-c", help="write the scene as a C program (or, with --snippet, the command panel's code)")
    c.add_argument("scene", metavar="SCENE", help="a scene file or a preset name")
    c.add_argument("-o", "--output", metavar="FILE", help="write here instead of to stdout")
    c.add_argument("--snippet", action="store_true", help="only the state-setting code the command panel shows")
    c.set_defaults(func=_cmd_export_c)

    c = sub.add_parser("open", help="open the tutor's window on a scene file or preset (default: lightmaterial)")
    c.add_argument("scene", metavar="SCENE", nargs="?", default="lightmaterial")
    _add_window_options(c)
    c.set_defaults(func=_cmd_open)
    return p


_WINDOW_OPTIONS = ("--frames", "--stats")


def _window_argv(argv: list[str]) -> list[str]:
    """Bare `tutor` and `tutor --frames N --stats [SCENE]` mean `tutor open ...`."""
    if not argv:
        return ["open"]
    if argv[0].split("=", 1)[0] in _WINDOW_OPTIONS:
        return ["open", *argv]
    return argv


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(_window_argv(list(sys.argv[1:] if argv is None else argv)))
    if args.command is None:
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("tutor: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    raise SystemExit(main())
