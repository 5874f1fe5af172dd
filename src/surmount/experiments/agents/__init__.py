"""Adaptation agents (plug-ins): ``surmount agents`` lists them."""

from surmount.experiments.agents import goal_agents as _goal  # noqa: F401  (registers hygoal, her)
from surmount.experiments.agents import sb3_agents as _sb3  # noqa: F401  (registers sac, sac_augmented, rapid)
from surmount.experiments.agents.base import AGENTS, AdaptationAgent, AdaptContext, register_agent

__all__ = ["AGENTS", "AdaptContext", "AdaptationAgent", "register_agent"]
