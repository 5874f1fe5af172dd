"""The §6.3 lifted operator learner on hand-checked Door transitions: learning, splitting, merging."""

import pytest

from surmount.learning.grid import GridState
from surmount.learning.operators import (
    AbstractTransitionTracker,
    Constraint,
    LiftedOperatorLearner,
    learn_operator,
    merge_operators,
    split_operator,
)
from surmount.symbolic import domain_to_pddl, parse_domain
from surmount.symbolic.atoms import Object
from tests.learning._grid_examples import (
    ACTIVATE,
    AT,
    AT_GRIPPER,
    CAN,
    DOOR_OBJ,
    DROP,
    GRASPED,
    GRIP,
    GRIPPER,
    LOCKED,
    SIGNATURE,
)

LIFT = frozenset({"pick", "drop", "gripper"})  # §3.1 object_generalization


def door(locked: bool, gripper_cells: int, can_cells: int = 7, gripper: Object = GRIPPER) -> GridState:
    return GridState.of(
        {GRASPED(CAN), *([LOCKED(DOOR_OBJ)] if locked else [])},
        [] if locked else [LOCKED(DOOR_OBJ)],
        {AT_GRIPPER(gripper, ACTIVATE): gripper_cells, AT(CAN, DROP): can_cells},
    )


def test_one_transition_gives_lifted_booleans_near_fluents_and_a_unit_decrease():
    op = learn_operator(door(True, 2), door(False, 1), LIFT, name="a7", steps=30)
    assert op is not None
    assert op.to_pddl() == (
        "(:action a7\n"
        "  :parameters (?gripper0 - gripper)\n"
        "  :precondition (and (grasped can) (locked door) (= (at_gripper ?gripper0 activate) 2))\n"
        "  :effect (and (not (locked door)) (decrease (at_gripper ?gripper0 activate) 1) (increase (total-cost) 40)))"
    )  # (at can drop) = 7 > 3 cells is not a precondition; cost = 30 steps + 5 x 2 effects


def test_no_change_learns_nothing_and_a_jump_is_an_assignment():
    assert learn_operator(door(True, 2), door(True, 2), LIFT) is None
    op = learn_operator(door(True, 2), door(True, 9), LIFT)
    assert "(assign (at_gripper ?gripper0 activate) 9)" in op.to_pddl()


def test_splitting_gives_one_operator_per_effect_with_only_its_variables():
    op = learn_operator(door(True, 2), door(False, 1), LIFT, name="a7", steps=30)
    parts = split_operator(op)
    assert [p.name for p in parts] == ["a7_0", "a7_1"]
    assert [str(next(iter(p.delete_effects))) for p in parts[:1]] == ["(locked door)"]
    assert not parts[0].numeric_effects and [e.kind for e in parts[1].numeric_effects] == ["decrease"]
    assert all(p.cost == 40 and p.parameters == op.parameters for p in parts)


def test_reached_constraint_keeps_the_operator_grounded_and_a_failed_one_forbids_the_start_value():
    unlocked = Constraint(false=frozenset({LOCKED(DOOR_OBJ)}))
    grounded = learn_operator(door(True, 2), door(False, 1), LIFT, constraint=unlocked)
    assert grounded.parameters == () and "(= (at_gripper gripper activate) 2)" in grounded.to_pddl()
    reach_drop = Constraint(values=((AT(CAN, DROP), 0),))
    failed = learn_operator(
        door(True, 2, can_cells=3), door(False, 1, can_cells=3), LIFT, constraint=reach_drop
    )
    text = failed.to_pddl()
    assert (
        "(or (> (at can ?location0) 3) (< (at can ?location0) 3))" in text
        and "(= (at can ?location0) 3)" not in text
    )


def test_merge_joins_nearby_values_and_refuses_far_ones():
    a = split_operator(learn_operator(door(True, 2), door(False, 1), LIFT, name="a0"))[0]
    b = split_operator(learn_operator(door(True, 1), door(False, 0), LIFT, name="a1"))[0]
    merged = merge_operators(a, b, ray_of_merge=3)
    assert merged is not None and merged.name == "a1_0"
    assert "(>= (at_gripper ?v0 activate) 1) (<= (at_gripper ?v0 activate) 2)" in merged.to_pddl()
    c = learn_operator(door(True, 0, can_cells=3), door(False, 0, can_cells=3), LIFT, name="a2")
    assert merge_operators(a, c) is None  # c also requires (at can drop) = 3: other numeric fluents


