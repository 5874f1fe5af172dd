"""Immutable symbolic values: types, objects, predicates, atoms, states, operators, domains, tasks.

Every value is frozen and hashable, so that states, atoms and operators can be dict keys, cache
keys and replay-buffer entries (STYLE habit 3). Domains and tasks validate themselves at
construction: an ill-typed domain cannot exist. Names are lower-case, as PDDL is case-insensitive.
No simulator and no torch is imported here.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Generic, TypeVar

from surmount.errors import UnknownNameError, ValidationError


def _check_name(name: str, kind: str) -> None:
    if (
        not isinstance(name, str)
        or not name
        or any(c.isspace() or c in "()?;" for c in name)
        or name != name.lower()
    ):
        raise ValidationError(
            f"{kind} name {name!r} must be a non-empty lower-case PDDL name without spaces or ()?;"
        )


@dataclass(frozen=True, order=True)
class Type:
    """A PDDL type; every type but ``object`` has a parent."""

    name: str
    parent: Type | None = None

    def __post_init__(self) -> None:
        _check_name(self.name, "type")

    def is_subtype_of(self, other: Type) -> bool:
        """True when ``self`` is ``other`` or one of its descendants."""
        t: Type | None = self
        while t is not None:
            if t.name == other.name:
                return True
            t = t.parent
        return False

    def ancestors(self) -> tuple[Type, ...]:
        """This type and its ancestors, nearest first."""
        out: list[Type] = []
        t: Type | None = self
        while t is not None:
            out.append(t)
            t = t.parent
        return tuple(out)

    def __str__(self) -> str:
        return self.name


OBJECT = Type("object")


@dataclass(frozen=True, order=True)
class Object:
    """A named, typed entity of a task (a PDDL object or constant).

    Objects compare by name only: a task never holds two objects of one name, and a restricted
    task (§5.3) re-types objects without changing the states and goals that mention them.
    """

    name: str
    type: Type = field(default=OBJECT, compare=False)

    def __post_init__(self) -> None:
        _check_name(self.name, "object")

    def __str__(self) -> str:
        return self.name


@dataclass(frozen=True, order=True)
class Variable:
    """A typed operator parameter; its name starts with ``?``."""

    name: str
    type: Type = OBJECT

    def __post_init__(self) -> None:
        if not self.name.startswith("?") or len(self.name) < 2:
            raise ValidationError(f"variable name {self.name!r} must start with '?'")

    def __str__(self) -> str:
        return self.name


Term = Object | Variable


@dataclass(frozen=True, order=True)
class Predicate:
    """A predicate symbol with typed arguments."""

    name: str
    types: tuple[Type, ...] = ()

    def __post_init__(self) -> None:
        _check_name(self.name, "predicate")

    @property
    def arity(self) -> int:
        return len(self.types)

    def __call__(self, *objects: Object) -> Atom:
        """Ground this predicate: ``at(can, pick)``."""
        return Atom(self, tuple(objects))

    def lifted(self, *terms: Term) -> LiftedAtom:
        """Build a lifted atom over variables and constants."""
        return LiftedAtom(self, tuple(terms))

    def __str__(self) -> str:
        return self.name


def _check_terms(predicate: Predicate, terms: tuple[Term, ...]) -> None:
    if len(terms) != predicate.arity:
        raise ValidationError(
            f"predicate {predicate.name!r} takes {predicate.arity} argument(s), got {len(terms)}: "
            f"{' '.join(str(t) for t in terms)}"
        )
    for term, expected in zip(terms, predicate.types, strict=True):
        if not _types_related(term.type, expected):
            raise ValidationError(
                f"argument {term} of {predicate.name!r} has type {term.type}, expected {expected}"
            )


def _types_related(a: Type, b: Type) -> bool:
    # A variable of a supertype may still be bound to an object of the right subtype, as many
    # IPC domains assume; only unrelated types are an error.
    return a.is_subtype_of(b) or b.is_subtype_of(a)


@dataclass(frozen=True, order=True)
class Atom:
    """A ground atom such as ``(at can pick)``."""

    predicate: Predicate
    objects: tuple[Object, ...] = ()

    def __post_init__(self) -> None:
        _check_terms(self.predicate, self.objects)
        for obj, expected in zip(self.objects, self.predicate.types, strict=True):
            if not obj.type.is_subtype_of(expected):
                raise ValidationError(
                    f"object {obj} of type {obj.type} cannot fill a {expected} slot of {self.predicate.name!r}"
                )

    @cached_property
    def _text(self) -> str:
        return "(" + " ".join([self.predicate.name, *(o.name for o in self.objects)]) + ")"

    @cached_property
    def _hash(self) -> int:
        return hash((self.predicate, self.objects))

    def __hash__(self) -> int:
        # Cached: a search hashes the same atoms millions of times (states, dict keys), and the
        # generated hash walks predicate, types and objects each time.
        return self._hash

    def __getstate__(self) -> dict:
        # A string's hash differs between processes (hash seed): never ship a cached one.
        return {k: v for k, v in self.__dict__.items() if k != "_hash"}

    def __str__(self) -> str:
        return self._text

    def __repr__(self) -> str:
        return f"Atom{self._text}"


def cached_hash(obj: object, key: tuple) -> int:
    """``hash(key)``, computed once per (immutable) object and kept in its ``__dict__``.

    For values a search hashes over and over (atoms in states, operators in caches); the class
    must also leave ``_hash`` out of ``__getstate__``: a string's hash differs between processes.
    """
    h = obj.__dict__.get("_hash")
    if h is None:
        h = obj.__dict__["_hash"] = hash(key)
    return h


@dataclass(frozen=True, order=True)
class LiftedAtom:
    """An atom over variables and constants, as in an operator schema."""

    predicate: Predicate
    terms: tuple[Term, ...] = ()

    def __post_init__(self) -> None:
        _check_terms(self.predicate, self.terms)

    def __hash__(self) -> int:
        return cached_hash(self, (self.predicate, self.terms))

    def __getstate__(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k != "_hash"}

    def ground(self, binding: Mapping[Variable, Object]) -> Atom:
        """Substitute the variables; constants stay."""
        return Atom(self.predicate, tuple(binding[t] if isinstance(t, Variable) else t for t in self.terms))

    @property
    def variables(self) -> frozenset[Variable]:
        return frozenset(t for t in self.terms if isinstance(t, Variable))

    def __str__(self) -> str:
        return "(" + " ".join([self.predicate.name, *(t.name for t in self.terms)]) + ")"


A = TypeVar("A", Atom, LiftedAtom)


@dataclass(frozen=True)
class Conjunction(Generic[A]):
    """A conjunction of positive and negative atoms (a precondition, a goal, expected effects)."""

    positive: frozenset[A] = frozenset()
    negative: frozenset[A] = frozenset()

    @property
    def contradictory(self) -> bool:
        """True when some atom is required both true and false (nothing satisfies it)."""
        return bool(self.positive & self.negative)

    def holds(self: Conjunction[Atom], state: State) -> bool:
        """True when every positive atom is in ``state`` and no negative one is."""
        atoms = state.atoms
        return self.positive <= atoms and not (self.negative & atoms)

    def unsatisfied(self: Conjunction[Atom], state: State) -> Conjunction[Atom]:
        """The part of the conjunction that ``state`` violates."""
        return Conjunction(self.positive - state.atoms, self.negative & state.atoms)

    def ground(self: Conjunction[LiftedAtom], binding: Mapping[Variable, Object]) -> Conjunction[Atom]:
        return Conjunction(
            frozenset(a.ground(binding) for a in self.positive),
            frozenset(a.ground(binding) for a in self.negative),
        )

    def __len__(self) -> int:
        return len(self.positive) + len(self.negative)

    def __bool__(self) -> bool:
        return bool(self.positive or self.negative)

    def literals(self) -> list[str]:
        """Literals as PDDL text, sorted: ``["(at can drop)", "(not (picked_up can))"]``."""
        return sorted(str(a) for a in self.positive) + sorted(f"(not {a})" for a in self.negative)

    def __str__(self) -> str:
        return " ∧ ".join(self.literals()) or "⊤"


def _fmt(atoms: Iterable[object]) -> str:
    return ", ".join(sorted(str(a) for a in atoms))


@dataclass(frozen=True)
class State:
    """A symbolic state under the closed-world assumption: the set of true ground atoms."""

    atoms: frozenset[Atom] = frozenset()

    def __contains__(self, atom: object) -> bool:
        return atom in self.atoms

    def __iter__(self) -> Iterator[Atom]:
        return iter(sorted(self.atoms))

    def __len__(self) -> int:
        return len(self.atoms)

    def union(self, atoms: Iterable[Atom]) -> State:
        return State(self.atoms | frozenset(atoms))

    def diff(self, other: State) -> tuple[frozenset[Atom], frozenset[Atom]]:
        """Atoms that became true and atoms that became false going from ``other`` to ``self``."""
        return self.atoms - other.atoms, other.atoms - self.atoms

    def literals(self) -> list[str]:
        return sorted(str(a) for a in self.atoms)

    def __str__(self) -> str:
        return "{" + ", ".join(self.literals()) + "}"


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
