"""Read and write PDDL with the maintained ``pddl`` package (AI-Planning).

Supported: STRIPS with typing, constants, negative preconditions and goals, equality-free
conjunctive conditions and ``(increase (total-cost) c)`` action costs. Anything else is rejected
with the file, line and reason: ADL (disjunction, implication, quantifiers, conditional effects) as
:class:`UnsupportedADLError`, which a caller may hand, as the files are, to a planner that takes
ADL (Fast Downward); temporal PDDL and numeric fluents as :class:`~surmount.errors.PDDLError`.
A syntax error says what is wrong: an empty file, or a missing ``)`` and where the unclosed ``(``
opened.
Parser objects are built once and reused: rebuilding the grammar costs 150 ms per call, reusing
it 2.5 ms (measured-dependencies §5).
"""

from __future__ import annotations

import functools
import re
from pathlib import Path

from surmount.errors import PDDLError, SurmountError
from surmount.io import unreadable_file
from surmount.symbolic.structs import (
    OBJECT,
    Atom,
    Conjunction,
    Domain,
    LiftedAtom,
    LiftedOperator,
    Object,
    Predicate,
    State,
    Task,
    Type,
    Variable,
)


class UnsupportedADLError(PDDLError):
    """Valid ADL (``or``, ``imply``, ``forall``, ``exists``, ``when``) that this reader, and so
    pyperplan, does not take; Fast Downward plans such files as they are."""


_ADL = {"Or", "Imply", "ForallCondition", "ExistsCondition", "When", "Forall"}


@functools.cache
def _parsers():
    from pddl.parser.domain import DomainParser  # lazy: pddl
    from pddl.parser.problem import ProblemParser  # lazy: pddl

    return DomainParser(), ProblemParser()


# ---------------------------------------------------------------------------------------- reading


def read_domain(path: str | Path) -> Domain:
    """Parse a domain file; a malformed or unsupported file raises :class:`PDDLError`."""
    text = _read_text(path)
    return parse_domain(text, source=str(path))


def read_task(domain: Domain | str | Path, problem_path: str | Path) -> Task:
    """Parse a problem file against a domain (a :class:`Domain` or a domain file)."""
    if not isinstance(domain, Domain):
        domain = read_domain(domain)
    return parse_problem(_read_text(problem_path), domain, source=str(problem_path))


def _read_text(path: str | Path) -> str:
    problem = unreadable_file(path)
    if problem is not None:
        raise PDDLError(problem, str(path))
    return Path(path).read_text()


def parse_domain(text: str, source: str | None = None) -> Domain:
    """Parse domain text into a validated :class:`Domain`."""
    raw = _parse(text, 0, source)
    try:
        return _DomainReader(raw).domain()
    except PDDLError as e:
        raise _locate(e, text, source) from None
    except SurmountError as e:
        raise PDDLError(str(e), source, _line_of(text, str(e))) from None


def parse_problem(text: str, domain: Domain, source: str | None = None) -> Task:
    """Parse problem text into a validated :class:`Task` over ``domain``."""
    raw = _parse(text, 1, source)
    if raw.domain_name.lower() != domain.name:
        raise PDDLError(f"problem is for domain {raw.domain_name!r}, not {domain.name!r}", source, 1)
    try:
        return _problem(raw, domain, source, text)
    except PDDLError as e:
        raise _locate(e, text, source) from None
    except SurmountError as e:
        raise PDDLError(str(e), source, _line_of(text, str(e))) from None


_OBJECT_TAG = re.compile(r"(?<![\w-])-\s+object(?![\w-])", re.IGNORECASE)
_ROOT = "surmount-root-type"


def _rename_root_type(text: str, which: int) -> str:
    """Work around pddl 0.5.1, which rejects an explicit ``- object`` tag on a term (plain PDDL:
    the root type). Outside ``(:types ...)`` the tag is renamed to a private top-level type that
    the reader maps back to ``object``; line numbers are kept.
    """
    start, end = _section(text, ":types")
    head, types, tail = text[:start], text[start:end], text[end:]
    if not (_OBJECT_TAG.search(head) or _OBJECT_TAG.search(tail)):
        return text
    head, tail = _OBJECT_TAG.sub(f"- {_ROOT}", head), _OBJECT_TAG.sub(f"- {_ROOT}", tail)
    if which == 0:
        if types:
            types = types.replace(types[: len("(:types")], f"(:types {_ROOT}", 1)
        else:
            tail = re.sub(
                r"\((:constants|:predicates)", rf"(:types {_ROOT}) (\1", tail, count=1, flags=re.IGNORECASE
            )
    return head + types + tail


def _section(text: str, keyword: str) -> tuple[int, int]:
    """Span of the balanced ``(keyword ...)`` section, or an empty span at 0."""
    m = re.search(r"\(\s*" + re.escape(keyword) + r"(?![\w-])", text, re.IGNORECASE)
    if not m:
        return 0, 0
    depth = 0
    for i in range(m.start(), len(text)):
        if text[i] == "(":
            depth += 1
        elif text[i] == ")":
            depth -= 1
            if depth == 0:
                return m.start(), i + 1
    return m.start(), len(text)


