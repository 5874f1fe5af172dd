"""Early failure detection: stop an executor that no longer comes closer to its expected effects.

An executor runs until β holds, its policy gives up, or its step cap passes (:mod:`.base`). One
that a novelty broke often neither gives up nor reaches β: it pushes against a pillar, or drives
the wrong way, until its cap. :class:`StallWatch` fails it once ``steps`` primitive steps pass
without progress toward β, so the agent can try the operator's next executor from where it is,
with the episode's steps still left. Progress is :func:`beta_distance`: β's unmet literals and the
detector's distances to its unmet positive atoms.
"""

from __future__ import annotations

import math
from typing import Any

from surmount.errors import ValidationError
from surmount.symbolic.atoms import Atom, Conjunction

PROGRESS_EPS = 1e-3
"""A decrease of :func:`beta_distance` smaller than this is no progress (a millimetre, in metres)."""


def beta_distance(world: Any, beta: Conjunction[Atom], cap: float = math.inf) -> float:
    """How far ``world`` is from ``beta``: the number of its unmet literals, plus, for each unmet
    positive atom that the world's detector measures as a distance, that distance (at most ``cap``)."""
    unmet = beta.unsatisfied(world.detect())
    value = float(len(unmet))
    detector = getattr(world, "detector", None)
    if detector is not None and hasattr(detector, "key_of"):
        vector = world.goal_vector()
        for atom in unmet.positive:
            key = detector.key_of.get(atom)
            if key is not None:
                value += min(float(vector[detector.table.index(key)]), cap)
    return value


class StallWatch:
    """Fails a running executor after ``steps`` primitive steps without progress toward ``beta``.

    Called by :meth:`~surmount.executors.base.Executor.execute` after each primitive step (a
    skill: after each option, with the option's steps); returns the reason to stop, or None.
    """

    def __init__(self, world: Any, beta: Conjunction[Atom], steps: int):
        if steps <= 0:
            raise ValidationError(f"stall steps must be > 0, got {steps}")
        self.beta, self.steps = beta, steps
        self.best = beta_distance(world, beta)
        self.since = 0

    def __call__(self, world: Any, steps: int) -> str | None:
        distance = beta_distance(world, self.beta)
        if distance < self.best - PROGRESS_EPS:
            self.best, self.since = distance, 0
            return None
        self.since += steps
        if self.since >= self.steps:
            return (
                f"no progress toward β for {self.since} steps (distance {distance:.3f}, best {self.best:.3f})"
            )
        return None
