"""Goal-conditioned adaptation agents: HyGOAL (symbolic goals + HER) and the ``her`` baseline.

**HyGOAL** (seed §IV-B, prior-work-notes §5.4): SB3 SAC with ``HerReplayBuffer`` (future
strategy, 4 sampled goals) on the goal-conditioned operator MDP, whose goals are symbolic states
encoded as vectors (:mod:`surmount.goals`). The goal set starts with the failed operator's expected
effects and grows with every newly visited symbolic state from which the planner reaches the task
goal in the restricted domain (the failed operator forbidden with its first argument); the planner
is called only when the abstract state changes, and each state at most once. ``goal_mode="index0"``
is the original reward (§11 quirk 2), ``"mask"`` (default) rewards the predicates the goal names.

**her** (§5.4, last paragraph): HER with raw-state goals: the achieved goal is the can's position,
the desired goal the centre of the operator's destination area; success within 0.15 m.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from surmount.experiments.agents.base import register_agent
from surmount.experiments.agents.sb3_agents import SACConfig, SB3Agent, SB3Policy
from surmount.symbolic.structs import State

# Predicates a symbolic goal names: the plan's vocabulary and the lasting scene conditions;
# fleeting readings (over, at_grab_level, contacts, dropped_off, the finger gap) are left free.
GOAL_PREDICATES = ("at", "at_gripper", "picked_up", "grasped", "light_off", "locked", "open")


@dataclass(frozen=True)
class HERConfig(SACConfig):
    """SAC + HerReplayBuffer hyper-parameters (§10)."""

    n_sampled_goal: int = 4
    goal_selection_strategy: str = "future"

    def __post_init__(self) -> None:
        super().__post_init__()
        from surmount.errors import ValidationError

        if self.learning_starts <= self.max_episode_steps:
            raise ValidationError(
                f"HER samples whole episodes: learning_starts ({self.learning_starts}) must exceed max_episode_steps ({self.max_episode_steps})"
            )
        if self.goal_selection_strategy not in ("future", "final", "episode"):
            raise ValidationError(
                f"goal_selection_strategy must be future, final or episode, got {self.goal_selection_strategy!r}"
            )


@dataclass(frozen=True)
class HyGOALConfig(HERConfig):
    """HyGOAL: HER on symbolic goals, with the plannable-state goal set."""

    goal_mode: str = "mask"
    """"mask": reward on the predicates the goal names (Q5); "index0": the original (quirk 2)."""
    grow_goals: bool = True
    """Add plannable visited states to the goal set (§5.4); off: the operator's effects only."""
    max_goals: int = 200

    def __post_init__(self) -> None:
        super().__post_init__()
        from surmount.errors import ValidationError

        if self.goal_mode not in ("mask", "index0"):
            raise ValidationError(f"goal_mode must be 'mask' or 'index0', got {self.goal_mode!r}")


class GoalSetWrapper(gym.Wrapper):
    """Grows the environment's goal set with plannable symbolic states (§5.4)."""

    def __init__(self, env, task, planner, grow: bool = True, max_goals: int = 200):
        super().__init__(env)
        self.task, self.planner, self.grow, self.max_goals = task, planner, grow, max_goals
        self.seen: set[State] = set()
        self.goals: list[np.ndarray] = []
        self._keys: set[bytes] = set()
        self._prev: State | None = None
        self.planner_calls = 0
        self.planner_s = 0.0

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        core = self.env.unwrapped
        if not self.goals:
            # The operator's effects are known once the first reset has run the plan prefix.
            self.goals = [core.default_goal()]
            self._keys = {self.goals[0].tobytes()}
            core.set_goals(self.goals)
            core._desired = self.goals[0].copy()
            obs = core._obs()
        self._prev = None
        return obs, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        if self.grow:
            self._observe_state()
        return obs, reward, terminated, truncated, info

    def _observe_state(self) -> None:
        core = self.env.unwrapped
        state = core.world.detect()
        if state == self._prev:
            return
        self._prev = state
        if state in self.seen or len(self.goals) >= self.max_goals:
            return
        self.seen.add(state)
        t = time.perf_counter()
        result = self.planner.solve(self.task.with_init(state))
        self.planner_calls += 1
        self.planner_s += time.perf_counter() - t
        if not result.solved or not result.plan:
            return
        keys = [k for a, k in core.world.detector.key_of.items() if a.predicate.name in GOAL_PREDICATES]
        goal = core.goal_from_current_state(keys)
        key = goal.tobytes()
        if key not in self._keys:
            self._keys.add(key)
            self.goals.append(goal)
            core.set_goals(self.goals)

    def state_dict(self) -> dict:
        return {
            "goals": [g.tolist() for g in self.goals],
            "seen": [s.literals() for s in self.seen],
            "planner_calls": self.planner_calls,
        }

    def load_state_dict(self, d: dict, task) -> None:
        self.goals = [np.array(g, dtype=np.float32) for g in d["goals"]]
        self._keys = {g.tobytes() for g in self.goals}
        self.seen = {
            State(frozenset(task.atom(*lit.strip("()").split()) for lit in lits)) for lits in d["seen"]
        }
        self.planner_calls = d["planner_calls"]
        self.env.unwrapped.set_goals(self.goals)


class _GoalAgent(SB3Agent):
    goal_conditioned = True
    success = "beta"

    def model_kwargs(self):
        from stable_baselines3 import HerReplayBuffer

        kw = super().model_kwargs()
        kw["replay_buffer_class"] = HerReplayBuffer
        kw["replay_buffer_kwargs"] = {
            "n_sampled_goal": self.config.n_sampled_goal,
            "goal_selection_strategy": self.config.goal_selection_strategy,
        }
        return kw

    def _load_kwargs(self):
        return {**super()._load_kwargs()}


