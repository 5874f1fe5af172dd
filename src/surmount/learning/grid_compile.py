"""Compile the bounded integer grid to plain STRIPS, so pyperplan and Fast Downward plan on it.

Metric-FF, which the original used for its numeric domain (§3.5, §6.4), is not available (Q14).
Because every fluent is an integer in ``[0, max_cells]`` that moves one cell at a time, the grid
compiles exactly: cells become constants ``cell0 .. cellN`` of type ``cell`` with the static
successor relation ``(cell-next cellI cellI+1)``, and a fluent ``f(x..)`` becomes a predicate
``f(x.., c)`` that holds for exactly one cell. Then

* ``(= f v)``            -> ``(f x.. cellV)``;  ``f != v`` -> ``(not (f x.. cellV))``;
* ``lo <= f <= hi``      -> ``(f x.. ?r) (cell-in-LO-HI ?r)`` with a static unary range predicate;
* ``(increase f 1)``     -> ``(f x.. ?a) (cell-next ?a ?b)``, add ``(f x.. ?b)``, delete ``(f x.. ?a)``;
* ``(decrease f 1)``     -> the same with ``(cell-next ?b ?a)``;
* ``(assign f v)``       -> ``(f x.. ?a)``, delete it, add ``(f x.. cellV)``;
* an effect on a fluent the precondition fixes (``= f v``) moves between the two fixed cells.

An increase at ``max_cells`` has no successor and so is not applicable, as in the numeric
semantics of ``grid.py``; the two give the same plans (tests/learning/test_grid.py).
"""

from __future__ import annotations

from dataclasses import dataclass

from surmount.errors import ValidationError
from surmount.learning.grid import (
    ASSIGN,
    INCREASE,
    GridDomain,
    GridOperator,
    GridTask,
    GroundGridOperator,
    NumericCondition,
)
from surmount.symbolic.atoms import (
    OBJECT,
    Atom,
    Conjunction,
    LiftedAtom,
    Object,
    Predicate,
    State,
    Type,
    Variable,
)
from surmount.symbolic.structs import Domain, GroundOperator, LiftedOperator, Task

CELL = Type("cell", OBJECT)
NEXT = Predicate("cell-next", (CELL, CELL))


def cell(i: int) -> Object:
    """The constant of cell ``i``."""
    return Object(f"cell{i}", CELL)


def _range_predicate(lo: int, hi: int) -> Predicate:
    return Predicate(f"cell-in-{lo}-{hi}", (CELL,))


@dataclass(frozen=True)
class CompiledGrid:
    """A grid task compiled to STRIPS, with the map back to grid operators."""

    source: GridTask
    task: Task

    def decode_plan(
        self, plan: tuple[GroundOperator, ...] | list[GroundOperator]
    ) -> tuple[GroundGridOperator, ...]:
        """The grid operators of a compiled plan (the cell arguments, appended last, are dropped)."""
        ops = {op.name: op for op in self.source.domain.operators}
        out = []
        for step in plan:
            op = ops[step.name]
            out.append(op.ground(step.objects[: len(op.parameters)]))
        return tuple(out)


def compile_domain(domain: GridDomain, max_cells: int, ranges: set[tuple[int, int]] | None = None) -> Domain:
    """The STRIPS domain of a grid domain with cells ``0 .. max_cells``."""
    fl = {f.name: Predicate(f.name, (*f.types, CELL)) for f in domain.fluents}
    ops = [_compile_operator(op, fl, max_cells) for op in domain.operators]
    if not domain.fluents:  # a boolean domain: no cells at all, the operators are plain STRIPS
        return Domain(domain.name, domain.types, domain.predicates, tuple(ops), domain.constants)
    ranges = set(ranges or set()) | _ranges(domain)
    preds = [*domain.predicates, *fl.values(), NEXT, *(_range_predicate(lo, hi) for lo, hi in ranges)]
    consts = [*domain.constants, *(cell(i) for i in range(max_cells + 1))]
    return Domain(f"{domain.name}-grid", (*domain.types, CELL), tuple(preds), tuple(ops), tuple(consts))