def _parse(text: str, which: int, source: str | None):
    from lark.exceptions import UnexpectedInput  # lazy: lark

    parser = _parsers()[which]
    _precheck(text, source)
    text = _rename_root_type(text, which)
    try:
        return parser(text)
    except UnexpectedInput as e:
        raise _syntax_error(text, e, source) from None
    except Exception as e:  # the pddl package raises bare exceptions on semantic errors
        msg = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise PDDLError(msg, source, _line_of(text, msg)) from None


def _locate(e: PDDLError, text: str, source: str | None) -> PDDLError:
    """Fill in the file and line of an error raised without them (keeping its class)."""
    if e.path is not None and e.line is not None:
        return e
    return type(e)(e.reason, e.path or source, e.line if e.line is not None else _line_of(text, e.reason))


def _code(text: str) -> str:
    """``text`` with its comments blanked out (same length, same line numbers)."""
    return re.sub(r";[^\n]*", lambda m: " " * len(m.group()), text)


def _line_at(text: str, offset: int) -> int:
    return text.count("\n", 0, offset) + 1


def _precheck(text: str, source: str | None) -> None:
    """What the grammar would only call a syntax error: an empty file, temporal PDDL."""
    code = _code(text)
    if not code.strip():
        raise PDDLError("empty file (no PDDL in it)", source)
    m = re.search(r":durative-actions?(?![\w-])", code, re.IGNORECASE)
    if m:
        raise PDDLError(
            f"temporal PDDL ({m.group()}) is not supported: only classical planning (STRIPS; ADL with Fast Downward)",
            source,
            _line_at(text, m.start()),
        )


def _open_parens(code: str, end: int) -> tuple[list[int], int | None]:
    """Offsets of the ``(`` still open at ``end``, and the offset of the first unmatched ``)``."""
    stack: list[int] = []
    for i, ch in enumerate(code[:end]):
        if ch == "(":
            stack.append(i)
        elif ch == ")":
            if not stack:
                return stack, i
            stack.pop()
    return stack, None


def _syntax_error(text: str, e, source: str | None) -> PDDLError:
    """A parser error as a :class:`PDDLError` that says what is missing, and where it opened."""
    code = _code(text)
    token = getattr(e, "token", None)
    at_end = token is None or getattr(token, "type", None) == "$END" or not str(token)
    line = getattr(e, "line", None)
    where = "at the end of the file" if at_end else f"near {str(token)!r}"
    stack, unmatched = _open_parens(code, len(code))
    if unmatched is not None:
        return PDDLError(
            "syntax error: unmatched ')' (no '(' open to close)", source, _line_at(text, unmatched)
        )
    if not stack:
        return PDDLError(f"syntax error {where}", source, None if at_end else line)
    if not at_end:  # the innermost '(' open where the parser stopped is the one not closed in time
        pos = getattr(e, "pos_in_stream", None)
        inner, _ = _open_parens(code, pos if pos is not None else len(code))
        opened = inner[-1] if inner else stack[-1]
        return PDDLError(
            f"syntax error {where}: a ')' is missing; {_snippet(text, opened)!r} opened at line "
            f"{_line_at(text, opened)} is not closed before it",
            source,
            line,
        )
    opened = _suspect(code, stack)
    return PDDLError(
        f"syntax error at the end of the file: a ')' is missing; {_snippet(text, opened)!r} opened at "
        f"line {_line_at(text, opened)} is never closed",
        source,
        _line_at(text, opened),
    )


def _suspect(code: str, stack: list[int]) -> int:
    """Of the ``(`` never closed, the likeliest culprit: a ``(`` that starts a line and is still
    open when a later line starts at its column or left of it (a sibling or a parent follows);
    else the innermost one."""
    match: dict[int, int] = {}
    opened: list[int] = []
    for i, ch in enumerate(code):
        if ch == "(":
            opened.append(i)
        elif ch == ")" and opened:
            match[opened.pop()] = i
    lines = [(m.start(1), len(m.group(0)) - 1) for m in re.finditer(r"^[ \t]*(\S)", code, re.M)]
    for k, (first, column) in enumerate(lines):
        if code[first] != "(":
            continue
        closed = match.get(first, len(code))
        if any(f < closed and c <= column and code[f] != ")" for f, c in lines[k + 1 :]):
            return first
    return stack[-1]


def _snippet(text: str, offset: int) -> str:
    m = re.match(r"\(\s*[^\s()]*", text[offset:])
    return m.group() if m else "("


def _line_of(text: str, message: str) -> int | None:
    """Best-effort line of a quoted name of ``message`` in ``text`` (the last, most specific, first)."""
    for name in reversed(re.findall(r"'([^']+)'", message)):
        for i, line in enumerate(text.splitlines(), 1):
            if re.search(rf"(?<![\w?-]){re.escape(name)}(?![\w-])", line, re.IGNORECASE):
                return i
    return None


