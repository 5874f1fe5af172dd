"""Executors as options: a skill executor hands over to control executors; results nest; every
kind of executor saves and loads; the agent records its transitions and plans on its own model."""

import json

import pytest

from surmount.agent import EventLog, PlanningAgent
from surmount.envs import family
from surmount.errors import ValidationError
from surmount.executors import Executor, Option
from surmount.executors.skills import sequence_executor
from surmount.executors.store import load_executor, save_executor
from surmount.novelties import apply_novelties
from surmount.planning import make_planner
from tests.families.pointrooms import register

register()


def _gate_world():
    fam = family("PointRooms")
    world = fam.world()
    apply_novelties(world, "Gate", seed=0)
    return fam, world


def _through_button(fam, world):
    lib = {x.name: x for x in fam.make_library()}
    t = world.task
    options = [
        (lib["move/scripted"], t.ground_operator("move", "home", "button", "r")),
        (lib["move/scripted"], t.ground_operator("move", "button", "goal", "r")),
    ]
    return sequence_executor("move/via-button", "move", options, novelty_pattern=frozenset({"Gate"}))


def test_a_skill_executor_nests_its_children_in_events(tmp_path):
    fam, world = _gate_world()
    library = fam.make_library()
    library.add(_through_button(fam, world))
    events = EventLog(tmp_path / "events.jsonl")
    agent = PlanningAgent(world, library, make_planner(), events=events, novelty_patterns=frozenset({"Gate"}))
    result = agent.run_episode(0, seed=0)
    events.close()
    assert result.success and not result.impasses
    moves = [json.loads(line) for line in (tmp_path / "events.jsonl").read_text().splitlines()]
    move = next(e for e in moves if e["event"] == "executor" and e["executor"] == "move/via-button")
    assert move["status"] == "succeeded"
    assert [c["operator"] for c in move["children"]] == ["(move home button r)", "(move button goal r)"]
    assert all(c["executor"] == "move/scripted" and c["status"] == "succeeded" for c in move["children"])
    assert move["steps"] == sum(c["steps"] for c in move["children"])
    # the agent recorded every executor run as a transition a learner can read
    ops = [str(t.operator) for t in agent.transitions]
    assert ops == ["(pick t home r)", "(move home goal r)", "(drop t goal r)"]
    assert all(t.succeeded for t in agent.transitions)


def test_kinds_are_enforced():
    fam, world = _gate_world()
    control = next(iter(fam.make_library()))
    op = world.task.ground_operator("move", "home", "goal", "r")

    class HandsOver:
        def reset(self, world, operator):
            pass

        def act(self, world):
            return Option(control, op)

    wrong = Executor("move/bad", "move", HandsOver(), kind="control")
    world.reset(0)
    with pytest.raises(ValidationError, match="control executor; its policy returned an option"):
        wrong.execute(world, op, world.expected_effects(op))


def test_every_executor_kind_saves_and_loads(tmp_path):
    fam, world = _gate_world()
    skill = _through_button(fam, world)
    save_executor(skill, tmp_path / "skill")
    assert json.loads((tmp_path / "skill" / "executor.json").read_text())["type"] == "sequence"
    back = load_executor(tmp_path / "skill", world.task, fam)
    assert (back.name, back.kind, back.novelty_pattern) == ("move/via-button", "skill", {"Gate"})
    library = fam.make_library()
    library.add(back)
    agent = PlanningAgent(world, library, make_planner(), novelty_patterns=frozenset({"Gate"}))
    assert agent.run_episode(0, seed=1).success
    with pytest.raises(ValidationError, match="no saved executor"):
        load_executor(tmp_path / "nothing", world.task, fam)


def test_restricting_a_ground_operator_keeps_its_other_bindings():
    """First-argument restriction (§5.3) forbids every move out of home; the ground one only
    the failed move, so the planner still goes through the button."""
    from surmount.symbolic.transforms import restrict, restrict_ground

    fam = family("PointRooms")
    task = fam.world().task
    failed = task.ground_operator("move", "home", "goal", "r")
    planner = make_planner()
    assert not planner.solve(restrict(task, "move", "home")).solved
    banned = restrict_ground(task, failed)
    plan = planner.solve(banned.with_init(task.init))
    assert plan.solved and failed not in [
        task.ground_operator(o.name, *(x.name for x in o.objects)) for o in plan.plan
    ]
    assert [str(o) for o in plan.plan][1:3] == ["(move home button r)", "(move button goal r)"]
    assert restrict_ground(banned, failed) is banned  # idempotent
