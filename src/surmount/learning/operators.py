"""The lifted (numeric) operator learner of PRM&ICM (prior-work-notes §6.3).

On every abstract transition ``s -> s'`` of the grid state (``grid.py``) it learns one operator:

* **lifting**: objects marked generalisable become typed variables ``?<type><i>``, the others stay
  constants; when the failed transition's constraint *is* reached in ``s'`` the operator stays
  fully grounded (it is the very transition that broke the impasse);
* **preconditions**: every boolean of ``s`` with its value, and every fluent of ``s`` as an equality;
  when any boolean precondition exists only the "near" fluents (value <= 3 cells) are kept;
* **effects**: booleans that changed (add/delete); fluents that moved one cell (increase/decrease);
  fluents new in ``s'``, or that jumped by more than one cell, as assignments (the original drops
  jumps; an assignment keeps the planner from believing the value unchanged);
* **constraint** (the expected effect of the operator that failed under the novelty): when not
  reached in ``s'``, an operator with boolean effects gets ``f != v_pre`` on each constraint
  fluent, so it cannot reuse the failing situation; a purely numeric one keeps ``f = v_pre``;
* **cost**: the primitive steps of the transition + 5 per effect.

The operator is then **split** into one operator per effect and each part is integrated: an
identical operator keeps the cheaper cost; one with the same effect is **merged** with it when
their numeric preconditions are on the same fluents and within ``ray_of_merge = 3`` cells
(booleans intersected, numeric intervals joined), otherwise the weaker precondition wins.
"""

from __future__ import annotations

import functools
from collections.abc import Collection, Iterable
from dataclasses import dataclass, field, replace

from surmount.errors import ValidationError
from surmount.learning.grid import (
    ASSIGN,
    DECREASE,
    INCREASE,
    GridDomain,
    GridOperator,
    GridState,
    NumericCondition,
    NumericEffect,
)
from surmount.learning.grid_compile import compile_domain
from surmount.symbolic.atoms import Atom, Conjunction, LiftedAtom, Object, Variable
from surmount.symbolic.structs import Domain


@dataclass(frozen=True)
class LearnerConfig:
    """The learner's constants (§6.3, §10)."""

    ray_of_merge: int = 3
    """Numeric preconditions within this many cells of each other merge into one interval."""
    near_cells: int = 3
    """With boolean preconditions, only fluents at most this many cells keep an equality."""
    effect_cost: int = 5
    """Cost added per effect, on top of the transition's primitive steps."""
    assign_jumps: bool = True
    """Learn ``(assign f v)`` for a fluent that jumped by more than one cell (the original ignores it)."""


@dataclass(frozen=True)
class Constraint:
    """The failed operator's expected effect: what ``s'`` should have reached (§4, §6.3)."""

    true: frozenset[Atom] = frozenset()
    false: frozenset[Atom] = frozenset()
    values: tuple[tuple[Atom, int], ...] = ()

    def reached(self, state: GridState) -> bool:
        if not self.true <= state.true or self.false & state.true:
            return False
        return all(state.value(f) == v for f, v in self.values)


def learn_operator(
    before: GridState,
    after: GridState,
    generalisable: Collection[str],
    *,
    name: str = "a0",
    steps: int = 1,
    constraint: Constraint | None = None,
    config: LearnerConfig = LearnerConfig(),
) -> GridOperator | None:
    """The operator of one abstract transition, or None when nothing changed."""
    add, delete = after.true - before.true, before.true - after.true
    effects = _numeric_effects(before, after, config)
    if not (add or delete or effects):
        return None
    reached = constraint is not None and constraint.reached(after)
    conds = {f: NumericCondition.eq(f, v) for f, v in before.values}
    if before.true or before.false:
        conds = {f: c for f, c in conds.items() if c.lo <= config.near_cells}
    if constraint is not None and not reached:
        for f, _ in constraint.values:
            v = before.value(f)
            if v is not None:
                conds[f] = NumericCondition.ne(f, v) if (add or delete) else NumericCondition.eq(f, v)
    cost = steps + config.effect_cost * (len(add) + len(delete) + len(effects))
    lift = _Lifter(() if reached else generalisable)
    lift.number(
        o
        for atoms in (before.true, before.false, after.true, after.false, (f for f, _ in before.values))
        for a in atoms
        for o in a.objects
    )
    return _build(
        name,
        Conjunction(frozenset(map(lift, before.true)), frozenset(map(lift, before.false))),
        frozenset(lift.condition(c) for c in conds.values()),
        frozenset(map(lift, add)),
        frozenset(map(lift, delete)),
        frozenset(lift.effect(e) for e in effects),
        cost,
    )


