"""A small numeric A* on the grid: the Q14 alternative to compiling the grid to STRIPS.

It grounds each grid operator over the typed objects of the task (no cell arguments: values are
integers in the state) and runs A* on cost with an admissible heuristic: for every numeric goal,
the cells still to travel (one per step, or one step when some operator assigns that fluent) times
the cheapest operator cost, maximised over goals. ``benchmarks/bench_operator_learning.py``
measures it against pyperplan and Fast Downward on the compiled domain.
"""

from __future__ import annotations

import heapq
import itertools
import time
from dataclasses import dataclass

from surmount.learning.grid import ASSIGN, GridState, GridTask, GroundGridOperator
from surmount.learning.grid_compile import compile_task
from surmount.planning import make_planner
from surmount.planning.base import PlanStatus


@dataclass(frozen=True)
class GridPlanResult:
    """The numeric search's answer, with a status like every planner's."""

    status: PlanStatus
    plan: tuple[GroundGridOperator, ...] = ()
    expanded: int = 0
    time_s: float = 0.0

    @property
    def cost(self) -> int:
        return sum(op.cost for op in self.plan)


def ground_grid_task(task: GridTask) -> list[GroundGridOperator]:
    """Every binding of every operator's parameters to type-compatible objects."""
    out = []
    for op in task.domain.operators:
        choices = [[o for o in task.all_objects if o.type.is_subtype_of(p.type)] for p in op.parameters]
        for objs in itertools.product(*choices):
            g = op.ground(objs)
            if not g.precondition.contradictory:
                out.append(g)
    return out


def grid_astar(task: GridTask, timeout_s: float = 30.0, max_expanded: int | None = None) -> GridPlanResult:
    """A cost-optimal plan on the numeric grid (A* with the admissible heuristic above).

    ``max_expanded`` bounds the search by expansions (a TIMEOUT when spent): unlike the time
    limit, the same on every machine, so a learner that plans inside training stays reproducible.
    """
    start = time.perf_counter()
    ops = ground_grid_task(task)
    min_cost = min((op.cost for op in ops), default=1)
    assigned = {e.fluent for op in ops for e in op.numeric_effects if e.kind == ASSIGN}

    def h(s: GridState) -> int:
        best = 0
        for c in task.numeric_goal:
            v = s.value(c.fluent)  # type: ignore[arg-type]
            if c.holds(v):
                continue
            steps = (
                1 if (c.negated or c.fluent in assigned or v is None) else min(abs(v - c.lo), abs(v - c.hi))
            )
            best = max(best, steps * min_cost)
        if best == 0 and not task.goal_reached(s):
            best = min_cost
        return best

    counter = itertools.count()
    root = task.init
    frontier = [(h(root), next(counter), 0, root)]
    parent: dict[GridState, tuple[GridState, GroundGridOperator] | None] = {root: None}
    best_g = {root: 0}
    expanded = 0
    while frontier:
        _, _, g, s = heapq.heappop(frontier)
        if g > best_g[s]:
            continue
        if task.goal_reached(s):
            return GridPlanResult(PlanStatus.SOLVED, _path(parent, s), expanded, time.perf_counter() - start)
        expanded += 1
        if time.perf_counter() - start > timeout_s or (max_expanded is not None and expanded > max_expanded):
            return GridPlanResult(PlanStatus.TIMEOUT, (), expanded, time.perf_counter() - start)
        for op in ops:
            if not op.applicable(s, task.max_cells):
                continue
            t = op.apply(s, task.max_cells)
            cost = g + op.cost
            if cost < best_g.get(t, cost + 1):
                best_g[t] = cost
                parent[t] = (s, op)
                heapq.heappush(frontier, (cost + h(t), next(counter), cost, t))
    return GridPlanResult(PlanStatus.UNSOLVABLE, (), expanded, time.perf_counter() - start)


def _path(parent, s: GridState) -> tuple[GroundGridOperator, ...]:
    steps = []
    while parent[s] is not None:
        s, op = parent[s]
        steps.append(op)
    return tuple(reversed(steps))


def validate_grid_plan(task: GridTask, plan) -> tuple[bool, str]:
    """Simulate ``plan`` in the numeric semantics: executable and reaching the goal?"""
    s = task.init
    for i, op in enumerate(plan):
        if not op.applicable(s, task.max_cells):
            return False, f"step {i + 1} {op} is not applicable"
        s = op.apply(s, task.max_cells)
    return (True, "valid") if task.goal_reached(s) else (False, "the plan ends without the goal")


def solve_grid_task(
    task: GridTask, planner: str = "numeric-astar", timeout_s: float = 30.0, max_expanded: int | None = None
) -> GridPlanResult:
    """Plan on the grid with the numeric A* (default, Q14) or a STRIPS planner on the compilation.

    ``planner``: ``numeric-astar``, or any name ``surmount.planning.make_planner`` knows
    (``pyperplan``, ``fast-downward``); the compiled plan is decoded back to grid operators.
    """
    if planner == "numeric-astar":
        return grid_astar(task, timeout_s, max_expanded)
    start = time.perf_counter()
    compiled = compile_task(task)
    result = make_planner(planner, cached=False, timeout_s=timeout_s).solve(compiled.task)
    return GridPlanResult(
        result.status,
        compiled.decode_plan(result.plan),
        result.stats.expanded or 0,
        time.perf_counter() - start,
    )
