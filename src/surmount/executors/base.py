"""Executors ⟨I, π, β⟩ and the executor library (seed §III-IV, prior-work-notes §5.2).

An executor runs its policy π from a state where its initiation condition I holds and stops as
soon as β, the operator's expected effects, holds (quirk 1 of §11: the original never stopped on
β), or when its step cap or the episode runs out. Failing is a status, not an exception.

Executors are options (seed §IV-A, the nested hierarchy): a *control* executor's policy returns
primitive actions; a *skill* executor's policy returns an :class:`Option` (hand over to a
sub-executor for a ground operator until that one's β holds or it stops), and its result nests the
results of its children. A skill fails with an option that gave up or could not start.
"""

from __future__ import annotations

import enum
import itertools
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from surmount.errors import ValidationError
from surmount.symbolic.atoms import Atom, Conjunction, State
from surmount.symbolic.structs import GroundOperator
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
    children: tuple[ExecutorResult, ...] = ()
    """The results of the sub-executors a skill executor handed over to, in order."""

    @property
    def succeeded(self) -> bool:
        return self.status is ExecutorStatus.SUCCEEDED

    def to_json(self) -> dict:
        out: dict[str, Any] = {
            "executor": self.executor,
            "operator": self.operator,
            "status": self.status.value,
            "steps": self.steps,
            "reason": self.reason,
            "state_before": self.state_before.literals(),
            "state_after": self.state_after.literals(),
        }
        if self.children:
            out["children"] = [c.to_json() for c in self.children]
        return out


@dataclass(frozen=True)
class Option:
    """A skill policy's decision: run ``executor`` for ``operator`` (its β is the world's
    expected effects of ``operator``) for at most ``max_steps`` primitive steps."""

    executor: Executor
    operator: GroundOperator
    max_steps: int | None = None


@runtime_checkable
class Policy(Protocol):
    """π: maps the world's current state to a primitive action (control) or an :class:`Option`
    (skill)."""

    def reset(self, world: World, operator: GroundOperator) -> None:
        """Called once when the executor starts (scripted policies reset their phase here)."""

    def act(self, world: World) -> np.ndarray | Option | None:
        """The next action or option, or None to give up (the executor then fails)."""


_counter = itertools.count()

