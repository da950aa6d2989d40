"""Nate's gesture on a number of the command panel: press, then drag up or down (or left or right).

The axis the mouse moves along first (:data:`AXIS_PIXELS` of it) wins for the
rest of the press; up and right raise the value.  Shift drags finely.  How far
a pixel moves the value, where it stops and which values it lands on is the
field's :class:`tutor.scene.fields.Drag` (its one description).  No imgui here.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..scene.fields import Drag

AXIS_PIXELS = 3.0  # the mouse must move this far along one axis before the drag starts
FINE = 0.1  # shift: a tenth of the speed


@dataclass
class NumberDrag:
    """One press on the number at ``path``: the axis that won (0: x, 1: y, None: not yet) and the
    drag's unrounded value (see :meth:`Drag.moved`)."""

    path: str
    rule: Drag
    raw: float
    axis: int | None = None
    pending: tuple[float, float] = (0.0, 0.0)

    def move(self, dx: float, dy: float, fine: bool = False) -> float:
        """The field's value after the mouse moved (dx, dy) pixels this frame (y down, as the screen counts)."""
        if self.axis is None:
            px, py = self.pending[0] + dx, self.pending[1] + dy
            if max(abs(px), abs(py)) < AXIS_PIXELS:
                self.pending = (px, py)
                return self.rule.value(self.raw)
            self.axis = 0 if abs(px) >= abs(py) else 1
            dx, dy = px, py  # the pixels before the axis was chosen count too
        pixels = dx if self.axis == 0 else -dy
        self.raw = self.rule.moved(self.raw, pixels * (FINE if fine else 1.0))
        return self.rule.value(self.raw)
