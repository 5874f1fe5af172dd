"""The fingers come from robosuite's gripper model, so arms other than Kinova3 work (issue 13)."""

import numpy as np
import pytest

pytestmark = pytest.mark.integration


@pytest.mark.parametrize("robot", ["Panda", "Sawyer"])
def test_another_parallel_gripper_reads_open_and_closed(robot):
    from surmount.envs.pickplace.world import PickPlaceConfig, PickPlaceWorld

    world = PickPlaceWorld(PickPlaceConfig(robot=robot), seed=0)
    try:
        det = world.detector
        pads = world.env.robots[0].gripper["right"].important_geoms
        m = world.env.sim.model
        assert det.left_pad == {m.geom_name2id(g) for g in pads["left_fingerpad"]}
        assert m.geom_bodyid[next(iter(det.left_pad))] == det.left_finger
        for action, is_open in ((-1.0, True), (1.0, False), (-1.0, True)):
            for _ in range(20):
                world.step(np.array([0.0, 0.0, 0.0, action]))
            assert ("(open gripper)" in world.detect().literals()) is is_open, (robot, action)
    finally:
        world.close()


def test_kinova3_keeps_its_threshold(world):
    assert world.detector.open_gap_m == pytest.approx(0.13, abs=0.002)


def test_a_gripper_with_three_fingers_is_refused():
    from surmount.envs.pickplace.world import PickPlaceConfig, PickPlaceWorld
    from surmount.errors import ValidationError

    with pytest.raises(
        ValidationError, match="robot Jaco: its gripper JacoThreeFingerGripper has more than two"
    ):
        PickPlaceWorld(PickPlaceConfig(robot="Jaco"), seed=0)
