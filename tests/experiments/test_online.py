"""Issue 35, item 2: online adaptation on PointRooms (``surmount run --adapt``).

The deployed agent runs clean episodes; a novelty is injected at episode 3 and removed at 9,
unannounced. It meets the impasse, adapts on the spot with the unified agent, adds the repair to
its library and succeeds again; after the removal, under Gate the scripted *move* serves again
(the repair's I holds ``locked``, which no longer holds), under Pillar the repair, which the
record says works, goes on succeeding. The run's summary says so, a resumed run is the same run,
and the agent is told nothing at any point.
"""

from __future__ import annotations

import json

import pytest

from surmount.cli.main import main
from tests.families.pointrooms import register

register()

INJECT, REMOVE, EPISODES = 3, 9, 14


def _run(capsys, out, novelty: str, episodes: int = EPISODES, *extra: str) -> dict:
    code = main(
        [
            "run",
            "--env",
            "PointRooms",
            "--novelty",
            novelty,
            "--inject-at",
            str(INJECT),
            "--remove-at",
            str(REMOVE),
            "--episodes",
            str(episodes),
            "--adapt",
            "--stall-steps",
            "10",
            "--out",
            str(out),
            "--quiet",
            *extra,
        ]
    )
    printed = capsys.readouterr()
    assert code == 0, printed.err
    return json.loads((out / "summary.json").read_text())


def _episodes(out) -> list[dict]:
    return [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]


@pytest.mark.parametrize(
    "novelty,after_removal",
    [("Gate", "move/scripted"), ("Pillar", "move/unified/0")],
)
def test_an_injected_novelty_is_met_adapted_to_and_its_removal_handled(
    tmp_path, capsys, novelty, after_removal
):
    out = tmp_path / novelty
    summary = _run(capsys, out, novelty)
    episodes = _episodes(out)
    moved = [e["used"].get("move") for e in episodes]
    # before the novelty: the scripted move
    assert all(e["success"] for e in episodes[:INJECT]) and moved[:INJECT] == ["move/scripted"] * INJECT
    # the impasse, where it was injected, and the adaptation after it
    assert not episodes[INJECT]["success"] and episodes[INJECT]["impasses"] == ["move"]
    adaptation = episodes[INJECT]["adaptation"]
    assert adaptation["accepted"] and adaptation["executor"] == "move/unified/0"
    assert adaptation["stage"] == ("discovery" if novelty == "Gate" else "search")
    assert (out / adaptation["path"] / "executor.json").exists()
    # success returns with the repair, and stays while the novelty is on
    assert all(e["success"] for e in episodes[INJECT + 1 : REMOVE])
    assert set(moved[INJECT + 1 : REMOVE]) == {"move/unified/0"}
    # after the removal (unannounced)
    assert all(e["success"] for e in episodes[REMOVE:]) and set(moved[REMOVE:]) == {after_removal}
    assert sum("adaptation" in e for e in episodes) == 1
    (phase,) = summary["novelties"]
    assert phase["impasse_episode"] == INJECT and phase["impasse_operator"] == "move"
    assert phase["first_success_episode"] == INJECT + 1 and phase["episodes_to_first_success"] == 1
    robot = sum(episodes[i]["steps"] for i in (INJECT, INJECT + 1))
    assert phase["steps_to_first_success"] == robot + adaptation["train_steps"] + adaptation["check_steps"]
    assert phase["success_rate_after"] == 1.0 and phase["success_rate_after_removal"] == 1.0
    assert phase["executors_after_removal"]["move"] == {after_removal: EPISODES - REMOVE}
    assert summary["selection"] == "observed"
    # told nothing: no label to the agent, none to the learner
    events = [json.loads(line) for line in (out / "events.jsonl").read_text().splitlines()]
    assert all(e["novelty_patterns"] == [] for e in events if e["event"] == "episode_start")
    assert [e["episode"] for e in events if e["event"] == "novelty_removed"] == [REMOVE]
    assert json.loads((out / "adapted/0/executor/agent.json").read_text())["novelty"] is None


def test_without_adapting_the_impasse_stays_until_the_novelty_goes(tmp_path, capsys):
    """The same run without --adapt (the check above can fail): no success while Pillar is on."""
    out = tmp_path / "plain"
    code = main(
        ["run", "--env", "PointRooms", "--novelty", "Pillar", "--inject-at", "3", "--remove-at", "9"]
        + ["--episodes", "14", "--selection", "observed", "--out", str(out), "--quiet"]
    )
    assert code == 0
    episodes = _episodes(out)
    assert not any(e["success"] for e in episodes[INJECT:REMOVE])
    assert all(e["success"] for e in episodes[REMOVE:])
    phase = json.loads((out / "summary.json").read_text())["novelties"][0]
    assert phase["first_success_episode"] is None and phase["success_rate_after"] == 0.0


