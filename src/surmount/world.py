"""The contract between the agent and an environment: a :class:`World`.

A world is a simulator with a symbolic face. The agent plans on ``task`` from what ``detect``
reports, executors act with ``step``, and the world says which literals an operator is expected to
bring about (the executors' termination condition β and the monitor's test). Each environment
family (Pick&Place, driving, ...) provides one.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol, runtime_checkable

import numpy as np

from surmount.symbolic.atoms import Atom, Conjunction, State
from surmount.symbolic.structs import GroundOperator, Task


@runtime_checkable
class World(Protocol):
    """What the planning agent and its executors need from an environment."""

    task: Task
    """The base planning task: domain, objects, prior initial facts and the task goal."""
    family_name: str
    """The environment family (novelty names are looked up in its registry)."""

    def reset(self, seed: int | None = None) -> None:
        """Start a new episode (seeded: the same seed gives the same scene)."""

    def step(self, action: np.ndarray) -> None:
        """Apply one primitive action."""

    def detect(self) -> State:
        """The current symbolic state, as the detector sees it."""

    def observation(self) -> np.ndarray:
        """The current sub-symbolic observation (float32 vector)."""

    def expected_effects(self, operator: GroundOperator) -> Conjunction[Atom]:
        """The literals that executing ``operator`` must make true (β and the monitor's test)."""

    @property
    def steps(self) -> int:
        """Primitive steps taken in this episode."""

    @property
    def horizon(self) -> int:
        """Primitive steps per episode."""

    @property
    def time_up(self) -> bool:
        """True once the episode's step budget (horizon) is spent."""

    def info(self) -> dict[str, Any]:
        """Diagnostics for logs (e.g. the simulator's own success flag)."""

    @property
    def action_dim(self) -> int:
        """Size of a primitive action (a Box in [-1, 1]^n)."""

    @property
    def observation_dim(self) -> int:
        """Size of :meth:`observation`."""

    def goal_vector(self) -> np.ndarray:
        """The detector's vector of the current state, in its table's order (goal-conditioned RL)."""

    def goal_literals(self, conjunction: Conjunction[Atom]) -> dict[str, bool | float]:
        """A conjunction as ``{predicate key: truth or value}`` for :mod:`surmount.goals`."""

    def render(self) -> np.ndarray:
        """An RGB image (H, W, 3) of the scene."""

    def close(self) -> None:
        """Release the simulator."""


@runtime_checkable
class RestorableWorld(World, Protocol):
    """A world that can save and restore its simulator state (an impasse's start, for learners)."""

    def save_state(self) -> Any:
        """A snapshot of the simulator and of the novelty-relevant scene state."""

    def restore_state(self, snapshot: Any) -> None:
        """Continue from ``snapshot`` (step counter included)."""


class StepCap:
    """A world whose episode ends once ``left()`` steps are taken in it (or at its own horizon):
    an agent's hard cap on its training steps, spread over its episodes (issue 32). Every other
    attribute, set or read, is the wrapped world's."""

    def __init__(self, world: World, left: Callable[[], int]):
        object.__setattr__(self, "_world", world)
        object.__setattr__(self, "_left", left)

    @property
    def time_up(self) -> bool:
        return self._world.time_up or self._world.steps >= self._left()

    def __getattr__(self, name: str) -> Any:
        return getattr(self._world, name)

    def __setattr__(self, name: str, value: Any) -> None:
        setattr(self._world, name, value)


class StepBudget(StepCap):
    """A world whose episode ends after ``steps`` primitive steps (or at its own horizon): every
    other attribute is the wrapped world's."""

    def __init__(self, world: World, steps: int):
        super().__init__(world, lambda: steps)


class LentWorld:
    """A world lent to an adaptation agent (one that trains in the world it was given, not a new
    one): everything passes through but ``close``, which leaves it open for its owner."""

    def __init__(self, world: Any):
        object.__setattr__(self, "_world", world)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._world, name)

    def __setattr__(self, name: str, value: Any) -> None:
        setattr(self._world, name, value)

    def close(self) -> None:
        pass
