"""Our symbolic values to and from the ``pddl`` package's objects (AI-Planning's parser and
formatter); the supported fragment is that of :mod:`surmount.symbolic.pddl_io`.

This module imports ``pddl`` (and its ``lark`` grammar) at its top; :mod:`~surmount.symbolic.pddl_io`
imports it when a file is read or written, so that ``import surmount`` does not. Parser objects are
built once and reused: rebuilding the grammar costs 150 ms per call, reusing it 2.5 ms
(measured-dependencies §5).
"""

from __future__ import annotations

import functools

from lark.exceptions import UnexpectedInput
from pddl.action import Action
from pddl.core import Domain as RawDomain
from pddl.core import Problem as RawProblem
from pddl.formatter import domain_to_string, problem_to_string
from pddl.logic.base import And, Not
from pddl.logic.functions import EqualTo, Increase, Metric, NumericFunction, NumericValue
from pddl.logic.predicates import Predicate as RawPredicate
from pddl.logic.terms import Constant
from pddl.logic.terms import Variable as RawVariable
from pddl.parser.domain import DomainParser
from pddl.parser.problem import ProblemParser
from pddl.requirements import Requirements as R

from surmount.errors import PDDLError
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
from surmount.symbolic.pddl_text import (
    ADL,
    ROOT_TYPE,
    UnsupportedADLError,
    line_of,
    precheck,
    rename_root_type,
    syntax_error,
)
from surmount.symbolic.structs import Domain, LiftedOperator, Task


@functools.cache
def _parsers():
    return DomainParser(), ProblemParser()


def parse(text: str, which: int, source: str | None):
    """The package's object of a domain (``which`` 0) or problem (1) text; errors as PDDLError."""
    parser = _parsers()[which]
    precheck(text, source)
    text = rename_root_type(text, which)
    try:
        return parser(text)
    except UnexpectedInput as e:
        raise syntax_error(text, e, source) from None
    except Exception as e:  # the pddl package raises bare exceptions on semantic errors
        msg = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise PDDLError(msg, source, line_of(text, msg)) from None


class DomainReader:
    """Our :class:`Domain` of the package's parsed domain (types, constants, predicates, actions)."""

    def __init__(self, raw):
        self.raw = raw
        self.types = self._types(raw.types)

    def _types(self, table) -> dict[str, Type]:
        parents = {
            str(k).lower(): (str(v).lower() if v is not None else "object") for k, v in dict(table).items()
        }
        parents = {k: ("object" if v == ROOT_TYPE else v) for k, v in parents.items() if k != ROOT_TYPE}
        out: dict[str, Type] = {"object": OBJECT, ROOT_TYPE: OBJECT}

        def make(name: str, seen: tuple[str, ...] = ()) -> Type:
            if name in out:
                return out[name]
            if name in seen:
                raise PDDLError(f"type {name!r} is its own ancestor")
            parent = make(parents.get(name, "object"), (*seen, name))
            out[name] = Type(name, parent)
            return out[name]

        for name in parents:
            make(name)
        return out

    def type_of(self, term) -> Type:
        tags = sorted(str(t).lower() for t in term.type_tags)
        if len(tags) > 1:
            raise PDDLError(f"'either' types are not supported ({term.name}: {' '.join(tags)})")
        if not tags:
            return OBJECT
        if tags[0] not in self.types:
            raise PDDLError(f"undeclared type {tags[0]!r} of {term.name!r}")
        return self.types[tags[0]]

    def domain(self) -> Domain:
        raw = self.raw
        self.constants = {
            str(c.name).lower(): Object(str(c.name).lower(), self.type_of(c)) for c in raw.constants
        }
        self.predicates = {
            str(p.name).lower(): Predicate(str(p.name).lower(), tuple(self.type_of(t) for t in p.terms))
            for p in raw.predicates
        }
        operators = [self._operator(a) for a in raw.actions]
        return Domain(
            str(raw.name).lower(),
            tuple(self.types.values()),
            tuple(self.predicates.values()),
            tuple(operators),
            tuple(self.constants.values()),
        )

    def _operator(self, action) -> LiftedOperator:
        params = tuple(Variable("?" + str(v.name).lower(), self.type_of(v)) for v in action.parameters)
        scope = {p.name: p for p in params}
        where = f"action {str(action.name).lower()!r}"
        pos, neg = _literals(action.precondition, lambda a: self._atom(a, scope, where), where)
        add, dele, cost = _effects(action.effect, lambda a: self._atom(a, scope, where), where)
        return LiftedOperator(
            str(action.name).lower(),
            params,
            Conjunction(frozenset(pos), frozenset(neg)),
            frozenset(add),
            frozenset(dele),
            cost,
        )

    def _atom(self, raw, scope, where: str) -> LiftedAtom:
        name = str(raw.name).lower()
        if name not in self.predicates:
            raise PDDLError(f"{where} uses undeclared predicate {name!r}")
        terms = []
        for t in raw.terms:
            tname = str(t.name).lower()
            if type(t).__name__ == "Variable":
                if "?" + tname not in scope:
                    raise PDDLError(f"{where} uses ?{tname}, which is not a parameter")
                terms.append(scope["?" + tname])
            elif tname in self.constants:
                terms.append(self.constants[tname])
            else:
                raise PDDLError(f"{where} uses undeclared constant {tname!r}")
        return LiftedAtom(self.predicates[name], tuple(terms))


