"""Compare two trees of run directories written by ``benchmarks/behaviour_runs.sh``: every
``summary.json`` and ``results.csv`` must be equal, wall-clock fields aside.

    python benchmarks/compare_runs.py BEFORE_DIR AFTER_DIR
"""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path

WALL = {"wall_s", "train_steps_per_s", "steps_per_s", "agent_steps_per_s", "wall_s_total"}


def _summary(path: Path) -> dict:
    data = json.loads(path.read_text())
    return {k: v for k, v in data.items() if k not in WALL and "wall" not in k and "per_s" not in k}


def _rows(path: Path) -> list[dict]:
    with path.open() as f:
        return [{k: v for k, v in row.items() if k not in WALL} for row in csv.DictReader(f)]


def compare(before: Path, after: Path) -> list[str]:
    problems = []
    for name in ("summary.json", "results.csv"):
        for b in sorted(before.rglob(name)):
            if "checkpoints" in b.parts:
                continue
            a = after / b.relative_to(before)
            if not a.exists():
                problems.append(f"missing: {a}")
                continue
            load = _summary if name == "summary.json" else _rows
            old, new = load(b), load(a)
            if name == "summary.json":  # a field the later code added is reported, not a difference
                added = sorted(set(new) - set(old))
                if added:
                    print(f"{a.relative_to(after)}: fields added after: {', '.join(added)}")
                new = {k: v for k, v in new.items() if k in old}
            if new != old:
                problems.append(f"differs: {b.relative_to(before)}\n  before {old}\n  after  {new}")
        for a in sorted(after.rglob(name)):  # a run the baseline did not finish compares nothing
            if "checkpoints" not in a.parts and not (before / a.relative_to(after)).exists():
                problems.append(f"missing before: {before / a.relative_to(after)}")
    return problems


if __name__ == "__main__":
    found = compare(Path(sys.argv[1]), Path(sys.argv[2]))
    print("\n".join(found) or "identical (wall-clock fields aside)")
    sys.exit(1 if found else 0)
