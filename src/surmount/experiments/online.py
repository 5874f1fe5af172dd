"""Online adaptation: a deployed agent meets an unannounced novelty, adapts on the spot, goes on.

A :class:`Deployment` runs the planning agent's episodes one after another (``surmount run``).
Each :class:`NoveltyPhase` is injected at one episode and may be removed at a later one; the
agent is told neither (unless the run asks for the paper's label rule with learned executors).
With an :class:`OnlineAdapter`, an episode that ends in an impasse, where every executor the agent
has for the operator failed on its last try there (:meth:`ExecutorRecord.exhausted`), is followed
by an adaptation: an adaptation agent (the ``unified`` one by default) trains in the deployment's
own world, lent to it (:class:`~surmount.world.LentWorld`: the novelty is whatever the world
holds now, never a name), within a step budget; its executor joins the library once it has
succeeded on ``check_episodes`` full-task episodes there, alone for its operator where its I
holds; the deployment goes on from the next episode. Every step of training and of the checks is
a step of the robot's, and is counted.

:func:`phase_summary` says, per novelty phase: the episode of the impasse, the episodes and steps
(deployment and adaptation) to the first success after it, the success rate of the episodes
after it while the novelty is on, and of those after its removal, with the executors they used.

An episode's record (a line of ``episodes.jsonl``) holds what a resumed run needs: the record's
trials (``trials``) and the adaptation (``adaptation``, the executor saved under
``adapted/<k>/``), so :meth:`Deployment.resume` rebuilds the library and the record.
"""

from __future__ import annotations

import dataclasses
import math
import shutil
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from surmount.agent import AgentConfig, EventLog, Impasse, PlanningAgent
from surmount.config import from_dict
from surmount.errors import ValidationError
from surmount.executors.base import Executor, ExecutorLibrary
from surmount.executors.store import record_task_objects
from surmount.experiments.evaluator import alone_where_applicable
from surmount.experiments.library import agent_class, load_executor
from surmount.novelties import NoveltySpec, apply_novelties, revert_novelties
from surmount.planning import make_planner
from surmount.seeds import training_seed
from surmount.world import LentWorld

STALL_SLICES = 3
"""Learning slices in a row without a step after which an adaptation gives up."""


@dataclass(frozen=True)
class OnlineAdaptConfig:
    """How a deployed agent adapts at an impasse (``surmount run --adapt``)."""

    agent: str = "unified"
    """The adaptation agent (``surmount agents``); one that needs no novelty label."""
    budget_steps: int = 5000
    """Training steps per impasse (a hard cap on the learner's steps; the checks come on top)."""
    slice_steps: int = 500
    """Training steps between two checks of the learned executor (an agent that offers a verified
    repair earlier, the unified one, is checked then)."""
    check_episodes: int = 2
    """Full-task episodes in the deployment's world that the learned executor must all succeed
    on, alone for its operator where its I holds, before it joins the library."""
    max_adaptations: int = 5
    """Adaptations per run at most (a novelty no learner repairs would otherwise cost a budget
    at every episode)."""
    agent_params: dict[str, Any] = field(default_factory=dict)
    """The adaptation agent's hyper-parameters (its Config; see ``surmount agents -v``)."""

    def __post_init__(self) -> None:
        for name in ("budget_steps", "slice_steps", "check_episodes", "max_adaptations"):
            if getattr(self, name) <= 0:
                raise ValidationError(f"adapt.{name} must be > 0, got {getattr(self, name)}")

    def agent_config(self) -> Any:
        """The agent's Config with ``agent_params`` applied (strictly); checks the agent's name."""
        return from_dict(agent_class(self.agent).Config, self.agent_params, where="adapt.agent_params")

    def validate(self, family: Any) -> None:
        """Refuse, before anything runs, an agent or a setting this family cannot adapt with."""
        agent_class(self.agent).check(self.agent_config(), family, "")


