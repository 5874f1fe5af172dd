"""Dense shaping by the search's fitness: potential-based, so the task's optimum is kept.

Stage 3 learns where the search found no point that works, but the search measured how far each
trial got: :func:`~surmount.learning.skill_search.fitness`, minus the unmet literals of the
operator's β and the detector's distances to its positive atoms. That value of the current state
is a potential Φ; the term ``scale · (γ·Φ(s') − Φ(s))`` (Ng, Harada and Russell 1999) rewards
progress towards β on every step without changing which policies are optimal. Φ is 0 where β
holds, so a successful episode ends at the potential it aims for. It reads only what the detector
gives (the symbolic state and its distances), like the search.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym

from surmount.envs.rewards import RewardTerm
from surmount.learning.skill_search import fitness


def _operator_env(env: gym.Env) -> Any:
    """The operator MDP under ``env`` (an operator mix's current one)."""
    core = env.unwrapped
    return getattr(core, "core", core)


class FitnessShaping(RewardTerm):
    """``shaping/fitness``: ``scale · (γ·Φ(s') − Φ(s))`` with Φ the search's fitness of the state."""

    key = "shaping/fitness"

    def __init__(self, env: gym.Env, scale: float, gamma: float):
        super().__init__(env)
        self.scale, self.gamma = scale, gamma
        self._phi = 0.0

    def potential(self) -> float:
        """Φ of the current state: 0 where β holds, else −(unmet literals) − distances."""
        core = _operator_env(self.env)
        beta = core._beta
        return 0.0 if beta is None else fitness(core.world, beta, False)

    def reset(self, **kwargs):
        out = self.env.reset(**kwargs)
        self._phi = self.potential()
        return out

    def term(self, obs, action, info) -> float:
        phi = self.potential()
        value = self.scale * (self.gamma * phi - self._phi)
        self._phi = phi
        return value
