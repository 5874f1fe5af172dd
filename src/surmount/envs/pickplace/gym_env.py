"""Gymnasium environments over the Pick&Place world.

One class, three uses:

- the **full task** (``operator=None``): act from the reset to the task goal;
- an **operator MDP** (``operator="move"``): the reset runs the plan prefix with the scripted
  executors (for *move*: the scripted pick of §2.4, retried until it succeeds), so the episode
  starts where the operator starts and succeeds when the operator's expected effects hold;
- either of them **goal-conditioned** (``goal_conditioned=True``): a ``Dict`` observation with
  symbolic goals (:mod:`surmount.goals`) and a batched ``compute_reward`` for SB3's HER.

Observations are float32; ``terminated`` means success only; the time limit is ``truncated``.
The sparse reward is that of §6.1: ``+1000`` on success, ``-1`` otherwise (named terms in
``info["rewards"]``). Success is the operator's expected effects β (``success="beta"``) or, for
*move*, the environment's own test of the original ReachWrapper, ``at(can, ?to)`` (``"env"``).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from surmount.config import from_dict
from surmount.errors import ValidationError
from surmount.symbolic.structs import Atom, Conjunction, GroundOperator

PREFIX_RETRIES = 20


class PickPlaceEnv(gym.Env):
    """RoboSuite Pick&Place Can (Kinova3, OSC_POSITION) as a Gymnasium environment."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(
        self,
        operator: str | None = None,
        goal_conditioned: bool = False,
        novelty: str | None = None,
        novelty_seed: int = 0,
        config: dict | None = None,
        max_episode_steps: int | None = None,
        augment_detector: bool = False,
        goal_mode: str = "mask",
        reward_success: float = 1000.0,
        reward_step: float = -1.0,
        lock_gripper: bool | None = None,
        success: str = "beta",
        terminate_on_success: bool = True,
        render_mode: str | None = None,
    ):
        from surmount.envs.pickplace.detector import goal_encoding
        from surmount.envs.pickplace.executors import scripted_library
        from surmount.envs.pickplace.world import PickPlaceConfig, PickPlaceWorld
        from surmount.planning import make_planner

        if success not in ("beta", "env"):
            raise ValidationError(
                f"success must be 'beta' (the operator's expected effects) or 'env' (the environment's own test), got {success!r}"
            )
        self.success_mode = success
        # HER relabels goals but keeps the stored `done` flags: with termination on success those
        # flags contradict the relabelled goals, so goal-conditioned training runs to the time limit.
        self.terminate_on_success = terminate_on_success
        if render_mode not in (None, "rgb_array"):
            raise ValidationError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        cfg = (
            config
            if isinstance(config, PickPlaceConfig)
            else from_dict(PickPlaceConfig, config or {}, where="config")
        )
        if render_mode == "rgb_array" and not cfg.render:
            cfg = from_dict(PickPlaceConfig, {**_plain(cfg), "render": True})
        self.render_mode = render_mode
        self.world = PickPlaceWorld(cfg)
        self.novelties = []
        if novelty:
            from surmount.novelties import apply_novelties

            # The novelty's random draws (its objects' jitter) are seeded: the same scene in every
            # process, and the same as the harness's evaluation world for the same seed.
            self.novelties = apply_novelties(self.world, novelty, seed=novelty_seed)
        self.operator_name = operator
        if operator is not None:
            self.world.task.domain.operator(operator)  # unknown operator: a clear error
        self.goal_conditioned = goal_conditioned
        self.augment_detector = augment_detector
        self.encoding = goal_encoding(goal_mode, reward_success, reward_step)
        self.reward_success, self.reward_step = reward_success, reward_step
        self.max_episode_steps = max_episode_steps or (500 if operator else cfg.horizon)
        # §2.1: the learned MOVE holds the can; only scripted pick/drop use the gripper.
        self.lock_gripper = (operator == "move") if lock_gripper is None else lock_gripper
        self._library = scripted_library()
        self._planner = make_planner()
        self._goals: list[np.ndarray] = []
        self._op: GroundOperator | None = None
        self._beta: Conjunction[Atom] | None = None
        self._t = 0
        self._desired = np.zeros(self.encoding.dim, dtype=np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (self.world.action_dim,), dtype=np.float32)
        obs_dim = self.world.observation_dim + (self.encoding.n if augment_detector else 0)
        box = spaces.Box(-np.inf, np.inf, (obs_dim,), dtype=np.float32)
        if goal_conditioned:
            g = spaces.Box(-np.inf, np.inf, (self.encoding.dim,), dtype=np.float32)
            self.observation_space = spaces.Dict({"observation": box, "achieved_goal": g, "desired_goal": g})
        else:
            self.observation_space = box

    # ------------------------------------------------------------------ goals

    def default_goal(self) -> np.ndarray:
        """The operator's expected effects, or the task goal for the full task."""
        conj = self._beta if self._beta is not None else self.world.task.goal
        return self.goal_from(conj)

    def goal_from(self, conj: Conjunction[Atom]) -> np.ndarray:
        """The goal vector of a conjunction of literals (β, the task goal)."""
        return self.encoding.goal(self.world.detector.goal_literals(conj))

    def goal_from_current_state(self, keys) -> np.ndarray:
        """The current state as a goal over ``keys``: the detector's values, those predicates masked in."""
        vec = self.world.detect_vector()
        index = {k: i for i, k in enumerate(self.encoding.keys)}
        return self.encoding.goal(
            {
                k: float(vec[index[k]])
                if self.encoding.specs[index[k]].has_distance
                else bool(vec[index[k]] > 0.5)
                for k in keys
            }
        )

    def set_goals(self, goals: list[np.ndarray]) -> None:
        """Goals sampled uniformly at each reset (HyGOAL's goal set); empty: the default goal."""
        self._goals = [np.asarray(g, dtype=np.float32) for g in goals]

    # ------------------------------------------------------------------ gym API

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        world_seed = int(self.np_random.integers(2**31 - 1))
        for attempt in range(PREFIX_RETRIES):
            self.world.reset(world_seed + attempt)
            if self.operator_name is None or self._run_prefix():
                break
        else:
            raise RuntimeError(
                f"the scripted prefix before {self.operator_name!r} failed {PREFIX_RETRIES} times"
            )
        self._t = 0
        if self.goal_conditioned:
            self._desired = (
                self._goals[int(self.np_random.integers(len(self._goals)))]
                if self._goals
                else self.default_goal()
            )
        return self._obs(), {"is_success": False}

    def _run_prefix(self) -> bool:
        """Execute the plan up to the operator with the scripted executors (§2.4 ReachWrapper)."""
        world = self.world
        state = world.detect().union(world.task.init.atoms)
        plan = self._planner.solve(world.task.with_init(state))
        if not plan.solved:
            return False
        for op in plan.plan:
            if op.name == self.operator_name:
                self._op, self._beta = op, world.expected_effects(op)
                return True
            x = self._library.candidates(op.name, world.detect())
            if not x or not x[0].execute(world, op, world.expected_effects(op)).succeeded:
                return False
        return False

    def step(self, action):
        a = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
        if self.lock_gripper:
            a = a.copy()
            a[-1] = 0.0  # the gripper keeps its state (holds the can), §2.1
        self.world.step(a)
        self._t += 1
        obs = self._obs()
        success = self._success(obs)
        reward = self.reward_success if success else self.reward_step
        truncated = (not success) and (self._t >= self.max_episode_steps or self.world.time_up)
        info = {
            "is_success": success,
            "rewards": {"task/success": float(success), "task/step": float(not success)},
        }
        return obs, float(reward), bool(success), bool(truncated), info

    def _success(self, obs) -> bool:
        if self.goal_conditioned:
            return bool(self.encoding.is_success(obs["achieved_goal"], obs["desired_goal"]))
        state = self.world.detect()
        if self._beta is None:
            return self.world.task.goal_reached(state)
        if self.success_mode == "env" and self._op is not None and self._op.name == "move":
            # §6.1 ReachWrapper: success when the can is at the destination (0.15 m for drop).
            return self.world.task.atom("at", "can", self._op.objects[1].name) in state
        return self._beta.holds(state)

    def _obs(self):
        obs = self.world.observation()
        vec = self.world.detect_vector()
        if self.augment_detector:
            obs = np.concatenate([obs, vec]).astype(np.float32)
        if not self.goal_conditioned:
            return obs
        return {
            "observation": obs,
            "achieved_goal": self.encoding.achieved(vec),
            "desired_goal": self._desired.copy(),
        }

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return self.world.render()

    def close(self):
        self.world.close()

    @property
    def operator(self) -> GroundOperator | None:
        """The grounded operator whose MDP this is (set at reset)."""
        return self._op


class PickPlaceGoalEnv(PickPlaceEnv):
    """The goal-conditioned variant: ``Dict`` observations and a batched ``compute_reward``."""

    def __init__(self, **kwargs):
        kwargs["goal_conditioned"] = True
        super().__init__(**kwargs)

    def compute_reward(self, achieved_goal, desired_goal, info) -> np.ndarray:
        """Batched sparse reward on the goals' specified predicates (for HER)."""
        return self.encoding.compute_reward(achieved_goal, desired_goal, info)


def make_env(goal_conditioned: bool = False, **kwargs) -> PickPlaceEnv:
    """Gymnasium entry point: the goal-conditioned class when asked for, else the plain one."""
    return PickPlaceGoalEnv(**kwargs) if goal_conditioned else PickPlaceEnv(**kwargs)


def _plain(cfg) -> dict[str, Any]:
    from surmount.config import to_dict

    return to_dict(cfg)
