"""The unified agent's budgets and settings (``--set`` keys of ``surmount adapt --agent unified``)."""

from __future__ import annotations

from dataclasses import dataclass, field

from surmount.errors import ValidationError
from surmount.learning.agents.residual import ResidualConfig
from surmount.learning.skill_search import STARTUPS


@dataclass(frozen=True)
class UnifiedConfig:
    """The unified agent's budgets."""

    discovery_episodes: int = 4
    """Exploration episodes before escalating to the search (earlier when nothing is left untried)."""
    options_per_episode: int = 6
    """Explored ground operators per exploration episode."""
    verify_episodes: int = 2
    """Episodes a found repair must succeed on (every one) before it is offered."""
    search_startup_trials: int = 20
    """Start-up trials before Optuna's TPE sampler models the fitness (the first version: 5)."""
    search_startup: str = "sparse"
    """``sparse``: start-up trials near the nominal motion (each parameter kept at its default with
    probability 1/2); ``uniform``: Optuna's random start-up, the first version
    (:mod:`surmount.learning.skill_search`)."""
    planner_timeout_s: float = 10.0
    search_trials: int = 60
    """Search trials without a verified executor before stage 3 (residual control learning). The
    sparse search needed at most 45 trials on the Pick&Place novelties (25 runs, BENCHMARKS.md)."""
    search_steps: int = 10_000
    """Steps the search may spend without a verified executor before stage 3, whatever the trials
    (a move trial takes 100-400 steps): the 25 Pick&Place runs' searches took at most 9 517
    (BENCHMARKS.md), and a novelty no point repairs leaves stage 3 the rest of the run's cap."""
    repair_initiation: str = "failure"
    """I of a re-parametrised executor the search found: ``failure``, the impasse's (where the
    car was, where the gripper held the can); ``any``, every grounding of the operator (ice is on
    every road). Its trials and verification start where the impasse's I holds either way."""
    residual: bool = True
    """Escalate to stage 3 after the search; False: search until the cap."""
    residual_sac: ResidualConfig = field(default_factory=ResidualConfig)
    """Stage 3's SAC settings (:class:`~surmount.learning.agents.residual.ResidualConfig`)."""

    def __post_init__(self) -> None:
        for name in (
            "discovery_episodes",
            "options_per_episode",
            "verify_episodes",
            "search_trials",
            "search_steps",
        ):
            if getattr(self, name) <= 0:
                raise ValidationError(f"{name} must be > 0, got {getattr(self, name)}")
        if self.repair_initiation not in ("failure", "any"):
            raise ValidationError(f"repair_initiation must be failure or any, got {self.repair_initiation!r}")
        if self.search_startup not in STARTUPS:
            raise ValidationError(
                f"search_startup must be one of {', '.join(STARTUPS)}, got {self.search_startup!r}"
            )
