"""Executors ⟨I, π, β⟩, their statuses, the executor library, and how the agent chooses among them."""

from surmount.executors.base import Executor, ExecutorLibrary, ExecutorResult, ExecutorStatus, Option, Policy
from surmount.executors.selection import SELECTIONS, ExecutorRecord, ObservedSelection
from surmount.executors.watch import StallWatch

__all__ = [
    "SELECTIONS",
    "Executor",
    "ExecutorLibrary",
    "ExecutorRecord",
    "ExecutorResult",
    "ExecutorStatus",
    "ObservedSelection",
    "Option",
    "Policy",
    "StallWatch",
]
