"""``surmount learn-operators TRACES --out DOMAIN.pddl``: learn STRIPS operators from recorded transitions.

Bad input (a missing file, a line that is not JSON, an unknown object or predicate) gets one line
on stderr and exit code 2, and nothing is written.
"""

from __future__ import annotations

import argparse
import sys

from surmount.errors import ValidationError
from surmount.io import atomic_write_text, check_output_file
from surmount.learning.grid import GridDomain
from surmount.learning.operators import LiftedOperatorLearner, grid_states_from_closed_world
from surmount.learning.strips_learner import infer_signature, learn_strips_operators
from surmount.learning.traces import read_observations
from surmount.symbolic import domain_to_pddl, read_domain, read_task


def add_parser(sub) -> None:
    p = sub.add_parser(
        "learn-operators",
        help="learn PDDL operators from recorded transitions (JSON lines)",
        description=(
            "Learn operators from TRACES (JSON lines of Transition records or of "
            "{state_before, action, arguments, state_after}) and write a plain PDDL domain. "
            "The 'strips' learner (SAM-style) learns one operator per action name; the 'lifted' "
            "learner (PRM&ICM §6.3) learns split and merged operators from the state changes alone."
        ),
    )
    p.add_argument("traces", nargs="+", help="JSON-lines trace file(s)")
    p.add_argument("--out", required=True, help="domain file to write (PDDL)")
    p.add_argument(
        "--domain", help="base domain (PDDL): its types, predicates and constants; its operators are replaced"
    )
    p.add_argument("--problem", help="problem (PDDL) whose objects the traces name; needs --domain")
    p.add_argument("--learner", choices=("strips", "lifted"), default="strips", help="default: strips")
    p.add_argument(
        "--negative-preconditions",
        action="store_true",
        help="strips: also learn the atoms false before every application (SAM's negative preconditions)",
    )
    p.add_argument(
        "--generalise",
        default="",
        metavar="OBJ,OBJ",
        help="lifted: comma-separated objects to lift to variables (the others stay constants)",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    if args.problem and not args.domain:
        raise ValidationError("--problem needs --domain (the domain the problem is written for)")
    out = check_output_file(args.out)  # a directory or an unwritable place: refused before learning
    base = read_domain(args.domain) if args.domain else None
    task = read_task(base, args.problem) if (base is not None and args.problem) else None
    observations = read_observations(args.traces, domain=base, task=task)
    if not observations:
        raise ValidationError(f"no transitions in {', '.join(args.traces)}")
    signature = base if base is not None else infer_signature(observations)
    if args.learner == "strips":
        ops = learn_strips_operators(
            observations, signature, negative_preconditions=args.negative_preconditions
        )
        domain = signature.replace_operators(ops)
    else:
        domain = _lifted(observations, signature, args.generalise)
    atomic_write_text(out, domain_to_pddl(domain))
    print(
        f"learned {len(domain.operators)} operator(s) from {len(observations)} transition(s) -> {args.out}",
        file=sys.stderr,
    )
    return 0


def _lifted(observations, signature, generalise: str):
    names = frozenset(n.strip().lower() for n in generalise.split(",") if n.strip())
    learner = LiftedOperatorLearner(
        GridDomain(signature.name, signature.types, signature.predicates, (), signature.constants), names
    )
    states = grid_states_from_closed_world(
        [s.atoms for ob in observations for s in (ob.state_before, ob.state_after)]
    )
    for i, ob in enumerate(observations):
        learner.observe(states[2 * i], states[2 * i + 1], steps=ob.steps)
    # Objects kept as constants are declared by the learned domain itself (§6.3 lifting).
    return learner.strips_domain(max_cells=0)
