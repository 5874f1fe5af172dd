"""The agent's env steps/s (detector + monitor + planner + executors) against bare robosuite.

In one process, alternating rounds: the agent runs scripted episodes (its actions are recorded),
then two bare robosuite environments replay the same actions with nothing on top: the stock
PickPlaceCan (same robot and controller, hard_reset=False) and Surmount's scene (the same task with
the novelty props in the model) stepped through robosuite directly. The second isolates the cost of
the detector, monitor, planner and executors. Usage:
    python benchmarks/bench_agent_rate.py [--rounds 3 --episodes 8]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--episodes", type=int, default=8)
    ap.add_argument("--out", default=str(ROOT / "benchmarks/results/agent_rate.json"))
    args = ap.parse_args()
    import robosuite as suite

    from surmount.agent import PlanningAgent
    from surmount.envs.pickplace.executors import scripted_library
    from surmount.envs.pickplace.world import PickPlaceConfig, PickPlaceWorld, _robosuite_kwargs
    from surmount.planning import make_planner

    world = PickPlaceWorld(seed=0)
    recorded: list[np.ndarray] = []
    step = world.step

    def recording_step(action):
        recorded.append(np.asarray(action, dtype=np.float64))
        step(action)

    world.step = recording_step  # type: ignore[method-assign]
    agent = PlanningAgent(world, scripted_library(), make_planner())
    kw = _robosuite_kwargs(PickPlaceConfig(), seed=0)
    bare = suite.make("PickPlaceCan", **kw)
    from surmount.envs.pickplace.scene import SurmountPickPlace

    scene = SurmountPickPlace(**kw)
    agent_rates, bare_rates, scene_rates, successes = [], [], [], 0
    for r in range(args.rounds):
        recorded.clear()
        t = time.perf_counter()
        n_steps = 0
        for ep in range(args.episodes):
            res = agent.run_episode(ep, seed=1000 * r + ep)
            n_steps += res.steps
            successes += res.success
        agent_rates.append(n_steps / (time.perf_counter() - t))
        for env, rates in ((bare, bare_rates), (scene, scene_rates)):
            env.reset()
            t = time.perf_counter()
            for i, a in enumerate(recorded):
                env.step(a)
                if (i + 1) % 200 == 0:
                    env.reset()
            rates.append(len(recorded) / (time.perf_counter() - t))
        print(
            f"round {r}: agent {agent_rates[-1]:.1f} steps/s, stock robosuite {bare_rates[-1]:.1f}, Surmount scene raw {scene_rates[-1]:.1f}"
        )
    result = {
        "agent_steps_per_s": round(statistics.median(agent_rates), 1),
        "bare_steps_per_s": round(statistics.median(bare_rates), 1),
        "scene_steps_per_s": round(statistics.median(scene_rates), 1),
        "ratio": round(statistics.median(a / b for a, b in zip(agent_rates, bare_rates, strict=True)), 3),
        "ratio_same_scene": round(
            statistics.median(a / b for a, b in zip(agent_rates, scene_rates, strict=True)), 3
        ),
        "rounds": args.rounds,
        "episodes_per_round": args.episodes,
        "agent_success": successes / (args.rounds * args.episodes),
    }
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
