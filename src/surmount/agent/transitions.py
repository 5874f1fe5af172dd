"""The agent's record of what its executors did: one :class:`Transition` per executed operator.

Operator learners (``surmount.learning.operators``) read these: the symbolic state before, the
ground operator the agent executed, the symbolic state after, how many primitive steps it took and
which executor acted. A dataset is a plain JSON-lines file, so traces of any family (or of an IPC
domain) can be scored the same way.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

from surmount.symbolic.atoms import State
from surmount.symbolic.structs import GroundOperator, Task


@dataclass(frozen=True)
class Transition:
    """One executed operator: ``state_before --operator--> state_after``."""

    state_before: State
    operator: GroundOperator
    state_after: State
    steps: int = 0
    executor: str = ""
    succeeded: bool = True
    """Whether the operator's expected effects held afterwards (the monitor's verdict)."""
    episode: int = 0

    def to_json(self) -> dict:
        return {
            "state_before": self.state_before.literals(),
            "operator": str(self.operator),
            "state_after": self.state_after.literals(),
            "steps": self.steps,
            "executor": self.executor,
            "succeeded": self.succeeded,
            "episode": self.episode,
        }

    @classmethod
    def from_json(cls, d: dict, task: Task) -> Transition:
        """Read back :meth:`to_json` against ``task``'s objects and predicates."""
        return cls(
            state_from_literals(d["state_before"], task),
            task.ground_operator(*d["operator"].strip("()").split()),
            state_from_literals(d["state_after"], task),
            int(d.get("steps", 0)),
            d.get("executor", ""),
            bool(d.get("succeeded", True)),
            int(d.get("episode", 0)),
        )


def state_from_literals(literals: Iterable[str], task: Task) -> State:
    """``["(at can pick)", ...]`` -> a :class:`State` of ``task``."""
    return State(frozenset(task.atom(*lit.strip("()").split()) for lit in literals))


class TransitionLog:
    """The transitions an agent recorded, in order; optionally appended to a JSON-lines file."""

    def __init__(self, path: str | Path | None = None):
        self.path = Path(path) if path is not None else None
        self.transitions: list[Transition] = []

    def record(self, transition: Transition) -> None:
        self.transitions.append(transition)
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with self.path.open("a") as f:
                f.write(json.dumps(transition.to_json()) + "\n")

    def __iter__(self) -> Iterator[Transition]:
        return iter(self.transitions)

    def __len__(self) -> int:
        return len(self.transitions)

    @staticmethod
    def read(path: str | Path, task: Task) -> list[Transition]:
        """The transitions of a JSON-lines file written by a log."""
        lines = Path(path).read_text().splitlines()
        return [Transition.from_json(json.loads(line), task) for line in lines if line.strip()]
