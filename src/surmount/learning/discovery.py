"""Operator discovery (issue 11, stage 1): what the agent's own executors really do under a novelty.

The agent explores with the executors it has (:class:`CuriosityExplorer`: the applicable ground
operator whose last outcome is the least visited abstract state, untried ones first) and records
every transition. :func:`learn_specialised_domain` turns the transitions into a changed domain:

* the failed operator's lifted schema is **specialised** on the argument position that explains
  most (for *move*: the destination), one operator per object, e.g. ``move_to_activate(?from ?g)``;
* a specialisation's **surprising effects** are the lifted changes that held after every one of
  its successful applications and that the known schema does not predict (``move(?f, activate)``
  also deletes ``locked(door)``);
* its **contrasting preconditions** are the literals that held before every failed application and
  before no successful one (``move(?f, drop)`` needs ``¬locked(door)``), kept where a learned
  effect can bring them about (the rest are coincidences the planner could never fix).

Unlike :mod:`surmount.learning.strips_learner` (SAM), atoms over objects that are not arguments
(``locked(door)``, ``light_off``) are kept, as constants: they are exactly what a novelty changes.
Everything read here is what a robot senses (the detector's symbolic states), never a novelty.
"""

from __future__ import annotations

import itertools
import math
from collections import Counter
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from surmount.agent.transitions import Transition
from surmount.symbolic.atoms import Atom, Conjunction, LiftedAtom, Object, State, Variable
from surmount.symbolic.structs import Domain, GroundOperator, LiftedOperator, Task


def groundings(task: Task, name: str) -> list[GroundOperator]:
    """Every grounding of the lifted operator ``name`` over ``task``'s objects and constants."""
    op = task.domain.operator(name)
    objects = task.all_objects
    choices = [[o for o in objects if o.type.is_subtype_of(p.type)] for p in op.parameters]
    return [op.ground(combo) for combo in itertools.product(*choices)]


class CuriosityExplorer:
    """Count-based curiosity over abstract states (symbolic states the detector reports)."""

    def __init__(self, seed: int = 0):
        self.rng = np.random.default_rng(seed)
        self.visits: Counter[State] = Counter()
        self.decision_states: set[State] = set()
        self.tried: Counter[tuple[State, GroundOperator]] = Counter()
        self.outcome: dict[tuple[State, GroundOperator], State] = {}
        self.failed: Counter[tuple[State, GroundOperator]] = Counter()

    def choose(self, state: State, candidates: Sequence[GroundOperator]) -> GroundOperator | None:
        """The candidate whose known outcome is least visited (never-tried ones first)."""
        if not candidates:
            return None

        def score(op: GroundOperator) -> tuple[float, int, float]:
            seen = self.outcome.get((state, op))
            if seen is None:
                novelty = -1.0
            elif self.failed[(state, op)]:
                novelty = math.inf  # a failed option ends the exploration there: last resort
            else:
                novelty = float(self.visits[seen])
            return (novelty, self.tried[(state, op)], float(self.rng.random()))

        return min(candidates, key=score)

    def untried(self, state: State, candidates: Iterable[GroundOperator]) -> bool:
        return any(self.tried[(state, op)] == 0 for op in candidates)

    def observe(self, t: Transition) -> None:
        self.visits[t.state_after] += 1
        self.tried[(t.state_before, t.operator)] += 1
        self.outcome[(t.state_before, t.operator)] = t.state_after
        self.failed[(t.state_before, t.operator)] = 0 if t.succeeded else 1
        self.decision_states.add(t.state_before)
        if t.succeeded:
            self.decision_states.add(t.state_after)

    def frontier(self, candidates: Callable[[State], Iterable[GroundOperator]]) -> bool:
        """Whether some state the agent has decided in, or reached by a success, has an untried
        candidate (``candidates(state)``): if not, exploring with these executors is done."""
        return any(self.untried(s, candidates(s)) for s in self.decision_states)


# ---------------------------------------------------------------------- the specialised model


