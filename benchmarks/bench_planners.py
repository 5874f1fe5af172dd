"""Planner latency: pyperplan vs Fast Downward on Pick&Place and three IPC problems.

Median wall time per call, cold (a fresh, uncached planner each call) and cached (the same
query again through the plan cache). Usage: python benchmarks/bench_planners.py [--reps 5]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

from surmount.planning import CachedPlanner, make_planner
from surmount.symbolic import read_task

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = {
    "Pick&Place Can": (
        ROOT / "src/surmount/envs/pickplace/domain.pddl",
        ROOT / "src/surmount/envs/pickplace/problem.pddl",
    ),
    "Childsnack p05 (IPC 2014)": (
        ROOT / "tests/fixtures/ipc/childsnack/domain.pddl",
        ROOT / "tests/fixtures/ipc/childsnack/p05.pddl",
    ),
    "Depots p01 (IPC 2002)": (
        ROOT / "tests/fixtures/ipc/depot/domain.pddl",
        ROOT / "tests/fixtures/ipc/depot/p01.pddl",
    ),
    "Sokoban p01 (IPC 2008)": (
        ROOT / "tests/fixtures/ipc/sokoban/domain.pddl",
        ROOT / "tests/fixtures/ipc/sokoban/p01.pddl",
    ),
}


def median_ms(fn, reps: int) -> float:
    times = []
    for _ in range(reps):
        t = time.perf_counter()
        r = fn()
        times.append(time.perf_counter() - t)
        assert r.solved, r.message
    return 1000 * statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--out", default=str(ROOT / "benchmarks/results/planners.json"))
    args = ap.parse_args()
    rows = []
    for name, (d, p) in PROBLEMS.items():
        task = read_task(d, p)
        row = {"problem": name}
        for planner in ("pyperplan", "fast-downward"):
            cold = median_ms(
                lambda planner=planner, task=task: make_planner(planner, cached=False).solve(task), args.reps
            )
            cached_planner = CachedPlanner(make_planner(planner, cached=False))
            cached_planner.solve(task)
            cached = median_ms(lambda cp=cached_planner, task=task: cp.solve(task), args.reps)
            plan = cached_planner.solve(task)
            row[planner] = {
                "cold_ms": round(cold, 2),
                "cached_ms": round(cached, 4),
                "plan_length": len(plan.plan),
            }
        rows.append(row)
        print(json.dumps(row))
    Path(args.out).write_text(json.dumps(rows, indent=2) + "\n")
    print(
        "\n| problem | pyperplan cold | pyperplan cached | Fast Downward cold | Fast Downward cached | plan length (pp / FD) |"
    )
    print("|---|---|---|---|---|---|")
    for r in rows:
        pp, fd = r["pyperplan"], r["fast-downward"]
        print(
            f"| {r['problem']} | {pp['cold_ms']:.1f} ms | {pp['cached_ms'] * 1000:.0f} µs | {fd['cold_ms']:.0f} ms | {fd['cached_ms'] * 1000:.0f} µs | {pp['plan_length']} / {fd['plan_length']} |"
        )


if __name__ == "__main__":
    main()
