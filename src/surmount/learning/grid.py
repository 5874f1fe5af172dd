"""The numeric grid abstraction of PRM&ICM (prior-work-notes §3.5) and its operator semantics.

A grid state holds boolean atoms (with explicit values, as the detector reports them) and integer
*fluents*: a distance in metres becomes ``int(distance // cell_m)`` cells with ``cell_m = 0.05``,
capped at ``max_cells`` (the detector's ``max_distance = 10 m`` over ``grid_size = 200``). Fluent
symbols reuse :class:`Predicate` and their terms :class:`Atom` / :class:`LiftedAtom` (same shape:
a name over typed arguments). Values are bounded, ``0 <= v <= max_cells``; an increase at the
bound or a decrease at 0 is not applicable, which is what makes the STRIPS compilation of
``grid_compile`` exact.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property

from surmount.errors import ValidationError
from surmount.symbolic.atoms import (
    Atom,
    Conjunction,
    LiftedAtom,
    Object,
    Predicate,
    Type,
    Variable,
    cached_hash,
)

INCREASE, DECREASE, ASSIGN = "increase", "decrease", "assign"


@dataclass(frozen=True)
class GridConfig:
    """How distances become cells (§3.5)."""

    cell_m: float = 0.05
    """Cell size in metres: ``max_distance / grid_size`` = 10 m / 200."""
    max_cells: int = 200
    """Upper bound of every fluent (a masked or far distance reads as this)."""

    def __post_init__(self) -> None:
        if not self.cell_m > 0:
            raise ValidationError(f"cell_m must be > 0, got {self.cell_m}")
        if self.max_cells < 1:
            raise ValidationError(f"max_cells must be >= 1, got {self.max_cells}")

    def to_cells(self, distance_m: float) -> int:
        """``int(distance // cell_m)``, clipped to ``[0, max_cells]``."""
        return max(0, min(self.max_cells, int(distance_m // self.cell_m)))


@dataclass(frozen=True)
class GridState:
    """An abstract state: boolean atoms that hold, those known false, and fluent values in cells."""

    true: frozenset[Atom] = frozenset()
    false: frozenset[Atom] = frozenset()
    values: tuple[tuple[Atom, int], ...] = ()

    def __post_init__(self) -> None:
        if self.true & self.false:
            raise ValidationError(f"atoms both true and false: {sorted(map(str, self.true & self.false))}")
        object.__setattr__(self, "values", tuple(sorted(dict(self.values).items())))

    @classmethod
    def _trusted(
        cls, true: frozenset[Atom], false: frozenset[Atom], values: tuple[tuple[Atom, int], ...]
    ) -> GridState:
        """A state built from parts already valid and sorted (a search's successors): no checks."""
        state = object.__new__(cls)
        object.__setattr__(state, "true", true)
        object.__setattr__(state, "false", false)
        object.__setattr__(state, "values", values)
        return state

    @classmethod
    def of(
        cls,
        true: Iterable[Atom] = (),
        false: Iterable[Atom] = (),
        values: Mapping[Atom, int] | None = None,
    ) -> GridState:
        return cls(frozenset(true), frozenset(false), tuple((values or {}).items()))

    @cached_property
    def value_of(self) -> dict[Atom, int]:
        return dict(self.values)

    def value(self, fluent: Atom) -> int | None:
        return self.value_of.get(fluent)

    def literals(self) -> list[str]:
        """PDDL text, sorted: booleans that hold, then ``(= (f ...) v)``."""
        return sorted(str(a) for a in self.true) + [f"(= {f} {v})" for f, v in self.values]

    def __str__(self) -> str:
        return "{" + ", ".join(self.literals()) + "}"


Term = Atom | LiftedAtom


@dataclass(frozen=True, order=True)
class NumericCondition:
    """``lo <= f <= hi`` (``(= f v)`` when lo == hi); ``negated`` gives ``f != v`` (§6.3 constraint)."""

    fluent: Atom | LiftedAtom
    lo: int
    hi: int
    negated: bool = False

    def __post_init__(self) -> None:
        if self.lo > self.hi:
            raise ValidationError(f"numeric condition on {self.fluent}: lo {self.lo} > hi {self.hi}")
        if self.negated and self.lo != self.hi:
            raise ValidationError(
                f"only an equality can be negated ({self.fluent} in [{self.lo}, {self.hi}])"
            )

    @classmethod
    def eq(cls, fluent: Atom | LiftedAtom, value: int) -> NumericCondition:
        return cls(fluent, value, value)

    @classmethod
    def ne(cls, fluent: Atom | LiftedAtom, value: int) -> NumericCondition:
        return cls(fluent, value, value, True)

    def holds(self, value: int | None) -> bool:
        if value is None:
            return False
        inside = self.lo <= value <= self.hi
        return not inside if self.negated else inside

    def ground(self, binding: Mapping[Variable, Object]) -> NumericCondition:
        f = self.fluent
        return NumericCondition(
            f.ground(binding) if isinstance(f, LiftedAtom) else f, self.lo, self.hi, self.negated
        )

    def to_pddl(self) -> str:
        f = _fexpr(self.fluent)
        if self.negated:
            return f"(or (> {f} {self.lo}) (< {f} {self.lo}))"
        if self.lo == self.hi:
            return f"(= {f} {self.lo})"
        return f"(>= {f} {self.lo}) (<= {f} {self.hi})"


@dataclass(frozen=True, order=True)
class NumericEffect:
    """``(increase f 1)``, ``(decrease f 1)`` or ``(assign f v)``."""

    fluent: Atom | LiftedAtom
    kind: str
    value: int = 1

    def __post_init__(self) -> None:
        if self.kind not in (INCREASE, DECREASE, ASSIGN):
            raise ValidationError(f"numeric effect kind {self.kind!r}; expected increase, decrease or assign")
        if self.kind != ASSIGN and self.value != 1:
            raise ValidationError(f"grid {self.kind} effects move one cell, got {self.value}")

    def ground(self, binding: Mapping[Variable, Object]) -> NumericEffect:
        f = self.fluent
        return NumericEffect(f.ground(binding) if isinstance(f, LiftedAtom) else f, self.kind, self.value)

    def apply(self, value: int | None, max_cells: int) -> int | None:
        """The new value, or None when the move leaves ``[0, max_cells]`` (not applicable)."""
        if self.kind == ASSIGN:
            return self.value
        if value is None:
            return None
        new = value + 1 if self.kind == INCREASE else value - 1
        return new if 0 <= new <= max_cells else None

    def to_pddl(self) -> str:
        return f"({self.kind} {_fexpr(self.fluent)} {self.value})"


def _fexpr(f: Atom | LiftedAtom) -> str:
    return str(f)


def _terms(atom: Atom | LiftedAtom) -> tuple:
    return atom.objects if isinstance(atom, Atom) else atom.terms


@dataclass(frozen=True)
class GridOperator:
    """A learned operator on the grid: boolean and numeric preconditions, add/delete and ±1 effects."""

    name: str
    parameters: tuple[Variable, ...]
    precondition: Conjunction[LiftedAtom] = field(default_factory=Conjunction)
    numeric_precondition: frozenset[NumericCondition] = frozenset()
    add_effects: frozenset[LiftedAtom] = frozenset()
    delete_effects: frozenset[LiftedAtom] = frozenset()
    numeric_effects: frozenset[NumericEffect] = frozenset()
    cost: int = 1

    def __post_init__(self) -> None:
        used = self.used_variables()
        missing = used - set(self.parameters)
        if missing:
            raise ValidationError(
                f"operator {self.name!r} uses {', '.join(sorted(v.name for v in missing))}, not parameters"
            )
        if self.cost < 0:
            raise ValidationError(f"operator {self.name!r} has a negative cost {self.cost}")
        fluents = [e.fluent for e in self.numeric_effects]
        if len(set(fluents)) != len(fluents):
            raise ValidationError(f"operator {self.name!r} changes one fluent twice")

    def __hash__(self) -> int:
        return cached_hash(
            self,
            (
                self.name,
                self.parameters,
                self.precondition,
                self.numeric_precondition,
                self.add_effects,
                self.delete_effects,
                self.numeric_effects,
                self.cost,
            ),
        )

    def __getstate__(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k != "_hash"}

    def lifted_terms(self) -> list[LiftedAtom]:
        out: list = [*self.precondition.positive, *self.precondition.negative, *self.add_effects]
        out += [*self.delete_effects, *(c.fluent for c in self.numeric_precondition)]
        out += [e.fluent for e in self.numeric_effects]
        return out

    def used_variables(self) -> set[Variable]:
        return {t for a in self.lifted_terms() for t in _terms(a) if isinstance(t, Variable)}

    def constants(self) -> set[Object]:
        return {t for a in self.lifted_terms() for t in _terms(a) if isinstance(t, Object)}

    def ground(self, objects: Iterable[Object]) -> GroundGridOperator:
        objs = tuple(objects)
        if len(objs) != len(self.parameters):
            raise ValidationError(
                f"operator {self.name!r} takes {len(self.parameters)} argument(s), got {len(objs)}"
            )
        b = dict(zip(self.parameters, objs, strict=True))
        return GroundGridOperator(
            self,
            objs,
            self.precondition.ground(b),
            frozenset(c.ground(b) for c in self.numeric_precondition),
            frozenset(a.ground(b) for a in self.add_effects),
            frozenset(a.ground(b) for a in self.delete_effects),
            frozenset(e.ground(b) for e in self.numeric_effects),
        )

    def to_pddl(self) -> str:
        """The operator in PDDL 2.1 (numeric fluents, as Metric-FF reads it; §6.3)."""
        params = " ".join(f"{p.name} - {p.type}" for p in self.parameters)
        pre = self.precondition.literals() + [
            c.to_pddl() for c in sorted(self.numeric_precondition, key=lambda c: c.to_pddl())
        ]
        eff = sorted(str(a) for a in self.add_effects) + sorted(f"(not {a})" for a in self.delete_effects)
        eff += [e.to_pddl() for e in sorted(self.numeric_effects, key=lambda e: e.to_pddl())] + [
            f"(increase (total-cost) {self.cost})"
        ]
        return (
            f"(:action {self.name}\n  :parameters ({params})\n  :precondition (and {' '.join(pre)})\n"
            f"  :effect (and {' '.join(eff)}))"
        )


@dataclass(frozen=True)
class GroundGridOperator:
    """A grid operator with its parameters bound."""

    lifted: GridOperator
    objects: tuple[Object, ...]
    precondition: Conjunction[Atom]
    numeric_precondition: frozenset[NumericCondition]
    add_effects: frozenset[Atom]
    delete_effects: frozenset[Atom]
    numeric_effects: frozenset[NumericEffect]

    @property
    def name(self) -> str:
        return self.lifted.name

    @property
    def cost(self) -> int:
        return self.lifted.cost

    def applicable(self, state: GridState, max_cells: int) -> bool:
        """Booleans hold (closed world on ``state.true``), numeric conditions hold, moves stay in bounds."""
        if not self.precondition.positive <= state.true or self.precondition.negative & state.true:
            return False
        values = state.value_of
        if not all(c.holds(values.get(c.fluent)) for c in self.numeric_precondition):  # type: ignore[arg-type]
            return False
        return all(e.apply(values.get(e.fluent), max_cells) is not None for e in self.numeric_effects)  # type: ignore[arg-type]

    def apply(self, state: GridState, max_cells: int) -> GridState:
        values = dict(state.value_of)
        for e in self.numeric_effects:
            new = e.apply(values.get(e.fluent), max_cells)  # type: ignore[arg-type]
            if new is None:
                raise ValidationError(f"{self} moves {e.fluent} out of [0, {max_cells}]")
            values[e.fluent] = new  # type: ignore[index]
        true = (state.true - self.delete_effects) | self.add_effects
        false = (state.false | self.delete_effects) - self.add_effects
        if len(values) == len(state.values):  # the same fluents: keep their (sorted) order
            return GridState._trusted(true, false, tuple((f, values[f]) for f, _ in state.values))
        return GridState(true, false, tuple(values.items()))

    def __str__(self) -> str:
        return "(" + " ".join([self.name, *(o.name for o in self.objects)]) + ")"


@dataclass(frozen=True)
class GridDomain:
    """A numeric grid domain: types, boolean predicates, fluent symbols, constants, operators."""

    name: str
    types: tuple[Type, ...] = ()
    predicates: tuple[Predicate, ...] = ()
    fluents: tuple[Predicate, ...] = ()
    constants: tuple[Object, ...] = ()
    operators: tuple[GridOperator, ...] = ()

    def __post_init__(self) -> None:
        clash = {p.name for p in self.predicates} & {f.name for f in self.fluents}
        if clash:
            raise ValidationError(f"names used both as predicate and fluent: {', '.join(sorted(clash))}")
        names = [o.name for o in self.operators]
        if len(set(names)) != len(names):
            raise ValidationError("two grid operators share a name")
        object.__setattr__(self, "operators", tuple(sorted(self.operators, key=lambda o: o.name)))

    def with_operators(self, operators: Iterable[GridOperator]) -> GridDomain:
        return GridDomain(
            self.name, self.types, self.predicates, self.fluents, self.constants, tuple(operators)
        )

    def to_pddl(self) -> str:
        """The whole domain as PDDL 2.1 text (``:numeric-fluents``, ``total-cost``)."""
        types = " ".join(
            f"{t.name} - {t.parent.name if t.parent else 'object'}" for t in self.types if t.name != "object"
        )
        consts = " ".join(f"{c.name} - {c.type}" for c in self.constants)

        def decl(p: Predicate) -> str:
            return "(" + " ".join([p.name, *(f"?x{i} - {t}" for i, t in enumerate(p.types))]) + ")"

        lines = [
            f"(define (domain {self.name})",
            "  (:requirements :strips :typing :negative-preconditions :numeric-fluents :action-costs)",
            f"  (:types {types})",
            f"  (:constants {consts})",
            f"  (:predicates {' '.join(decl(p) for p in self.predicates)})",
            f"  (:functions {' '.join(decl(f) for f in self.fluents)} (total-cost))",
        ]
        lines += ["  " + op.to_pddl().replace("\n", "\n  ") for op in self.operators]
        return "\n".join(lines) + "\n)\n"


@dataclass(frozen=True)
class GridTask:
    """A planning task on the grid: objects, an initial grid state and a (boolean + numeric) goal."""

    domain: GridDomain
    objects: tuple[Object, ...]
    init: GridState
    goal: Conjunction[Atom] = field(default_factory=Conjunction)
    numeric_goal: frozenset[NumericCondition] = frozenset()
    max_cells: int = GridConfig().max_cells
    name: str = "task"

    def __post_init__(self) -> None:
        for f, v in self.init.values:
            if not 0 <= v <= self.max_cells:
                raise ValidationError(f"initial value {f} = {v} is outside [0, {self.max_cells}]")
        for c in self.numeric_goal:
            if not 0 <= c.lo <= c.hi <= self.max_cells:
                raise ValidationError(f"goal on {c.fluent} needs values outside [0, {self.max_cells}]")

    @cached_property
    def all_objects(self) -> tuple[Object, ...]:
        return tuple(sorted({*self.objects, *self.domain.constants}))

    def goal_reached(self, state: GridState) -> bool:
        if not self.goal.positive <= state.true or self.goal.negative & state.true:
            return False
        return all(c.holds(state.value(c.fluent)) for c in self.numeric_goal)  # type: ignore[arg-type]
