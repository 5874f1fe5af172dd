"""What a PRM&ICM run held at a checkpoint (issue 38): measurements of why it has not converged.

Reads a checkpoint directory of ``surmount adapt --agent prm_icm`` (``checkpoints/latest`` of a
run) and reports:

- the replay buffer: transitions, episodes ended by β (``dones`` that are not time-outs) and by
  the time limit, rewards above zero (the success reward or an ICM bonus spike), the reward range;
- the learned operators' evidence: abstract transitions recorded, distinct abstract states, and
  for each fluent (a detector distance in 5 cm cells) the smallest value ever seen (how close the
  can came to the drop area);
- the imagination: plans imagined, and whether a reward machine was built from one (None: no
  imagined plan reached the goal, so the agent's reward is β's sparse success alone);
- the ICM's updates.

    python benchmarks/diag_prm_icm.py RUN/checkpoints/latest [--out report.json]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np


def report(ckpt: Path) -> dict:
    buf = np.load(ckpt / "replay_buffer.npz", allow_pickle=True)
    meta = json.loads(bytes(buf["__meta__"].astype(np.uint8)).decode())
    n = int(meta.get("pos", 0)) if not meta.get("full") else len(buf["rewards"])
    rewards, dones, timeouts = buf["rewards"][:n, 0], buf["dones"][:n, 0], buf["timeouts"][:n, 0]
    imagination = json.loads((ckpt / "imagination.json").read_text())
    state = json.loads((ckpt / "prm_icm.json").read_text())
    transitions = imagination["transitions"]
    closest: dict[str, int] = {}
    states = set()
    for before, after, _count in transitions:
        for s in (before, after):
            states.add(json.dumps(s, sort_keys=True))
            for fluent, value in s["values"]:
                closest[fluent] = min(closest.get(fluent, value), value)
    machine = state.get("machine") or {}
    icm = json.loads((ckpt / "icm.json").read_text()) if (ckpt / "icm.json").exists() else {}
    harness = json.loads((ckpt / "harness.json").read_text())
    return {
        "steps": harness["steps"],
        "buffer": {
            "transitions": n,
            "episodes_beta": int((dones * (1 - timeouts)).sum()),
            "episodes_time_limit": int((dones * timeouts).sum()),
            "rewards_above_zero": int((rewards > 0).sum()),
            "reward_min": float(rewards.min()) if n else None,
            "reward_max": float(rewards.max()) if n else None,
        },
        "abstract_transitions": len(transitions),
        "abstract_states": len(states),
        "closest_cells": dict(sorted(closest.items())),
        "plans_imagined": imagination.get("plans"),
        "reward_machine": machine.get("machine") is not None,
        "machine_resets": machine.get("resets"),
        "icm_updates": icm.get("updates"),
        "evaluations": [(e["steps"], e["success_rate"]) for e in harness["evaluations"]],
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("checkpoint", type=Path, help="a run's checkpoints/latest")
    p.add_argument("--out", type=Path, default=None, help="write the report as JSON here")
    args = p.parse_args(argv)
    if not (args.checkpoint / "replay_buffer.npz").exists() or not (args.checkpoint / "imagination.json").exists():
        print(
            f"{args.checkpoint}: not a prm_icm checkpoint (needs replay_buffer.npz and imagination.json)",
            file=sys.stderr,
        )
        return 2
    r = report(args.checkpoint)
    text = json.dumps(r, indent=2)
    print(text)
    if args.out is not None:
        args.out.write_text(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