def test_learner_integrates_duplicates_merges_and_keeps_the_weaker_precondition():
    other = Object("gripper2", GRIP)
    learner = LiftedOperatorLearner(SIGNATURE, LIFT | {"gripper2"})
    assert learner.observe(door(True, 2), door(False, 1), steps=30) == ["a0_0", "a0_1"]
    assert learner.observe(door(True, 2), door(False, 1), steps=5) == []  # seen: ignored
    # The same transition by another gripper lifts to the same operators; the cheaper cost is kept.
    assert learner.observe(door(True, 2, gripper=other), door(False, 1, gripper=other), steps=3) == [
        "a0_0",
        "a0_1",
    ]
    assert {op.cost for op in learner.operators.values()} == {13}
    # Unlocking from 3 cells: same effects, value within 3 of 2 -> both parts merged into [2, 3].
    assert learner.observe(door(True, 3), door(False, 2), steps=3) == ["a0_0", "a0_1"]
    assert (
        "(>= (at_gripper ?v0 activate) 2) (<= (at_gripper ?v0 activate) 3)"
        in learner.operators["a0_0"].to_pddl()
    )
    # Approaching from 9 cells: no numeric precondition (> 3), weaker than a0_1, which it replaces.
    assert learner.observe(door(True, 9), door(True, 8), steps=3) == ["a3_0"]
    assert sorted(learner.operators) == ["a0_0", "a3_0"]
    assert (
        learner.operators["a3_0"].to_pddl().splitlines()[2]
        == "  :precondition (and (grasped can) (locked door))"
    )


def test_tracker_counts_steps_between_abstract_changes():
    tracker = AbstractTransitionTracker(LiftedOperatorLearner(SIGNATURE, LIFT))
    for s in [door(True, 2)] * 4:
        assert tracker.step(s) == []
    assert tracker.step(door(False, 1)) == ["a0_0", "a0_1"]
    assert tracker.learner.operators["a0_0"].cost == 4 + 5 * 2


def test_learned_domain_is_plain_pddl_for_our_parser_and_fast_downward():
    learner = LiftedOperatorLearner(SIGNATURE, LIFT)
    learner.observe(door(True, 2), door(False, 1), steps=30)
    learner.observe(door(True, 3), door(True, 2), steps=10)
    domain = learner.strips_domain(max_cells=10)
    text = domain_to_pddl(domain)
    assert "(:action a0_0" in text and "(at_gripper ?gripper0 activate cell2)" in text
    assert parse_domain(text) == domain
    numeric = learner.domain().to_pddl()  # the original's PDDL 2.1 form, for a Metric-FF user
    assert (
        "(:functions (at_gripper ?x0 - gripper ?x1 - location) (at ?x0 - obj ?x1 - location) (total-cost))"
        in numeric
    )
    assert "(decrease (at_gripper ?v0 activate) 1)" in numeric  # merged: canonical names
    from surmount.learning.grid import GridTask
    from surmount.learning.grid_compile import compile_task
    from surmount.symbolic.atoms import Conjunction

    task = GridTask(
        learner.domain(),
        (CAN, GRIPPER, DOOR_OBJ),
        door(True, 3),
        Conjunction(frozenset(), frozenset({LOCKED(DOOR_OBJ)})),
        frozenset(),
        10,
    )
    compiled = compile_task(task)
    from surmount.planning import make_planner

    names = ["pyperplan"]
    try:
        import up_fast_downward  # noqa: F401

        names.append("fast-downward")
    except ImportError:
        pass
    for name in names:
        result = make_planner(name, cached=False).solve(compiled.task)
        assert result.solved, (name, result.message)
        # The approach from 3 merged into a0_1 (now 2 <= at_gripper <= 3), then a0_0 unlocks at 2.
        assert [str(op) for op in compiled.decode_plan(result.plan)] == ["(a0_1 gripper)", "(a0_0 gripper)"]


@pytest.mark.parametrize("steps", [-1])
def test_negative_steps_are_misuse(steps):
    from surmount.errors import ValidationError

    with pytest.raises(ValidationError, match="steps must be >= 0"):
        LiftedOperatorLearner(SIGNATURE, LIFT).observe(door(True, 2), door(False, 1), steps=steps)