def _lift(atom: Atom, slots: dict[Object, Variable]) -> LiftedAtom:
    return LiftedAtom(atom.predicate, tuple(slots.get(o, o) for o in atom.objects))


def _slots(op: LiftedOperator, args: Sequence[Object], position: int) -> dict[Object, Variable]:
    slots: dict[Object, Variable] = {}
    for i, (p, o) in enumerate(zip(op.parameters, args, strict=True)):
        if i != position and o not in slots:
            slots[o] = p
    return slots


@dataclass(frozen=True)
class GroupModel:
    """What the transitions of one specialisation (operator, position, object) showed."""

    obj: Object
    add: frozenset[LiftedAtom]
    delete: frozenset[LiftedAtom]
    needs_true: frozenset[LiftedAtom]
    needs_false: frozenset[LiftedAtom]
    always_before: frozenset[LiftedAtom] = frozenset()
    """What held before every successful application."""
    support: frozenset[LiftedAtom] = frozenset()
    """Preconditions of the surprising effects (see :func:`specialise`)."""


def _group_model(
    op: LiftedOperator, position: int, obj: Object, transitions: Sequence[Transition]
) -> GroupModel:
    ok = [t for t in transitions if t.succeeded]
    bad = [t for t in transitions if not t.succeeded]

    def lifted(t: Transition, atoms: Iterable[Atom]) -> set[LiftedAtom]:
        slots = _slots(op, t.operator.objects, position)
        return {_lift(a, slots) for a in atoms}

    add: set[LiftedAtom] = set()
    dele: set[LiftedAtom] = set()
    for t in ok:
        gained, lost = t.state_after.diff(t.state_before)
        add |= lifted(t, gained)
        dele |= lifted(t, lost)
    # consistent with every success: an add holds after each, a delete after none (SAM's rule)
    add = {e for e in add if all(e in lifted(t, t.state_after.atoms) for t in ok)}
    dele = {e for e in dele if not any(e in lifted(t, t.state_after.atoms) for t in ok)}
    needs_true: set[LiftedAtom] = set()
    needs_false: set[LiftedAtom] = set()
    before_ok = [lifted(t, t.state_before.atoms) for t in ok]
    in_all_ok = set.intersection(*before_ok) if before_ok else set()
    if ok and bad:
        before_bad = [lifted(t, t.state_before.atoms) for t in bad]
        in_all_bad = set.intersection(*before_bad)
        needs_false = {a for a in in_all_bad if not any(a in s for s in before_ok)}
        needs_true = {a for a in in_all_ok if not any(a in s for s in before_bad)}
    return GroupModel(
        obj,
        frozenset(add),
        frozenset(dele),
        frozenset(needs_true),
        frozenset(needs_false),
        frozenset(in_all_ok),
    )


def _objects(atom: LiftedAtom) -> set[Object]:
    return {t for t in atom.terms if isinstance(t, Object)}


def _support(m: GroupModel, surprise: Iterable[LiftedAtom]) -> frozenset[LiftedAtom]:
    """SAM's safety where it matters: a surprising effect on an object that is not an argument
    (the held can arriving at ``drop``) keeps what always held of that object before (the can
    held), so the planner cannot use it without the circumstances it was seen in."""
    about = set().union(*(_objects(e) for e in surprise)) - {m.obj}
    return frozenset(a for a in m.always_before if _objects(a) & about)


def _bind(atom: LiftedAtom, var: Variable, obj: Object) -> LiftedAtom:
    return LiftedAtom(atom.predicate, tuple(obj if t == var else t for t in atom.terms))


@dataclass(frozen=True)
class Specialisation:
    """The failed operator's schema specialised on one argument position."""

    operator: str
    position: int
    models: tuple[GroupModel, ...]
    score: int

    def name_for(self, domain: Domain, obj: Object) -> str:
        param = domain.operator(self.operator).parameters[self.position]
        return f"{self.operator}_{param.name.lstrip('?')}_{obj.name}"


