"""robosuite's PickPlace objects (issue 36): the can by default, step for step as before; milk,
bread and cereal through ``--object``, read by the task, the detector and the scripted executors."""

import hashlib

import numpy as np
import pytest

from surmount.agent import PlanningAgent
from surmount.envs import environment_ids, family
from surmount.envs.pickplace.detector import (
    GRASP_TOP_REACH,
    grasp_offset,
    grip_axis,
    predicate_table,
    rest_limit,
)
from surmount.envs.pickplace.geometry import OBJECTS
from surmount.envs.pickplace.world import PickPlaceConfig, base_task
from surmount.errors import UnknownNameError
from surmount.planning import make_planner


def test_the_objects_are_robosuites_and_the_can_is_the_default():
    assert OBJECTS == ("can", "milk", "bread", "cereal")
    assert PickPlaceConfig().object == "can"
    with pytest.raises(UnknownNameError, match=r"unknown object 'box'.*Known: bread, can, cereal, milk"):
        PickPlaceConfig(object="box")


def test_the_task_names_the_configured_object():
    can, milk = base_task(), base_task("milk")
    assert can.goal.literals() == ["(at can drop)", "(not (picked_up can))"]
    assert milk.goal.literals() == ["(at milk drop)", "(not (picked_up milk))"]
    assert sorted(o.name for o in milk.all_objects if o.type.name == "object") == ["door", "milk"]
    assert "(at milk pick)" in milk.init.literals()
    plan = make_planner().solve(milk).plan
    assert [str(op) for op in plan] == [
        "(pick milk pick gripper)",
        "(move pick drop gripper)",
        "(drop milk drop gripper)",
    ]


def test_the_detector_table_names_the_object():
    keys = predicate_table("milk").keys
    assert keys[0] == "at(milk,drop)" and "grasped(milk)" in keys and "picked_up(milk)" in keys
    assert not [k for k in keys if "can" in k]
    assert [k.replace("milk", "can") for k in keys] == list(predicate_table().keys)


def test_the_geometry_rules_keep_the_cans_constants():
    # the can: 4.0 cm above and below its position, as robosuite's mesh compiles
    assert grasp_offset(0.0398) == 0.0 and grasp_offset(GRASP_TOP_REACH) == 0.0
    assert grasp_offset(0.083) == pytest.approx(0.083 - GRASP_TOP_REACH)
    # a palm lower than the reach (Panda's, 2.1 cm) holds a tall object's top, never the can's
    assert grasp_offset(0.075, palm=0.0212) == pytest.approx(0.075 - 0.0212)
    assert grasp_offset(0.0398, palm=0.0212) == 0.0
    assert rest_limit(-0.0404, 0.10) == 0.10 and rest_limit(-0.075, 0.10) == pytest.approx(0.125)


def test_an_object_has_a_gymnasium_id():
    ids = family("PickPlaceCan").gym_ids
    assert {"surmount/PickPlaceMilk-v0", "surmount/PickPlaceBread-v0", "surmount/PickPlaceCereal-v0"} <= set(
        environment_ids()
    )
    assert ids["surmount/PickPlaceMilk-v0"][0] == {"env": "PickPlaceCan", "config": {"object": "milk"}}


# -------------------------------------------------------------------- the simulator

GOLDEN = {
    # (robot, seed): steps, sha256 of the episode's actions rounded to 1e-9, and the last end-effector
    # position; recorded on main at a71a1db, before objects were configurable
    ("Kinova3", 7): (204, "239fc9cd034c4559", (0.103716, 0.28587, 0.946254)),
    ("Kinova3", 3): (165, "e36c03b6d9b09382", (0.103604, 0.286254, 0.946431)),
    ("Panda", 7): (237, "d374fa61171c1c09", (0.099528, 0.279439, 0.945271)),
    ("Sawyer", 7): (307, "9c2a5e64e83c4071", (0.103716, 0.259452, 0.944682)),
}


def _recorded_episode(world, seed):
    actions = []
    step = world.step

    def recording(action):
        actions.append(np.array(action, dtype=np.float64))
        step(action)

    world.step = recording
    try:
        fam = family("PickPlaceCan")
        result = PlanningAgent(world, fam.make_library(), make_planner()).run_episode(0, seed=seed)
    finally:
        del world.step
    digest = hashlib.sha256(np.round(np.array(actions), 9).tobytes()).hexdigest()[:16]
    return result.success, result.steps, digest, tuple(np.round(world.env.eef_pos, 6))


@pytest.mark.integration
def test_the_can_is_grasped_and_detected_as_before(world):
    det = world.detector
    assert world.object_name == "can" and world.grasp_dz == 0.0
    assert det.object_bottom == pytest.approx(-0.0404, abs=5e-4)
    assert det.object_top == pytest.approx(0.0398, abs=5e-4)
    can = det.geometry["can"]
    assert can.picked_above == 0.10 and can.rest_above == 0.10  # the old constants, exactly


@pytest.mark.integration
@pytest.mark.parametrize(
    "robot,seed",
    [
        ("Kinova3", 7),
        ("Kinova3", 3),
        pytest.param("Panda", 7, marks=pytest.mark.slow),
        pytest.param("Sawyer", 7, marks=pytest.mark.slow),
    ],
)
def test_the_scripted_can_episode_is_the_old_one_action_for_action(world, robot, seed):
    from surmount.envs.pickplace.world import PickPlaceWorld

    w = world if robot == "Kinova3" else PickPlaceWorld(PickPlaceConfig(robot=robot), seed=0)
    try:
        steps, digest, eef = GOLDEN[(robot, seed)]
        assert _recorded_episode(w, seed) == (True, steps, digest, eef)
    finally:
        if w is not world:
            w.close()


