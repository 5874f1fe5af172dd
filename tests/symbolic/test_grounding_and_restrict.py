from surmount.planning import validate_plan
from surmount.symbolic import ground_task, read_task, restrict, static_predicates
from tests.conftest import IPC


def test_pickplace_grounding(pickplace_task):
    names = {str(op) for op in ground_task(pickplace_task)}
    assert "(pick can pick gripper)" in names
    assert "(move pick drop gripper)" in names
    # the door is an object but can never be at a location initially, so drop(door ...) is unreachable
    assert not any("door" in n for n in names)


def test_static_pruning_on_depot():
    task = read_task(IPC / "depot" / "domain.pddl", IPC / "depot" / "p01.pddl")
    statics = {p.name for p in static_predicates(task)}
    assert {"truck", "hoist", "place"} <= statics
    for op in ground_task(task):
        assert (
            op.precondition.positive
            - {a for a in op.precondition.positive if a.predicate.name not in statics}
            <= task.init.atoms
        )


def test_restrict_forbids_only_that_first_argument(pickplace_task):
    restricted = restrict(pickplace_task, "move", "pick")
    names = {str(op) for op in ground_task(restricted, prune_unreachable=False)}
    assert not any(n.startswith("(move pick ") for n in names)
    assert "(move drop pick gripper)" in names and "(pick can pick gripper)" in names
    # states of the original task stay valid for the restricted one
    assert restricted.with_init(pickplace_task.init).init == pickplace_task.init
    assert restrict(restricted, "move", "pick") is restricted


def test_restrict_composes(pickplace_task):
    twice = restrict(restrict(pickplace_task, "move", "pick"), "move", "drop")
    names = {str(op) for op in ground_task(twice, prune_unreachable=False)}
    assert not any(n.startswith(("(move pick ", "(move drop ")) for n in names)
    assert "(move activate drop gripper)" in names


def test_ground_plan_validation(pickplace_task):
    plan = [
        pickplace_task.ground_operator(*s.split())
        for s in ("pick can pick gripper", "move pick drop gripper", "drop can drop gripper")
    ]
    assert validate_plan(pickplace_task, plan) == (True, "valid")
    ok, why = validate_plan(pickplace_task, plan[1:])
    assert not ok and "step 2" in why