@register_agent(
    "hygoal", "HyGOAL: SAC + HER on symbolic goals; the goal set grows with plannable states (§5.4)"
)
class HyGOALAgent(_GoalAgent):
    Config = HyGOALConfig

    def make_env(self):
        from surmount.envs.pickplace.gym_env import make_env
        from surmount.planning import make_planner
        from surmount.symbolic.transforms import restrict

        env = make_env(
            operator=self.context.operator.name,
            goal_conditioned=True,
            novelty=self.context.novelty,
            novelty_seed=self.context.seed,
            config=self.context.world_config,
            max_episode_steps=self.config.max_episode_steps,
            goal_mode=self.config.goal_mode,
            reward_success=self.config.reward_success,
            reward_step=self.config.reward_step,
        )
        op = self.context.operator
        task = env.world.task
        restricted = restrict(task, op.name, op.objects[0].name) if op.objects else task
        self.goal_set = GoalSetWrapper(
            env, restricted, make_planner(), self.config.grow_goals, self.config.max_goals
        )
        self.restricted_task = restricted
        return self.goal_set

    def setup(self) -> None:
        super().setup()
        self.gym_env = self.goal_set.unwrapped

    @classmethod
    def make_observer(cls, operator, config):
        from surmount.envs.pickplace.detector import goal_encoding
        from surmount.envs.pickplace.world import expected_effects

        encoding = goal_encoding(config.goal_mode, config.reward_success, config.reward_step)
        desired: list[np.ndarray] = []

        def observe(world):
            if not desired:  # β, the operator's expected effects, as the goal
                beta = expected_effects(operator, world.task)
                desired.append(encoding.goal(world.detector.goal_literals(beta)))
            vec = world.detect_vector()
            return {
                "observation": world.observation(),
                "achieved_goal": encoding.achieved(vec),
                "desired_goal": desired[0],
            }

        return observe

    def executor(self, name: str):
        x = super().executor(name)
        x.meta["goals"] = len(self.goal_set.goals)
        x.meta["planner_calls"] = self.goal_set.planner_calls
        return x

    def save(self, path: Path) -> None:
        super().save(path)
        (path / "goal_set.json").write_text(json.dumps(self.goal_set.state_dict()))

    def load(self, path: Path) -> None:
        super().load(path)
        self.goal_set.load_state_dict(
            json.loads((path / "goal_set.json").read_text()), self.gym_env.world.task
        )


@dataclass(frozen=True)
class HyGOALIndex0Config(HyGOALConfig):
    goal_mode: str = "index0"


@register_agent("hygoal_index0", "HyGOAL with the original reward: only at(can,drop), index 0 (§11 quirk 2)")
class HyGOALIndex0Agent(HyGOALAgent):
    """The faithful variant of HyGOAL's reward, kept to measure against the masked one."""

    Config = HyGOALIndex0Config


class RawGoalWrapper(gym.Wrapper):
    """Raw-state goals for the ``her`` baseline: achieved = can position, desired = area centre."""

    def __init__(self, env, reward_success: float, reward_step: float, radius: float = 0.15):
        super().__init__(env)
        self.reward_success, self.reward_step, self.radius = reward_success, reward_step, radius
        box = env.observation_space
        g = spaces.Box(-np.inf, np.inf, (3,), dtype=np.float32)
        self.observation_space = spaces.Dict({"observation": box, "achieved_goal": g, "desired_goal": g})
        self._desired = np.zeros(3, dtype=np.float32)

    def _wrap(self, obs):
        core = self.env.unwrapped
        return {
            "observation": obs,
            "achieved_goal": core.world.sensors().can.astype(np.float32),
            "desired_goal": self._desired.copy(),
        }

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        core = self.env.unwrapped
        self._desired = core.world.area_position(core.operator.objects[1].name).astype(np.float32)
        return self._wrap(obs), info

    def step(self, action):
        obs, _, _, truncated, info = self.env.step(action)
        wrapped = self._wrap(obs)
        success = bool(
            self.compute_reward(wrapped["achieved_goal"], wrapped["desired_goal"], info)
            == self.reward_success
        )
        info["is_success"] = success
        reward = self.reward_success if success else self.reward_step
        return wrapped, float(reward), success, bool(truncated and not success), info

    def compute_reward(self, achieved_goal, desired_goal, info):
        d = np.linalg.norm(np.asarray(achieved_goal) - np.asarray(desired_goal), axis=-1)
        return np.where(d < self.radius, self.reward_success, self.reward_step).astype(np.float32)


@register_agent("her", "SAC + HER with raw-state goals: the can's position to the destination (§5.4)")
class HERAgent(_GoalAgent):
    Config = HERConfig

    def make_env(self):
        from surmount.envs.pickplace.gym_env import make_env

        env = make_env(
            operator=self.context.operator.name,
            novelty=self.context.novelty,
            novelty_seed=self.context.seed,
            config=self.context.world_config,
            max_episode_steps=self.config.max_episode_steps,
            reward_success=self.config.reward_success,
            reward_step=self.config.reward_step,
        )
        self.raw = RawGoalWrapper(env, self.config.reward_success, self.config.reward_step)
        return self.raw

    def setup(self) -> None:
        super().setup()
        self.gym_env = self.raw.unwrapped

    @classmethod
    def make_observer(cls, operator, config):
        to = operator.objects[1].name

        def observe(world):
            return {
                "observation": world.observation(),
                "achieved_goal": world.sensors().can.astype(np.float32),
                "desired_goal": world.area_position(to).astype(np.float32),
            }

        return observe


__all__ = ["GoalSetWrapper", "HERAgent", "HyGOALAgent", "RawGoalWrapper", "SB3Policy"]
