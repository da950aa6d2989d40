"""The window's language: gettext catalogs (domain ``tutor``), switchable while running.

Strings a student reads are written in English in the code and looked up at
display time:

- ``_("text")`` translates now (call it where the string is shown, every
  frame if need be: a lookup is a dict access);
- ``N_("text")`` only marks a string for extraction (tables, descriptions
  made at import time); translate it with ``_(value)`` where it is shown.
  ``tutor.scene`` marks its help texts with its own ``N_`` (it imports
  nothing of the tutor); the extractor knows both by name.

The catalogs live in ``tutor/locale/LANG/LC_MESSAGES/tutor.mo`` (compiled from
``.po`` files kept in the repository).  The command line speaks the same
language (``tutor.cli.console_language``), but keeps each line's start ASCII
for scripts.  :func:`field_text` names a scene field in a sentence.
"""

from __future__ import annotations

import gettext
from pathlib import Path

DOMAIN = "tutor"
LOCALE_DIR = Path(__file__).resolve().parent / "locale"
ENGLISH = "en"

_state: dict = {"lang": ENGLISH, "translation": gettext.NullTranslations()}


def _(message: str) -> str:
    """``message`` in the current language (itself when it has no translation; "" stays "", not the
    catalog's header)."""
    return _state["translation"].gettext(message) if message else message


def N_(message: str) -> str:
    """Marks ``message`` for the catalog without translating it."""
    return message


def language() -> str:
    return _state["lang"]


def set_language(lang: str) -> bool:
    """Switch to ``lang`` (``"zh_CN"``, ``"en"``); False (and English) when it has no catalog."""
    if lang in ("", ENGLISH, "C", "POSIX") or lang.startswith("en_"):
        _state.update(lang=ENGLISH, translation=gettext.NullTranslations())
        return True
    try:
        t = gettext.translation(DOMAIN, localedir=str(LOCALE_DIR), languages=[lang])
    except OSError:
        _state.update(lang=ENGLISH, translation=gettext.NullTranslations())
        return False
    _state.update(lang=lang, translation=t)
    return True


# The languages the window offers (code, the name it shows in its own language).
LANGUAGES = (("en", "English"), ("zh_CN", "中文（简体）"))


def normalize(lang: str) -> str:
    """A locale name (``zh_CN.UTF-8``, ``zh-cn``, ``zh``, ``en_US``) as a catalog code: ``zh_CN`` or ``en``."""
    code = lang.split(".", 1)[0].split("@", 1)[0].replace("-", "_")
    if code.lower().startswith("zh"):
        return "zh_CN"
    return ENGLISH


def system_language(environ: dict | None = None) -> str:
    """The language the system locale asks for, as gettext reads it: ``LANGUAGE``, ``LC_ALL``,
    ``LC_MESSAGES``, then ``LANG`` (the first one set); ``en`` when none is."""
    import os

    env = os.environ if environ is None else environ
    for var in ("LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"):
        value = env.get(var, "")
        if value:
            return normalize(value.split(":", 1)[0])
    return ENGLISH


def extract_toml(fileobj, keywords, comment_tags, options):
    """Babel extraction method for scene files (``babel.cfg``): a scene's ``title`` and ``notes``.

    Yields Babel's ``(line, funcname, message, comments)`` for each; the window
    shows them through ``_()``.
    """
    import tomllib

    if getattr(fileobj, "name", "").endswith(".target.toml"):
        return  # an exercise's target: the student never sees its title or notes
    data = fileobj.read()
    scene = tomllib.loads(data.decode("utf-8"))
    lines = data.decode("utf-8").splitlines()
    tables = [("", scene, ("title", "notes"))]
    if isinstance(scene.get("exercise"), dict):  # an exercise's start scene: its [exercise] title and task
        tables.append(("exercise ", scene["exercise"], ("title", "task")))
    for what, table, keys in tables:
        for key in keys:
            text = table.get(key)
            if isinstance(text, str) and text:
                line = next((n for n, s in enumerate(lines, 1) if s.startswith(f"{key} =")), 1)
                yield line, "_", text, [f"{what or 'scene '}{key}"]


# -- scene field paths in sentences -------------------------------------------------------------------

_OWNERS = {"lights": N_("light {n}"), "objects": N_("object {n}")}
_PARTS = {"material": N_("material"), "back_material": N_("back material")}
_COLOR_NAMES = (N_("red"), N_("green"), N_("blue"), N_("alpha"))
OF = N_("{whole}'s {part}")  # TRANSLATORS: how a field's owner and the field join: 光源 0 的漫反射
COLOR_PART = N_("{field}'s {color} component")
AXIS_PART = N_("{field}'s {axis}")
LIST_SEPARATOR = N_(", ")  # TRANSLATORS: between the items of a list of fields (、 in Chinese)


def field_label(path: str) -> str:
    """A scene field path's name in the current language, from the field's own description (its
    ``label``): ``lights[0].diffuse`` is 光源 0 的漫反射 in Chinese; the path itself for one that
    names no described field."""
    import re

    from .scene import fields
    from .scene.model import SHAPE_ARG_INFO, Scene

    try:
        _cls, name, info, comp = fields.resolve(Scene, path, SHAPE_ARG_INFO)
    except KeyError:
        return path
    if info is None or not info.label:
        return path
    words = []
    for seg in path.split(".")[:-1]:
        m = re.fullmatch(r"(\w+)\[(\d+)\]", seg)
        if m and m.group(1) in _OWNERS:
            words.append(_(_OWNERS[m.group(1)]).format(n=m.group(2)))
        elif seg in _PARTS:
            words.append(_(_PARTS[seg]))
    words.append(_(info.label))
    label = words[0]
    for w in words[1:]:
        label = _(OF).format(whole=label, part=w)
    if comp is not None and info.kind == "color" and comp < 4:
        label = _(COLOR_PART).format(field=label, color=_(_COLOR_NAMES[comp]))
    elif comp is not None and info.kind in ("vec3", "vec4") and comp < 4:
        label = _(AXIS_PART).format(field=label, axis="xyzw"[comp])
    return label


def field_text(path: str) -> str:
    """A field path as a sentence in the current language shows it: the path itself in English; its
    label with the path kept after it in another language: 光源 0 的漫反射 (lights[0].diffuse)."""
    if language() == ENGLISH:
        return path
    label = field_label(path)
    return path if label == path else f"{label} ({path})"


def field_list(paths) -> str:
    """:func:`field_text` of each path, joined as the current language joins a list."""
    return _(LIST_SEPARATOR).join(field_text(p) for p in paths)