def _known(op: LiftedOperator, position: int, obj: Object) -> tuple[set, set, set, set]:
    var = op.parameters[position]
    pos = {_bind(a, var, obj) for a in op.precondition.positive}
    neg = {_bind(a, var, obj) for a in op.precondition.negative}
    add = {_bind(a, var, obj) for a in op.add_effects}
    dele = {_bind(a, var, obj) for a in op.delete_effects}
    return pos, neg, add, dele


def specialise(task: Task, name: str, transitions: Sequence[Transition], position: int) -> Specialisation:
    """The models of ``name`` specialised on argument ``position``, and how much they explain."""
    op = task.domain.operator(name)
    var = op.parameters[position]
    models = []
    for obj in (o for o in task.all_objects if o.type.is_subtype_of(var.type)):
        group = [t for t in transitions if t.operator.name == name and t.operator.objects[position] == obj]
        if not group:
            continue
        m = _group_model(op, position, obj, group)
        _, _, add, dele = _known(op, position, obj)
        surprise = (m.add - add) | (m.delete - dele)
        models.append(
            GroupModel(
                obj,
                m.add - add,
                m.delete - dele,
                m.needs_true,
                m.needs_false,
                m.always_before,
                _support(m, surprise),
            )
        )
    # effects every specialisation shares say nothing about the position (the can moves along)
    common_add = frozenset.intersection(*(m.add for m in models)) if len(models) > 1 else frozenset()
    common_del = frozenset.intersection(*(m.delete for m in models)) if len(models) > 1 else frozenset()
    score = sum(
        len(m.add - common_add) + len(m.delete - common_del) + 10 * len(m.needs_true | m.needs_false)
        for m in models
    )
    return Specialisation(name, position, tuple(models), score)


def learn_specialised_domain(
    task: Task, name: str, transitions: Sequence[Transition]
) -> tuple[Domain, Specialisation] | None:
    """The domain with ``name`` replaced by its best specialisation, or None if nothing was learned."""
    op = task.domain.operator(name)
    best = max(
        (specialise(task, name, transitions, i) for i in range(len(op.parameters))),
        key=lambda s: (s.score, s.position),
        default=None,
    )
    if best is None or best.score == 0:
        return None
    achievable_true = {a for m in best.models for a in m.add}
    achievable_false = {a for m in best.models for a in m.delete}
    var = op.parameters[best.position]
    by_obj = {m.obj: m for m in best.models}
    params = tuple(p for i, p in enumerate(op.parameters) if i != best.position)
    ops, constants = [], set(task.domain.constants)
    for obj in (o for o in task.all_objects if o.type.is_subtype_of(var.type)):
        pos, neg, add, dele = _known(op, best.position, obj)
        m = by_obj.get(obj)
        if m is not None:
            add |= m.add
            dele |= m.delete - m.add
            pos |= {a for a in m.needs_true if a in achievable_true} | m.support
            neg |= {a for a in m.needs_false if a in achievable_false}
        lifted = LiftedOperator(
            best.name_for(task.domain, obj),
            params,
            Conjunction(frozenset(pos), frozenset(neg)),
            frozenset(add),
            frozenset(dele - add),
            op.cost,
        )
        ops.append(lifted)
        constants |= lifted.constants()
    others = [o for o in task.domain.operators if o.name != name]
    domain = Domain(
        f"{task.domain.name}-learned",
        task.domain.types,
        task.domain.predicates,
        (*others, *ops),
        tuple(constants),
    )
    return domain, best


def unspecialise(spec: Specialisation, task: Task, op: GroundOperator) -> GroundOperator:
    """A plan step of the learned domain as ``task``'s own ground operator (for its executors)."""
    for obj in task.all_objects:
        if spec.name_for(task.domain, obj) == op.name:
            args = list(op.objects)
            args.insert(spec.position, obj)
            return task.ground_operator(spec.operator, *(a.name for a in args))
    return task.ground_operator(op.name, *(a.name for a in op.objects))
