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
   **global** (a re-parametrised control executor). When a plan found in stage 1 failed its
   verification at a step with a parametrised executor (under Door+Elevated, *move* from the
   activate area to the raised bin), the search repairs that step inside the plan: each search
   episode runs the plan's steps before it with the executors the agent has, then one trial of the
   step. The repair is then the skill with that step re-parametrised (``discovery+search``: two
   stages at work, the plan changed, and the class **global**).

3. **Residual control learning** (:mod:`surmount.learning.agents.residual`): when ``search_trials``
   trials found no verified executor, SAC learns a correction of the best searched executor (its
   mean starts at zero: the policy starts as that executor). From here on the harness evaluates the
   residual executor after every slice; resolving here is **global** (a new control executor).

Every environment step of every stage (plan prefixes, exploration, verification, search) counts
in :attr:`steps`, and a slice never takes more than it was given: the agent's world ends its episode
when the slice's steps are spent (:class:`~surmount.world.StepCap`), mid-trial if it must. A search
trial cut so is not told to the search (it is run again in the next slice), and a found repair whose
verification was cut is verified again first in the next slice. Every episode is seeded from the
run's training streams (:mod:`surmount.seeds`), never from the evaluation's. The agent reads the detector's states and distances only; the novelty's label
only tags the executor it returns (§5.2). :meth:`describe_run` goes into the run's summary.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from surmount.agent import EventLog, PlanningAgent
from surmount.agent.transitions import Transition
from surmount.errors import ValidationError
from surmount.executors.base import Executor
from surmount.executors.skills import sequence_executor
from surmount.io import atomic_write_json, atomic_write_text
from surmount.learning.agents.base import AdaptationAgent, StepCallback, register_agent
from surmount.learning.agents.residual import ResidualAgent, ResidualConfig
from surmount.learning.discovery import (
    CuriosityExplorer,
    groundings,
    learn_specialised_domain,
    unspecialise,
)
from surmount.learning.skill_search import STARTUPS, SkillSearch, as_json, fitness
from surmount.seeds import training_seed
from surmount.symbolic.structs import GroundOperator, State
from surmount.world import StepCap

STAGES = ("replan", "discovery", "search", "residual")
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
    search_trials: int = 60
    """Search trials without a verified executor before stage 3 (residual control learning). The
    sparse search needed at most 45 trials on the Pick&Place novelties (25 runs, BENCHMARKS.md)."""
    repair_initiation: str = "failure"
    """I of a re-parametrised executor the search found: ``failure``, the impasse's (where the
    car was, where the gripper held the can); ``any``, every grounding of the operator (ice is on
    every road). Its trials and verification start where the impasse's I holds either way."""
    residual: bool = True
    """Escalate to stage 3 after the search; False: search until the cap."""
    residual_sac: ResidualConfig = field(default_factory=ResidualConfig)
    """Stage 3's SAC settings (:class:`~surmount.learning.agents.residual.ResidualConfig`)."""

    def __post_init__(self) -> None:
        for name in ("discovery_episodes", "options_per_episode", "verify_episodes", "search_trials"):
            if getattr(self, name) <= 0:
                raise ValidationError(f"{name} must be > 0, got {getattr(self, name)}")
        if self.repair_initiation not in ("failure", "any"):
            raise ValidationError(f"repair_initiation must be failure or any, got {self.repair_initiation!r}")
        if self.search_startup not in STARTUPS:
            raise ValidationError(
                f"search_startup must be one of {', '.join(STARTUPS)}, got {self.search_startup!r}"
            )