Watch = Callable[[World, int], str | None]
"""Called with the world and the primitive steps just taken while an executor runs; a reason
returned stops it as failed (early failure detection: :class:`~surmount.executors.watch.StallWatch`)."""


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
    also: tuple[str, ...] = ()
    """Further operators it runs (a control executor learned for a global novelty serves every
    operator whose dynamics it changes); the library lists it under each."""
    order: int = field(default_factory=lambda: next(_counter), repr=False)

    def __post_init__(self) -> None:
        if self.max_steps <= 0:
            raise ValidationError(f"executor {self.name!r}: max_steps must be > 0, got {self.max_steps}")
        if self.kind not in ("control", "skill"):
            raise ValidationError(
                f"executor {self.name!r}: kind must be 'control' or 'skill', got {self.kind!r}"
            )

    @property
    def operators(self) -> tuple[str, ...]:
        """Every operator it runs: :attr:`operator`, then :attr:`also`."""
        return (self.operator, *self.also)

    def applicable(self, state: State) -> bool:
        """I(s)."""
        return self.initiation is None or self.initiation.holds(state)

    def execute(
        self,
        world: World,
        operator: GroundOperator,
        beta: Conjunction[Atom],
        max_steps: int | None = None,
        watch: Watch | None = None,
    ) -> ExecutorResult:
        """Run π until β holds, π gives up, the step cap passes, the episode ends, or ``watch``
        (called after each primitive step, a skill's after each option) says it failed.

        The cap is ``max_steps`` (given by a parent skill) or the executor's own, whichever is less.
        """
        before = world.detect()
        if operator.name not in self.operators:
            raise ValidationError(
                f"executor {self.name!r} is for {', '.join(self.operators)}, not {operator.name!r}"
            )
        if not self.applicable(before):
            return self._result(operator, ExecutorStatus.NOT_APPLICABLE, 0, before, before, "I does not hold")
        if beta.holds(before):
            return self._result(operator, ExecutorStatus.SUCCEEDED, 0, before, before, "β held already")
        cap = self.max_steps if max_steps is None else min(self.max_steps, max_steps)
        self.policy.reset(world, operator)
        state, steps = before, 0
        children: list[ExecutorResult] = []
        while steps < cap:
            if world.time_up:
                return self._result(
                    operator, ExecutorStatus.TIMED_OUT, steps, before, state, "episode time limit", children
                )
            decision = self.policy.act(world)
            if decision is None:
                return self._result(
                    operator, ExecutorStatus.FAILED, steps, before, state, "policy gave up", children
                )
            if isinstance(decision, Option):
                child = self._run_option(world, decision, cap - steps)
                children.append(child)
                steps += max(child.steps, 1)  # an option that did nothing still costs a decision
                state = world.detect()
                if beta.holds(state):
                    return self._result(
                        operator, ExecutorStatus.SUCCEEDED, steps, before, state, "", children
                    )
                if child.status in (ExecutorStatus.FAILED, ExecutorStatus.NOT_APPLICABLE):
                    # an option that gave up (crashed, stalled) or could not start leaves the skill
                    # where it cannot go on: the skill fails with it
                    reason = f"option {child.executor} {child.status.value}: {child.reason}"
                    return self._result(
                        operator, ExecutorStatus.FAILED, steps, before, state, reason, children
                    )
                stalled = watch(world, max(child.steps, 1)) if watch is not None else None
                if stalled:
                    return self._result(
                        operator, ExecutorStatus.FAILED, steps, before, state, stalled, children
                    )
                continue
            self._check_kind("control", "a primitive action")
            world.step(decision)
            steps += 1
            state = world.detect()
            if beta.holds(state):  # stop as soon as β holds (§11 quirk 1)
                return self._result(operator, ExecutorStatus.SUCCEEDED, steps, before, state, "", children)
            stalled = watch(world, 1) if watch is not None else None
            if stalled:
                return self._result(operator, ExecutorStatus.FAILED, steps, before, state, stalled, children)
        return self._result(
            operator,
            ExecutorStatus.TIMED_OUT,
            steps,
            before,
            state,
            f"β unmet after {cap} steps: {beta.unsatisfied(state)}",
            children,
        )

    def _run_option(self, world: World, option: Option, budget: int) -> ExecutorResult:
        self._check_kind("skill", "an option")
        cap = budget if option.max_steps is None else min(budget, option.max_steps)
        return option.executor.execute(world, option.operator, world.expected_effects(option.operator), cap)

    def _check_kind(self, kind: str, what: str) -> None:
        if self.kind != kind:
            raise ValidationError(
                f"executor {self.name!r} is a {self.kind} executor; its policy returned {what}"
            )

    def _result(
        self,
        operator: GroundOperator,
        status: ExecutorStatus,
        steps: int,
        before: State,
        after: State,
        reason: str = "",
        children: list[ExecutorResult] | None = None,
    ) -> ExecutorResult:
        return ExecutorResult(
            self.name, str(operator), status, steps, before, after, reason, tuple(children or ())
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
        for operator in executor.operators:
            self._by_operator.setdefault(operator, []).append(executor)

    def remove(self, name: str) -> None:
        for xs in self._by_operator.values():
            xs[:] = [x for x in xs if x.name != name]

    def executors(self, operator: str) -> list[Executor]:
        return list(self._by_operator.get(operator, []))

    def applicable(self, operator: str, state: State) -> list[Executor]:
        """Executors of ``operator`` whose I holds in ``state``, in the order they were added."""
        return [x for x in self._by_operator.get(operator, []) if x.applicable(state)]

    def __iter__(self):
        seen: set[int] = set()
        for xs in self._by_operator.values():
            for x in xs:
                if id(x) not in seen:
                    seen.add(id(x))
                    yield x

    def __len__(self) -> int:
        return sum(1 for _ in self)

    def candidates(
        self, operator: str, state: State, novelty_patterns: frozenset[str] = frozenset()
    ) -> list[Executor]:
        """Executors of ``operator`` whose I holds in ``state``, best first (§5.2).

        Best = the largest overlap between its novelty pattern and the currently known novelty
        patterns; ties go to the executor trained on fewer patterns (more general), then to the
        one added first. This is the paper's label rule (``AgentConfig.selection = "label"``); the
        rule that uses only what the agent observed is
        :class:`~surmount.executors.selection.ObservedSelection`.
        """
        return sorted(
            self.applicable(operator, state),
            key=lambda x: (-len(x.novelty_pattern & novelty_patterns), len(x.novelty_pattern), x.order),
        )
