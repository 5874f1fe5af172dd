"""Adaptation runs: the paper's protocol (seed §V, prior-work-notes §6.5), resumable.

The pre-novelty agent meets the novelty and hits an impasse; an adaptation agent learns a new
executor for the failed operator; every ``eval_every`` training steps the *whole* agent (planner,
scripted executors and the learned one) is evaluated on ``eval_episodes`` deterministic episodes of
the full task (evaluation steps are not training steps). ``T_adapt`` is the step count of the first
evaluation with success ≥ ``threshold`` (else the cap). A checkpoint follows every evaluation, so a
killed run loses at most one evaluation interval; a finished run is not re-run.
"""

from __future__ import annotations

import csv
import io
import json
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from surmount.agent import EventLog, PlanningAgent
from surmount.config import dump_yaml, from_dict, load_yaml, to_dict
from surmount.errors import ConfigError, ValidationError
from surmount.io import atomic_write_json, atomic_write_text

CSV_COLUMNS = (
    "steps",
    "success_rate",
    "operator_success_rate",
    "mean_reward",
    "mean_episode_length",
    "wall_s",
)


@dataclass(frozen=True)
class AdaptConfig:
    """One adaptation run. Defaults are the paper's protocol."""

    env: str = "PickPlaceCan"
    novelty: str = "Door"
    agent: str = "sac"
    seed: int = 0
    max_steps: int = 500_000
    eval_every: int = 20_000
    eval_episodes: int = 20
    threshold: float = 0.8
    """Convergence: evaluated success rate ≥ threshold."""
    stop_at_convergence: bool = True
    eval_seed: int = 100_000
    """Evaluation episode i uses seed eval_seed + i, the same at every evaluation."""
    agent_params: dict[str, Any] = field(default_factory=dict)
    """Overrides of the agent's hyper-parameters (its Config dataclass; see `surmount agents`)."""
    world: dict[str, Any] = field(default_factory=dict)
    """Simulator settings of the environment family."""
    prior_executors: tuple[str, ...] = ()
    """Saved executors (``executor/`` of earlier runs) already in the library (novelty sequences)."""
    transfer: bool = False
    """Warm start from the closest prior executor of the same operator (the paper's -T flag, §5.3):
    the one whose novelty pattern overlaps the current one most."""

    def __post_init__(self) -> None:
        for name in ("max_steps", "eval_every", "eval_episodes"):
            if getattr(self, name) <= 0:
                raise ValidationError(f"{name} must be > 0, got {getattr(self, name)}")
        if not 0.0 < self.threshold <= 1.0:
            raise ValidationError(f"threshold must be in (0, 1], got {self.threshold}")

    def agent_config(self):
        from surmount.experiments.agents import AGENTS

        cls = AGENTS.get(self.agent)
        return from_dict(cls.Config, self.agent_params, where="agent_params")

    def validate(self) -> None:
        """Check every name and nested key before anything is written."""
        from surmount.envs.families import family
        from surmount.novelties import parse_novelty_spec

        fam = family(self.env)
        from_dict(fam.config_cls, self.world, where="world")
        parse_novelty_spec(self.novelty)
        self.agent_config()
        for p in self.prior_executors:
            if not (Path(p) / "executor.json").exists():
                raise ValidationError(
                    f"prior executor {p}: no executor.json there (expected a finished run's executor/ folder)"
                )


@dataclass
class Evaluation:
    steps: int
    success_rate: float
    operator_success_rate: float
    mean_reward: float
    mean_episode_length: float
    wall_s: float

    def row(self) -> dict[str, Any]:
        return {k: getattr(self, k) for k in CSV_COLUMNS}


PROGRESS_EVERY_STEPS = 500
"""How often (training steps, a multiple of 50) a run rewrites its ``progress.json``."""


def run_dir_name(cfg: AdaptConfig) -> str:
    return f"{cfg.agent}__{cfg.novelty.replace('+', '-')}__seed{cfg.seed}"


def status(out: Path) -> str:
    """``finished``, ``partial`` (has a checkpoint or results) or ``new``."""
    if (out / "summary.json").exists():
        return "finished"
    if (out / "checkpoints" / "latest").exists() or (out / "config.yaml").exists():
        return "partial"
    return "new"


