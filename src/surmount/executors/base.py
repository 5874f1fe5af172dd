"""Executors ⟨I, π, β⟩ and the executor library (seed §III-IV, prior-work-notes §5.2).

An executor runs its policy π from a state where its initiation condition I holds and stops as
soon as β, the operator's expected effects, holds (quirk 1 of §11: the original never stopped on
β), or when its step cap or the episode runs out. Failing is a status, not an exception.
"""

from __future__ import annotations

import enum
import itertools
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from surmount.errors import ValidationError
from surmount.symbolic.structs import Atom, Conjunction, GroundOperator, State
from surmount.world import World


class ExecutorStatus(enum.Enum):
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    TIMED_OUT = "timed_out"
    NOT_APPLICABLE = "not_applicable"


@dataclass(frozen=True)
class ExecutorResult:
    """What one executor did for one operator."""

    executor: str
    operator: str
    status: ExecutorStatus
    steps: int
    state_before: State
    state_after: State
    reason: str = ""

    @property
    def succeeded(self) -> bool:
        return self.status is ExecutorStatus.SUCCEEDED

    def to_json(self) -> dict:
        return {
            "executor": self.executor,
            "operator": self.operator,
            "status": self.status.value,
            "steps": self.steps,
            "reason": self.reason,
            "state_before": self.state_before.literals(),
            "state_after": self.state_after.literals(),
        }


@runtime_checkable
class Policy(Protocol):
    """π: maps the world's current state to a primitive action."""

    def reset(self, world: World, operator: GroundOperator) -> None:
        """Called once when the executor starts (scripted policies reset their phase here)."""

    def act(self, world: World) -> np.ndarray | None:
        """The next action, or None to give up (the executor then fails)."""


_counter = itertools.count()


@dataclass(eq=False)
class Executor:
    """An executor ⟨I, π, β⟩ for one lifted operator.

    ``initiation`` is I as a conjunction of ground literals (None: applicable everywhere, Q8 of
    §12); β is supplied per call (the grounded operator's expected effects).
    """

    name: str
    operator: str
    policy: Policy
    max_steps: int = 500
    initiation: Conjunction[Atom] | None = None
    novelty_pattern: frozenset[str] = frozenset()
    kind: str = "control"
    """"control" (a policy over primitive actions) or "skill" (a policy over existing options)."""
    meta: dict = field(default_factory=dict)
    order: int = field(default_factory=lambda: next(_counter), repr=False)

    def __post_init__(self) -> None:
        if self.max_steps <= 0:
            raise ValidationError(f"executor {self.name!r}: max_steps must be > 0, got {self.max_steps}")
        if self.kind not in ("control", "skill"):
            raise ValidationError(
                f"executor {self.name!r}: kind must be 'control' or 'skill', got {self.kind!r}"
            )

    def applicable(self, state: State) -> bool:
        """I(s)."""
        return self.initiation is None or self.initiation.holds(state)

    def execute(self, world: World, operator: GroundOperator, beta: Conjunction[Atom]) -> ExecutorResult:
        """Run π until β holds, π gives up, ``max_steps`` pass or the episode ends."""
        before = world.detect()
        if operator.name != self.operator:
            raise ValidationError(f"executor {self.name!r} is for {self.operator!r}, not {operator.name!r}")
        if not self.applicable(before):
            return ExecutorResult(
                self.name, str(operator), ExecutorStatus.NOT_APPLICABLE, 0, before, before, "I does not hold"
            )
        if beta.holds(before):
            return ExecutorResult(
                self.name, str(operator), ExecutorStatus.SUCCEEDED, 0, before, before, "β held already"
            )
        self.policy.reset(world, operator)
        state = before
        for step in range(1, self.max_steps + 1):
            if world.time_up:
                return ExecutorResult(
                    self.name,
                    str(operator),
                    ExecutorStatus.TIMED_OUT,
                    step - 1,
                    before,
                    state,
                    "episode time limit",
                )
            action = self.policy.act(world)
            if action is None:
                return ExecutorResult(
                    self.name, str(operator), ExecutorStatus.FAILED, step - 1, before, state, "policy gave up"
                )
            world.step(action)
            state = world.detect()
            if beta.holds(state):  # stop as soon as β holds (§11 quirk 1)
                return ExecutorResult(self.name, str(operator), ExecutorStatus.SUCCEEDED, step, before, state)
        return ExecutorResult(
            self.name,
            str(operator),
            ExecutorStatus.TIMED_OUT,
            self.max_steps,
            before,
            state,
            f"β unmet after {self.max_steps} steps: {beta.unsatisfied(state)}",
        )


class ExecutorLibrary:
    """Maps each operator to its ordered executors and chooses among them (§5.2)."""

    def __init__(self, executors: Iterable[Executor] = ()):
        self._by_operator: dict[str, list[Executor]] = {}
        for x in executors:
            self.add(x)

    def add(self, executor: Executor) -> None:
        names = {x.name for xs in self._by_operator.values() for x in xs}
        if executor.name in names:
            raise ValidationError(f"an executor named {executor.name!r} is already in the library")
        self._by_operator.setdefault(executor.operator, []).append(executor)

    def remove(self, name: str) -> None:
        for xs in self._by_operator.values():
            xs[:] = [x for x in xs if x.name != name]

    def executors(self, operator: str) -> list[Executor]:
        return list(self._by_operator.get(operator, []))

    def __iter__(self):
        return (x for xs in self._by_operator.values() for x in xs)

    def __len__(self) -> int:
        return sum(len(xs) for xs in self._by_operator.values())

    def candidates(
        self, operator: str, state: State, novelty_patterns: frozenset[str] = frozenset()
    ) -> list[Executor]:
        """Executors of ``operator`` whose I holds in ``state``, best first (§5.2).

        Best = the largest overlap between its novelty pattern and the currently known novelty
        patterns; ties go to the executor trained on fewer patterns (more general), then to the
        one added first.
        """
        usable = [x for x in self._by_operator.get(operator, []) if x.applicable(state)]
        return sorted(
            usable,
            key=lambda x: (-len(x.novelty_pattern & novelty_patterns), len(x.novelty_pattern), x.order),
        )
