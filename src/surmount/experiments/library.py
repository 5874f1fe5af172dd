"""The executor library of a run: the family's scripted executors and those learned before it.

A novelty sequence (prior-work-notes §5.5) hands each adaptation the executors learned for the
earlier novelties (``prior_executors``, saved ``executor/`` folders). They are loaded once and put
in every library the run builds: the one that meets the novelty and the one of each evaluation.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from surmount.envs import DEFAULT_FAMILY
from surmount.envs.family import family as get_family
from surmount.errors import ValidationError
from surmount.executors.base import Executor, ExecutorLibrary
from surmount.executors.store import load_executor as load_any


def agent_class(name: str) -> Any:
    """The adaptation agent registered as ``name`` (a suggestion if unknown).

    The one place the harness looks agents up (they are plug-ins of ``surmount.learning.agents``).
    """
    from surmount.learning.agents import AGENTS  # lazy: torch, stable_baselines3 (the agents)

    return AGENTS.get(name)


def load_executor(path: str | Path, task: Any, family: Any = None) -> Executor:
    """Load a saved executor with the agent class that trained it.

    ``family`` (an :class:`~surmount.envs.family.EnvFamily` or its name) defaults to the one the
    executor was trained in (its ``executor.json``; :data:`~surmount.envs.DEFAULT_FAMILY` for older ones).
    """
    import surmount.learning.agents  # noqa: F401  # lazy: torch (registers the agents' loaders)

    p = Path(path)
    if not (p / "executor.json").exists():
        raise ValidationError(f"no saved executor at {p} (expected {p / 'executor.json'})")
    meta = json.loads((p / "executor.json").read_text())
    if family is None or isinstance(family, str):
        family = get_family(family or meta.get("family") or DEFAULT_FAMILY)
    return load_any(p, task, family)


def prior_name(executor: Executor, path: str | Path) -> str:
    """``move/unified@01_Hole``: a saved executor's name and the run it comes from (the folder
    that holds ``executor/``, or the folder itself), so that the repairs of several runs, and the
    one a run is learning, can share a library; their saved names are all ``OPERATOR/AGENT``."""
    p = Path(path)
    return f"{executor.name}@{p.parent.name if p.name == 'executor' else p.name}"


@dataclass(frozen=True)
class PriorExecutors:
    """Executors learned in earlier runs, added to every library a run builds."""

    executors: tuple[Executor, ...] = ()

    @classmethod
    def load(cls, paths: Iterable[str | Path], task: Any, family: Any = None) -> PriorExecutors:
        """Load each saved executor in ``paths`` (in order: the order breaks selection ties), each
        named after the run it comes from (:func:`prior_name`)."""
        return cls(
            tuple(
                dataclasses.replace(x, name=prior_name(x, p))
                for p in paths
                for x in [load_executor(p, task, family)]
            )
        )

    def library(self, base: Callable[[], ExecutorLibrary], *extra: Executor) -> ExecutorLibrary:
        """A fresh ``base()`` library with the prior executors, then ``extra``, added."""
        library = base()
        for x in (*self.executors, *extra):
            library.add(x)
        return library

    def closest(self, operator: str, novelty_patterns: frozenset[str]) -> Executor | None:
        """The prior executor of ``operator`` whose novelty pattern overlaps ``novelty_patterns``
        most (ties: the more general, then the earlier one); the source of a warm start (§5.3)."""
        same = [x for x in self.executors if operator in x.operators]
        if not same:
            return None
        return max(
            same, key=lambda x: (len(x.novelty_pattern & novelty_patterns), -len(x.novelty_pattern), -x.order)
        )
