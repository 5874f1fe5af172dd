"""Planners behind one interface: statuses, plans, statistics; a cache; a registry by name."""

from __future__ import annotations

from surmount.planning.base import Planner, PlanResult, PlanStats, PlanStatus, validate_plan
from surmount.planning.cache import CachedPlanner
from surmount.planning.fast_downward import FastDownwardPlanner
from surmount.planning.pyperplan_planner import PyperplanPlanner
from surmount.registry import Registry

PLANNERS: Registry = Registry("planner")


def _pyperplan(**kw):
    return PyperplanPlanner(**kw)


def _fast_downward(**kw):
    return FastDownwardPlanner(**kw)


PLANNERS.register("pyperplan", _pyperplan, "pyperplan in-process (GBFS + h_FF): ~1 ms per Pick&Place plan")
PLANNERS.register(
    "fast-downward", _fast_downward, "Fast Downward (lama-first) from the up-fast-downward wheel"
)


def make_planner(name: str = "pyperplan", *, cached: bool = True, **kwargs) -> Planner:
    """Build a planner by name (``pyperplan`` or ``fast-downward``), cached by default."""
    planner = PLANNERS.get(name)(**kwargs)
    return CachedPlanner(planner) if cached else planner


__all__ = [
    "PLANNERS",
    "CachedPlanner",
    "PlanResult",
    "PlanStats",
    "PlanStatus",
    "Planner",
    "make_planner",
    "validate_plan",
]
