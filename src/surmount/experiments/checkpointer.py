"""Checkpoints that survive a kill at any moment: write aside, then two renames.

A checkpoint is a folder ``DIR/latest``: what the learner saves (policy, optimiser, replay buffer
and RNG states as data, see :mod:`surmount.experiments.checkpoint`) and ``harness.json``, the run's
own state. A new one is written to ``DIR/tmp``; then ``latest`` becomes ``old`` and ``tmp`` becomes
``latest``. A kill between the two renames leaves only ``old``, which :meth:`Checkpointer.latest`
takes back; a kill while writing leaves ``tmp``, which the next checkpoint discards.
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

from surmount.io import atomic_write_json

STATE_FILE = "harness.json"


class Checkpointer:
    """The checkpoints of one run, in ``directory``; see the module docstring."""

    def __init__(self, directory: str | Path):
        self.directory = Path(directory)

    def save(self, write: Callable[[Path], None], state: dict[str, Any]) -> None:
        """Replace the checkpoint by what ``write(folder)`` writes, plus ``state`` (JSON)."""
        tmp = self.directory / "tmp"
        shutil.rmtree(tmp, ignore_errors=True)
        write(tmp)
        atomic_write_json(tmp / STATE_FILE, state)
        latest, old = self.directory / "latest", self.directory / "old"
        shutil.rmtree(old, ignore_errors=True)
        if latest.exists():
            latest.rename(old)
        tmp.rename(latest)
        shutil.rmtree(old, ignore_errors=True)

    def latest(self) -> Path | None:
        """The folder of the last complete checkpoint, or None."""
        latest, old = self.directory / "latest", self.directory / "old"
        if not latest.exists() and old.exists():  # killed between the two renames
            old.rename(latest)
        return latest if latest.exists() else None

    def restore(self, read: Callable[[Path], None]) -> dict[str, Any] | None:
        """``read(folder)`` the last checkpoint and return its state; None if there is none."""
        folder = self.latest()
        if folder is None:
            return None
        read(folder)
        return json.loads((folder / STATE_FILE).read_text())
