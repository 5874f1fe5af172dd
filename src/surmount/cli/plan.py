"""``surmount plan DOMAIN PROBLEM``: print a plan, one action per line in PDDL form."""

from __future__ import annotations

import argparse
import sys

from surmount.planning import PLANNERS, PlanStatus, make_planner
from surmount.symbolic import read_domain, read_task


def add_parser(sub) -> None:
    p = sub.add_parser(
        "plan",
        help="plan for a PDDL domain and problem",
        description="Plan for DOMAIN.pddl and PROBLEM.pddl. Exit 0 with the plan, 1 if unsolvable, 2 on a malformed file, 3 on a timeout or planner error.",
    )
    p.add_argument("domain", help="domain file (PDDL)")
    p.add_argument("problem", help="problem file (PDDL)")
    p.add_argument(
        "--planner", default="pyperplan", help=f"one of: {', '.join(PLANNERS.names())} (default: pyperplan)"
    )
    p.add_argument(
        "--timeout-s", type=float, default=30.0, help="planner time limit in seconds (default: 30)"
    )
    p.add_argument("--stats", action="store_true", help="print planner statistics on stderr")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    planner = make_planner(args.planner, cached=False, timeout_s=args.timeout_s)
    task = read_task(read_domain(args.domain), args.problem)
    result = planner.solve(task)
    if args.stats:
        s = result.stats
        print(
            f"; planner={s.planner} status={result.status.value} time_s={s.time_s:.4f} expanded={s.expanded} length={len(result.plan)} cost={result.cost}",
            file=sys.stderr,
        )
    if result.status is PlanStatus.SOLVED:
        for line in result.lines():
            print(line)
        return 0
    if result.status is PlanStatus.UNSOLVABLE:
        print("unsolvable")
        return 1
    print(f"{result.status.value}: {result.message}", file=sys.stderr)
    return 3
