"""Two objects, one task (issue 36, item 2): the same domain with more objects, each into its own
cell of bin 2; the detector, the scripted executors and the agent read each object by name."""

import pytest

from surmount.agent import PlanningAgent
from surmount.cli.main import main
from surmount.envs import family
from surmount.envs.pickplace.detector import predicate_table
from surmount.envs.pickplace.geometry import MAX_OBJECTS, drop_cells, target_area
from surmount.envs.pickplace.world import PickPlaceConfig, base_task
from surmount.errors import UnknownNameError, ValidationError
from surmount.planning import make_planner

PAIR = ("can", "milk")


@pytest.mark.parametrize(
    "objects,error,message",
    [
        (("can", "box"), UnknownNameError, r"unknown object 'box'.*Known: bread, can, cereal, milk"),
        (("can", "can"), ValidationError, "objects names can twice"),
        (("can", "milk", "bread"), ValidationError, f"at most {MAX_OBJECTS}"),
    ],
)
def test_bad_objects_are_refused(objects, error, message):
    with pytest.raises(error, match=message):
        PickPlaceConfig(objects=objects)


def test_object_and_objects_do_not_contradict():
    assert PickPlaceConfig(objects=PAIR).task_objects == PAIR
    assert PickPlaceConfig(object="milk", objects=("milk", "can")).task_objects == ("milk", "can")
    assert PickPlaceConfig(object="milk").task_objects == ("milk",)
    with pytest.raises(ValidationError, match="not both"):
        PickPlaceConfig(object="bread", objects=PAIR)


@pytest.mark.parametrize(
    "value,message",
    [("can,can", "names can twice"), ("can,box", "unknown object 'box'"), ("can,milk,bread", "at most")],
)
def test_the_cli_refuses_bad_objects_in_one_line(capsys, tmp_path, value, message):
    code = main(["run", "--objects", value, "--episodes", "1", "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2, err
    assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert not (tmp_path / "o").exists()


def test_the_cells_are_bin_twos_halves():
    cells = drop_cells(2)
    assert list(cells) == ["drop1", "drop2"] and drop_cells(1) == {}
    (a, ra), (b, rb) = cells.values()
    assert a[1] < 0 < b[1] and ra == rb and abs(a[1] - b[1]) >= ra + rb  # apart: no object in both
    assert target_area("drop2") == "drop" and target_area("drop") == "drop" and target_area("pick") == "pick"


def test_the_two_object_task_plans_one_object_at_a_time():
    task = base_task(PAIR)
    assert task.goal.literals() == [
        "(at can drop1)",
        "(at milk drop2)",
        "(not (picked_up can))",
        "(not (picked_up milk))",
    ]
    plan = [str(op) for op in make_planner().solve(task).plan]
    # Without holding(gripper), the shortest plan picks both and drops both (6 steps); the one
    # gripper carries one at a time, and must come back for the second.
    assert plan == [
        "(pick can pick gripper)",
        "(move pick drop1 gripper)",
        "(drop can drop1 gripper)",
        "(move drop1 pick gripper)",
        "(pick milk pick gripper)",
        "(move pick drop2 gripper)",
        "(drop milk drop2 gripper)",
    ]


def test_one_object_plans_and_tables_as_before():
    assert [str(op) for op in make_planner().solve(base_task()).plan] == [
        "(pick can pick gripper)",
        "(move pick drop gripper)",
        "(drop can drop gripper)",
    ]
    keys = predicate_table().keys
    assert len(keys) == 16 and keys[0] == "at(can,drop)" and "holding(gripper)" not in keys


def test_the_two_object_table_has_each_objects_rows():
    keys = set(predicate_table(PAIR).keys)
    for obj in PAIR:
        assert {f"at({obj},{a})" for a in ("pick", "drop", "drop1", "drop2")} <= keys
        assert {f"grasped({obj})", f"picked_up({obj})", f"over(gripper,{obj})"} <= keys
    assert {"holding(gripper)", "at_gripper(gripper,drop1)", "at_gripper(gripper,drop2)"} <= keys


# -------------------------------------------------------------------- the simulator


@pytest.fixture(scope="module")
def pair_world():
    from surmount.envs.pickplace.world import PickPlaceWorld

    w = PickPlaceWorld(PickPlaceConfig(objects=PAIR), seed=0)
    yield w
    w.close()


@pytest.mark.integration
def test_the_detector_reads_each_object_by_its_body(pair_world):
    w = pair_world
    w.reset(0)
    det = w.detector
    assert det.objects == PAIR and w.env.target_body_ids.keys() == set(PAIR)
    assert det.geometry["can"].body != det.geometry["milk"].body
    assert det.geometry["can"].grasp_dz == 0.0 and det.geometry["milk"].grasp_dz > 0.03
    state = set(w.detect().literals())
    assert {"(at can pick)", "(at milk pick)", "(at_gripper gripper pick)", "(open gripper)"} <= state
    assert not {a for a in state if "picked_up" in a or "holding" in a or "grasped" in a}
    data = w.env.sim.data
    for obj in PAIR:
        assert (w.sensors(obj).obj == data.body_xpos[det.geometry[obj].body]).all()


@pytest.mark.integration
def test_the_scripted_pick_takes_its_operators_object(pair_world):
    w = pair_world
    w.reset(1)
    pick = w.task.ground_operator("pick", "milk", "pick", "gripper")
    result = (
        family("PickPlaceCan").make_library().executors("pick")[0].execute(w, pick, w.expected_effects(pick))
    )
    assert result.succeeded, result
    after = set(w.detect().literals())
    assert {"(picked_up milk)", "(grasped milk)", "(holding gripper)", "(at can pick)"} <= after
    assert "(picked_up can)" not in after and "(grasped can)" not in after
    assert w.sensors().grasped and (w.sensors().obj == w.sensors("milk").obj).all()


@pytest.mark.integration
def test_a_two_object_episode_reaches_the_goal(pair_world):
    fam = family("PickPlaceCan")
    agent = PlanningAgent(pair_world, fam.make_library(), make_planner())
    result = agent.run_episode(0, seed=0)
    assert result.success and result.reason == "goal reached" and not result.impasses, result.reason
    ops = [r.operator for r in result.executed]
    assert len(ops) == 7 and ops[2] == "(drop can drop1 gripper)" and ops[6] == "(drop milk drop2 gripper)"
    state = set(pair_world.detect().literals())
    assert {"(at can drop1)", "(at milk drop2)"} <= state and "(holding gripper)" not in state
