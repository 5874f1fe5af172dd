"""Trials the skill-parameter search needs to find a move that meets β (issue 11, stage 2).

The search loop of the ``unified`` agent without its other stages: for each seed, one episode a
trial (the scripted pick, then the parametrised move), until β of *move* holds or ``--cap``.

    python benchmarks/bench_skill_search.py --novelty Hole --seeds 0,1,2 --startup uniform --startup-trials 5
    python benchmarks/bench_skill_search.py --novelty Hole --seeds 0,1,2 --startup sparse --startup-trials 60
"""

from __future__ import annotations

import argparse
import time


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--novelty", default="Hole")
    p.add_argument("--seeds", default="0,1,2")
    p.add_argument("--cap", type=int, default=60)
    p.add_argument("--startup", default="sparse", choices=("sparse", "uniform"))
    p.add_argument("--startup-trials", type=int, default=20)
    p.add_argument(
        "--explore-every", type=int, default=0, help="after the start-up, every K-th trial near-nominal"
    )
    args = p.parse_args(argv)

    from surmount.agent import PlanningAgent
    from surmount.envs.family import ParametrisedExecutor
    from surmount.envs.pickplace.executors import MOVE_PARAMETERS, parametrised_move, scripted_library
    from surmount.envs.pickplace.world import PickPlaceWorld
    from surmount.learning.skill_search import SkillSearch, fitness
    from surmount.novelties import apply_novelties
    from surmount.planning import make_planner

    world = PickPlaceWorld(seed=0)
    apply_novelties(world, args.novelty, seed=0)
    agent = PlanningAgent(world, scripted_library(), make_planner())
    spec = ParametrisedExecutor("move", MOVE_PARAMETERS, parametrised_move)
    for seed in (int(s) for s in args.seeds.split(",")):
        t0, steps, found = time.perf_counter(), 0, None
        search = SkillSearch(
            spec, seed, args.startup_trials, startup=args.startup, explore_every=args.explore_every
        )
        for trial in range(args.cap):
            world.reset(seed * 100_003 + trial)
            op, _ = agent.reach("move", trial)
            params = search.ask()
            beta = world.expected_effects(op)
            r = parametrised_move("m", params).execute(world, op, beta)
            steps += world.steps
            search.tell(params, fitness(world, beta, r.succeeded))
            if r.succeeded:
                found = trial + 1
                break
        print(
            f"{args.novelty} seed={seed} startup={args.startup}/{args.startup_trials} explore_every={args.explore_every} "
            f"trials={found or f'>{args.cap}'} steps={steps} wall={time.perf_counter() - t0:.0f}s",
            flush=True,
        )


if __name__ == "__main__":
    main()
