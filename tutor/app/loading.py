"""File > Open off the window's thread: a worker reads the file while the window keeps drawing.

The window asks for a file with :meth:`LoadJob.start` and waits :data:`QUICK_S`
for it (a preset or a small scene is done by then, and opens in the frame
that asked); a load still going after :data:`SHOW_AFTER_S` shows its progress
and a Cancel button.  Cancel sets the job's :class:`~tutor.scene.progress.Progress`;
the loaders (the scene reader, the OBJ reader, the C interpreter) check it every
few thousand numbers, lines or steps and stop there.  The scene that was open
is not touched until a load has succeeded.

The reading itself is pure Python and numpy, no GL, no imgui (``read`` is
:func:`tutor.app.main.read_scene` and the meshes' building, :func:`prepare`).
"""

from __future__ import annotations

import threading
import time
from typing import Callable

from ..i18n import N_, _
from ..scene import Scene, progress
from ..scene.progress import Cancelled, Progress

#: A load done within this is opened in the frame that asked (seconds the window waits for it).
QUICK_S = 0.2
#: A load still going after this shows its progress and Cancel (seconds).
SHOW_AFTER_S = 0.5
#: The worker's stack: the C interpreter and the TOML reader recurse as deep as they allow.
STACK_BYTES = 64 * 1024 * 1024

#: The loaders' stages (their :func:`tutor.scene.progress.check` calls), marked for the catalog.
STAGES = (N_("reading the scene file"), N_("checking the objects"), N_("reading the materials of {name}"),
          N_("reading {name}"), N_("preparing {name}"), N_("following the program"), N_("building the meshes"),
          N_("counting the model's faces"))

Reader = Callable[[str], "tuple[Scene | None, list[str]]"]


def prepare(scene: Scene) -> None:
    """Build (and so cache) the meshes the window will draw, off its thread: a 2M-triangle sphere
    takes a while; the views then find it built."""
    from ..geometry import GeometryError, object_mesh

    for i, o in enumerate(scene.objects):
        progress.check("building the meshes", i, len(scene.objects))
        if o.shape in ("triangles", "obj", "lines"):  # built afresh each time (small) / read with the scene
            continue
        try:
            object_mesh(o)
        except GeometryError:  # the views say so when they draw it, as before
            pass


def stage_text(stage: str) -> str:
    """A loader's stage in the window's language (a file name in it stays as it is)."""
    for template in STAGES:
        head, _sep, tail = template.partition("{name}")
        if not _sep and stage == template:
            return _(template)
        if _sep and len(stage) > len(head) + len(tail) and stage.startswith(head) and stage.endswith(tail):
            return _(template).format(name=stage[len(head):len(stage) - len(tail)])
    return stage


class LoadJob:
    """One file being read by a worker thread for the window."""

    def __init__(self, path: str, read: Reader) -> None:
        self.path = path
        self.progress = Progress()
        self.result: tuple[Scene | None, list[str]] | None = None  # read's answer, once done
        self.cancelled = False  # the work stopped at a check after cancel()
        self.started = time.monotonic()
        self._thread = threading.Thread(target=self._run, args=(read,), name="tutor-open", daemon=True)

    @classmethod
    def start(cls, path: str, read: Reader) -> "LoadJob":
        job = cls(path, read)
        old = threading.stack_size()
        try:
            threading.stack_size(STACK_BYTES)
        except (ValueError, RuntimeError):  # a system that does not let it be set: its default
            old = None
        try:
            job._thread.start()
        finally:
            if old is not None:
                threading.stack_size(old)
        return job

    def _run(self, read: Reader) -> None:
        with progress.running(self.progress):
            try:
                scene, problems = read(self.path)
                if scene is not None:
                    prepare(scene)
                self.result = (scene, problems)
            except Cancelled:
                self.cancelled = True
            except BaseException as e:  # read never raises; MemoryError and the like: one line, the window goes on
                self.result = (None, [f"{self.path}: cannot be read ({type(e).__name__}: {e})"])

    def wait(self, seconds: float) -> bool:
        """Wait up to ``seconds`` for the worker; whether it has finished."""
        self._thread.join(seconds)
        return not self._thread.is_alive()

    @property
    def done(self) -> bool:
        return not self._thread.is_alive()

    def cancel(self) -> None:
        """Stop the work at its next check (the answer is dropped whatever it is)."""
        self.progress.cancel()

    def shown(self, now: float | None = None) -> tuple[str, str, float | None] | None:
        """``(path, stage, fraction or None)`` once the load has run :data:`SHOW_AFTER_S`, else None."""
        now = time.monotonic() if now is None else now
        if now - self.started < SHOW_AFTER_S:
            return None
        p = self.progress
        return (self.path, p.stage, p.fraction)