def _numeric_effects(before: GridState, after: GridState, config: LearnerConfig) -> list[NumericEffect]:
    out = []
    for f, v2 in after.values:
        v1 = before.value(f)
        if v1 is None:
            out.append(NumericEffect(f, ASSIGN, v2))
        elif v2 - v1 == 1:
            out.append(NumericEffect(f, INCREASE))
        elif v2 - v1 == -1:
            out.append(NumericEffect(f, DECREASE))
        elif v2 != v1 and config.assign_jumps:
            out.append(NumericEffect(f, ASSIGN, v2))
    return out


class _Lifter:
    """Objects marked generalisable -> ``?<type><i>``, numbered per type in name order."""

    def __init__(self, generalisable: Collection[str]):
        self.generalisable = set(generalisable)
        self.table: dict[Object, Variable] = {}

    def number(self, objects: Iterable[Object]) -> None:
        """Number the generalisable ``objects`` by name (not in the order a set yields them, which
        changes with Python's hash seed and would rename variables from one process to the next)."""
        for o in sorted(set(objects), key=lambda o: o.name):
            self.term(o)

    def term(self, o):
        if isinstance(o, Variable) or o.name not in self.generalisable:
            return o
        if o not in self.table:
            i = sum(1 for v in self.table.values() if v.type == o.type)
            self.table[o] = Variable(f"?{o.type.name}{i}", o.type)
        return self.table[o]

    def __call__(self, atom: Atom | LiftedAtom) -> LiftedAtom:
        terms = atom.objects if isinstance(atom, Atom) else atom.terms
        return LiftedAtom(atom.predicate, tuple(self.term(t) for t in terms))

    def condition(self, c: NumericCondition) -> NumericCondition:
        return replace(c, fluent=self(c.fluent))

    def effect(self, e: NumericEffect) -> NumericEffect:
        return replace(e, fluent=self(e.fluent))


def _build(name, pre, numeric_pre, add, delete, numeric_eff, cost) -> GridOperator:
    """A grid operator whose parameters are exactly the variables it uses, in a stable order."""
    ordered: list[Variable] = []
    for atoms in (
        sorted(add | delete, key=str),
        sorted((e.fluent for e in numeric_eff), key=str),
        sorted(pre.positive | pre.negative, key=str),
        sorted((c.fluent for c in numeric_pre), key=str),
    ):
        for a in atoms:
            for t in a.terms:
                if isinstance(t, Variable) and t not in ordered:
                    ordered.append(t)
    return GridOperator(name, tuple(ordered), pre, numeric_pre, add, delete, numeric_eff, cost)


def split_operator(op: GridOperator) -> list[GridOperator]:
    """One operator per effect, each keeping the whole precondition and only its own variables."""
    parts: list[tuple[frozenset, frozenset, frozenset]] = []
    parts += [(frozenset({a}), frozenset(), frozenset()) for a in sorted(op.add_effects, key=str)]
    parts += [(frozenset(), frozenset({a}), frozenset()) for a in sorted(op.delete_effects, key=str)]
    parts += [
        (frozenset(), frozenset(), frozenset({e}))
        for e in sorted(op.numeric_effects, key=lambda e: e.to_pddl())
    ]
    return [
        _build(f"{op.name}_{k}", op.precondition, op.numeric_precondition, add, dele, num, op.cost)
        for k, (add, dele, num) in enumerate(parts)
    ]


# ------------------------------------------------------------------------------- comparing operators


def _masked(atom: Atom | LiftedAtom) -> tuple:
    """Sort key up to variable names; ties (``at(?r, ?l0)`` and ``at(?r, ?l1)``) broken by the text,
    not left to the order a set yields them in, which changes with Python's hash seed."""
    terms = atom.terms if isinstance(atom, LiftedAtom) else atom.objects
    return (
        atom.predicate.name,
        tuple(t.type.name if isinstance(t, Variable) else t.name for t in terms),
        str(atom),
    )


