"""Where a Driving agent fails: every executor's outcome on the evaluation tasks, per operator.

    python benchmarks/diag_driving_outcomes.py run RUN_DIR [--episodes 20] [--no-executor]
    python benchmarks/diag_driving_outcomes.py oracle-parts --novelty TireRain [--episodes 20]
    python benchmarks/diag_driving_outcomes.py offsets --novelty TireRain [--episodes 20]
    python benchmarks/diag_driving_outcomes.py setpoints --novelty TireRain [--episodes 20]

``run``: the run's evaluation (its config, its eval seeds, with the fallback as configured) with
its learned executor (``RUN_DIR/executor``: a run directory under ``runs/``, since ``results/``
keeps no executors) or, with ``--no-executor``, the pre-novelty agent; prints the task success
and, per (executor, operator name, status), how many executions ended so; for a control that sets
the controller's parameters, also the mean of each setting it gave, per operator, over all its
steps and over the steps where the controller acted around an obstacle its sensor saw (where
``pass_offset`` applies).

``oracle-parts``: the scripted agent under the novelty with the oracle's settings on some
operators only (pre-novelty; the oracle's goforward only; a slower approach only; the oracle's
turns only; the whole oracle): which part of the oracle breaks the novelty.

``offsets``: the pre-novelty turn controller with a fixed throttle correction ``r`` and
Gaussian exploration noise (σ before tanh) added as the residual adds its action (×2, its
scale): how large a correction the turns need, and whether the learner's exploration lets the
turns it would learn from succeed.

``setpoints``: the same in the space of the controller's parameters, as
``ResidualConfig.correction = "parameters"`` explores it: the turn controller's five numeric
settings are set every step to the default plus ``r`` (on ``turn_mps`` only) and white noise (σ
before tanh, on all five), each in units of its range; r = −0.4 is a turn speed of 4 m/s.

Two diagnostics of exploration noises that are deleted (``offsets --noise pink`` and
``explore``; ``docs/notes/2026-12-24-deleted-switches.md``) run on commit 90df918.
"""

from __future__ import annotations

import argparse
import collections
import functools
import json
import sys
import tempfile
from dataclasses import replace
from pathlib import Path


def _run(run: Path, episodes: int, with_executor: bool) -> None:
    from surmount.agent import EventLog, PlanningAgent
    from surmount.config import from_dict, load_yaml
    from surmount.experiments.evaluator import Evaluator
    from surmount.experiments.harness import AdaptConfig
    from surmount.experiments.library import load_executor

    cfg = from_dict(AdaptConfig, load_yaml(run / "config.yaml"))
    settings = _record_retunes()
    ev = Evaluator(cfg.evaluation_spec())
    extra = [load_executor(run / "executor", ev.world.task, None)] if with_executor else []
    log = Path(tempfile.mkdtemp()) / "events.jsonl"
    agent = PlanningAgent(
        ev.world,
        ev.library(*extra),
        ev.planner,
        novelty_patterns=ev.spec.novelty_patterns,
        events=EventLog(log),
    )
    ok = sum(agent.run_episode(i, seed=ev.spec.eval_seed + i).success for i in range(episodes))
    agent.events.close()
    ev.close()
    counts: collections.Counter = collections.Counter()
    for line in log.read_text().splitlines():
        e = json.loads(line)
        if e["event"] == "executor":
            counts[(e["executor"], e["operator"].split()[0].strip("("), e["status"])] += 1
    print(f"task success {ok}/{episodes} ({'learned executor' if with_executor else 'pre-novelty agent'})")
    for (executor, operator, status), n in sorted(counts.items()):
        print(f"  {n:3d}  {executor:32s} on {operator:10s} {status}")
    for operator, rows in sorted(settings.items()):  # a control with correction=parameters
        passing = [r for r in rows if r.get("passing")]
        for what, some in (("", rows), (" while passing an obstacle", passing)):
            if some:
                keys = [k for k in some[0] if k != "passing"]
                mean = {k: round(sum(r[k] for r in some) / len(some), 2) for k in keys}
                print(f"  settings the control set on {operator}{what} (mean over {len(some)} steps): {mean}")


