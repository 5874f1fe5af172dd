"""What the driving operators mean to the detector: the effects each must bring about (β, and the
monitor's test) and where an executor learned for one may start (its initiation set I, §7.3)."""

from __future__ import annotations

from surmount.symbolic.atoms import Atom, Conjunction, State
from surmount.symbolic.structs import GroundOperator, Task


def expected_effects(op: GroundOperator, task: Task) -> Conjunction[Atom]:
    """What each operator must bring about, as the detector sees it (β and the monitor's test).

    - ``goforward``: ``at(?to) ∧ dir(?td) ∧ ¬at(?from)``; ``canturn`` is left out because a
      straight-through location has no turns to offer (its zone is not a junction approach).
    - turns: ``dir(?td) ∧ ¬dir(?fd) ∧ ¬canturn`` (the heading within 20° of the new direction)
      and ``in_lane``: a car that slid out of the turn has not turned as the plan needs.
    - any other (learned) operator: its PDDL effects.
    """
    if op.name == "goforward":
        src, dst, _, td = op.objects
        return Conjunction(
            frozenset({task.atom("at", dst.name), task.atom("dir", td.name)}),
            frozenset({task.atom("at", src.name)}),
        )
    if op.name in ("turnleft", "turnright"):
        effects = op.effects
        return Conjunction(effects.positive | {task.atom("in_lane")}, effects.negative)
    return op.effects


INITIATION_PREDICATES = ("at", "dir", "canturn")


def initiation_from_failure(state: State) -> Conjunction[Atom]:
    """I(s) of a learned executor: where the car was and which way it faced (§7.3: {l2, e})."""
    return Conjunction(frozenset(a for a in state.atoms if a.predicate.name in INITIATION_PREDICATES))