@functools.lru_cache(maxsize=8192)  # called for every stored operator on every new one
def canonical(op: GridOperator) -> GridOperator:
    """``op`` with its variables renamed ``?v0, ?v1 ..`` by first use (effects first), name and cost blanked.

    Two operators learned from different groundings of the same transition have equal canonical forms.
    """
    order: list[Variable] = []
    sections: list[list[Atom | LiftedAtom]] = [
        sorted(op.add_effects, key=_masked),
        sorted(op.delete_effects, key=_masked),
        sorted((e.fluent for e in op.numeric_effects), key=_masked),
        sorted(op.precondition.positive, key=_masked),
        sorted(op.precondition.negative, key=_masked),
        sorted((c.fluent for c in op.numeric_precondition), key=_masked),
    ]
    for atoms in sections:
        for a in atoms:
            for t in a.terms if isinstance(a, LiftedAtom) else ():
                if isinstance(t, Variable) and t not in order:
                    order.append(t)
    ren = {v: Variable(f"?v{i}", v.type) for i, v in enumerate(order)}
    return rename(op, ren, name="_", cost=0)


def rename(
    op: GridOperator, ren: dict[Variable, Variable], *, name: str | None = None, cost: int | None = None
) -> GridOperator:
    """``op`` with variables substituted by ``ren``."""

    def a(x: LiftedAtom) -> LiftedAtom:
        return LiftedAtom(
            x.predicate, tuple(ren.get(t, t) if isinstance(t, Variable) else t for t in x.terms)
        )

    return GridOperator(
        op.name if name is None else name,
        tuple(ren.get(p, p) for p in op.parameters),
        Conjunction(frozenset(map(a, op.precondition.positive)), frozenset(map(a, op.precondition.negative))),
        frozenset(replace(c, fluent=a(c.fluent)) for c in op.numeric_precondition),  # type: ignore[arg-type]
        frozenset(map(a, op.add_effects)),
        frozenset(map(a, op.delete_effects)),
        frozenset(replace(e, fluent=a(e.fluent)) for e in op.numeric_effects),  # type: ignore[arg-type]
        op.cost if cost is None else cost,
    )


def _effect_key(op: GridOperator) -> tuple:
    """The canonical effects, kept on the operator: the learner compares every new operator with
    every stored one."""
    key = op.__dict__.get("_effect_key")
    if key is None:
        c = canonical(op)
        key = op.__dict__["_effect_key"] = (c.add_effects, c.delete_effects, c.numeric_effects)
    return key


def _numeric_by_fluent(op: GridOperator) -> dict[tuple, NumericCondition]:
    return {(c.fluent, c.negated): c for c in op.numeric_precondition}


def merge_operators(a: GridOperator, b: GridOperator, ray_of_merge: int = 3) -> GridOperator | None:
    """The merge of two operators with the same effects, or None when they are not compatible (§6.3).

    Compatible: the same effects and numeric preconditions on the same fluents, each pair within
    ``ray_of_merge`` cells (negated ones identical). The merge keeps the booleans both require and
    the interval spanning both numeric conditions; it keeps ``b``'s name and the cheaper cost.
    """
    ca, cb = canonical(a), canonical(b)
    if (ca.add_effects, ca.delete_effects, ca.numeric_effects) != (
        cb.add_effects,
        cb.delete_effects,
        cb.numeric_effects,
    ):
        return None
    na, nb = _numeric_by_fluent(ca), _numeric_by_fluent(cb)
    if na.keys() != nb.keys():
        return None
    merged = set()
    for key, x in na.items():
        y = nb[key]
        if x.negated and x != y:
            return None
        if max(x.lo, y.lo) - min(x.hi, y.hi) > ray_of_merge:
            return None
        merged.add(x if x.negated else NumericCondition(x.fluent, min(x.lo, y.lo), max(x.hi, y.hi)))
    pre = Conjunction(
        ca.precondition.positive & cb.precondition.positive,
        ca.precondition.negative & cb.precondition.negative,
    )
    return _build(
        b.name,
        pre,
        frozenset(merged),
        ca.add_effects,
        ca.delete_effects,
        ca.numeric_effects,
        min(a.cost, b.cost),
    )