@pytest.mark.integration
@pytest.mark.parametrize("obj", ["can", "milk"])
def test_detector_and_scripted_pick_on_an_object(obj):
    from surmount.envs.pickplace.world import PickPlaceWorld

    world = PickPlaceWorld(PickPlaceConfig(object=obj), seed=0)
    try:
        world.reset(0)
        state = world.detect()
        assert {f"(at {obj} pick)", "(at_gripper gripper pick)", "(open gripper)"} <= set(state.literals())
        assert world.detector.table.keys[0] == f"at({obj},drop)"
        lib = family("PickPlaceCan").make_library()
        pick = world.task.ground_operator("pick", obj, "pick", "gripper")
        result = lib.executors("pick")[0].execute(world, pick, world.expected_effects(pick))
        assert result.succeeded, result
        after = set(world.detect().literals())
        assert {f"(picked_up {obj})", f"(grasped {obj})"} <= after
        # the grasp point: the can at its centre; the 16 cm milk carton 3.8 cm above it
        expected = 0.0 if obj == "can" else world.detector.object_top - GRASP_TOP_REACH
        assert world.grasp_dz == pytest.approx(expected) and (obj == "can") == (world.grasp_dz == 0.0)
    finally:
        world.close()


@pytest.mark.integration
def test_symbolic_goals_name_the_worlds_object():
    """The family's goal encoding is the table of the last world built: a milk world's goals name
    the milk, and a can world built after it gets the can's again."""
    from surmount.envs.operator_mdp import make_env

    for obj in ("milk", "can"):
        env = make_env(config={"object": obj}, goals="symbolic")
        try:
            obs, _ = env.reset(seed=0)
            assert env.unwrapped.encoding.describe(obs["desired_goal"]) == [
                f"at({obj},drop)",
                f"not picked_up({obj})",
            ]
        finally:
            env.close()


@pytest.mark.integration
def test_the_pick_turns_the_fingers_across_a_rotated_box():
    """Cereal at seed 11 stands with its 10 cm side 14 deg off the fingers' axis, which open less
    than that: the pick turns the gripper until they close across its 3 cm side, then picks it."""
    from surmount.envs.pickplace.world import PickPlaceWorld

    world = PickPlaceWorld(PickPlaceConfig(object="cereal"), seed=0)
    try:
        world.reset(11)
        assert sorted(world.detector.geometry["cereal"].footprint) == pytest.approx([0.030, 0.100], abs=2e-3)
        narrow = world.object_grip_yaw("cereal")
        off = (narrow - world.finger_yaw() + np.pi / 2) % np.pi - np.pi / 2
        assert abs(np.degrees(off)) > 60  # the long side along the fingers
        lib = family("PickPlaceCan").make_library()
        pick = world.task.ground_operator("pick", "cereal", "pick", "gripper")
        result = lib.executors("pick")[0].execute(world, pick, world.expected_effects(pick))
        assert result.succeeded, result
        off = (world.object_grip_yaw("cereal") - world.finger_yaw() + np.pi / 2) % np.pi - np.pi / 2
        assert abs(np.degrees(off)) < 10
    finally:
        world.close()


@pytest.mark.integration
def test_a_round_object_has_no_grip_axis(world):
    assert world.object_grip_yaw("can") is None


def test_the_grip_axis_is_the_narrow_one_or_the_upright_one():
    """An elongated footprint is gripped across its narrow axis; a square one along the axis whose
    faces stay upright where the fingers hold it (a gable top slopes across its ridge); a round
    one, or one upright on both axes, along any."""
    upright = np.array([[0.04, 0.04], [0.04, 0.04]])
    gable = np.array([[0.024, 0.04], [0.009, 0.04], [0.001, 0.04]])
    assert grip_axis((0.10, 0.03), upright) == 1 and grip_axis((0.03, 0.10), upright) == 0
    assert grip_axis((0.04, 0.04), gable) == 1 and grip_axis((0.04, 0.04), gable[:, ::-1]) == 0
    assert grip_axis((0.052, 0.052), upright) is None
    assert grip_axis((0.04, 0.04), np.zeros((0, 2))) is None


@pytest.mark.integration
def test_the_milk_is_gripped_on_its_gables_upright_ends():
    """robosuite's milk carton has a gable top (its slices 4 cm along the ridge, down to 0.1 cm
    across it) where Panda's short fingers hold it: at seed 17 the pick closed across the ridge
    and held nothing (the run's 2 failures of 20); gripped along the ridge, it picks it."""
    from surmount.envs.pickplace.world import PickPlaceWorld

    world = PickPlaceWorld(PickPlaceConfig(object="milk", robot="Panda"), seed=0)
    try:
        geo = world.detector.geometry["milk"]
        top = world.env.target_slice_extents("milk", np.array([0.0, 0.075]))
        assert top[0] == pytest.approx([0.04, 0.04], abs=2e-3) and top[1][0] < 0.01 < 0.035 < top[1][1]
        assert geo.grip_axis == 1
        world.reset(17)
        lib = family("PickPlaceCan").make_library()
        pick = world.task.ground_operator("pick", "milk", "pick", "gripper")
        result = lib.executors("pick")[0].execute(world, pick, world.expected_effects(pick))
        assert result.succeeded, result
    finally:
        world.close()
