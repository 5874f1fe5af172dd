"""A plain STRIPS learner from traces of known action names, SAM-style (Juba, Le & Stern, KR 2021).

For each action name, with its arguments lifted to the operator's parameters:

* preconditions = the intersection, over every observed application, of the lifted pre-state
  (atoms over the arguments and the domain constants only);
* add / delete effects = the union of the lifted differences, kept only where consistent with
  every application (an add effect holds after each one, a delete effect after none), which
  resolves the ambiguity of an object passed twice;
* optionally negative preconditions: every lifted atom false before every application.

This is the learner that ``surmount learn-operators`` and the AMLGym evaluation use. It is safe in
SAM's sense: an operator applies only where it was seen to apply, so a plan made with the learned
domain is executable in the true one whenever its preconditions were learned from enough traces.
Transitions that failed (``succeeded=False``) are not evidence of the action's model and are skipped.
"""

from __future__ import annotations

import itertools
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from surmount.agent.transitions import Transition
from surmount.errors import ValidationError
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
from surmount.symbolic.structs import Domain, LiftedOperator


@dataclass(frozen=True)
class ObservedTransition:
    """The looser input: ``state_before --(action args)--> state_after``, the action maybe unknown."""

    state_before: State
    action: str
    arguments: tuple[Object, ...]
    state_after: State
    steps: int = 0
    succeeded: bool = True

    @classmethod
    def from_transition(cls, t: Transition) -> ObservedTransition:
        return cls(t.state_before, t.operator.name, t.operator.objects, t.state_after, t.steps, t.succeeded)


def common_type(types: Iterable[Type]) -> Type:
    """The most specific type every one of ``types`` is a subtype of."""
    types = list(types)
    if not types:
        return OBJECT
    candidates = types[0].ancestors()
    for t in candidates:
        if all(x.is_subtype_of(t) for x in types):
            return t
    return OBJECT


def learn_strips_operators(
    observations: Iterable[ObservedTransition],
    signature: Domain,
    *,
    negative_preconditions: bool = False,
) -> tuple[LiftedOperator, ...]:
    """One lifted operator per action name seen in ``observations`` (SAM-style, see the module doc).

    ``signature`` supplies predicates and constants; where it has an operator of the same name, its
    parameters (names and types) are reused so the learned model lines up with the known one.
    """
    by_action: dict[str, list[ObservedTransition]] = defaultdict(list)
    for ob in observations:
        if ob.succeeded:
            by_action[ob.action].append(ob)
    known = {op.name: op for op in signature.operators}
    out = []
    for name in sorted(by_action):
        obs = by_action[name]
        arity = {len(o.arguments) for o in obs}
        if len(arity) != 1:
            raise ValidationError(
                f"action {name!r} is observed with {sorted(arity)} arguments; one arity expected"
            )
        params = _parameters(name, obs, known.get(name))
        out.append(_learn_one(name, params, obs, signature, negative_preconditions))
    return tuple(out)


def _parameters(
    name: str, obs: Sequence[ObservedTransition], known: LiftedOperator | None
) -> tuple[Variable, ...]:
    n = len(obs[0].arguments)
    if known is not None and len(known.parameters) == n:
        return known.parameters
    return tuple(Variable(f"?x{i}", common_type(o.arguments[i].type for o in obs)) for i in range(n))


def _liftings(atom: Atom, slots: dict[Object, list[Variable]], constants: set[Object]) -> list[LiftedAtom]:
    """Every way to write ``atom`` over the parameters bound to its objects (and constants)."""
    options = []
    for o in atom.objects:
        # A constant passed as an argument is written as the parameter (as SAM does).
        choices: list = list(slots.get(o, ())) or ([o] if o in constants else [])
        if not choices:
            return []
        options.append(choices)
    return [LiftedAtom(atom.predicate, tuple(terms)) for terms in itertools.product(*options)]


def _lift_all(atoms: Iterable[Atom], slots, constants) -> set[LiftedAtom]:
    # An atom over constants only says nothing about this action's arguments (a static fact of the
    # problem); 0-ary atoms such as (handempty) are kept.
    return {
        la
        for a in atoms
        if not a.objects or any(o in slots for o in a.objects)
        for la in _liftings(a, slots, constants)
    }


def _slots(params: tuple[Variable, ...], args: tuple[Object, ...]) -> dict[Object, list[Variable]]:
    slots: dict[Object, list[Variable]] = defaultdict(list)
    for p, o in zip(params, args, strict=True):
        slots[o].append(p)
    return slots


def _learn_one(name, params, obs, signature: Domain, negative: bool) -> LiftedOperator:
    constants = set(signature.constants)
    pre: set[LiftedAtom] | None = None
    add: set[LiftedAtom] = set()
    dele: set[LiftedAtom] = set()
    for o in obs:
        slots = _slots(params, o.arguments)
        lifted_before = _lift_all(o.state_before.atoms, slots, constants)
        pre = lifted_before if pre is None else pre & lifted_before
        gained, lost = o.state_after.diff(o.state_before)
        add |= _lift_all(gained, slots, constants)
        dele |= _lift_all(lost, slots, constants)
    bindings = [dict(zip(params, o.arguments, strict=True)) for o in obs]
    add = {e for e in add if all(e.ground(b) in o.state_after for b, o in zip(bindings, obs, strict=True))}
    # STRIPS applies deletes before adds: a deleted atom that the same step re-adds (a move from a
    # place to itself) is still a delete effect.
    dele = {
        e
        for e in dele
        if all(
            e.ground(b) not in o.state_after or e.ground(b) in {a.ground(b) for a in add}
            for b, o in zip(bindings, obs, strict=True)
        )
    }
    neg: set[LiftedAtom] = set()
    if negative:
        neg = {
            a
            for a in _all_lifted_atoms(signature.predicates, params, constants)
            if all(a.ground(b) not in o.state_before for b, o in zip(bindings, obs, strict=True))
        }
    precondition = Conjunction(frozenset(pre or ()), frozenset(neg))
    return LiftedOperator(name, params, precondition, frozenset(add), frozenset(dele - add))


def _all_lifted_atoms(predicates: Iterable[Predicate], params, constants) -> Iterable[LiftedAtom]:
    terms = [*params, *sorted(constants)]
    for p in predicates:
        choices = [[t for t in terms if _fits(t.type, ty)] for ty in p.types]
        for combo in itertools.product(*choices):
            # Injective, as SAM: an atom over one parameter twice is not a candidate.
            if len(set(combo)) == len(combo):
                yield LiftedAtom(p, tuple(combo))


def _fits(t: Type, slot: Type) -> bool:
    return t.is_subtype_of(slot)


def infer_signature(observations: Sequence[ObservedTransition], name: str = "learned") -> Domain:
    """A domain without operators whose types and predicates are those the observations use."""
    types: set[Type] = set()
    preds: dict[str, Predicate] = {}
    for ob in observations:
        for o in ob.arguments:
            types |= set(o.type.ancestors())
        for atom in (*ob.state_before.atoms, *ob.state_after.atoms):
            types |= {t for o in atom.objects for t in o.type.ancestors()}
            known = preds.get(atom.predicate.name)
            if known is not None and known != atom.predicate:
                raise ValidationError(
                    f"predicate {atom.predicate.name!r} is used with different arities or types"
                )
            preds[atom.predicate.name] = atom.predicate
    return Domain(name, tuple(types), tuple(preds.values()))
