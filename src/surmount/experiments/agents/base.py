"""The adaptation-agent plug-in interface.

An adaptation agent learns a new executor for an operator that failed under a novelty. The harness
gives it an :class:`AdaptContext` (which operator, which novelty, the failure state, the seed, where
to write), calls :meth:`learn` in slices of environment steps, asks for the :meth:`executor` to
evaluate, and :meth:`save`/:meth:`load` it at every checkpoint. Register a new agent with
:func:`register_agent`; the harness needs no edit.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

from surmount.registry import Registry
from surmount.symbolic.structs import Atom, Conjunction, GroundOperator, State


@dataclass
class AdaptContext:
    """What the harness tells an adaptation agent."""

    env: str
    novelty: str | None
    operator: GroundOperator
    failure_state: State
    initiation: Conjunction[Atom] | None
    seed: int
    out: Path
    world_config: dict[str, Any] = field(default_factory=dict)
    base_task: Any = None
    """The base planning task (HyGOAL plans in its restricted domain)."""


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

    @abstractmethod
    def save_executor(self, path: Path) -> None:
        """Save the final executor (its policy and a JSON sidecar); ``load_executor`` reads it."""

    def describe_executor(self) -> dict[str, Any]:
        """The JSON sidecar saved with the final executor (what it was trained for)."""
        return {"agent": self.name, "operator": str(self.context.operator), "novelty": self.context.novelty}

    def close(self) -> None:  # noqa: B027 - optional hook
        """Release environments."""


AGENTS: Registry[type[AdaptationAgent]] = Registry("agent")


def register_agent(name: str, description: str = ""):
    """Class decorator: register an :class:`AdaptationAgent` under ``name``."""

    return AGENTS.class_decorator(name, description)
