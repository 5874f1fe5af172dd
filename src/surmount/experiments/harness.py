"""Adaptation runs: the paper's protocol (seed §V, prior-work-notes §6.5), resumable.

The pre-novelty agent meets the novelty and hits an impasse; an adaptation agent learns a new
executor for the failed operator; every ``eval_every`` training steps the *whole* agent (planner,
scripted executors and the learned one) is evaluated on ``eval_episodes`` deterministic episodes of
the full task (evaluation steps are not training steps). ``T_adapt`` is the step count of the first
evaluation with success ≥ ``threshold`` (else the cap). A checkpoint follows every evaluation, so a
killed run loses at most one evaluation interval; a finished run is not re-run.

This module composes the parts: the protocol (:mod:`~surmount.experiments.protocol`), the run
directory (:mod:`~surmount.experiments.rundir`), the evaluator
(:mod:`~surmount.experiments.evaluator`), the checkpointer
(:mod:`~surmount.experiments.checkpointer`) and the progress report
(:mod:`~surmount.experiments.progress`).
"""

from __future__ import annotations

import shutil
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from surmount.agent import AgentConfig, EventLog, Impasse, PlanningAgent
from surmount.agent.transitions import TransitionLog
from surmount.config import from_dict
from surmount.envs import DEFAULT_FAMILY
from surmount.envs.family import family
from surmount.errors import ValidationError
from surmount.executors.selection import ExecutorRecord, check_selection, record_context
from surmount.executors.store import record_task_objects
from surmount.experiments.checkpointer import Checkpointer
from surmount.experiments.evaluator import (
    CSV_COLUMNS,
    Evaluation,
    EvaluationSpec,
    Evaluator,
    WorldSpec,
    novelty_field,
)
from surmount.experiments.library import agent_class, load_executor
from surmount.experiments.parallel import ParallelEvaluator
from surmount.experiments.progress import Progress
from surmount.experiments.protocol import ProtocolConfig
from surmount.experiments.rundir import RunDir, run_metadata, status
from surmount.novelties import NoveltySpec
from surmount.seeds import training_seed
from surmount.world import LentWorld

__all__ = [
    "CSV_COLUMNS",
    "PROGRESS_EVERY_STEPS",
    "AdaptConfig",
    "Evaluation",
    "ProtocolConfig",
    "load_executor",
    "meet_novelty",
    "run_adaptation",
    "run_dir_name",
    "run_metadata",
    "status",
]

PROGRESS_EVERY_STEPS = 500
MEET_ATTEMPTS = 10
"""Episodes of the pre-novelty agent that :func:`meet_novelty` runs, at most, to meet an impasse."""
MEET_MORE = 50
"""Meeting episodes, in all, where the first ``MEET_ATTEMPTS`` met no impasse but the agent's library
scores below the threshold (a carried repair that fails on some tasks): the run meets the novelty
on more tasks before it says that nothing needed learning."""
STALL_SLICES = 3
"""Learning slices in a row without an environment step after which a run stops (an agent that
cannot start its episodes would otherwise be evaluated forever)."""
"""How often (training steps, a multiple of 50) a run rewrites its ``progress.json``."""


