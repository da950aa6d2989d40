"""The app's state without any window: edits, undo history, the UI state.

An :class:`Edit` names one scene field (a path as :func:`tutor.scene.get_path`
reads it), its old value and its new value.  Panels return lists of edits;
:func:`apply_edits` is the one place that applies them (``set_path``),
validates the result with the loader's own rules and returns the new scene or
the reason GL would refuse it.  :class:`History` keeps undo/redo entries and
coalesces a drag's consecutive edits of one field into one entry.

No imgui, no GL here: the unit tests use this module alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from pyrr import quaternion

from ..scene import Light, Material, Scene, Transform, fields, scene_from_dict, scene_to_dict, set_path
from ..scene.numbers import as_float32

WHOLE_SCENE = ""  # an Edit whose path is "" replaces the whole scene


@dataclass(frozen=True)
class Edit:
    """Set the scene field ``path`` from ``old`` to ``new``."""

    path: str
    old: Any
    new: Any

    def inverse(self) -> "Edit":
        return Edit(self.path, self.new, self.old)


def new_light(lid: int) -> Light:
    """GL_LIGHTlid as the editors' Add makes it: on, with the start its description gives (white
    diffuse and specular, as GL_LIGHT0 has; GL's own default for GL_LIGHT1..7 is black, which
    lights nothing but its ambient)."""
    return Light(id=lid, enabled=True, **fields.starts(Light))


class EditRefused(ValueError):
    """An edit the loader's rules reject; ``problems`` are ``path: message`` strings."""

    def __init__(self, problems: list[str]) -> None:
        super().__init__("; ".join(problems))
        self.problems = problems


def validate(scene: Scene) -> tuple[Scene | None, list[str]]:
    """The scene as the loader would read it back, or the problems it reports."""
    try:
        doc = scene_to_dict(scene)
    except Exception as e:  # a value of the wrong type cannot even be written
        return None, [f"{type(e).__name__}: {e}"]
    checked, problems = scene_from_dict(doc)
    return checked, [str(p) for p in problems]


def apply_edit(scene: Scene, edit: Edit) -> Scene:
    """``scene`` with ``edit`` applied, unvalidated; a float becomes the float32 GL holds, as at load."""
    if edit.path == WHOLE_SCENE:
        return edit.new
    return set_path(scene, edit.path, as_float32(edit.new))


def apply_edits(scene: Scene, edits: list[Edit], check: bool = True) -> Scene:
    """``scene`` with all ``edits`` applied; :class:`EditRefused` if GL would reject the result.

    Values are checked against the loader's rules (``scene_from_dict``), so
    anything the tutor accepts also saves and reloads.
    """
    new = scene
    for e in edits:
        try:
            new = apply_edit(new, e)
        except (KeyError, IndexError, TypeError) as err:
            raise EditRefused([f"{e.path}: cannot be set ({err})"]) from None
    if check and new is not scene:
        _, problems = validate(new)
        if problems:
            raise EditRefused(problems)
    return new


@dataclass
class _Entry:
    edits: list[Edit]
    before: Scene
    after: Scene
    key: str | None  # coalescing key (the field being dragged), None: never merge
    open: bool = True
    files: tuple | None = None  # an Open: ((path, saved scene, opened scene) before, (the same) after)


