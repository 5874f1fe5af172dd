"""Task transformations: the restricted domain of prior-work-notes §5.3 (when an operator fails), and
an object renamed (a family whose task is written for one object and run with another)."""

from __future__ import annotations

from surmount.errors import ValidationError
from surmount.symbolic.atoms import Atom, Conjunction, LiftedAtom, Object, Predicate, State, Type, Variable
from surmount.symbolic.structs import Domain, GroundOperator, LiftedOperator, Task


def restrict(task: Task, operator: str, first_argument: str) -> Task:
    """Forbid ``operator`` when its first argument is ``first_argument``; everything else stays.

    As in the original system (§5.3): the operator's first parameter gets a new subtype
    ``<type>_except_<arg>`` of its type and every other object of that type is re-typed to it, so
    the planner can no longer apply the operator with that first argument while every other
    operator (whose parameters keep the parent type) is unaffected. Objects compare by name, so
    states and goals of the original task stay valid for the restricted one. Restrictions compose.
    """
    op = task.domain.operator(operator)
    if not op.parameters:
        raise ValidationError(f"operator {op.name!r} has no parameters to restrict")
    banned = task.object(first_argument)
    param = op.parameters[0]
    if any(t.name.endswith(f"_except_{banned.name}") for t in param.type.ancestors()):
        return task  # an earlier restriction already excludes it
    if not banned.type.is_subtype_of(param.type):
        raise ValidationError(
            f"{banned} (a {banned.type}) can never be the first argument of {op.signature()}"
        )
    sub = Type(f"{param.type.name}_except_{banned.name}", param.type)
    if sub.name in {t.name for t in task.domain.types}:
        return task  # already restricted the same way
    retype = {o.name: Object(o.name, sub) for o in task.all_objects if o.type == param.type and o != banned}

    def move(term):
        return retype.get(term.name, term) if isinstance(term, Object) else term

    def fix_op(o: LiftedOperator) -> LiftedOperator:
        mapping: dict = {}
        params = o.parameters
        if o.name == op.name:
            params = (Variable(param.name, sub), *params[1:])
            mapping = {param: params[0]}

        def remap(a: LiftedAtom) -> LiftedAtom:
            return LiftedAtom(a.predicate, tuple(mapping.get(t, move(t)) for t in a.terms))

        pre = type(o.precondition)(
            frozenset(map(remap, o.precondition.positive)), frozenset(map(remap, o.precondition.negative))
        )
        return LiftedOperator(
            o.name,
            params,
            pre,
            frozenset(map(remap, o.add_effects)),
            frozenset(map(remap, o.delete_effects)),
            o.cost,
        )

    domain = Domain(
        task.domain.name,
        (*task.domain.types, sub),
        task.domain.predicates,
        tuple(fix_op(o) for o in task.domain.operators),
        tuple(move(c) for c in task.domain.constants),
    )
    return Task(domain, tuple(move(o) for o in task.objects), task.init, task.goal, task.name, task.static)


def restrict_ground(task: Task, operator: GroundOperator) -> Task:
    """Forbid exactly one ground operator, e.g. ``(goForward l2 l3 s e)``; everything else stays.

    :func:`restrict` forbids an operator for every binding that shares its first argument (the
    original's rule, §5.3), which on a road graph would forbid every road out of a junction. Here
    the operator gains the precondition ``(not (banned_<op> ?params))`` and the task the static
    fact ``(banned_<op> <objects>)``, which every re-planned initial state keeps. Bans compose.
    """
    lifted = task.domain.operator(operator.name)
    pred_name = f"banned_{lifted.name}"
    pred = Predicate(pred_name, tuple(p.type for p in lifted.parameters))
    fact = pred(*(task.object(o.name) for o in operator.objects))
    if fact in task.static:
        return task
    predicates = task.domain.predicates
    operators = task.domain.operators
    if pred_name not in {p.name for p in predicates}:
        predicates = (*predicates, pred)
        ban = LiftedAtom(pred, tuple(lifted.parameters))

        def add_ban(o: LiftedOperator) -> LiftedOperator:
            if o.name != lifted.name:
                return o
            pre = Conjunction(o.precondition.positive, o.precondition.negative | {ban})
            return LiftedOperator(o.name, o.parameters, pre, o.add_effects, o.delete_effects, o.cost)

        operators = tuple(add_ban(o) for o in operators)
    domain = Domain(task.domain.name, task.domain.types, predicates, operators, task.domain.constants)
    static = task.static | {fact}
    return Task(domain, task.objects, task.init, task.goal, task.name, static)


def rename_object(task: Task, name: str, new_name: str) -> Task:
    """The same task with object (or domain constant) ``name`` called ``new_name`` everywhere: the
    domain's constants and operators, the objects, the initial state, the goal and the static
    facts. Renaming an object to its own name returns ``task`` itself."""
    old = task.object(name)
    if new_name == old.name:
        return task
    if any(o.name == new_name for o in task.all_objects):
        raise ValidationError(
            f"cannot rename {old.name!r} to {new_name!r}: the task has an object of that name"
        )
    new = Object(new_name, old.type)

    def obj(o: Object) -> Object:
        return new if o == old else o

    def term(t):
        return obj(t) if isinstance(t, Object) else t

    def lifted(a: LiftedAtom) -> LiftedAtom:
        return LiftedAtom(a.predicate, tuple(term(t) for t in a.terms))

    def ground(a: Atom) -> Atom:
        return Atom(a.predicate, tuple(obj(o) for o in a.objects))

    def fix_op(o: LiftedOperator) -> LiftedOperator:
        pre = Conjunction(
            frozenset(map(lifted, o.precondition.positive)), frozenset(map(lifted, o.precondition.negative))
        )
        return LiftedOperator(
            o.name,
            o.parameters,
            pre,
            frozenset(map(lifted, o.add_effects)),
            frozenset(map(lifted, o.delete_effects)),
            o.cost,
        )

    d = task.domain
    domain = Domain(
        d.name,
        d.types,
        d.predicates,
        tuple(fix_op(o) for o in d.operators),
        tuple(obj(c) for c in d.constants),
    )
    goal = Conjunction(frozenset(map(ground, task.goal.positive)), frozenset(map(ground, task.goal.negative)))
    return Task(
        domain,
        tuple(obj(o) for o in task.objects),
        State(frozenset(map(ground, task.init.atoms))),
        goal,
        task.name,
        frozenset(map(ground, task.static)),
    )
