"""The per-novelty stage table of the unified agent's runs (BENCHMARKS.md): which stage resolved
each run, the share of steps per stage, the wall time, and the issue's goals.

    python benchmarks/unified_stages.py results/unified [results/unified_combos ...]
"""

from __future__ import annotations

import collections
import json
import statistics
import sys
from pathlib import Path

ORDER = ["Door", "Lightoff", "Elevated", "Obstacle", "Hole", "Obstacle+Lightoff", "Door+Elevated"]
GOALS = {  # one tenth and one twentieth of the original's best T_adapt (Table I, PRM&ICM's part)
    "Hole": (29000, 14500),
    "Elevated": (9800, 4900),
    "Obstacle": (37000, 18500),
    "Door": (13000, 6500),
    "Lightoff": (28000, 14000),
}


def main(roots: list[str]) -> None:
    runs = collections.defaultdict(list)
    for f in sorted(f for root in roots for f in Path(root).glob("*/summary.json")):
        d = json.loads(f.read_text())
        runs[d["novelty"]].append(d)
    print(
        "| novelty | seeds | T_adapt per seed | final success | resolved by (class) | steps: discovery / search / residual | mean wall | goals 1/10 · 1/20 |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for name in [n for n in ORDER if n in runs] + sorted(set(runs) - set(ORDER)):
        ds = runs[name]
        ts = [d["T_adapt"] for d in ds]
        by = collections.Counter(f"{d['stage_resolved']} ({d['novelty_class']})" for d in ds)
        total = sum(sum(d["steps_per_stage"].values()) for d in ds) or 1
        share = [
            sum(d["steps_per_stage"].get(k, 0) for d in ds) / total
            for k in ("discovery", "search", "residual")
        ]
        goal = GOALS.get(name)
        met = ""
        if goal is not None:
            ok = [d["converged"] and d["success_post"] >= 0.9 for d in ds]
            met = f"≤ {goal[0] / 1000:g}k · ≤ {goal[1] / 1000:g}k: " + (
                "**both met**"
                if all(ok) and max(ts) <= goal[1]
                else "1/10 met"
                if all(ok) and max(ts) <= goal[0]
                else "missed"
            )
        cells = [
            name,
            str(len(ds)),
            " / ".join(f"{t:,}".replace(",", " ") for t in ts),
            f"{min(d['success_post'] for d in ds):.2f}–{max(d['success_post'] for d in ds):.2f}",
            ", ".join(f"{k} ×{v}" for k, v in by.items()),
            " / ".join(f"{s:.2f}" for s in share),
            f"{statistics.mean(d['wall_s'] for d in ds):.0f} s",
            met,
        ]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:] or ["results/unified"])
