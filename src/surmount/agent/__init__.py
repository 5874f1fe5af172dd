"""The plan-execute-monitor agent, its impasses and its event log."""

from surmount.agent.agent import AgentConfig, PlanningAgent
from surmount.agent.events import EventLog
from surmount.agent.outcomes import EpisodeResult, Impasse

__all__ = ["AgentConfig", "EpisodeResult", "EventLog", "Impasse", "PlanningAgent"]
