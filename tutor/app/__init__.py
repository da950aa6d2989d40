"""The interactive window (imgui-bundle): the only package that imports imgui.

``tutor.app.state`` (edits, undo, the UI state) and ``tutor.app.picking`` need
no window; ``tutor.app.main`` runs it.
"""


def run(scene: str = "lightmaterial", frames: int | None = None, stats: bool = False, lang: str | None = None,
        lesson: int | None = None) -> int:
    from .main import no_display_message

    msg = no_display_message()
    if msg:  # before anything touches GLFW
        import sys

        print(msg, file=sys.stderr)
        return 2
    from .main import run as _run

    return _run(scene, frames, stats, lang, lesson)
