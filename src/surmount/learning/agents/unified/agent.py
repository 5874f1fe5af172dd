"""The unified agent: its stages in order, the loop that drives them, and its run's persistence."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from surmount.executors.base import Executor
from surmount.executors.store import save_executor
from surmount.io import atomic_write_json
from surmount.learning.agents.base import AdaptationAgent, StepCallback, register_agent
from surmount.learning.agents.unified.config import UnifiedConfig
from surmount.learning.agents.unified.discovery import DiscoveryStage
from surmount.learning.agents.unified.repairs import repair_executor
from surmount.learning.agents.unified.residual import ResidualStage
from surmount.learning.agents.unified.search import SearchStage
from surmount.learning.agents.unified.stage import Outcome, Stage, StageContext, Status
from surmount.learning.skill_search import as_json

IDLE_EPISODES = 100
"""Episodes in a row without a step (the failed operator's situation not reached, an executor
that gives up at once) after which a slice ends; the harness stops a run after three such slices.
A drawn task whose plan never passes the failure's place costs no step (:meth:`PlanningAgent.reach`
does not drive it), and on Driving 6 in 7 tasks do not pass a given road and heading."""
NOVELTY_CLASS = {
    "replan": "local",
    "discovery": "local",
    "search": "global",
    "discovery+search": "global",
    "residual": "global",
}


@register_agent(
    "unified",
    "cheapest repair first: re-plan, operator discovery (local), skill-parameter search, residual SAC (global)",
)
class UnifiedAgent(AdaptationAgent):
    """See :mod:`surmount.learning.agents.unified`."""

    name = "unified"
    description = "re-plan → operator discovery → skill-parameter search → residual control"
    Config = UnifiedConfig
    config: UnifiedConfig

    def make_stages(self) -> tuple[Stage, ...]:
        """The stages in order, each with its budget; stage 0, the re-plan, was the harness's
        first episode under the novelty (§5.3)."""
        cfg = self.config
        return (
            DiscoveryStage(budget_episodes=cfg.discovery_episodes, seed=self.context.seed),
            SearchStage(budget_trials=cfg.search_trials, budget_steps=cfg.search_steps),
            ResidualStage(enabled=cfg.residual),  # no budget: until the run's cap
        )

    def setup(self) -> None:
        self.stages = self.make_stages()
        self.shared = StageContext(self.context, self.config, ["replan", *(s.name for s in self.stages)])
        self.at = 0
        self.stage.enter(self.shared)

    @property
    def stage(self) -> Stage:
        return self.stages[self.at]

    @property
    def steps(self) -> int:
        return self.shared.steps

    def learn(self, steps: int, callback: StepCallback | None = None) -> None:
        """One slice: the current stage runs until it offers a repair (the harness evaluates it),
        the slice is spent, or nothing moved for ``IDLE_EPISODES`` runs; a stage that hands over
        (budget spent, nothing left to try) leaves the rest of the slice to the next one."""
        ctx = self.shared
        ctx.limit, ctx.callback = ctx.steps + steps, callback
        if ctx.offered:  # learn() again after an offer: the evaluation turned the repair down
            ctx.offered = False
            self._follow(self.stage.turned_down(ctx))
        idle = 0
        while ctx.steps < ctx.limit and idle < IDLE_EPISODES:
            before = ctx.steps
            outcome = self.stage.run(ctx.limit - ctx.steps, ctx)
            self._follow(outcome)
            if callback is not None:
                callback(ctx.steps, {"unified/stage": float(self.at + 1)})
            if outcome.status is Status.OFFERED:
                return
            idle = idle + 1 if ctx.steps == before else 0

    def _follow(self, outcome: Outcome) -> None:
        """On a hand-over, the next stage that applies takes over (none: the stage goes on)."""
        if outcome.status is not Status.HAND_OVER:
            return
        later = [s for s in self.stages[self.at + 1 :] if s.applies(self.shared)]
        if later:
            spent = self.shared.stage_steps[self.stage.name]
            self.shared.story.append({"stage": self.stage.name, "steps": spent, "outcome": outcome.why})
            self.at = self.stages.index(later[0])
            self.stage.enter(self.shared)

    def save(self, path: Path) -> None:
        path.mkdir(parents=True, exist_ok=True)
        state = {"stage": self.stage.name, **self.shared.save()}
        for stage in self.stages:
            state.update(stage.save(path))
        atomic_write_json(path / "unified.json", state)

    def load(self, path: Path) -> None:
        """Resume a killed run where its last checkpoint was: the stage, each stage's state."""
        state = json.loads((path / "unified.json").read_text())
        self.shared.load(state)
        for stage in self.stages:  # in order: the search reads what discovery learned
            stage.load(state, path, self.shared)
        self.at = [s.name for s in self.stages].index(state["stage"])

    # ------------------------------------------------------------------ the learned executor

    def executor(self, name: str) -> Executor:
        """The verified repair (a skill, a re-parametrised control executor, stage 3's residual);
        before one is found, an empty skill (:func:`~.repairs.repair_executor`)."""
        for stage in reversed(self.stages):  # a stage that learned an executor holds it (stage 3)
            learned = stage.executor(name)
            if learned is not None:
                return learned
        anywhere = self.config.repair_initiation == "any"
        return repair_executor(self.context, name, self.shared.found, anywhere)

    def describe_run(self) -> dict[str, Any]:
        """What the run's summary says about the adaptation (issue 11)."""
        ctx = self.shared
        # a repair the evaluation turned down (learn() was called again) resolved nothing
        stage = ctx.resolved_by if ctx.found is not None and ctx.offered else None
        changed = stage is not None and ctx.found is not None and ctx.found["type"] == "skill"
        return {
            "stage_resolved": stage,
            "novelty_class": NOVELTY_CLASS.get(stage) if stage else None,
            "plan_changed": changed,
            "steps_per_stage": dict(ctx.stage_steps),
            "plan_before": ctx.plan_before,
            "plan_after": ctx.plan_after if changed else ctx.plan_before,
            "repair": ctx.found,
            "learned_domain": "learned_domain.pddl" if ctx.learned is not None else None,
            "story": ctx.story,
            "search": self._search_record(),
        }

    def _search_record(self) -> dict[str, Any] | None:
        """The search's trials and best fitness (None: no search ran)."""
        search = next((s.search for s in self.stages if isinstance(s, SearchStage)), None)
        if search is None or not search.history:
            return None
        best = search.best()
        assert best is not None
        return {"trials": len(search.history), "best_fitness": best[1], "best_params": as_json(best[0])}

    def save_executor(self, path: Path) -> None:
        """The repair through :mod:`surmount.executors.store` (reloadable) and the agent's sidecar."""
        save_executor(self.executor(f"{self.context.operator.name}/{self.name}"), path)
        atomic_write_json(path / "agent.json", {**self.describe_executor(), **self.describe_run()})
        self.shared.write_domain()

    def close(self) -> None:
        self.shared.world.close()
        for stage in self.stages:
            stage.close()
