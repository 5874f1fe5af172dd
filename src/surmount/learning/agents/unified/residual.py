"""Stage 3, residual control learning (:mod:`surmount.learning.agents.residual`): when the search
spent its trials without a verified executor, SAC learns a correction of the best searched
executor (its mean starts at zero: the policy starts as that executor). Its executor is offered
after every slice, so the harness evaluates it after every slice; resolving here is **global** (a
new control executor). It has no budget of its own: it trains until the run's cap.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from surmount.executors.base import Executor
from surmount.learning.agents.residual import ResidualAgent
from surmount.learning.agents.unified.stage import GOING_ON, OFFERED, Outcome, Stage, StageContext
from surmount.learning.skill_search import as_json


class ResidualStage(Stage):
    """SAC on a correction of the best searched executor (``enabled``: ``UnifiedConfig.residual``)."""

    name = "residual"

    def __init__(self, enabled: bool):
        self.enabled = enabled
        self.learner: ResidualAgent | None = None

    def applies(self, ctx: StageContext) -> bool:
        return self.enabled and ctx.parametrised(ctx.adapt.operator.name)

    def enter(self, ctx: StageContext) -> None:
        self._make(ctx.best_params, ctx)
        assert self.learner is not None
        ctx.story.append({"stage": self.name, "base": self.learner.base_params})

    def run(self, budget: int, ctx: StageContext) -> Outcome:
        """Train the residual for ``budget`` steps and offer its executor."""
        assert self.learner is not None
        done = ctx.steps - ctx.stage_steps[self.name]
        callback = ctx.callback

        def relay(n: int, metrics: dict[str, float]) -> bool:
            return True if callback is None else callback(done + n, metrics)

        if budget > 0:
            self.learner.learn(budget, relay)
        ctx.stage_steps[self.name] = self.learner.steps
        # offered after every slice; the story told the hand-over to this stage once
        ctx.resolved_by, ctx.offered = self.name, True
        ctx.found = {"type": "residual", "base_params": self.learner.base_params}
        return OFFERED

    def turned_down(self, ctx: StageContext) -> Outcome:
        return GOING_ON  # the evaluation after every slice decides: nothing to tell

    def executor(self, name: str) -> Executor | None:
        return None if self.learner is None else self.learner.executor(name)

    def _make(self, base_params: dict[str, Any], ctx: StageContext) -> None:
        self.learner = ResidualAgent(ctx.config.residual_sac, ctx.adapt)
        self.learner.base_params = as_json(base_params)
        self.learner.setup()

    # ------------------------------------------------------------------ persistence

    def save(self, path: Path) -> dict[str, Any]:
        if self.learner is None:
            return {"residual_base": None}
        self.learner.save(path / "residual")
        return {"residual_base": self.learner.base_params}

    def load(self, state: dict[str, Any], path: Path, ctx: StageContext) -> None:
        if state.get("residual_base") is not None:
            self._make(state["residual_base"], ctx)
            assert self.learner is not None
            self.learner.load(path / "residual")

    def close(self) -> None:
        if self.learner is not None:
            self.learner.close()
