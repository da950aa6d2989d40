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
``.po`` files kept in the repository).  The command line's own messages stay
English: they are for scripts.
"""

from __future__ import annotations

import gettext
from pathlib import Path

DOMAIN = "tutor"
LOCALE_DIR = Path(__file__).resolve().parent / "locale"
ENGLISH = "en"

_state: dict = {"lang": ENGLISH, "translation": gettext.NullTranslations()}


def _(message: str) -> str:
    """``message`` in the current language (itself when it has no translation)."""
    return _state["translation"].gettext(message)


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
