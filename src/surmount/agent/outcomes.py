"""What the plan-execute-monitor agent's episodes end with: :class:`EpisodeResult` and each
:class:`Impasse` met on the way (an operator none of whose executors worked, or one that deleted a
fact the rest of the plan needed; :mod:`surmount.agent.agent`'s monitor says which).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from surmount.executors.base import ExecutorResult
from surmount.symbolic.atoms import State
from surmount.symbolic.structs import GroundOperator


@dataclass(frozen=True, repr=False)
class Impasse:
    """Every executor of ``operator`` failed in ``state_before``.

    ``print(impasse)`` says what went wrong: the operator, the check that failed, its effects that
    do not hold and what changed that it does not predict; the whole states are in :meth:`to_json`.
    """

    operator: GroundOperator
    state_before: State
    state_after: State
    tried: tuple[ExecutorResult, ...]
    step: int
    snapshot: Any = None
    """The world's saved state where the operator started, where the world can save one."""
    check: str = "effects"
    """The check that failed: ``effects`` (no executor reached β) or ``causal_link`` (the operator
    reached β but deleted a fact the rest of the plan needed: ``lost``)."""
    lost: tuple[str, ...] = ()
    """The needed facts the operator deleted (``causal_link`` only)."""

    def expected_missing(self) -> list[str]:
        """The operator's effects that do not hold after it: an add effect not seen, a delete
        effect still seen (``(not ...)``)."""
        return self.operator.effects.unsatisfied(self.state_after).literals()

    def unexpected(self) -> list[str]:
        """What changed that the operator does not say it changes: an atom that became true and
        is no add effect, or became false (``(not ...)``) and is no delete effect."""
        became_true, became_false = self.state_after.diff(self.state_before)
        return sorted(str(a) for a in became_true - self.operator.add_effects) + sorted(
            f"(not {a})" for a in became_false - self.operator.delete_effects
        )

    def __str__(self) -> str:
        """What went wrong in a few lines, not the whole states (those are in :meth:`to_json`)."""
        why = "no executor reached its effects" if self.check == "effects" else "it deleted a needed fact"
        tried = ", ".join(f"{r.executor} ({r.status.value})" for r in self.tried) or "none"
        lines = [
            f"impasse on {self.operator} at environment step {self.step}: {why} (check {self.check})",
            f"  expected but missing: {', '.join(self.expected_missing()) or 'nothing'}",
            f"  unexpected: {', '.join(self.unexpected()) or 'nothing'}",
        ]
        if self.lost:
            lines.append(f"  needed later but lost: {', '.join(self.lost)}")
        lines.append(f"  executors tried: {tried}")
        return "\n".join(lines)

    def __repr__(self) -> str:
        return f"Impasse({self.operator}, check={self.check!r}, step={self.step})"

    def to_json(self) -> dict:
        return {
            "check": self.check,
            "lost": list(self.lost),
            "operator": str(self.operator),
            "operator_name": self.operator.name,
            "arguments": [o.name for o in self.operator.objects],
            "state_before": self.state_before.literals(),
            "state_after": self.state_after.literals(),
            "tried": [r.to_json() for r in self.tried],
            "step": self.step,
        }


@dataclass
class EpisodeResult:
    """The outcome of one episode."""

    episode: int
    seed: int | None
    success: bool
    steps: int
    wall_s: float
    impasses: list[Impasse] = field(default_factory=list)
    executed: list[ExecutorResult] = field(default_factory=list)
    plans: int = 0
    reason: str = ""

    def operator_success(self, operator: str) -> bool | None:
        """Whether ``operator`` succeeded when it was last tried (None if never tried)."""
        tried = [r for r in self.executed if r.operator.strip("(").split()[0] == operator]
        return None if not tried else tried[-1].succeeded