@register_agent(
    "unified",
    "cheapest repair first: re-plan, operator discovery (local), skill-parameter search, residual SAC (global)",
)
class UnifiedAgent(AdaptationAgent):
    """See the module docstring."""

    name = "unified"
    description = "re-plan → operator discovery → skill-parameter search → residual control"
    Config = UnifiedConfig
    config: UnifiedConfig

    # ------------------------------------------------------------------ setup

    def setup(self) -> None:
        from surmount.planning import make_planner

        ctx = self.context
        self._limit = 0
        """Training steps this slice may reach (:meth:`learn`); the world's episodes end there."""
        self.world = StepCap(ctx.make_world(), lambda: self._limit - self.steps)
        self.planner = make_planner()
        self.library = ctx.family.make_library()
        # No fixed task: the agent plans on the world's current one, which a family may draw
        # anew at every reset (a driving route); Pick&Place's is the same in every episode.
        self.agent = PlanningAgent(self.world, self.library, self.planner, events=EventLog(None))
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
        self._last_result: Any = None
        self.found: dict[str, Any] | None = None
        self.partial: dict[str, Any] | None = None
        """A plan of stage 1 that failed its verification at a parametrised step: its ``options``
        and the failed ``step``'s index (stage 2 then searches that step inside the plan)."""
        self.search: SkillSearch | None = None
        self._retry: dict[str, Any] | None = None
        """Parameters of a search trial the cap cut short (tried again first, not told)."""
        self._pending: dict[str, Any] | None = None
        """Parameters of a successful trial whose verification the cap cut short."""
        self.residual: ResidualAgent | None = None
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
        if self.stage == "residual":
            self._residual_slice(steps, callback)
            return
        if self._offered:
            # learn() again after a repair was offered: the evaluation did not converge on it
            self._offered = False
            self.story.append({"stage": self.resolved_by, "outcome": "evaluation below threshold"})
            if self.resolved_by == "discovery" and self._can_search():
                self._escalate("search", "repair not enough under evaluation")
        target = self.steps + steps
        self._limit = target
        idle = 0
        while self.steps < target:
            before = self.steps
            run = self._search_episode if self.stage == "search" else self._discovery_episode
            offered = run(target)
            if callback is not None:
                callback(self.steps, {"unified/stage": float(STAGES.index(self.stage))})
            idle = idle + 1 if self.steps == before else 0
            if offered or idle >= IDLE_EPISODES:
                return
            if self.stage == "residual":  # the search gave up: stage 3 takes the rest of the slice
                self._residual_slice(target - self.steps, callback)
                return

    def _start(self, stream: str) -> GroundOperator | None:
        """A fresh episode up to where the failed operator starts (the plan prefix, counted): the
        first step of the plan with the failed operator's name where I of the impasse holds (on
        Driving the plan drives through other goforwards first). Seeded from training ``stream``."""
        self.world.reset(training_seed(self.context.seed, stream, self.episodes))
        self.episodes += 1
        initiation = self.context.initiation
        where = None if initiation is None else initiation.holds
        op, _ = self.agent.reach(self.context.operator.name, self.episodes, where)
        return op

    def _charge(self, stage: str) -> None:
        self.stage_steps[stage] += self.world.steps

    def _capped(self) -> bool:
        """The slice's steps are spent (an episode just ended may have been cut short)."""
        return self.steps >= self._limit

    def _escalate(self, stage: str, why: str) -> None:
        self.story.append({"stage": self.stage, "steps": self.stage_steps[self.stage], "outcome": why})
        self.stage = stage

    def _can_search(self) -> bool:
        return self.context.operator.name in self.context.family.parametrised

    # ------------------------------------------------------------------ stage 1: discovery

    def _discovery_episode(self, target: int) -> bool:
        op = self._start("discovery")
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
        if not ok and self._capped():
            return False  # cut short, not refuted: the next slice learns and verifies it again
        entry: dict[str, Any] = {"stage": "discovery", "candidate": [str(s) for s in steps], "verified": ok}
        if ok:
            self.story.append(entry)
            self._set_plan_after(steps)
            self._offer("discovery", {"type": "skill", "options": [str(s) for s in steps]})
            return True
        failed = self._failed_step()
        if failed is not None and failed < len(steps) and steps[failed].name in ctx.family.parametrised:
            self.partial = {"options": [str(s) for s in steps], "step": failed}
            entry["failed_at"] = str(steps[failed])
        self.story.append(entry)
        return False

    def _failed_step(self) -> int | None:
        """Index of the first option that failed in the last verification episode of a skill."""
        r = self._last_result
        if r is None or not r.children:
            return None
        return next((i for i, c in enumerate(r.children) if not c.succeeded), None)

    def _set_plan_after(self, steps: list[GroundOperator]) -> None:
        """The plan the agent now executes: the failed step replaced by the skill's steps."""
        op = str(self.context.operator)
        i = self.plan_before.index(op) if op in self.plan_before else len(self.plan_before)
        self.plan_after = [*self.plan_before[:i], *map(str, steps), *self.plan_before[i + 1 :]]

    def _skill_executor(
        self,
        name: str,
        steps: list[GroundOperator],
        searched: tuple[int, dict[str, Any]] | None = None,
    ) -> Executor:
        """A skill over ``steps`` with the scripted executors; ``searched = (i, params)`` gives step
        ``i`` the family's parametrised executor with ``params``."""
        scripted = {x.operator: x for x in self.context.family.make_library()}
        options = [(scripted[s.name], s) for s in steps]
        if searched is not None:
            i, params = searched
            options[i] = (self._parametrised_executor(f"{name}/{i}", params, steps[i].name), steps[i])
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
        self._last_result = None
        for _ in range(self.config.verify_episodes):
            op = self._start("verification")
            r = None if op is None else make().execute(self.world, op, self.world.expected_effects(op))
            self._last_result = r
            self._charge(stage)
            if r is None or not r.succeeded:
                return False
        return True

    def _offer(self, stage: str, found: dict[str, Any]) -> None:
        """Offer a verified repair; ``stage`` is the one that found it (``discovery+search``: the
        search repaired a step of stage 1's plan)."""
        self.resolved_by, self.found, self._offered = stage, found, True
        last = stage.split("+")[-1]
        self.story.append({"stage": stage, "steps": self.stage_steps[last], "outcome": "resolved"})

    def _write_domain(self) -> None:
        from surmount.symbolic.pddl_io import domain_to_pddl

        if self._learned is not None:
            self.context.out.mkdir(parents=True, exist_ok=True)
            atomic_write_text(self.context.out / "learned_domain.pddl", domain_to_pddl(self._learned[0]))

    # ------------------------------------------------------------------ stage 2: search

    def _search_episode(self, target: int) -> bool:
        if self.search is None:
            self.search = self._new_search()
        params, self._pending = (self._pending, None) if self._pending is not None else (self._trial(), None)
        if params is None:
            return False
        if self.partial is None:
            make = lambda: self._parametrised_executor("candidate", params)  # noqa: E731
        else:
            steps, i = self._partial_steps()
            make = lambda: self._skill_executor("candidate", steps, (i, params))  # noqa: E731
        if not self._verify(make, "search"):
            if self._capped():
                self._pending = params
            return False
        if self.partial is None:
            self._offer("search", {"type": "parameters", "params": as_json(params)})
            return True
        self._set_plan_after(steps)
        found = {
            "type": "skill",
            "options": self.partial["options"],
            "searched": {"step": i, "params": as_json(params)},
        }
        self._offer("discovery+search", found)
        return True

    def _trial(self) -> dict[str, Any] | None:
        """One search trial (after stage 1's plan prefix, if any): its parameters if it succeeded."""
        assert self.search is not None
        op = self._start("search")
        step = op
        if op is not None and self.partial is not None:
            step = self._run_partial_prefix(op)
        if step is None:
            self._charge("search")
            return None
        params, self._retry = (self._retry, None) if self._retry is not None else (self.search.ask(), None)
        x = self._parametrised_executor("candidate", params, step.name)
        beta = self.world.expected_effects(step)
        r = x.execute(self.world, step, beta)
        self._charge("search")
        if not r.succeeded and self._capped():
            self._retry = params  # cut short by the cap: no measurement of these parameters
            return None
        self.search.tell(params, fitness(self.world, beta, r.succeeded))
        if not r.succeeded:
            if self.config.residual and len(self.search.history) >= self.config.search_trials:
                self._start_residual()
            return None
        return params

    # ------------------------------------------------------------------ stage 3: residual

    def _start_residual(self) -> None:
        """Escalate to stage 3 on the best searched executor (the failed operator itself)."""
        assert self.search is not None
        best = self.search.best()
        n = len(self.search.history)
        self._escalate("residual", f"no verified executor in {n} search trials")
        self._make_residual(best[0] if best is not None else {})
        self.story.append({"stage": "residual", "base": self.residual.base_params})  # type: ignore[union-attr]

    def _make_residual(self, base_params: dict[str, Any]) -> None:
        self.residual = ResidualAgent(self.config.residual_sac, self.context)
        self.residual.base_params = as_json(base_params)
        self.residual.setup()

    def _residual_slice(self, steps: int, callback: StepCallback | None) -> None:
        """Train the residual for ``steps``; its executor is offered after every slice."""
        assert self.residual is not None
        done = self.steps - self.stage_steps["residual"]

        def relay(n: int, metrics: dict[str, float]) -> bool:
            return True if callback is None else callback(done + n, metrics)

        if steps > 0:
            self.residual.learn(steps, relay)
        self.stage_steps["residual"] = self.residual.steps
        self.resolved_by, self._offered = "residual", True
        self.found = {"type": "residual", "base_params": self.residual.base_params}

    def _partial_steps(self) -> tuple[list[GroundOperator], int]:
        assert self.partial is not None
        task = self.context.task
        steps = [task.ground_operator(*s.strip("()").split()) for s in self.partial["options"]]
        return steps, int(self.partial["step"])

    def _run_partial_prefix(self, op: GroundOperator) -> GroundOperator | None:
        """Run stage 1's plan up to its failed step; that step, or None when the prefix failed."""
        steps, i = self._partial_steps()
        if i > 0:
            prefix = self._skill_executor("prefix", steps[:i])
            if not prefix.execute(self.world, op, self.world.expected_effects(steps[i - 1])).succeeded:
                return None
        return steps[i]

    def _new_search(self) -> SkillSearch:
        ctx, cfg = self.context, self.config
        step = self._partial_steps()[0][self.partial["step"]] if self.partial is not None else ctx.operator
        spec = ctx.family.parametrised[step.name]
        anchor = {} if self.partial is not None else self._search_anchor(spec)
        if anchor:
            self.story.append({"stage": "search", "anchor": anchor})
        return SkillSearch(
            spec, ctx.seed, cfg.search_startup_trials, startup=cfg.search_startup, anchor=anchor
        )

    def _search_anchor(self, spec) -> dict[str, Any]:
        """Stage 1's lead for stage 2: a location where the failed operator had an effect that no
        operator of the domain has (entering the activate area unlocked the door) becomes the
        nominal value of a parameter that can name it (a via-point), for the search's start-up."""
        if self._learned is None:
            return {}
        task = self.context.task
        known = {a.predicate.name for o in task.domain.operators for a in (*o.add_effects, *o.delete_effects)}
        leads = [
            m.obj.name
            for m in self._learned[1].models
            if any(a.predicate.name not in known for a in (*m.add, *m.delete))
        ]
        anchor: dict[str, Any] = {}
        for p in spec.parameters:
            free = [x for x in leads if x in p.choices and x not in anchor.values()]
            if p.active_if is None and free:
                anchor[p.name] = free[0]
        return anchor

    def _parametrised_executor(
        self, name: str, params: dict[str, Any], operator: str | None = None, anywhere: bool = False
    ) -> Executor:
        ctx = self.context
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

    # ------------------------------------------------------------------ the learned executor

    def executor(self, name: str) -> Executor:
        """The verified repair (a skill or a re-parametrised control executor); before one is found,
        an empty skill (see below)."""
        ctx = self.context
        if self.residual is not None:
            return self.residual.executor(name)
        if self.found is not None and self.found["type"] == "skill":
            steps = [ctx.task.ground_operator(*s.strip("()").split()) for s in self.found["options"]]
            searched = self.found.get("searched")
            at = None if searched is None else (int(searched["step"]), searched["params"])
            return self._skill_executor(name, steps, at)
        if self.found is not None:
            anywhere = self.config.repair_initiation == "any"
            return self._parametrised_executor(name, self.found["params"], anywhere=anywhere)
        # no repair yet: a skill without options gives up at once (0 steps), so the agent is the
        # pre-novelty one and an evaluation does not run the failing scripted motion twice
        return self._skill_executor(name, [])

    def describe_run(self) -> dict[str, Any]:
        """What the run's summary says about the adaptation (issue 11)."""
        # a repair the evaluation turned down (learn() was called again) resolved nothing
        stage = self.resolved_by if self.found is not None and self._offered else None
        changed = stage is not None and self.found is not None and self.found["type"] == "skill"
        return {
            "stage_resolved": stage,
            "novelty_class": NOVELTY_CLASS.get(stage) if stage else None,
            "plan_changed": changed,
            "steps_per_stage": dict(self.stage_steps),
            "plan_before": self.plan_before,
            "plan_after": self.plan_after if changed else self.plan_before,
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
            "partial": self.partial,
            "plan_after": self.plan_after,
            "story": self.story,
            "transitions": [t.to_json() for t in self.transitions],
            "search": [[p, v] for p, v in self.search.history] if self.search is not None else None,
            "search_retry": self._retry,
            "search_pending": self._pending,
            "residual_base": self.residual.base_params if self.residual is not None else None,
        }
        if self.residual is not None:
            self.residual.save(path / "residual")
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
        self.partial = s.get("partial")
        self._retry, self._pending = s.get("search_retry"), s.get("search_pending")
        self.transitions, self.explorer = [], CuriosityExplorer(self.context.seed)
        for d in s["transitions"]:
            self._record(Transition.from_json(d, self.context.task))
        self._learned = learn_specialised_domain(
            self.context.task, self.context.operator.name, self.transitions
        )
        if s["search"] is not None:
            self.search = self._new_search()
            self.search.restore([(p, v) for p, v in s["search"]])
        if s.get("residual_base") is not None:
            self._make_residual(s["residual_base"])
            self.residual.load(path / "residual")  # type: ignore[union-attr]

    def save_executor(self, path: Path) -> None:
        """The repair through :mod:`surmount.executors.store` (reloadable) and the agent's sidecar."""
        from surmount.executors.store import save_executor

        save_executor(self.executor(f"{self.context.operator.name}/{self.name}"), path)
        atomic_write_json(path / "agent.json", {**self.describe_executor(), **self.describe_run()})
        self._write_domain()

    def close(self) -> None:
        self.world.close()
        if self.residual is not None:
            self.residual.close()
