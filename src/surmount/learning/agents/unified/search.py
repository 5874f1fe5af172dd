"""Stage 2, skill-parameter search (:mod:`surmount.learning.skill_search`): Optuna over the family's
parametrised executor of the operator (``EnvFamily.parametrised``), one operator-MDP episode a
trial, β as success and the detector's distances as fitness. Resolving here makes the novelty
**global** (a re-parametrised control executor).

When a plan found in stage 1 failed its verification at a step with a parametrised executor
(under Door+Elevated, *move* from the activate area to the raised bin), the search repairs that
step inside the plan: each search episode runs the plan's steps before it with the executors the
agent has, then one trial of the step. The repair is then the skill with that step
re-parametrised (``discovery+search``: two stages at work, the plan changed, and the class
**global**).

A trial cut by the slice's cap is not told to the search (it is run again in the next slice), and
a found repair whose verification was cut is verified again first in the next slice.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from surmount.envs.family import ParametrisedExecutor
from surmount.learning.agents.unified.repairs import parametrised_executor, plan_steps, skill_executor
from surmount.learning.agents.unified.stage import GOING_ON, OFFERED, Outcome, Stage, StageContext, hand_over
from surmount.learning.skill_search import SkillSearch, as_json, fitness
from surmount.symbolic.structs import GroundOperator


class SearchStage(Stage):
    """Search trials; hands over after ``budget_trials`` trials or ``budget_steps`` steps without a
    verified executor, whichever comes first."""

    name = "search"

    def __init__(self, budget_trials: int, budget_steps: int):
        self.budget_trials, self.budget_steps = budget_trials, budget_steps
        self.search: SkillSearch | None = None
        self._retry: dict[str, Any] | None = None
        """Parameters of a search trial the cap cut short (tried again first, not told)."""
        self._pending: dict[str, Any] | None = None
        """Parameters of a successful trial whose verification the cap cut short."""

    def applies(self, ctx: StageContext) -> bool:
        return ctx.parametrised(ctx.adapt.operator.name)

    def run(self, budget: int, ctx: StageContext) -> Outcome:
        """One trial (the world ends it at ``budget``); a successful one is verified and offered."""
        if self.search is None:
            self.search = self._new_search(ctx)
            if self.search.anchor:
                ctx.story.append({"stage": "search", "anchor": self.search.anchor})
        params, self._pending = self._pending, None  # a verification cut short: verified again
        if params is None:
            params, told = self._trial(ctx)
            if params is None:
                return self._after_failure(ctx) if told else GOING_ON
        if ctx.partial is None:
            make = lambda: parametrised_executor(ctx.adapt, "candidate", params)  # noqa: E731
        else:
            steps, i = _partial_steps(ctx)
            make = lambda: skill_executor(ctx.adapt, "candidate", steps, (i, params))  # noqa: E731
        ok, _ = ctx.verify(make, self.name)
        if not ok:
            if ctx.capped():
                self._pending = params
            return GOING_ON
        if ctx.partial is None:
            ctx.offer(self.name, {"type": "parameters", "params": as_json(params)})
            return OFFERED
        ctx.set_plan_after(steps)
        found = {"type": "skill", "options": ctx.partial["options"]}
        ctx.offer("discovery+search", {**found, "searched": {"step": i, "params": as_json(params)}})
        return OFFERED

    def _after_failure(self, ctx: StageContext) -> Outcome:
        """A told, failed trial: hand over once the budget of trials or of steps is spent."""
        assert self.search is not None
        n, steps = len(self.search.history), ctx.stage_steps[self.name]
        if n < self.budget_trials and steps < self.budget_steps:
            return GOING_ON
        best = self.search.best()
        ctx.best_params = as_json(best[0] if best is not None else {})
        value = f"; best fitness {best[1]:.2f}" if best is not None else ""
        return hand_over(f"no verified executor in {n} search trials ({steps} steps{value})")

    def _trial(self, ctx: StageContext) -> tuple[dict[str, Any] | None, bool]:
        """One search trial (after stage 1's plan prefix, if any): its parameters if it succeeded,
        and whether it was told to the search."""
        assert self.search is not None
        world = ctx.world
        op = ctx.start("search")
        step = op
        if op is not None and ctx.partial is not None:
            step = _run_partial_prefix(op, ctx)
        if step is None:
            ctx.charge(self.name)
            return None, False
        params, self._retry = (self._retry, None) if self._retry is not None else (self.search.ask(), None)
        x = parametrised_executor(ctx.adapt, "candidate", params, step.name)
        beta = world.expected_effects(step)
        r = x.execute(world, step, beta)
        ctx.charge(self.name)
        if not r.succeeded and ctx.capped():
            self._retry = params  # cut short by the cap: no measurement of these parameters
            return None, False
        self.search.tell(params, fitness(world, beta, r.succeeded))
        return (params, True) if r.succeeded else (None, True)

    def _new_search(self, ctx: StageContext) -> SkillSearch:
        cfg = ctx.config
        step = _partial_steps(ctx)[0][ctx.partial["step"]] if ctx.partial is not None else ctx.adapt.operator
        spec = ctx.adapt.family.parametrised[step.name]
        anchor = {} if ctx.partial is not None else search_anchor(spec, ctx)
        return SkillSearch(
            spec, ctx.adapt.seed, cfg.search_startup_trials, startup=cfg.search_startup, anchor=anchor
        )

    # ------------------------------------------------------------------ persistence

    def save(self, path: Path) -> dict[str, Any]:
        history = [[p, v] for p, v in self.search.history] if self.search is not None else None
        return {"search": history, "search_retry": self._retry, "search_pending": self._pending}

    def load(self, state: dict[str, Any], path: Path, ctx: StageContext) -> None:
        self._retry, self._pending = state.get("search_retry"), state.get("search_pending")
        if state["search"] is not None:
            self.search = self._new_search(ctx)  # its anchor is in the saved story already
            self.search.restore([(p, v) for p, v in state["search"]])


def search_anchor(spec: ParametrisedExecutor, ctx: StageContext) -> dict[str, Any]:
    """Stage 1's lead for stage 2: a location where the failed operator had an effect that no
    operator of the domain has (entering the activate area unlocked the door) becomes the
    nominal value of a parameter that can name it (a via-point), for the search's start-up."""
    if ctx.learned is None:
        return {}
    task = ctx.adapt.task
    known = {a.predicate.name for o in task.domain.operators for a in (*o.add_effects, *o.delete_effects)}
    leads = [
        m.obj.name
        for m in ctx.learned[1].models
        if any(a.predicate.name not in known for a in (*m.add, *m.delete))
    ]
    anchor: dict[str, Any] = {}
    for p in spec.parameters:
        free = [x for x in leads if x in p.choices and x not in anchor.values()]
        if p.active_if is None and free:
            anchor[p.name] = free[0]
    return anchor


def _partial_steps(ctx: StageContext) -> tuple[list[GroundOperator], int]:
    assert ctx.partial is not None
    return plan_steps(ctx.adapt.task, ctx.partial["options"]), int(ctx.partial["step"])


def _run_partial_prefix(op: GroundOperator, ctx: StageContext) -> GroundOperator | None:
    """Run stage 1's plan up to its failed step; that step, or None when the prefix failed."""
    steps, i = _partial_steps(ctx)
    if i > 0:
        prefix = skill_executor(ctx.adapt, "prefix", steps[:i])
        if not prefix.execute(ctx.world, op, ctx.world.expected_effects(steps[i - 1])).succeeded:
            return None
    return steps[i]
