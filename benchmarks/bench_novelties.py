"""Per novelty: the pre-novelty agent's success and move-impasse rates, and the oracle's success.

Usage: python benchmarks/bench_novelties.py --novelty Hole [--episodes 50 --seed 0]
Writes benchmarks/results/novelty_<name>.json; `--table` prints the Markdown table of all results.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
RESULTS = ROOT / "benchmarks/results"


def run(novelty: str, episodes: int, seed: int) -> dict:
    from benchmarks.oracles import run_oracle_episode
    from surmount.agent import PlanningAgent
    from surmount.envs.pickplace.executors import scripted_library
    from surmount.envs.pickplace.world import PickPlaceWorld
    from surmount.novelties import apply_novelties
    from surmount.planning import make_planner

    world = PickPlaceWorld(seed=seed)
    novelties = apply_novelties(world, novelty, seed=seed) if novelty != "none" else []
    agent = PlanningAgent(world, scripted_library(), make_planner())
    t = time.perf_counter()
    results = [agent.run_episode(ep, seed=seed + ep) for ep in range(episodes)]
    agent_s = time.perf_counter() - t
    t = time.perf_counter()
    oracle = [
        run_oracle_episode(world, [n.name for n in novelties], seed=seed + ep) for ep in range(episodes)
    ]
    oracle_s = time.perf_counter() - t
    return {
        "novelty": novelty,
        "episodes": episodes,
        "seed": seed,
        "agent_success_rate": sum(r.success for r in results) / episodes,
        "move_impasse_rate": sum(any(i.operator.name == "move" for i in r.impasses) for r in results)
        / episodes,
        "oracle_success_rate": sum(oracle) / episodes,
        "agent_wall_s": round(agent_s, 1),
        "oracle_wall_s": round(oracle_s, 1),
    }


def table() -> str:
    rows = [json.loads(p.read_text()) for p in sorted(RESULTS.glob("novelty_*.json"))]
    order = ["none", "Hole", "Elevated", "Obstacle", "Door", "Lightoff"]
    rows.sort(key=lambda r: order.index(r["novelty"]) if r["novelty"] in order else 99)
    out = [
        "| novelty | episodes | pre-novelty agent success | impasse on move | oracle success |",
        "|---|---|---|---|---|",
    ]
    for r in rows:
        out.append(
            f"| {r['novelty']} | {r['episodes']} | {r['agent_success_rate']:.2f} | {r['move_impasse_rate']:.2f} | {r['oracle_success_rate']:.2f} |"
        )
    return "\n".join(out)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--novelty", default=None)
    ap.add_argument("--episodes", type=int, default=50)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--table", action="store_true")
    args = ap.parse_args()
    if args.table:
        print(table())
        return
    import torch

    torch.set_num_threads(1)
    res = run(args.novelty, args.episodes, args.seed)
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / f"novelty_{args.novelty}.json").write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res))


if __name__ == "__main__":
    main()
