"""``surmount plan`` on PDDL it cannot read: what is wrong, where; ADL handed to Fast Downward."""

import pytest

from surmount.cli.main import main
from tests.conftest import PICKPLACE_DIR

# A small ADL elevator in the style of the IPC 2000 Miconic ADL domain: imply, exists, forall, or,
# conditional effects (when), and a quantified goal.
ADL_DOMAIN = """; ADL elevator
(define (domain lift-adl)
  (:requirements :adl)
  (:types passenger floor)
  (:predicates (origin ?p - passenger ?f - floor) (destin ?p - passenger ?f - floor)
               (above ?f1 - floor ?f2 - floor) (boarded ?p - passenger) (served ?p - passenger)
               (vip ?p - passenger) (lift-at ?f - floor))
  (:action stop
    :parameters (?f - floor)
    :precondition (and (lift-at ?f)
                       (imply (exists (?p - passenger) (and (vip ?p) (not (served ?p))))
                              (forall (?p - passenger) (or (not (origin ?p ?f)) (vip ?p)))))
    :effect (and (forall (?p - passenger)
                   (when (and (boarded ?p) (destin ?p ?f)) (and (not (boarded ?p)) (served ?p))))
                 (forall (?p - passenger)
                   (when (and (origin ?p ?f) (not (served ?p))) (boarded ?p)))))
  (:action up
    :parameters (?f1 - floor ?f2 - floor)
    :precondition (and (lift-at ?f1) (above ?f1 ?f2))
    :effect (and (lift-at ?f2) (not (lift-at ?f1))))
  (:action down
    :parameters (?f1 - floor ?f2 - floor)
    :precondition (and (lift-at ?f1) (above ?f2 ?f1))
    :effect (and (lift-at ?f2) (not (lift-at ?f1)))))
"""
ADL_PROBLEM = """(define (problem lift-2)
  (:domain lift-adl)
  (:objects p0 p1 - passenger f0 f1 f2 - floor)
  (:init (above f0 f1) (above f0 f2) (above f1 f2)
         (origin p0 f1) (destin p0 f2) (origin p1 f2) (destin p1 f0) (vip p1) (lift-at f0))
  (:goal (forall (?p - passenger) (served ?p))))
"""
TEMPORAL = """(define (domain t)
  (:requirements :strips :durative-actions)
  (:predicates (p) (q))
  (:durative-action a :parameters () :duration (= ?duration 1)
    :condition (at start (p)) :effect (at end (q))))
"""


def plan(capsys, *argv):
    code = main(["plan", *map(str, argv)])
    out = capsys.readouterr()
    return code, out.out, out.err


def assert_one_line(code, err, *messages):
    assert code == 2 and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1, err
    for m in messages:
        assert m in err, err


@pytest.mark.parametrize(
    "text,line,messages",
    [
        ("", None, ["empty file"]),
        ("; only a comment\n\n", None, ["empty file"]),
        (
            "(define (domain x)\n  (:predicates (p))\n  (:action a :parameters ()\n    :precondition (and (p)\n    :effect (p)))\n",
            5,
            ["near ':effect'", "a ')' is missing", "'(and' opened at line 4 is not closed before it"],
        ),
        (
            "(define (domain x)\n (:predicates (p))\n (:action a :parameters () :effect (and (p)))\n",
            1,
            ["at the end of the file", "'(define' opened at line 1 is never closed"],
        ),
        (
            "(define (domain x)\n  (:predicates (p) (q))\n  (:action a\n    :parameters ()\n    :effect (and (q))\n"
            "  (:action b\n    :parameters ()\n    :effect (p)))\n",
            6,
            ["a ')' is missing", "'(:action' opened at line 3 is not closed before it"],
        ),
        ("(define (domain x))\n (:predicates (p)))\n", 2, ["unmatched ')'"]),
        (TEMPORAL, 2, ["temporal PDDL (:durative-actions) is not supported"]),
    ],
)
def test_malformed_or_temporal_domain_says_what_and_where(capsys, tmp_path, text, line, messages):
    domain = tmp_path / "d.pddl"
    domain.write_text(text)
    code, _, err = plan(capsys, domain, PICKPLACE_DIR / "problem.pddl")
    where = f"{domain}:{line}:" if line is not None else f"{domain}:"
    assert_one_line(code, err, where, *messages)


@pytest.fixture
def adl(tmp_path):
    (tmp_path / "domain.pddl").write_text(ADL_DOMAIN)
    (tmp_path / "problem.pddl").write_text(ADL_PROBLEM)
    return tmp_path / "domain.pddl", tmp_path / "problem.pddl"


def test_adl_with_pyperplan_says_to_use_fast_downward(capsys, adl):
    code, _, err = plan(capsys, *adl)
    assert_one_line(code, err, "this is ADL", "pyperplan takes STRIPS only", "use --planner fast-downward")


@pytest.mark.integration
def test_adl_is_handed_to_fast_downward_as_it_is(capsys, adl):
    pytest.importorskip("up_fast_downward")
    code, out, err = plan(capsys, *adl, "--planner", "fast-downward")
    assert code == 0, err
    assert "ADL, handed to fast-downward as it is" in err
    steps = out.splitlines()
    assert steps and all(s.startswith("(") for s in steps)
    # both passengers are served: p0 from f1 to f2, p1 (a VIP) from f2 to f0
    assert {"(stop f1)", "(stop f2)", "(stop f0)"} <= set(steps)