@dataclass(frozen=True)
class AdaptConfig(ProtocolConfig):
    """One adaptation run: the protocol's fields (:class:`ProtocolConfig`) and what is adapted."""

    env: str = DEFAULT_FAMILY
    novelty: NoveltySpec = NoveltySpec(("Door",))
    """The novelty met (its text is parsed once, here: ``"Obstacle+Lightoff"``)."""
    agent: str = "unified"
    seed: int = 0
    agent_params: dict[str, Any] = field(default_factory=dict)
    """Overrides of the agent's hyper-parameters (its Config dataclass; see `surmount agents`)."""
    world: dict[str, Any] = field(default_factory=dict)
    """Simulator settings of the environment family."""
    prior_executors: tuple[str, ...] = ()
    """Saved executors (``executor/`` of earlier runs) already in the library (novelty sequences)."""
    transfer: bool = False
    """Warm start from the closest prior executor of the same operator (the paper's -T flag, §5.3):
    the one whose novelty pattern overlaps the current one most."""
    selection: str = "label"
    """How the agent that meets the novelty, and every evaluation, ranks an operator's executors
    (:attr:`~surmount.agent.AgentConfig.selection`): ``label``, told the novelty (the paper's);
    ``observed``, told nothing (a prior executor is tried where its I holds and its record here
    does not say it failed)."""

    def __post_init__(self) -> None:
        super().__post_init__()
        check_selection(self.selection)
        spec = novelty_field(self.novelty, self.env)
        if not spec:
            raise ValidationError("an adaptation run needs a novelty (--novelty NAME, names joined with '+')")
        object.__setattr__(self, "novelty", spec)

    @property
    def novelty_patterns(self) -> frozenset[str]:
        """The novelty names the agent is told (Q7 of §12: a supplied label; none under the
        ``observed`` selection)."""
        return self.novelty.patterns if self.selection == "label" else frozenset()

    def agent_config(self) -> Any:
        """The agent's Config dataclass with ``agent_params`` applied (strictly)."""
        return from_dict(agent_class(self.agent).Config, self.agent_params, where="agent_params")

    def evaluation_spec(self) -> EvaluationSpec:
        """The world under the novelty, and the evaluation episodes, of this run."""
        world = WorldSpec(self.env, dict(self.world), self.novelty, self.seed)
        return EvaluationSpec(
            world,
            self.eval_episodes,
            self.eval_seed,
            self.novelty_patterns,
            self.prior_executors,
            self.eval_fallback,
            self.selection,
        )

    def validate(self) -> None:
        """Check every name and nested key before anything is written (the novelty's names were
        checked when the config was made)."""
        from_dict(family(self.env).config_cls, self.world, where="world")
        agent_class(self.agent).check(self.agent_config(), family(self.env), str(self.novelty))
        for p in self.prior_executors:
            if not (Path(p) / "executor.json").exists():
                raise ValidationError(
                    f"prior executor {p}: no executor.json there (expected a finished run's executor/ folder)"
                )


def run_dir_name(cfg: AdaptConfig) -> str:
    return f"{cfg.agent}__{'-'.join(cfg.novelty.names)}__seed{cfg.seed}"


def run_adaptation(
    cfg: AdaptConfig, out: Path, progress: bool = True, eval_workers: int = 1, extend: bool = False
) -> dict[str, Any]:
    """Run (or resume, or skip when finished) one adaptation run into ``out``; returns the summary.

    ``eval_workers`` > 1 spreads each evaluation's episodes over that many processes
    (:mod:`~surmount.experiments.parallel`): the same results, in less wall time. It is how a run
    is executed, not what it is, so it is not part of the saved config.

    ``extend``: ``cfg`` may raise the saved run's ``max_steps``; a finished run that did not
    converge goes on from its last checkpoint to the new cap (:meth:`RunDir.extend`).
    """
    cfg.validate()
    if eval_workers < 1:
        raise ValidationError(f"eval_workers must be >= 1, got {eval_workers}")
    run = RunDir(out)
    finished = run.open(cfg, extend=extend)
    if finished is not None:
        return finished
    return _Adaptation(cfg, run, progress, eval_workers).execute()


def meet_novelty(
    evaluator: Evaluator,
    events: EventLog,
    novelty: NoveltySpec | str,
    seed: int,
    transitions: Path | None = None,
    attempts: range = range(MEET_ATTEMPTS),
) -> Impasse | None:
    """One episode (seed ``seed``) of the pre-novelty agent in the evaluator's world, which holds
    the novelty: the impasse it hits, if any, with a snapshot of where its operator started (where
    the world can save one). Its executed transitions go to ``transitions`` (JSON lines).

    An impasse that the restricted re-plan got around needs no new executor (§5.3). Where a
    novelty breaks only some tasks (a short drive on ice may pass), the episodes ``attempts`` are run
    until one ends in an impasse; episode ``k`` is seeded from the ``meet`` training stream of run
    seed ``seed`` (:mod:`surmount.seeds`: never an evaluation scene).
    """
    spec = evaluator.spec
    agent = PlanningAgent(
        evaluator.world,
        evaluator.library(),
        evaluator.planner,
        AgentConfig(snapshots=True, selection=spec.selection),
        events=events,
        novelty_patterns=spec.novelty_patterns,
        transitions=TransitionLog(transitions),
        record=ExecutorRecord(record_context(family(spec.world.env)))
        if spec.selection == "observed"
        else None,
    )
    events.emit("meet_novelty", novelty=str(novelty))
    for attempt in attempts:
        result = agent.run_episode(-1, seed=training_seed(seed, "meet", attempt))
        if result.impasses and not result.success:
            return result.impasses[0]
    return None


