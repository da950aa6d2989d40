"""A rubric: named criteria of known kinds with their parameters and weights, read from TOML.

``presets/rubrics/NAME.toml`` (or a path to such a file)::

    [rubric]
    title = "..."
    pass = 1.0                 # the weighted share of criteria a program needs
    up = [0.0, 1.0, 0.0]       # the world's up
    [rubric.kinds]             # which scene shapes count as what (criteria name kinds, never shapes)
    box = ["cube", "triangles"]
    [[criteria]]
    name = "table"             # what the output and the CSV call it
    kind = "table"             # one of CRITERION_KINDS
    weight = 2.0
    ...                        # the kind's parameters (PARAMETERS[kind]; each has a default)

Anything else is refused with the file, the field and what is allowed.  No GL here.
"""

from __future__ import annotations

import functools
import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..scene import SceneError, presets
from ..scene.io import Problem

MAX_RUBRIC_BYTES = 1 << 20
MAX_CRITERIA = 100

#: Each criterion kind's parameters and their defaults (a list default: a list of kind names).
PARAMETERS: dict[str, dict[str, Any]] = {
    "table": {"top": ["box"], "legs": ["box", "cylinder"], "min_legs": 3, "flat": 0.5, "tall": 1.5, "tolerance": 0.03},
    "present": {"shapes": []},
    "on-table": {"shapes": [], "tolerance": 0.02},
    "fits-table": {"shapes": [], "min": 0.05, "max": 0.75, "together": 1.0},
    "lighting": {"min_lights": 1},
    "materials": {"shapes": [], "min_looks": 1},
    "in-view": {"shapes": [], "margin": 0.0},
    "visible": {"shapes": [], "min_share": 0.5},
    "exposure": {"min_mean": 0.15, "max_mean": 0.85, "max_clipped": 0.2},
}
CRITERION_KINDS = tuple(PARAMETERS)
CRITERION_KEYS = ("name", "kind", "weight")
RUBRIC_KEYS = ("title", "pass", "up", "kinds")


@dataclass(frozen=True)
class Criterion:
    name: str
    kind: str
    weight: float
    params: tuple[tuple[str, Any], ...]

    def param(self, key: str):
        return dict(self.params)[key]


@dataclass(frozen=True)
class Rubric:
    name: str
    title: str
    pass_score: float
    up: tuple[float, float, float]
    kinds: tuple[tuple[str, tuple[str, ...]], ...]   # kind name -> scene shapes
    criteria: tuple[Criterion, ...]
    path: Path

    def shapes(self, kind_names) -> frozenset[str]:
        """The scene shapes of the kinds named (a name that is no kind is a shape itself)."""
        table = dict(self.kinds)
        return frozenset(s for k in kind_names for s in table.get(k, (k,)))


def rubrics_dir() -> Path:
    return presets.presets_dir() / "rubrics"


def rubric_names() -> list[str]:
    return sorted(p.stem for p in rubrics_dir().glob("*.toml"))


def rubric_path(name: str) -> Path | None:
    """The rubric file of ``name`` (a shipped name, or a path to a file with a [rubric] table); None if none."""
    p = Path(name)
    if p.suffix == ".toml" and p.is_file():
        try:
            with open(p, "rb") as f:
                head = f.read(MAX_RUBRIC_BYTES + 1)
        except OSError:
            return None
        return p if b"[rubric]" in head else None
    shipped = rubrics_dir() / f"{name}.toml"
    return shipped if shipped.is_file() else None