def _literals(formula, make, where: str) -> tuple[list, list]:
    """Split a conjunctive condition into positive and negative atoms."""

    pos: list = []
    neg: list = []
    if formula is None:
        return pos, neg
    parts = formula.operands if isinstance(formula, And) else (formula,)
    for part in parts:
        if isinstance(part, RawPredicate):
            pos.append(make(part))
        elif isinstance(part, Not) and isinstance(part.argument, RawPredicate):
            neg.append(make(part.argument))
        elif isinstance(part, And):
            p, n = _literals(part, make, where)
            pos += p
            neg += n
        else:
            error = UnsupportedADLError if type(part).__name__ in ADL else PDDLError
            raise error(f"{where}: unsupported condition {part} (only conjunctions of literals)")
    return pos, neg


def _effects(formula, make, where: str) -> tuple[list, list, int | None]:
    add: list = []
    dele: list = []
    cost: int | None = None
    parts = () if formula is None else (formula.operands if isinstance(formula, And) else (formula,))
    for part in parts:
        if isinstance(part, RawPredicate):
            add.append(make(part))
        elif isinstance(part, Not) and isinstance(part.argument, RawPredicate):
            dele.append(make(part.argument))
        elif isinstance(part, Increase):
            target, amount = part.operands
            if not (isinstance(target, NumericFunction) and str(target.name).lower() == "total-cost"):
                raise PDDLError(f"{where}: only (increase (total-cost) c) is supported, got {part}")
            if not isinstance(amount, NumericValue) or float(amount.value) != int(amount.value):
                raise PDDLError(f"{where}: action costs must be integer constants, got {amount}")
            cost = int(amount.value)
        else:
            error = UnsupportedADLError if type(part).__name__ in ADL else PDDLError
            raise error(f"{where}: unsupported effect {part} (only literals and action costs)")
    return add, dele, cost


def task_from_raw(raw, domain: Domain, source: str | None, text: str) -> Task:
    """Our :class:`Task` over ``domain`` of the package's parsed problem."""
    reader_types = {t.name: t for t in domain.types}
    objects: dict[str, Object] = {c.name: c for c in domain.constants}
    for c in raw.objects:
        tags = sorted(str(t).lower() for t in c.type_tags)
        tname = tags[0] if tags and tags[0] != ROOT_TYPE else "object"
        if tname not in reader_types:
            raise PDDLError(
                f"object {str(c.name).lower()!r} has undeclared type {tname!r}",
                source,
                line_of(text, f"'{c.name}'"),
            )
        objects[str(c.name).lower()] = Object(str(c.name).lower(), reader_types[tname])

    def atom(rawp) -> Atom:
        name = str(rawp.name).lower()
        pred = domain.predicate(name)
        args = []
        for t in rawp.terms:
            tname = str(t.name).lower()
            if tname not in objects:
                raise PDDLError(
                    f"undeclared object {tname!r} in ({name} ...)", source, line_of(text, f"'{tname}'")
                )
            args.append(objects[tname])
        return pred(*args)

    init = []
    for fact in raw.init:
        if isinstance(fact, EqualTo):  # (= (total-cost) 0): the cost counter, implied by costs
            continue
        if type(fact).__name__ != "Predicate":
            raise PDDLError(f"unsupported initial fact {fact}", source)
        init.append(atom(fact))
    pos, neg = _literals(raw.goal, atom, "goal")
    return Task(
        domain,
        tuple(o for o in objects.values() if o not in domain.constants),
        State(frozenset(init)),
        Conjunction(frozenset(pos), frozenset(neg)),
        str(raw.name).lower(),
    )


