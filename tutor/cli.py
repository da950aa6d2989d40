"""The `tutor` command line.

Every failure a user can cause (a bad file, a bad argument) ends in one clear
line on stderr and exit status 1, never a traceback.
"""

from __future__ import annotations

import argparse
import sys


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # argparse exits 2 by default
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(1)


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


def _cmd_bench(args: argparse.Namespace) -> int:
    if args.what == "lighting":
        from .bench import lighting

        return lighting.main(args.rest)
    if args.what == "geometry":
        from .bench import geometry

        return geometry.main(args.rest) or 0
    print(f"tutor bench: unknown benchmark {args.what!r}", file=sys.stderr)
    return 1


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="tutor", description="The OpenGL lighting tutor.")
    sub = p.add_subparsers(dest="command", parser_class=_Parser)

    c = sub.add_parser("check", help="validate scene files (or preset names); one line per problem")
    c.add_argument("files", nargs="+", metavar="FILE")
    c.set_defaults(func=_cmd_check)

    c = sub.add_parser("presets", help="list the shipped scenes and materials")
    c.set_defaults(func=_cmd_presets)

    c = sub.add_parser("bench", help="benchmarks that print figures (lighting, geometry)")
    c.add_argument("what", choices=["lighting", "geometry"])
    c.add_argument("rest", nargs=argparse.REMAINDER)
    c.set_defaults(func=_cmd_bench)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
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