@dataclass(frozen=True)
class NoveltyPhase:
    """A novelty on from episode ``inject_at`` until episode ``remove_at`` (None: to the end)."""

    novelty: NoveltySpec
    inject_at: int = 0
    remove_at: int | None = None

    def __post_init__(self) -> None:
        if not self.novelty:
            raise ValidationError("a novelty phase needs a novelty")
        if self.inject_at < 0:
            raise ValidationError(f"--inject-at must be >= 0, got {self.inject_at}")
        if self.remove_at is not None and self.remove_at <= self.inject_at:
            raise ValidationError(
                f"--remove-at {self.remove_at} must come after --inject-at {self.inject_at}"
            )

    def on(self, episode: int) -> bool:
        return episode >= self.inject_at and (self.remove_at is None or episode < self.remove_at)


class OnlineAdapter:
    """Adapts at an impasse in the deployment's world (see the module docstring)."""

    def __init__(
        self,
        config: OnlineAdaptConfig,
        family: Any,
        world: Any,
        seed: int,
        out: Path,
        agent_config: AgentConfig | None = None,
    ):
        """Adapts in ``world`` (the deployment's, lent), writes under ``out``; the check episodes'
        agent plans and acts with ``agent_config`` (its selection does not matter there: the
        learned executor is alone where it applies)."""
        self.config, self.family, self.world, self.seed, self.out = config, family, world, seed, out
        self.agent_config = agent_config or AgentConfig()

    def adapt(
        self, impasse: Impasse, library: ExecutorLibrary, k: int
    ) -> tuple[dict[str, Any], Executor | None]:
        """The ``k``-th adaptation (from 0), at ``impasse``: its record (JSON) and the executor
        that passed the checks (None: none within the budget)."""
        cfg, op = self.config, impasse.operator
        learner = self._learner(impasse, k)
        name = f"{op.name}/{cfg.agent}/{k}"
        accepted: Executor | None = None
        checks = stalled = 0
        try:
            learner.setup()
            while learner.steps < cfg.budget_steps and stalled < STALL_SLICES:
                before = learner.steps
                learner.learn(min(cfg.slice_steps, cfg.budget_steps - learner.steps))
                stalled = stalled + 1 if learner.steps == before else 0
                if learner.steps == 0:
                    continue  # nothing learned yet: the agent is the pre-novelty one
                candidate = learner.executor(name)
                successes, steps = self._check(candidate, library, k)
                checks += steps
                met = successes == cfg.check_episodes
                learner.evaluated(successes / cfg.check_episodes, met, None)
                if met:
                    accepted = candidate
                    break
            record = self._record(learner, k, op.name, accepted, checks)
            if accepted is not None:
                path = self.out / record["path"]
                shutil.rmtree(path, ignore_errors=True)
                learner.save_executor(path)
                record_task_objects(path, self.world.task)
        finally:
            learner.close()
        return record, accepted

    def load(self, record: dict[str, Any], task: Any) -> Executor:
        """The executor an accepted adaptation saved (a resumed run), under its name of then."""
        x = load_executor(self.out / record["path"], task, self.family)
        return dataclasses.replace(x, name=record["executor"])

    def _learner(self, impasse: Impasse, k: int) -> Any:
        from surmount.learning.agents import AdaptContext  # lazy: torch

        state = impasse.state_before
        (self.out / f"adapted/{k}").mkdir(parents=True, exist_ok=True)
        context = AdaptContext(
            family=self.family,
            operator=impasse.operator,
            failure_state=state,
            initiation=self.family.initiation(state),
            seed=self.seed + k,
            out=self.out / f"adapted/{k}",
            make_world=lambda: LentWorld(self.world),
            task=self.world.task,
            novelty_label=None,  # the deployed agent is told nothing
            impasse=impasse,
        )
        return agent_class(self.config.agent)(self.config.agent_config(), context)

    def _check(self, candidate: Executor, library: ExecutorLibrary, k: int) -> tuple[int, int]:
        """Successes and steps of ``candidate`` on the check episodes (seeded from the ``online``
        training stream), alone for its operator where its I holds."""
        trial = alone_where_applicable(ExecutorLibrary([*library, candidate]), [candidate])
        agent = PlanningAgent(self.world, trial, make_planner(), self.agent_config, EventLog(None))
        successes = steps = 0
        for i in range(self.config.check_episodes):
            r = agent.run_episode(i, seed=training_seed(self.seed + k, "online", i))
            successes += r.success
            steps += r.steps
        return successes, steps

    def _record(self, learner: Any, k: int, operator: str, accepted: Executor | None, checks: int) -> dict:
        told = learner.describe_run() if hasattr(learner, "describe_run") else {}
        return {
            "index": k,
            "operator": operator,
            "accepted": accepted is not None,
            "executor": accepted.name if accepted is not None else None,
            "path": f"adapted/{k}/executor",
            "train_steps": learner.steps,
            "check_steps": checks,
            "stage": told.get("stage_resolved"),
            "repair": told.get("repair"),
        }