class History:
    """Undo/redo of whole-scene snapshots (scenes are immutable, so sharing is free)."""

    def __init__(self, limit: int = 500) -> None:
        self.undo_stack: list[_Entry] = []
        self.redo_stack: list[_Entry] = []
        self.limit = limit

    def push(self, edits: list[Edit], before: Scene, after: Scene, key: str | None = None,
             files: tuple | None = None) -> None:
        last = self.undo_stack[-1] if self.undo_stack else None
        if key is not None and last is not None and last.open and last.key == key and last.after is before:
            # the same drag goes on: one entry from the drag's start to now
            merged: dict[str, Edit] = {e.path: e for e in last.edits}
            for e in edits:
                old = merged[e.path].old if e.path in merged else e.old
                merged[e.path] = Edit(e.path, old, e.new)
            last.edits = list(merged.values())
            last.after = after
        else:
            self.seal()
            self.undo_stack.append(_Entry(list(edits), before, after, key, files=files))
            if len(self.undo_stack) > self.limit:
                del self.undo_stack[0]
        self.redo_stack.clear()

    def seal(self) -> None:
        """End coalescing: the next edit starts a new entry (the drag ended)."""
        if self.undo_stack:
            self.undo_stack[-1].open = False

    def can_undo(self) -> bool:
        return bool(self.undo_stack)

    def can_redo(self) -> bool:
        return bool(self.redo_stack)

    def undo(self) -> Scene | None:
        if not self.undo_stack:
            return None
        e = self.undo_stack.pop()
        e.open = False
        self.redo_stack.append(e)
        return e.before

    def redo(self) -> Scene | None:
        if not self.redo_stack:
            return None
        e = self.redo_stack.pop()
        self.undo_stack.append(e)
        return e.after

    def clear(self) -> None:
        self.undo_stack.clear()
        self.redo_stack.clear()

    def files(self, which: str) -> tuple | None:
        """The ``files`` of the entry that undo (``which="undo"``) or redo would apply next."""
        stack = self.undo_stack if which == "undo" else self.redo_stack
        return stack[-1].files if stack else None

    def label(self, which: str) -> str:
        stack = self.undo_stack if which == "undo" else self.redo_stack
        if not stack:
            return ""
        if stack[-1].files is not None:
            return f"open {stack[-1].files[1][0]}"
        paths = [e.path or "whole scene" for e in stack[-1].edits]
        return paths[0] if len(paths) == 1 else f"{len(paths)} fields"


class Document:
    """The open scene, its history and the one place where edits are applied."""

    def __init__(self, scene: Scene, path: str | None = None) -> None:
        self.scene = scene
        self.path = path  # a file path, a preset name or None
        self.history = History()
        self.error: str = ""  # why the last edit was refused (shown in red)
        self.saved_scene: Scene = scene
        self.opened: Scene = scene  # the scene as it was opened (what reset goes back to)
        self.changes = 0  # bumped on every change (autosave watches it)
        self.lock = None  # an exercise's check: Edit -> why it is refused (None: allowed); None: nothing locked

    @property
    def dirty(self) -> bool:
        return self.scene is not self.saved_scene and self.scene != self.saved_scene

    def apply(self, edits: list[Edit], key: str | None = None) -> bool:
        """Apply ``edits`` as one step (merged with the previous one while ``key`` repeats).

        Returns False, with :attr:`error` set, if the result is refused; the
        scene is then unchanged.
        """
        edits = [e for e in edits if e.path == WHOLE_SCENE or e.old != e.new or type(e.old) is not type(e.new)]
        if not edits:
            return True
        locked = [p for p in (self.lock(e) for e in edits) if p] if self.lock is not None else []
        if locked:
            self.error = "refused: " + "; ".join(locked)
            return False
        try:
            new = apply_edits(self.scene, edits)
        except EditRefused as err:
            self.error = "refused: " + "; ".join(err.problems)
            return False
        self.error = ""
        self.history.push(edits, self.scene, new, key)
        self.scene = new
        self.changes += 1
        return True

    def undo(self) -> bool:
        files = self.history.files("undo")
        s = self.history.undo()
        if s is None:
            return False
        if files is not None:  # undoing an Open: back to the file that was open, saved or not
            self.path, self.saved_scene, self.opened = files[0]
        self.scene, self.error = s, ""
        self.changes += 1
        return True

    def redo(self) -> bool:
        files = self.history.files("redo")
        s = self.history.redo()
        if s is None:
            return False
        if files is not None:
            self.path, self.saved_scene, self.opened = files[1]
        self.scene, self.error = s, ""
        self.changes += 1
        return True

    def open(self, scene: Scene, path: str | None) -> None:
        """A newly opened scene, as one undo step: undo brings back the scene, its path, its saved state
        and the scene that reset goes back to."""
        files = ((self.path, self.saved_scene, self.opened), (path, scene, scene))
        self.history.push([Edit(WHOLE_SCENE, self.scene, scene)], self.scene, scene, files=files)
        self.scene = scene
        self.saved_scene = scene
        self.opened = scene
        self.path = path
        self.error = ""
        self.changes += 1

    def reset(self) -> bool:
        """Back to the scene as it was opened, as one undoable step (False: nothing to reset)."""
        if self.scene == self.opened:
            return False
        return self.apply([Edit(WHOLE_SCENE, self.scene, self.opened)])


# --- the view state (never part of the scene) --------------------------------


