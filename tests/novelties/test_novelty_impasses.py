"""A short real run per novelty: the pre-novelty agent meets an impasse on move (kept short)."""

import pytest

from surmount.agent import PlanningAgent
from surmount.envs.pickplace.executors import scripted_library
from surmount.novelties import apply_novelties
from surmount.planning import make_planner

pytestmark = pytest.mark.integration


@pytest.mark.parametrize("spec", ["Hole", "Elevated", "Obstacle", "Door", "Lightoff"])
def test_pre_novelty_agent_hits_impasse_on_move(clean_world, spec):
    apply_novelties(clean_world, spec, seed=0)
    agent = PlanningAgent(clean_world, scripted_library(), make_planner())
    r = agent.run_episode(0, seed=21)
    assert not r.success
    assert [i.operator.name for i in r.impasses] == ["move"]
    assert r.executed[0].succeeded and r.executed[0].operator == "(pick can pick gripper)"
