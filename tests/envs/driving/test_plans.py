"""Plans on the road graph are valid routes of the simulator's map."""

from __future__ import annotations

import numpy as np

from surmount.envs.driving import roadgraph as rg
from surmount.planning import make_planner, validate_plan


def _route_roads(world, plan):
    roads = []
    for op in plan:
        roads += (
            list(world.graph.edge(*(o.name for o in op.objects[:3])).roads) if op.name == "goforward" else []
        )
    return roads


def test_random_tasks_plan_to_valid_routes(world):
    planner = make_planner(cached=False)
    rng = np.random.default_rng(0)
    for i in rng.choice(len(world.tasks), size=15, replace=False):
        start, d, goal = world.tasks[int(i)]
        task = rg.make_task(world.graph, start, d, goal)
        result = planner.solve(task)
        assert result.solved, (start, d, goal, result.message)
        ok, why = validate_plan(task, result.plan)
        assert ok, why
        headings = [d]
        for op in result.plan:
            names = [o.name for o in op.objects]
            if op.name == "goforward":
                edge = world.graph.edge(names[0], names[1], names[2])
                assert names[2] == headings[-1] and edge.arrive == names[3]
                headings.append(names[3])
            else:
                turn = world.graph.turn(*names)
                assert turn.side == op.name.removeprefix("turn")
                headings.append(names[2])
        assert result.plan[-1].name == "goforward" and result.plan[-1].objects[1].name == goal


def test_operator_paths_are_continuous(world):
    world.reset(3)
    task = world.task
    plan = make_planner(cached=False).solve(task).plan
    for op in plan:
        path = world.operator_path(op)
        gaps = np.hypot(*np.diff(path.points, axis=0).T)
        assert gaps.max() < 3.0, f"{op}: a {gaps.max():.1f} m jump in its path"
