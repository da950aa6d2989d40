"""One description of every scene field: what GL calls it, its range, its help, how it drags.

A field of the scene's dataclasses (``tutor.scene.model``) is declared with
:func:`gl_field`, which keeps a :class:`FieldInfo` in the dataclass field's
metadata next to its default.  Everything that needs a fact about a field
reads it here, never restates it:

- the reader and the writer of scene files (``io.py``): which keys a table
  has, each value's kind and its valid range, with the message's range text;
- the window: the editors' widgets, ranges, drag speeds and display formats,
  the hover help and the GL default it shows;
- codegen and the fixed-function reference: the GL enum or call each field
  sets, and the GL enum of each choice.

The GL default of a field is the dataclass default itself (read with
:func:`default_of`); the help never restates it.

This module imports nothing of the tutor (the model imports it).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import re
import struct
import typing
from dataclasses import dataclass
from typing import Any

from .numtext import parse_int

# The kinds of value a field holds, and so which widget, reader and writer it gets
# ("ids": a list of distinct whole numbers within the field's range, such as light ids).
KINDS = ("bool", "int", "number", "color", "vec3", "vec4", "vec6", "planes", "choice", "text", "ids")
VECTOR_SIZES = {"color": (3, 4), "vec3": (3,), "vec4": (4,), "vec6": (6,)}


FLOAT32_MIN_NORMAL = 2.0**-126


def to_float32(x: float) -> float | None:
    """``x`` rounded to the nearest float32 (as a Python float), or None beyond float32's range."""
    try:
        return struct.unpack("<f", struct.pack("<f", x))[0]
    except OverflowError:
        return None


@functools.lru_cache(maxsize=65536)
def shortest_decimal(x: float) -> float:
    """The float with the fewest significant digits that rounds to the same float32 as ``x``.

    Its ``repr`` is what a file and the C export write: ``0.1`` for the float32
    0.100000001490116...  Beyond float32's range, ``x`` itself.
    """
    target = to_float32(x)
    if target is None or target == 0.0 or not math.isfinite(x):
        return x if target is None else target
    # 6 digits are fewer than a normal float32 holds, so at most one 6-digit decimal rounds
    # to it; when one does, "%.6g" (trailing zeros dropped) finds it, and it may be shorter.
    # A subnormal holds fewer digits: try them all.
    for digits in (6, 7, 8) if abs(target) >= FLOAT32_MIN_NORMAL else range(1, 9):
        candidate = float(f"{target:.{digits}g}")  # own text: a float32 printed here
        if to_float32(candidate) == target:
            return candidate
    return float(f"{target:.9g}")  # own text: 9 significant digits always give a float32 back


def N_(message: str) -> str:
    """Marks a help text or label for the window's message catalog (Babel finds ``N_("...")``); the
    window translates it where it shows it (``tutor.i18n``). The scene itself keeps English."""
    return message


def fmt_number(x: float) -> str:
    """A number as a person writes it: 1 not 1.0, 0.25, 1e-05; a float32 as its shortest
    decimal (GL's 0.2 is 0.20000000298... in float32, written 0.2)."""
    x = float(x)
    if x.is_integer() and abs(x) < 1e16:
        return str(int(x))
    if math.isfinite(x) and to_float32(x) == x:
        x = shortest_decimal(x)
    return repr(x)


@dataclass(frozen=True)
class Range:
    """The values GL accepts for a number (anything else is GL_INVALID_VALUE).

    ``lo``/``hi`` bound it (``lo_open``/``hi_open``: the bound itself is out);
    ``also`` lists single values accepted outside the bounds (spot cutoff 180).
    ``text`` is how messages name the range; by default it is made from the
    bounds (``0..128``, ``>= 0``, ``> 0``).
    """

    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    hi_open: bool = False
    also: tuple[float, ...] = ()
    text: str = ""

    def describe(self) -> str:
        if self.text:
            return self.text
        if self.lo is not None and self.hi is not None:
            return f"{fmt_number(self.lo)}..{fmt_number(self.hi)}"
        if self.lo is not None:
            return f"{'> ' if self.lo_open else '>= '}{fmt_number(self.lo)}"
        if self.hi is not None:
            return f"{'< ' if self.hi_open else '<= '}{fmt_number(self.hi)}"
        return N_("any number")

    def contains(self, x: float) -> bool:
        if x in self.also:
            return True
        if self.lo is not None and (x <= self.lo if self.lo_open else x < self.lo):
            return False
        if self.hi is not None and (x >= self.hi if self.hi_open else x > self.hi):
            return False
        return True

    def problem(self, x: float, shown: str | None = None) -> str | None:
        """The message for a value outside the range (None when inside); ``shown`` is how
        the message writes the value (default: :func:`fmt_number`)."""
        if self.contains(x):
            return None
        text = self.describe()
        verb = "must be" if text[0] in "<>" else "is outside"
        return f"{fmt_number(x) if shown is None else shown} {verb} {text}"

    def step_drag(self, value: float, delta: float) -> float:
        """``value`` moved by ``delta`` in a drag, held to the range.

        A closed bound stops the drag on it; an open bound stops it at the last
        value inside (``value`` itself).  A single value above ``hi`` (``also``:
        spot cutoff's 180) is one step past ``hi``: a drag up from ``hi`` lands on
        it, a drag up from below ``hi`` stops on ``hi`` first, and any drag down
        from it lands on ``hi``.
        """
        above = [a for a in self.also if self.hi is not None and a > self.hi]
        if value in above:
            return value if delta >= 0 else float(self.hi)
        new = value + delta
        if self.hi is not None and (new >= self.hi if self.hi_open else new > self.hi):
            if above and value == self.hi:
                return float(min(above))
            return value if self.hi_open else float(self.hi)
        if self.lo is not None and (new <= self.lo if self.lo_open else new < self.lo):
            return value if self.lo_open else float(self.lo)
        return new

    def soft_bounds(self) -> tuple[float, float]:
        """The bounds a drag keeps to, (0, 0) for none (imgui's convention)."""
        if self.lo is None or self.hi is None or self.also or self.lo_open or self.hi_open:
            return 0.0, 0.0
        return float(self.lo), float(self.hi)


