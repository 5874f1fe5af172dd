"""Per-step cost of PRM&ICM's imagination against one SB3 SAC update ([256, 256], batch 256).

Imagination pays, per environment step, one grid state of the detection (the machine's label
match reads it), one learner update per *abstract* transition, and one plan at each reset of the
logarithmic schedule. Measured here, CPU time per call, median over rounds:

- ``grid_state``: a Pick&Place world's detection turned into a grid state (the detector's own
  reading is cached per simulator step; measured with the cache warm, as in training);
- ``learner_observe``: the §6.3 learner on each of 450 recorded PointRooms Gate transitions
  (``tests/fixtures/imagination``), replayed from an empty model;
- ``plan``: one imagined plan (budget 300 expansions) in the domain learned from them.

Usage:
    python benchmarks/bench_imagination_cost.py [--rounds 5] [--out benchmarks/results/imagination_cost.json]
"""

from __future__ import annotations

import argparse
import gzip
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HISTORY = ROOT / "tests/fixtures/imagination/pointrooms_gate_450.json.gz"


def cpu(fn, calls: int) -> float:
    c = time.process_time()
    for _ in range(calls):
        fn()
    return (time.process_time() - c) / calls


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--out", default=str(ROOT / "benchmarks/results/imagination_cost.json"))
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT))
    import numpy as np
    import torch
    from tests.families.pointrooms import register

    from benchmarks.bench_icm_cost import sac_model
    from surmount.envs.family import family
    from surmount.learning.grid import GridConfig
    from surmount.learning.imagination import grid_state, imagination_for

    torch.set_num_threads(1)
    register()
    model = sac_model()
    pp = family("PickPlaceCan").world()
    pp.reset(0)
    pp.step(np.zeros(pp.action_dim))
    pp.detect()  # the reading is cached per simulator step, as after an env step
    rooms = family("PointRooms").world()
    rooms.reset(0)
    with gzip.open(HISTORY) as f:
        history = json.loads(f.read())
    op = rooms.task.ground_operator("move", "home", "goal", "r")

    def replay():
        im = imagination_for(family("PointRooms"), rooms, op)
        im.load_json(history)
        return im

    learned = replay()
    start = learned.history[0][0]
    cases = {
        "sac_update": (lambda: model.train(gradient_steps=1, batch_size=256), 30),
        "grid_state": (lambda: grid_state(pp.detector, GridConfig()), 2000),
        "learner_replay_450": (replay, 1),
        "plan": (lambda: learned.plan(start), 1),
    }
    for fn, _ in cases.values():
        fn()
    samples: dict[str, list[float]] = {k: [] for k in cases}
    for _ in range(args.rounds):
        for name, (fn, calls) in cases.items():
            samples[name].append(cpu(fn, calls))
    med = {k: statistics.median(v) for k, v in samples.items()}
    sac = med["sac_update"]
    observe = med["learner_replay_450"] / len(history["transitions"])
    out = {
        "cpu_us": {
            "sac_update": round(sac * 1e6, 1),
            "grid_state": round(med["grid_state"] * 1e6, 1),
            "learner_observe_per_transition": round(observe * 1e6, 1),
            "plan_300_expansions": round(med["plan"] * 1e6, 1),
        },
        "relative_to_sac_update": {
            "grid_state_per_step": round(med["grid_state"] / sac, 4),
            "learner_per_transition": round(observe / sac, 4),
            "plan": round(med["plan"] / sac, 2),
        },
        "plan_found": learned.plan(start) is not None,
        "learned_operators": len(learned.learner.operators),
        "rounds": args.rounds,
    }
    pp.close()
    Path(args.out).write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