class _Adaptation:
    """One run of :func:`run_adaptation`: meet, learn in slices, evaluate, checkpoint, finish."""

    def __init__(self, cfg: AdaptConfig, run: RunDir, progress: bool, eval_workers: int = 1):
        self.cfg, self.run, self.show_bar = cfg, run, progress
        self.eval_workers = eval_workers
        self.parallel: Any = None
        self.restarted = run.has_events()  # an earlier process wrote to this run's event log
        self.events = run.events()
        self.checkpointer = Checkpointer(run.checkpoints)
        self.evaluations: list[Evaluation] = []
        self.wall_before = 0.0
        self.start = time.perf_counter()

    def execute(self) -> dict[str, Any]:
        import torch  # lazy: torch

        torch.set_num_threads(1)
        cfg = self.cfg
        if self.restarted:  # the events that follow repeat the meeting (without a checkpoint, step 0 too)
            self.events.emit("restart", checkpoint=self.checkpointer.latest() is not None)
        self.evaluator = Evaluator(cfg.evaluation_spec())
        transitions = self.run.path / "transitions.jsonl"
        transitions.unlink(missing_ok=True)  # a resumed run meets the novelty again
        impasse = meet_novelty(self.evaluator, self.events, cfg.novelty, cfg.seed, transitions)
        if impasse is None:
            first = Evaluation.at(0, self.evaluator.evaluate(None), self._wall_s())
            if first.success_rate >= cfg.threshold:
                return self._no_impasse(first)
            # the library (a carried repair) fails on some tasks: meet the novelty on more of them
            self.events.emit("below_threshold_without_impasse", success_rate=first.success_rate)
            more = range(MEET_ATTEMPTS, MEET_MORE)
            impasse = meet_novelty(self.evaluator, self.events, cfg.novelty, cfg.seed, transitions, more)
            if impasse is None:
                return self._no_impasse(first)
        agent = self._make_agent(impasse)
        self._resume(agent)
        self.start = time.perf_counter()
        progress = self._progress(agent.steps)
        try:
            if not self.evaluations:
                self._evaluate(agent, progress)
            stalled = 0
            while not cfg.done(agent.steps, self.evaluations):
                before = agent.steps
                agent.learn(cfg.next_slice(agent.steps), progress.callback(agent.steps))
                stalled = stalled + 1 if agent.steps == before else 0
                if stalled >= STALL_SLICES:
                    raise RuntimeError(
                        f"agent {cfg.agent!r} took no environment step in {STALL_SLICES} learning slices "
                        f"in a row (at {agent.steps} steps); the run stops instead of evaluating forever"
                    )
                self._evaluate(agent, progress)
                self._checkpoint(agent)
                progress.show_evaluation()
        finally:
            progress.close()
            agent.close()
            if self.parallel is not None:
                self.parallel.close()
        summary = self._finish(agent)
        self.evaluator.close()
        return summary

    # ------------------------------------------------------------------ parts

    def _make_agent(self, impasse: Impasse) -> Any:
        """The adaptation agent for the failed operator, set up (and warm-started with transfer)."""
        from surmount.learning.agents import AdaptationAgent, AdaptContext  # lazy: torch

        cfg, state, fam = self.cfg, impasse.state_before, family(self.cfg.env)
        context = AdaptContext(
            family=fam,
            operator=impasse.operator,
            failure_state=state,
            initiation=fam.initiation(state),
            seed=cfg.seed,
            out=self.run.path,
            make_world=self._lend_world if fam.one_world_per_process else cfg.evaluation_spec().world.build,
            task=self.evaluator.world.task,
            novelty_label=str(cfg.novelty),
            impasse=impasse,
        )
        agent = agent_class(cfg.agent)(cfg.agent_config(), context)
        agent.setup()
        if cfg.transfer:
            source = self.evaluator.priors.closest(impasse.operator.name, cfg.novelty_patterns)
            if source is not None and type(agent).warm_start is AdaptationAgent.warm_start:
                warnings.warn(
                    f"agent {cfg.agent!r} does not warm-start from a prior executor: --transfer has no "
                    "effect on it (its --prior executors still serve through the library)",
                    stacklevel=2,
                )
                self.events.emit("warm_start_unsupported", agent=cfg.agent, executor=source.name)
            elif source is not None:
                agent.warm_start(source)
                pattern = sorted(source.novelty_pattern)
                self.events.emit("warm_start", executor=source.name, novelty_pattern=pattern)
        return agent

    def _progress(self, initial_steps: int) -> Progress:
        cfg = self.cfg
        progress = Progress(
            self.run.progress,
            cfg.max_steps,
            f"{cfg.agent}/{cfg.novelty}/s{cfg.seed}",
            every_steps=PROGRESS_EVERY_STEPS,
            bar=self.show_bar,
            initial_steps=initial_steps,
        )
        if self.evaluations:
            progress.evaluated(self.evaluations[-1].success_rate)
        return progress

    def _wall_s(self) -> float:
        return self.wall_before + time.perf_counter() - self.start

    def _lend_world(self) -> Any:
        """The evaluator's world, for a family with one world per process: the agent trains and
        the harness evaluates in turns, each resetting it; the agent's ``close`` leaves it open."""
        return LentWorld(self.evaluator.world)

    def _evaluate(self, agent: Any, progress: Progress) -> None:
        scores = self._scores(agent)
        ev = Evaluation.at(agent.steps, scores, self._wall_s())
        self.evaluations.append(ev)
        self.run.write_results(self.evaluations)
        self.events.emit("evaluation", **ev.row())
        self.run.log_tensorboard(ev)
        progress.evaluated(ev.success_rate)
        agent.evaluated(
            ev.success_rate, ev.success_rate >= self.cfg.threshold, scores.failures_where_evaluated
        )

    def _scores(self, agent: Any) -> Any:
        if agent.steps == 0:
            # Before any training the agent is the pre-novelty one: an untrained executor's drift
            # must not count as adaptation (an SB3 policy's random motion through the activate
            # area once "converged" Door at step 0).
            return self.evaluator.evaluate(None, operator=agent.context.operator.name)
        if self.eval_workers == 1:
            return self.evaluator.evaluate(agent.executor(f"{agent.context.operator.name}/{agent.name}"))
        if self.parallel is None:
            self.parallel = ParallelEvaluator(self.cfg.evaluation_spec(), self.eval_workers)
        shipped = self.run.path / "evaluated_executor"
        shutil.rmtree(shipped, ignore_errors=True)
        agent.save_executor(shipped)
        return self.parallel.evaluate(shipped, family(self.cfg.env).rewards)

    def _checkpoint(self, agent: Any) -> None:
        state = {
            "steps": agent.steps,
            "evaluations": [e.row() for e in self.evaluations],
            "wall_s": round(self._wall_s(), 2),
        }
        self.checkpointer.save(agent.save, state)
        self.events.emit("checkpoint", steps=agent.steps)

    def _resume(self, agent: Any) -> None:
        state = self.checkpointer.restore(agent.load)
        if state is None:
            return
        self.evaluations = [Evaluation(**row) for row in state["evaluations"]]
        self.wall_before = state["wall_s"]
        self.run.write_results(self.evaluations)  # drop evaluations newer than the checkpoint
        self.events.emit("resumed", steps=agent.steps)

    def _no_impasse(self, ev: Evaluation) -> dict[str, Any]:
        """The run's end where no meeting episode ended in an impasse: ``ev``, the library's
        evaluation, is its only one."""
        self.evaluations.append(ev)
        self.run.write_results(self.evaluations)
        self.events.emit("no_impasse", success_rate=ev.success_rate)
        self.events.close()
        self.evaluator.close()
        summary = self._summary(None, 0, self._wall_s())  # the meeting and the evaluation it took
        self.run.write_summary(summary)  # finished: a rerun or a sweep does not run it again
        return summary

    def _finish(self, agent: Any) -> dict[str, Any]:
        wall = self._wall_s()
        summary = self._summary(agent.context.operator.name, agent.steps, wall)
        # an agent may say more about its run (the unified agent: stage, class, steps per stage)
        extra = agent.describe_run() if hasattr(agent, "describe_run") else {}
        summary.update({k: v for k, v in extra.items() if k not in summary})
        finished = {k: summary[k] for k in ("T_adapt", "success_post", "converged", "steps")}
        self.events.emit("finished", **finished)
        self.events.close()
        shutil.rmtree(self.run.executor, ignore_errors=True)
        agent.save_executor(self.run.executor)
        record_task_objects(self.run.executor, self.evaluator.world.task)  # what another task binds by
        self.run.write_summary(summary)
        return summary

    def _summary(self, operator: str | None, steps: int, wall: float) -> dict[str, Any]:
        cfg = self.cfg
        return {
            "agent": cfg.agent,
            "novelty": str(cfg.novelty),
            "seed": cfg.seed,
            **cfg.outcome(self.evaluations),
            "steps": steps,
            "max_steps": cfg.max_steps,
            "eval_every": cfg.eval_every,
            "eval_episodes": cfg.eval_episodes,
            "evaluations": len(self.evaluations),
            "wall_s": round(wall, 1),
            "train_steps_per_s": round(steps / wall, 2) if wall > 0 and steps else None,
            "operator": operator,
        }
