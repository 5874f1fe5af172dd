"""The carried repair (transfer, issue 36): before it learns anything, a run started with
``--transfer`` tries the repair it was given (the closest ``--prior`` executor of the failed
operator: learned for another object, arm or task) rebuilt for this impasse — this run's I, this
task's objects (:func:`surmount.executors.store.load_executor` bound them already).

It is verified on ``verify_episodes`` fresh episodes and, verified, offered (the harness evaluates
it); failed or turned down by the evaluation, the stage hands over to stage 1 and a carried
parameter point becomes the search's nominal point (:func:`.search.search_anchor`). A carried
repair the unified agent cannot express as its repair JSON (:mod:`.repairs`: a learned policy)
is not tried here; the stage exists only in a run given a carried repair it can express, so a run
from scratch is the same as before, step for step.
"""

from __future__ import annotations

from typing import Any

from surmount.executors.base import Executor
from surmount.executors.skills import SequencePolicy
from surmount.executors.store import executor_type
from surmount.learning.agents.unified.repairs import plan_steps, repair_executor
from surmount.learning.agents.unified.stage import GOING_ON, OFFERED, Outcome, Stage, StageContext, hand_over


def carried_repair(executor: Executor) -> dict[str, Any] | None:
    """``executor`` as the unified agent's repair JSON (:mod:`.repairs`): a parametrised executor's
    parameters; a skill over scripted executors with at most one parametrised step. None: any
    other executor (a learned policy, a nested skill)."""
    kind = executor_type(executor)
    if kind == "parametrised":
        return {"type": "parameters", "params": dict(executor.meta["params"])}
    if not isinstance(executor.policy, SequencePolicy):
        return None
    options, searched = [], None
    for i, (x, op) in enumerate(executor.policy.options):
        options.append(str(op))
        inner = executor_type(x)
        if inner == "parametrised" and searched is None:
            searched = {"step": i, "params": dict(x.meta["params"])}
        elif inner != "scripted":
            return None
    found: dict[str, Any] = {"type": "skill", "options": options}
    return found if searched is None else {**found, "searched": searched}


class CarriedStage(Stage):
    """Verify the carried repair, offer it; hand over when it fails (see the module doc)."""

    name = "carried"

    def run(self, budget: int, ctx: StageContext) -> Outcome:
        found = ctx.carried
        assert found is not None
        ok, _ = ctx.verify(lambda: repair_executor(ctx.adapt, "candidate", found, anywhere=False), self.name)
        if ok:
            if found["type"] == "skill":
                ctx.set_plan_after(plan_steps(ctx.adapt.task, found["options"]))
            ctx.offer(self.name, found)
            return OFFERED
        if ctx.capped():
            return GOING_ON  # cut short, not refuted: verified again in the next slice
        return hand_over("the carried repair failed its verification")

    def turned_down(self, ctx: StageContext) -> Outcome:
        super().turned_down(ctx)
        return hand_over("the carried repair not enough under evaluation")
