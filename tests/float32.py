"""Values as GL holds them, for tests: the loader makes every float field a float32.

``f32(0.1)`` is the float32 nearest 0.1 (0.10000000149011612), computed here
with numpy, independently of the loader's own conversion; ``as_float32``
converts a whole value (a number, a tuple, a scene) the same way.
"""

from __future__ import annotations

import dataclasses

import numpy as np


def f32(x: float) -> float:
    return float(np.float32(x))


def f32s(*xs: float) -> tuple[float, ...]:
    return tuple(f32(x) for x in xs)


def as_float32(value):
    """``value`` with every float in it (through tuples and frozen dataclasses) made a float32."""
    if isinstance(value, bool) or isinstance(value, (int, str)) or value is None:
        return value
    if isinstance(value, float):
        return f32(value)
    if isinstance(value, tuple):
        return tuple(as_float32(v) for v in value)
    if dataclasses.is_dataclass(value):
        return type(value)(**{f.name: as_float32(getattr(value, f.name)) for f in dataclasses.fields(value)})
    raise TypeError(f"no float32 form for {type(value).__name__}")
