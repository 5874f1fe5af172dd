"""Real RoboSuite episodes with the scripted executors (kept short)."""

import pytest

from surmount.agent import PlanningAgent
from surmount.envs.pickplace.executors import scripted_library
from surmount.planning import make_planner

pytestmark = pytest.mark.integration


def test_scripted_agent_solves_pick_and_place(clean_world):
    agent = PlanningAgent(clean_world, scripted_library(), make_planner())
    for ep in range(2):
        r = agent.run_episode(ep, seed=100 + ep)
        assert r.success, r.reason
        assert [x.operator for x in r.executed] == [
            "(pick can pick gripper)",
            "(move pick drop gripper)",
            "(drop can drop gripper)",
        ]
        assert clean_world.info()["robosuite/success"]
        assert r.steps < 400
