"""Stage 1, operator discovery (:mod:`surmount.learning.discovery`): explore from where the failed
operator starts with the executors the agent has (every applicable grounding of the failed
operator, e.g. *move* to every known location), chosen by count-based curiosity over symbolic
states; learn the specialised domain from the transitions (written to
``<out>/learned_domain.pddl``); plan the failed operator's effects in it; a plan other than the
failed step itself becomes a **skill** executor over existing executors (a
:class:`~surmount.executors.skills.SequencePolicy`), checked on ``verify_episodes`` episodes.
Resolving here makes the novelty **local** (seed §IV-A: existing behaviours recombined).

A plan that fails its verification at a step with a parametrised executor is stage 2's lead
(:attr:`StageContext.partial`), and so is the learned domain (:attr:`StageContext.learned`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from surmount.agent.transitions import Transition
from surmount.executors.base import ExecutorResult
from surmount.learning.agents.unified.repairs import skill_executor
from surmount.learning.agents.unified.stage import GOING_ON, OFFERED, Outcome, Stage, StageContext, hand_over
from surmount.learning.discovery import CuriosityExplorer, groundings, learn_specialised_domain, unspecialise
from surmount.symbolic.atoms import State
from surmount.symbolic.structs import GroundOperator


class DiscoveryStage(Stage):
    """Exploration episodes until a verified plan, ``budget_episodes`` of them, or no untried option."""

    name = "discovery"

    def __init__(self, budget_episodes: int, seed: int):
        self.budget_episodes = budget_episodes
        self.seed = seed
        self.episodes = 0
        self.transitions: list[Transition] = []
        self.explorer = CuriosityExplorer(seed)
        self._groundings: list[GroundOperator] | None = None

    def enter(self, ctx: StageContext) -> None:
        """The impasse's failed attempts: evidence of what the failed operator needs (free: the
        harness's first episode made them)."""
        imp = ctx.adapt.impasse
        if imp is None:
            return
        before = ctx.belief(imp.state_before, imp.operator)
        for r in imp.tried:
            self._record(Transition(before, imp.operator, r.state_after, r.steps, r.executor, False))

    def run(self, budget: int, ctx: StageContext) -> Outcome:
        """One exploration episode, then learn, plan and verify."""
        op = ctx.start("discovery")
        if op is not None:
            self._explore(op, budget, ctx)
        ctx.charge(self.name)
        self.episodes += 1
        if self._try_skill(ctx):
            return OFFERED
        tried_all = not self.explorer.frontier(lambda s: self._candidates(s, ctx))
        if self.episodes >= self.budget_episodes or tried_all:
            return hand_over("no verified plan through learned operators")
        return GOING_ON

    def turned_down(self, ctx: StageContext) -> Outcome:
        super().turned_down(ctx)
        return hand_over("repair not enough under evaluation")

    # ------------------------------------------------------------------ exploring

    def _candidates(self, state: State, ctx: StageContext) -> list[GroundOperator]:
        """The groundings of the failed operator that apply in ``state`` and would change it."""
        if self._groundings is None:
            self._groundings = groundings(ctx.adapt.task, ctx.adapt.operator.name)
        effects = ctx.world.expected_effects
        return [g for g in self._groundings if g.applicable(state) and not effects(g).holds(state)]

    def _explore(self, start: GroundOperator, budget: int, ctx: StageContext) -> None:
        """Explore with the scripted executors from where the failed operator starts."""
        world = ctx.world
        belief = ctx.belief(world.detect(), start)
        for _ in range(ctx.config.options_per_episode):
            if world.time_up or world.steps >= budget:
                break
            choice = self.explorer.choose(belief, self._candidates(belief, ctx))
            executors = ctx.library.candidates(start.name, belief) if choice is not None else []
            if choice is None or not executors:
                break
            r = executors[0].execute(world, choice, world.expected_effects(choice))
            self._record(
                Transition(belief, choice, r.state_after, r.steps, r.executor, r.succeeded, ctx.episodes)
            )
            belief = world.detect()

    def _record(self, t: Transition) -> None:
        self.transitions.append(t)
        self.explorer.observe(t)

    # ------------------------------------------------------------------ learning a skill

    def _try_skill(self, ctx: StageContext) -> bool:
        """Learn the domain, plan the failed operator's effects in it, verify the plan as a skill."""
        task, op = ctx.adapt.task, ctx.adapt.operator
        learned = learn_specialised_domain(task, op.name, self.transitions)
        if learned is None:
            return False
        ctx.learned = learned
        domain, spec = learned
        ctx.write_domain()
        plan = ctx.plan(ctx.belief(ctx.adapt.failure_state, op), ctx.world.expected_effects(op), domain)
        if not plan:
            return False
        steps = [unspecialise(spec, task, g) for g in plan]
        if steps == [op]:
            return False
        skill = skill_executor(ctx.adapt, "candidate", steps)
        ok, last = ctx.verify(lambda: skill, self.name)
        if not ok and ctx.capped():
            return False  # cut short, not refuted: the next slice learns and verifies it again
        entry: dict[str, Any] = {"stage": "discovery", "candidate": [str(s) for s in steps], "verified": ok}
        if ok:
            ctx.story.append(entry)
            ctx.set_plan_after(steps)
            ctx.offer(self.name, {"type": "skill", "options": [str(s) for s in steps]})
            return True
        failed = _failed_step(last)
        if failed is not None and failed < len(steps) and ctx.parametrised(steps[failed].name):
            ctx.partial = {"options": [str(s) for s in steps], "step": failed}
            entry["failed_at"] = str(steps[failed])
        ctx.story.append(entry)
        return False

    # ------------------------------------------------------------------ persistence

    def save(self, path: Path) -> dict[str, Any]:
        return {"discovery_episodes": self.episodes, "transitions": [t.to_json() for t in self.transitions]}

    def load(self, state: dict[str, Any], path: Path, ctx: StageContext) -> None:
        task, name = ctx.adapt.task, ctx.adapt.operator.name
        self.episodes = state["discovery_episodes"]
        self.transitions, self.explorer = [], CuriosityExplorer(self.seed)
        for d in state["transitions"]:
            self._record(Transition.from_json(d, task))
        ctx.learned = learn_specialised_domain(task, name, self.transitions)


def _failed_step(result: ExecutorResult | None) -> int | None:
    """Index of the first option that failed in a skill's episode ``result``."""
    if result is None or not result.children:
        return None
    return next((i for i, c in enumerate(result.children) if not c.succeeded), None)
