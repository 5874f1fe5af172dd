"""What a stage of the unified agent is (:class:`Stage`), what it answers (:class:`Outcome`), and
what the stages share (:class:`StageContext`): the training world, the steps each stage spent,
the story and the repair offered.

A stage runs one unit of its work at a time (an episode; stage 3 the rest of the slice) within the
steps it is given and answers with a status: it goes on, it offers a verified repair (the harness
evaluates it), or it hands over (it spent its budget, or has nothing left to try). Every step it
takes is charged to it (:meth:`StageContext.charge`) and every episode is seeded from the run's
training streams (:mod:`surmount.seeds`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from enum import Enum
from pathlib import Path
from typing import Any

from surmount.agent import EventLog, PlanningAgent
from surmount.executors.base import Executor, ExecutorResult
from surmount.io import atomic_write_text
from surmount.learning.agents.base import AdaptContext, StepCallback
from surmount.learning.agents.unified.config import UnifiedConfig
from surmount.learning.discovery import Specialisation
from surmount.planning import make_planner
from surmount.seeds import training_seed
from surmount.symbolic.atoms import Atom, Conjunction, State
from surmount.symbolic.pddl_io import domain_to_pddl
from surmount.symbolic.structs import Domain, GroundOperator
from surmount.world import StepCap


class Status(Enum):
    """How a stage's unit of work ended."""

    GOING_ON = "going on"
    """It has more to try."""
    OFFERED = "offered"
    """It offers a verified repair: the slice ends and the harness evaluates it."""
    HAND_OVER = "hand over"
    """It spent its budget or has nothing left to try: the next stage that applies takes over."""


@dataclass(frozen=True)
class Outcome:
    """A stage's answer; ``why`` (of a hand-over) goes into the run's story."""

    status: Status
    why: str = ""


GOING_ON = Outcome(Status.GOING_ON)
OFFERED = Outcome(Status.OFFERED)


def hand_over(why: str) -> Outcome:
    """A hand-over; ``why`` goes into the story."""
    return Outcome(Status.HAND_OVER, why)


