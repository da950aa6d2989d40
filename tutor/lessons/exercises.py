"""Exercises: match a target picture by editing a few fields of a starting scene.

An exercise is one file, ``presets/exercises/NAME.toml``: the starting scene
(an ordinary scene file) plus an ``[exercise]`` table::

    [exercise]
    title = "A smaller highlight"
    lesson = 8                 # the lesson (tutor.lessons.catalog) it belongs to
    target = "NAME.target.toml"  # the scene the student must match, beside this file
    editable = ["objects[0].material.shininess"]   # field paths the student may change
    pass = 0.99                # the score needed (tutor.lessons.scoring)
    task = "Make the highlight as small and sharp as the target's."

An editable path covers the single values under it (``lights[0].diffuse``
covers its red, green and blue; a color's alpha is never seen, so never
editable); the window refuses an edit that changes any other value.
No GL here.
"""

from __future__ import annotations

import dataclasses
import functools
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..scene import Scene, SceneError, get_path, load_scene, presets, scene_from_dict, set_path
from ..scene.fields import described, resolve
from ..scene.io import Problem
from ..scene.model import SHAPE_ARG_INFO

EXERCISE_KEYS = ("title", "lesson", "target", "editable", "pass", "task")
TARGET_SUFFIX = ".target.toml"
MAX_EXERCISE_BYTES = 1 << 20


@dataclass(frozen=True)
class Exercise:
    """One exercise: its start scene, its hidden target, what may be edited and the score to pass."""

    name: str
    title: str
    lesson: int
    task: str
    start: Scene
    target: Scene
    editable: tuple[str, ...]
    pass_score: float
    path: Path

    def locked(self, path: str, old: Any, new: Any) -> list[str]:
        """The single values an edit of ``path`` from ``old`` to ``new`` changes that are not editable
        (a color's alpha never is: it is never seen); [] when the edit is allowed."""
        allowed = set(self.scalar_fields())
        return [p for p in changed_values(path, old, new) if p not in allowed]

    def scalar_fields(self) -> tuple[str, ...]:
        """The editable fields as single values (each component of a vector), in file order."""
        out: list[str] = []
        for e in self.editable:
            out += scalar_paths(self.start, e)
        return tuple(dict.fromkeys(out))

    def with_editable_from(self, scene: Scene) -> Scene:
        """The start scene with every editable field taken from ``scene`` (the locked ones kept)."""
        out = self.start
        for p in self.scalar_fields():
            out = set_path(out, p, get_path(scene, p))
        return out


def changed_values(path: str, old: Any, new: Any) -> list[str]:
    """The paths of the single values that differ between ``old`` and ``new`` (the value at ``path``)."""
    if dataclasses.is_dataclass(old) and type(old) is type(new):
        return [p for f in dataclasses.fields(old)
                for p in changed_values(f"{path}.{f.name}" if path else f.name, getattr(old, f.name), getattr(new, f.name))]
    if isinstance(old, tuple) and isinstance(new, tuple) and len(old) == len(new):
        return [p for i, (a, b) in enumerate(zip(old, new)) for p in changed_values(f"{path}[{i}]", a, b)]
    return [path] if old != new or type(old) is not type(new) else []


_COLOR_ALPHA = re.compile(r"\[3\]$")


def scalar_paths(scene: Scene, path: str) -> list[str]:
    """``path`` expanded to the single values under it; a color's alpha is left out (it is never seen)."""
    value = get_path(scene, path)
    if dataclasses.is_dataclass(value):
        return [q for f in described(type(value)) for q in scalar_paths(scene, f"{path}.{f.name}")]
    if isinstance(value, tuple):
        kind = _kind(path)
        out = [f"{path}[{i}]" for i in range(len(value))]
        return [p for p in out if not (kind == "color" and _COLOR_ALPHA.search(p))]
    return [path]


def _kind(path: str) -> str:
    try:
        _, _, info, _ = resolve(Scene, path, SHAPE_ARG_INFO)
    except KeyError:
        return ""
    return info.kind if info is not None else ""


def exercises_dir() -> Path:
    return presets.presets_dir() / "exercises"


def exercise_names() -> list[str]:
    """The shipped exercises, in lesson order, then by name."""
    names = [p.name[: -len(".toml")] for p in exercises_dir().glob("*.toml") if not p.name.endswith(TARGET_SUFFIX)]
    return sorted(names, key=lambda n: (load_exercise(n).lesson, n))


def exercise_path(name: str) -> Path:
    """The file of the exercise ``name`` (a shipped name, or a path to an exercise file)."""
    p = Path(name)
    if p.suffix == ".toml" and p.is_file():
        return p
    return exercises_dir() / f"{name}.toml"


@functools.lru_cache(maxsize=64)
def load_exercise(name: str) -> Exercise:
    """The exercise ``name``; :class:`SceneError` naming the file and field for anything wrong."""
    path = exercise_path(name)
    source = str(path)
    try:
        data = path.read_bytes()[: MAX_EXERCISE_BYTES + 1]
        doc = tomllib.loads(data.decode("utf-8"))
    except FileNotFoundError:
        known = ", ".join(sorted(p.stem for p in exercises_dir().glob("*.toml") if not p.name.endswith(TARGET_SUFFIX)))
        raise SceneError(name, [Problem("", f"no such exercise (exercises: {known})")]) from None
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
        raise SceneError(source, [Problem("", f"cannot be read: {e}")]) from None
    table = doc.pop("exercise", None)
    if not isinstance(table, dict):
        raise SceneError(source, [Problem("exercise", "missing: an exercise file has an [exercise] table")])
    start, problems = scene_from_dict(doc)
    if problems:
        raise SceneError(source, problems)
    return _build(path, table, start)


def _build(path: Path, t: dict[str, Any], start: Scene) -> Exercise:
    source = str(path)
    bad = [Problem(f"exercise.{k}", f"unknown key (allowed: {', '.join(EXERCISE_KEYS)})") for k in t if k not in EXERCISE_KEYS]
    for key, kind in (("target", str), ("editable", list), ("pass", float), ("lesson", int)):
        if not isinstance(t.get(key), kind) or isinstance(t.get(key), bool):
            bad.append(Problem(f"exercise.{key}", f"{t.get(key)!r} is not a {kind.__name__}"))
    if bad:
        raise SceneError(source, bad)
    if not 0.0 < t["pass"] <= 1.0:
        raise SceneError(source, [Problem("exercise.pass", f"{t['pass']} is outside 0..1 (exclusive of 0)")])
    target_file = path.parent / t["target"]
    try:
        target = load_scene(str(target_file))
    except SceneError as e:
        raise SceneError(source, [Problem("exercise.target", f"{target_file.name}: {p}") for p in e.problems]) from None
    for i, e in enumerate(t["editable"]):
        try:
            if not isinstance(e, str):
                raise KeyError(e)
            get_path(start, e)
            get_path(target, e)
        except (KeyError, IndexError, TypeError):
            raise SceneError(source, [Problem(f"exercise.editable[{i}]", f"{e!r} names no field of the scene")]) from None
    ex = Exercise(name=path.name[: -len(".toml")], title=str(t.get("title", "")), lesson=t["lesson"],
                  task=str(t.get("task", "")), start=start, target=target, editable=tuple(t["editable"]),
                  pass_score=float(t["pass"]), path=path)
    same_words = dataclasses.replace(ex.with_editable_from(target), title=target.title, notes=target.notes)
    if same_words != target:
        raise SceneError(source, [Problem("exercise.target", "differs from the start in a field that is not editable")])
    return ex