def test_online_the_label_rule_told_nothing_never_tries_the_gate_repair(tmp_path, capsys):
    """The paper's rule with no label tries the scripted *move* first; under Gate it leaves the
    robot where the repair's I no longer holds, so the repair learned online never runs."""
    out = tmp_path / "label"
    summary = _run(capsys, out, "Gate", EPISODES, "--selection", "label")
    episodes = _episodes(out)
    assert episodes[INJECT]["adaptation"]["accepted"]
    assert not any(e["success"] for e in episodes[INJECT:REMOVE])
    assert summary["novelties"][0]["first_success_episode"] is None


def test_a_resumed_online_run_is_the_same_run(tmp_path, capsys):
    whole = tmp_path / "whole"
    parts = tmp_path / "parts"
    _run(capsys, whole, "Pillar")
    _run(capsys, parts, "Pillar", REMOVE + 1)  # after the adaptation: the resume reloads it
    _run(capsys, parts, "Pillar")

    def strip(out):
        return [{k: v for k, v in e.items() if k != "wall_s"} for e in _episodes(out)]

    assert strip(parts) == strip(whole)


def test_the_default_selection_is_the_label_rule_without_adapt(tmp_path, capsys):
    out = tmp_path / "label"
    assert main(["run", "--env", "PointRooms", "--episodes", "1", "--out", str(out), "--quiet"]) == 0
    capsys.readouterr()
    assert "selection: label" in (out / "config.yaml").read_text()
    summary = json.loads((out / "summary.json").read_text())
    assert "novelties" not in summary and "selection" not in summary  # a plain run's summary as before


@pytest.mark.parametrize(
    "argv,message",
    [
        (["--remove-at", "3"], "--remove-at needs --novelty"),
        (["--novelty", "Pillar", "--inject-at", "4", "--remove-at", "4"], "must come after --inject-at 4"),
        (["--novelty", "Pillar", "--remove-at", "20"], "before --episodes 10"),
        (["--agent", "unified"], "--agent needs --adapt"),
        (["--adapt", "--agent", "unifed"], "did you mean 'unified'"),
        (["--adapt", "--set", "search_trial=3"], "did you mean 'search_trials'"),
        (["--selection", "oracle"], "invalid choice: 'oracle'"),
        (["--schedule", "Pillar@2,Gate@1-3"], "novelty phases overlap"),
        (["--schedule", "Pillar@2-12"], "lies past the last episode"),
        (["--schedule", "Pillar"], "is not NAME@START[-END]"),
        (["--schedule", "Pillar@2", "--novelty", "Gate"], "--schedule replaces --novelty"),
    ],
)
def test_bad_online_input_is_one_line(tmp_path, capsys, argv, message):
    code = main(["run", "--env", "PointRooms", "--episodes", "10", "--out", str(tmp_path / "o"), *argv])
    err = capsys.readouterr().err
    assert code == 2 and message in err and len(err.strip().splitlines()) == 1, err
    assert not (tmp_path / "o").exists()


def test_a_schedule_injects_one_novelty_after_another_unannounced(tmp_path, capsys):
    """Two novelties, the first removed before the second: each phase is summarised on its own,
    the clean episodes between them succeed, and the agent is told nothing."""
    out = tmp_path / "schedule"
    code = main(
        ["run", "--env", "PointRooms", "--schedule", "Pillar@2-5,Gate@8", "--episodes", "11"]
        + ["--selection", "observed", "--out", str(out), "--quiet"]
    )
    assert code == 0, capsys.readouterr().err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["schedule"] == ["Pillar@2-5", "Gate@8"]
    phases = [(p["novelty"], p["inject_at"], p["remove_at"]) for p in summary["novelties"]]
    assert phases == [("Pillar", 2, 5), ("Gate", 8, None)]
    episodes = _episodes(out)
    assert [e["novelty"] is not None for e in episodes] == [i in (2, 3, 4, 8, 9, 10) for i in range(11)]
    assert all(e["success"] for e in episodes[:2] + episodes[5:8])
    assert not any(e["success"] for e in episodes[2:5] + episodes[8:])  # no adaptation: impasses stay


def test_an_adaptation_told_nothing_finds_the_earlier_repair_that_serves(tmp_path, capsys):
    """``adapt --selection observed`` with a prior repair of the same novelty: the agent that
    meets the novelty tries the prior where its I holds, without the novelty's name, and meets no
    impasse; a run told nothing and given no prior meets one."""
    common = ["--env", "PointRooms", "--novelty", "Pillar", "--max-steps", "3000", "--eval-every", "500"]
    common += ["--eval-episodes", "3", "--quiet"]
    first = tmp_path / "first"
    assert main(["adapt", *common, "--out", str(first)]) == 0
    assert json.loads((first / "summary.json").read_text())["converged"]
    again = tmp_path / "again"
    argv = ["adapt", *common, "--prior", str(first / "executor"), "--selection", "observed", "--out", str(again)]
    assert main(argv) == 0
    summary = json.loads((again / "summary.json").read_text())
    assert summary["T_adapt"] == 0 and summary["success_post"] == 1.0
    assert "selection: observed" in (again / "config.yaml").read_text()
    capsys.readouterr()
