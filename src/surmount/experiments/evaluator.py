"""Evaluation of the whole agent: planner, scripted executors and learned ones (prior-work-notes §6.5).

An evaluation runs the planning agent on ``episodes`` full-task episodes; episode ``i`` resets the
world with seed ``eval_seed + i``, the same at every evaluation. What an evaluation keeps of an
episode is an :class:`EpisodeOutcome`; its :class:`Scores` are a function of the outcomes in
episode order alone.

Everything an :class:`Evaluator` is built from is data (:class:`EvaluationSpec`: the world as a
family name, settings and novelty; the prior executors as paths), and an episode depends only on its
index. So a later change can spread the episodes over worker processes — each builds its own
``Evaluator(spec)`` and runs ``episode(i, ...)`` for its share — and merge the outcomes with
:meth:`Scores.of` into the same scores as here.
"""

from __future__ import annotations

import dataclasses
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from surmount.agent import AgentConfig, EventLog, PlanningAgent
from surmount.config import from_dict
from surmount.envs.family import FAMILIES, family
from surmount.executors.base import Executor, ExecutorLibrary
from surmount.executors.selection import ExecutorRecord, record_context
from surmount.experiments.library import PriorExecutors
from surmount.novelties import NoveltySpec, apply_novelties
from surmount.planning import make_planner
from surmount.symbolic.structs import State

CSV_COLUMNS = (
    "steps",
    "success_rate",
    "operator_success_rate",
    "mean_reward",
    "mean_episode_length",
    "wall_s",
)
"""The columns of a run's ``results.csv``, one row per evaluation."""


class Rewards(Protocol):
    """The family's sparse reward (§6.1): ``success`` once on success, ``step`` for every other step."""

    @property
    def success(self) -> float: ...

    @property
    def step(self) -> float: ...


@dataclass(frozen=True)
class EpisodeOutcome:
    """What an evaluation keeps of one episode."""

    success: bool
    operator_success: bool
    """The evaluated operator succeeded when last tried (the task's success when none is named)."""
    steps: int
    failed_where_evaluated: bool = False
    """The episode failed, and its first failure was where the executor under evaluation applies
    (its operator, its I holding before the step), not elsewhere in the task."""
    executors: tuple[str, ...] = ()
    """The executors that ran in the episode (each once, in the order first run)."""


@dataclass(frozen=True)
class Scores:
    """The scores of one evaluation."""

    success_rate: float
    operator_success_rate: float
    mean_reward: float
    """Mean return under the family's sparse reward."""
    mean_episode_length: float
    failures_where_evaluated: float | None = None
    """Of the failed episodes, the share whose first failure was where the evaluated executor
    applies (None: none failed; 0 for the pre-novelty agent). Not in ``results.csv``: the
    hierarchy's ``escalate_on=where`` reads it."""
    executors: tuple[tuple[str, int], ...] = ()
    """Each executor that ran, with the number of episodes it ran in (most first; not in
    ``results.csv``: the sequence's ``executors`` column reads it)."""

    @classmethod
    def of(cls, outcomes: Sequence[EpisodeOutcome], rewards: Rewards) -> Scores:
        """The scores of ``outcomes`` (in episode order), rounded as written to ``results.csv``."""
        n = len(outcomes)
        returns = [rewards.success * o.success + rewards.step * (o.steps - o.success) for o in outcomes]
        failed = [o for o in outcomes if not o.success]
        return cls(
            round(sum(o.success for o in outcomes) / n, 4),
            round(sum(o.operator_success for o in outcomes) / n, 4),
            round(sum(returns) / n, 2),
            round(sum(o.steps for o in outcomes) / n, 1),
            round(sum(o.failed_where_evaluated for o in failed) / len(failed), 4) if failed else None,
            tuple(Counter(x for o in outcomes for x in o.executors).most_common()),
        )


@dataclass(frozen=True)
class Evaluation:
    """One row of ``results.csv``: the scores after ``steps`` training steps, at ``wall_s`` of the run."""

    steps: int
    success_rate: float
    operator_success_rate: float
    mean_reward: float
    mean_episode_length: float
    wall_s: float

    @classmethod
    def at(cls, steps: int, scores: Scores, wall_s: float) -> Evaluation:
        return cls(
            steps,
            scores.success_rate,
            scores.operator_success_rate,
            scores.mean_reward,
            scores.mean_episode_length,
            round(wall_s, 1),
        )

    def row(self) -> dict[str, Any]:
        return {k: getattr(self, k) for k in CSV_COLUMNS}


def novelty_field(value: Any, env: str, where: str = "novelty") -> NoveltySpec:
    """A config's novelty field (a spec, its text or None) as the spec of family ``env``: the one
    place a config parses it (an unknown family is named as such, before the novelty's names)."""
    FAMILIES.get(env)
    return NoveltySpec.coerce(value, env, where)


@dataclass(frozen=True)
class WorldSpec:
    """A world as data: the family, its simulator settings, and the novelty applied (or none)."""

    env: str
    world: dict[str, Any] = field(default_factory=dict)
    """Settings of the family's config dataclass (defaults where absent)."""
    novelty: NoveltySpec = NoveltySpec()
    """The novelty applied (text is parsed; None or the empty spec: none)."""
    novelty_seed: int = 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "novelty", novelty_field(self.novelty, self.env))

    def build(self) -> Any:
        """The family's world with the novelty applied."""
        fam = family(self.env)
        world = fam.make_world(from_dict(fam.config_cls, self.world, where="world"), None)
        if self.novelty:
            apply_novelties(world, self.novelty, seed=self.novelty_seed)
        return world