def compile_task(task: GridTask) -> CompiledGrid:
    """Compile a grid task (domain, initial values, numeric goal) to a STRIPS :class:`Task`."""
    domain = compile_domain(
        task.domain, task.max_cells, {(c.lo, c.hi) for c in task.numeric_goal if c.lo < c.hi}
    )
    fl = {p.name: p for p in domain.predicates if p.name in {f.name for f in task.domain.fluents}}
    statics = {NEXT(cell(i), cell(i + 1)) for i in range(task.max_cells)} if task.domain.fluents else set()
    for p in domain.predicates:
        if p.name.startswith("cell-in-"):
            lo, hi = (int(x) for x in p.name.split("-")[2:])
            statics |= {p(cell(i)) for i in range(lo, min(hi, task.max_cells) + 1)}
    init = frozenset(task.init.true) | _fluent_atoms(fl, task.init) | statics
    pos, neg = set(task.goal.positive), set(task.goal.negative)
    for c in task.numeric_goal:
        if c.lo != c.hi:
            raise ValidationError(f"a range goal on {c.fluent} is not supported; use an equality")
        assert isinstance(c.fluent, Atom), f"a goal is ground, got {c.fluent}"
        (neg if c.negated else pos).add(_fluent_atom(fl, c.fluent, c.lo))
    compiled = Task(domain, task.objects, State(init), Conjunction(frozenset(pos), frozenset(neg)), task.name)
    return CompiledGrid(task, compiled)


def _ranges(domain: GridDomain) -> set[tuple[int, int]]:
    return {(c.lo, c.hi) for op in domain.operators for c in op.numeric_precondition if c.lo < c.hi}


def _fluent_atom(fl: dict[str, Predicate], fluent: Atom, value: int) -> Atom:
    return fl[fluent.predicate.name](*fluent.objects, cell(value))


def _fluent_atoms(fl: dict[str, Predicate], state) -> frozenset[Atom]:
    return frozenset(_fluent_atom(fl, f, v) for f, v in state.values)


def _lift(fl: dict[str, Predicate], fluent: Atom | LiftedAtom, c) -> LiftedAtom:
    terms = fluent.terms if isinstance(fluent, LiftedAtom) else fluent.objects
    return LiftedAtom(fl[fluent.predicate.name], (*terms, c))


def _compile_operator(op: GridOperator, fl: dict[str, Predicate], max_cells: int) -> LiftedOperator:
    pos, neg = set(op.precondition.positive), set(op.precondition.negative)
    add, dele = set(op.add_effects), set(op.delete_effects)
    cells: list[Variable] = []

    def fresh(prefix: str) -> Variable:
        v = Variable(f"?{prefix}{len(cells)}", CELL)
        cells.append(v)
        return v

    for c in sorted(op.numeric_precondition, key=lambda c: c.to_pddl()):
        _compile_condition(c, fl, pos, neg, fresh, max_cells)
    known = {c.fluent: c.lo for c in op.numeric_precondition if c.lo == c.hi and not c.negated}
    for e in sorted(op.numeric_effects, key=lambda e: e.to_pddl()):
        step = {INCREASE: 1, ASSIGN: 0}.get(e.kind, -1)
        v = known.get(e.fluent)
        if v is not None and 0 <= v + step <= max_cells:
            # The value is known: the move is between two fixed cells, no cell parameters needed.
            a: Variable | Object = cell(v)
            target: Variable | Object = cell(e.value if e.kind == ASSIGN else v + step)
        else:
            a = fresh("from")
            pos.add(_lift(fl, e.fluent, a))
            if e.kind == ASSIGN:
                target = cell(e.value)
            else:
                target = fresh("to")
                pos.add(NEXT.lifted(a, target) if e.kind == INCREASE else NEXT.lifted(target, a))
        dele.add(_lift(fl, e.fluent, a))
        add.add(_lift(fl, e.fluent, target))
    return LiftedOperator(
        op.name,
        (*op.parameters, *cells),
        Conjunction(frozenset(pos), frozenset(neg)),
        frozenset(add),
        frozenset(dele),
        op.cost,
    )


def _compile_condition(c: NumericCondition, fl, pos: set, neg: set, fresh, max_cells: int) -> None:
    if c.lo > max_cells:
        raise ValidationError(f"condition on {c.fluent} needs value {c.lo} > max_cells {max_cells}")
    if c.lo == c.hi:
        (neg if c.negated else pos).add(_lift(fl, c.fluent, cell(c.lo)))
        return
    r = fresh("r")
    pos.add(_lift(fl, c.fluent, r))
    pos.add(_range_predicate(c.lo, c.hi).lifted(r))
