"""The window's message catalogs (gettext, domain ``tutor``): extract, update, compile, check. Needs Babel
(the ``test`` extra).

    python scripts/i18n.py            # all four, in that order: the one command after a UI change
    python scripts/i18n.py check      # only check (what tests/test_i18n.py runs)

- extract: every ``_("...")`` / ``N_("...")`` in tutor/ and each shipped scene's title and notes
  (``babel.cfg``) into ``tutor/locale/tutor.pot`` (not committed: the ``.po`` files hold every string);
- update: merge the template into each ``tutor/locale/LANG/LC_MESSAGES/tutor.po``: new strings come in
  untranslated, strings gone from the code are dropped (no fuzzy guesses);
- compile: each ``.po`` into the ``.mo`` beside it (committed: the window reads it from the checkout
  and from the installed package alike);
- check: every string of the template has its translation (not empty, not fuzzy) with the same
  ``{placeholders}``, the ``.mo`` is the compiled ``.po``, the glossary's terms are the ones the
  translations use and none uses a word the glossary rejects (``docs/glossary.zh_CN.md``: one name
  per concept). Prints one line per problem and exits 1 if any.
"""

from __future__ import annotations

import io
import re
import sys
from pathlib import Path
from typing import NamedTuple

ROOT = Path(__file__).resolve().parent.parent
LOCALE = ROOT / "tutor" / "locale"
POT = LOCALE / "tutor.pot"
LANGS = ("zh_CN",)
GLOSSARY = ROOT / "docs" / "glossary.zh_CN.md"
KEYWORDS = {"_": None, "N_": None}
_PLACEHOLDER = re.compile(r"\{[a-z_]*\}")


def po_path(lang: str) -> Path:
    return LOCALE / lang / "LC_MESSAGES" / "tutor.po"


def extract():
    """The template catalog made from the sources now (nothing written)."""
    from babel.messages.catalog import Catalog
    from babel.messages.extract import extract_from_dir
    try:
        from babel.messages.frontend import parse_mapping_cfg
    except ImportError:  # Babel < 2.14
        from babel.messages.frontend import parse_mapping as parse_mapping_cfg

    if str(ROOT) not in sys.path:  # babel.cfg names tutor.i18n's extractor for the scene files
        sys.path.insert(0, str(ROOT))
    with open(ROOT / "babel.cfg", encoding="utf-8") as f:
        method_map, options_map = parse_mapping_cfg(f)
    catalog = Catalog(project="gl-lighting-tutor", charset="utf-8")
    for name, line, message, comments, context in extract_from_dir(
            str(ROOT), method_map, options_map, keywords=KEYWORDS, comment_tags=("TRANSLATORS:",),
            strip_comment_tags=True):
        catalog.add(message, None, [(name, line)], auto_comments=comments, context=context)
    return catalog


def _write_po(path: Path, catalog) -> None:
    from babel.messages.pofile import write_po

    buf = io.BytesIO()
    write_po(buf, catalog, width=100, include_previous=False)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(buf.getvalue())


def read_po(path: Path):
    from babel.messages.pofile import read_po as _read

    with open(path, "rb") as f:
        return _read(f)


def update(template) -> None:
    from babel.messages.catalog import Catalog

    _write_po(POT, template)
    for lang in LANGS:
        path = po_path(lang)
        catalog = read_po(path) if path.exists() else Catalog(locale=lang, project="gl-lighting-tutor")
        catalog.update(template, no_fuzzy_matching=True)
        catalog.obsolete.clear()
        _write_po(path, catalog)


def compiled(lang: str) -> bytes:
    """The ``.mo`` bytes of ``lang``'s ``.po`` as it is now."""
    from babel.messages.mofile import write_mo

    buf = io.BytesIO()
    write_mo(buf, read_po(po_path(lang)))
    return buf.getvalue()


def compile_all() -> None:
    for lang in LANGS:
        po_path(lang).with_suffix(".mo").write_bytes(compiled(lang))


def catalog_problems(template, catalog, lang: str) -> list[str]:
    """One line for each string of ``template`` that ``catalog`` lacks, leaves fuzzy or gets wrong."""
    out = []
    for m in template:
        if not m.id:
            continue
        t = catalog.get(m.id)
        short = " ".join(m.id.split())[:70]
        if t is None or not t.string:
            out.append(f"{lang}: no translation: {short!r}")
        elif t.fuzzy:
            out.append(f"{lang}: fuzzy: {short!r}")
        elif sorted(_PLACEHOLDER.findall(m.id)) != sorted(_PLACEHOLDER.findall(t.string)):
            out.append(f"{lang}: the placeholders differ: {short!r} -> {t.string!r}")
    return out


