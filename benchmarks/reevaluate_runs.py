"""Evaluate finished runs' learned executors again on the current code (their own protocol and
evaluation seeds), to check that an evaluation change leaves their converged scores as they were:

    python benchmarks/reevaluate_runs.py results/unified/unified__Door__seed0 ... > out.json
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def main(runs: list[str]) -> None:
    import torch

    from surmount.config import from_dict, load_yaml
    from surmount.experiments.evaluator import Evaluator
    from surmount.experiments.harness import AdaptConfig
    from surmount.experiments.library import load_executor
    from surmount.experiments.rundir import run_metadata

    torch.set_num_threads(1)
    rows = []
    for run in map(Path, runs):
        cfg = from_dict(AdaptConfig, load_yaml(run / "config.yaml"))
        summary = json.loads((run / "summary.json").read_text())
        with Evaluator(cfg.evaluation_spec()) as ev:
            s = ev.evaluate(load_executor(run / "executor", ev.world.task))
        rows.append({"run": str(run), "success_post": summary["success_post"], "now": s.success_rate})
        print(json.dumps(rows[-1]), file=sys.stderr)
    meta = run_metadata()
    print(json.dumps({"commit": meta["git_commit"], "dirty": meta["git_dirty"], "runs": rows}, indent=1))


if __name__ == "__main__":
    main(sys.argv[1:])