NO_SPIN = (0.0, 0.0, 0.0, 1.0)  # the identity quaternion (x, y, z, w), pyrr's order


def spin_by(spin: tuple[float, ...], dx: float, dy: float, degrees_per_pixel: float = 0.5) -> tuple[float, ...]:
    """Accumulate a screen drag of (dx, dy) pixels into the unit quaternion ``spin``.

    The rotation is about the eye's y axis (horizontal drag) and x axis
    (vertical drag), applied after what is there: a trackball.  The product
    is normalized, so thousands of drags stay a rotation.
    """
    a = math.radians(math.hypot(dx, dy) * degrees_per_pixel)
    if a == 0.0:
        return spin
    turn = quaternion.create_from_axis_rotation(np.array([dy, dx, 0.0]) / math.hypot(dx, dy), a)
    q = quaternion.normalize(quaternion.cross(turn, np.asarray(spin, dtype=np.float64)))
    return tuple(float(v) for v in q)


def axis_angle(spin: tuple[float, ...]) -> tuple[float, tuple[float, float, float]]:
    """A unit quaternion as glRotatef(angle_degrees, x, y, z), the angle in 0..180."""
    q = np.asarray(spin, dtype=np.float64)
    if q[3] < 0.0:  # q and -q are the same rotation: take the one turning at most 180 degrees
        q = -q
    q[3] = min(q[3], 1.0)
    angle = float(quaternion.rotation_angle(q))
    if angle < 1e-9:
        return 0.0, (0.0, 0.0, 1.0)
    axis = quaternion.rotation_axis(q)
    return math.degrees(angle), (float(axis[0]), float(axis[1]), float(axis[2]))


def display_scene(scene: Scene, spin: tuple[float, ...], zoom: float) -> Scene:
    """What the views draw: the scene with the view spin and zoom applied.

    The spin turns every object about the camera's look-at center in eye
    coordinates (Nate's screen-space drag: the model turns, the lights stay);
    the zoom scales the field of view (or the ortho box).  The document's
    scene is never edited by either.
    """
    import dataclasses

    from ..lighting import transforms as tf

    if spin == NO_SPIN and zoom == 1.0:
        return scene
    objects = scene.objects
    if spin != NO_SPIN:
        angle, axis = axis_angle(spin)
        view = tf.view_matrix(scene.camera)
        inv = np.linalg.inv(view)
        la = scene.camera.look_at
        center = np.asarray(la.center if la is not None else (0.0, 0.0, 0.0), dtype=np.float64)
        # the rotation is about eye-space axes: world axis = inverse view rotation @ eye axis
        w_axis = inv[:3, :3] @ np.asarray(axis)
        pre = (
            Transform("translate", tuple(float(v) for v in center)),
            Transform("rotate", (float(angle), *(float(v) for v in w_axis))),
            Transform("translate", tuple(float(-v) for v in center)),
        )
        objects = tuple(dataclasses.replace(o, transform=pre + o.transform) for o in objects)
    cam = scene.camera
    if zoom != 1.0:
        if cam.perspective is not None:
            fovy = min(170.0, max(1.0, cam.perspective.fovy * zoom))
            cam = dataclasses.replace(cam, perspective=dataclasses.replace(cam.perspective, fovy=fovy))
        else:
            l, r, b, t, n, f = cam.ortho_box()
            cx, cy = (l + r) / 2, (b + t) / 2
            hw, hh = (r - l) / 2 * zoom, (t - b) / 2 * zoom
            cam = dataclasses.replace(cam, ortho=(cx - hw, cx + hw, cy - hh, cy + hh, n, f))
    return dataclasses.replace(scene, objects=objects, camera=cam)


@dataclass
class Pick:
    """A picked point: object index, object-space position and normal, screen position (0..1)."""

    object_index: int
    position: tuple[float, float, float]
    normal: tuple[float, float, float]
    uv: tuple[float, float]
    front_facing: bool = True
    material: Material | None = None  # an OBJ model's .mtl material there (None: the object's own)


