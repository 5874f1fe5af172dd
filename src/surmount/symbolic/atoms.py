"""Immutable symbolic values: types, objects, variables, predicates, atoms, conjunctions, states.

Every value is frozen and hashable, so that states and atoms can be dict keys, cache keys and
replay-buffer entries (STYLE habit 3); each checks its names and argument types at construction.
Names are lower-case, as PDDL is case-insensitive. The operators, domains and tasks built from
these values are in :mod:`surmount.symbolic.structs`. No simulator and no torch is imported here.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Generic, TypeVar

from surmount.errors import ValidationError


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
