"""Two shapes of learned operators that ``domain_to_pddl`` must write: one predicate named with a
constant and with a variable in the same slot (a frozenset of such atoms has no natural order),
and an empty precondition (written ``(and)``)."""

from surmount.symbolic import domain_to_pddl, parse_domain
from surmount.symbolic.atoms import Conjunction, Variable
from surmount.symbolic.structs import LiftedOperator

DOMAIN = """(define (domain d) (:requirements :strips :typing) (:types loc)
  (:constants home - loc) (:predicates (at ?l - loc) (seen ?l - loc))
  (:action go :parameters (?l - loc) :precondition (at ?l) :effect (seen ?l)))"""


def test_a_precondition_on_a_constant_and_a_variable_of_one_predicate_can_be_written():
    d = parse_domain(DOMAIN)
    at, home = d.predicate("at"), d.constants[0]
    x = Variable("?l", d.type("loc"))
    op = LiftedOperator(
        "go2",
        (x,),
        Conjunction(frozenset({at.lifted(x), at.lifted(home)})),
        frozenset({d.predicate("seen").lifted(x)}),
    )
    assert "(at home)" in domain_to_pddl(d.replace_operators([op]))


def test_an_operator_without_precondition_can_be_written():
    d = parse_domain(DOMAIN)
    x = Variable("?l", d.type("loc"))
    op = LiftedOperator("look", (x,), Conjunction(), frozenset({d.predicate("seen").lifted(x)}))
    assert (
        parse_domain(domain_to_pddl(d.replace_operators([op]))).operator("look").precondition == Conjunction()
    )
