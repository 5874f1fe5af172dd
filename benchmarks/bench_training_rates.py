"""Training steps/s of each adaptation agent, and the framework's SAC against bare SB3 SAC.

All in one process, on the move operator's MDP under the given novelty, after `learning_starts`
(so that every step pays one gradient update). "bare" is `stable_baselines3.SAC(...).learn(n)` on
the same environment class with the same hyper-parameters; "framework" is the harness's agent
(slices, callbacks, the goal set). Usage:
    python benchmarks/bench_training_rates.py --steps 1500 [--agents sac,rapid,hygoal,her]
    python benchmarks/bench_training_rates.py --agents sac,sac_augmented,icm,prm,prm_icm \
        --out benchmarks/results/training_rates_prm_icm.json
(its ``sac_crossq`` row was measured on a CrossQ switch that is deleted; commit 90df918 reruns it)
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PARAMS = {"net_arch": [256, 256], "learning_starts": 600, "buffer_size": 50_000, "max_episode_steps": 500}


def context(novelty: str, seed: int, out: Path):
    from surmount.envs import family
    from surmount.experiments.evaluator import WorldSpec
    from surmount.learning.agents import AdaptContext

    fam = family("PickPlaceCan")
    spec = WorldSpec("PickPlaceCan", {}, novelty, seed)
    task = fam.world().task
    op = task.ground_operator("move", "pick", "drop", "gripper")
    return AdaptContext(
        family=fam,
        operator=op,
        failure_state=task.init,
        initiation=fam.initiation(task.init),
        seed=seed,
        out=out,
        make_world=spec.build,
        task=task,
        novelty_label=novelty,
    )


def rate_of(fn, steps: int) -> float:
    t = time.perf_counter()
    fn(steps)
    return steps / (time.perf_counter() - t)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=1500)
    ap.add_argument("--agents", default="sac,rapid,sac_augmented,her,hygoal,hygoal_nogrow")
    ap.add_argument("--novelty", default="Door")
    ap.add_argument("--out", default=str(ROOT / "benchmarks/results/training_rates.json"))
    args = ap.parse_args()
    import tempfile

    import torch
    from stable_baselines3 import SAC

    from surmount.config import from_dict
    from surmount.learning.agents import AGENTS

    torch.set_num_threads(1)
    results = {}
    tmp = Path(tempfile.mkdtemp())
    for name in args.agents.split(","):
        # hygoal_nogrow: HyGOAL with the goal set frozen (no planner calls), to isolate their cost
        base, variant = (name.rsplit("_", 1) + [""])[:2] if name.endswith("_nogrow") else (name, "")
        cls = AGENTS.get(base)
        extra = {"nogrow": {"grow_goals": False}}.get(variant, {})
        params = {**PARAMS, **extra}
        agent = cls(from_dict(cls.Config, params), context(args.novelty, 0, tmp / name))
        agent.setup()
        agent.learn(PARAMS["learning_starts"])  # fill the buffer; updates start here
        rate = rate_of(agent.learn, args.steps)
        entry = {"framework_steps_per_s": round(rate, 1)}
        if hasattr(agent, "goal_set"):
            entry["planner_calls"] = agent.goal_set.planner_calls
            entry["planner_s"] = round(agent.goal_set.planner_s, 3)
            entry["goals"] = len(agent.goal_set.goals)
        if name == "sac":
            # bare SB3 SAC on the same environment and hyper-parameters
            env = agent.make_env()
            bare = SAC("MlpPolicy", env, seed=0, device="cpu", **agent.model_kwargs())
            bare.learn(PARAMS["learning_starts"])
            t = time.perf_counter()
            bare.learn(args.steps, reset_num_timesteps=False)
            entry["bare_sb3_steps_per_s"] = round(args.steps / (time.perf_counter() - t), 1)
            entry["ratio"] = round(entry["framework_steps_per_s"] / entry["bare_sb3_steps_per_s"], 3)
            env.close()
        agent.close()
        results[name] = entry
        print(name, json.dumps(entry), flush=True)
    if "hygoal" in results and "sac" in results:
        results["hygoal_vs_sac"] = round(
            results["hygoal"]["framework_steps_per_s"] / results["sac"]["framework_steps_per_s"], 3
        )
    for name in ("icm", "prm", "prm_icm"):
        if name in results and "sac_augmented" in results:
            results[f"{name}_vs_sac_augmented"] = round(
                results[name]["framework_steps_per_s"] / results["sac_augmented"]["framework_steps_per_s"], 3
            )
    if "hygoal" in results and "hygoal_nogrow" in results:
        results["hygoal_planner_overhead"] = round(
            1
            - results["hygoal"]["framework_steps_per_s"] / results["hygoal_nogrow"]["framework_steps_per_s"],
            3,
        )
    results["settings"] = {"steps": args.steps, "novelty": args.novelty, **PARAMS}
    Path(args.out).write_text(json.dumps(results, indent=2) + "\n")
    print(json.dumps(results))


if __name__ == "__main__":
    main()
