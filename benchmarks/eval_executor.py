"""Evaluate a finished run's learned executor again, with or without the scripted fallback.

The run's own evaluations tried the failed operator's scripted executor after a failed learned
one (``eval_fallback``, the default then). This re-evaluates ``RUN/executor`` on the run's world
and evaluation seeds, both ways, and prints the scores as JSON:

    python benchmarks/eval_executor.py results/hygoal_door/sac__Door__seed0 --episodes 10
"""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", help="a finished adaptation run directory (with executor/ and config.yaml)")
    ap.add_argument("--episodes", type=int, default=None, help="default: the run's eval_episodes")
    args = ap.parse_args()
    from surmount.config import from_dict, load_yaml
    from surmount.experiments.evaluator import Evaluator
    from surmount.experiments.harness import AdaptConfig
    from surmount.experiments.library import load_executor

    run = Path(args.run)
    cfg = from_dict(AdaptConfig, load_yaml(run / "config.yaml"))
    spec = cfg.evaluation_spec()
    if args.episodes:
        spec = replace(spec, episodes=args.episodes)
    out = {"run": str(run), "episodes": spec.episodes}
    for fallback in (True, False):
        with Evaluator(replace(spec, fallback=fallback)) as ev:
            executor = load_executor(run / "executor", ev.world.task)
            s = ev.evaluate(executor)
        out["fallback" if fallback else "alone"] = {
            "success_rate": s.success_rate,
            "operator_success_rate": s.operator_success_rate,
            "mean_episode_length": s.mean_episode_length,
        }
    print(json.dumps(out))


if __name__ == "__main__":
    main()
