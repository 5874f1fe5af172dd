"""The ``unified`` adaptation agent (issue 11): the cheapest repair first, escalating.

0. **Re-plan** in the restricted domain: the harness's first episode under the novelty already did
   it (§5.3); the agent exists only because that did not reach the goal, so it costs 0 steps here.
1. **Operator discovery** (:mod:`surmount.learning.discovery`): explore from where the failed
   operator starts with the executors the agent has (every applicable grounding of the failed
   operator, e.g. *move* to every known location), chosen by count-based curiosity over symbolic
   states; learn the specialised domain from the transitions (written to
   ``<out>/learned_domain.pddl``); plan the failed operator's effects in it; a plan other than the
   failed step itself becomes a **skill** executor over existing executors (a
   :class:`~surmount.executors.skills.SequencePolicy`), checked on ``verify_episodes`` episodes.
   Resolving here makes the novelty **local** (seed §IV-A: existing behaviours recombined).
2. **Skill-parameter search** (:mod:`surmount.learning.skill_search`): Optuna over the family's
   parametrised executor of the operator (``EnvFamily.parametrised``), one operator-MDP episode a
   trial, β as success and the detector's distances as fitness. Resolving here makes the novelty
   **global** (a re-parametrised control executor).

Every environment step of every stage (plan prefixes, exploration, verification, search) counts
in :attr:`steps`. The agent reads the detector's states and distances only; the novelty's label
only tags the executor it returns (§5.2). :meth:`describe_run` goes into the run's summary.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from surmount.agent import EventLog, PlanningAgent
from surmount.agent.transitions import Transition
from surmount.errors import ValidationError
from surmount.executors.base import Executor
from surmount.executors.skills import sequence_executor
from surmount.io import atomic_write_json, atomic_write_text
from surmount.learning.agents.base import AdaptationAgent, StepCallback, register_agent
from surmount.learning.discovery import (
    CuriosityExplorer,
    groundings,
    learn_specialised_domain,
    unspecialise,
)
from surmount.learning.skill_search import STARTUPS, SkillSearch, as_json, fitness
from surmount.symbolic.structs import GroundOperator, State

STAGES = ("replan", "discovery", "search")
NOVELTY_CLASS = {"replan": "local", "discovery": "local", "search": "global"}


@dataclass(frozen=True)
class UnifiedConfig:
    """The unified agent's budgets."""

    discovery_episodes: int = 4
    """Exploration episodes before escalating to the search (earlier when nothing is left untried)."""
    options_per_episode: int = 6
    """Explored ground operators per exploration episode."""
    verify_episodes: int = 2
    """Episodes a found repair must succeed on (every one) before it is offered."""
    search_startup_trials: int = 20
    """Start-up trials before Optuna's TPE sampler models the fitness (the first version: 5)."""
    search_startup: str = "sparse"
    """``sparse``: start-up trials near the nominal motion (each parameter kept at its default with
    probability 1/2); ``uniform``: Optuna's random start-up, the first version
    (:mod:`surmount.learning.skill_search`)."""
    planner_timeout_s: float = 10.0

    def __post_init__(self) -> None:
        for name in ("discovery_episodes", "options_per_episode", "verify_episodes"):
            if getattr(self, name) <= 0:
                raise ValidationError(f"{name} must be > 0, got {getattr(self, name)}")
        if self.search_startup not in STARTUPS:
            raise ValidationError(
                f"search_startup must be one of {', '.join(STARTUPS)}, got {self.search_startup!r}"
            )


