"""Adaptation agents (plug-ins): ``surmount agents`` lists them."""

from surmount.executors.store import register_executor_type
from surmount.learning.agents import hierarchy as _hierarchy  # noqa: F401  (registers hierarchy)
from surmount.learning.agents import hygoal as _hygoal  # noqa: F401  (registers hygoal, hygoal_index0, hygoal_stored, her)
from surmount.learning.agents import prm_icm as _prm_icm  # noqa: F401  (registers prm_icm, icm, prm)
from surmount.learning.agents import residual as _residual  # noqa: F401  (registers residual)
from surmount.learning.agents import sb3 as _sb3  # noqa: F401  (registers sac, sac_augmented, rapid)
from surmount.learning.agents import skill as _skill  # noqa: F401  (registers skill)
from surmount.learning.agents import unified as _unified  # noqa: F401  (registers unified)
from surmount.learning.agents.base import AGENTS, AdaptationAgent, AdaptContext, register_agent

__all__ = ["AGENTS", "AdaptContext", "AdaptationAgent", "register_agent"]


def _load_agent_executor(path, meta, task, family):
    """Executors saved by an adaptation agent name the agent that reads them back."""
    return AGENTS.get(meta["agent"]).load_executor(path, task, family)


register_executor_type("agent", _load_agent_executor)