def run_adaptation(cfg: AdaptConfig, out: Path, progress: bool = True) -> dict[str, Any]:
    """Run (or resume, or skip when finished) one adaptation run into ``out``; returns the summary."""
    cfg.validate()
    out = Path(out)
    saved = out / "config.yaml"
    if saved.exists():
        # Through the dataclass, so that a field added since the run started takes its default.
        old = to_dict(from_dict(AdaptConfig, load_yaml(saved)))
        if old != to_dict(cfg):
            diff = next(k for k in sorted(set(old) | set(to_dict(cfg))) if old.get(k) != to_dict(cfg).get(k))
            raise ConfigError(
                f"{out} holds a run with a different config ({diff}: {old.get(diff)!r} there, {to_dict(cfg).get(diff)!r} now); use another --out"
            )
        if (out / "summary.json").exists():
            return json.loads((out / "summary.json").read_text())
    out.mkdir(parents=True, exist_ok=True)
    dump_yaml(cfg, saved)
    (out / "meta.json").exists() or atomic_write_json(out / "meta.json", run_metadata())
    return _Run(cfg, out, progress).execute()


class _Run:
    def __init__(self, cfg: AdaptConfig, out: Path, progress: bool):
        self.cfg, self.out, self.progress = cfg, out, progress
        self.events = EventLog(out / "events.jsonl", run=out.name)
        self.evaluations: list[Evaluation] = []
        self.wall_before = 0.0

    # ------------------------------------------------------------------ main loop

    def execute(self) -> dict[str, Any]:
        import torch

        torch.set_num_threads(1)
        from surmount.envs.families import family
        from surmount.experiments.agents import AGENTS, AdaptContext
        from surmount.novelties import apply_novelties
        from surmount.planning import make_planner

        cfg = self.cfg
        fam = family(cfg.env)
        self.fam = fam
        self.world = fam.make_world(from_dict(fam.config_cls, cfg.world, where="world"))
        apply_novelties(self.world, cfg.novelty, seed=cfg.seed)
        self.planner = make_planner()
        impasse = self._meet_novelty()
        if impasse is None:
            return self._no_impasse()
        op = impasse.operator
        context = AdaptContext(
            cfg.env,
            cfg.novelty,
            op,
            impasse.state_before,
            fam.initiation(impasse.state_before),
            cfg.seed,
            self.out,
            dict(cfg.world),
            self.world.task,
        )
        agent = AGENTS.get(cfg.agent)(cfg.agent_config(), context)
        agent.setup()
        if cfg.transfer:
            source = self._closest_prior(op.name)
            if source is not None:
                agent.warm_start(source)
                self.events.emit(
                    "warm_start", executor=source.name, novelty_pattern=sorted(source.novelty_pattern)
                )
        self._resume(agent)
        start = time.perf_counter()
        bar = self._bar(agent.steps)
        try:
            if not self.evaluations:
                self._evaluate(agent, start)
            while agent.steps < cfg.max_steps and not self._converged_stop():
                todo = min(cfg.eval_every - agent.steps % cfg.eval_every, cfg.max_steps - agent.steps)
                agent.learn(todo, self._step_callback(bar, start))
                self._evaluate(agent, start)
                self._checkpoint(agent, start)
                if bar is not None:
                    bar.set_postfix_str(self._postfix(agent.steps, start))
        finally:
            if bar is not None:
                bar.close()
            agent.close()
        return self._finish(agent, start)

    def _meet_novelty(self):
        """One episode of the pre-novelty agent under the novelty: where is the impasse?"""
        agent = PlanningAgent(
            self.world,
            self.library(),
            self.planner,
            events=self.events,
            novelty_patterns=frozenset(self.cfg.novelty.split("+")),
        )
        self.events.emit("meet_novelty", novelty=self.cfg.novelty)
        result = agent.run_episode(-1, seed=self.cfg.seed)
        # An impasse that the restricted re-plan got around needs no new executor (§5.3).
        return result.impasses[0] if result.impasses and not result.success else None

    def library(self):
        """The pre-novelty executors and any prior learned ones (loaded once)."""
        if not hasattr(self, "_prior"):
            self._prior = [load_executor(p, self.world.task) for p in self.cfg.prior_executors]
        library = self.fam.make_library()
        for x in self._prior:
            library.add(x)
        return library

    def _closest_prior(self, operator: str):
        """The prior executor of ``operator`` whose pattern overlaps the current novelty most."""
        self.library()
        current = frozenset(self.cfg.novelty.split("+"))
        same = [x for x in self._prior if x.operator == operator]
        if not same:
            return None
        return max(same, key=lambda x: (len(x.novelty_pattern & current), -len(x.novelty_pattern), -x.order))

    def _no_impasse(self) -> dict[str, Any]:
        ev = self._evaluate_executor(None, 0, time.perf_counter())
        self.evaluations.append(ev)
        self._write_results()
        self.events.emit("no_impasse", success_rate=ev.success_rate)
        self.events.close()
        return self._summary(None, 0, 0.0)

    # ------------------------------------------------------------------ evaluation

    def _evaluate(self, agent, start: float) -> None:
        ev = self._evaluate_executor(
            agent.executor(f"{agent.context.operator.name}/{agent.name}"), agent.steps, start
        )
        self.evaluations.append(ev)
        self._write_results()
        self.events.emit("evaluation", **ev.row())
        self._tensorboard(ev)

    def _evaluate_executor(self, executor, steps: int, start: float) -> Evaluation:
        cfg = self.cfg
        library = self.library()
        if executor is not None:
            library.add(executor)
        patterns = frozenset(cfg.novelty.split("+"))
        agent = PlanningAgent(
            self.world, library, self.planner, novelty_patterns=patterns, events=EventLog(None)
        )
        op_name = executor.operator if executor is not None else None
        successes, op_successes, returns, lengths = 0, 0, [], []
        for i in range(cfg.eval_episodes):
            r = agent.run_episode(i, seed=cfg.eval_seed + i)
            successes += r.success
            op_ok = r.operator_success(op_name) if op_name else r.success
            op_successes += bool(op_ok)
            returns.append(1000.0 * r.success - (r.steps - r.success))
            lengths.append(r.steps)
        n = cfg.eval_episodes
        return Evaluation(
            steps,
            round(successes / n, 4),
            round(op_successes / n, 4),
            round(sum(returns) / n, 2),
            round(sum(lengths) / n, 1),
            round(self.wall_before + time.perf_counter() - start, 1),
        )

    def _write_results(self) -> None:
        buf = io.StringIO()
        writer = csv.DictWriter(buf, fieldnames=CSV_COLUMNS, lineterminator="\n")
        writer.writeheader()
        for ev in self.evaluations:
            writer.writerow(ev.row())
        atomic_write_text(self.out / "results.csv", buf.getvalue())

    def _tensorboard(self, ev: Evaluation) -> None:
        try:
            from torch.utils.tensorboard import SummaryWriter
        except ImportError:  # pragma: no cover - tensorboard is a dependency
            return
        with SummaryWriter(str(self.out / "tensorboard" / "eval")) as w:
            for key in ("success_rate", "operator_success_rate", "mean_reward", "mean_episode_length"):
                w.add_scalar(f"eval/{key}", getattr(ev, key), ev.steps)

    def _converged_stop(self) -> bool:
        return self.cfg.stop_at_convergence and any(
            e.success_rate >= self.cfg.threshold for e in self.evaluations
        )

    # ------------------------------------------------------------------ checkpoints

    def _checkpoint(self, agent, start: float) -> None:
        ckpt = self.out / "checkpoints"
        tmp = ckpt / "tmp"
        shutil.rmtree(tmp, ignore_errors=True)
        agent.save(tmp)
        state = {
            "steps": agent.steps,
            "evaluations": [e.row() for e in self.evaluations],
            "wall_s": round(self.wall_before + time.perf_counter() - start, 2),
        }
        atomic_write_json(tmp / "harness.json", state)
        latest = ckpt / "latest"
        old = ckpt / "old"
        shutil.rmtree(old, ignore_errors=True)
        if latest.exists():
            latest.rename(old)
        tmp.rename(latest)
        shutil.rmtree(old, ignore_errors=True)
        self.events.emit("checkpoint", steps=agent.steps)

    def _resume(self, agent) -> None:
        ckpt = self.out / "checkpoints"
        latest = ckpt / "latest"
        if not latest.exists() and (ckpt / "old").exists():  # killed between the two renames
            (ckpt / "old").rename(latest)
        if not latest.exists():
            return
        agent.load(latest)
        state = json.loads((latest / "harness.json").read_text())
        self.evaluations = [Evaluation(**row) for row in state["evaluations"]]
        self.wall_before = state["wall_s"]
        self._write_results()  # drop evaluations newer than the checkpoint
        self.events.emit("resumed", steps=agent.steps)

    # ------------------------------------------------------------------ progress and summary

    def _bar(self, initial: int):
        if not self.progress:
            return None
        from tqdm import tqdm

        return tqdm(
            total=self.cfg.max_steps,
            initial=initial,
            unit="step",
            desc=f"{self.cfg.agent}/{self.cfg.novelty}/s{self.cfg.seed}",
            dynamic_ncols=True,
            smoothing=0.05,
        )

    def _postfix(self, steps: int, start: float) -> str:
        last = self.evaluations[-1].success_rate if self.evaluations else float("nan")
        return f"eval success={last:.2f}"

    def _step_callback(self, bar, start: float):
        t0 = time.perf_counter()
        count = [0]

        def cb(steps: int, metrics: dict) -> bool:
            count[0] += 1
            if count[0] % 50 == 0:
                sps = count[0] / max(time.perf_counter() - t0, 1e-9)
                last = self.evaluations[-1].success_rate if self.evaluations else None
                if bar is not None:
                    bar.update(steps - bar.n)
                    bar.set_postfix_str(
                        f"steps/s={sps:.0f} eval success={last if last is not None else float('nan'):.2f}"
                    )
                if count[0] % PROGRESS_EVERY_STEPS == 0:  # `surmount sweep` shows its runs' progress
                    progress = {"steps": steps, "max_steps": self.cfg.max_steps, "steps_per_s": round(sps, 1)}
                    atomic_write_json(self.out / "progress.json", {**progress, "last_success": last})
            return True

        return cb

    def _finish(self, agent, start: float) -> dict[str, Any]:
        wall = self.wall_before + time.perf_counter() - start
        summary = self._summary(agent, agent.steps, wall)
        self.events.emit(
            "finished", **{k: summary[k] for k in ("T_adapt", "success_post", "converged", "steps")}
        )
        self.events.close()
        if agent is not None:
            final = self.out / "executor"
            shutil.rmtree(final, ignore_errors=True)
            agent.save_executor(final)
        atomic_write_json(self.out / "summary.json", summary)
        return summary

    def _summary(self, agent, steps: int, wall: float) -> dict[str, Any]:
        cfg = self.cfg
        first = next((e for e in self.evaluations if e.success_rate >= cfg.threshold), None)
        post = first if first is not None else (self.evaluations[-1] if self.evaluations else None)
        return {
            "agent": cfg.agent,
            "novelty": cfg.novelty,
            "seed": cfg.seed,
            "T_adapt": first.steps if first is not None else cfg.max_steps,
            "success_post": post.success_rate if post is not None else 0.0,
            "converged": first is not None,
            "steps": steps,
            "max_steps": cfg.max_steps,
            "eval_every": cfg.eval_every,
            "eval_episodes": cfg.eval_episodes,
            "evaluations": len(self.evaluations),
            "wall_s": round(wall, 1),
            "train_steps_per_s": round(steps / wall, 2) if wall > 0 and steps else None,
            "operator": agent.context.operator.name if agent is not None else None,
        }