@functools.lru_cache(maxsize=16)
def load_rubric(path: Path) -> Rubric:
    """The rubric in ``path``; :class:`SceneError` naming the file and the field for anything wrong."""
    source = str(path)
    try:
        data = path.read_bytes()
        if len(data) > MAX_RUBRIC_BYTES:
            raise SceneError(source, [Problem("", f"file is more than {MAX_RUBRIC_BYTES} bytes")])
        doc = tomllib.loads(data.decode("utf-8-sig"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
        raise SceneError(source, [Problem("", f"cannot be read: {e}")]) from None
    problems: list[Problem] = []
    head = doc.get("rubric")
    if not isinstance(head, dict):
        raise SceneError(source, [Problem("rubric", "missing: a rubric file has a [rubric] table")])
    problems += [Problem(f"rubric.{k}", f"unknown key (allowed: {', '.join(RUBRIC_KEYS)})") for k in head
                 if k not in RUBRIC_KEYS]
    problems += [Problem(k, "unknown table (allowed: rubric, criteria)") for k in doc if k not in ("rubric", "criteria")]
    pass_score = _number(head, "pass", 1.0, "rubric.pass", problems, 0.0, 1.0)
    up = _up(head.get("up", [0.0, 1.0, 0.0]), problems)
    kinds = _kinds(head.get("kinds", {}), problems)
    table = doc.get("criteria", [])
    if not isinstance(table, list) or not table or len(table) > MAX_CRITERIA:
        problems.append(Problem("criteria", f"give 1..{MAX_CRITERIA} [[criteria]] tables"))
        table = []
    criteria = [_criterion(i, c, problems) for i, c in enumerate(table)]
    names = [c.name for c in criteria if c is not None]
    problems += [Problem("criteria", f"the name {n!r} is given twice") for n in sorted(set(names)) if names.count(n) > 1]
    if problems:
        raise SceneError(source, problems)
    return Rubric(name=path.stem, title=str(head.get("title", "")), pass_score=pass_score, up=up, kinds=kinds,
                  criteria=tuple(criteria), path=path)


def _number(t: dict, key: str, default, where: str, problems: list, lo: float, hi: float):
    value = t.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        problems.append(Problem(where, f"{value!r} is not a number"))
        return default
    if not lo <= value <= hi:
        problems.append(Problem(where, f"{value} is outside {lo:g}..{hi:g}"))
        return default
    return value


def _up(value, problems: list) -> tuple[float, float, float]:
    ok = isinstance(value, list) and len(value) == 3 and all(
        isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in value)
    if not ok or math.hypot(*value) == 0.0:
        problems.append(Problem("rubric.up", f"{value!r} is not a direction [x, y, z]"))
        return (0.0, 1.0, 0.0)
    return tuple(float(x) for x in value)


def _names(value, where: str, problems: list) -> tuple[str, ...]:
    if not isinstance(value, list) or not all(isinstance(x, str) for x in value):
        problems.append(Problem(where, f"{value!r} is not a list of names"))
        return ()
    return tuple(value)


def _kinds(value, problems: list) -> tuple[tuple[str, tuple[str, ...]], ...]:
    if not isinstance(value, dict):
        problems.append(Problem("rubric.kinds", "is not a table of kind = [shapes]"))
        return ()
    return tuple((k, _names(v, f"rubric.kinds.{k}", problems)) for k, v in sorted(value.items()))


def _criterion(i: int, c, problems: list) -> Criterion | None:
    where = f"criteria[{i}]"
    if not isinstance(c, dict):
        problems.append(Problem(where, "is not a table"))
        return None
    kind, name = c.get("kind"), c.get("name")
    if kind not in PARAMETERS:
        problems.append(Problem(f"{where}.kind", f"{kind!r} is not a criterion kind (kinds: {', '.join(CRITERION_KINDS)})"))
        return None
    if not isinstance(name, str) or not name or not name.isascii() or any(ch in name for ch in ":;, \t\n"):
        problems.append(Problem(f"{where}.name", f"{name!r} is not a name (ASCII, no spaces, colons or commas)"))
        return None
    weight = _number(c, "weight", 1.0, f"{where}.weight", problems, 0.0, 1000.0)
    defaults = PARAMETERS[kind]
    params = []
    for key, value in c.items():
        if key in CRITERION_KEYS:
            continue
        if key not in defaults:
            allowed = ", ".join(CRITERION_KEYS + tuple(defaults))
            problems.append(Problem(f"{where}.{key}", f"not a parameter of kind {kind!r} (allowed: {allowed})"))
    for key, default in defaults.items():
        if isinstance(default, list):
            params.append((key, _names(c.get(key, default), f"{where}.{key}", problems)))
        elif isinstance(default, int):
            params.append((key, int(_number(c, key, default, f"{where}.{key}", problems, 0, 1000))))
        else:
            params.append((key, float(_number(c, key, default, f"{where}.{key}", problems, 0.0, 1000.0))))
    return Criterion(name=name, kind=kind, weight=float(weight), params=tuple(params))
