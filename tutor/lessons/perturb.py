"""Random single-field perturbations of an exercise's target, and how often the hint names the field.

A perturbation moves one editable single value far enough to be seen: a
choice or a switch to another value; a number with bounds to a uniformly drawn
value at least 15% of its range away; a color component by at least 0.15
within 0..1; GL_POSITION's w between 0 and 1 (directional versus positional);
a number with only a lower bound by a factor of 1.6 to 3 (or from 0 to a
small positive value); any other component by 0.5 to 2 times its size.
No GL here but through the renderer.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from ..scene import Scene, get_path, scene_from_dict, scene_to_dict, set_path
from ..scene.numbers import as_float32
from .exercises import Exercise
from .hints import field_info, hint
from .scoring import Painter, score


def _number(v: float, path: str, rng: random.Random) -> float:
    info = field_info(path)
    r = info.range if info is not None else None
    if info is not None and info.kind == "color":
        return _away(v, 0.0, 1.0, 0.15, rng)
    if r is not None and r.lo is not None and r.hi is not None:
        return _away(v, r.lo, r.hi, 0.15 * (r.hi - r.lo), rng)
    if path.endswith("position[3]"):
        return 0.0 if v != 0.0 else 1.0
    if r is not None and r.lo is not None:
        if v == 0.0:
            return rng.uniform(0.05, 0.5)
        k = rng.uniform(1.6, 3.0)
        return v * k if rng.random() < 0.5 else v / k
    size = max(1.0, abs(v))
    return v + rng.choice((-1.0, 1.0)) * rng.uniform(0.5, 2.0) * size


def _away(v: float, lo: float, hi: float, gap: float, rng: random.Random) -> float:
    choices = [(a, b) for a, b in ((lo, v - gap), (v + gap, hi)) if b > a]
    a, b = rng.choices(choices, weights=[b - a for a, b in choices])[0]
    return rng.uniform(a, b)


def perturbed_value(scene: Scene, path: str, rng: random.Random):
    value = get_path(scene, path)
    if isinstance(value, bool):
        return not value
    if isinstance(value, str):
        info = field_info(path)
        return rng.choice([c for c in info.choice_values if c != value])
    x = _number(float(value), path, rng)
    return int(round(x)) if isinstance(value, int) else x


def perturb(scene: Scene, path: str, rng: random.Random, tries: int = 20) -> Scene:
    """``scene`` with ``path`` moved at random (a value the loader accepts)."""
    for _ in range(tries):
        new = set_path(scene, path, as_float32(perturbed_value(scene, path, rng)))
        _, problems = scene_from_dict(scene_to_dict(new))
        if not problems:
            return new
    raise ValueError(f"{path}: no acceptable perturbation found in {tries} tries")


@dataclass(frozen=True)
class Trial:
    exercise: str
    path: str
    value: object
    score: float
    named: str | None  # the field the hint named (None: no hint)

    @property
    def hit(self) -> bool:
        return self.named == self.path


def trials(painter: Painter, exercises: list[Exercise], per_field: int = 2, seed: int = 16) -> list[Trial]:
    """``per_field`` random perturbations of every editable single value of every exercise's target."""
    rng = random.Random(seed)
    out = []
    for ex in exercises:
        fields = ex.scalar_fields()
        for path in fields:
            for _ in range(per_field):
                s = perturb(ex.target, path, rng)
                m = score(painter, s, ex.target)
                h = hint(painter, s, ex.target, fields)
                out.append(Trial(ex.name, path, get_path(s, path), m.score, None if h is None else h.path))
    return out
