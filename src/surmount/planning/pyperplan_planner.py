"""pyperplan, in-process: the fast default (about 1 ms for Pick&Place, measured-dependencies §5).

We ground the task ourselves (so that every plan step is one of our :class:`GroundOperator`) and
hand pyperplan a STRIPS task of fact strings. Negative preconditions and goals, which pyperplan
does not support, are compiled away at the ground level: each atom ``q`` that appears negated gets
a complement fact ``(not q)``, true initially when ``q`` is false and flipped by every operator
that adds or deletes ``q``. The timeout is enforced inside the search, at every expansion.
"""

from __future__ import annotations

import logging
import time

from pyperplan import search
from pyperplan.heuristics import blind, lm_cut, relaxation
from pyperplan.task import Operator
from pyperplan.task import Task as StripsTask

from surmount.errors import UnknownNameError
from surmount.planning.base import Planner, PlanResult, PlanStats, PlanStatus
from surmount.symbolic.atoms import Atom
from surmount.symbolic.grounding import ground_task
from surmount.symbolic.structs import GroundOperator, Task

SEARCHES = ("gbf", "astar", "wastar", "bfs")
HEURISTICS = ("hff", "hadd", "hmax", "lmcut", "blind")


class _Timeout(Exception):
    pass


class PyperplanPlanner(Planner):
    """Greedy best-first search with h_FF by default; ``search``/``heuristic`` choose others."""

    name = "pyperplan"

    def __init__(self, timeout_s: float = 30.0, search: str = "gbf", heuristic: str = "hff"):
        super().__init__(timeout_s)
        if search not in SEARCHES:
            raise UnknownNameError("pyperplan search", search, SEARCHES)
        if heuristic not in HEURISTICS:
            raise UnknownNameError("pyperplan heuristic", heuristic, HEURISTICS)
        self.search, self.heuristic = search, heuristic
        logging.getLogger("root").setLevel(max(logging.getLogger().level, logging.WARNING))

    def _solve(self, task: Task, timeout_s: float, start: float) -> PlanResult:
        deadline = start + timeout_s
        ops = ground_task(task)
        strips, by_name = _to_strips(task, ops, deadline)
        try:
            names = self._search(strips)
        except _Timeout:
            return PlanResult(
                PlanStatus.TIMEOUT,
                (),
                self._stats(start, strips, len(ops)),
                f"no plan within {timeout_s:g} s",
            )
        stats = self._stats(start, strips, len(ops))
        if names is None:
            return PlanResult(PlanStatus.UNSOLVABLE, (), stats, "search space exhausted")
        return PlanResult(PlanStatus.SOLVED, tuple(by_name[n] for n in names), stats)

    def _stats(self, start: float, strips, n_ops: int) -> PlanStats:
        return PlanStats(self.name, time.perf_counter() - start, strips.expansions, n_ops)

    def _search(self, strips) -> list[str] | None:
        if self.search == "bfs":
            plan = search.breadth_first_search(strips)
        else:
            h = {
                "hff": relaxation.hFFHeuristic,
                "hadd": relaxation.hAddHeuristic,
                "hmax": relaxation.hMaxHeuristic,
                "lmcut": lm_cut.LmCutHeuristic,
                "blind": blind.BlindHeuristic,
            }[self.heuristic](strips)
            fn = {
                "gbf": search.greedy_best_first_search,
                "astar": search.astar_search,
                "wastar": search.weighted_astar_search,
            }[self.search]
            plan = fn(strips, h)
        return None if plan is None else [op.name for op in plan]


def _to_strips(task: Task, ops: tuple[GroundOperator, ...], deadline: float):
    class _DeadlineTask(StripsTask):
        expansions = 0

        def get_successor_states(self, state):
            self.expansions += 1
            if time.perf_counter() > deadline:
                raise _Timeout
            return super().get_successor_states(state)

    negated: set[Atom] = set(task.goal.negative)
    for op in ops:
        negated |= op.precondition.negative
    init = {str(a) for a in task.init.atoms} | {_neg(a) for a in negated if a not in task.init.atoms}
    facts = set(init)
    strips_ops = []
    by_name: dict[str, GroundOperator] = {}
    for op in ops:
        pre = {str(a) for a in op.precondition.positive} | {_neg(a) for a in op.precondition.negative}
        add = {str(a) for a in op.add_effects} | {
            _neg(a) for a in op.delete_effects - op.add_effects if a in negated
        }
        dele = {str(a) for a in op.delete_effects - op.add_effects} | {
            _neg(a) for a in op.add_effects if a in negated
        }
        facts |= pre | add | dele
        name = str(op)
        by_name[name] = op
        strips_ops.append(Operator(name, pre, add, dele))
    goals = {str(a) for a in task.goal.positive} | {_neg(a) for a in task.goal.negative}
    facts |= goals
    return _DeadlineTask(task.name, facts, frozenset(init), frozenset(goals), strips_ops), by_name


def _neg(atom: Atom) -> str:
    return f"(not {atom})"
