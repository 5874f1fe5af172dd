"""The SAM-style STRIPS learner and the AMLGym-compatible scores, on hand-checked transitions."""

import pytest

from surmount.errors import ValidationError
from surmount.learning.evaluation import syntactic_scores, validate_in_true_domain
from surmount.learning.strips_learner import ObservedTransition, infer_signature, learn_strips_operators
from surmount.planning import make_planner
from surmount.symbolic import domain_to_pddl, parse_domain, parse_problem
from surmount.symbolic.atoms import State

DOMAIN = """
(define (domain logistics-mini)
  (:requirements :strips :typing)
  (:types place truck)
  (:constants depot - place)
  (:predicates (at ?t - truck ?p - place) (road ?a - place ?b - place) (loaded ?t - truck))
  (:action drive :parameters (?t - truck ?from - place ?to - place)
    :precondition (and (at ?t ?from) (road ?from ?to))
    :effect (and (not (at ?t ?from)) (at ?t ?to)))
  (:action load :parameters (?t - truck)
    :precondition (at ?t depot)
    :effect (loaded ?t)))
"""
PROBLEM = """
(define (problem p) (:domain logistics-mini)
  (:objects t1 t2 - truck a b - place)
  (:init (at t1 a) (at t2 b) (road a depot) (road depot a) (road a b) (road depot depot))
  (:goal (and (loaded t1) (at t1 b))))
"""


@pytest.fixture
def task():
    return parse_problem(PROBLEM, parse_domain(DOMAIN))


def observe(task, before, action, args, after, **kw):
    state = lambda lits: State(frozenset(task.atom(*lit.split()) for lit in lits))  # noqa: E731
    return ObservedTransition(state(before), action, tuple(task.object(a) for a in args), state(after), **kw)


ROADS = ["road a depot", "road depot a", "road a b", "road depot depot"]


def traces(task):
    return [
        observe(
            task,
            ["at t1 a", "at t2 b", *ROADS],
            "drive",
            ["t1", "a", "depot"],
            ["at t1 depot", "at t2 b", *ROADS],
        ),
        observe(
            task,
            ["at t1 depot", "at t2 b", *ROADS],
            "load",
            ["t1"],
            ["at t1 depot", "loaded t1", "at t2 b", *ROADS],
        ),
        # A drive from a place to itself changes nothing visible: the delete must survive it.
        observe(
            task,
            ["at t1 depot", "loaded t1", "at t2 b", *ROADS],
            "drive",
            ["t1", "depot", "depot"],
            ["at t1 depot", "loaded t1", "at t2 b", *ROADS],
        ),
        observe(
            task,
            ["at t1 depot", "loaded t1", "at t2 b", *ROADS],
            "drive",
            ["t1", "depot", "a"],
            ["at t1 a", "loaded t1", "at t2 b", *ROADS],
        ),
        observe(
            task,
            ["at t1 a", "loaded t1", "at t2 b", *ROADS],
            "drive",
            ["t1", "a", "b"],
            ["at t1 b", "loaded t1", "at t2 b", *ROADS],
        ),
        observe(
            task,
            ["at t1 a", "at t2 b", *ROADS],
            "drive",
            ["t2", "b", "depot"],
            ["at t1 a", "at t2 depot", *ROADS],
            succeeded=False,
        ),
    ]


def test_preconditions_are_the_intersection_and_effects_the_consistent_differences(task):
    ops = learn_strips_operators(traces(task), task.domain)
    text = domain_to_pddl(task.domain.replace_operators(ops))
    assert ":precondition (and (at ?t ?from) (road ?from ?to))" in text
    assert ":effect (and (at ?t ?to) (not (at ?t ?from)))" in text
    # load was seen once, from the depot: the constant stays a constant.
    assert ":precondition (at ?t depot)" in text and ":effect (loaded ?t)" in text


def test_learned_domain_scores_perfectly_and_plans_validate_in_the_true_domain(task):
    learned = task.domain.replace_operators(learn_strips_operators(traces(task), task.domain))
    scores = syntactic_scores(learned, task.domain)
    assert scores.precision["mean"] == scores.recall["mean"] == 1.0
    round_trip = parse_domain(domain_to_pddl(learned))
    assert round_trip == learned
    result = make_planner("pyperplan", cached=False).solve(task.with_domain(round_trip))
    assert result.solved and validate_in_true_domain(result.plan, task) == (True, "valid")


@pytest.mark.integration
def test_fast_downward_reads_the_learned_domain(task):
    pytest.importorskip("up_fast_downward")
    learned = task.domain.replace_operators(learn_strips_operators(traces(task), task.domain))
    result = make_planner("fast-downward", cached=False).solve(task.with_domain(learned))
    assert result.solved and validate_in_true_domain(result.plan, task)[0]


def test_negative_preconditions_are_the_atoms_false_before_every_application(task):
    ops = {
        op.name: op for op in learn_strips_operators(traces(task), task.domain, negative_preconditions=True)
    }
    assert sorted(str(a) for a in ops["load"].precondition.negative) == ["(loaded ?t)"]
    # Injective candidates only, as SAM: no (road ?from ?from).
    assert "(road ?from ?from)" not in {str(a) for a in ops["drive"].precondition.negative}


def test_scores_follow_amlgyms_definitions(task):
    from surmount.symbolic.atoms import Conjunction

    load = task.domain.operator("load")
    drive = task.domain.operator("drive")
    # drive with an extra precondition and without its delete: P = 3/4, R = 3/4; load never learned.
    wrong = drive.__class__(
        drive.name,
        drive.parameters,
        Conjunction(
            drive.precondition.positive | {task.domain.predicate("loaded").lifted(drive.parameters[0])}
        ),
        drive.add_effects,
        frozenset(),
    )
    s = syntactic_scores(task.domain.replace_operators([wrong]), task.domain)
    assert s.per_operator == {
        "drive": {"precision": 0.75, "recall": 0.75},
        "load": {"precision": 1.0, "recall": 0.0},
    }
    assert s.precision["mean"] == 0.875 and s.recall["mean"] == 0.375
    assert load.name in s.per_operator


def test_one_arity_per_action_and_an_inferred_signature(task):
    obs = traces(task)
    bad = [*obs, ObservedTransition(obs[0].state_before, "load", (), obs[0].state_after)]
    with pytest.raises(ValidationError, match=r"action 'load' is observed with \[0, 1\] arguments"):
        learn_strips_operators(bad, task.domain)
    sig = infer_signature(obs)
    assert {p.name for p in sig.predicates} == {"at", "road", "loaded"} and not sig.operators


def test_agent_transition_records_are_read_back_as_observations(task, tmp_path):
    from surmount.agent.transitions import Transition, TransitionLog
    from surmount.learning.traces import read_observations

    ob = traces(task)[0]
    op = task.ground_operator("drive", "t1", "a", "depot")
    log = TransitionLog(tmp_path / "log.jsonl")
    log.record(Transition(ob.state_before, op, ob.state_after, steps=12, executor="reach"))
    (read,) = read_observations(tmp_path / "log.jsonl", task=task)
    assert read == ObservedTransition.from_transition(log.transitions[0])
    assert (read.action, [o.name for o in read.arguments], read.steps) == ("drive", ["t1", "a", "depot"], 12)
