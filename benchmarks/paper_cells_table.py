"""The paper's own cells (BENCHMARKS.md, issue 38): each run directory under ROOT beside the seed's
Table I figure for its agent and novelty, with the steps it reached, its evaluations, wall time and
training rate. A run still going (or stopped, to be resumed) has no ``summary.json``: its row says
how far it got, from ``results.csv`` and ``progress.json``.

    python benchmarks/paper_cells_table.py results/paper_cells
"""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path

import yaml

PAPER = {
    ("prm_icm", "Elevated"): "98k, 1.00",
    ("prm_icm", "Door"): "210k, 0.92",
    ("hygoal", "Elevated"): "166k, 0.91",
    ("hygoal", "Door"): "138k, 0.90",
    ("sac", "Elevated"): "180k / 214k, 0.88 / 0.84 (best baselines)",
}
"""The seed's Table I (T_adapt in thousands of steps, success after): the cells issue 38 names. The
best baseline of each half of Table I is unnamed there; flat SAC stands in for it here."""

USAGE = "usage: python benchmarks/paper_cells_table.py ROOT..."


def _n(x: int) -> str:
    return f"{x:,}".replace(",", " ")


def _row(run: Path) -> str:
    cfg = yaml.safe_load((run / "config.yaml").read_text())
    agent, novelty, seed = cfg["agent"], str(cfg["novelty"]), cfg["seed"]
    with open(run / "results.csv") as f:
        evals = list(csv.DictReader(f))
    best = max((float(e["success_rate"]) for e in evals), default=0.0)
    last = evals[-1] if evals else None
    summary = run / "summary.json"
    if summary.exists():
        s = json.loads(summary.read_text())
        steps, wall, rate = s["steps"], s["wall_s"], s.get("train_steps_per_s")
        t = _n(s["T_adapt"]) if s["converged"] else f"> {_n(s['max_steps'])}"
        state = "finished"
    else:
        p = json.loads((run / "progress.json").read_text())
        steps, rate = p["steps"], p.get("steps_per_s")
        wall = float(last["wall_s"]) if last is not None and "wall_s" in last else None
        evaluated = int(last["steps"]) if last is not None else 0
        t = f"> {_n(evaluated)} (stopped)"
        state = f"stopped at {_n(steps)} of {_n(cfg['max_steps'])}"
    lastsr = f"{float(last['success_rate']):.2f}" if last is not None else "—"
    hours = f"{wall / 3600:.1f} h" if wall else "—"
    paper = PAPER.get((agent, novelty), "—")
    return (
        f"| {agent} | {novelty} | {seed} | {t} | {lastsr} | {best:.2f} | {len(evals)} | {state} | "
        f"{hours} | {rate if rate is not None else '—'} | {paper} |"
    )


def main(roots: list[str]) -> int:
    if not roots:
        print(USAGE, file=sys.stderr)
        return 2
    for root in roots:
        if not any(Path(root).glob("*/results.csv")):
            print(
                f"{root}: no run directories (*/config.yaml and results.csv) under it; {USAGE}",
                file=sys.stderr,
            )
            return 2
    runs = sorted(p.parent for root in roots for p in Path(root).glob("*/config.yaml"))
    print(
        "| agent | novelty | seed | T_adapt (0.8) | last success | best success | evaluations | run | "
        "wall | steps/s | paper's Table I |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for run in runs:
        print(_row(run))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
