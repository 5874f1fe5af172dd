"""The executors a repair of the unified agent is made of, built from what the run records of it.

A repair is JSON (``found`` in the run's summary and checkpoint): ``{"type": "skill", "options":
[...]}`` (stage 1: a plan over the scripted executors), the same with ``"searched": {"step": i,
"params": {...}}`` (stage 2 re-parametrised step ``i``), or ``{"type": "parameters", "params":
{...}}`` (stage 2: the family's parametrised executor of the failed operator).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from surmount.executors.base import Executor
from surmount.executors.skills import sequence_executor
from surmount.learning.agents.base import AdaptContext
from surmount.learning.skill_search import as_json
from surmount.symbolic.structs import GroundOperator, Task


def plan_steps(task: Task, options: Sequence[str]) -> list[GroundOperator]:
    """A skill's options as written in a repair (``"(move home button r)"``) as ground operators."""
    return [task.ground_operator(*s.strip("()").split()) for s in options]


def parametrised_executor(
    ctx: AdaptContext,
    name: str,
    params: dict[str, Any],
    operator: str | None = None,
    anywhere: bool = False,
) -> Executor:
    """The family's parametrised executor of ``operator`` (default: the failed one) at ``params``;
    its I is the impasse's, or none with ``anywhere``."""
    operator = operator or ctx.operator.name
    base = ctx.family.parametrised[operator].make(name, params)
    return Executor(
        name,
        operator,
        base.policy,
        max_steps=base.max_steps,
        initiation=None if anywhere else ctx.initiation,
        novelty_pattern=ctx.novelty_pattern,
        meta={"type": "parametrised", "params": as_json(params)},
    )


def skill_executor(
    ctx: AdaptContext,
    name: str,
    steps: Sequence[GroundOperator],
    searched: tuple[int, dict[str, Any]] | None = None,
) -> Executor:
    """A skill over ``steps`` with the scripted executors; ``searched = (i, params)`` gives step
    ``i`` the family's parametrised executor with ``params``."""
    scripted = {x.operator: x for x in ctx.family.make_library()}
    options = [(scripted[s.name], s) for s in steps]
    if searched is not None:
        i, params = searched
        options[i] = (parametrised_executor(ctx, f"{name}/{i}", params, steps[i].name), steps[i])
    cap = max(1, sum(x.max_steps for x, _ in options))
    return sequence_executor(
        name,
        ctx.operator.name,
        options,
        max_steps=cap,
        initiation=ctx.initiation,
        novelty_pattern=ctx.novelty_pattern,
    )


def repair_executor(ctx: AdaptContext, name: str, found: dict[str, Any] | None, anywhere: bool) -> Executor:
    """The executor of a skill or parameters repair; before one is found, an empty skill: it
    gives up at once (0 steps), so the agent is the pre-novelty one and an evaluation does not
    run the failing scripted motion twice."""
    if found is None:
        return skill_executor(ctx, name, [])
    if found["type"] == "skill":
        searched = found.get("searched")
        at = None if searched is None else (int(searched["step"]), searched["params"])
        return skill_executor(ctx, name, plan_steps(ctx.task, found["options"]), at)
    return parametrised_executor(ctx, name, found["params"], anywhere=anywhere)
