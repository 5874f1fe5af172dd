"""Execution monitoring blames the operator that broke (issue 33): a token or a can lost during
*move* leaves move's β true, and the check of the rest of the plan's causal links puts the impasse
on *move*, never on *drop*. The paper's monitor (β only, ``monitor: effects``) blames *drop*."""

import json

import numpy as np
import pytest

from surmount.agent import AgentConfig, EventLog, PlanningAgent
from surmount.agent.agent import needed_after
from surmount.envs import family
from surmount.errors import ValidationError
from surmount.novelties import Novelty, apply_novelties
from surmount.planning import make_planner
from tests.families.pointrooms import register

register()


def _agent(world, tmp_path, **config):
    events = EventLog(tmp_path / "events.jsonl")
    lib = family("PointRooms").make_library()
    return PlanningAgent(world, lib, make_planner(), AgentConfig(**config), events=events), events


def _events(tmp_path, kind):
    lines = (tmp_path / "events.jsonl").read_text().splitlines()
    return [e for e in map(json.loads, lines) if e["event"] == kind]


def test_needed_after_is_the_triangle_table():
    world = family("PointRooms").world()
    task = world.task
    plan = [task.ground_operator(*s.split()) for s in ("pick t home r", "move home goal r", "drop t goal r")]
    needs = needed_after(plan, task.goal.positive)
    assert {str(a): by for a, by in needs[0].items()} == {
        "(at r home)": "(move home goal r)",
        "(holding t)": "(drop t goal r)",
    }  # drop adds the goal
    # after move: drop needs the token held and the robot at the goal
    assert {str(a) for a in needs[1]} == {"(holding t)", "(at r goal)"}
    assert {str(a): by for a, by in needs[2].items()} == {"(token_at t goal)": "goal"}


def test_a_token_lost_mid_carry_is_blamed_on_move(tmp_path):
    world = family("PointRooms").world()
    apply_novelties(world, "Slip", seed=0)
    agent, events = _agent(world, tmp_path, snapshots=True)
    result = agent.run_episode(0, seed=0)
    events.close()
    assert not result.success
    assert [i.operator.name for i in result.impasses] == ["move"]
    impasse = result.impasses[0]
    assert impasse.check == "causal_link" and impasse.lost == ("(holding t)",)
    assert "(holding t)" not in impasse.state_after.literals()
    assert "drop" not in [r.operator.split()[0].strip("(") for r in result.executed]
    (unexpected,) = _events(tmp_path, "unexpected")
    assert unexpected["operator"] == "(move home goal r)"
    assert unexpected["lost"] == {"(holding t)": "(drop t goal r)"}
    (blame,) = _events(tmp_path, "blame")
    assert blame["why"] == "no plan from the state it left"
    assert _events(tmp_path, "impasse")[0]["check"] == "causal_link"


def test_the_papers_monitor_blames_drop(tmp_path):
    world = family("PointRooms").world()
    apply_novelties(world, "Slip", seed=0)
    agent, events = _agent(world, tmp_path, monitor="effects")
    result = agent.run_episode(0, seed=0)
    events.close()
    assert [i.operator.name for i in result.impasses] == ["drop"]
    assert result.impasses[0].check == "effects"
    assert _events(tmp_path, "unexpected") == []


def test_an_unexpected_state_is_replanned_first_then_blamed(tmp_path):
    """The token rolls back home: the re-plan picks it again; the second loss blames move."""
    world = family("PointRooms").world()
    world.slip = "home"
    agent, events = _agent(world, tmp_path)
    result = agent.run_episode(0, seed=0)
    events.close()
    ops = [r.operator for r in result.executed]
    assert ops == ["(pick t home r)", "(move home goal r)", "(move goal home r)"] + ops[:2]
    assert [i.operator.name for i in result.impasses] == ["move"]
    assert [e["times"] for e in _events(tmp_path, "unexpected")] == [1, 2]
    assert _events(tmp_path, "blame")[0]["why"] == "deleted needed facts 2 times"


def test_a_recovered_slip_is_no_impasse(tmp_path):
    """Lost once, then carried: the re-plan alone recovers, no impasse is recorded."""
    world = family("PointRooms").world()
    world.slip = "home"
    step = world.step

    def once(action):
        step(action)
        if world.slip and world.token[0] < 0.4 and world.pos[0] > 0.5:
            world.slip = None  # the token rolled home: it will not slip again

    world.step = once
    agent, _ = _agent(world, tmp_path)
    result = agent.run_episode(0, seed=0)
    assert result.success, result.reason
    assert result.impasses == []


def test_no_unexpected_state_without_a_novelty(tmp_path):
    world = family("PointRooms").world()
    agent, events = _agent(world, tmp_path)
    for ep in range(3):
        assert agent.run_episode(ep, seed=ep).success
    events.close()
    assert _events(tmp_path, "unexpected") == []


@pytest.mark.parametrize("bad", [{"monitor": "beta"}, {"lost_limit": 0}])
def test_bad_monitor_config(bad):
    with pytest.raises(ValidationError, match=next(iter(bad))):
        AgentConfig(**bad)


class OpenMidway(Novelty):
    """A test novelty (not registered): the gripper opens for a moment each time it has carried
    the can 8 cm, so that the can falls during *move* (whose β, the gripper at the drop area,
    still holds at the end); a new grasp works, and the next carry loses the can again."""

    family = "PickPlaceCan"
    CARRIED = 0.08
    OPEN_STEPS = 15

    def _apply(self, world) -> None:
        step, env = world.step, world.env
        lifted_at: list[np.ndarray] = []
        opening = [0]

        def step_opening(action):
            a = np.array(action, dtype=float)
            if world.steps == 0:
                lifted_at.clear()
            eef = np.array(env.eef_pos)
            if not lifted_at and "(grasped can)" in world.detect().literals():
                lifted_at.append(eef)
            if lifted_at and np.linalg.norm(eef[:2] - lifted_at[0][:2]) > self.CARRIED:
                lifted_at.clear()
                opening[0] = self.OPEN_STEPS
            if opening[0] > 0:
                opening[0] -= 1
                a[-1] = -1.0  # open
            step(a)

        world.step = step_opening

    def _revert(self, world) -> None:
        del world.step


@pytest.mark.integration
@pytest.mark.parametrize("monitor,blamed", [("plan", "move"), ("effects", "drop")])
def test_a_can_dropped_mid_transport_is_blamed_on_move(clean_world, tmp_path, monitor, blamed):
    from surmount.envs.pickplace.executors import scripted_library

    clean_world.reset(5)
    nov = OpenMidway(seed=0)
    nov.apply(clean_world)
    try:
        agent = PlanningAgent(clean_world, scripted_library(), make_planner(), AgentConfig(monitor=monitor))
        result = agent.run_episode(0, seed=5)
    finally:
        nov.revert(clean_world)
    assert not result.success
    assert result.impasses and result.impasses[0].operator.name == blamed, result.reason
    if monitor == "plan":
        assert "(picked_up can)" in result.impasses[0].lost