def format_domain(domain: Domain) -> str:
    """PDDL text of a domain, by the package's formatter."""

    functions = {NumericFunction("total-cost"): None} if domain.uses_costs else None
    typed = _typed(domain)
    raw = RawDomain(
        domain.name,
        requirements=_requirements(domain, None),
        # Parents are written explicitly ("- object"): the formatter otherwise merges an untyped
        # term into the next typed group, which changes its type.
        types={t.name: t.parent.name if t.parent else None for t in domain.types if t.name != "object"}
        or None,
        constants=[_raw_constant(c, typed) for c in domain.constants],
        predicates=[_raw_predicate_decl(p, typed) for p in domain.predicates],
        functions=functions,
        actions=[_raw_action(op, typed) for op in domain.operators],
    )
    return domain_to_string(raw)


def format_task(task: Task) -> str:
    """PDDL text of a task's problem, by the package's formatter."""

    typed = _typed(task.domain)
    init: list = [_raw_atom(a, typed) for a in sorted(task.init.atoms)]
    metric = None
    if task.domain.uses_costs:
        init.append(EqualTo(NumericFunction("total-cost"), NumericValue(0)))
        metric = Metric(NumericFunction("total-cost"), Metric.MINIMIZE)
    raw = RawProblem(
        task.name,
        domain_name=task.domain.name,
        requirements=_requirements(task.domain, task),
        objects=[_raw_constant(o, typed) for o in task.objects],
        init=init,
        goal=_raw_conjunction(task.goal, typed),
        metric=metric,
    )
    return problem_to_string(raw)


def _requirements(domain: Domain, task: Task | None):
    reqs = {R.STRIPS}
    if any(t.name != "object" for t in domain.types):
        reqs.add(R.TYPING)
    negative = any(op.precondition.negative for op in domain.operators) or (
        task is not None and task.goal.negative
    )
    if negative:
        reqs.add(R.NEG_PRECONDITION)
    if domain.uses_costs:
        reqs.add(R.ACTION_COSTS)
    return reqs


def _typed(domain: Domain) -> bool:
    return any(t.name != "object" for t in domain.types)


def _tag(t: Type, typed: bool) -> str | None:
    return t.name if typed else None


def _raw_constant(o: Object, typed: bool):
    return Constant(o.name, _tag(o.type, typed))


def _raw_term(t, typed: bool):
    if isinstance(t, Variable):
        tag = _tag(t.type, typed)
        return RawVariable(t.name[1:], [tag] if tag else None)
    return _raw_constant(t, typed)


def _raw_predicate_decl(p: Predicate, typed: bool):
    terms = [RawVariable(f"x{i}", [t.name] if typed else None) for i, t in enumerate(p.types)]
    return RawPredicate(p.name, *terms)


def _raw_atom(a: Atom | LiftedAtom, typed: bool):
    terms = a.objects if isinstance(a, Atom) else a.terms
    return RawPredicate(a.predicate.name, *(_raw_term(t, typed) for t in terms))


def _raw_conjunction(c: Conjunction, typed: bool):
    # sorted by text: a learned operator may name one slot with a constant and with a variable
    parts = [_raw_atom(a, typed) for a in sorted(c.positive, key=str)] + [
        Not(_raw_atom(a, typed)) for a in sorted(c.negative, key=str)
    ]
    return parts[0] if len(parts) == 1 else And(*parts)


def _raw_action(op: LiftedOperator, typed: bool):
    effects: list = [_raw_atom(a, typed) for a in sorted(op.add_effects, key=str)]
    effects += [Not(_raw_atom(a, typed)) for a in sorted(op.delete_effects, key=str)]
    if op.cost is not None:
        effects.append(Increase(NumericFunction("total-cost"), NumericValue(op.cost)))
    return Action(
        op.name,
        [_raw_term(p, typed) for p in op.parameters],
        # an empty precondition is written "(and)": pddl's writer drops a None precondition
        precondition=_raw_conjunction(op.precondition, typed),
        effect=And(*effects) if len(effects) != 1 else effects[0],
    )
