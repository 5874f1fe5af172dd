"""How often each HyGOAL reward rewards a hindsight-relabelled transition: ``mask`` (Surmount's,
Q5 of §12) against ``index0`` (the original's, §11 quirk 2: only predicate 0, ``at(can,drop)``).

On the move operator's MDP under a novelty, random-policy episodes are collected once; every step
is relabelled as SB3's ``HerReplayBuffer`` does with the "future" strategy (4 goals, each an
achieved goal of a later step of the same episode) and both rewards are computed on the same
relabelled transitions. What this measures is the learning signal each reward gives HER on the
same data, not learning itself (that is `sweeps/hygoal_index0.yaml`). Usage:
    python benchmarks/bench_goal_modes.py --novelty Door --episodes 8
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def collect(novelty: str, episodes: int, steps: int, seed: int) -> list[np.ndarray]:
    from surmount.envs.operator_mdp import make_env

    env = make_env(
        "PickPlaceCan",
        "move",
        goals="symbolic",
        novelty=novelty,
        novelty_seed=seed,
        max_episode_steps=steps,
        terminate_on_success=False,
    )
    rng = np.random.default_rng(seed)
    out = []
    for ep in range(episodes):
        obs, _ = env.reset(seed=seed + ep)
        achieved = []
        for _ in range(steps):
            obs, _, term, trunc, _ = env.step(rng.uniform(-1, 1, env.action_space.shape).astype(np.float32))
            achieved.append(obs["achieved_goal"])
            if term or trunc:
                break
        out.append(np.array(achieved))
    desired = obs["desired_goal"]
    env.close()
    return out, desired


def measure(novelty: str, episodes: int, steps: int, seed: int, k: int = 4) -> dict:
    from surmount.envs.pickplace.detector import goal_encoding

    trajectories, desired = collect(novelty, episodes, steps, seed)
    modes = {m: goal_encoding(m, 1000.0, -1.0) for m in ("mask", "index0")}
    rng = np.random.default_rng(seed)
    achieved, relabelled = [], []
    for traj in trajectories:
        t = np.repeat(np.arange(len(traj)), k)
        future = rng.integers(t, len(traj))  # "future": a later achieved goal of the same episode
        achieved.append(traj[t])
        relabelled.append(traj[future])
    a, g = np.concatenate(achieved), np.concatenate(relabelled)
    real = np.concatenate(trajectories)
    ok = {m: enc.is_success(a, g) for m, enc in modes.items()}
    return {
        "novelty": novelty,
        "episodes": episodes,
        "transitions": int(len(real)),
        "relabelled": int(len(a)),
        "relabelled_rewarded": {m: round(float(v.mean()), 3) for m, v in ok.items()},
        "rewarded_by_index0_not_mask": round(float((ok["index0"] & ~ok["mask"]).mean()), 3),
        "real_goal_rewarded": {
            m: round(float(enc.is_success(real, np.broadcast_to(desired, real.shape)).mean()), 3)
            for m, enc in modes.items()
        },
        "goal": modes["mask"].describe(desired),
    }


def main() -> None:
    import torch

    torch.set_num_threads(1)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--novelty", default="Door")
    ap.add_argument("--episodes", type=int, default=8)
    ap.add_argument("--steps", type=int, default=250, help="steps per episode")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    r = measure(args.novelty, args.episodes, args.steps, args.seed)
    print(json.dumps(r, indent=1))
    out = ROOT / "benchmarks" / "results" / f"goal_modes_{args.novelty}.json"
    out.write_text(json.dumps(r, indent=1) + "\n")
    print(f"written to {out.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
