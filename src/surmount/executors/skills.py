"""Skill executors: policies over existing executors (options), seed §IV-A.

A :class:`SequencePolicy` hands over to a fixed list of (executor, ground operator) options in
order — the simplest skill, what a local novelty needs when the same executors recombined get
around it (e.g. *move* through the activate area under Door). A learned skill (a PPO policy over a
``Discrete`` choice of options) implements the same :class:`~surmount.executors.base.Policy`.
"""

from __future__ import annotations

from collections.abc import Sequence

from surmount.executors.base import Executor, Option
from surmount.symbolic.structs import GroundOperator


class SequencePolicy:
    """Runs ``options`` one after the other; gives up when one of them fails."""

    def __init__(self, options: Sequence[tuple[Executor, GroundOperator]]):
        self.options = tuple(options)
        self._next = 0
        self._last: Option | None = None

    def reset(self, world, operator) -> None:
        self._next, self._last = 0, None

    def act(self, world):
        # the previous option must have brought about its operator's effects
        last = self._last
        if last is not None and not world.expected_effects(last.operator).holds(world.detect()):
            return None
        if self._next >= len(self.options):
            return None
        executor, op = self.options[self._next]
        self._next += 1
        self._last = Option(executor, op)
        return self._last


def sequence_executor(
    name: str, operator: str, options: Sequence[tuple[Executor, GroundOperator]], **kw
) -> Executor:
    """A skill executor for ``operator`` that runs ``options`` in order."""
    return Executor(name, operator, SequencePolicy(options), kind="skill", meta={"type": "sequence"}, **kw)
