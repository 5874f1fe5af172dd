"""Per-step cost of the ICM (reward and training) against one SB3 SAC update ([256, 256]).

The flat agent pays one SAC gradient step (batch 256) per environment step; the ICM adds, per
step, one reward evaluation (a single transition, eval mode, as :class:`CuriosityReward` does) and
its training amortised over its schedule: the faithful one (one Adam step on 1000 samples every
1000 steps, fresh optimiser) and the frequent one (:meth:`ICMConfig.frequent`). The plan machine's
per-step label match is measured too. All in one process, in alternating rounds, with the
observation and action sizes of Pick&Place move with the detector vector (94, 4). Wall time and
process CPU time are both recorded: on a shared machine the CPU-time ratios are the stable ones.

Usage:
    python benchmarks/bench_icm_cost.py [--rounds 5] [--out benchmarks/results/icm_cost.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OBS_DIM, ACT_DIM, BUFFER = 94, 4, 20_000


def timed(fn: Callable[[], object], calls: int) -> tuple[float, float]:
    """Mean (wall, CPU) seconds per call of ``fn`` over ``calls`` calls."""
    w, c = time.perf_counter(), time.process_time()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - w) / calls, (time.process_time() - c) / calls


def sac_model():
    import gymnasium as gym
    from stable_baselines3 import SAC
    from stable_baselines3.common.logger import configure

    class Dummy(gym.Env):
        observation_space = gym.spaces.Box(-np.inf, np.inf, (OBS_DIM,), dtype=np.float32)
        action_space = gym.spaces.Box(-1.0, 1.0, (ACT_DIM,), dtype=np.float32)

    model = SAC(
        "MlpPolicy",
        Dummy(),
        batch_size=256,
        buffer_size=BUFFER,
        policy_kwargs={"net_arch": [256, 256]},
        seed=0,
        device="cpu",
    )
    model.set_logger(configure(None, []))
    fill(model.replay_buffer)
    return model


def fill(buffer) -> None:
    rng = np.random.default_rng(0)
    for _ in range(BUFFER // 2):
        o = rng.normal(size=(1, OBS_DIM)).astype(np.float32)
        a = rng.uniform(-1, 1, (1, ACT_DIM)).astype(np.float32)
        buffer.add(o, o + 0.01, a, np.zeros(1), np.zeros(1), [{}])


def plan_machine_step() -> Callable[[], object]:
    """One online step of a 10-label machine on a 20-atom state (the label match)."""
    from surmount.learning.reward_machine import PlanMachine
    from surmount.symbolic.atoms import Conjunction, Object, Predicate, State, Type

    cell = Type("cell")
    cells = [Object(f"c{i}", cell) for i in range(20)]
    at = Predicate("at", (cell,))
    labels = tuple(Conjunction(frozenset({at(cells[i + 1])}), frozenset({at(cells[i])})) for i in range(10))
    machine = PlanMachine(labels)
    state = State(frozenset(at(c) for c in cells[12:]))
    return lambda: machine.step(0, state)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--out", default=str(ROOT / "benchmarks/results/icm_cost.json"))
    args = ap.parse_args()
    import torch

    from surmount.learning.icm import ICM, ICMConfig, ICMTrainer

    torch.set_num_threads(1)
    model = sac_model()
    faithful, frequent = ICMConfig.faithful(), ICMConfig.frequent()
    icm = ICM(OBS_DIM, ACT_DIM, faithful, seed=0)
    trainers = {"faithful": ICMTrainer(ICM(OBS_DIM, ACT_DIM, faithful, seed=0), seed=0)}
    trainers["frequent"] = ICMTrainer(ICM(OBS_DIM, ACT_DIM, frequent, seed=0), seed=0)
    rng = np.random.default_rng(1)
    o, a = rng.normal(size=OBS_DIM).astype(np.float32), rng.uniform(-1, 1, ACT_DIM).astype(np.float32)
    cases: dict[str, tuple[Callable[[], object], int]] = {
        "sac_update": (lambda: model.train(gradient_steps=1, batch_size=256), 40),
        "icm_reward": (lambda: icm.intrinsic_reward(o, a, o), 400),
        "icm_train_call_faithful": (lambda: trainers["faithful"].train_from_buffer(model.replay_buffer), 10),
        "icm_train_call_frequent": (lambda: trainers["frequent"].train_from_buffer(model.replay_buffer), 40),
        "plan_machine_step": (plan_machine_step(), 2000),
    }
    for fn, _ in cases.values():  # warm-up: lazy imports, allocator, first Adam
        fn()
    samples: dict[str, list[tuple[float, float]]] = {k: [] for k in cases}
    for _ in range(args.rounds):
        for name, (fn, calls) in cases.items():
            samples[name].append(timed(fn, calls))
    med = {
        k: (statistics.median(w for w, _ in v), statistics.median(c for _, c in v))
        for k, v in samples.items()
    }
    per_step = {
        "sac_update": med["sac_update"],
        "icm_reward": med["icm_reward"],
        "icm_train_faithful": tuple(x / faithful.train_freq_steps for x in med["icm_train_call_faithful"]),
        "icm_train_frequent": tuple(x / frequent.train_freq_steps for x in med["icm_train_call_frequent"]),
        "plan_machine_step": med["plan_machine_step"],
    }
    sac_w, sac_c = per_step["sac_update"]
    ratio = lambda k: {"wall": round(per_step[k][0] / sac_w, 4), "cpu": round(per_step[k][1] / sac_c, 4)}  # noqa: E731
    out = {
        "per_call_us": {
            k: {"wall": round(w * 1e6, 1), "cpu": round(c * 1e6, 1)} for k, (w, c) in med.items()
        },
        "per_env_step_us": {
            k: {"wall": round(w * 1e6, 1), "cpu": round(c * 1e6, 1)} for k, (w, c) in per_step.items()
        },
        "relative_to_sac_update": {k: ratio(k) for k in per_step if k != "sac_update"},
        "total_icm_relative_to_sac_update": {
            sched: {
                "wall": round((per_step["icm_reward"][0] + per_step[f"icm_train_{sched}"][0]) / sac_w, 4),
                "cpu": round((per_step["icm_reward"][1] + per_step[f"icm_train_{sched}"][1]) / sac_c, 4),
            }
            for sched in ("faithful", "frequent")
        },
        "settings": {
            "obs_dim": OBS_DIM,
            "action_dim": ACT_DIM,
            "sac": {"net_arch": [256, 256], "batch_size": 256},
            "faithful": {"train_freq_steps": 1000, "batch_size": 1000, "gradient_steps": 1},
            "frequent": {
                "train_freq_steps": frequent.train_freq_steps,
                "batch_size": frequent.batch_size,
                "gradient_steps": frequent.gradient_steps,
            },
            "rounds": args.rounds,
            "torch_threads": torch.get_num_threads(),
            "torch": torch.__version__,
            "python": platform.python_version(),
            "cpus": os.cpu_count(),
            "load_avg_1m_at_end": round(os.getloadavg()[0], 2),
        },
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
