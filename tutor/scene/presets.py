"""Where the shipped presets live: materials.toml and scenes/*.toml.

In an installed tutor they are the package data ``tutor/presets`` (the
repository's top-level ``presets/`` folder, mapped by pyproject.toml); in a
source checkout they are read from ``presets/`` beside the package.
"""

from __future__ import annotations

import functools
import tomllib
from pathlib import Path

from .model import Material


@functools.cache
def presets_dir() -> Path:
    here = Path(__file__).resolve().parent.parent  # tutor/
    for candidate in (here / "presets", here.parent / "presets"):
        if (candidate / "materials.toml").is_file():
            return candidate
    raise FileNotFoundError(f"the tutor's presets are missing (looked in {here / 'presets'} and {here.parent / 'presets'})")


def scene_names() -> list[str]:
    return sorted(p.stem for p in (presets_dir() / "scenes").glob("*.toml"))


@functools.cache
def scene_title(name: str) -> str:
    """The preset's title (its file's ``title``), or "(broken preset: the first problem)"."""
    from .io import SceneError, load_scene  # io imports this module

    try:
        return load_scene(name).title
    except SceneError as e:
        return f"(broken preset: {e.problems[0] if e.problems else e})"


def scene_path(name: str) -> Path | None:
    p = presets_dir() / "scenes" / f"{name}.toml"
    return p if p.is_file() else None


def bench_scene_path(name: str) -> Path:
    """A benchmark's own scene (presets/bench/NAME.toml), not listed among the presets."""
    return presets_dir() / "bench" / f"{name}.toml"


@functools.cache
def _materials() -> dict[str, Material]:
    # Imported here: io imports this module.
    from .io import SceneError, read_material

    path = presets_dir() / "materials.toml"
    doc = tomllib.loads(path.read_text(encoding="utf-8"))
    out, problems = {}, []
    for name, table in doc.items():
        m, bad = read_material(table, name)
        problems += bad
        if m is not None:
            out[name] = m
    if problems:
        raise SceneError(str(path), problems)
    return out


def material_names() -> list[str]:
    return list(_materials())


def material(name: str) -> Material:
    """A preset material by name; KeyError if there is none."""
    return _materials()[name]
