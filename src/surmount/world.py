"""The contract between the agent and an environment: a :class:`World`.

A world is a simulator with a symbolic face. The agent plans on ``task`` from what ``detect``
reports, executors act with ``step``, and the world says which literals an operator is expected to
bring about (the executors' termination condition β and the monitor's test). Each environment
family (Pick&Place, driving, ...) provides one.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np

from surmount.symbolic.structs import Atom, Conjunction, GroundOperator, State, Task


@runtime_checkable
class World(Protocol):
    """What the planning agent and its executors need from an environment."""

    task: Task
    """The base planning task: domain, objects, prior initial facts and the task goal."""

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
    def time_up(self) -> bool:
        """True once the episode's step budget (horizon) is spent."""

    def info(self) -> dict[str, Any]:
        """Diagnostics for logs (e.g. the simulator's own success flag)."""
