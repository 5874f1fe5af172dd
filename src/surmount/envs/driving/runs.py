"""Episodes of the driving agent: what a CLI command or a benchmark calls.

Each episode has its own task (start, arriving direction, goal), and the planning agent plans on
the task it was built with, so :func:`run_episodes` builds one agent per episode on the world's
task of that episode's seed.
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import dataclass, field

from surmount.agent.agent import AgentConfig, PlanningAgent
from surmount.agent.events import EventLog
from surmount.agent.outcomes import EpisodeResult
from surmount.executors.base import ExecutorLibrary
from surmount.planning import make_planner
from surmount.planning.base import Planner


@dataclass
class RunSummary:
    """Episodes of one setting (pre-novelty, a novelty, its oracle)."""

    label: str
    episodes: list[EpisodeResult] = field(default_factory=list)
    wall_s: float = 0.0

    @property
    def success_rate(self) -> float:
        return sum(r.success for r in self.episodes) / max(len(self.episodes), 1)

    @property
    def impasse_rate(self) -> float:
        return sum(bool(r.impasses) for r in self.episodes) / max(len(self.episodes), 1)

    def impasse_operators(self) -> dict[str, int]:
        """How often each lifted operator was the first impasse of an episode."""
        return dict(Counter(r.impasses[0].operator.name for r in self.episodes if r.impasses))

    @property
    def steps(self) -> int:
        return sum(r.steps for r in self.episodes)

    def to_json(self) -> dict:
        return {
            "label": self.label,
            "episodes": len(self.episodes),
            "success_rate": round(self.success_rate, 4),
            "impasse_rate": round(self.impasse_rate, 4),
            "impasse_operators": self.impasse_operators(),
            "env_steps": self.steps,
            "wall_s": round(self.wall_s, 2),
            "steps_per_s": round(self.steps / self.wall_s, 1) if self.wall_s else None,
            "failures": [
                {"seed": r.seed, "reason": r.reason, "impasses": [str(i.operator) for i in r.impasses]}
                for r in self.episodes
                if not r.success
            ],
        }


def run_episodes(
    world,
    library: ExecutorLibrary,
    n: int,
    seed: int = 0,
    label: str = "run",
    planner: Planner | None = None,
    config: AgentConfig | None = None,
    events: EventLog | None = None,
) -> RunSummary:
    """Run ``n`` episodes with seeds ``seed, seed+1, ...`` (a start/goal pair each)."""
    planner = planner or make_planner()
    config = config or AgentConfig(max_replans=1)
    out = RunSummary(label)
    start = time.perf_counter()
    for ep in range(n):
        world.reset(seed + ep)
        agent = PlanningAgent(world, library, planner, config, events=events, task=world.task)
        out.episodes.append(agent.run_episode(ep, seed + ep))
    out.wall_s = time.perf_counter() - start
    return out