class Deployment:
    """The deployed agent's episodes under unannounced novelty phases (module docstring)."""

    def __init__(
        self,
        agent: PlanningAgent,
        phases: Sequence[NoveltyPhase] = (),
        seed: int = 0,
        adapter: OnlineAdapter | None = None,
        tell_label: bool = False,
    ):
        """``agent`` acts in its world with its library; episode ``i`` is seeded ``seed + i`` and
        each phase's novelty with ``seed``. ``tell_label``: while a phase is on, the agent is told
        its novelty's names (the paper's label rule, §5.2); a removed novelty is not announced."""
        check_phases(phases)
        self.agent, self.phases, self.seed = agent, tuple(phases), seed
        self.adapter, self.tell_label = adapter, tell_label
        self.world, self.events = agent.world, agent.events
        self._applied: dict[int, list[Any]] = {}
        self.adaptations = 0

    def episode(self, ep: int) -> dict[str, Any]:
        """Run episode ``ep`` (and the adaptation it calls for): its record."""
        self._set_phases(ep)
        start = len(self.agent.record)
        result = self.agent.run_episode(ep, seed=self.seed + ep)
        on = self._on(ep)
        rec: dict[str, Any] = {
            "episode": ep,
            "seed": self.seed + ep,
            "success": result.success,
            "steps": result.steps,
            "wall_s": round(result.wall_s, 4),
            "novelty": on.novelty.to_config() if on is not None else None,
            "impasses": [i.operator.name for i in result.impasses],
            "reason": result.reason,
            "used": {r.operator.strip("(").split()[0]: r.executor for r in result.executed if r.succeeded},
            "trials": self.agent.record.to_json(start),
        }
        impasse = self._to_adapt(result)
        if impasse is not None:
            rec["adaptation"] = self._adapt(impasse, ep)
        return rec

    def resume(self, done: Sequence[dict[str, Any]]) -> None:
        """Rebuild the record and the library of the episodes ``done`` (in order)."""
        for rec in done:
            self.agent.record.load(rec.get("trials", ()))
            adaptation = rec.get("adaptation")
            if adaptation is None:
                continue
            self.adaptations += 1
            if adaptation["accepted"] and self.adapter is not None:
                self.agent.library.add(self.adapter.load(adaptation, self.world.task))

    # ------------------------------------------------------------------ parts

    def _on(self, ep: int) -> NoveltyPhase | None:
        return next((p for p in self.phases if p.on(ep)), None)

    def _set_phases(self, ep: int) -> None:
        """Apply the phases that are on at ``ep`` and revert those that are not, unannounced."""
        for i, phase in enumerate(self.phases):
            applied = i in self._applied
            if phase.on(ep) and not applied:
                self._applied[i] = apply_novelties(self.world, phase.novelty, seed=self.seed)
                names = [n.name for n in self._applied[i]]
                self.events.emit("novelty_injected", episode=ep, novelties=names)
                if self.tell_label:
                    self.agent.novelty_patterns = frozenset(names)
            elif applied and not phase.on(ep):
                revert_novelties(self.world, self._applied.pop(i))
                self.events.emit("novelty_removed", episode=ep, novelties=list(phase.novelty.names))
                if self.tell_label:
                    self.agent.novelty_patterns = frozenset()

    def _to_adapt(self, result: Any) -> Impasse | None:
        """The impasse to adapt to after this episode, if any: the first of a failed episode,
        where nothing the agent has for its operator is left untried (``observed``: every
        executor applicable where it started failed there on its last try)."""
        if self.adapter is None or result.success or not result.impasses:
            return None
        if self.adaptations >= self.adapter.config.max_adaptations:
            return None
        impasse = result.impasses[0]
        if self.agent.config.selection == "observed":
            here = self.agent.library.applicable(impasse.operator.name, impasse.state_before)
            if not self.agent.record.exhausted(impasse.operator.name, impasse.state_before, here):
                return None
        return impasse

    def _adapt(self, impasse: Impasse, ep: int) -> dict[str, Any]:
        assert self.adapter is not None
        self.events.emit("adapt_start", episode=ep, operator=str(impasse.operator), index=self.adaptations)
        record, executor = self.adapter.adapt(impasse, self.agent.library, self.adaptations)
        self.adaptations += 1
        if executor is not None:
            self.agent.library.add(executor)
        self.events.emit("adapt_end", episode=ep, **record)
        return record