@register_agent(
    "unified", "cheapest repair first: re-plan, operator discovery (local), skill-parameter search (global)"
)
class UnifiedAgent(AdaptationAgent):
    """See the module docstring."""

    name = "unified"
    description = "re-plan → operator discovery → skill-parameter search"
    Config = UnifiedConfig
    config: UnifiedConfig

    # ------------------------------------------------------------------ setup

    def setup(self) -> None:
        from surmount.planning import make_planner

        ctx = self.context
        self.world = ctx.make_world()
        self.planner = make_planner()
        self.library = ctx.family.make_library()
        self.agent = PlanningAgent(
            self.world, self.library, self.planner, task=ctx.task, events=EventLog(None)
        )
        self.explorer = CuriosityExplorer(ctx.seed)
        self._groundings: list[GroundOperator] | None = None
        self.transitions: list[Transition] = []
        for t in self._impasse_transitions():
            self._record(t)
        self.stage = "discovery"
        self.stage_steps = dict.fromkeys(STAGES, 0)
        self.story: list[dict[str, Any]] = [
            {"stage": "replan", "steps": 0, "outcome": "no plan reached the goal"}
        ]
        self.resolved_by: str | None = None
        self._offered = False
        self.found: dict[str, Any] | None = None
        self.search: SkillSearch | None = None
        self.episodes = 0
        self._discovery_episodes = 0
        self._learned: tuple[Any, Any] | None = None
        self.plan_before = self._plan_lines(ctx.task.with_init(ctx.task.init))
        self.plan_after: list[str] | None = None

    def _impasse_transitions(self) -> list[Transition]:
        """The impasse's failed attempts: evidence of what the failed operator needs (free: the
        harness's first episode made them)."""
        imp = self.context.impasse
        if imp is None:
            return []
        before = self._belief(imp.state_before, imp.operator)
        return [
            Transition(before, imp.operator, r.state_after, r.steps, r.executor, False) for r in imp.tried
        ]

    @staticmethod
    def _belief(state: State, op: GroundOperator) -> State:
        """The detected state with ``op``'s preconditions: the plan reached ``op``, so the agent
        believes they hold where the detector is silent (a blinded detector reports no location)."""
        return state.union(op.precondition.positive)

    @property
    def steps(self) -> int:
        return sum(self.stage_steps.values())

    # ------------------------------------------------------------------ learn

    def learn(self, steps: int, callback: StepCallback | None = None) -> None:
        if self._offered:
            # learn() again after a repair was offered: the evaluation did not converge on it
            self._offered = False
            self.story.append({"stage": self.resolved_by, "outcome": "evaluation below threshold"})
            if self.resolved_by == "discovery" and self._can_search():
                self._escalate("search", "repair not enough under evaluation")
        target = self.steps + steps
        while self.steps < target:
            before = self.steps
            run = self._search_episode if self.stage == "search" else self._discovery_episode
            offered = run(target)
            if callback is not None:
                callback(self.steps, {"unified/stage": float(STAGES.index(self.stage))})
            if offered or self.steps == before:
                return

    def _start(self) -> GroundOperator | None:
        """A fresh episode up to where the failed operator starts (the plan prefix, counted)."""
        self.world.reset(self.context.seed * 100_003 + self.episodes)
        self.episodes += 1
        op, _ = self.agent.reach(self.context.operator.name, self.episodes)
        return op

    def _charge(self, stage: str) -> None:
        self.stage_steps[stage] += self.world.steps

    def _escalate(self, stage: str, why: str) -> None:
        self.story.append({"stage": self.stage, "steps": self.stage_steps[self.stage], "outcome": why})
        self.stage = stage

    def _can_search(self) -> bool:
        return self.context.operator.name in self.context.family.parametrised

    # ------------------------------------------------------------------ stage 1: discovery

    def _discovery_episode(self, target: int) -> bool:
        op = self._start()
        if op is not None:
            self._explore(op, target)
        self._charge("discovery")
        self._discovery_episodes += 1
        if self._try_skill(op):
            return True
        done = not self.explorer.frontier(self._candidates)
        if (self._discovery_episodes >= self.config.discovery_episodes or done) and self._can_search():
            self._escalate("search", "no verified plan through learned operators")
        return False

    def _candidates(self, state: State) -> list[GroundOperator]:
        """The groundings of the failed operator that apply in ``state`` and would change it."""
        if self._groundings is None:
            self._groundings = groundings(self.context.task, self.context.operator.name)
        effects = self.world.expected_effects
        return [g for g in self._groundings if g.applicable(state) and not effects(g).holds(state)]

    def _explore(self, start: GroundOperator, target: int) -> None:
        """Explore with the scripted executors from where the failed operator starts."""
        world = self.world
        belief = self._belief(world.detect(), start)
        for _ in range(self.config.options_per_episode):
            if world.time_up or self.steps + world.steps >= target:
                break
            choice = self.explorer.choose(belief, self._candidates(belief))
            executors = self.library.candidates(start.name, belief) if choice is not None else []
            if choice is None or not executors:
                break
            r = executors[0].execute(world, choice, world.expected_effects(choice))
            self._record(
                Transition(belief, choice, r.state_after, r.steps, r.executor, r.succeeded, self.episodes)
            )
            belief = world.detect()

    def _record(self, t: Transition) -> None:
        self.transitions.append(t)
        self.explorer.observe(t)

    def _try_skill(self, reached: GroundOperator | None) -> bool:
        """Learn the domain, plan the failed operator's effects in it, verify the plan as a skill."""
        ctx = self.context
        learned = learn_specialised_domain(ctx.task, ctx.operator.name, self.transitions)
        if learned is None:
            return False
        self._learned = learned
        domain, spec = learned
        self._write_domain()
        op = ctx.operator
        state = self._belief(ctx.failure_state, op)
        task = ctx.task.with_domain(domain)
        plan = self.planner.solve(
            replace(task, init=state, goal=self.world.expected_effects(op)), self.config.planner_timeout_s
        )
        if not plan.solved or not plan.plan:
            return False
        steps = [unspecialise(spec, ctx.task, g) for g in plan.plan]
        if steps == [op]:
            return False
        skill = self._skill_executor("candidate", steps)
        ok = self._verify(lambda: skill, "discovery")
        self.story.append({"stage": "discovery", "candidate": [str(s) for s in steps], "verified": ok})
        if ok:
            # the plan the agent now executes: the failed step replaced by the skill's steps
            i = self.plan_before.index(str(op)) if str(op) in self.plan_before else len(self.plan_before)
            self.plan_after = [*self.plan_before[:i], *map(str, steps), *self.plan_before[i + 1 :]]
            self._offer("discovery", {"type": "skill", "options": [str(s) for s in steps]})
        return ok

    def _skill_executor(self, name: str, steps: list[GroundOperator]) -> Executor:
        scripted = {x.operator: x for x in self.context.family.make_library()}
        options = [(scripted[s.name], s) for s in steps]
        cap = max(1, sum(x.max_steps for x, _ in options))
        ctx = self.context
        return sequence_executor(
            name,
            ctx.operator.name,
            options,
            max_steps=cap,
            initiation=ctx.initiation,
            novelty_pattern=ctx.novelty_pattern,
        )

    def _verify(self, make, stage: str) -> bool:
        for _ in range(self.config.verify_episodes):
            op = self._start()
            ok = op is not None and make().execute(self.world, op, self.world.expected_effects(op)).succeeded
            self._charge(stage)
            if not ok:
                return False
        return True

    def _offer(self, stage: str, found: dict[str, Any]) -> None:
        self.resolved_by, self.found, self._offered = stage, found, True
        self.story.append({"stage": stage, "steps": self.stage_steps[stage], "outcome": "resolved"})

    def _write_domain(self) -> None:
        from surmount.symbolic.pddl_io import domain_to_pddl

        if self._learned is not None:
            self.context.out.mkdir(parents=True, exist_ok=True)
            atomic_write_text(self.context.out / "learned_domain.pddl", domain_to_pddl(self._learned[0]))

    # ------------------------------------------------------------------ stage 2: search

    def _search_episode(self, target: int) -> bool:
        if self.search is None:
            self.search = self._new_search()
        op = self._start()
        if op is None:
            self._charge("search")
            return False
        params = self.search.ask()
        x = self._parametrised_executor("candidate", params)
        beta = self.world.expected_effects(op)
        r = x.execute(self.world, op, beta)
        self.search.tell(params, fitness(self.world, beta, r.succeeded))
        self._charge("search")
        if not r.succeeded or not self._verify(
            lambda: self._parametrised_executor("candidate", params), "search"
        ):
            return False
        self._offer("search", {"type": "parameters", "params": as_json(params)})
        return True

    def _new_search(self) -> SkillSearch:
        ctx, cfg = self.context, self.config
        return SkillSearch(
            ctx.family.parametrised[ctx.operator.name],
            ctx.seed,
            cfg.search_startup_trials,
            startup=cfg.search_startup,
        )

    def _parametrised_executor(self, name: str, params: dict[str, Any]) -> Executor:
        ctx = self.context
        base = ctx.family.parametrised[ctx.operator.name].make(name, params)
        return Executor(
            name,
            ctx.operator.name,
            base.policy,
            max_steps=base.max_steps,
            initiation=ctx.initiation,
            novelty_pattern=ctx.novelty_pattern,
            meta={"type": "parametrised", "params": as_json(params)},
        )

    # ------------------------------------------------------------------ the learned executor

    def executor(self, name: str) -> Executor:
        """The verified repair (a skill or a re-parametrised control executor); before one is found,
        an empty skill (see below)."""
        ctx = self.context
        if self.found is not None and self.found["type"] == "skill":
            steps = [ctx.task.ground_operator(*s.strip("()").split()) for s in self.found["options"]]
            return self._skill_executor(name, steps)
        if self.found is not None:
            return self._parametrised_executor(name, self.found["params"])
        # no repair yet: a skill without options gives up at once (0 steps), so the agent is the
        # pre-novelty one and an evaluation does not run the failing scripted motion twice
        return self._skill_executor(name, [])

    def describe_run(self) -> dict[str, Any]:
        """What the run's summary says about the adaptation (issue 11)."""
        # a repair the evaluation turned down (learn() was called again) resolved nothing
        stage = self.resolved_by if self.found is not None and self._offered else None
        return {
            "stage_resolved": stage,
            "novelty_class": NOVELTY_CLASS.get(stage) if stage else None,
            "plan_changed": stage == "discovery",
            "steps_per_stage": dict(self.stage_steps),
            "plan_before": self.plan_before,
            "plan_after": self.plan_after if stage == "discovery" else self.plan_before,
            "repair": self.found,
            "learned_domain": "learned_domain.pddl" if self._learned is not None else None,
            "story": self.story,
        }

    def _plan_lines(self, task) -> list[str]:
        plan = self.planner.solve(task, self.config.planner_timeout_s)
        return [str(g) for g in plan.plan] if plan.solved else []

    # ------------------------------------------------------------------ persistence

    def save(self, path: Path) -> None:
        path.mkdir(parents=True, exist_ok=True)
        state = {
            "stage": self.stage,
            "stage_steps": self.stage_steps,
            "episodes": self.episodes,
            "discovery_episodes": self._discovery_episodes,
            "resolved_by": self.resolved_by,
            "offered": self._offered,
            "found": self.found,
            "plan_after": self.plan_after,
            "story": self.story,
            "transitions": [t.to_json() for t in self.transitions],
            "search": [[p, v] for p, v in self.search.history] if self.search is not None else None,
        }
        atomic_write_json(path / "unified.json", state)

    def load(self, path: Path) -> None:
        s = json.loads((path / "unified.json").read_text())
        self.stage, self.stage_steps, self.episodes = s["stage"], s["stage_steps"], s["episodes"]
        self._discovery_episodes, self.resolved_by = s["discovery_episodes"], s["resolved_by"]
        self._offered, self.found, self.plan_after, self.story = (
            s["offered"],
            s["found"],
            s["plan_after"],
            s["story"],
        )
        self.transitions, self.explorer = [], CuriosityExplorer(self.context.seed)
        for d in s["transitions"]:
            self._record(Transition.from_json(d, self.context.task))
        self._learned = learn_specialised_domain(
            self.context.task, self.context.operator.name, self.transitions
        )
        if s["search"] is not None:
            self.search = self._new_search()
            self.search.restore([(p, v) for p, v in s["search"]])

    def save_executor(self, path: Path) -> None:
        """The repair through :mod:`surmount.executors.store` (reloadable) and the agent's sidecar."""
        from surmount.executors.store import save_executor

        save_executor(self.executor(f"{self.context.operator.name}/{self.name}"), path)
        atomic_write_json(path / "agent.json", {**self.describe_executor(), **self.describe_run()})
        self._write_domain()

    def close(self) -> None:
        self.world.close()
