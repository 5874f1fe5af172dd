"""The plan-execute-monitor agent (prior-work-notes §1.3).

detect → plan → execute operator by operator → monitor. When every executor of an operator
fails, the agent records an **impasse** (the operator, its arguments, the symbolic state before
and after, every executor tried), tells its impasse handler (the learner, if any), and re-plans in
the domain restricted so that the failed operator cannot be applied with that first argument
(§5.3). Every decision is an event.

Monitoring (``AgentConfig.monitor``): the paper checks an executor's expected effects β and moves
on (``effects``). By default (``plan``) the agent also checks, after each step, the *causal links*
of the rest of the plan (a triangle table): the facts that a later step's precondition or the goal
needs and that no step in between adds must still hold. A needed fact that the detector saw before
the step and no longer sees was deleted by that step (a can slipping out of the gripper during
*move* leaves move's β true but deletes ``picked_up(can)``, which *drop* needs). That is the check
before the next step of its preconditions, done where the blame belongs. An unexpected state is
first a re-plan from where the agent is; the operator that deleted the fact is the impasse when it
does so ``lost_limit`` times in an episode, when no plan leads on from the state it left, or when
the episode ends before the agent recovered (event ``unexpected``; the impasse's ``check`` says
which check failed: ``effects`` or ``causal_link``). Only facts the detector saw are checked: a
fact the agent believes from the problem's initial facts alone (a blinded detector) is not.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from surmount.agent.events import EventLog
from surmount.agent.outcomes import EpisodeResult, Impasse
from surmount.agent.transitions import Transition, TransitionLog
from surmount.errors import ValidationError
from surmount.executors.base import Executor, ExecutorLibrary, ExecutorResult, ExecutorStatus
from surmount.executors.selection import ExecutorRecord, ObservedSelection, check_selection
from surmount.executors.watch import StallWatch
from surmount.planning.base import Planner, PlanResult
from surmount.symbolic.atoms import Atom, State
from surmount.symbolic.structs import Domain, GroundOperator, Task
from surmount.symbolic.transforms import restrict, restrict_ground
from surmount.world import RestorableWorld, World

NOT_ON_PLAN = "the plan does not reach"
"""The reason :meth:`PlanningAgent.reach` gives when the plan never gets where it was asked."""


@dataclass(frozen=True)
class AgentConfig:
    """How the agent plans and re-plans."""

    planner: str = "pyperplan"
    """Planner name: pyperplan or fast-downward."""
    planner_timeout_s: float = 10.0
    max_replans: int = 3
    """Re-plans per episode (after an impasse or when the goal does not hold at the plan's end)."""
    use_prior_facts: bool = True
    """Plan the first step from the problem's initial facts joined with what the detector sees
    (as the original did): prior knowledge of the scene survives a blinded detector."""
    snapshots: bool = False
    """Save the world's state before each operator, so that an impasse carries where its
    operator started (for worlds that can restore one: :class:`~surmount.world.RestorableWorld`)."""
    monitor: str = "plan"
    """``plan``: check β and, after each step, the facts the rest of the plan needs (the causal
    links; the module docstring); ``effects``: β only (the paper's monitor)."""
    lost_limit: int = 2
    """Unexpected states (a needed fact deleted) one ground operator may produce in an episode
    before it is the impasse; the earlier ones are re-planned from where the agent is."""
    restriction: str = "first_argument"
    """After an impasse, forbid the failed operator with its first argument (the original's rule,
    §5.3: ``first_argument``) or only the failed ground operator (``ground``)."""
    selection: str = "label"
    """How an operator's executors are ranked: ``label``, the paper's rule (§5.2), by the novelty
    the agent is told (``novelty_patterns``; the default, as every benchmark ran); ``observed``,
    from I and this run's record of each executor alone, never a novelty's name
    (:class:`~surmount.executors.selection.ObservedSelection`)."""
    stall_steps: int = 0
    """Early failure detection: fail a running executor after this many primitive steps without
    progress toward β (:class:`~surmount.executors.watch.StallWatch`), so that the next executor is
    tried from where the agent is; 0 (default): off, an executor runs to β, its give-up or its cap."""

    def __post_init__(self) -> None:
        check_selection(self.selection)
        if self.stall_steps < 0:
            raise ValidationError(f"stall_steps must be >= 0 (0: off), got {self.stall_steps}")
        if self.restriction not in ("first_argument", "ground"):
            raise ValidationError(
                f"restriction must be 'first_argument' or 'ground', got {self.restriction!r}"
            )
        if self.monitor not in ("plan", "effects"):
            raise ValidationError(f"monitor must be 'plan' or 'effects', got {self.monitor!r}")
        if self.lost_limit < 1:
            raise ValidationError(f"lost_limit must be >= 1, got {self.lost_limit}")


@dataclass(frozen=True)
class _Unexpected:
    """A step that reached β but deleted facts the rest of the plan needed (not yet the impasse)."""

    operator: GroundOperator
    before: State
    tried: tuple[ExecutorResult, ...]
    snapshot: Any
    lost: tuple[str, ...]


def needed_after(plan: Sequence[GroundOperator], goal_atoms: frozenset[Atom]) -> list[dict[Atom, str]]:
    """For each step ``i`` of ``plan``, the facts the rest of the plan needs once ``i`` is done —
    a precondition of a later step, or a goal atom, that no step between adds — each with the
    step (or ``goal``) that needs it: the causal links of a triangle table."""
    out = []
    for i in range(len(plan)):
        needed: dict[Atom, str] = {}
        added: set[Atom] = set()
        for later in plan[i + 1 :]:
            for atom in later.precondition.positive - added:
                needed.setdefault(atom, str(later))
            added |= later.add_effects
        for atom in goal_atoms - added:
            needed.setdefault(atom, "goal")
        out.append(needed)
    return out


ImpasseHandler = Callable[[Impasse, "PlanningAgent"], None]


class PlanningAgent:
    """Plans with ``planner`` and acts through ``library`` in ``world``."""

    def __init__(
        self,
        world: World,
        library: ExecutorLibrary,
        planner: Planner,
        config: AgentConfig | None = None,
        events: EventLog | None = None,
        novelty_patterns: frozenset[str] = frozenset(),
        on_impasse: ImpasseHandler | None = None,
        task: Task | None = None,
        transitions: TransitionLog | None = None,
        record: ExecutorRecord | None = None,
    ):
        """An agent that plans with ``planner`` and acts through ``library`` in ``world``.

        Args:
            world: the environment it acts in (a family's ``fam.world()``), read through its
                detector; it is reset at the start of every :meth:`run_episode`.
            library: the executors of each operator (the family's ``fam.make_library()``, with
                any learned ones added); the first that succeeds ends the operator.
            planner: a :class:`~surmount.planning.base.Planner` (``make_planner()``: pyperplan,
                cached).
            config: how it plans and re-plans (default: ``AgentConfig()``).
            events: where every decision is logged (default: nowhere).
            novelty_patterns: the novelty names it is told, to pick the executors learned for them
                (the ``label`` selection only; the ``observed`` one refuses them).
            on_impasse: called with each :class:`Impasse` and the agent, e.g. by a learner.
            task: the task to plan on (default: the world's current task).
            transitions: where every executor run is recorded (default: a fresh log).
            record: each executor's outcomes, by the context of where it started (default: a
                fresh :class:`~surmount.executors.selection.ExecutorRecord` over whole states); the
                ``observed`` selection ranks by it.
        """
        self.world = world
        self.library = library
        self.planner = planner
        self.config = config or AgentConfig()
        self.events = events or EventLog(None)
        self.record = record if record is not None else ExecutorRecord()
        self._observed = ObservedSelection(self.record) if self.config.selection == "observed" else None
        self.novelty_patterns = novelty_patterns
        self.on_impasse = on_impasse
        self._task = task
        self._domain: Domain | None = None
        self._with_domain: tuple[Task, Task] | None = None
        self.transitions = transitions if transitions is not None else TransitionLog()
        """Every executor run: (state before, ground operator, state after, steps, executor)."""
        self._stop_at: str | None = None
        self._stop_where: Callable[[State], bool] | None = None
        self._reached: GroundOperator | None = None
        self._snapshots = self.config.snapshots and isinstance(world, RestorableWorld)

    @property
    def novelty_patterns(self) -> frozenset[str]:
        """The novelty names the agent is told (the ``label`` selection's input)."""
        return self._novelty_patterns

    @novelty_patterns.setter
    def novelty_patterns(self, patterns: frozenset[str]) -> None:
        if patterns and self._observed is not None:
            raise ValidationError(
                "the observed selection is told no novelty: leave novelty_patterns empty, or use selection=label"
            )
        self._novelty_patterns = frozenset(patterns)

    def candidates(self, operator: str, state: State) -> list[Executor]:
        """The executors of ``operator`` whose I holds in ``state``, in the order they are tried
        (``AgentConfig.selection``)."""
        if self._observed is not None:
            return self._observed.rank(operator, state, self.library.applicable(operator, state))
        return self.library.candidates(operator, state, self.novelty_patterns)

    # ------------------------------------------------------------------ the model

    @property
    def task(self) -> Task:
        """The agent's own model: the task it plans on. Its objects and goal are the world's current
        task (a family may draw a new one per episode, e.g. a driving route); its domain is the
        world's unless :meth:`replace_domain` gave another (e.g. one with learned operators)."""
        base = self._task if self._task is not None else self.world.task
        if self._domain is None:
            return base
        if self._with_domain is None or self._with_domain[0] is not base:
            self._with_domain = (base, base.with_domain(self._domain))
        return self._with_domain[1]

    def replace_domain(self, domain: Domain) -> None:
        """Plan from now on with ``domain`` (e.g. one with learned operators), same objects and goal."""
        self._domain, self._with_domain = domain, None
        self.events.emit("domain", operators=[o.name for o in domain.operators])

    # ------------------------------------------------------------------ episode

    def run_episode(self, episode: int = 0, seed: int | None = None) -> EpisodeResult:
        """Reset the world and try to reach the task goal."""
        start = time.perf_counter()
        self.world.reset(seed)
        self.events.context(episode=episode)
        self.events.emit("episode_start", seed=seed, novelty_patterns=sorted(self.novelty_patterns))
        result = EpisodeResult(episode, seed, False, 0, 0.0)
        result.reason = self._pursue(self.task, self._start_state(), result)
        result.success = self.task.goal_reached(self.world.detect())
        result.steps = self.world.steps
        result.wall_s = time.perf_counter() - start
        self.events.emit(
            "episode_end",
            success=result.success,
            steps=result.steps,
            reason=result.reason,
            impasses=[str(i.operator) for i in result.impasses],
            info=self.world.info(),
        )
        return result

    def reach(
        self, operator: str, episode: int = 0, where: Callable[[State], bool] | None = None
    ) -> tuple[GroundOperator | None, EpisodeResult]:
        """Act from the world's current state until the plan's next operator is ``operator``
        (and, with ``where``, the detected state there passes ``where``; an operator of that name
        met elsewhere is executed as usual). A plan that, followed in the (delete-relaxed) model,
        never gets there is not executed: the episode ends at once, without a step.

        The operator MDPs start this way (the plan prefix, run by this same loop); returns the
        ground operator reached (None if the prefix failed or the plan has no such operator).
        """
        result = EpisodeResult(episode, None, False, 0, 0.0)
        self._stop_at, self._stop_where, self._reached = operator, where, None
        try:
            result.reason = self._pursue(self.task, self._start_state(), result)
        finally:
            self._stop_at, self._stop_where = None, None
        result.steps = self.world.steps
        return self._reached, result

    def _start_state(self) -> State:
        state = self.world.detect()
        if self.config.use_prior_facts:
            state = state.union(self.task.init.atoms)
        return state

    def _pursue(self, task: Task, state: State, result: EpisodeResult) -> str:
        replans = 0
        self._unexpected: Counter[str] = Counter()
        suspect: _Unexpected | None = None
        while True:
            plan = self._plan(task.with_init(state), result, "initial" if result.plans == 0 else "replan")
            if not plan.solved:
                if suspect is None:
                    return f"no plan ({plan.status.value})"
                # No way on from the state the operator left: it is the impasse.
                blamed = self._blame(suspect, result, "no plan from the state it left")
                suspect = None
                task = self._restrict(task, blamed.operator)
                continue
            if self._stop_where is not None and not self._passes(plan.plan, state):
                return f"{NOT_ON_PLAN} {self._stop_at} where asked"
            outcome = self._execute(plan.plan, task, result)
            impasse = outcome if isinstance(outcome, Impasse) else None
            suspect = outcome if isinstance(outcome, _Unexpected) else None
            if self._reached is not None:
                return f"reached {self._reached}"
            if self.task.goal_reached(self.world.detect()):
                return "goal reached"
            end = "episode time limit" if self.world.time_up else None
            if end is None and replans >= self.config.max_replans:
                end = "re-plan budget spent"
            if end is not None:
                if suspect is not None:
                    self._blame(suspect, result, f"{end} before the agent recovered")
                return end
            replans += 1
            if impasse is not None:
                task = self._restrict(task, impasse.operator)
            state = self.world.detect()

    def _passes(self, plan, state: State) -> bool:
        """Whether the plan, followed in the model from ``state``, may reach an operator named
        ``_stop_at`` in a state that passes ``_stop_where`` (if not, :meth:`reach` need not drive
        a route that never gets there).

        The model is delete-relaxed: a state along the plan keeps every atom it had. The world may
        keep what the model deletes (Pick&Place's detector still sees the can at the pick after
        the pick, and I of a failed *move* says so), so only a place the plan never adds is
        ruled out (on Driving: a route that never passes the failure's road and heading)."""
        assert self._stop_where is not None
        for op in plan:
            if op.name == self._stop_at and self._stop_where(state):
                return True
            state = State(state.atoms | op.add_effects)
        return False

    def _restrict(self, task: Task, op: GroundOperator) -> Task:
        if self.config.restriction == "ground":
            self.events.emit("restrict", operator=op.name, ground=str(op))
            return restrict_ground(task, op)
        self.events.emit(
            "restrict", operator=op.name, first_argument=op.objects[0].name if op.objects else None
        )
        return restrict(task, op.name, op.objects[0].name) if op.objects else task

    def _plan(self, task: Task, result: EpisodeResult, why: str) -> PlanResult:
        plan = self.planner.solve(task, self.config.planner_timeout_s)
        result.plans += 1
        self.events.emit(
            "plan",
            why=why,
            status=plan.status.value,
            plan=plan.lines(),
            state=task.init.literals(),
            planner=plan.stats.planner,
            time_s=round(plan.stats.time_s, 6),
            cached=plan.stats.cached,
            message=plan.message,
        )
        return plan

    def _execute(
        self, plan: tuple[GroundOperator, ...], task: Task, result: EpisodeResult
    ) -> Impasse | _Unexpected | None:
        """Execute ``plan``; return the impasse that stopped it, or the unexpected state that
        calls for a re-plan, if any."""
        # Plans of a restricted task name re-typed objects; act with the agent's own operators.
        ops = [self.task.ground_operator(p.name, *(o.name for o in p.objects)) for p in plan]
        needs = needed_after(ops, self.task.goal.positive) if self.config.monitor == "plan" else None
        for i, op in enumerate(ops):
            if (
                self._stop_at is not None
                and op.name == self._stop_at
                and (self._stop_where is None or self._stop_where(self.world.detect()))
            ):
                self._reached = op
                return None
            snapshot = self.world.save_state() if self._snapshots else None  # type: ignore[attr-defined]
            before = self.world.detect()
            beta = self.world.expected_effects(op)
            tried: list[ExecutorResult] = []
            candidates = self.candidates(op.name, before)
            self.events.emit(
                "operator_start",
                operator=str(op),
                expected=beta.literals(),
                candidates=[x.name for x in candidates],
            )
            for executor in candidates:
                watch = (
                    StallWatch(self.world, beta, self.config.stall_steps) if self.config.stall_steps else None
                )
                r = executor.execute(self.world, op, beta, watch=watch)
                tried.append(r)
                result.executed.append(r)
                self._observe(r, op)
                self.transitions.record(
                    Transition(
                        r.state_before, op, r.state_after, r.steps, r.executor, r.succeeded, result.episode
                    )
                )
                self.events.emit("executor", **r.to_json(), step=self.world.steps)
                if r.succeeded or self.world.time_up:
                    break
            if not (tried and tried[-1].succeeded):
                impasse = Impasse(op, before, self.world.detect(), tuple(tried), self.world.steps, snapshot)
                return self._record_impasse(impasse, result)
            if needs is None:
                continue
            after = self.world.detect()
            lost = {a: by for a, by in needs[i].items() if a in before.atoms and a not in after.atoms}
            if not lost:
                continue
            self._unexpected[str(op)] += 1
            unexpected = _Unexpected(op, before, tuple(tried), snapshot, tuple(sorted(map(str, lost))))
            self.events.emit(
                "unexpected",
                check="causal_link",
                operator=str(op),
                lost={str(a): by for a, by in lost.items()},
                times=self._unexpected[str(op)],
                step=self.world.steps,
            )
            if self._unexpected[str(op)] >= self.config.lost_limit:
                return self._blame(unexpected, result, f"deleted needed facts {self.config.lost_limit} times")
            return unexpected
        return None

    def _observe(self, r: ExecutorResult, op: GroundOperator) -> None:
        """Add a run to the record; one that never started, or that the episode's end cut short
        (not its own failure), says nothing about the executor."""
        if r.status is ExecutorStatus.NOT_APPLICABLE:
            return
        if r.status is ExecutorStatus.TIMED_OUT and self.world.time_up:
            return
        self.record.add(r.executor, op.name, r.state_before, r.succeeded)

    def _blame(self, unexpected: _Unexpected, result: EpisodeResult, why: str) -> Impasse:
        """The operator that left an unexpected state is the impasse (``why``)."""
        self.events.emit("blame", operator=str(unexpected.operator), why=why)
        culprit = unexpected.tried[-1]  # it reached β, and deleted what the plan needed: a failure
        self.record.add(culprit.executor, unexpected.operator.name, culprit.state_before, False)
        impasse = Impasse(
            unexpected.operator,
            unexpected.before,
            self.world.detect(),
            unexpected.tried,
            self.world.steps,
            unexpected.snapshot,
            check="causal_link",
            lost=unexpected.lost,
        )
        return self._record_impasse(impasse, result)

    def _record_impasse(self, impasse: Impasse, result: EpisodeResult) -> Impasse:
        result.impasses.append(impasse)
        self.events.emit("impasse", **impasse.to_json())
        if self.on_impasse is not None:
            self.on_impasse(impasse, self)
        return impasse
