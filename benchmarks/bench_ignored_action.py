"""SB3 SAC on a 2-D reaching task, with and without a third action component the dynamics ignore.

The question behind it: Pick&Place's learned *move* outputs a 4-D action whose gripper component
the environment overwrites (the original's ReachWrapper, prior-work-notes §2.1). Does an action
component the policy cannot influence hurt SAC? The task: a point starts near (0.35, 0.5) and must
reach (0.65, 0.5) within 0.1 in 15 steps of at most 0.1 (x motor reversed, as PointRooms' Mirror),
sparse reward 0 on success, -1 per step, episode ends on success.

    python benchmarks/bench_ignored_action.py --seeds 0 1 2 --steps 4000

Prints, per seed and action size, the success rate of the last 30 training episodes every 500
steps, and writes benchmarks/results/ignored_action.json.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
from gymnasium import spaces

ROOT = Path(__file__).resolve().parents[1]


class Reach(gym.Env):
    def __init__(self, action_dim: int):
        self.action_space = spaces.Box(-1, 1, (action_dim,), np.float32)
        self.observation_space = spaces.Box(-np.inf, np.inf, (4,), np.float32)

    def reset(self, seed=None, options=None):
        super().reset(seed=seed)
        self.p = np.array([0.35, 0.5]) + self.np_random.uniform(-0.03, 0.03, 2)
        self.t = 0
        return self._obs(), {}

    def _obs(self):
        return np.array([*self.p, *(np.array([0.65, 0.5]) - self.p)], np.float32)

    def step(self, action):
        a = np.clip(action, -1, 1)
        v = a[:2] * 0.1
        v[0] = -v[0]
        self.p = np.clip(self.p + v, 0, 1)
        self.t += 1
        ok = bool(np.linalg.norm(self.p - [0.65, 0.5]) < 0.1)
        return self._obs(), 0.0 if ok else -1.0, ok, (not ok) and self.t >= 15, {"is_success": ok}


def run(action_dim: int, seed: int, steps: int) -> list[tuple[int, float]]:
    import torch
    from stable_baselines3 import SAC
    from stable_baselines3.common.callbacks import BaseCallback

    torch.set_num_threads(1)
    model = SAC(
        "MlpPolicy",
        Reach(action_dim),
        learning_starts=100,
        batch_size=64,
        buffer_size=20_000,
        policy_kwargs={"net_arch": [64, 64]},
        seed=seed,
        device="cpu",
    )
    successes: list[bool] = []
    curve: list[tuple[int, float]] = []

    class Log(BaseCallback):
        def _on_step(self) -> bool:
            if self.locals["dones"][0]:
                successes.append(bool(self.locals["infos"][0]["is_success"]))
            if self.num_timesteps % 500 == 0:
                curve.append((self.num_timesteps, round(float(np.mean(successes[-30:] or [0])), 3)))
            return True

    model.learn(steps, callback=Log())
    return curve


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--steps", type=int, default=4000)
    ap.add_argument("--out", default=str(ROOT / "benchmarks/results/ignored_action.json"))
    args = ap.parse_args()
    results = {}
    for dim in (2, 3):
        for seed in args.seeds:
            t = time.perf_counter()
            curve = run(dim, seed, args.steps)
            results[f"dim{dim}_seed{seed}"] = {"curve": curve, "wall_s": round(time.perf_counter() - t, 1)}
            print(f"action dim {dim} seed {seed}: {curve}", flush=True)
    Path(args.out).write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
