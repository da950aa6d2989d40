"""Reading a scene file, a preset or a C program for the window: the scene, or one line per problem."""

from __future__ import annotations

import os

from ..geometry.mesh import GeometryError
from ..i18n import _
from ..scene import Scene, SceneError, load_scene


def one_line(text: str, limit: int = 300) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[:limit] + "..."


def read_scene(path: str) -> tuple[Scene | None, list[str]]:
    """A scene file or preset read for the window: the scene, or one line per problem, each naming the file.

    The problems are worded as the CLI words them (``tutor render``, ``tutor
    import-c``): the loaders refuse a FIFO, a device or a folder without
    blocking; whatever a hostile file provokes in a loader is reported, so the
    window keeps the scene it has.  Never raises (but for a Cancel,
    :class:`tutor.scene.progress.Cancelled`, in the worker of :mod:`.loading`).
    """
    try:
        exists = os.path.exists(path)
    except (OSError, ValueError):  # a NUL in the name (the loader says so)
        exists = False
    if exists and is_c_program(path):
        return _import_c(path)  # a FIFO or a folder: import-c's own "not a regular file"
    try:
        scene = load_scene(path)
        return scene, _model_warnings(scene)
    except SceneError as e:
        return None, [one_line(f"{path}: {p}") for p in e.problems] or [one_line(e)]
    except GeometryError as e:  # an OBJ model of the scene: its FILE:LINE: what, as `tutor render` says it
        return None, [one_line(e)]
    except OSError as e:
        return None, [one_line(f"{path}: {e.strerror or e}")]
    except Exception as e:  # RecursionError, MemoryError, ...: the window says so and stays open
        return None, [one_line(_("{path}: cannot be read ({error})").format(path=path, error=f"{type(e).__name__}: {e}"))]


def _model_warnings(scene: Scene) -> list[str]:
    """The scene's OBJ models read (and cached for the views), as `tutor render` reads them: their
    warnings, one line each; GeometryError if one cannot be read."""
    from ..geometry import model_warnings

    return [one_line(w) for w in model_warnings(scene)]


def is_c_program(path: str) -> bool:
    return path.lower().endswith((".c", ".cpp", ".cc", ".cxx", ".c++"))  # C, and C++ (cimport.cplusplus.SUFFIXES)


def _import_c(path: str) -> tuple[Scene | None, list[str]]:
    """A C program read as `tutor import-c` reads it: the scene and its warnings, or the one line why not."""
    from ..cimport import CImportError, import_c

    try:
        result = import_c(path)
    except CImportError as e:
        return None, [one_line(e)]
    except Exception as e:  # whatever a hostile program provokes: the window says so and stays open
        error = f"{type(e).__name__}: {e}"
        return None, [one_line(_("{path}: cannot be read ({error})").format(path=path, error=error))]
    return result.scene, [one_line(w) for w in result.warnings]
