import pytest

from surmount.errors import UnknownNameError, ValidationError
from surmount.planning import CachedPlanner, PlanStatus, make_planner, validate_plan
from surmount.planning.pyperplan_planner import PyperplanPlanner
from surmount.symbolic import read_task, restrict
from tests.conftest import IPC, ipc_cases

# Barman and Sokoban p02 are too hard for pyperplan's GBFS within a test budget; Fast Downward
# solves them (see the integration test below).
PYPERPLAN_CASES = [c for c in ipc_cases() if "barman" not in str(c[0]) and "sokoban/p02" not in str(c[1])]


@pytest.mark.parametrize("domain_file,problem_file", PYPERPLAN_CASES, ids=str)
def test_pyperplan_plans_apply_and_reach_goal(domain_file, problem_file):
    task = read_task(domain_file, problem_file)
    result = PyperplanPlanner(timeout_s=60).solve(task)
    assert result.status is PlanStatus.SOLVED, result.message
    assert validate_plan(task, result.plan) == (True, "valid")


@pytest.mark.integration
@pytest.mark.parametrize("domain_file,problem_file", ipc_cases(), ids=str)
def test_fast_downward_plans_apply_and_reach_goal(domain_file, problem_file):
    task = read_task(domain_file, problem_file)
    result = make_planner("fast-downward", cached=False).solve(task, timeout_s=60)
    assert result.status is PlanStatus.SOLVED, result.message
    assert validate_plan(task, result.plan) == (True, "valid")


def test_pickplace_plan(pickplace_task):
    result = make_planner().solve(pickplace_task)
    assert result.lines() == [
        "(pick can pick gripper)",
        "(move pick drop gripper)",
        "(drop can drop gripper)",
    ]


@pytest.mark.parametrize("name", ["pyperplan", pytest.param("fast-downward", marks=pytest.mark.integration)])
def test_unsolvable_after_restriction(pickplace_task, name):
    restricted = restrict(pickplace_task, "move", "pick")
    result = make_planner(name, cached=False).solve(restricted)
    assert result.status is PlanStatus.UNSOLVABLE
    assert result.plan == ()


def test_restricted_replan_routes_around(pickplace_task):
    # from a state where the gripper is at the light switch, forbid move from there: a plan via
    # another location is not possible, but forbidding move *to*... here we forbid (move pick ...)
    # after picking, and the planner must go through another location.
    state = pickplace_task.init.union([])
    picked = pickplace_task.ground_operator("pick", "can", "pick", "gripper").apply(state)
    task = restrict(pickplace_task.with_init(picked), "move", "pick")
    # moving directly from pick is forbidden and there is no other way out of pick: unsolvable
    assert make_planner(cached=False).solve(task).status is PlanStatus.UNSOLVABLE
    # from the light switch, moving on is allowed
    at_switch = pickplace_task.ground_operator("move", "pick", "lightswitch", "gripper").apply(picked)
    result = make_planner(cached=False).solve(task.with_init(at_switch))
    assert result.lines() == ["(move lightswitch drop gripper)", "(drop can drop gripper)"]


def test_timeout_is_enforced():
    task = read_task(IPC / "barman" / "domain.pddl", IPC / "barman" / "p01.pddl")
    result = PyperplanPlanner(timeout_s=0.3).solve(task)
    assert result.status is PlanStatus.TIMEOUT
    assert result.stats.time_s < 2.0


@pytest.mark.integration
def test_fast_downward_timeout_is_enforced():
    task = read_task(IPC / "sokoban" / "domain.pddl", IPC / "sokoban" / "p02.pddl")
    result = make_planner("fast-downward", cached=False, config="astar-lmcut").solve(task, timeout_s=0.05)
    assert result.status is PlanStatus.TIMEOUT


def test_cache_hits_on_same_state(pickplace_task):
    planner = CachedPlanner(PyperplanPlanner())
    first = planner.solve(pickplace_task)
    second = planner.solve(pickplace_task.with_init(pickplace_task.init.union([])))
    assert first.plan == second.plan
    assert (planner.hits, planner.misses) == (1, 1)
    assert second.stats.cached and not first.stats.cached


def test_goal_already_true(pickplace_task):
    done = pickplace_task.with_init(pickplace_task.init.union([pickplace_task.atom("at", "can", "drop")]))
    result = make_planner(cached=False).solve(done)
    assert result.solved and result.plan == ()


def test_bad_arguments():
    with pytest.raises(UnknownNameError, match="did you mean 'pyperplan'"):
        make_planner("pyperplam")
    with pytest.raises(ValidationError, match="timeout_s"):
        PyperplanPlanner(timeout_s=0)
    with pytest.raises(UnknownNameError, match="heuristic"):
        PyperplanPlanner(heuristic="hfff")
