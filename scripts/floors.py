"""The dependency floors as a pip constraints file: every ``NAME>=X`` of pyproject.toml as ``NAME==X``.

    python scripts/floors.py           write scripts/floors.txt
    python scripts/floors.py --check   exit 1 if scripts/floors.txt is not what pyproject.toml says

CI's floor job (.ci/run) installs the tutor and its test extra with ``-c scripts/floors.txt``:
exactly the oldest versions pyproject.toml claims, so a false floor fails there.
"""

from __future__ import annotations

import re
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "scripts" / "floors.txt"
_REQ = re.compile(r"^\s*([A-Za-z0-9][A-Za-z0-9._-]*)\s*>=\s*([0-9][0-9A-Za-z.]*)\s*$")


def floors() -> list[tuple[str, str]]:
    """(name, floor) of every dependency and test dependency, in pyproject.toml's order."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    out = []
    for req in project["dependencies"] + project["optional-dependencies"]["test"]:
        m = _REQ.match(req)
        if m is None:
            raise SystemExit(f"pyproject.toml: {req!r} is not NAME>=VERSION")
        out.append((m[1], m[2]))
    return out


def text() -> str:
    lines = ["# The floors of pyproject.toml, pinned: made by scripts/floors.py (do not edit by hand)."]
    return "\n".join(lines + [f"{name}=={version}" for name, version in floors()]) + "\n"


def main(argv: list[str]) -> int:
    if argv == ["--check"]:
        if not OUT.is_file() or OUT.read_text(encoding="utf-8") != text():
            print(f"{OUT.relative_to(ROOT)} is not pyproject.toml's floors: run python scripts/floors.py", file=sys.stderr)
            return 1
        return 0
    OUT.write_text(text(), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