def _record_retunes() -> dict[str, list[dict[str, float]]]:
    """Record, per operator name, every parameter set a learned control gives the scripted
    controller (``PathPolicy.retune``, ``correction = "parameters"``) from now on in this process,
    each with ``passing`` (1.0 when the controller then acted around an obstacle its sensor saw:
    where ``pass_offset`` applies)."""
    from surmount.envs.driving.executors import PathPolicy

    settings: dict[str, list[dict[str, float]]] = collections.defaultdict(list)
    reset, retune, act, passing = PathPolicy.reset, PathPolicy.retune, PathPolicy.act, PathPolicy._passing

    def recording_reset(self, world, operator):
        self.operator_name, self.retuned, self.was_passing = operator.name, None, False
        return reset(self, world, operator)

    def recording_retune(self, params):
        self.retuned = dict(params)
        settings[getattr(self, "operator_name", "?")].append(self.retuned)
        return retune(self, params)

    def recording_act(self, world):
        self.was_passing = False
        out = act(self, world)
        if getattr(self, "retuned", None) is not None:
            self.retuned["passing"] = float(self.was_passing)
            self.retuned = None
        return out

    def recording_passing(self, world, s_now):
        self.was_passing = passing(self, world, s_now)
        return self.was_passing

    PathPolicy.reset, PathPolicy.retune = recording_reset, recording_retune
    PathPolicy.act, PathPolicy._passing = recording_act, recording_passing
    return settings


def _oracle_parts(novelty: str, episodes: int) -> None:
    from surmount.agent import EventLog, PlanningAgent
    from surmount.envs.driving.executors import PRE_NOVELTY, PathPolicy, oracle_settings
    from surmount.envs.family import family
    from surmount.executors.base import Executor, ExecutorLibrary
    from surmount.novelties import apply_novelties
    from surmount.planning import make_planner

    fam = family("Driving")
    world = fam.world()
    apply_novelties(world, novelty, seed=0)
    oracle = oracle_settings(novelty)

    def library(go, turn) -> ExecutorLibrary:
        return ExecutorLibrary(
            [
                Executor("goforward/part", "goforward", PathPolicy(go), max_steps=600),
                Executor("turnleft/part", "turnleft", PathPolicy(turn), max_steps=150),
                Executor("turnright/part", "turnright", PathPolicy(turn), max_steps=150),
            ]
        )

    slow = replace(PRE_NOVELTY, approach_mps=oracle.approach_mps, approach_m=oracle.approach_m)
    parts = [
        ("pre-novelty", PRE_NOVELTY, PRE_NOVELTY),
        ("oracle goforward only", oracle, PRE_NOVELTY),
        ("slower approach only", slow, PRE_NOVELTY),
        ("oracle turns only", PRE_NOVELTY, oracle),
        ("oracle", oracle, oracle),
    ]
    for name, go, turn in parts:
        agent = PlanningAgent(world, library(go, turn), make_planner(), events=EventLog(None))
        ok = sum(agent.run_episode(i, seed=100_000 + i).success for i in range(episodes))
        print(f"{name:24s} {ok}/{episodes}", flush=True)
    world.close()


OFFSETS = ((0.0, 0.0), (0.0, 0.22), (-0.2, 0.0), (-0.35, 0.0), (-0.35, 0.1), (-0.35, 0.22))
"""(throttle correction r, exploration σ before tanh); 0.22 is the residual's initial σ."""


SETPOINT_OFFSETS = ((0.0, 0.0), (0.0, 0.22), (0.0, 0.10), (-0.4, 0.0), (-0.4, 0.10), (-0.4, 0.22))
"""(correction r of ``turn_mps`` in units of its range, exploration σ before tanh on every
continuous parameter); r = −0.4 takes the turn speed from 8 to 4 m/s, the oracle's."""


def _tasks(world, library, episodes: int) -> tuple[int, list[dict]]:
    """The planning agent with ``library`` on the evaluation tasks (seeds 100 000 + i): (tasks
    that succeeded, the events of its log)."""
    from surmount.agent import EventLog, PlanningAgent
    from surmount.planning import make_planner

    log = Path(tempfile.mkdtemp()) / "events.jsonl"
    agent = PlanningAgent(world, library, make_planner(), events=EventLog(log))
    ok = sum(agent.run_episode(i, seed=100_000 + i).success for i in range(episodes))
    agent.events.close()
    return ok, [json.loads(line) for line in log.read_text().splitlines()]


def _corrected_turns(world, make_turn, episodes: int) -> tuple[int, dict[str, int]]:
    """The agent on ``episodes`` tasks with the pre-novelty goforward and ``make_turn()`` as the
    policy of both turns: (tasks that succeeded, the turn executors' outcomes)."""
    from surmount.envs.driving.executors import PRE_NOVELTY, PathPolicy
    from surmount.executors.base import Executor, ExecutorLibrary

    library = ExecutorLibrary(
        [
            Executor("goforward/s", "goforward", PathPolicy(PRE_NOVELTY), max_steps=600),
            Executor("turnleft/c", "turnleft", make_turn(), max_steps=150),
            Executor("turnright/c", "turnright", make_turn(), max_steps=150),
        ]
    )
    ok, events = _tasks(world, library, episodes)
    turns: collections.Counter = collections.Counter()
    for e in events:
        if e["event"] == "executor" and e["executor"].startswith("turn"):
            turns[e["status"]] += 1
    return ok, dict(sorted(turns.items()))