class _DomainReader:
    def __init__(self, raw):
        self.raw = raw
        self.types = self._types(raw.types)

    def _types(self, table) -> dict[str, Type]:
        parents = {
            str(k).lower(): (str(v).lower() if v is not None else "object") for k, v in dict(table).items()
        }
        parents = {k: ("object" if v == _ROOT else v) for k, v in parents.items() if k != _ROOT}
        out: dict[str, Type] = {"object": OBJECT, _ROOT: OBJECT}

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
    from pddl.logic.base import And, Not  # lazy: pddl
    from pddl.logic.predicates import Predicate as RawPredicate  # lazy: pddl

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
            error = UnsupportedADLError if type(part).__name__ in _ADL else PDDLError
            raise error(f"{where}: unsupported condition {part} (only conjunctions of literals)")
    return pos, neg


def _effects(formula, make, where: str) -> tuple[list, list, int | None]:
    from pddl.logic.base import And, Not  # lazy: pddl
    from pddl.logic.functions import Increase, NumericFunction, NumericValue  # lazy: pddl
    from pddl.logic.predicates import Predicate as RawPredicate  # lazy: pddl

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
            error = UnsupportedADLError if type(part).__name__ in _ADL else PDDLError
            raise error(f"{where}: unsupported effect {part} (only literals and action costs)")
    return add, dele, cost


def _problem(raw, domain: Domain, source: str | None, text: str) -> Task:
    from pddl.logic.functions import EqualTo as FnEqualTo  # lazy: pddl

    reader_types = {t.name: t for t in domain.types}
    objects: dict[str, Object] = {c.name: c for c in domain.constants}
    for c in raw.objects:
        tags = sorted(str(t).lower() for t in c.type_tags)
        tname = tags[0] if tags and tags[0] != _ROOT else "object"
        if tname not in reader_types:
            raise PDDLError(
                f"object {str(c.name).lower()!r} has undeclared type {tname!r}",
                source,
                _line_of(text, f"'{c.name}'"),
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
                    f"undeclared object {tname!r} in ({name} ...)", source, _line_of(text, f"'{tname}'")
                )
            args.append(objects[tname])
        return pred(*args)

    init = []
    for fact in raw.init:
        if isinstance(fact, FnEqualTo):  # (= (total-cost) 0): the cost counter, implied by costs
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


# ---------------------------------------------------------------------------------------- writing


def domain_to_pddl(domain: Domain) -> str:
    """Format a domain as PDDL text with the ``pddl`` package's formatter."""
    from pddl.core import Domain as RawDomain  # lazy: pddl
    from pddl.formatter import domain_to_string  # lazy: pddl
    from pddl.logic.functions import NumericFunction  # lazy: pddl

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


def task_to_pddl(task: Task) -> str:
    """Format a task's problem as PDDL text (objects, init, goal; a cost metric if used)."""
    from pddl.core import Problem as RawProblem  # lazy: pddl
    from pddl.formatter import problem_to_string  # lazy: pddl
    from pddl.logic.functions import EqualTo, Metric, NumericFunction, NumericValue  # lazy: pddl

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


def write_task(task: Task, domain_path: str | Path, problem_path: str | Path) -> None:
    """Write a task as a domain file and a problem file."""
    Path(domain_path).write_text(domain_to_pddl(task.domain))
    Path(problem_path).write_text(task_to_pddl(task))


def _requirements(domain: Domain, task: Task | None):
    from pddl.requirements import Requirements as R  # lazy: pddl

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
    from pddl.logic.terms import Constant  # lazy: pddl

    return Constant(o.name, _tag(o.type, typed))


def _raw_term(t, typed: bool):
    from pddl.logic.terms import Variable as RawVariable  # lazy: pddl

    if isinstance(t, Variable):
        tag = _tag(t.type, typed)
        return RawVariable(t.name[1:], [tag] if tag else None)
    return _raw_constant(t, typed)


def _raw_predicate_decl(p: Predicate, typed: bool):
    from pddl.logic.predicates import Predicate as RawPredicate  # lazy: pddl
    from pddl.logic.terms import Variable as RawVariable  # lazy: pddl

    terms = [RawVariable(f"x{i}", [t.name] if typed else None) for i, t in enumerate(p.types)]
    return RawPredicate(p.name, *terms)


def _raw_atom(a: Atom | LiftedAtom, typed: bool):
    from pddl.logic.predicates import Predicate as RawPredicate  # lazy: pddl

    terms = a.objects if isinstance(a, Atom) else a.terms
    return RawPredicate(a.predicate.name, *(_raw_term(t, typed) for t in terms))


def _raw_conjunction(c: Conjunction, typed: bool):
    from pddl.logic.base import And, Not  # lazy: pddl

    # sorted by text: a learned operator may name one slot with a constant and with a variable
    parts = [_raw_atom(a, typed) for a in sorted(c.positive, key=str)] + [
        Not(_raw_atom(a, typed)) for a in sorted(c.negative, key=str)
    ]
    return parts[0] if len(parts) == 1 else And(*parts)


def _raw_action(op: LiftedOperator, typed: bool):
    from pddl.action import Action  # lazy: pddl
    from pddl.logic.base import And, Not  # lazy: pddl
    from pddl.logic.functions import Increase, NumericFunction, NumericValue  # lazy: pddl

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
