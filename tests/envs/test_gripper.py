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


def test_a_gripper_with_three_fingers_is_not_offered():
    from surmount.envs.pickplace.world import ROBOTS, PickPlaceConfig
    from surmount.errors import ValidationError

    assert "Jaco" not in ROBOTS
    with pytest.raises(
        ValidationError, match="robot Jaco is not offered: its gripper JacoThreeFingerGripper"
    ):
        PickPlaceConfig(robot="Jaco")


def test_the_scene_still_refuses_a_gripper_with_three_fingers():
    """Past the config (robosuite's own robot name given to the scene), the gripper check stands."""
    from surmount.envs.pickplace.gripper import check_parallel_gripper
    from surmount.errors import ValidationError

    with pytest.raises(
        ValidationError, match="robot Jaco: its gripper JacoThreeFingerGripper has more than two"
    ):
        check_parallel_gripper("Jaco")


def test_sawyer_starts_over_the_pick_bin_with_its_own_gripper_orientation():
    """START_QPOS: Sawyer's end effector starts 1.0 m high over the pick bin's centre, turned as in
    robosuite's Sawyer pose (robosuite's joint noise moves it a little); Kinova3 keeps robosuite's."""
    import mujoco
    import numpy as np

    from surmount.envs.pickplace.world import START_QPOS, PickPlaceConfig, PickPlaceWorld

    world = PickPlaceWorld(PickPlaceConfig(robot="Sawyer"), seed=0)
    try:
        env, robot = world.env, world.env.robots[0]
        site = robot.eef_site_id["right"]
        np.testing.assert_allclose(robot.init_qpos, START_QPOS["Sawyer"])
        for seed in (1, 2):
            world.reset(seed)
            eef = env.sim.data.site_xpos[site]
            assert np.linalg.norm(eef - np.array([*env.bin1_pos[:2], 1.0])) < 0.05, eef
            turned = env.sim.data.site_xmat[site].reshape(3, 3).copy()
            m, d = env.sim.model._model, env.sim.data._data
            d.qpos[robot._ref_joint_pos_indexes] = robot.robot_model.init_qpos
            mujoco.mj_forward(m, d)
            own = d.site_xmat[site].reshape(3, 3)
            angle = np.degrees(np.arccos(np.clip((np.trace(own.T @ turned) - 1) / 2, -1, 1)))
            assert angle < 6.0, angle
    finally:
        world.close()
    kinova = PickPlaceWorld(PickPlaceConfig(robot="Kinova3"), seed=0)
    try:
        np.testing.assert_allclose(kinova.env.robots[0].init_qpos, kinova.env.robots[0].robot_model.init_qpos)
    finally:
        kinova.close()
