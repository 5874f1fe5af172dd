"""Helpers of the tests that cut a run after its first checkpoint and resume it."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from surmount.experiments import harness
from surmount.experiments.harness import AdaptConfig, run_adaptation


def rows(run: Path) -> list[dict]:
    """A run's ``results.csv`` rows without their wall times (which differ from run to run)."""
    with open(run / "results.csv") as f:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]


class _Cut(Exception):
    pass


def cut_after_first_checkpoint(config: AdaptConfig, out: Path, monkeypatch) -> None:
    """Run ``config`` into ``out`` and kill it just after its first checkpoint is written."""
    saved = harness._Adaptation._checkpoint

    def cut_after_the_first(self, agent):
        saved(self, agent)
        raise _Cut

    monkeypatch.setattr(harness._Adaptation, "_checkpoint", cut_after_the_first)
    with pytest.raises(_Cut):
        run_adaptation(config, out, progress=False)
    monkeypatch.setattr(harness._Adaptation, "_checkpoint", saved)
