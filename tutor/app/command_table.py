"""The one table of the window's commands: a command's name -> its handler ``(app, *args)``.

Nate's keys (tutor.app.commands.KEYS), the menus and the panels' ``ui.request(name, ...)`` all run
through it (:func:`tutor.app.commands.run`, once a frame for the requests); a name not in it does nothing.
"""

from __future__ import annotations

import functools

from ..i18n import _
from ..scene import Light, LightModel, Material, Scene, State
from . import commands as keys
from . import fit_window
from .state import WHOLE_SCENE, Edit


def gl_defaults(scene: Scene) -> Scene:
    """The scene's lighting state reset to OpenGL's defaults (objects, transforms, camera kept)."""
    import dataclasses

    lights = tuple(Light(id=L.id, enabled=L.enabled) for L in scene.lights)
    objects = tuple(dataclasses.replace(o, material=Material(), back_material=None) for o in scene.objects)
    state = State(lighting=scene.state.lighting, depth_test=scene.state.depth_test)
    return dataclasses.replace(scene, lights=lights, light_model=LightModel(), state=state, objects=objects, materials=())


def reset_defaults(app, *args) -> None:
    app.apply([Edit(WHOLE_SCENE, app.doc.scene, gl_defaults(app.doc.scene))])


def restore_autosave(app, *args) -> None:
    if app.ui.autosave_offer is not None:
        app.apply([Edit(WHOLE_SCENE, app.doc.scene, app.ui.autosave_offer)])
        app.ui.autosave_offer = None


def discard_autosave(app, *args) -> None:
    app.ui.autosave_offer = None
    try:
        if app.autosave_path is not None:
            app.autosave_path.unlink()
    except OSError:
        pass


def frame_world(app, *args) -> None:
    from ..render import world_camera

    app.ui.world_camera = world_camera(app.doc.scene)


def measure_stop(app, *args) -> None:
    if app.sweep is not None:
        app.sweep.cancel()


def pick(app, *args) -> None:
    from .picking import pick as pick_at

    app.ui.pick = pick_at(app.display_scene(), args[0], args[1])
    if app.ui.pick is None:
        app.ui.status = _("no object there")


def _course(command: str):
    def handler(app, *args) -> None:
        from . import course_view

        course_view.do(app, command, *args)

    return handler


@functools.cache
def commands() -> dict:
    """Every command by name (built once: the course's names come from tutor.app.course_view)."""
    from . import course_view

    table = {
        # Nate's keys (tutor.app.commands.KEYS) and the quit question
        "reset_opened": keys.reset_opened,
        "swap_frame": keys.swap_frame,
        "quit": keys.quit_asking,
        "quit_answer": keys.answer_quit,
        # File
        "open": lambda app, *a: app.start_open(a[0]),
        "open_cancel": lambda app, *a: app.cancel_open(),
        "save": lambda app, *a: app.save(a[0]),
        "export_c": lambda app, *a: app.export_c(a[0]),
        "png": lambda app, *a: app.save_png(a[0]),
        "import_model": lambda app, *a: app.import_model(a[0]),
        "unsaved": lambda app, *args: app.answer_unsaved(*args),
        "restore_autosave": restore_autosave,
        "discard_autosave": discard_autosave,
        # Edit and View
        "undo": lambda app, *a: app.undo(),
        "redo": lambda app, *a: app.undo(redo=True),
        "reset_defaults": reset_defaults,
        "language": lambda app, *a: app.set_language(a[0]),
        "frame_world": frame_world,
        "pick": pick,
        # measuring and fitting
        "measure": lambda app, *a: app.start_measure(),
        "measure_stop": measure_stop,
        "auto_tessellation": lambda app, *a: app.auto_tessellation(a[0]),
        "fit_scene": lambda app, *a: fit_window.start(app),
    }
    table.update({name: _course(name) for name in course_view.COMMANDS})
    return table