@dataclass(frozen=True)
class EvaluationSpec:
    """Everything an evaluation is built from, as data."""

    world: WorldSpec
    episodes: int
    eval_seed: int
    novelty_patterns: frozenset[str] = frozenset()
    """The novelty names the agent is told (Q7 of §12: a supplied label)."""
    prior_executors: tuple[str, ...] = ()
    """Saved executors (``executor/`` folders) in the library besides the family's scripted ones."""
    fallback: bool = False
    """The evaluated executor's operator keeps its other executors, tried after it (see
    :attr:`~surmount.experiments.protocol.ProtocolConfig.eval_fallback`)."""
    selection: str = "label"
    """How the agent ranks an operator's executors (:attr:`~surmount.agent.AgentConfig.selection`):
    ``label`` by ``novelty_patterns``; ``observed`` without them, from I and the record of the
    evaluation's earlier episodes (the record starts empty at each :meth:`Evaluator.evaluate`)."""


class _Outside:
    """I of an executor where none of ``learned`` applies (and its own I holds, if it has one)."""

    def __init__(self, inner: Any, learned: tuple[Executor, ...]):
        self.inner, self.learned = inner, learned

    def holds(self, state: State) -> bool:
        if self.inner is not None and not self.inner.holds(state):
            return False
        return not any(x.applicable(state) for x in self.learned)


def alone_where_applicable(library: ExecutorLibrary, extra: Sequence[Executor]) -> ExecutorLibrary:
    """``library`` (which holds ``extra``) changed in place so that, wherever one of ``extra``
    applies (its I holds), it is the only executor of its operator; elsewhere the others stay."""
    keep = {id(x) for x in extra}
    for operator in {o for x in extra for o in x.operators}:
        learned = tuple(x for x in extra if operator in x.operators)
        for other in library.executors(operator):
            if id(other) not in keep:
                library.remove(other.name)
                outside = _Outside(other.initiation, learned)
                library.add(dataclasses.replace(other, initiation=outside))  # type: ignore[arg-type]
    return library


class Evaluator:
    """Builds the world, the planner and the prior executors of ``spec``, and evaluates libraries.

    The run that owns an evaluator also meets the novelty in its :attr:`world` with its
    :meth:`library` and :attr:`planner`, as the paper's agent does before it adapts.
    """

    def __init__(self, spec: EvaluationSpec):
        self.spec = spec
        self._family = family(spec.world.env)
        self.world = spec.world.build()
        self.planner = make_planner()
        self.priors = PriorExecutors.load(spec.prior_executors, self.world.task, self._family)

    def library(self, *extra: Executor) -> ExecutorLibrary:
        """A fresh library: the family's scripted executors, the prior ones, then ``extra``.

        Without :attr:`EvaluationSpec.fallback`, ``extra``'s executors are the only ones of their
        operators wherever one of them applies (its I holds): a learned executor that fails is not
        followed by the scripted one. Where none applies (another road than the impasse's, for a
        repair whose I is the failure's place), the operator's other executors stay, as in the
        agent's library: there the learned executor claims nothing.
        """
        library = self.priors.library(self._family.make_library, *extra)
        return library if self.spec.fallback else alone_where_applicable(library, extra)

    def evaluate(self, executor: Executor | None = None, operator: str | None = None) -> Scores:
        """The whole agent with ``executor`` added to the library, on every episode of the spec.

        The operator success rate is that of ``executor``'s operator, or of ``operator`` (the
        task's success without either).
        """
        agent = self._agent(self.library(*([executor] if executor is not None else [])))
        operator = executor.operator if executor is not None else operator
        outcomes = [self._episode(agent, i, operator, executor) for i in range(self.spec.episodes)]
        return Scores.of(outcomes, self._family.rewards)

    def episode(self, index: int, executor: Executor | None = None) -> EpisodeOutcome:
        """Episode ``index`` alone (seed ``eval_seed + index``), as :meth:`evaluate` runs it."""
        agent = self._agent(self.library(*([executor] if executor is not None else [])))
        if executor is None:
            return self._episode(agent, index, None)
        return self._episode(agent, index, executor.operator, executor)

    def close(self) -> None:
        self.world.close()

    def __enter__(self) -> Evaluator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _agent(self, library: ExecutorLibrary) -> PlanningAgent:
        if self.spec.selection == "label":
            return PlanningAgent(
                self.world,
                library,
                self.planner,
                novelty_patterns=self.spec.novelty_patterns,
                events=EventLog(None),
            )
        return PlanningAgent(
            self.world,
            library,
            self.planner,
            AgentConfig(selection=self.spec.selection),
            EventLog(None),
            record=ExecutorRecord(record_context(self._family)),
        )

    def _episode(
        self, agent: PlanningAgent, index: int, operator: str | None, evaluated: Executor | None = None
    ) -> EpisodeOutcome:
        r = agent.run_episode(index, seed=self.spec.eval_seed + index)
        op_ok = r.operator_success(operator) if operator else r.success
        failures = [x for x in r.executed if not x.succeeded]
        where = False
        if not r.success and evaluated is not None and failures:
            # the first failure is where the task broke; a fallback or a replanned step that
            # fails after it starts from where the first one left the car
            first = failures[0]
            name = first.operator.strip("(").split()[0]
            where = name in evaluated.operators and evaluated.applicable(first.state_before)
        ran = tuple(dict.fromkeys(x.executor for x in r.executed))
        return EpisodeOutcome(bool(r.success), bool(op_ok), r.steps, where, ran)
