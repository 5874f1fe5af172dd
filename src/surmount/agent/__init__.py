"""The plan-execute-monitor agent, its impasses and its event log."""

from surmount.agent.agent import AgentConfig, EpisodeResult, Impasse, PlanningAgent
from surmount.agent.events import EventLog

__all__ = ["AgentConfig", "EpisodeResult", "EventLog", "Impasse", "PlanningAgent"]
