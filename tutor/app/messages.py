"""The scene loader's problems (and an edit's refusal) in the window's language.

``tutor.scene.io`` words its problems in English (the scene layer imports no
catalog).  The window and the command line (``tutor check``, ``tutor exercise
check``, in the language of ``--lang`` or the locale) show them translated:
each message form the loader makes is an English template here, marked for
the catalog; a problem line
whose message matches a template is shown translated with its values
(numbers, names, ranges) as they are, and any other line is shown as it is.
The lines themselves stay English in the UI state, so switching the language
re-words what is on screen.
"""

from __future__ import annotations

import functools
import re

from .. import i18n
from ..i18n import N_, _

TEMPLATES = (
    N_("{value} is outside {range}"),
    N_("{value} must be {range}"),
    N_("{value} is {kind}; expected a table"),
    N_("{value} is {kind}; expected a number"),
    N_("{value} is {kind}; expected a whole number"),
    N_("{value} is {kind}; expected true or false"),
    N_("{value} is {kind}; expected a string"),
    N_("{value} is {kind}; expected a list of {n} numbers"),
    N_("{value} has {count} numbers; expected {n}"),
    N_("{value} is too large a number"),
    N_("{value} is not a finite number"),
    N_("{value} is not one of {choices}"),
    N_("{value} must be greater than near ({near})"),
    N_("{value} is parallel to the view direction (or zero)"),
    N_("{value} is not a material of this scene ([materials]) nor a preset (see `tutor presets`)"),
    N_("{value} is already used by {other}"),
    N_("{count} lights; OpenGL has {n} (GL_LIGHT0..GL_LIGHT7)"),
    N_("unknown key (allowed: {keys})"),
    N_("missing; one of {choices}"),
    N_("missing; a saved scene starts with format = {n}"),
    N_("{value} is newer than this tutor reads (format {n}); update the tutor"),
    N_("eye and center are the same point; gluLookAt needs a direction"),
    N_("has both perspective and ortho; give one"),
    N_("file is {count} bytes; the limit is {n}"),
    N_("not UTF-8 text (byte {n}): scene files are TOML"),
    N_("not valid TOML: {error}"),
    N_("cannot be read: {error}"),
    N_("no such file, and no preset of that name (presets: {choices})"),
    N_("cannot be set ({error})"),
    N_("no such file"),
    N_("is a folder, not a scene file"),
    N_("given together with shade_model or per_pixel (its old form); give shading alone"),
    N_("{value} must be a table with exactly one of translate, rotate, scale"),
    N_("a string of {count} characters is longer than {n}"),
    N_("{count} vertices; a triangle list needs a positive multiple of 3"),
    N_("{count} vertices is more than {n}"),
    N_("{count} objects is more than {n}"),
    N_("{count} planes; OpenGL has at most {n}"),
    N_("{count} given; expected one per vertex ({n})"),
    N_("{value} is not [width, height]"),
    N_("{value} is {kind}; expected {what}"),  # the rest of "expected ...": GL's and the file's own names
    N_("an empty entry is not a number (the value is unchanged)"),  # widgets: a typed number left empty
    # tutor.lessons: `tutor exercise check`'s problems with an exercise or a student's scene
    N_("no such exercise (exercises: {choices})"),
    N_("file is more than {n} bytes"),
    N_("not a scene file (TOML): {error}"),
)
# what _kind() calls a value in "{value} is {kind}; expected ..."
KINDS = {k: k for k in (N_("a boolean"), N_("a number"), N_("a string"), N_("a list"), N_("a table"))}
REFUSED = "refused: "  # tutor.app.state.Document.error's prefix


def _pattern(template: str) -> re.Pattern:
    parts = re.split(r"\{(\w+)\}", template)
    rx = "".join(re.escape(p) if i % 2 == 0 else f"(?P<{p}>.+?)" for i, p in enumerate(parts))
    return re.compile(rx, re.S)


_PATTERNS = tuple((t, _pattern(t)) for t in TEMPLATES)


@functools.lru_cache(maxsize=1024)
def _message(message: str, lang: str) -> str | None:
    """The translation of one message (no path before it) into ``lang`` (the current language: the
    cache's key), or None when no template fits."""
    for template, rx in _PATTERNS:
        m = rx.fullmatch(message)
        if m is not None:
            values = m.groupdict()
            if "kind" in values:
                values["kind"] = _(KINDS.get(values["kind"], values["kind"]))
            if "range" in values:  # the fields' range texts are in the catalog ("0..90 (or 180)")
                values["range"] = _(values["range"])
            return _(template).format(**values)
    return None


def problem(line: str) -> str:
    """``FILE: field.path: message`` with the message translated (the paths stay as they are)."""
    start = 0
    while True:
        found = _message(line[start:], i18n.language())
        if found is not None:
            return line[:start] + found
        k = line.find(": ", start)
        if k < 0:
            return line
        start = k + 2


def error(text: str) -> str:
    """An edit's refusal (``refused: a: m1; b: m2``) translated problem by problem."""
    if not text.startswith(REFUSED):
        return problem(text)
    body = text[len(REFUSED):]
    parts = re.split(r"; (?=[\w.\[\]]+: )", body)  # a problem starts with a field path and ": "
    return _("refused: {problems}").format(problems="; ".join(problem(p) for p in parts))
