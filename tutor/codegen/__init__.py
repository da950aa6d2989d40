"""The C export: a scene as the C code of an OpenGL 1.x GLUT program.

``snippet_spans(scene)`` is what the tutor's command panel shows (the light
model, the lights, the projection, the viewing transform with each light's
GL_POSITION before or after gluLookAt by its frame, and each object's
materials), as :class:`Span` pieces: every number is a span whose ``field`` is
the scene field path it shows (``lights[0].position[3]``), for
:func:`tutor.scene.get_path` / :func:`tutor.scene.set_path`; plain text has
``field`` None.  ``program_text(scene)`` is a whole program (``tutor
export-c``) built from the same lines; ``snippet_text(scene)`` is the snippet
as text.

Imports nothing of GL: only tutor.scene, tutor.geometry (the face-normal rule
of triangle lists) and numpy.
"""

from .cfmt import c_double, c_float, comment_text, identifier, string_literal
from .emit import MAX_EXPORT_OBJ_TRIANGLES, ExportError, Span, export_problem, program_spans, program_text, snippet_spans, snippet_text

__all__ = [
    "MAX_EXPORT_OBJ_TRIANGLES",
    "ExportError",
    "Span",
    "export_problem",
    "c_double",
    "c_float",
    "comment_text",
    "identifier",
    "program_spans",
    "program_text",
    "snippet_spans",
    "snippet_text",
    "string_literal",
]
