"""The Driving family's parametrised executors (stage 2 of the unified agent on a second domain)."""

from __future__ import annotations

from surmount.agent import PlanningAgent
from surmount.envs import family
from surmount.envs.driving.executors import DRIVE_PARAMETERS, scripted_library
from surmount.planning import make_planner


def _agent(world) -> PlanningAgent:
    return PlanningAgent(world, scripted_library(), make_planner(), task=world.task)


def test_reach_with_where_passes_operators_of_that_name_elsewhere(clean_world):
    """reach(name, where=...) drives through the plan's earlier goforwards to the one where
    ``where`` holds (the unified agent starts its trials where I of the impasse holds)."""
    world = clean_world
    world.fix_task("s4", "e", "s3")  # the plan: goforward s4 j3, then goforward j3 s3
    try:
        world.reset(0)
        first, _ = _agent(world).reach("goforward")
        world.reset(0)
        at_j3 = world.task.atom("at", "j3")
        second, result = _agent(world).reach("goforward", where=lambda s: at_j3 in s.atoms)
    finally:
        world.fix_task()
    assert str(first) == "(goforward s4 j3 e e)"
    assert str(second) == "(goforward j3 s3 e e)" and result.steps > 0


def test_the_parametrised_goforward_at_its_defaults_is_the_scripted_one(clean_world):
    world = clean_world
    spec = family("Driving").parametrised["goforward"]
    assert {p.name for p in spec.parameters} == {p.name for p in DRIVE_PARAMETERS}
    runs = []
    for executor in (
        scripted_library().candidates("goforward", world.detect(), frozenset())[0],
        spec.make("x", {}),
    ):
        world.reset(2000)
        op, _ = _agent(world).reach("goforward")
        r = executor.execute(world, op, world.expected_effects(op))
        runs.append((r.status, r.steps, world.pose().x, world.pose().y))
    assert runs[0] == runs[1]


def test_a_pass_offset_takes_the_car_past_an_obstacle_and_does_nothing_without_one(clean_world):
    """``pass_offset`` (a control-only parameter, never searched): around an obstacle the sensor
    sees, the reference moves over by ``offset_rate`` of the gap each step, so the controller
    that crashes into the parked car with it at 0 passes it at one lane; with no obstacle in
    sight the car drives exactly as without it."""
    from dataclasses import replace

    from surmount.envs.driving.executors import PRE_NOVELTY
    from surmount.envs.driving.novelties import make_driving_novelties
    from surmount.envs.driving.runs import run_episodes

    world = clean_world
    spec = family("Driving").parametrised["goforward"]
    assert [p.name for p in spec.control_parameters] == ["pass_offset"]
    assert "pass_offset" not in {p.name for p in spec.parameters}  # the search never sets it

    def drive(offset: float):
        r = run_episodes(world, scripted_library(replace(PRE_NOVELTY, pass_offset=offset)), 1, seed=2000)
        return r.episodes[0], (world.pose().x, world.pose().y)

    clear = [drive(0.0), drive(1.0)]
    assert clear[0][0].success and (clear[0][0].steps, clear[0][1]) == (clear[1][0].steps, clear[1][1])
    obstacle = make_driving_novelties("Obstacle", seed=0)[0]
    obstacle.apply(world)
    try:
        crash, passed = drive(0.0)[0], drive(1.0)[0]
    finally:
        obstacle.revert(world)
    assert not crash.success and crash.impasses[0].operator.name == "goforward"
    assert passed.success and not passed.impasses, passed.reason


def test_a_lateral_offset_window_of_the_search_space_passes_the_obstacle(clean_world):
    """The search's generic steering (issue 33): the pre-novelty goforward driven one lane to the
    left (the window's defaults: the whole way) passes the parked car; the search space holds no
    setting of the Obstacle oracle (``avoid_obstacles``)."""
    from surmount.envs.driving.novelties import make_driving_novelties
    from surmount.envs.driving.runs import run_episodes
    from surmount.executors import ExecutorLibrary

    assert "avoid_obstacles" not in {p.name for p in DRIVE_PARAMETERS}
    world = clean_world
    spec = family("Driving").parametrised["goforward"]
    scripted = scripted_library()
    turns = [x for op in ("turnleft", "turnright") for x in scripted.executors(op)]
    obstacle = make_driving_novelties("Obstacle", seed=0)[0]
    obstacle.apply(world)
    try:
        runs = {
            shift: run_episodes(world, ExecutorLibrary([spec.make("g", {"shift": shift}), *turns]), 3, seed=2000)
            for shift in ("none", "window")
        }
    finally:
        obstacle.revert(world)
    assert runs["none"].success_rate < 1.0
    assert runs["window"].success_rate == 1.0, [e.reason for e in runs["window"].episodes]
