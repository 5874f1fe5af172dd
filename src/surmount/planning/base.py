"""The planner interface: every planner returns a :class:`PlanResult` with a status.

A plan that does not exist is an outcome (``UNSOLVABLE``), not an exception; so is a planner that
runs out of time (``TIMEOUT``) or crashes (``ERROR``). Exceptions are for misuse (an unknown
planner name, a task the planner does not support).
"""

from __future__ import annotations

import enum
import time
from abc import ABC, abstractmethod
from dataclasses import dataclass, field

from surmount.errors import ValidationError
from surmount.symbolic.atoms import State
from surmount.symbolic.structs import GroundOperator, Task


class PlanStatus(enum.Enum):
    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"
    TIMEOUT = "timeout"
    ERROR = "error"


@dataclass(frozen=True)
class PlanStats:
    """What a planner call cost."""

    planner: str
    time_s: float
    expanded: int | None = None
    ground_operators: int | None = None
    cached: bool = False


@dataclass(frozen=True)
class PlanResult:
    """A planner's answer: a status, the plan when solved, statistics and a message."""

    status: PlanStatus
    plan: tuple[GroundOperator, ...] = ()
    stats: PlanStats = field(default_factory=lambda: PlanStats("?", 0.0))
    message: str = ""
    steps: tuple[str, ...] = ()
    """The plan as PDDL action lines, when the planner ran on files Surmount did not read (ADL
    handed to Fast Downward as it is); otherwise empty and ``plan`` holds the operators."""

    @property
    def solved(self) -> bool:
        return self.status is PlanStatus.SOLVED

    @property
    def cost(self) -> int:
        return sum(op.cost for op in self.plan)

    def lines(self) -> list[str]:
        """The plan one action per line in PDDL form: ``(move pick drop gripper)``."""
        return [str(op) for op in self.plan] if self.plan else list(self.steps)


class Planner(ABC):
    """A classical planner. Subclasses implement :meth:`_solve`; :meth:`solve` checks its inputs."""

    name: str = "planner"

    def __init__(self, timeout_s: float = 30.0):
        if not timeout_s > 0:
            raise ValidationError(f"timeout_s must be > 0, got {timeout_s}")
        self.timeout_s = float(timeout_s)

    def solve(self, task: Task, timeout_s: float | None = None) -> PlanResult:
        """Plan for ``task`` within ``timeout_s`` (default: the planner's own)."""
        limit = self.timeout_s if timeout_s is None else float(timeout_s)
        if not limit > 0:
            raise ValidationError(f"timeout_s must be > 0, got {timeout_s}")
        if task.goal_reached(task.init):
            return PlanResult(PlanStatus.SOLVED, (), PlanStats(self.name, 0.0, 0), "goal holds initially")
        start = time.perf_counter()
        try:
            return self._solve(task, limit, start)
        except Exception as e:  # a crash inside a planner is an outcome the agent reacts to
            return PlanResult(
                PlanStatus.ERROR,
                (),
                PlanStats(self.name, time.perf_counter() - start),
                f"{type(e).__name__}: {e}",
            )

    @abstractmethod
    def _solve(self, task: Task, timeout_s: float, start: float) -> PlanResult: ...


def validate_plan(task: Task, plan: tuple[GroundOperator, ...] | list[GroundOperator]) -> tuple[bool, str]:
    """Apply ``plan`` step by step in our own model; say whether it is executable and reaches the goal."""
    state: State = task.init
    for i, op in enumerate(plan):
        if not op.applicable(state):
            return False, f"step {i + 1} {op} is not applicable: unmet {op.precondition.unsatisfied(state)}"
        state = op.apply(state)
    if not task.goal_reached(state):
        return False, f"the plan ends without the goal: unmet {task.goal.unsatisfied(state)}"
    return True, "valid"
