"""The novelties beyond the paper's five (issue 33): does each break the pre-novelty agent, and does
its scripted oracle (which knows the novelty) solve it?

    python benchmarks/bench_new_novelties.py [--only RotatedFrame ...] [--episodes 20]

Per novelty (seed 0 of its draws), the pre-novelty agent (the planner with the family's scripted
executors, as ``surmount run --novelty NAME`` runs it) and then the oracle run the same episodes:
Pick&Place seeds 0, 1, ... (those of ``surmount run --seed 0``), Driving seeds 2000, 2001, ... (those
of ``benchmarks/bench_driving.py novelties``). Each novelty writes
``results/new_novelties/<name>/summary.json`` (both success rates, impasses, failures) and
``meta.json`` (git commit, versions, host, the command).
"""

from __future__ import annotations

import argparse
import shlex
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "results/new_novelties"
NOVELTIES = {
    "RotatedFrame": "PickPlaceCan",
    "WeakController": "PickPlaceCan",
    "GripperInverted": "PickPlaceCan",
    "WeakBrakes": "Driving",
    "SteeringInverted": "Driving",
}
"""Each new novelty and its family."""
FIRST_SEED = {"PickPlaceCan": 0, "Driving": 2000}


def oracle_library(env: str, name: str):
    if env == "Driving":
        from surmount.envs.driving.executors import oracle_library as driving_oracle

        return driving_oracle(name)
    from surmount.envs.pickplace.oracles import oracle_library as pickplace_oracle

    return pickplace_oracle(name)


def run_episodes(world, library, env: str, seeds: list[int]) -> dict:
    """The agent on ``seeds``, one :class:`PlanningAgent` per episode on that episode's task (a
    driving episode draws its own start and goal); :class:`AgentConfig`'s defaults, as ``surmount
    run``'s."""
    from surmount.agent import AgentConfig, PlanningAgent
    from surmount.planning import make_planner

    planner = make_planner()
    results, start = [], time.perf_counter()
    for ep, seed in enumerate(seeds):
        world.reset(seed)
        agent = PlanningAgent(world, library, planner, AgentConfig(), task=world.task)
        results.append(agent.run_episode(ep, seed))
    wall = time.perf_counter() - start
    n = len(results)
    first = [r.impasses[0].operator.name for r in results if r.impasses]
    return {
        "episodes": n,
        "successes": sum(r.success for r in results),
        "success_rate": round(sum(r.success for r in results) / n, 4),
        "impasse_rate": round(len(first) / n, 4),
        "first_impasses": {op: first.count(op) for op in sorted(set(first))},
        "mean_steps": round(sum(r.steps for r in results) / n, 1),
        "wall_s": round(wall, 1),
        "failures": [
            {"seed": r.seed, "reason": r.reason, "impasses": [str(i.operator) for i in r.impasses]}
            for r in results
            if not r.success
        ],
    }


def measure(name: str, episodes: int) -> dict:
    from surmount.envs.family import family
    from surmount.novelties import apply_novelties, revert_novelties

    env = NOVELTIES[name]
    fam = family(env)
    world = fam.world()
    seeds = list(range(FIRST_SEED[env], FIRST_SEED[env] + episodes))
    applied = apply_novelties(world, name, seed=0)
    try:
        pre = run_episodes(world, fam.make_library(), env, seeds)
        print(f"{name}: pre-novelty agent {pre['success_rate']:.2f} {pre['first_impasses']}", flush=True)
        oracle = run_episodes(world, oracle_library(env, name), env, seeds)
        print(f"{name}: oracle {oracle['success_rate']:.2f} {oracle['first_impasses']}", flush=True)
    finally:
        revert_novelties(world, applied)
        world.close()
    return {
        "novelty": name,
        "env": env,
        "novelty_seed": 0,
        "episode_seeds": [seeds[0], seeds[-1]],
        "pre_novelty": pre,
        "oracle": oracle,
    }


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--only", nargs="+", choices=list(NOVELTIES), default=list(NOVELTIES))
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--out", type=Path, default=OUT)
    args = p.parse_args(argv)
    from surmount.experiments.rundir import run_metadata
    from surmount.io import atomic_write_json

    command = shlex.join(["python", "benchmarks/bench_new_novelties.py", *sys.argv[1:]])
    for name in args.only:
        meta = {**run_metadata(), "command": command}
        summary = measure(name, args.episodes)
        out = args.out / name
        out.mkdir(parents=True, exist_ok=True)
        atomic_write_json(out / "summary.json", {**summary, "command": command})
        atomic_write_json(out / "meta.json", meta)


if __name__ == "__main__":
    main()
