"""Each exercise's solved state, attempts and best score, kept as ``progress.json`` in the settings directory.

A file that is missing, unreadable or not what this module writes counts as no
progress (the window says nothing is lost but that file); writes are atomic.
No GL, no imgui here.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

from ..i18n import _
from ..scene import atomic_write

FILE_NAME = "progress.json"
MAX_BYTES = 1 << 20


@dataclass
class Record:
    attempts: int = 0
    solved: bool = False
    best: float = 0.0


class Progress:
    """The records of one settings directory (``folder`` None: kept in memory only)."""

    def __init__(self, folder: Path | None) -> None:
        self.path = None if folder is None else Path(folder) / FILE_NAME
        self.records: dict[str, Record] = self._read()
        self.error = ""

    def _read(self) -> dict[str, Record]:
        if self.path is None:
            return {}
        try:
            if not self.path.is_file() or self.path.stat().st_size > MAX_BYTES:
                return {}
            data = json.loads(self.path.read_text(encoding="utf-8"))
        except (OSError, ValueError, RecursionError):
            return {}
        out = {}
        if isinstance(data, dict):
            for name, r in data.items():
                if isinstance(r, dict):
                    a, s, b = r.get("attempts", 0), r.get("solved", False), r.get("best", 0.0)
                    if isinstance(a, int) and isinstance(s, bool) and isinstance(b, (int, float)):
                        out[str(name)] = Record(max(a, 0), s, float(min(max(b, 0.0), 1.0)))
        return out

    def get(self, name: str) -> Record:
        return self.records.get(name, Record())

    def attempt(self, name: str, score: float, passed: bool) -> Record:
        """Count one check of ``name``; a pass marks it solved (for good)."""
        r = self.records.setdefault(name, Record())
        r.attempts += 1
        r.best = max(r.best, float(score))
        r.solved = r.solved or passed
        self.save()
        return r

    def save(self) -> None:
        if self.path is None:
            return
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            text = json.dumps({k: asdict(v) for k, v in sorted(self.records.items())}, indent=1)
            atomic_write(self.path, text.encode("utf-8"))
            self.error = ""
        except OSError as e:
            self.error = _("progress is not saved: {path} cannot be written ({error})").format(
                path=self.path, error=e.strerror or e)
