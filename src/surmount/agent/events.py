"""The agent's decisions as events in ``events.jsonl`` (one JSON object per line)."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from surmount.io import JsonLines


class EventLog:
    """Writes events with a wall-clock stamp and the current context (episode, ...).

    ``EventLog(None)`` discards events but still counts them (tests and benchmarks).
    """

    def __init__(self, path: str | Path | None, **context: Any):
        self._out = JsonLines(path) if path is not None else None
        self._context: dict[str, Any] = dict(context)
        self.counts: dict[str, int] = {}

    def context(self, **values: Any) -> None:
        """Set fields added to every later event."""
        self._context.update(values)

    def emit(self, kind: str, **fields: Any) -> None:
        self.counts[kind] = self.counts.get(kind, 0) + 1
        if self._out is not None:
            self._out.write({"t": round(time.time(), 3), "event": kind, **self._context, **fields})

    def close(self) -> None:
        if self._out is not None:
            self._out.close()
