import pytest

from surmount.errors import UnknownNameError, ValidationError
from surmount.symbolic import (
    OBJECT,
    Conjunction,
    Domain,
    LiftedOperator,
    Object,
    Predicate,
    State,
    Task,
    Type,
    Variable,
)

LOC = Type("location", OBJECT)
ROOM = Type("room", LOC)
at = Predicate("at", (LOC,))
x = Variable("?x", LOC)
y = Variable("?y", LOC)
go = LiftedOperator(
    "go", (x, y), Conjunction(frozenset({at.lifted(x)})), frozenset({at.lifted(y)}), frozenset({at.lifted(x)})
)
a, b = Object("a", ROOM), Object("b", ROOM)


def make_domain(**kw):
    args = dict(name="toy", types=(LOC, ROOM), predicates=(at,), operators=(go,))
    args.update(kw)
    return Domain(**args)


def test_values_are_frozen_and_hashable():
    s1 = State(frozenset({at(a)}))
    s2 = State(frozenset({at(a)}))
    assert s1 == s2 and hash(s1) == hash(s2)
    assert {s1: 1}[s2] == 1
    with pytest.raises(AttributeError):
        s1.atoms = frozenset()  # type: ignore[misc]


def test_atom_type_checks():
    with pytest.raises(ValidationError, match="takes 1 argument"):
        at(a, b)
    with pytest.raises(ValidationError, match="cannot fill a location slot"):
        at(Object("c", OBJECT))


def test_subtypes():
    assert ROOM.is_subtype_of(LOC) and ROOM.is_subtype_of(OBJECT)
    assert not LOC.is_subtype_of(ROOM)


def test_ground_apply_and_text():
    op = go.ground([a, b])
    s = State(frozenset({at(a)}))
    assert op.applicable(s)
    assert op.apply(s) == State(frozenset({at(b)}))
    assert str(op) == "(go a b)"
    with pytest.raises(ValidationError, match="takes 2 argument"):
        go.ground([a])


def test_operator_rejects_free_variable():
    z = Variable("?z", LOC)
    with pytest.raises(ValidationError, match=r"\?z.*not a parameter"):
        LiftedOperator("bad", (x,), add_effects=frozenset({at.lifted(z)}))


def test_domain_validates_undeclared_predicate():
    other = Predicate("near", (LOC,))
    bad = LiftedOperator("bad", (x,), add_effects=frozenset({other.lifted(x)}))
    with pytest.raises(ValidationError, match="undeclared predicate 'near'"):
        make_domain(operators=(go, bad))


def test_domain_rejects_duplicate_names():
    with pytest.raises(ValidationError, match="two different predicates"):
        make_domain(predicates=(at, Predicate("at", (LOC, LOC))))


def test_domain_lookup_suggests():
    d = make_domain()
    with pytest.raises(UnknownNameError, match="did you mean 'go'"):
        d.operator("goo")


def test_domains_compare_regardless_of_order():
    assert make_domain(types=(ROOM, LOC)) == make_domain(types=(LOC, ROOM))


def test_task_validates_objects_and_goal():
    d = make_domain()
    with pytest.raises(ValidationError, match="undeclared object 'c'"):
        Task(d, (a,), State(frozenset({at(Object("c", ROOM))})), Conjunction())
    with pytest.raises(ValidationError, match="both"):
        Task(d, (a,), State(), Conjunction(frozenset({at(a)}), frozenset({at(a)})))


def test_conjunction_holds_and_unsatisfied():
    c = Conjunction(frozenset({at(a)}), frozenset({at(b)}))
    assert c.holds(State(frozenset({at(a)})))
    assert not c.holds(State(frozenset({at(a), at(b)})))
    assert c.unsatisfied(State(frozenset({at(b)}))) == Conjunction(frozenset({at(a)}), frozenset({at(b)}))
    assert c.literals() == ["(at a)", "(not (at b))"]
