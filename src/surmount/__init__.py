"""Surmount: break task impasses quickly.

A robot solves tasks by symbolic planning and acts through executors attached to plan operators;
when a novelty breaks an operator, Surmount detects the impasse and learns its way out.

Importing the package registers the Gymnasium environments (``surmount/...``); it imports no
simulator and no torch until an environment or a learner is built.

The main public names are importable from here (README, "Python API"): a family builds a world and
its scripted executors (:func:`family`), a novelty changes the world (:func:`apply_novelties`), the
:class:`PlanningAgent` plans with a planner (:func:`make_planner`) and records each
:class:`Impasse`. The names of the learners (:func:`register_agent`, :class:`AdaptationAgent`,
:data:`AGENTS`) import torch, so they are imported when first asked for; ``surmount adapt`` is
:func:`surmount.experiments.harness.run_adaptation` (not imported here: it is the harness, which
adds a tenth of a second to ``import surmount``).
"""

from typing import TYPE_CHECKING, Any

from surmount.agent import AgentConfig, EpisodeResult, Impasse, PlanningAgent
from surmount.envs import EnvFamily, family, register_envs, register_family
from surmount.executors import Executor, ExecutorLibrary
from surmount.novelties import Novelty, NoveltySpec, apply_novelties, register_novelty, revert_novelties
from surmount.planning import make_planner

if TYPE_CHECKING:
    from surmount.learning.agents import AGENTS, AdaptationAgent, AdaptContext, register_agent

__version__ = "0.1.0"

register_envs()

_LEARNING = ("AGENTS", "AdaptContext", "AdaptationAgent", "register_agent")
"""Names of :mod:`surmount.learning.agents`, which imports torch: imported when first asked for."""

__all__ = [
    "AGENTS",
    "AdaptContext",
    "AdaptationAgent",
    "AgentConfig",
    "EnvFamily",
    "EpisodeResult",
    "Executor",
    "ExecutorLibrary",
    "Impasse",
    "Novelty",
    "NoveltySpec",
    "PlanningAgent",
    "__version__",
    "apply_novelties",
    "family",
    "make_planner",
    "register_agent",
    "register_envs",
    "register_family",
    "register_novelty",
    "revert_novelties",
]


if not TYPE_CHECKING:  # mypy reads the names above; any other name stays an error to it

    def __getattr__(name: str) -> Any:
        """The learners' names (PEP 562), imported on first use so that ``import surmount`` (and
        ``surmount --help``) imports no torch."""
        if name not in _LEARNING:
            raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
        from surmount.learning import agents  # lazy: torch (the learners)

        value = getattr(agents, name)
        globals()[name] = value
        return value
