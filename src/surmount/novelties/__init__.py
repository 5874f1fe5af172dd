"""Novelties: named, registered, seeded, reversible changes to a world, and their schedules."""

from surmount.novelties import pickplace as _pickplace  # noqa: F401  (registers the five)
from surmount.novelties.base import (
    NOVELTIES,
    LayoutNovelty,
    MJCFNovelty,
    Novelty,
    apply_novelties,
    make_novelties,
    parse_novelty_spec,
    register_novelty,
    revert_novelties,
)
from surmount.novelties.schedule import NoveltySchedule, ScheduledWorld

__all__ = [
    "NOVELTIES",
    "LayoutNovelty",
    "MJCFNovelty",
    "Novelty",
    "NoveltySchedule",
    "ScheduledWorld",
    "apply_novelties",
    "make_novelties",
    "parse_novelty_spec",
    "register_novelty",
    "revert_novelties",
]