class GlossaryRow(NamedTuple):
    """One row of docs/glossary.zh_CN.md: the concept, the UI's terms for it, the English words the UI
    uses for it, the words it must not be called (a trailing ``*``: only where the English says it),
    and whether the terms are the lecture's own (its first table) or the tutor's (the second)."""

    gl: str
    terms: tuple[str, ...]
    words: tuple[str, ...]
    rejected: tuple[str, ...]
    lecture: bool


def read_glossary(path: Path = GLOSSARY) -> list[GlossaryRow]:
    """The glossary's rows, from both of its tables.

    A row of the markdown table is ``| GL_AMBIENT | 环境光 | ambient | 不用 |``; several terms or words
    are separated by `` / ``. The rows after the heading ``## 本程序用语`` are the tutor's own terms.
    """
    rows = []
    lecture = True
    split = lambda cell: tuple(w.strip().strip("`") for w in cell.split(" / ") if w.strip())  # noqa: E731
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("## 本程序用语"):
            lecture = False
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if not line.startswith("|") or len(cells) not in (3, 4) or set(cells[0]) <= set("-: ") \
                or cells[0] in ("GL", "concept"):
            continue
        rows.append(GlossaryRow(cells[0].strip("`"), split(cells[1]), split(cells[2]),
                                split(cells[3]) if len(cells) == 4 else (), lecture))
    return rows


def _word_pattern(word: str) -> re.Pattern:
    """A whole English word or phrase (plural s allowed); ``switch … on``: "switch", up to four words, "on"."""
    parts = [re.escape(p.strip().lower()) for p in word.split("…")]
    body = r"s?(?:\s+[^\s.;:,]+){0,4}?\s+".join(parts)
    return re.compile(r"(?<![\w-])" + body + r"s?(?![\w-])")


def glossary_problems(catalog, glossary) -> list[str]:
    """Where a translation does not use the glossary's term for an English word of it, or uses a
    word the glossary rejects.

    Each English word (a whole word; longer phrases first, so "global ambient" is checked as
    全局环境光 before "ambient" as 环境光) found in a message must have one of the row's terms in the
    translation. GL names (GL_AMBIENT, ambient_and_diffuse) are words of their own and are not checked.
    A rejected word is looked for once every accepted term of every row is taken out of the
    translation (聚光灯因子 holds 聚光, a rejected name); one marked ``*`` only in a message whose
    English has a word of its row.
    """
    words = sorted(((w, row) for row in glossary for w in row.words), key=lambda x: -len(x[0]))
    accepted = sorted({t for row in glossary for t in row.terms}, key=len, reverse=True)
    out = []
    for m in catalog:
        if not m.id or not m.string:
            continue
        # placeholders and C file names (light.c) are no words of the text
        text = re.sub(r"\{[a-z_]*\}|\b\w+\.c\b", " ", " ".join(m.id.lower().split()))
        said = set()
        for word, row in words:
            pattern = _word_pattern(word)
            if pattern.search(text):
                said.add(row.gl)
                if not any(t in m.string for t in row.terms):
                    out.append(f"glossary: {word!r} is {' / '.join(row.terms)} here, but "
                               f"{' '.join(m.id.split())[:60]!r} -> {m.string[:60]!r}")
                text = pattern.sub(" ", text)
        rest = m.string
        for t in accepted:
            rest = rest.replace(t, "\0")
        for row in glossary:
            for r in row.rejected:
                only_here = r.endswith("*")
                r = r.rstrip("*")
                if r in rest and (not only_here or row.gl in said):
                    out.append(f"glossary: {r!r} is no name of {row.gl} (say {' / '.join(row.terms)}): "
                               f"{' '.join(m.id.split())[:60]!r} -> {m.string[:60]!r}")
    return out


def check(template=None) -> list[str]:
    template = extract() if template is None else template
    problems = []
    glossary = read_glossary()
    for lang in LANGS:
        catalog = read_po(po_path(lang))
        problems += catalog_problems(template, catalog, lang)
        mo = po_path(lang).with_suffix(".mo")
        if not mo.exists() or mo.read_bytes() != compiled(lang):
            problems.append(f"{lang}: {mo.relative_to(ROOT)} is not the compiled .po: run python scripts/i18n.py compile")
        problems += glossary_problems(catalog, glossary)
    return problems


def main(argv: list[str]) -> int:
    what = argv[0] if argv else "all"
    if what not in ("all", "extract", "update", "compile", "check"):
        print(f"i18n: unknown command {what!r} (all, extract, update, compile, check)", file=sys.stderr)
        return 2
    template = extract()
    if what == "extract":
        _write_po(POT, template)
    if what in ("all", "update"):
        update(template)
    if what in ("all", "compile"):
        compile_all()
    if what in ("all", "check"):
        problems = check(template)
        for p in problems:
            print(p)
        n = sum(1 for m in template if m.id)
        print(f"i18n: {n} strings, {len(problems)} problems", file=sys.stderr)
        return 1 if problems else 0
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
