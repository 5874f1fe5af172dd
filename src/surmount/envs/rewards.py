"""Rewards as a sum of named terms: the operator MDP's task reward, then one wrapper per further term.

The operator MDP (:mod:`surmount.envs.operator_mdp`) returns the sparse task reward
(:class:`SparseTaskReward`, ``task/sparse``) and says what happened in ``info`` (``is_success``,
``rewards``, the symbolic state). Each :class:`RewardTerm` wrapper adds one named term
(``shaping/plan_machine``, ``intrinsic/icm`` ...) to the reward, reports it in
``info["rewards"]``, and knows how to recompute it in a batch for relabelled goals
(:meth:`RewardTerm.compute_reward`, which SB3's ``HerReplayBuffer`` calls): the reward of a stack
of terms is the sum of the terms, online and relabelled alike.

A term that does not depend on the goal (curiosity, a per-step cost) is recomputed from the value
stored in each transition's ``info["rewards"]``; a goal-dependent one overrides
:meth:`RewardTerm.compute_term`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from surmount.goals import STEP_REWARD, SUCCESS_REWARD


class RewardTerm(gym.Wrapper):
    """Adds one named term to the wrapped environment's reward; see the module docstring."""

    key: ClassVar[str] = "term"
    """Namespaced name in ``info["rewards"]``."""

    def term(self, obs: Any, action: np.ndarray, info: dict[str, Any]) -> float:
        """This term's value for the step just taken."""
        raise NotImplementedError

    def combine(self, reward: float, value: float) -> float:
        """How the term joins the reward so far (a sum; a reward machine may take the max)."""
        return reward + value

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        value = float(self.term(obs, action, info))
        info.setdefault("rewards", {})[self.key] = value
        return obs, self.combine(float(reward), value), terminated, truncated, info

    # ------------------------------------------------------------------ batched, for HER

    def compute_term(self, achieved_goal: np.ndarray, desired_goal: np.ndarray, infos: Any) -> np.ndarray:
        """This term for a batch of (possibly relabelled) goals; default: the stored values."""
        return np.array([i.get("rewards", {}).get(self.key, 0.0) for i in _info_list(infos, achieved_goal)])

    @property
    def compute_reward(self):
        """The batched reward of relabelled goals (HER), on goal-conditioned envs only: SB3 takes
        any env with ``compute_reward`` for a goal env."""
        if not is_goal_env(self):
            raise AttributeError("compute_reward: not a goal-conditioned environment")
        return self._compute_reward

    def _compute_reward(self, achieved_goal, desired_goal, info) -> np.ndarray:
        inner = base_compute_reward(self.env, achieved_goal, desired_goal, info)
        value = np.asarray(self.compute_term(achieved_goal, desired_goal, info), dtype=np.float32)
        return np.asarray(self.combine_batch(inner, value), dtype=np.float32)

    def combine_batch(self, reward: np.ndarray, value: np.ndarray) -> np.ndarray:
        return reward + value


def is_goal_env(env: gym.Env) -> bool:
    """Dict observations with achieved and desired goals."""
    space = env.observation_space
    return isinstance(space, gym.spaces.Dict) and {"achieved_goal", "desired_goal"} <= set(space.spaces)


def base_compute_reward(env: gym.Env, achieved_goal, desired_goal, info) -> np.ndarray:
    """``env.compute_reward`` of the next wrapper or env that has one (zeros where none does)."""
    fn = getattr(env, "compute_reward", None) if is_goal_env(env) else None
    if fn is None and hasattr(env, "env"):
        return base_compute_reward(env.env, achieved_goal, desired_goal, info)
    if fn is None:
        return np.zeros(_batch_shape(achieved_goal), dtype=np.float32)
    return np.asarray(fn(achieved_goal, desired_goal, info), dtype=np.float32)


@dataclass(frozen=True)
class SparseTaskReward:
    """The sparse task reward of §6.1: ``success`` when the MDP's success test holds, else ``step``.

    It is the operator MDP's own reward (:class:`~surmount.envs.operator_mdp.OperatorEnv` holds
    one), so that ``step``, ``env.unwrapped.compute_reward`` and the terms stacked on it agree:
    one implementation, online (the step's success) and batched (the goal test of relabelled
    goals)."""

    success: float = SUCCESS_REWARD
    step: float = STEP_REWARD
    key: ClassVar[str] = "task/sparse"

    def value(self, success: bool) -> float:
        """The reward of one step."""
        return float(self.success if success else self.step)

    def __call__(self, success: Any) -> np.ndarray:
        """The rewards of a batch of success flags (float32, as SB3's replay buffers hold them)."""
        return np.where(np.asarray(success, dtype=bool), self.success, self.step).astype(np.float32)


def terms(env: gym.Env) -> list[str]:
    """The keys of the reward terms stacked on ``env``, outermost first, and last the
    environment's own (the operator MDP's ``task/sparse``)."""
    out = []
    while isinstance(env, gym.Wrapper):
        if isinstance(env, RewardTerm):
            out.append(env.key)
        env = env.env
    own = getattr(env, "reward", None)
    if isinstance(own, SparseTaskReward):
        out.append(own.key)
    return out


def _batch_shape(achieved_goal) -> tuple[int, ...]:
    a = np.asarray(achieved_goal)
    return a.shape[:-1]


def _info_list(infos, achieved_goal) -> list[dict]:
    if isinstance(infos, dict):
        return [infos]
    if infos is None:
        return [{} for _ in range(int(np.prod(_batch_shape(achieved_goal)) or 1))]
    return list(np.asarray(infos, dtype=object).ravel())
