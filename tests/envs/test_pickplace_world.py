"""The Pick&Place scene, detector and world on the real simulator."""

import numpy as np
import pytest

from surmount.envs.pickplace.detector import KEYS, goal_encoding

pytestmark = pytest.mark.integration


def literals(world):
    return set(world.detect().literals())


def test_initial_state_and_vector(clean_world):
    w = clean_world
    w.reset(seed=3)
    lits = literals(w)
    assert {"(at can pick)", "(at_gripper gripper pick)", "(open gripper)"} <= lits
    assert not {"(at can drop)", "(picked_up can)", "(grasped can)", "(light_off)", "(locked door)"} & lits
    vec = w.goal_vector()
    assert vec.shape == (16,) and vec.dtype == np.float32
    # the vector's truth (through the goal encoding's thresholds) equals the boolean state
    np.testing.assert_array_equal(goal_encoding().truth(vec), np.array(w.detector.readings().truth))
    assert len(KEYS) == 16 and KEYS[0] == "at(can,drop)"


def test_seeding_reproduces_the_scene(clean_world):
    w = clean_world
    w.reset(seed=11)
    a = w.observation()
    w.reset(seed=12)
    w.reset(seed=11)
    np.testing.assert_array_equal(a, w.observation())


def test_light_off_masks_the_detector(clean_world):
    w = clean_world
    w.env.set_layout(w.env.layout.replace(light_on=False))
    w.reset(seed=3)
    lits = literals(w)
    assert "(light_off)" in lits and "(locked door)" in lits
    assert not any(lit.startswith(("(at ", "(at_gripper", "(grasped", "(over")) for lit in lits)
    assert (w.area_distances()[:5] == 10.0).all() and w.area_distances()[5] < 10.0


def test_light_switch_toggles_on_entry(clean_world):
    w = clean_world
    w.env.set_layout(w.env.layout.replace(light_on=False))
    w.reset(seed=3)
    from surmount.envs.pickplace.executors import goto

    target = w.area_position("lightswitch")
    for _ in range(200):
        w.step(goto(w.sensors().eef, target, -1.0, max_speed=0.6))
        if w.env.light_on:
            break
    assert w.env.light_on and "(at_gripper gripper lightswitch)" in literals(w)


def test_the_detector_table_derives_masks_and_goal_keys():
    from surmount.envs.pickplace.detector import TABLE

    masked = {TABLE.keys[i] for i in TABLE.masked}
    assert masked == {
        "at(can,drop)",
        "at(can,pick)",
        "at_gripper(gripper,activate)",
        "at_gripper(gripper,drop)",
        "at_gripper(gripper,lightswitch)",
        "at_gripper(gripper,pick)",
        "grasped(can)",
        "locked(door)",
        "open(door)",
        "over(gripper,can)",
    }
    assert "over(gripper,can)" not in TABLE.goal_keys() and "locked(door)" in TABLE.goal_keys()


def test_light_off_blinds_the_detector_as_its_table_says(clean_world):
    from surmount.envs.pickplace.detector import TABLE
    from surmount.novelties import apply_novelties

    apply_novelties(clean_world, "Lightoff", seed=0)
    clean_world.reset(seed=3)
    lits = literals(clean_world)
    assert "(locked door)" in lits and "(light_off)" in lits and "(at can pick)" not in lits
    vec = clean_world.goal_vector()
    assert vec[TABLE.index("at(can,pick)")] == 10.0 and vec[TABLE.index("locked(door)")] == 1.0


@pytest.mark.integration
def test_reach_where_i_holds_starts_at_the_failed_move(clean_world):
    """I of a failed *move* says the can is at the pick (the detector still sees it there after
    the pick, which the model deletes): reach(where=I) must not rule that plan out."""
    from surmount.agent import PlanningAgent
    from surmount.envs import family
    from surmount.novelties import apply_novelties, revert_novelties
    from surmount.planning import make_planner

    fam, world = family("PickPlaceCan"), clean_world
    novelties = apply_novelties(world, "Door", seed=0)
    try:
        impasse = PlanningAgent(world, fam.make_library(), make_planner()).run_episode(0, seed=0).impasses[0]
        where = fam.initiation(impasse.state_before)
        assert world.task.atom("at", "can", "pick") in where.positive
        world.reset(1)
        op, result = PlanningAgent(world, fam.make_library(), make_planner()).reach("move", where=where.holds)
    finally:
        revert_novelties(world, novelties)
    assert op == impasse.operator and result.steps > 0