def check_phases(phases: Sequence[NoveltyPhase]) -> None:
    ordered = sorted(phases, key=lambda p: p.inject_at)
    for a, b in zip(ordered, ordered[1:], strict=False):
        if a.remove_at is None or a.remove_at > b.inject_at:
            raise ValidationError(
                f"novelty phases overlap: {a.novelty} from episode {a.inject_at} and {b.novelty} from {b.inject_at}"
            )


def phase_summary(phase: NoveltyPhase, episodes: Sequence[dict[str, Any]], until: int | None = None) -> dict:
    """What happened under ``phase`` (module docstring); ``until``: the episode the next phase
    starts (the episodes after the removal end there)."""
    during = [e for e in episodes if phase.on(e["episode"])]
    out: dict[str, Any] = {
        "novelty": str(phase.novelty),
        "inject_at": phase.inject_at,
        "remove_at": phase.remove_at,
        "episodes": len(during),
        "impasse_episode": None,
        "impasse_operator": None,
        "adaptations": [e["adaptation"] for e in during if "adaptation" in e],
        "first_success_episode": None,
        "episodes_to_first_success": None,
        "steps_to_first_success": None,
        "success_rate_after": None,
        "success_rate_next_20": None,
    }
    met = next((i for i, e in enumerate(during) if e["impasses"] and not e["success"]), None)
    if met is not None:
        out["impasse_episode"] = during[met]["episode"]
        out["impasse_operator"] = during[met]["impasses"][0]
        after = during[met + 1 :]
        out["success_rate_after"] = _rate(after)
        out["success_rate_next_20"] = _rate(after[:20])
        first = next((i for i, e in enumerate(after) if e["success"]), None)
        if first is not None:
            span = during[met : met + first + 2]
            out["first_success_episode"] = after[first]["episode"]
            out["episodes_to_first_success"] = first + 1
            out["steps_to_first_success"] = sum(_robot_steps(e) for e in span)
    if phase.remove_at is not None:
        end = until if until is not None else math.inf
        removed = [e for e in episodes if phase.remove_at <= e["episode"] < end]
        out["episodes_after_removal"] = len(removed)
        out["success_rate_after_removal"] = _rate(removed)
        used = Counter((op, x) for e in removed for op, x in e.get("used", {}).items())
        out["executors_after_removal"] = {
            op: {x: n for (o, x), n in sorted(used.items()) if o == op} for op in sorted({o for o, _ in used})
        }
        out["adaptations"] += [e["adaptation"] for e in removed if "adaptation" in e]
    return out


def _robot_steps(episode: dict[str, Any]) -> int:
    """Every step an episode cost the robot: its own, and its adaptation's training and checks."""
    a = episode.get("adaptation") or {}
    return int(episode["steps"]) + int(a.get("train_steps", 0)) + int(a.get("check_steps", 0))


def _rate(episodes: Sequence[dict[str, Any]]) -> float | None:
    return round(sum(bool(e["success"]) for e in episodes) / len(episodes), 4) if episodes else None


def summarise_phases(phases: Sequence[NoveltyPhase], episodes: Sequence[dict[str, Any]]) -> list[dict]:
    """:func:`phase_summary` of each phase, in the order they start."""
    ordered = sorted(phases, key=lambda p: p.inject_at)
    nexts: list[int | None] = [p.inject_at for p in ordered[1:]]
    return [phase_summary(p, episodes, n) for p, n in zip(ordered, [*nexts, None], strict=True)]
