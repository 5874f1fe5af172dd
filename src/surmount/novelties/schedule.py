"""Scheduling novelties: inject at a given episode, or at a given step of an episode."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from surmount.errors import ValidationError
from surmount.novelties.base import Novelty, make_novelties, parse_novelty_spec


@dataclass(frozen=True)
class Injection:
    """Apply ``spec`` at ``episode`` (0-based), after ``step`` primitive steps of it (0: at reset)."""

    spec: str
    episode: int = 0
    step: int = 0

    def __post_init__(self) -> None:
        parse_novelty_spec(self.spec)
        if self.episode < 0 or self.step < 0:
            raise ValidationError(f"injection episode and step must be >= 0, got {self.episode}, {self.step}")


@dataclass
class NoveltySchedule:
    """An ordered list of injections; each novelty is seeded from ``seed``."""

    injections: list[Injection] = field(default_factory=list)
    seed: int | None = None

    def at(self, spec: str, episode: int = 0, step: int = 0) -> NoveltySchedule:
        self.injections.append(Injection(spec, episode, step))
        self.injections.sort(key=lambda i: (i.episode, i.step))
        return self


class ScheduledWorld:
    """Wraps a world; applies the schedule's novelties when their episode and step come.

    It implements the :class:`~surmount.world.World` protocol by delegation, so an agent or an
    environment uses it as it would the world itself. Episodes are counted by ``reset``.
    """

    def __init__(self, world, schedule: NoveltySchedule):
        self.world = world
        self.schedule = schedule
        self.episode = -1
        self.applied: list[Novelty] = []
        self._pending = list(schedule.injections)
        self._seeds = np.random.SeedSequence(schedule.seed) if schedule.seed is not None else None

    def __getattr__(self, name):
        return getattr(self.world, name)

    def _inject_due(self) -> None:
        while self._pending and (self._pending[0].episode, self._pending[0].step) <= (
            self.episode,
            self.world.steps,
        ):
            self._inject_due_first()

    def reset(self, seed: int | None = None) -> None:
        self.episode += 1
        # Novelties due at step 0 of this episode apply before the reset, so that the reset
        # places the scene as the novelty wants it.
        while self._pending and self._pending[0].episode <= self.episode and self._pending[0].step == 0:
            self._inject_due_first()
        self.world.reset(seed)

    def _inject_due_first(self) -> None:
        inj = self._pending.pop(0)
        seed = int(self._seeds.spawn(1)[0].generate_state(1)[0]) if self._seeds is not None else None
        for n in make_novelties(inj.spec, seed):
            n.apply(self.world)
            self.applied.append(n)

    def step(self, action) -> None:
        self.world.step(action)
        self._inject_due()

    @property
    def active(self) -> list[str]:
        return [n.name for n in self.applied]
