"""The adaptation-agent plug-in interface.

An adaptation agent learns a new executor for an operator that failed under a novelty. The harness
gives it an :class:`AdaptContext`: the family, the impasse (which operator failed, in which state,
with a snapshot where the world can save one), a factory for its training world (the novelty
already in it: an agent never builds a world from a novelty's name), the agent's task, the seed and
where to write. It calls :meth:`learn` in slices of environment steps, asks for the
:meth:`executor` to evaluate, and :meth:`save`/:meth:`load` it at every checkpoint. Register a new
agent with :func:`register_agent`; the harness needs no edit.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

from surmount.config import to_dict
from surmount.registry import Registry
from surmount.symbolic.atoms import Atom, Conjunction, State
from surmount.symbolic.structs import GroundOperator, Task


@dataclass
class AdaptContext:
    """What the harness tells an adaptation agent."""

    family: Any
    """The :class:`~surmount.envs.family.EnvFamily` of the world."""
    operator: GroundOperator
    failure_state: State
    initiation: Conjunction[Atom] | None
    seed: int
    out: Path
    make_world: Callable[[], Any]
    """A fresh training world like the one of the impasse (its novelties applied, seeded)."""
    task: Task
    """The agent's task (HyGOAL plans in its restricted domain)."""
    novelty_label: str | None = None
    """The novelty's label, only to tag the learned executor for the library's selection rule
    (§5.2); an agent never explores, searches or learns with it."""
    impasse: Any = None
    """The :class:`~surmount.agent.Impasse` (with ``snapshot`` where the world saved one)."""

    @property
    def novelty_pattern(self) -> frozenset[str]:
        return frozenset((self.novelty_label or "").split("+")) - {""}


StepCallback = Callable[[int, dict[str, float]], bool]
"""Called after every environment step with (steps so far, metrics); return False to stop."""


class AdaptationAgent(ABC):
    """Learns an executor for ``context.operator``; see the module docstring."""

    name: ClassVar[str] = "agent"
    description: ClassVar[str] = ""
    Config: ClassVar[type] = object

    def __init__(self, config: Any, context: AdaptContext):
        self.config = config
        self.context = context

    @classmethod
    def check(cls, config: Any, family: Any, novelty: str) -> None:
        """Refuse, before anything is written, a run this agent cannot do (a clear error)."""
        return None

    @abstractmethod
    def setup(self) -> None:
        """Build the training environment and the learner (called once, before learn/load)."""

    @abstractmethod
    def learn(self, steps: int, callback: StepCallback | None = None) -> None:
        """Train for ``steps`` more environment steps."""

    @property
    @abstractmethod
    def steps(self) -> int:
        """Environment steps trained so far."""

    @abstractmethod
    def executor(self, name: str):
        """The learned executor (an :class:`~surmount.executors.Executor`) for the operator."""

    @abstractmethod
    def save(self, path: Path) -> None:
        """Save everything needed to continue exactly: policy, optimiser, replay buffer, RNGs."""

    @abstractmethod
    def load(self, path: Path) -> None:
        """Restore what :meth:`save` wrote (after :meth:`setup`)."""

    def warm_start(self, executor) -> None:  # noqa: B027 - optional hook
        """Start from ``executor``'s policy (transfer); agents that cannot simply ignore it."""

    def evaluated(  # noqa: B027 - optional hook
        self, success_rate: float, met: bool, failures_where: float | None = None
    ) -> None:
        """Told after every evaluation of the full task: its success rate, whether it met the
        run's threshold, and of its failed episodes the share whose first failure was where this
        agent's executor applies (its operator, its I; None: none failed). An agent that
        changes learner on its executor's evaluation (the hierarchy's ``locality=escalate``) reads
        it; the others ignore it."""

    @abstractmethod
    def save_executor(self, path: Path) -> None:
        """Save the final executor (its policy and a JSON sidecar); ``load_executor`` reads it."""

    @classmethod
    def load_executor(cls, path: Path, task: Task, family: Any, name: str | None = None):
        """Rebuild an executor that :meth:`save_executor` wrote."""
        raise NotImplementedError(f"agent {cls.name!r} cannot load saved executors")

    def describe_executor(self) -> dict[str, Any]:
        """The JSON sidecar saved with the final executor: what it was trained for (STYLE habit 7)."""

        ctx = self.context
        return {
            "agent": self.name,
            "family": ctx.family.name,
            "operator": str(ctx.operator),
            "novelty": ctx.novelty_label,
            "initiation": ctx.initiation.literals() if ctx.initiation else None,
            "steps": self.steps,
            "config": to_dict(self.config),
        }

    def close(self) -> None:  # noqa: B027 - optional hook
        """Release environments."""


AGENTS: Registry[type[AdaptationAgent]] = Registry("agent")


def register_agent(name: str, description: str = ""):
    """Class decorator: register an :class:`AdaptationAgent` under ``name``."""

    return AGENTS.class_decorator(name, description)
