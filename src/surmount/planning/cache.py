"""A plan cache keyed by (domain, state, goal): symbols are frozen values, so the key is exact."""

from __future__ import annotations

import dataclasses
from collections import OrderedDict

from surmount.planning.base import Planner, PlanResult, PlanStatus
from surmount.symbolic.structs import Task


class CachedPlanner(Planner):
    """Wraps a planner; answers repeated (domain, objects, state, goal) queries from memory.

    Timeouts and errors are not cached (they may not recur); solved and unsolvable results are.
    The cache is a bounded LRU.
    """

    def __init__(self, planner: Planner, max_entries: int = 100_000):
        super().__init__(planner.timeout_s)
        self.planner = planner
        self.name = planner.name
        self.max_entries = max_entries
        self._cache: OrderedDict = OrderedDict()
        self.hits = 0
        self.misses = 0

    def solve(self, task: Task, timeout_s: float | None = None) -> PlanResult:
        key = (task.domain, task.objects, task.init, task.goal)
        hit = self._cache.get(key)
        if hit is not None:
            self._cache.move_to_end(key)
            self.hits += 1
            return dataclasses.replace(hit, stats=dataclasses.replace(hit.stats, cached=True, time_s=0.0))
        self.misses += 1
        result = self.planner.solve(task, timeout_s)
        if result.status in (PlanStatus.SOLVED, PlanStatus.UNSOLVABLE):
            self._cache[key] = result
            if len(self._cache) > self.max_entries:
                self._cache.popitem(last=False)
        return result

    def _solve(self, task, timeout_s, start):  # pragma: no cover - solve() is overridden
        raise NotImplementedError

    def clear(self) -> None:
        self._cache.clear()