@dataclass
class AccuracyState:
    """The "Speed vs accuracy" chart's data: rows measured so far (see :mod:`tutor.app.measure`)."""

    rows: list = field(default_factory=list)  # dicts of tutor.accuracy.sweep.FIELDS, one per (method, level)
    current: dict | None = None  # the scene's own method and tessellation, measured the same way
    error: str = ""  # why nothing can be measured (no curved solid, the ground truth refused the scene)
    done: int = 0
    total: int = 0
    what: str = ""
    running: bool = False
    scene: Any = None  # the scene measured (the chart says when the document moved on)
    size: tuple[int, int] = (320, 240)
    frames: int = 5
    plotted: dict = field(default_factory=dict)  # series label -> points drawn last frame (tests)

    @property
    def fraction(self) -> float:
        return self.done / self.total if self.total else 0.0


@dataclass
class UiState:
    """Everything the panels show or change that is not the scene."""

    show_fps: bool = True  # the frame rate in the status bar (View menu)
    spin: tuple[float, ...] = NO_SPIN
    zoom: float = 1.0
    world_camera: Any = None  # a WorldCamera, None: frame the scene
    term: str = "all"
    terms_available: tuple[str, ...] = ()
    pick: Pick | None = None
    view_sizes: dict[str, tuple[int, int]] = field(default_factory=lambda: {"screen": (400, 400), "world": (400, 400)})
    textures: dict[str, int] = field(default_factory=dict)
    requests: list[tuple] = field(default_factory=list)  # (command, args...) for main to do
    status: str = ""
    widget_ids: dict[str, int] = field(default_factory=dict)  # field path -> imgui item id (tests)
    file_problems: list[str] = field(default_factory=list)
    recent: list[str] = field(default_factory=list)
    autosave_offer: Any = None  # a Scene offered back at start
    autosave_warning: str = ""  # why autosave is off (shown in the status bar while it is)
    notices: list[str] = field(default_factory=list)  # messages shown one at a time in a modal
    pending_open: dict | None = None  # {"path", "scene", "save_to"}: an Open waiting on save / discard / cancel
    save_path: str = ""  # the file the unsaved-changes question saves to, when the scene has none
    selected_object: int = 0
    selected_light: int = 0
    active_field: str | None = None  # the number being dragged (coalescing key)
    error: str = ""  # why the last edit was refused
    popup: str = ""  # a modal to open this frame
    inspection: Any = None  # the picked point's breakdown (main computes it)
    inspector_rows: list = field(default_factory=list)
    view_rects: dict[str, tuple[float, float, int, int]] = field(default_factory=dict)  # screen x, y, w, h
    accuracy: AccuracyState = field(default_factory=AccuracyState)
    auto_note: dict | None = None  # {"index", "structure", "text", "error"}: what auto chose and why
    auto_progress: tuple | None = None  # (object index, its last tutor.accuracy.tessellation.Step or None) while auto runs
    light_drag: Any = None  # a tutor.app.glyph_drag.Grab while a light's glyph is dragged
    doc_path: str | None = None  # the open scene's file or preset name (the file dialogs start beside it)
    native_dialog: Any = None  # (dialogs.Kind, the system dialog under way), polled each frame
    dialog_folder: str = ""  # the typed-path dialog's folder and file name
    dialog_name: str = ""
    help_page: str | None = None  # the Help window's page, None: closed
    about: dict = field(default_factory=dict)  # "About": versions, the GL renderer, where files go
    number_drag: Any = None  # a tutor.app.gesture.NumberDrag while a code number is pressed
    world_glyphs: frozenset | None = None  # the world view's glyphs shown (tutor.render.glyphs.GLYPHS); None: all
    course: Any = None  # a tutor.app.course.Course: the lesson, its step, the exercise and its result
    highlight: tuple[str, ...] = ()  # field paths whose widgets are outlined (a lesson's step)
    scroll_to: str | None = None  # a field the command panel scrolls into view once
    loading: tuple | None = None  # (path, stage, fraction or None) while a slow File > Open runs (tutor.app.loading)
    # while Fit to truth runs: (its last tutor.accuracy.tessellation.Step or None[, the fraction shown])
    fit_progress: tuple | None = None
    fit_note: dict | None = None  # {"text", "error"}: what Fit to truth did (tutor.app.fit_window)

    def request(self, *cmd) -> None:
        self.requests.append(cmd)

    def reset_view(self) -> None:
        self.spin, self.zoom, self.world_camera = NO_SPIN, 1.0, None


def structure_key(scene: Scene) -> tuple:
    """What a structural change changes: the objects' shapes (added, removed, replaced) and the lights present."""
    return (tuple(o.shape for o in scene.objects), tuple(L.id for L in scene.lights))
