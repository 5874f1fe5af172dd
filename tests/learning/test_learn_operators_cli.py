"""``surmount learn-operators``: a learned domain on good input; one line, exit 2, nothing written on bad."""

import json

import pytest

from surmount.cli.main import main
from surmount.symbolic import read_domain
from tests.learning.test_strips_learner import DOMAIN, PROBLEM, ROADS


def run_cli(capsys, *argv):
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def line(before, after, **action):
    return json.dumps(
        {"state_before": [f"({x})" for x in before], "state_after": [f"({x})" for x in after], **action}
    )


@pytest.fixture
def files(tmp_path):
    (tmp_path / "domain.pddl").write_text(DOMAIN)
    (tmp_path / "problem.pddl").write_text(PROBLEM)
    traces = [
        line(["at t1 a", *ROADS], ["at t1 depot", *ROADS], action="drive", arguments=["t1", "a", "depot"]),
        line(["at t1 depot", *ROADS], ["at t1 depot", "loaded t1", *ROADS], operator="(load t1)"),
        line(
            ["at t1 depot", "loaded t1", *ROADS],
            ["at t1 a", "loaded t1", *ROADS],
            operator="(drive t1 depot a)",
        ),
        line(["at t1 a", "loaded t1", *ROADS], ["at t1 b", "loaded t1", *ROADS], operator="(drive t1 a b)"),
    ]
    (tmp_path / "traces.jsonl").write_text("\n".join(traces) + "\n")
    return tmp_path


def test_learns_a_domain_our_parser_reads(capsys, files):
    out = files / "learned.pddl"
    code, _, err = run_cli(
        capsys,
        "learn-operators",
        files / "traces.jsonl",
        "--out",
        out,
        "--domain",
        files / "domain.pddl",
        "--problem",
        files / "problem.pddl",
    )
    assert code == 0, err
    assert "learned 2 operator(s) from 4 transition(s)" in err
    learned = read_domain(out)
    assert {op.name for op in learned.operators} == {"drive", "load"}
    assert ":precondition (and (at ?t ?from) (road ?from ?to))" in out.read_text()


def test_without_a_domain_the_signature_comes_from_the_traces(capsys, files):
    drives = [x for x in (files / "traces.jsonl").read_text().splitlines() if "drive" in x]
    (files / "drives.jsonl").write_text("\n".join(drives) + "\n")
    out = files / "learned.pddl"
    code, _, err = run_cli(capsys, "learn-operators", files / "drives.jsonl", "--out", out)
    assert code == 0, err
    text = out.read_text()
    assert "(:action drive" in text and ":parameters (?x0 ?x1 ?x2)" in text
    assert ":precondition (and (at ?x0 ?x1) (road ?x1 ?x2))" in text


def test_lifted_learner_writes_split_operators(capsys, files):
    out = files / "lifted.pddl"
    code, _, err = run_cli(
        capsys,
        "learn-operators",
        files / "traces.jsonl",
        "--out",
        out,
        "--learner",
        "lifted",
        "--generalise",
        "t1",
    )
    assert code == 0, err
    text = out.read_text()
    assert "(:action a1_0" in text and "(loaded ?object0)" in text
    read_domain(out)


@pytest.mark.parametrize(
    "case, expected",
    [
        ("missing", "no such file"),
        ("bad-json", "traces.jsonl:2: not a JSON object"),
        ("unknown-object", "traces.jsonl:1: unknown object 't9'"),
        ("unknown-predicate", "traces.jsonl:1: unknown predicate 'flying'"),
        ("problem-without-domain", "--problem needs --domain"),
    ],
)
def test_bad_input_is_one_line_exit_2_and_nothing_written(capsys, files, case, expected):
    traces = files / "traces.jsonl"
    extra = ["--domain", files / "domain.pddl", "--problem", files / "problem.pddl"]
    if case == "missing":
        traces = files / "nope.jsonl"
    elif case == "bad-json":
        traces.write_text(line(["at t1 a"], ["at t1 depot"], operator="(drive t1 a depot)") + "\n{not json\n")
    elif case == "unknown-object":
        traces.write_text(line(["at t9 a"], ["at t9 depot"], operator="(drive t9 a depot)") + "\n")
    elif case == "unknown-predicate":
        traces.write_text(line(["flying t1"], ["at t1 depot"], operator="(drive t1 a depot)") + "\n")
        extra = ["--domain", files / "domain.pddl"]
    else:
        extra = ["--problem", files / "problem.pddl"]
    out = files / "out.pddl"
    code, stdout, err = run_cli(capsys, "learn-operators", traces, "--out", out, *extra)
    assert code == 2
    assert expected in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not out.exists() and stdout == ""


def test_out_that_is_a_directory_is_one_line_and_leaves_nothing_behind(capsys, files):
    out = files / "emptydir"
    out.mkdir()
    before = sorted(p.name for p in files.iterdir())
    code, stdout, err = run_cli(capsys, "learn-operators", files / "traces.jsonl", "--out", out)
    assert code == 2 and stdout == ""
    assert f"--out {out} is a directory" in err and len(err.strip().splitlines()) == 1
    assert sorted(p.name for p in files.iterdir()) == before  # no .emptydir.* temporary file
    assert not list(out.iterdir())