def load_executor(path: str | Path, task):
    """Load a saved executor with the agent class that trained it."""
    from surmount.experiments.agents import AGENTS

    p = Path(path)
    if not (p / "executor.json").exists():
        raise ValidationError(f"no saved executor at {p} (expected {p / 'executor.json'})")
    meta = json.loads((p / "executor.json").read_text())
    return AGENTS.get(meta["agent"]).load_executor(p, task)


def run_metadata() -> dict[str, Any]:
    """Git commit, package versions, host: recorded with every run (STYLE habit 6)."""
    import platform
    import subprocess
    from importlib import metadata

    def version(pkg: str) -> str | None:
        try:
            return metadata.version(pkg)
        except metadata.PackageNotFoundError:
            return None

    root = Path(__file__).resolve().parents[3]
    try:
        commit = (
            subprocess.run(
                ["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, timeout=5
            ).stdout.strip()
            or None
        )
        dirty = bool(
            subprocess.run(
                ["git", "status", "--porcelain", "--untracked-files=no"],
                cwd=root,
                capture_output=True,
                text=True,
                timeout=5,
            ).stdout.strip()
        )
    except (OSError, subprocess.SubprocessError):
        commit, dirty = None, None
    packages = (
        "surmount",
        "torch",
        "stable-baselines3",
        "gymnasium",
        "robosuite",
        "mujoco",
        "numpy",
        "pddl",
        "pyperplan",
        "ray",
    )
    return {
        "git_commit": commit,
        "git_dirty": dirty,
        "packages": {p: version(p) for p in packages},
        "python": platform.python_version(),
        "host": platform.node(),
        "platform": platform.platform(),
        "cpus": __import__("os").cpu_count(),
        "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }
