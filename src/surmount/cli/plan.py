"""``surmount plan DOMAIN PROBLEM``: print a plan, one action per line in PDDL form."""

from __future__ import annotations

import argparse
import sys

from surmount.errors import ValidationError
from surmount.planning import PLANNERS, PlanStatus, make_planner
from surmount.symbolic import read_domain, read_task
from surmount.symbolic.pddl_io import UnsupportedADLError


def add_parser(sub) -> None:
    p = sub.add_parser(
        "plan",
        help="plan for a PDDL domain and problem",
        description="Plan for DOMAIN.pddl and PROBLEM.pddl (STRIPS; ADL with --planner fast-downward, which gets such files as they are). Exit 0 with the plan, 1 if unsolvable, 2 on a malformed file, 3 on a timeout or planner error.",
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
    try:
        result = planner.solve(read_task(read_domain(args.domain), args.problem))
    except UnsupportedADLError as e:
        result = _plan_adl(planner, args, e)
    if args.stats:
        s = result.stats
        print(
            f"; planner={s.planner} status={result.status.value} time_s={s.time_s:.4f} expanded={s.expanded} length={len(result.lines())} cost={result.cost}",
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


def _plan_adl(planner, args: argparse.Namespace, error: UnsupportedADLError):
    """ADL that Surmount's reader does not take: a planner that plans PDDL files as they are (Fast
    Downward) gets them unchanged; any other is refused with the way out."""
    if not hasattr(planner, "solve_files"):
        raise ValidationError(
            f"{error}: this is ADL, and {args.planner} takes STRIPS only; use --planner fast-downward, which plans ADL"
        )
    print(f"; {error.path}: ADL, handed to {args.planner} as it is ({error.reason})", file=sys.stderr)
    return planner.solve_files(args.domain, args.problem)