@dataclass(frozen=True)
class Drag:
    """How a press-and-drag moves one number: ``speed`` per pixel, held to ``range``
    (see :meth:`Range.step_drag`), landing only on ``steps`` where given (GL_POSITION's
    w: 0 or 1), on whole numbers for an ``integer``.

    A drag keeps an unrounded value from frame to frame: :meth:`moved` adds one
    frame's movement to it, :meth:`value` is what the field is set to.  Typing a
    value bypasses the drag (the reader's validation decides).
    """

    speed: float
    range: Range | None = None
    steps: tuple[float, ...] = ()
    integer: bool = False

    def moved(self, raw: float, pixels: float) -> float:
        """The unrounded value after a drag of ``pixels`` (positive: up or right)."""
        delta = pixels * self.speed
        if self.steps:
            return min(max(raw + delta, min(self.steps)), max(self.steps))
        return self.range.step_drag(raw, delta) if self.range is not None else raw + delta

    def value(self, raw: float) -> float:
        """The value the field takes for the unrounded ``raw``: the nearest step, or ``raw``."""
        if self.steps:
            return float(min(self.steps, key=lambda s: (abs(s - raw), s)))
        return float(round(raw)) if self.integer else float(raw)


# A drag across steps (GL_POSITION's w) moves this much per pixel: 12 pixels flip 0 to 1.
STEP_SPEED = 1.0 / 24.0

NON_NEGATIVE = Range(lo=0.0)
POSITIVE = Range(lo=0.0, lo_open=True)


@dataclass(frozen=True)
class FieldInfo:
    """Everything the tutor says about one scene field, in one place.

    ``gl``: the GL enum the field sets (``GL_SPOT_CUTOFF``), or the call for
    fields that are a call's argument (``gluLookAt eye``); ``call``: the GL
    function codegen and the fixed-function reference use to set it
    (``glLightf``, ``glEnable``...; empty where the caller builds it).
    ``help``: what it means, in the lecture's words.  ``choices``: for a
    choice, each file value with its GL enum.  ``per_light_default``: the GL
    default differs between GL_LIGHT0 and the other lights (see
    ``model.default_light_color``).  ``component_help``: help for one
    component (GL_POSITION's w).  ``component_steps``: the values a drag of one
    component lands on (GL_POSITION's w: 0 or 1; typing takes any value).
    ``modelview``: GL transforms the value by the modelview matrix current at
    the call (a light's position and spot direction).  ``start``: the value the window gives the field of a newly added
    one, where that is not the GL default (a new GL_LIGHT1..7's white diffuse and
    specular, so that it lights something); None: the GL default.
    """

    kind: str
    gl: str
    help: str
    label: str = ""
    call: str = ""
    range: Range | None = None
    choices: tuple[tuple[str, str], ...] = ()
    speed: float = 0.02
    fmt: str = "%.3f"
    per_light_default: bool = False
    default_note: str = ""
    no_default: str = ""
    component_help: tuple[tuple[int, str, str], ...] = ()
    component_steps: tuple[tuple[int, tuple[float, ...]], ...] = ()
    modelview: bool = False
    start: Any = None

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"unknown field kind {self.kind!r}")

    @property
    def choice_values(self) -> tuple[str, ...]:
        return tuple(v for v, _ in self.choices)

    def drag(self, component: int | None = None) -> Drag:
        """How a drag moves this field (or its ``component``): its speed, range and steps."""
        for index, steps in self.component_steps:
            if index == component:
                return Drag(STEP_SPEED, steps=steps)
        return Drag(self.speed, self.range, integer=self.kind == "int")

    def gl_choice(self, value: str) -> str:
        """The GL enum of a choice's value (``"back"`` -> ``GL_BACK``)."""
        return dict(self.choices)[value]