def _setpoints(novelty: str, episodes: int) -> None:
    import numpy as np

    from surmount.envs.driving.executors import DRIVE_PARAMETERS, PRE_NOVELTY, PathPolicy
    from surmount.envs.family import family
    from surmount.novelties import apply_novelties

    numeric = [p for p in DRIVE_PARAMETERS if not p.choices and p.active_if is None]

    class Corrected(PathPolicy):
        def __init__(self, r: float, sigma: float, rng):
            super().__init__(PRE_NOVELTY)
            self.r, self.sigma, self.rng = r, sigma, rng

        def act(self, world):
            u = (
                np.tanh(self.rng.normal(0.0, self.sigma, len(numeric)))
                if self.sigma
                else np.zeros(len(numeric))
            )
            u = np.clip(u + np.array([self.r if p.name == "turn_mps" else 0.0 for p in numeric]), -1, 1)
            self.settings = replace(
                PRE_NOVELTY,
                **{
                    p.name: float(np.clip(p.default + x * (p.high - p.low), p.low, p.high))
                    for p, x in zip(numeric, u, strict=False)
                },
            )
            return super().act(world)

    world = family("Driving").world()
    apply_novelties(world, novelty, seed=0)
    rng = np.random.default_rng(0)
    for r, sigma in SETPOINT_OFFSETS:
        ok, turns = _corrected_turns(world, functools.partial(Corrected, r, sigma, rng), episodes)
        print(
            f"turn_mps r={r:+.2f} sigma={sigma:.2f}: tasks {ok}/{episodes}, turns {turns}",
            flush=True,
        )
    world.close()


def _offsets(novelty: str, episodes: int) -> None:
    import numpy as np

    from surmount.envs.driving.executors import PRE_NOVELTY, PathPolicy
    from surmount.envs.family import family
    from surmount.novelties import apply_novelties

    class Corrected(PathPolicy):
        def __init__(self, r: float, sigma: float, rng):
            super().__init__(PRE_NOVELTY)
            self.r, self.sigma, self.rng = r, sigma, rng

        def draw(self):
            return self.rng.normal(0.0, self.sigma, 2)

        def act(self, world):
            a = super().act(world)
            if a is None:
                return None
            noise = np.tanh(self.draw()) if self.sigma else np.zeros(2)
            return np.clip(a + 2.0 * (noise + np.array([0.0, self.r])), -1.0, 1.0)

    world = family("Driving").world()
    apply_novelties(world, novelty, seed=0)
    rng = np.random.default_rng(0)
    for r, sigma in OFFSETS:
        ok, turns = _corrected_turns(world, functools.partial(Corrected, r, sigma, rng), episodes)
        print(
            f"r={r:+.2f} sigma={sigma:.2f} (white): tasks {ok}/{episodes}, turns {turns}",
            flush=True,
        )
    world.close()


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="what", required=True)
    r = sub.add_parser("run")
    r.add_argument("run_dir", type=Path)
    r.add_argument("--episodes", type=int, default=20)
    r.add_argument("--no-executor", action="store_true")
    o = sub.add_parser("oracle-parts")
    o.add_argument("--novelty", default="TireRain")
    o.add_argument("--episodes", type=int, default=20)
    f = sub.add_parser("offsets")
    f.add_argument("--novelty", default="TireRain")
    f.add_argument("--episodes", type=int, default=20)
    sp = sub.add_parser("setpoints")
    sp.add_argument("--novelty", default="TireRain")
    sp.add_argument("--episodes", type=int, default=20)
    args = p.parse_args(argv)
    if args.what == "run":
        if not (args.run_dir / "config.yaml").exists():
            print(f"error: {args.run_dir} has no config.yaml (expected a run directory)", file=sys.stderr)
            return 2
        if not args.no_executor and not (args.run_dir / "executor").exists():
            print(
                f"error: {args.run_dir} has no executor/ (results/ keeps none; use --no-executor)",
                file=sys.stderr,
            )
            return 2
        _run(args.run_dir, args.episodes, not args.no_executor)
    elif args.what == "setpoints":
        _setpoints(args.novelty, args.episodes)
    elif args.what == "offsets":
        _offsets(args.novelty, args.episodes)
    else:
        _oracle_parts(args.novelty, args.episodes)
    return 0


if __name__ == "__main__":
    sys.exit(main())
