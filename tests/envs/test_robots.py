"""Every arm ``--robot`` offers builds a world and steps it (issue 36, item 4)."""

import logging

import numpy as np
import pytest

from surmount.envs.family import family_cli_options

pytestmark = pytest.mark.integration

OFFERED = next(o.choices for o in family_cli_options("PickPlaceCan") if o.field == "robot")


def test_the_offered_arms_are_the_worlds():
    from surmount.envs.pickplace.world import ROBOTS

    assert OFFERED == ROBOTS and "Jaco" not in OFFERED


@pytest.mark.parametrize("robot", OFFERED)
def test_an_offered_arm_builds_a_world_and_steps_it(robot):
    from surmount.envs.pickplace.world import PickPlaceConfig, PickPlaceWorld

    world = PickPlaceWorld(PickPlaceConfig(robot=robot), seed=0)
    try:
        start = np.array(world.env.eef_pos)
        for _ in range(5):
            world.step(np.array([0.0, 0.0, 0.5, -1.0]))
        assert world.steps == 5 and world.env.eef_pos[2] > start[2]  # it obeyed: up
        assert "(at can pick)" in world.detect().literals()
    finally:
        world.close()


def test_iiwa_steps_with_robosuites_own_step_and_says_so_once(caplog):
    from surmount.envs.pickplace.world import PickPlaceConfig, PickPlaceWorld

    caplog.set_level(logging.WARNING, logger="surmount.envs.pickplace.world")
    worlds = [PickPlaceWorld(PickPlaceConfig(robot="IIWA"), seed=0) for _ in range(2)]
    try:
        assert all(w._fast_step is None for w in worlds)
        said = [r.getMessage() for r in caplog.records if "robot IIWA" in r.getMessage()]
        assert len(said) <= 1  # once per process: an earlier test may have said it already
        if said:
            assert "robot0_link_1, which moves; stepping with robosuite's own env.step" in said[0]
    finally:
        for w in worlds:
            w.close()