def gl_field(default: Any = dataclasses.MISSING, *, default_factory: Any = dataclasses.MISSING, **info: Any) -> Any:
    """A dataclass field with its :class:`FieldInfo` (the keyword arguments) as metadata."""
    meta = {"gl": FieldInfo(**info)}
    if default_factory is not dataclasses.MISSING:
        return dataclasses.field(default_factory=default_factory, metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


@dataclass(frozen=True)
class Described:
    """One described field of a dataclass: its name, its description and its default."""

    name: str
    info: FieldInfo
    default: Any


def described(cls: type) -> tuple[Described, ...]:
    """The described fields of a scene dataclass, in declaration order."""
    return _described(cls)


_CACHE: dict[type, tuple[Described, ...]] = {}


def _described(cls: type) -> tuple[Described, ...]:
    hit = _CACHE.get(cls)
    if hit is None:
        out = []
        for f in dataclasses.fields(cls):
            info = f.metadata.get("gl")
            if info is None:
                continue
            default = f.default if f.default is not dataclasses.MISSING else f.default_factory()  # type: ignore[misc]
            out.append(Described(f.name, info, default))
        hit = _CACHE[cls] = tuple(out)
    return hit


def names(cls: type) -> tuple[str, ...]:
    """The names of the described fields of ``cls``: the keys of its table in a scene file."""
    return tuple(d.name for d in described(cls))


def info(cls: type, name: str) -> FieldInfo:
    """The description of ``cls.name`` (KeyError if it has none)."""
    for d in described(cls):
        if d.name == name:
            return d.info
    raise KeyError(f"{cls.__name__}.{name} has no description")


def starts(cls: type) -> dict[str, Any]:
    """The fields of a newly added ``cls`` that start away from their GL default, with their start."""
    return {d.name: d.info.start for d in described(cls) if d.info.start is not None}


def default_of(cls: type, name: str) -> Any:
    for d in described(cls):
        if d.name == name:
            return d.default
    raise KeyError(f"{cls.__name__}.{name} has no description")


# -- from a field path to its description ------------------------------------------------

_STEP = re.compile(r"([A-Za-z_]\w*)((?:\[\d+\])*)")


def _dataclass_in(hint: Any) -> type | None:
    """The dataclass a type hint names (``Light``, ``tuple[Light, ...]``, ``LookAt | None``)."""
    if dataclasses.is_dataclass(hint) and isinstance(hint, type):
        return hint
    for arg in typing.get_args(hint):
        found = _dataclass_in(arg)
        if found is not None:
            return found
    return None


def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def resolve(root: type, path: str, extra: dict[str, FieldInfo] | None = None) -> tuple[type, str, FieldInfo | None, int | None]:
    """Walk ``path`` (``lights[0].spot_cutoff``, ``objects[2].material.diffuse[1]``,
    ``materials.gold.specular``) from the dataclass ``root``: (the class holding the
    last field, its name, its description or None, the component index or None).
    ``extra`` describes names that are no dataclass field (a GLUT shape's arguments).
    Raises KeyError for a path that names no field."""
    cls: type = root
    parts = path.split(".")
    k = 0
    while k < len(parts):
        m = _STEP.fullmatch(parts[k])
        if m is None:
            raise KeyError(path)
        name, idx = m.group(1), m.group(2)
        if k == len(parts) - 1:
            comp = parse_int(idx.rsplit("[", 1)[1][:-1]) if idx and _is_vector_field(cls, name) else None
            try:
                return cls, name, info(cls, name), comp
            except KeyError:
                return cls, name, (extra or {}).get(name), comp
        hint = _hints(cls).get(name)
        nxt = _dataclass_in(hint)
        if nxt is None:
            raise KeyError(path)
        k += 2 if _is_mapping(hint) else 1  # materials.NAME.field: NAME is a key, not a field
        cls = nxt
    raise KeyError(path)


def _is_mapping(hint: Any) -> bool:
    """``tuple[tuple[str, X], ...]``: the scene's named tables ([materials])."""
    args = typing.get_args(hint)
    if len(args) == 2 and args[1] is Ellipsis:
        inner = typing.get_args(args[0])
        return len(inner) == 2 and inner[0] is str
    return False


def _is_vector_field(cls: type, name: str) -> bool:
    try:
        return info(cls, name).kind in VECTOR_SIZES
    except KeyError:
        return True

