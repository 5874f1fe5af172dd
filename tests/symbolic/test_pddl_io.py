import hashlib

import pytest

from surmount.errors import PDDLError
from surmount.symbolic import (
    domain_to_pddl,
    parse_domain,
    parse_problem,
    read_domain,
    read_task,
    task_to_pddl,
)
from tests.conftest import IPC, PICKPLACE_DIR, ipc_cases


def test_fixtures_are_unmodified_copies():
    for line in (IPC / "SHA256SUMS").read_text().splitlines():
        digest, name = line.split()
        assert hashlib.sha256((IPC / name).read_bytes()).hexdigest() == digest, name


@pytest.mark.parametrize(
    "domain_file,problem_file",
    ipc_cases() + [(PICKPLACE_DIR / "domain.pddl", PICKPLACE_DIR / "problem.pddl")],
    ids=str,
)
def test_round_trip(domain_file, problem_file):
    domain = read_domain(domain_file)
    task = read_task(domain, problem_file)
    domain2 = parse_domain(domain_to_pddl(domain))
    assert domain2 == domain
    task2 = parse_problem(task_to_pddl(task), domain2)
    assert task2 == task
    # formatting is stable: format -> parse -> format gives the same text
    assert domain_to_pddl(domain2) == domain_to_pddl(domain)


def test_costs_survive_round_trip():
    domain = read_domain(IPC / "barman" / "domain.pddl")
    assert domain.uses_costs
    assert parse_domain(domain_to_pddl(domain)).operator("grasp").cost == 1


def test_untyped_domain_reads_as_object():
    domain = read_domain(IPC / "depot" / "domain.pddl")
    assert {t.name for t in domain.types} == {"object"}


def test_syntax_error_names_file_and_line(tmp_path):
    bad = tmp_path / "bad.pddl"
    bad.write_text(
        "(define (domain x)\n  (:predicates (p ?a))\n  (:action a :parameters (?a) :precondition (and (p ?a) :effect (p ?a)))\n"
    )
    with pytest.raises(PDDLError) as err:
        read_domain(bad)
    assert err.value.path == str(bad) and err.value.line == 3
    assert "syntax error" in str(err.value)


def test_undeclared_predicate_is_reported_with_line(tmp_path):
    bad = tmp_path / "bad.pddl"
    bad.write_text(
        "(define (domain x)\n  (:predicates (p ?a))\n  (:action a :parameters (?a)\n   :precondition (q ?a) :effect (p ?a)))\n"
    )
    with pytest.raises(PDDLError, match="undeclared predicate 'q'") as err:
        read_domain(bad)
    assert err.value.line == 4


def test_unsupported_feature_is_rejected(tmp_path):
    bad = tmp_path / "bad.pddl"
    bad.write_text(
        "(define (domain x) (:requirements :disjunctive-preconditions)\n (:predicates (p) (q))\n (:action a :parameters () :precondition (or (p) (q)) :effect (p)))\n"
    )
    with pytest.raises(PDDLError, match="unsupported condition"):
        read_domain(bad)


def test_missing_file():
    with pytest.raises(PDDLError, match="no such file"):
        read_domain("/nonexistent/domain.pddl")


def test_problem_for_other_domain(tmp_path):
    domain = read_domain(PICKPLACE_DIR / "domain.pddl")
    with pytest.raises(PDDLError, match="is for domain 'childsnack'"):
        read_task(domain, IPC / "childsnack" / "p01.pddl")
