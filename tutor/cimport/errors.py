"""The one error the importer raises: ``PROGRAM.c:LINE: what``."""

from __future__ import annotations


class CImportError(Exception):
    """A program the importer cannot follow; ``str()`` is the one line to show."""

    def __init__(self, program: str, line: int, what: str):
        self.program, self.line, self.what = program, line, what
        super().__init__(f"{program}:{line}: {what}" if line else f"{program}: {what}")