class StageContext:
    """What the stages share; built once per run by the agent (see the module doc)."""

    def __init__(self, adapt: AdaptContext, config: UnifiedConfig, stages: Sequence[str]):
        self.adapt, self.config = adapt, config
        self.limit = 0
        """Training steps this slice may reach (set by the agent's loop); episodes end there."""
        self.callback: StepCallback | None = None
        """The harness's step callback of the current slice."""
        self.world = StepCap(adapt.make_world(), lambda: self.limit - self.steps)
        self.planner = make_planner()
        self.library = adapt.family.make_library()
        # No fixed task: the agent plans on the world's current one, which a family may draw
        # anew at every reset (a driving route); Pick&Place's is the same in every episode.
        self.agent = PlanningAgent(self.world, self.library, self.planner, events=EventLog(None))
        self.stage_steps = dict.fromkeys(stages, 0)
        self.episodes = 0
        self.story: list[dict[str, Any]] = [
            {"stage": "replan", "steps": 0, "outcome": "no plan reached the goal"}
        ]
        self.resolved_by: str | None = None
        self.offered = False
        self.found: dict[str, Any] | None = None
        self.plan_before = self._plan_lines()
        self.plan_after: list[str] | None = None
        self.learned: tuple[Domain, Specialisation] | None = None
        """Stage 1's specialised domain and the specialisation it came from (a lead for stage 2)."""
        self.partial: dict[str, Any] | None = None
        """A plan of stage 1 that failed its verification at a parametrised step: its ``options``
        and the failed ``step``'s index (stage 2 then searches that step inside the plan)."""
        self.best_params: dict[str, Any] = {}
        """The best parameters stage 2 tried when it handed over (stage 3 corrects that executor)."""

    @property
    def steps(self) -> int:
        return sum(self.stage_steps.values())

    def parametrised(self, operator: str) -> bool:
        """Whether the family has a parametrised executor of ``operator`` (stages 2 and 3 need one)."""
        return operator in self.adapt.family.parametrised

    # ------------------------------------------------------------------ episodes

    def start(self, stream: str) -> GroundOperator | None:
        """A fresh episode up to where the failed operator starts (the plan prefix, counted): the
        first step of the plan with the failed operator's name where I of the impasse holds (on
        Driving the plan drives through other goforwards first). Seeded from training ``stream``."""
        ctx = self.adapt
        self.world.reset(training_seed(ctx.seed, stream, self.episodes))
        self.episodes += 1
        where = None if ctx.initiation is None else ctx.initiation.holds
        op, _ = self.agent.reach(ctx.operator.name, self.episodes, where)
        return op

    def charge(self, stage: str) -> None:
        """Charge the steps of the world's current episode to ``stage``."""
        self.stage_steps[stage] += self.world.steps

    def capped(self) -> bool:
        """The slice's steps are spent (an episode just ended may have been cut short)."""
        return self.steps >= self.limit

    def verify(self, make: Callable[[], Executor], stage: str) -> tuple[bool, ExecutorResult | None]:
        """Whether the executor ``make()`` succeeds on ``verify_episodes`` fresh episodes (it stops
        at the first failure), and the last episode's result (None: the operator not reached)."""
        last: ExecutorResult | None = None
        for _ in range(self.config.verify_episodes):
            op = self.start("verification")
            last = None if op is None else make().execute(self.world, op, self.world.expected_effects(op))
            self.charge(stage)
            if last is None or not last.succeeded:
                return False, last
        return True, last

    # ------------------------------------------------------------------ the repair

    def offer(self, stage: str, found: dict[str, Any]) -> None:
        """Offer a verified repair; ``stage`` is the one that found it (``discovery+search``: the
        search repaired a step of stage 1's plan)."""
        self.resolved_by, self.found, self.offered = stage, found, True
        last = stage.split("+")[-1]
        self.story.append({"stage": stage, "steps": self.stage_steps[last], "outcome": "resolved"})

    def set_plan_after(self, steps: Sequence[GroundOperator]) -> None:
        """The plan the agent now executes: the failed step replaced by the skill's steps."""
        op = str(self.adapt.operator)
        i = self.plan_before.index(op) if op in self.plan_before else len(self.plan_before)
        self.plan_after = [*self.plan_before[:i], *map(str, steps), *self.plan_before[i + 1 :]]

    def write_domain(self) -> None:
        """Stage 1's learned domain as ``<out>/learned_domain.pddl`` (when it learned one)."""
        if self.learned is not None:
            self.adapt.out.mkdir(parents=True, exist_ok=True)
            atomic_write_text(self.adapt.out / "learned_domain.pddl", domain_to_pddl(self.learned[0]))

    @staticmethod
    def belief(state: State, op: GroundOperator) -> State:
        """The detected state with ``op``'s preconditions: the plan reached ``op``, so the agent
        believes they hold where the detector is silent (a blinded detector reports no location)."""
        return state.union(op.precondition.positive)

    def _plan_lines(self) -> list[str]:
        task = self.adapt.task
        plan = self.planner.solve(task.with_init(task.init), self.config.planner_timeout_s)
        return [str(g) for g in plan.plan] if plan.solved else []

    def plan(self, state: State, goal: Conjunction[Atom], domain: Domain) -> list[GroundOperator] | None:
        """A plan from ``state`` to ``goal`` in ``domain`` (None: none found)."""
        task = self.adapt.task.with_domain(domain)
        result = self.planner.solve(replace(task, init=state, goal=goal), self.config.planner_timeout_s)
        return list(result.plan) if result.solved else None

    # ------------------------------------------------------------------ persistence

    SAVED = ("stage_steps", "episodes", "resolved_by", "offered", "found", "partial", "plan_after", "story")

    def save(self) -> dict[str, Any]:
        return {key: getattr(self, key) for key in self.SAVED}

    def load(self, state: dict[str, Any]) -> None:
        for key in self.SAVED:
            setattr(self, key, state.get(key))


class Stage:
    """One stage of the unified agent. :meth:`run` is the protocol; the rest have defaults."""

    name = "stage"

    def applies(self, ctx: StageContext) -> bool:
        """Whether the stage can take over in this run (stage 2 needs a parametrised executor)."""
        return True

    def enter(self, ctx: StageContext) -> None:  # noqa: B027 - optional hook
        """Called when the stage takes over (the first stage: at the agent's setup)."""

    def run(self, budget: int, ctx: StageContext) -> Outcome:
        """One unit of work in at most ``budget`` more steps (the world ends an episode there)."""
        raise NotImplementedError

    def turned_down(self, ctx: StageContext) -> Outcome:
        """The evaluation turned down the repair this stage offered (``learn`` is called again)."""
        ctx.story.append({"stage": ctx.resolved_by, "outcome": "evaluation below threshold"})
        return GOING_ON

    def executor(self, name: str) -> Executor | None:
        """The executor the stage learned, if it holds one (stage 3); the others' repairs are data
        (:attr:`StageContext.found`, built by :func:`~.repairs.repair_executor`)."""
        return None

    def save(self, path: Path) -> dict[str, Any]:
        """The stage's state for the checkpoint's ``unified.json`` (files may go under ``path``)."""
        return {}

    def load(self, state: dict[str, Any], path: Path, ctx: StageContext) -> None:  # noqa: B027
        """Restore what :meth:`save` wrote."""

    def close(self) -> None:  # noqa: B027 - optional hook
        """Release what the stage holds."""
