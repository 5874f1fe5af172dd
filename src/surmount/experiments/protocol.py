"""The adaptation protocol of the paper (seed §V, prior-work-notes §6.5), declared once.

Train in slices of ``eval_every`` steps up to ``max_steps``; after each slice evaluate the whole
agent on ``eval_episodes`` episodes seeded ``eval_seed + i``; the run has converged at the first
evaluation whose success rate reaches ``threshold`` (``T_adapt`` is its step count, else the cap).

One rule for every agent (issue 32): ``max_steps`` is a hard cap on every environment step an
agent takes (exploration, verification, search trials and RL alike), and the harness evaluates at
every multiple of ``eval_every``. An agent that offers a repair before the next grid point (the
unified agent, after verifying one) is evaluated there too; ``T_adapt`` is the training steps taken
at the first evaluation, on the grid or offered, that reaches the threshold, and
``T_adapt_grid`` the grid point at or after it (what an agent evaluated on the grid alone would be
credited with). Both are in every run's summary.

:class:`ProtocolConfig` is embedded in the adaptation, sweep and sequence configs: they inherit its
fields (flat in their YAML files, as before) and pass them on with
:meth:`ProtocolConfig.protocol_fields`, so no protocol field is copied by hand.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from surmount.errors import ValidationError
from surmount.seeds import check_evaluation_seeds


class Scored(Protocol):
    """What the protocol reads of an evaluation."""

    @property
    def steps(self) -> int: ...

    @property
    def success_rate(self) -> float: ...


@dataclass(frozen=True)
class ProtocolConfig:
    """How an adaptation is trained and evaluated. Defaults are the paper's protocol."""

    max_steps: int = 500_000
    """Training-step cap."""
    eval_every: int = 20_000
    """Training steps between evaluations (evaluation steps are not training steps)."""
    eval_episodes: int = 20
    """Full-task episodes per evaluation."""
    threshold: float = 0.8
    """Convergence: evaluated success rate ≥ threshold."""
    stop_at_convergence: bool = True
    eval_seed: int = 100_000
    """Evaluation episode i uses seed eval_seed + i, the same at every evaluation; below
    :data:`surmount.seeds.TRAINING_SEED_BASE`, where no training episode draws its seed."""
    eval_fallback: bool = False
    """``False`` (default): the learned executor is evaluated alone for its operator, so that its
    side effects (a drift through the activate area that unlocks the door) followed by the
    scripted executor do not count as adaptation. ``True`` (the paper's agent library): when the
    learned executor fails, the failed operator's other executors are tried after it."""

    def __post_init__(self) -> None:
        for name in ("max_steps", "eval_every", "eval_episodes"):
            if getattr(self, name) <= 0:
                raise ValidationError(f"{name} must be > 0, got {getattr(self, name)}")
        if not 0.0 < self.threshold <= 1.0:
            raise ValidationError(f"threshold must be in (0, 1], got {self.threshold}")
        check_evaluation_seeds(self.eval_seed, self.eval_episodes)

    def protocol_fields(self) -> dict[str, Any]:
        """This config's protocol fields, to build another config with the same protocol."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(ProtocolConfig)}

    @property
    def protocol(self) -> ProtocolConfig:
        """The protocol alone (of an adaptation, sweep or sequence config)."""
        return ProtocolConfig(**self.protocol_fields())

    def next_slice(self, steps: int) -> int:
        """Training steps from ``steps`` to the next evaluation (or to the cap)."""
        return min(self.eval_every - steps % self.eval_every, self.max_steps - steps)

    def grid_point(self, steps: int) -> int:
        """The evaluation grid's point at or after ``steps`` (at most the cap)."""
        return min(-(-steps // self.eval_every) * self.eval_every, self.max_steps)

    def converged_at(self, evaluations: Sequence[Scored]) -> Scored | None:
        """The first evaluation with success ≥ threshold, or None."""
        return next((e for e in evaluations if e.success_rate >= self.threshold), None)

    def done(self, steps: int, evaluations: Sequence[Scored]) -> bool:
        """Training stops at the cap, or at convergence when ``stop_at_convergence``."""
        if steps >= self.max_steps:
            return True
        return self.stop_at_convergence and self.converged_at(evaluations) is not None

    def outcome(self, evaluations: Sequence[Scored]) -> dict[str, Any]:
        """``T_adapt`` and ``T_adapt_grid`` (module docstring), ``success_post`` (at convergence,
        else the last evaluation) and ``converged``."""
        first = self.converged_at(evaluations)
        post = first if first is not None else (evaluations[-1] if evaluations else None)
        return {
            "T_adapt": first.steps if first is not None else self.max_steps,
            "T_adapt_grid": self.grid_point(first.steps) if first is not None else self.max_steps,
            "success_post": post.success_rate if post is not None else 0.0,
            "converged": first is not None,
        }
