"""The nested hierarchy on Driving: the lane options a learned skill chooses among, episodes that
start at the failure's road, and a skill executor whose options nest in ``events.jsonl``."""

from __future__ import annotations

import json

from surmount.agent import EventLog, PlanningAgent
from surmount.agent.agent import NOT_ON_PLAN
from surmount.envs import family
from surmount.envs.driving.executors import LANE_OPTIONS, scripted_library
from surmount.envs.driving.novelties import make_driving_novelties
from surmount.envs.operator_mdp import OperatorEnv
from surmount.learning.agents import AdaptContext
from surmount.learning.agents.skill import OptionEnv, SkillAgent, SkillConfig, family_options
from surmount.planning import make_planner


def _impasse(world):
    """The failed operator and its failure state (seed 2000's task breaks on the obstacle)."""
    agent = PlanningAgent(world, scripted_library(), make_planner())
    world.reset(2000)
    impasse = agent.run_episode(0, seed=2000).impasses[0]
    return impasse.operator, impasse.state_before


def test_episodes_start_at_the_failure_and_the_left_lane_passes_the_obstacle(clean_world):
    world = clean_world
    for n in make_driving_novelties("Obstacle", seed=0):
        n.apply(world)
    fam = family("Driving")
    op, before = _impasse(world)
    where = fam.initiation(before)
    core = OperatorEnv(fam, world, "goforward", max_episode_steps=600, where=where)
    options = family_options(fam, "goforward")
    assert [x.name for x in options] == [f"goforward/{name}" for name, _ in LANE_OPTIONS]
    env = OptionEnv(core, options, 10, 600, 1.0, -0.001)
    outcome = {}
    for k in (0, 1):  # the lane the car is in; one lane to the left
        env.reset(seed=0)
        assert env._op == op  # the episode starts where the failed operator started
        done = False
        while not done:
            _, _, terminated, truncated, info = env.step(k)
            done = terminated or truncated
        outcome[k] = info["is_success"]
    assert outcome == {0: False, 1: True}


def test_reach_drives_nothing_when_the_plan_never_gets_there(clean_world):
    world = clean_world
    world.reset(0)
    agent = PlanningAgent(world, scripted_library(), make_planner())
    op, result = agent.reach("goforward", where=lambda state: False)
    assert op is None and result.steps == 0 and result.reason.startswith(NOT_ON_PLAN)


def test_a_learned_skill_nests_its_lane_options_in_events(clean_world, tmp_path):
    world = clean_world
    for n in make_driving_novelties("Obstacle", seed=0):
        n.apply(world)
    fam = family("Driving")
    op, before = _impasse(world)
    ctx = AdaptContext(
        fam, op, before, fam.initiation(before), 0, tmp_path, lambda: world, world.task, "Obstacle"
    )
    agent = SkillAgent(SkillConfig(n_steps=16, batch_size=16), ctx)
    agent.setup()
    agent.learn(300)
    assert agent.steps >= 300
    library = scripted_library()
    library.add(agent.executor("goforward/skill"))
    events = EventLog(tmp_path / "events.jsonl")
    runner = PlanningAgent(
        world, library, make_planner(), events=events, novelty_patterns=frozenset({"Obstacle"})
    )
    world.reset(2000)
    runner.run_episode(0, seed=2000)
    events.close()
    lines = [json.loads(line) for line in (tmp_path / "events.jsonl").read_text().splitlines()]
    skill = next(e for e in lines if e["event"] == "executor" and e["executor"] == "goforward/skill")
    names = {f"goforward/{name}" for name, _ in LANE_OPTIONS}
    assert skill["children"] and all(c["executor"] in names for c in skill["children"])
    assert all(c["steps"] <= 10 for c in skill["children"])
    assert skill["steps"] == sum(max(c["steps"], 1) for c in skill["children"])