def weaker(a: GridOperator, b: GridOperator) -> bool:
    """True when ``a``'s precondition is contained in ``b``'s (``a`` applies wherever ``b`` does)."""
    ca, cb = canonical(a), canonical(b)
    return (
        ca.precondition.positive <= cb.precondition.positive
        and ca.precondition.negative <= cb.precondition.negative
        and ca.numeric_precondition <= cb.numeric_precondition
    )


# ----------------------------------------------------------------------------------- the learner


@dataclass
class LiftedOperatorLearner:
    """Learns, splits and merges operators from abstract transitions (§6.3); the agent owns one.

    ``signature`` gives the types, predicates, fluents and constants (its operators are ignored);
    ``generalisable`` names the objects to lift (Pick&Place: pick, drop, gripper; §3.1).
    """

    signature: GridDomain
    generalisable: frozenset[str]
    config: LearnerConfig = field(default_factory=LearnerConfig)
    operators: dict[str, GridOperator] = field(default_factory=dict)
    _seen: set[tuple[GridState, GridState]] = field(default_factory=set)
    _counter: int = 0

    def observe(
        self, before: GridState, after: GridState, steps: int = 1, constraint: Constraint | None = None
    ) -> list[str]:
        """Learn from one abstract transition; the names of the operators added or changed."""
        if steps < 0:
            raise ValidationError(f"steps must be >= 0, got {steps}")
        if before == after or (before, after) in self._seen:
            return []
        self._seen.add((before, after))
        op = learn_operator(
            before,
            after,
            self.generalisable,
            name=f"a{self._counter}",
            steps=steps,
            constraint=constraint,
            config=self.config,
        )
        self._counter += 1
        if op is None:
            return []
        changed = []
        for part in split_operator(op):
            name = self._integrate(part)
            if name is not None:
                changed.append(name)
        return changed

    def _integrate(self, new: GridOperator) -> str | None:
        key = _effect_key(new)
        same_effect = [b for b in self.operators.values() if _effect_key(b) == key]
        cnew = replace(canonical(new), cost=0)
        for b in same_effect:
            if replace(canonical(b), cost=0) == cnew:  # identical up to renaming: keep the cheaper
                if new.cost < b.cost:
                    self.operators[b.name] = replace(b, cost=new.cost)
                    return b.name
                return None
        for b in same_effect:
            merged = merge_operators(new, b, self.config.ray_of_merge)
            if merged is not None:
                self.operators[b.name] = merged
                return b.name
            if weaker(b, new):
                return None
            if weaker(new, b):
                del self.operators[b.name]
                self.operators[new.name] = new
                return new.name
        self.operators[new.name] = new
        return new.name

    def domain(self) -> GridDomain:
        """The learned grid domain (the signature's constants plus every constant an operator kept)."""
        consts = {*self.signature.constants, *(c for op in self.operators.values() for c in op.constants())}
        return replace(
            self.signature, constants=tuple(sorted(consts)), operators=tuple(self.operators.values())
        )

    def strips_domain(self, max_cells: int) -> Domain:
        """The learned domain as plain STRIPS (``grid_compile``; no cells when there are no fluents)."""
        return compile_domain(self.domain(), max_cells)


@dataclass
class AbstractTransitionTracker:
    """Counts primitive steps and hands each abstract state change to the learner (§6.3's loop)."""

    learner: LiftedOperatorLearner
    state: GridState | None = None
    steps: int = 0

    def step(self, state: GridState, constraint: Constraint | None = None) -> list[str]:
        """Call once per environment step with the current grid state."""
        self.steps += 1
        if self.state is None:
            self.state, self.steps = state, 0
            return []
        if state == self.state:
            return []
        changed = self.learner.observe(self.state, state, self.steps, constraint)
        self.state, self.steps = state, 0
        return changed

    def reset(self, state: GridState | None = None) -> None:
        self.state, self.steps = state, 0


def grid_states_from_closed_world(states: Iterable[frozenset[Atom]]) -> list[GridState]:
    """Closed-world boolean states as grid states with explicit falses over every atom seen."""
    states = list(states)
    universe = frozenset().union(*states) if states else frozenset()
    return [GridState(s, universe - s) for s in states]
