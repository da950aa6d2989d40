"""GL work the app does beside its views, a short step at a time: the speed/accuracy sweep and ``auto``.

GL must stay on the main thread (the window's context is current there), so
nothing here runs in a thread: :class:`AccuracySweep` advances
:func:`tutor.accuracy.sweep.iter_rows` by one row per :meth:`step`, which
the app calls once per frame, and the UI keeps drawing in between;
:func:`auto_steps` is a generator the app runs a slice of each frame.  Both
draw into their own offscreen framebuffer of the context they are given
(the window's; a standalone EGL one when ``ctx`` is None, for the tests).

No imgui here.
"""

from __future__ import annotations

import dataclasses

from ..accuracy.groundtruth import cannot_trace
from ..accuracy.sweep import Bench, iter_rows, make_row
from ..i18n import _
from ..render.headless import Offscreen
from ..scene.model import SHADINGS
from ..accuracy.tessellation import CURVED, choose_setting_steps, measure, shading_of, with_shading
from .state import AccuracyState

LEVELS = (4, 8, 16, 32, 64, 128)
SIZE = (320, 240)
FRAMES = 8


class _SharedBench(Bench):
    """:class:`tutor.accuracy.sweep.Bench` on a context that already exists (the window's)."""

    def __init__(self, size: tuple[int, int], ctx=None) -> None:
        self.size = size
        self.off = Offscreen(*size, ctx=ctx)
        self.ctx = self.off.ctx


def first_curved(scene) -> int | None:
    return next((i for i, o in enumerate(scene.objects) if o.shape in CURVED), None)


def no_curved_message(scene) -> str:
    return _("nothing to tessellate: this scene has no {curved} ({shapes}); the levels would all draw the same "
             "picture.").format(curved=", ".join(CURVED),
                                shapes=", ".join(sorted({o.shape for o in scene.objects})) or _("no objects"))


class AccuracySweep:
    """Flat, Gouraud and per-pixel shading at each level, then the scene's own setting; one row per step.

    The scene is measured whole (what the screen view shows), its curved
    solids tessellated at each level; the level reported is the first curved
    solid's.  Results go to ``state`` (an :class:`AccuracyState`) as they come.
    """

    def __init__(self, scene, state: AccuracyState, ctx=None, size=SIZE, levels=LEVELS, frames: int = FRAMES) -> None:
        self.scene, self.state, self.ctx = scene, state, ctx
        self.size, self.levels, self.frames = tuple(size), tuple(levels), frames
        state.rows, state.current, state.error, state.plotted = [], None, "", {}
        state.scene, state.size, state.frames = scene, self.size, frames
        state.done, state.total, state.what = 0, 3 * len(self.levels) + 1, _("ground truth")
        self.bench = None
        self.rows = None
        state.running = True
        why = cannot_trace(scene)
        if why:
            self._finish(_("cannot measure this scene: {reason}").format(reason=why))
        elif first_curved(scene) is None:
            self._finish(no_curved_message(scene))

    def _finish(self, error: str = "") -> None:
        self.state.error = error
        self.state.running = False
        self.state.what = _("stopped") if error else _("done")
        if self.rows is not None:
            self.rows.close()
            self.rows = None
        if self.bench is not None:
            self.bench.release()
            self.bench = None

    @property
    def running(self) -> bool:
        return self.state.running

    def step(self) -> bool:
        """Measure one more setting; False once there is nothing left (or it failed)."""
        st = self.state
        if not st.running:
            return False
        try:
            if self.bench is None:
                self.bench = _SharedBench(self.size, self.ctx)
                self.rows = iter_rows(self.scene, "app", self.levels, self.frames, self.size, auto=False, bench=self.bench)
            row = next(self.rows, None)
            if row is not None:
                st.rows.append(row)
                st.done = len(st.rows)
                st.what = _("{shading} level {level}").format(shading=_(row['method']), level=row['level'])
                return True
            st.current = self.measure_current()
            st.done = st.total
            self._finish()
            return False
        except Exception as e:  # the ground truth refuses a huge triangle list, GL refuses a scene: say why, stop
            msg = str(e) or type(e).__name__
            self._finish(_("cannot measure this scene: {reason}").format(reason=msg))
            return False

    def measure_current(self) -> dict:
        """The scene as it is set (its method and tessellation), timed and compared like the sweep's rows."""
        from ..accuracy.groundtruth import ground_truth

        s = self.scene
        truth = ground_truth(s, self.size)
        # timed as the sweep times its rows: interleaved with the two other methods at this tessellation
        method = shading_of(s)
        variants = [s if m == method else with_shading(s, m) for m in SHADINGS]
        times = self.bench.time_frames(variants, self.frames)[SHADINGS.index(method)]
        i = first_curved(s)
        obj = s.objects[i]
        level = int(obj.arg(CURVED[obj.shape][0]))
        return make_row("app", method, level, "current", s, times, measure(self.bench.off, truth, s))

    def cancel(self) -> None:
        if self.state.running:
            self._finish(_("stopped"))


@dataclasses.dataclass
class AutoJob:
    """``auto`` under way for one object, a slice of each frame (``App._step_auto``)."""

    steps: object  # the generator of auto_steps
    scene: object  # the scene it measures: any edit makes it moot
    index: int


def auto_steps(scene, index: int, ctx=None):
    """``auto`` for ``scene.objects[index]`` drawn on ``ctx``: the coarsest model that is good enough.

    :func:`tutor.accuracy.tessellation.choose_setting_steps`: Gouraud's and
    per-pixel shading's fewest slices (each :func:`choose_tessellation`),
    timed, the faster of those that meet the threshold.  A generator that
    yields its :class:`tutor.accuracy.tessellation.Step` after each unit of
    work (the app runs a slice of it each frame) and returns (new object,
    new state, explanation); the state differs from the scene's only when the
    shading changes (per-pixel shading is scene-wide, and the explanation
    says so).  Its offscreen framebuffer is released when it ends or is closed.
    """
    obj = scene.objects[index]
    off = Offscreen(*scene.size, ctx=ctx)
    try:
        method, args, text, _measured = yield from choose_setting_steps(scene, index, offscreen=off)
    finally:
        off.release()
    state = with_shading(scene, method).state
    if state != scene.state and len(scene.objects) > 1:
        text += " " + (_("The shading is the whole scene's: the other objects are now shaded per pixel too.")
                       if method == "per-pixel" else
                       _("The shading is the whole scene's: the other objects are now Gouraud shaded too."))
    return dataclasses.replace(obj, args=tuple(args)), state, text
