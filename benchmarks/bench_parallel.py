"""Parallel evaluation and parallel sweeps against their one-process versions (issue 9, item 3).

``eval``: the harness's evaluation of the whole agent (20 full-task episodes of the pre-novelty
agent on Pick&Place, no novelty) by :class:`Evaluator` in this process and by
:class:`ParallelEvaluator` with 2 workers, ``--rounds`` times in turn; the pool's start-up is
timed apart (a run starts it once). The scores must be equal.

``sweep``: the same small grid (PointRooms, 4 runs of ``sac``) by ``run_sweep`` with 1 and with 2
local workers, into fresh folders, in turn; the ratio is t(1 worker) / t(2 workers), whose
linear ideal is 2.

Both need an idle machine (two free cores): a timing is a ratio measured in one run.

    PYTHONPATH=. python benchmarks/bench_parallel.py eval --rounds 3
    PYTHONPATH=. python benchmarks/bench_parallel.py sweep --rounds 2
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import tempfile
import time
from pathlib import Path

RESULTS = Path(__file__).parent / "results" / "parallel.json"


def bench_eval(rounds: int, episodes: int) -> dict:
    import torch

    from surmount.envs.family import family
    from surmount.experiments.evaluator import EvaluationSpec, Evaluator, WorldSpec
    from surmount.experiments.parallel import ParallelEvaluator

    torch.set_num_threads(1)
    spec = EvaluationSpec(WorldSpec("PickPlaceCan"), episodes, 10_000)
    rewards = family("PickPlaceCan").rewards
    t0 = time.perf_counter()
    pool = ParallelEvaluator(spec, 2)
    pool.evaluate(None, rewards)  # the workers build their worlds at their first task
    startup = time.perf_counter() - t0
    one, two = [], []
    with Evaluator(spec) as ev:
        for r in range(rounds):
            t = time.perf_counter()
            a = ev.evaluate(None)
            one.append(time.perf_counter() - t)
            t = time.perf_counter()
            b = pool.evaluate(None, rewards)
            two.append(time.perf_counter() - t)
            if a != b:
                raise SystemExit(f"round {r}: the scores differ: {a} against {b}")
            print(f"round {r}: 1 worker {one[-1]:.1f} s, 2 workers {two[-1]:.1f} s, success {a.success_rate}")
    pool.close()
    ratios = [x / y for x, y in zip(one, two, strict=True)]
    return {
        "episodes": episodes,
        "one_worker_s": one,
        "two_workers_s": two,
        "pool_startup_s": round(startup, 1),
        "speedup_median": round(statistics.median(ratios), 3),
        "scores_equal": True,
    }


def bench_sweep(rounds: int, max_steps: int) -> dict:
    from surmount.experiments.sweep import SweepConfig, run_sweep
    from surmount.plugins import load_plugins

    plugins = load_plugins([str(Path(__file__).parents[1] / "tests" / "families" / "pointrooms_plugin.py")])

    cfg = SweepConfig(
        name="bench-parallel",
        env="PointRooms",
        agents=("sac",),
        novelties=("Mirror", "Gate"),
        seeds=(0, 1),
        max_steps=max_steps,
        eval_every=max_steps // 2,
        eval_episodes=10,
        threshold=1.0,
        stop_at_convergence=False,  # every run trains to the cap, so the runs are alike
        agent_params={
            "free_actions": True,
            "net_arch": [64, 64],
            "learning_starts": 100,
            "buffer_size": 20000,
            "batch_size": 64,
            "max_episode_steps": 15,
        },
    )
    times: dict[int, list[float]] = {1: [], 2: []}
    for r in range(rounds):
        for workers in (1, 2):
            out = Path(tempfile.mkdtemp(prefix=f"bench_sweep_{workers}_"))
            t = time.perf_counter()
            run_sweep(cfg, out, workers=workers, plugins=plugins)
            times[workers].append(time.perf_counter() - t)
            shutil.rmtree(out)
            print(f"round {r}: {workers} worker(s) {times[workers][-1]:.1f} s")
    ratios = [a / b for a, b in zip(times[1], times[2], strict=True)]
    speedup = statistics.median(ratios)
    return {
        "runs": len(cfg.runs()),
        "max_steps": max_steps,
        "one_worker_s": times[1],
        "two_workers_s": times[2],
        "speedup_median": round(speedup, 3),
        "of_linear": round(speedup / 2, 3),
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("what", choices=("eval", "sweep"))
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--max-steps", type=int, default=1000)
    args = p.parse_args(argv)
    result = (
        bench_eval(args.rounds, args.episodes)
        if args.what == "eval"
        else bench_sweep(args.rounds, args.max_steps)
    )
    print(json.dumps(result, indent=1))
    saved = json.loads(RESULTS.read_text()) if RESULTS.exists() else {}
    saved[args.what] = result
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(saved, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
