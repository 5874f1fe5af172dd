"""Grounding: from a task's operator schemas to the ground operators that can ever apply.

Two standard prunings keep grounding cheap on IPC-sized tasks: candidates for each parameter are
joined against the static facts (predicates no effect changes) of the initial state as soon as a
static precondition mentions it, and only operators reachable in the delete relaxation from the
initial state are kept.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterator

from surmount.symbolic.atoms import Atom, LiftedAtom, Object, Predicate, Variable
from surmount.symbolic.structs import GroundOperator, LiftedOperator, Task


def static_predicates(task: Task) -> frozenset[Predicate]:
    """Predicates that no operator adds or deletes."""
    changed = {a.predicate for op in task.domain.operators for a in (*op.add_effects, *op.delete_effects)}
    return frozenset(p for p in task.domain.predicates if p not in changed)


_CONSISTENT: dict[tuple, list[GroundOperator]] = {}
"""The static-consistent ground operators per (domain, objects, static facts): tasks of one map
differ in their start and goal only (Driving: 0.16 s a task on its 10-location town, 5 % of an
episode's wall time)."""
CACHE_SIZE = 32


def ground_task(task: Task, *, prune_unreachable: bool = True) -> tuple[GroundOperator, ...]:
    """All ground operators of ``task`` consistent with its static facts (and relaxed-reachable)."""
    statics = static_predicates(task)
    static_facts = frozenset(a for a in task.init.atoms if a.predicate in statics)
    key = (task.domain, task.all_objects, static_facts)
    ops = _CONSISTENT.get(key)  # a list, never changed: a cached one is shared
    if ops is None:
        facts: dict[Predicate, list[tuple[Object, ...]]] = defaultdict(list)
        for atom in static_facts:
            facts[atom.predicate].append(atom.objects)
        ops = [g for op in task.domain.operators for g in _ground_schema(op, task, statics, facts)]
        if len(_CONSISTENT) >= CACHE_SIZE:
            _CONSISTENT.pop(next(iter(_CONSISTENT)))
        _CONSISTENT[key] = ops
    if prune_unreachable:
        ops = _relaxed_reachable(ops, task.init.atoms)
    return tuple(sorted(ops, key=str))


def _ground_schema(
    op: LiftedOperator, task: Task, statics: frozenset[Predicate], facts
) -> Iterator[GroundOperator]:
    init = task.init.atoms
    static_pos = [a for a in op.precondition.positive if a.predicate in statics]
    static_neg = [a for a in op.precondition.negative if a.predicate in statics]
    binding: dict[Variable, Object] = {}

    def candidates(param: Variable) -> list[Object]:
        objs = [o for o in task.all_objects if o.type.is_subtype_of(param.type)]
        for atom in static_pos:
            if param not in atom.terms:
                continue
            allowed = set()
            for fact in facts.get(atom.predicate, ()):
                value = _match(atom, fact, binding, param)
                if value is not None:
                    allowed.add(value)
            objs = [o for o in objs if o in allowed]
        return objs

    def consistent() -> bool:
        for atom, positive in [*((a, True) for a in static_pos), *((a, False) for a in static_neg)]:
            if atom.variables <= binding.keys() and (_bind(atom, binding) in init) != positive:
                return False
        return True

    def extend(i: int) -> Iterator[tuple[Object, ...]]:
        if i == len(op.parameters):
            yield tuple(binding[p] for p in op.parameters)
            return
        param = op.parameters[i]
        for obj in candidates(param):
            binding[param] = obj
            if consistent():
                yield from extend(i + 1)
        binding.pop(param, None)

    if not consistent():
        return
    for objects in extend(0):
        ground = op.ground(objects)
        if not ground.precondition.contradictory:
            yield ground


def _match(atom: LiftedAtom, fact: tuple[Object, ...], binding: dict, param: Variable) -> Object | None:
    """The value of ``param`` if ``fact`` agrees with ``atom`` on every bound term, else None."""
    value = None
    for term, obj in zip(atom.terms, fact, strict=True):
        if term == param:
            if value is not None and value != obj:
                return None
            value = obj
        elif isinstance(term, Variable):
            if term in binding and binding[term] != obj:
                return None
        elif term != obj:
            return None
    return value


def _bind(atom: LiftedAtom, binding: dict) -> Atom:
    # Bypass Atom validation in the inner loop: the binding is type-correct by construction.
    objs = tuple(binding[t] if isinstance(t, Variable) else t for t in atom.terms)
    out = object.__new__(Atom)
    object.__setattr__(out, "predicate", atom.predicate)
    object.__setattr__(out, "objects", objs)
    return out


def _relaxed_reachable(ops: list[GroundOperator], init: frozenset[Atom]) -> list[GroundOperator]:
    reached = set(init)
    pending = list(ops)
    kept: list[GroundOperator] = []
    changed = True
    while changed:
        changed = False
        rest = []
        for op in pending:
            if op.precondition.positive <= reached:
                kept.append(op)
                if not op.add_effects <= reached:
                    reached |= op.add_effects
                    changed = True
            else:
                rest.append(op)
        pending = rest
    return kept
