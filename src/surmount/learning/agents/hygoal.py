"""Goal-conditioned adaptation agents: HyGOAL (symbolic goals + HER) and the ``her`` baseline.

**HyGOAL** (seed §IV-B, prior-work-notes §5.4): SB3 SAC with ``HerReplayBuffer`` (future
strategy, 4 sampled goals) on the goal-conditioned operator MDP, whose goals are symbolic states
encoded as vectors (:mod:`surmount.goals`). The goal set starts with the failed operator's expected
effects and grows with every newly visited symbolic state from which the planner reaches the task
goal in the restricted domain (the failed operator forbidden with its first argument); the planner
is called only when the abstract state changes, and each state at most once. ``goal_mode="index0"``
is the original reward (§11 quirk 2), ``"mask"`` (default) rewards the predicates the goal names.

**her** (§5.4, last paragraph): HER with raw-state goals, the family's ``raw_goal`` (Pick&Place:
the can's position and the centre of the operator's destination area; success within 0.15 m).
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from surmount.agent.transitions import state_from_literals
from surmount.envs.operator_mdp import ObservationSpec
from surmount.errors import ValidationError
from surmount.learning.agents.sb3 import Recipe, SACConfig, SB3Agent, sb3_agent
from surmount.learning.her_buffer import HER_DONES
from surmount.planning import make_planner
from surmount.symbolic.atoms import State
from surmount.symbolic.transforms import restrict


@dataclass(frozen=True)
class HERConfig(SACConfig):
    """SAC + HerReplayBuffer hyper-parameters (§10)."""

    n_sampled_goal: int = 4
    goal_selection_strategy: str = "future"
    her_dones: str = "goal"
    """``goal``: a relabelled transition is terminal where its goal is reached; ``stored``: SB3's,
    the done flag of the real transition, which lets the critic bootstrap past a reached goal
    (the original; :mod:`surmount.learning.her_buffer`, issue 14)."""

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.learning_starts <= self.max_episode_steps:
            raise ValidationError(
                f"HER samples whole episodes: learning_starts ({self.learning_starts}) must exceed max_episode_steps ({self.max_episode_steps})"
            )
        if self.her_dones not in HER_DONES:
            raise ValidationError(f"her_dones must be one of {', '.join(HER_DONES)}, got {self.her_dones!r}")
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
        if self.goal_mode not in ("mask", "index0"):
            raise ValidationError(f"goal_mode must be 'mask' or 'index0', got {self.goal_mode!r}")


class GoalSetWrapper(gym.Wrapper):
    """Grows the operator MDP's goal set with plannable symbolic states (§5.4).

    ``keys``: the predicate keys a goal names (the family's goal predicates)."""

    def __init__(self, env, task, planner, keys, grow: bool = True, max_goals: int = 200):
        super().__init__(env)
        self.task, self.planner, self.keys = task, planner, tuple(keys)
        self.grow, self.max_goals = grow, max_goals
        self.seen: set[State] = set()
        self.goals: list[np.ndarray] = []
        self._keys: set[bytes] = set()
        self._prev: State | None = None
        self.planner_calls = 0
        self.planner_s = 0.0

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        core: Any = self.env.unwrapped
        if not self.goals:
            # The operator's effects are known once the first reset has reached the operator.
            self.goals = [core.default_goal()]
            self._keys = {self.goals[0].tobytes()}
            core.set_goals(self.goals)
            core.set_desired(self.goals[0])
            obs = core.observation()
        self._prev = None
        return obs, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        if self.grow:
            self._observe_state()
        return obs, reward, terminated, truncated, info

    def _observe_state(self) -> None:
        core: Any = self.env.unwrapped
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
        goal = core.goal_from_current_state(self.keys)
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
        self.seen = {state_from_literals(lits, task) for lits in d["seen"]}
        self.planner_calls = d["planner_calls"]
        core: Any = self.env.unwrapped
        core.set_goals(self.goals)


def _goal_set(env, agent: SB3Agent) -> GoalSetWrapper:
    """HyGOAL's goal set over the restricted task (the failed operator forbidden, §5.3)."""

    ctx, c = agent.context, agent.config
    op = ctx.operator
    restricted = restrict(ctx.task, op.name, op.objects[0].name) if op.objects else ctx.task
    keys = _goal_keys(env, ctx.family)
    wrapper = GoalSetWrapper(env, restricted, make_planner(), keys, c.grow_goals, c.max_goals)
    agent.goal_set = wrapper  # type: ignore[attr-defined]
    agent.restricted_task = restricted  # type: ignore[attr-defined]
    return wrapper


def _goal_keys(env, family) -> tuple[str, ...]:
    """The encoding's keys whose predicate a goal may name (the family's goal predicates)."""
    allowed = set(family.goal_predicates)
    return tuple(k for k in env.unwrapped.encoding.keys if k.split("(")[0] in allowed)


class _HyGOALBase(SB3Agent):
    """HyGOAL's goal mode comes from its config; its goal set is checkpointed with it."""

    goal_set: GoalSetWrapper

    def observation_spec(self) -> ObservationSpec:
        return self._spec_for(self.recipe.observation, self.config)

    @classmethod
    def _spec_for(cls, spec: ObservationSpec, config: Any) -> ObservationSpec:
        return replace(spec, goal_mode=getattr(config, "goal_mode", spec.goal_mode))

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
        self.goal_set.load_state_dict(json.loads((path / "goal_set.json").read_text()), self.context.task)


HYGOAL = Recipe(ObservationSpec(goals="symbolic"), success="beta", her=True, wrappers=(_goal_set,))

HyGOALAgent = sb3_agent(
    "hygoal",
    "HyGOAL: SAC + HER on symbolic goals; the goal set grows with plannable states (§5.4)",
    HYGOAL,
    HyGOALConfig,
    _HyGOALBase,
)


@dataclass(frozen=True)
class HyGOALIndex0Config(HyGOALConfig):
    goal_mode: str = "index0"


HyGOALIndex0Agent = sb3_agent(
    "hygoal_index0",
    "HyGOAL with the original reward: only the family's first goal predicate, index 0 (§11 quirk 2)",
    HYGOAL,
    HyGOALIndex0Config,
    _HyGOALBase,
)


@dataclass(frozen=True)
class HyGOALStoredConfig(HyGOALConfig):
    her_dones: str = "stored"


HyGOALStoredAgent = sb3_agent(
    "hygoal_stored",
    "HyGOAL with SB3's stored done flags on relabelled transitions (the original; issue 14)",
    HYGOAL,
    HyGOALStoredConfig,
    _HyGOALBase,
)

HERAgent = sb3_agent(
    "her",
    "SAC + HER with raw-state goals: the family's raw goal (Pick&Place: the can to the destination, §5.4)",
    Recipe(ObservationSpec(goals="raw"), success="beta", her=True),
    HERConfig,
)

__all__ = ["GoalSetWrapper", "HERAgent", "HERConfig", "HyGOALAgent", "HyGOALConfig"]
