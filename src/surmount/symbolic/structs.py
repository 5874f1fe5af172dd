"""Immutable symbolic values: operators, domains, tasks.

Every value is frozen and hashable, so that operators can be dict keys and cache keys (STYLE habit
3). Domains and tasks validate themselves at construction: an ill-typed domain cannot exist. They
are built from the types, objects, atoms and states of :mod:`surmount.symbolic.atoms`. No
simulator and no torch is imported here.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from functools import cached_property

from surmount.errors import UnknownNameError, ValidationError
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
    _check_name,
)


def _fmt(atoms: Iterable[object]) -> str:
    return ", ".join(sorted(str(a) for a in atoms))


@dataclass(frozen=True)
class LiftedOperator:
    """An operator schema: typed parameters, a precondition, add and delete effects, a cost."""

    name: str
    parameters: tuple[Variable, ...]
    precondition: Conjunction[LiftedAtom] = field(default_factory=Conjunction)
    add_effects: frozenset[LiftedAtom] = frozenset()
    delete_effects: frozenset[LiftedAtom] = frozenset()
    cost: int | None = None
    """Action cost (``increase (total-cost) c``); None when the domain has no costs."""

    def __post_init__(self) -> None:
        _check_name(self.name, "operator")
        names = [p.name for p in self.parameters]
        if len(set(names)) != len(names):
            raise ValidationError(f"operator {self.name!r} repeats a parameter: {' '.join(names)}")
        params = set(self.parameters)
        for atom in self._all_atoms():
            for term in atom.variables - params:
                raise ValidationError(
                    f"operator {self.name!r} uses {term.name} in {atom}, which is not a parameter"
                )
        if self.cost is not None and self.cost < 0:
            raise ValidationError(f"operator {self.name!r} has a negative cost {self.cost}")

    def _all_atoms(self) -> Iterator[LiftedAtom]:
        yield from self.precondition.positive
        yield from self.precondition.negative
        yield from self.add_effects
        yield from self.delete_effects

    def predicates(self) -> set[Predicate]:
        return {a.predicate for a in self._all_atoms()}

    def constants(self) -> set[Object]:
        return {t for a in self._all_atoms() for t in a.terms if isinstance(t, Object)}

    def ground(self, objects: Iterable[Object]) -> GroundOperator:
        """Bind the parameters, in order, to ``objects``; types are checked."""
        objs = tuple(objects)
        if len(objs) != len(self.parameters):
            raise ValidationError(
                f"operator {self.name!r} takes {len(self.parameters)} argument(s) "
                f"({' '.join(str(p) for p in self.parameters)}), got {len(objs)}"
            )
        for param, obj in zip(self.parameters, objs, strict=True):
            if not obj.type.is_subtype_of(param.type):
                raise ValidationError(
                    f"operator {self.name!r}: {obj} has type {obj.type}, but {param} needs {param.type}"
                )
        binding = dict(zip(self.parameters, objs, strict=True))
        return GroundOperator(
            self,
            objs,
            self.precondition.ground(binding),
            frozenset(a.ground(binding) for a in self.add_effects),
            frozenset(a.ground(binding) for a in self.delete_effects),
        )

    def signature(self) -> str:
        return f"{self.name}(" + ", ".join(f"{p.name} - {p.type}" for p in self.parameters) + ")"


@dataclass(frozen=True)
class GroundOperator:
    """An operator with its parameters bound to objects: ``(move pick drop gripper)``."""

    lifted: LiftedOperator
    objects: tuple[Object, ...]
    precondition: Conjunction[Atom]
    add_effects: frozenset[Atom]
    delete_effects: frozenset[Atom]

    @property
    def name(self) -> str:
        return self.lifted.name

    @property
    def cost(self) -> int:
        return 1 if self.lifted.cost is None else self.lifted.cost

    def applicable(self, state: State) -> bool:
        return self.precondition.holds(state)

    def apply(self, state: State) -> State:
        """The successor state (STRIPS semantics: delete, then add)."""
        return State((state.atoms - self.delete_effects) | self.add_effects)

    @property
    def effects(self) -> Conjunction[Atom]:
        """The effects as a conjunction (an atom both deleted and added ends up true)."""
        return Conjunction(self.add_effects, self.delete_effects - self.add_effects)

    @cached_property
    def _text(self) -> str:
        return "(" + " ".join([self.name, *(o.name for o in self.objects)]) + ")"

    def __str__(self) -> str:
        return self._text

    def __repr__(self) -> str:
        return f"GroundOperator{self._text}"

    def __hash__(self) -> int:
        return hash((self.lifted.name, self.objects))

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, GroundOperator)
            and self.lifted == other.lifted
            and self.objects == other.objects
        )


def _by_name(items: Iterable, kind: str) -> dict:
    out: dict = {}
    for item in items:
        if item.name in out and out[item.name] != item:
            raise ValidationError(f"two different {kind}s are named {item.name!r}")
        out[item.name] = item
    return out


@dataclass(frozen=True)
class Domain:
    """A planning domain. Collections are stored sorted by name, so equal domains compare equal."""

    name: str
    types: tuple[Type, ...] = ()
    predicates: tuple[Predicate, ...] = ()
    operators: tuple[LiftedOperator, ...] = ()
    constants: tuple[Object, ...] = ()

    def __post_init__(self) -> None:
        _check_name(self.name, "domain")
        types = {OBJECT, *self.types, *(a for t in self.types for a in t.ancestors())}
        object.__setattr__(self, "types", tuple(sorted(types, key=lambda t: t.name)))
        object.__setattr__(self, "predicates", tuple(sorted(set(self.predicates), key=lambda p: p.name)))
        object.__setattr__(self, "operators", tuple(sorted(self.operators, key=lambda o: o.name)))
        object.__setattr__(self, "constants", tuple(sorted(set(self.constants), key=lambda c: c.name)))
        self._validate()

    def _validate(self) -> None:
        type_table = _by_name(self.types, "type")
        preds = _by_name(self.predicates, "predicate")
        _by_name(self.operators, "operator")
        consts = _by_name(self.constants, "constant")
        for pred in self.predicates:
            for t in pred.types:
                if t.name not in type_table:
                    raise ValidationError(f"predicate {pred.name!r} uses undeclared type {t.name!r}")
        for const in self.constants:
            if const.type.name not in type_table:
                raise ValidationError(f"constant {const.name!r} has undeclared type {const.type.name!r}")
        for op in self.operators:
            for p in op.parameters:
                if p.type.name not in type_table:
                    raise ValidationError(
                        f"operator {op.name!r}: parameter {p} has undeclared type {p.type.name!r}"
                    )
            for pred in op.predicates():
                if preds.get(pred.name) != pred:
                    raise ValidationError(
                        f"operator {op.name!r} uses undeclared predicate {pred.name!r}{_arity_hint(preds, pred)}"
                    )
            for const in op.constants():
                if consts.get(const.name) != const:
                    raise ValidationError(f"operator {op.name!r} uses undeclared constant {const.name!r}")

    @cached_property
    def _types(self) -> dict[str, Type]:
        return {t.name: t for t in self.types}

    @cached_property
    def _predicates(self) -> dict[str, Predicate]:
        return {p.name: p for p in self.predicates}

    @cached_property
    def _operators(self) -> dict[str, LiftedOperator]:
        return {o.name: o for o in self.operators}

    def type(self, name: str) -> Type:
        try:
            return self._types[name.lower()]
        except KeyError:
            raise UnknownNameError("type", name, self._types) from None

    def predicate(self, name: str) -> Predicate:
        try:
            return self._predicates[name.lower()]
        except KeyError:
            raise UnknownNameError("predicate", name, self._predicates) from None

    def operator(self, name: str) -> LiftedOperator:
        try:
            return self._operators[name.lower()]
        except KeyError:
            raise UnknownNameError("operator", name, self._operators) from None

    @property
    def uses_costs(self) -> bool:
        return any(op.cost is not None for op in self.operators)

    def replace_operators(self, operators: Iterable[LiftedOperator], name: str | None = None) -> Domain:
        """A copy with another operator set (the restricted and the imagined domains)."""
        return Domain(name or self.name, self.types, self.predicates, tuple(operators), self.constants)


def _arity_hint(preds: Mapping[str, Predicate], pred: Predicate) -> str:
    known = preds.get(pred.name)
    if known is None:
        return ""
    return f" with argument types ({' '.join(map(str, pred.types))}); declared ({' '.join(map(str, known.types))})"


@dataclass(frozen=True)
class Task:
    """A planning task: a domain, objects, an initial state and a goal."""

    domain: Domain
    objects: tuple[Object, ...]
    init: State
    goal: Conjunction[Atom]
    name: str = "task"
    static: frozenset[Atom] = frozenset()
    """Facts no operator changes that every initial state keeps (a restriction's bans):
    :meth:`with_init` adds them to the state it is given."""

    def __post_init__(self) -> None:
        if not self.static <= self.init.atoms:
            object.__setattr__(self, "init", State(self.init.atoms | self.static))
        objs = _by_name([*self.objects, *self.domain.constants], "object")
        object.__setattr__(self, "objects", tuple(sorted(set(self.objects) - set(self.domain.constants))))
        for obj in objs.values():
            if self.domain._types.get(obj.type.name) != obj.type:
                raise ValidationError(f"object {obj.name!r} has undeclared type {obj.type.name!r}")
        self._check_atoms(self.init.atoms, "initial state", objs)
        self._check_atoms(self.goal.positive | self.goal.negative, "goal", objs)
        if self.goal.contradictory:
            both = self.goal.positive & self.goal.negative
            raise ValidationError(f"goal requires both {_fmt(both)} and their negation")

    def _check_atoms(self, atoms: Iterable[Atom], where: str, objs: Mapping[str, Object]) -> None:
        for atom in atoms:
            if self.domain._predicates.get(atom.predicate.name) != atom.predicate:
                raise ValidationError(f"{where} uses undeclared predicate {atom.predicate.name!r} in {atom}")
            for o in atom.objects:
                if objs.get(o.name) != o:
                    raise ValidationError(f"{where} uses undeclared object {o.name!r} in {atom}")

    @cached_property
    def all_objects(self) -> tuple[Object, ...]:
        """Problem objects and domain constants."""
        return tuple(sorted({*self.objects, *self.domain.constants}))

    def object(self, name: str) -> Object:
        for o in self.all_objects:
            if o.name == name.lower():
                return o
        raise UnknownNameError("object", name, [o.name for o in self.all_objects])

    def goal_reached(self, state: State) -> bool:
        return self.goal.holds(state)

    def with_init(self, state: State) -> Task:
        return Task(self.domain, self.objects, state, self.goal, self.name, self.static)

    def with_domain(self, domain: Domain, objects: Iterable[Object] | None = None) -> Task:
        return Task(
            domain,
            tuple(self.objects if objects is None else objects),
            self.init,
            self.goal,
            self.name,
            self.static,
        )

    def ground_operator(self, name: str, *object_names: str) -> GroundOperator:
        """Ground an operator by names: ``task.ground_operator("move", "pick", "drop", "gripper")``."""
        return self.domain.operator(name).ground(self.object(n) for n in object_names)

    def atom(self, predicate: str, *object_names: str) -> Atom:
        return self.domain.predicate(predicate)(*(self.object(n) for n in object_names))
