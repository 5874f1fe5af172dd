"""The numeric grid (§3.5), its STRIPS compilation and the numeric A*: the same plans either way."""

import pytest

from surmount.errors import ValidationError
from surmount.learning.grid import GridConfig, GridState, GridTask, NumericCondition
from surmount.learning.grid_compile import compile_task
from surmount.learning.grid_search import grid_astar, validate_grid_plan
from surmount.planning import PlanStatus, make_planner, validate_plan
from surmount.symbolic import domain_to_pddl, parse_domain, parse_problem, task_to_pddl
from surmount.symbolic.atoms import Conjunction
from tests.learning._grid_examples import AT, AT_GRIPPER, CAN, DROP, GRIPPER, PICK, pickplace_task


def test_distances_become_five_centimetre_cells_clipped_to_the_grid():
    cfg = GridConfig()
    assert [cfg.to_cells(d) for d in (0.0, 0.049, 0.05, 0.26, 9.99, 100.0, -1.0)] == [0, 0, 1, 5, 199, 200, 0]


def test_compiled_operators_read_as_cells_and_successors():
    compiled = compile_task(pickplace_task())
    text = domain_to_pddl(compiled.task.domain)
    assert ":parameters (?g - gripper ?from0 - cell ?to1 - cell)" in text
    assert "(and (at_gripper ?g pick ?from0) (cell-next ?to1 ?from0))" in text
    assert (
        "(and (at_gripper ?g pick ?to1) (not (at_gripper ?g pick ?from0)) (increase (total-cost) 1))" in text
    )
    assert "(and (at_gripper ?g pick cell0) (not (grasped ?o)))" in text
    init = task_to_pddl(compiled.task)
    assert "(at_gripper gripper pick cell3)" in init and "(cell-next cell5 cell6)" in init
    assert "(at can drop cell1)" in init.split(":goal")[1]


def test_numeric_and_compiled_semantics_give_the_same_plan():
    task = pickplace_task()
    numeric = grid_astar(task)
    assert numeric.status is PlanStatus.SOLVED
    expected = ["(reach gripper)"] * 3 + ["(grasp gripper can)"] + ["(carry can)"] * 3
    assert [str(op) for op in numeric.plan] == expected
    compiled = compile_task(task)
    for search in ("bfs", "astar"):
        result = make_planner("pyperplan", cached=False, search=search, heuristic="hmax").solve(compiled.task)
        assert result.solved and validate_plan(compiled.task, result.plan)[0]
        decoded = compiled.decode_plan(result.plan)
        assert [str(op) for op in decoded] == expected
        assert validate_grid_plan(task, decoded) == (True, "valid")


@pytest.mark.integration
def test_fast_downward_plans_the_compiled_grid_at_the_numeric_optimum():
    pytest.importorskip("up_fast_downward")
    task = pickplace_task(unit_costs=False)
    numeric = grid_astar(task)
    compiled = compile_task(task)
    result = make_planner("fast-downward", cached=False).solve(compiled.task)
    assert result.solved and result.cost == numeric.cost == 3 * 10 + 20 + 3 * 10
    assert validate_grid_plan(task, compiled.decode_plan(result.plan))[0]


def test_moves_past_the_bounds_are_inapplicable_in_both_semantics():
    task = pickplace_task()
    with pytest.raises(ValidationError, match=r"goal on \(at can drop\) needs values outside \[0, 6\]"):
        GridTask(
            task.domain,
            task.objects,
            task.init,
            Conjunction(),
            frozenset({NumericCondition.eq(AT(CAN, DROP), 7)}),
            6,
        )
    # The can can only move closer: no plan from 4 cells up to 5, in either semantics.
    up = GridTask(
        task.domain,
        task.objects,
        task.init,
        Conjunction(),
        frozenset({NumericCondition.eq(AT(CAN, DROP), 5)}),
        6,
    )
    assert grid_astar(up).status is PlanStatus.UNSOLVABLE
    compiled = compile_task(up)
    assert make_planner("pyperplan", cached=False).solve(compiled.task).status is PlanStatus.UNSOLVABLE


def test_compiled_grid_domain_round_trips_through_our_parser():
    compiled = compile_task(pickplace_task())
    domain = parse_domain(domain_to_pddl(compiled.task.domain))
    assert domain == compiled.task.domain
    task = parse_problem(task_to_pddl(compiled.task), domain)
    assert task.init == compiled.task.init and task.goal == compiled.task.goal


def test_range_and_negated_conditions_compile_to_range_predicates_and_negations():
    from surmount.learning.grid import GridOperator, NumericEffect
    from surmount.learning.grid_compile import compile_domain
    from surmount.symbolic.atoms import Variable

    g = Variable("?g", AT_GRIPPER.types[0])
    op = GridOperator(
        "nudge",
        (g,),
        numeric_precondition=frozenset(
            {
                NumericCondition(AT_GRIPPER.lifted(g, PICK), 2, 4),
                NumericCondition.ne(AT_GRIPPER.lifted(g, DROP), 3),
            }
        ),
        numeric_effects=frozenset({NumericEffect(AT_GRIPPER.lifted(g, PICK), "assign", 0)}),
        cost=3,
    )
    task = pickplace_task()
    text = domain_to_pddl(compile_domain(task.domain.with_operators([op]), 6))
    assert "(cell-in-2-4 ?r0)" in text and "(at_gripper ?g pick ?r0)" in text
    assert "(not (at_gripper ?g drop cell3))" in text
    assert "(at_gripper ?g pick cell0) (not (at_gripper ?g pick ?from1))" in text
    numeric = GridState.of((), (), {AT_GRIPPER(GRIPPER, PICK): 3, AT_GRIPPER(GRIPPER, DROP): 3})
    ground = op.ground([GRIPPER])
    assert not ground.applicable(numeric, 6)  # drop is at 3: the negated equality fails
    ok = GridState.of((), (), {AT_GRIPPER(GRIPPER, PICK): 3, AT_GRIPPER(GRIPPER, DROP): 5})
    assert ground.apply(ok, 6).value(AT_GRIPPER(GRIPPER, PICK)) == 0


@pytest.mark.parametrize("planner", ["numeric-astar", "pyperplan"])
def test_solve_grid_task_returns_grid_operators_whichever_planner(planner):
    from surmount.learning.grid_search import solve_grid_task

    task = pickplace_task()
    result = solve_grid_task(task, planner)
    assert result.status is PlanStatus.SOLVED and len(result.plan) == 7
    assert validate_grid_plan(task, result.plan)[0]
