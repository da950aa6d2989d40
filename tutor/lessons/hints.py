"""A hint from the equation's term breakdown: which field is most likely wrong, and which way.

1. Both scenes are drawn one term at a time (emission, ambient, diffuse,
   specular: the renderer's term pictures, the terms ``tutor.lighting.shade``
   breaks a color into).  Where the two whole pictures differ, the term whose
   pictures differ most is the term that is wrong.
2. The fields that feed that term are found by trying them: each editable
   field is moved through values across its range (each choice, for a choice),
   and a field feeds the term when its term picture changes.
3. Of those, the field whose best single change brings the student's term
   picture closest to the target's is named; the direction is where that best
   value lies (higher: "too low").  The value itself is never shown.
4. What the student sees is said from the pictures of that term (the highlight
   wider or narrower, the lit area larger or smaller, brighter or darker).

A term picture is clamped to 0..1 like the whole picture, so a difference only
the sum shows (a negative color) is looked for the same way in the whole picture.

Nothing here is a table from fields to messages: a field is named only because
changing it explains the difference.  No GL here but through the renderer.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..i18n import N_
from ..scene import Scene, get_path, set_path
from ..scene.fields import resolve
from ..scene.model import SHAPE_ARG_INFO
from ..scene.numbers import as_float32
from ..scene.numtext import parse_int
from ..steps import finish
from .scoring import Painter, differs, score_size

TERMS = ("emission", "ambient", "diffuse", "specular")
REFINE_ROUNDS = 3
HINT_SIDE = 128  # the term pictures' longer side: a hint draws ~100 pictures per field, the score 2

OBSERVATIONS = {
    ("specular", "wider"): N_("the highlight is wider than the target's"),
    ("specular", "narrower"): N_("the highlight is narrower than the target's"),
    ("specular", "brighter"): N_("the highlight is brighter than the target's"),
    ("specular", "darker"): N_("the highlight is dimmer than the target's"),
    ("diffuse", "wider"): N_("the directly lit area is larger than the target's"),
    ("diffuse", "narrower"): N_("the directly lit area is smaller than the target's"),
    ("diffuse", "brighter"): N_("the directly lit side is brighter than the target's"),
    ("diffuse", "darker"): N_("the directly lit side is darker than the target's"),
    ("ambient", "brighter"): N_("the ambient light on the surface is brighter than the target's"),
    ("ambient", "darker"): N_("the ambient light on the surface is darker than the target's"),
    ("emission", "brighter"): N_("the surface's own glow (emission) is brighter than the target's"),
    ("emission", "darker"): N_("the surface's own glow (emission) is darker than the target's"),
    ("all", "brighter"): N_("the picture is brighter than the target's where they differ"),
    ("all", "darker"): N_("the picture is darker than the target's where they differ"),
}
for _term in ("emission", "ambient", "all"):  # an area of these terms is the object's own outline: never wider or narrower
    OBSERVATIONS[(_term, "wider")] = OBSERVATIONS[(_term, "brighter")]
    OBSERVATIONS[(_term, "narrower")] = OBSERVATIONS[(_term, "darker")]
CHANNELS = (N_("red"), N_("green"), N_("blue"))
MOSTLY_IN = N_("{what}, mostly in {channel}")
DIRECTIONS = {"too low": N_("too low"), "too high": N_("too high"), "wrong": N_("wrong")}
SAYS = N_("{gl} is {direction}: {observation}")
HINT_SAYS = N_("{direction}; {observation}")  # after "hint: FIELD_PATH: " in `tutor exercise check`


@dataclass(frozen=True)
class Hint:
    """The field most likely wrong, the direction to move it, the term that differs and what it looks like."""

    path: str
    direction: str  # "too low" | "too high" | "wrong"
    gl: str  # the GL name of the field (GL_SHININESS)
    term: str  # the term whose pictures differ most
    look: str  # a key of OBSERVATIONS' second place: wider, narrower, brighter, darker
    channel: int | None  # the one color channel the difference is in, if it is mostly one

    @property
    def observation(self) -> str:
        """What differs, in English (translate OBSERVATIONS' text with ``_`` to show it)."""
        text = OBSERVATIONS[(self.term, self.look)]
        return text if self.channel is None else MOSTLY_IN.format(what=text, channel=CHANNELS[self.channel])

    def line(self, tr=None) -> str:
        """The line ``tutor exercise check`` prints: ``hint: FIELD_PATH: what is wrong``; with ``tr``
        (``_``) what is wrong is in the current language, and ``hint: FIELD_PATH:`` stays as it is (scripts
        read it): ``hint: objects[0].material.shininess: 太低；高光比目标的宽``."""
        if tr is None:
            return f"hint: {self.path}: {self.direction}; {self.observation}"
        what = tr(OBSERVATIONS[(self.term, self.look)])
        if self.channel is not None:
            what = tr(MOSTLY_IN).format(what=what, channel=tr(CHANNELS[self.channel]))
        return f"hint: {self.path}: " + tr(HINT_SAYS).format(direction=tr(DIRECTIONS[self.direction]), observation=what)

    def sentence(self, tr=lambda s: s) -> str:
        """"GL_SHININESS is too low: the highlight is wider than the target's", through ``tr`` (``_``)."""
        what = tr(OBSERVATIONS[(self.term, self.look)])
        if self.channel is not None:
            what = tr(MOSTLY_IN).format(what=what, channel=tr(CHANNELS[self.channel]))
        return tr(SAYS).format(gl=self.gl, direction=tr(DIRECTIONS[self.direction]), observation=what)


def field_info(path: str):
    try:
        return resolve(Scene, path, SHAPE_ARG_INFO)[2]
    except KeyError:
        return None


def gl_name(path: str) -> str:
    """How GL names the field at ``path`` (``GL_SHININESS``; ``GL_POSITION w`` for a component that has a name)."""
    info = field_info(path)
    if info is None:
        return path
    name = info.gl
    if info.kind in ("color", "vec3", "vec4") and path.endswith("]"):
        i = parse_int(path.rsplit("[", 1)[1][:-1])
        comp = ("r", "g", "b", "a") if info.kind == "color" else ("x", "y", "z", "w")
        name += f" {comp[i]}"
    return name


def trial_values(scene: Scene, path: str) -> list:
    """The values a field is tried at: every other choice; numbers across their range and near the current value."""
    value = get_path(scene, path)
    info = field_info(path)
    if isinstance(value, bool):
        return [not value]
    if isinstance(value, str):
        return [c for c in (info.choice_values if info else ()) if c != value]
    v = float(value)
    kind = info.kind if info is not None else "number"
    rng = info.range if info is not None else None
    if kind == "color":
        pts = list(np.linspace(0.0, 1.0, 11)) + [v - 0.03, v + 0.03, v * 1.5]
    elif rng is not None and rng.lo is not None and rng.hi is not None:
        span = rng.hi - rng.lo
        pts = list(np.linspace(rng.lo, rng.hi, 21)) + list(rng.also) + [v - 0.02 * span, v + 0.02 * span]
    elif rng is not None and rng.lo is not None:
        pts = [v * k for k in (0.0, 0.3, 0.6, 0.85, 1.2, 1.6, 2.5, 4.0)] + [0.02, 0.1, 0.3, 1.0]
    elif path.endswith("position[3]"):
        pts = [0.0, 0.5, 1.0, 2.0]
    else:
        step = max(1.0, abs(v))
        pts = [v + d * step for d in (-3.0, -1.5, -0.7, -0.3, -0.1, 0.1, 0.3, 0.7, 1.5, 3.0)]
    out = []
    for x in pts:
        x = float(x)
        if rng is not None and not rng.contains(x):
            continue
        if isinstance(value, int):
            x = int(round(x))
        if x != value and x not in out:
            out.append(x)
    return out


class TermPictures:
    """The term pictures of scenes at one size, as float arrays (0..1)."""

    def __init__(self, painter: Painter, size: tuple[int, int], terms: tuple[str, ...] = TERMS) -> None:
        self.painter, self.size, self.terms = painter, size, terms

    def of(self, scene: Scene) -> np.ndarray:
        """(len(terms), H, W, 3): emission, ambient, diffuse, specular (or the whole picture)."""
        return np.stack([self.painter.picture(scene, self.size, t) for t in self.terms]).astype(np.float32) / 255.0


def _dominant_term(student_terms: np.ndarray, target_terms: np.ndarray, where: np.ndarray) -> int:
    diff = ((student_terms - target_terms) ** 2)[:, where].sum(axis=(1, 2))
    return int(np.argmax(diff))


def _best_change(scene: Scene, path: str, pics: TermPictures, target_terms: np.ndarray, now: np.ndarray,
                 k: int, where: np.ndarray):
    """How far the best single change of ``path`` brings term ``k`` (and the whole breakdown) to the target:
    its trial values, then (for a number) bisection toward the best one's neighbours.  A generator: it
    yields after each value tried (one set of term pictures) and returns the :class:`Trial`."""
    trial = Trial(now, target_terms, k, where)
    value = get_path(scene, path)
    for x in trial_values(scene, path):
        if trial.evaluate(pics, scene, path, x):
            yield
    if isinstance(value, bool) or isinstance(value, str) or trial.best is None:
        return trial
    for _ in range(REFINE_ROUNDS):
        pts = sorted({float(value), *trial.tried})
        i = pts.index(float(trial.best))
        for j in (i - 1, i + 1):
            if 0 <= j < len(pts):
                x = (pts[i] + pts[j]) / 2.0
                if trial.evaluate(pics, scene, path, int(round(x)) if isinstance(value, int) else x):
                    yield
    return trial


class Trial:
    """The changes tried of one field: the best one's gains, and whether the field feeds the term."""

    def __init__(self, now: np.ndarray, goal: np.ndarray, k: int, where: np.ndarray) -> None:
        self.now, self.goal, self.k, self.where = now, goal, k, where
        self.base_k = float(((now[k] - goal[k]) ** 2).sum())
        self.base_all = float(((now - goal) ** 2).sum())
        self.want = (goal[k] - now[k])[where].ravel()
        self.gain = (-np.inf, -np.inf)
        self.best = None
        self.feeds = False
        self.toward = -np.inf  # the best cosine between a change and the difference, where they differ
        self.tried: set[float] = set()

    def evaluate(self, pics: TermPictures, scene: Scene, path: str, x) -> bool:
        """Try ``path`` = ``x``; whether pictures were drawn for it (not for a value tried before)."""
        if not isinstance(x, (bool, str)):
            if x in self.tried:
                return False
            self.tried.add(float(x))
        try:
            terms = pics.of(set_path(scene, path, as_float32(x)))
        except Exception:  # a value the renderer refuses is no candidate
            return True
        k = self.k
        moved = (terms[k] - self.now[k])[self.where].ravel()
        self.feeds = self.feeds or bool(np.any(terms[k] != self.now[k]))
        norm = float(np.linalg.norm(moved)) * float(np.linalg.norm(self.want))
        if norm > 0.0:
            self.toward = max(self.toward, float(moved @ self.want) / norm)
        gain = (self.base_k - float(((terms[k] - self.goal[k]) ** 2).sum()),
                self.base_all - float(((terms - self.goal) ** 2).sum()))
        if gain > self.gain:
            self.gain, self.best = gain, x
        return True


def _look(term: str, student: np.ndarray, target: np.ndarray, where: np.ndarray) -> tuple[str, int | None]:
    """What the difference of one term looks like: (wider | narrower | brighter | darker, channel or None)."""
    s, t = student.max(axis=2), target.max(axis=2)
    peak = max(float(s.max()), float(t.max()), 1e-6)
    area_s, area_t = int((s > 0.25 * peak).sum()), int((t > 0.25 * peak).sum())
    if term in ("specular", "diffuse") and abs(area_s - area_t) > 0.15 * max(area_s, area_t, 1):
        return ("wider" if area_s > area_t else "narrower"), None
    d = (student - target)[where].mean(axis=0) if where.any() else np.zeros(3)
    look = "brighter" if float(d.sum()) > 0 else "darker"
    mag = np.abs(d)
    order = np.argsort(mag)[::-1]
    channel = int(order[0]) if mag[order[0]] > 2.0 * mag[order[1]] else None
    return look, channel


def hint(painter: Painter, student: Scene, target: Scene, fields: tuple[str, ...]) -> Hint | None:
    """The hint for ``student`` against ``target`` among the editable single-value ``fields``
    (None when the pictures already match, or no field's change brings them closer)."""
    return finish(hint_steps(painter, student, target, fields))


def hint_steps(painter: Painter, student: Scene, target: Scene, fields: tuple[str, ...]):
    """:func:`hint` in steps, for a window that must not freeze while it looks: a generator that
    yields ``(fields tried, fields to try)`` after each set of term pictures it draws (a few ms to a
    few tens) and returns the hint.  Run to its end, it gives exactly what :func:`hint` gives."""
    size = score_size(target, HINT_SIDE)
    where = differs(painter.picture(student, size), painter.picture(target, size))
    if not where.any():
        return None
    # Each term's picture is clamped to 0..1: a change only their sum shows (a negative color, a term
    # above 1) is looked for in the whole picture.
    found = yield from _culprit(TermPictures(painter, size), student, target, fields, where)
    if found is None:
        found = yield from _culprit(TermPictures(painter, size, ("all",)), student, target, fields, where)
    if found is None:
        return None
    path, best, term, look, channel = found
    value = get_path(student, path)
    if isinstance(value, (bool, str)):
        direction = "wrong"
    else:
        direction = "too low" if best > value else "too high"
    return Hint(path, direction, gl_name(path), term, look, channel)


def _culprit(pics: TermPictures, student: Scene, target: Scene, fields: tuple[str, ...], where: np.ndarray):
    """(field, its best value, the term, its look, its channel) among ``fields``, or None if no change
    helps; a generator yielding ``(fields tried, len(fields))`` after each set of pictures."""
    now, goal = pics.of(student), pics.of(target)
    k = _dominant_term(now, goal, where)
    tried = {}
    for i, p in enumerate(fields):
        steps = _best_change(student, p, pics, goal, now, k, where)
        while True:
            try:
                next(steps)
            except StopIteration as done:
                tried[p] = done.value
                break
            yield i, len(fields)
    helping = [p for p, t in tried.items() if t.feeds and t.best is not None and t.gain[0] > 0.0]
    if helping:
        path = max(helping, key=lambda p: tried[p].gain)
    else:  # no single change helps (fields that act together): the change that moves most toward the target
        moving = [p for p, t in tried.items() if t.best is not None and t.toward > 0.0]
        if not moving:
            return None
        path = max(moving, key=lambda p: tried[p].toward)
    look, channel = _look(pics.terms[k], now[k], goal[k], where)
    return path, tried[path].best, pics.terms[k], look, channel
