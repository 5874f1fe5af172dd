"""A search space for every Pick&Place operator (issue 33): the parametrised pick and drop at
their defaults are the scripted ones step for step; another point of the space moves otherwise."""

import numpy as np
import pytest

from surmount.agent import PlanningAgent
from surmount.envs import family
from surmount.envs.pickplace.executors import DROP_PARAMETERS, PICK_PARAMETERS, scripted_library
from surmount.executors import ExecutorLibrary
from surmount.planning import make_planner

pytestmark = pytest.mark.integration


def test_every_operator_has_a_search_space():
    spaces = family("PickPlaceCan").parametrised
    assert set(spaces) == {"pick", "move", "drop"}
    assert spaces["pick"].parameters == PICK_PARAMETERS and spaces["drop"].parameters == DROP_PARAMETERS
    for spec in spaces.values():  # every default inside its own range
        for p in spec.parameters:
            if p.choices is None:
                assert p.low <= p.default <= p.high, p.name


def _episode(world, library, seed=7):
    result = PlanningAgent(world, library, make_planner()).run_episode(0, seed=seed)
    return result.success, result.steps, tuple(np.round(world.env.eef_pos, 9))


def test_pick_and_drop_at_their_defaults_are_the_scripted_ones(clean_world):
    spaces = family("PickPlaceCan").parametrised
    scripted = scripted_library()
    searched = ExecutorLibrary(
        [spaces["pick"].make("pick/p", {}), *scripted.executors("move"), spaces["drop"].make("drop/p", {})]
    )
    assert _episode(clean_world, scripted) == _episode(clean_world, searched)
    slow = ExecutorLibrary(
        [spaces["pick"].make("pick/p", {"lift_speed": 0.2}), *scripted.executors("move"), *scripted.executors("drop")]
    )
    success, steps, _ = _episode(clean_world, slow)
    assert success and steps != _episode(clean_world, scripted)[1]
