"""Executors ⟨I, π, β⟩, their statuses, and the executor library."""

from surmount.executors.base import Executor, ExecutorLibrary, ExecutorResult, ExecutorStatus, Option, Policy

__all__ = ["Executor", "ExecutorLibrary", "ExecutorResult", "ExecutorStatus", "Option", "Policy"]
