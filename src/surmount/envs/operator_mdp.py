"""The operator MDP: one Gymnasium environment for every family, operator and learner.

Built from a family's world and the agent's own executors, an :class:`OperatorEnv` is

- the **full task** (``operator=None``): act from the reset to the task goal;
- an **operator MDP** (``operator="move"``): each reset runs the plan prefix with the agent's own
  plan-and-execute loop (:meth:`PlanningAgent.reach`, the one loop of the code base) or restores
  the world state the impasse saved (``start="impasse"``), so the episode starts where the
  operator starts and succeeds when its expected effects β hold;
- with **goals** (``goals="symbolic"``: symbolic states as vectors, :mod:`surmount.goals`;
  ``goals="raw"``: the family's raw-state goal) a ``Dict`` observation for HER.

The environment returns the sparse task reward of §6.1 (:class:`~surmount.envs.rewards.SparseTaskReward`,
the family's constants) and reports ``is_success``; its batched ``compute_reward`` (goals only)
is the same reward of relabelled goals. Other rewards are named terms stacked on it
(:mod:`surmount.envs.rewards`). Observations come from one
:class:`ObservationBuilder`, which the deployed executor's policy uses too. ``terminated`` means
success only; the time limit is ``truncated``.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from surmount.agent import AgentConfig, PlanningAgent
from surmount.agent.agent import NOT_ON_PLAN
from surmount.envs import DEFAULT_FAMILY
from surmount.envs.family import family as get_family
from surmount.envs.rewards import SparseTaskReward
from surmount.errors import ValidationError
from surmount.novelties import apply_novelties
from surmount.planning import make_planner
from surmount.seeds import training_seed_from
from surmount.symbolic.atoms import Atom, Conjunction
from surmount.symbolic.structs import GroundOperator
from surmount.world import RestorableWorld

PREFIX_RETRIES = 20
MISSES_LIMIT = 1000
"""Drawn tasks whose plan never passes where the episode must start (``where``), before a reset
gives up: each costs a world reset and a plan, no step."""
SAME_FAILURE_LIMIT = 3
"""A prefix that fails this many times in a row for the same reason on the same task fails the
reset at once (drawn tasks that differ get ``PREFIX_RETRIES`` draws: Driving's share junctions)."""

GOAL_MODES = ("none", "symbolic", "raw")
START_MODES = ("prefix", "impasse")
SUCCESS_MODES = ("beta", "env")


@dataclass(frozen=True)
class ObservationSpec:
    """What a policy sees: the world's observation, optionally with the detector vector appended,
    and optionally goals (``symbolic`` or ``raw``)."""

    augment_detector: bool = False
    goals: str = "none"
    goal_mode: str = "mask"
    """Reward mode of symbolic goals: ``mask`` (Q5) or ``index0`` (the original, §11 quirk 2)."""

    def __post_init__(self) -> None:
        if self.goals not in GOAL_MODES:
            raise ValidationError(f"goals must be one of {', '.join(GOAL_MODES)}, got {self.goals!r}")


@dataclass(frozen=True)
class ActionMap:
    """The policy's action -> the world's action, for one operator (training and deployment).

    ``held``: components the operator holds fixed (the family's ``held_actions``). Faithfully
    (``free_only=False``, §2.1) the policy still outputs them and they are overwritten; with
    ``free_only`` the policy's action space has only the free components. An output the policy
    cannot influence stays in SAC's entropy term, and on this code base's measurements a 2-D
    reaching task that SAC learns in 4 000 steps is not learnt at all with a third, ignored
    component (BENCHMARKS.md, "An action component the policy does not control").
    """

    held: tuple[tuple[int, float], ...] = ()
    free_only: bool = False

    @classmethod
    def of(cls, held: Any, free_only: bool = False) -> ActionMap:
        return cls(tuple(sorted(dict(held).items())), free_only)

    def policy_dim(self, world_dim: int) -> int:
        return world_dim - len(self.held) if self.free_only else world_dim

    def to_world(self, action: np.ndarray) -> np.ndarray:
        a = np.asarray(action, dtype=np.float64)
        if not self.held:
            return a
        if self.free_only:
            full = np.empty(len(a) + len(self.held))
            held_idx = [i for i, _ in self.held]
            full[[i for i in range(len(full)) if i not in held_idx]] = a
        else:
            full = a.copy()
        for i, v in self.held:
            full[i] = v
        return full

    def from_world(self, action: np.ndarray) -> np.ndarray:
        """A world action in the policy's action space (the held components dropped if free_only)."""
        a = np.asarray(action, dtype=np.float64)
        if not (self.held and self.free_only):
            return a.copy()
        held_idx = {i for i, _ in self.held}
        return a[[i for i in range(len(a)) if i not in held_idx]]


class ObservationBuilder:
    """Builds the observation of a world for one operator, in training and at deployment alike."""

    def __init__(self, family: Any, spec: ObservationSpec):
        self.family, self.obs_spec = family, spec
        self.encoding = family.goal_encoding(spec.goal_mode, family.rewards.success, family.rewards.step)
        self.radius = family.raw_goal_radius

    def space(self, world: Any) -> spaces.Space:
        dim = world.observation_dim + (self.encoding.n if self.obs_spec.augment_detector else 0)
        box = spaces.Box(-np.inf, np.inf, (dim,), dtype=np.float32)
        if self.obs_spec.goals == "none":
            return box
        n = self.encoding.dim if self.obs_spec.goals == "symbolic" else self.family.raw_goal_dim
        g = spaces.Box(-np.inf, np.inf, (n,), dtype=np.float32)
        return spaces.Dict({"observation": box, "achieved_goal": g, "desired_goal": g})

    def default_goal(self, world: Any, operator: GroundOperator | None) -> np.ndarray:
        """β of ``operator`` (the task goal without one) as a goal: symbolic or raw."""
        if self.obs_spec.goals == "raw":
            assert operator is not None and self.family.raw_goal is not None
            return np.asarray(self.family.raw_goal(world, operator)[1], dtype=np.float32)
        conj = world.expected_effects(operator) if operator is not None else world.task.goal
        return self.goal_of(world, conj)

    def goal_of(self, world: Any, conjunction: Conjunction[Atom]) -> np.ndarray:
        return self.encoding.goal(world.goal_literals(conjunction))

    def achieved(self, world: Any, operator: GroundOperator | None) -> np.ndarray:
        if self.obs_spec.goals == "raw":
            assert operator is not None and self.family.raw_goal is not None
            return np.asarray(self.family.raw_goal(world, operator)[0], dtype=np.float32)
        return self.encoding.achieved(world.goal_vector())

    def __call__(self, world: Any, operator: GroundOperator | None, desired: np.ndarray | None) -> Any:
        obs = world.observation()
        if self.obs_spec.augment_detector:
            obs = np.concatenate([obs, world.goal_vector()]).astype(np.float32)
        if self.obs_spec.goals == "none":
            return obs
        assert desired is not None
        return {
            "observation": obs,
            "achieved_goal": self.achieved(world, operator),
            "desired_goal": np.array(desired, dtype=np.float32),
        }

    def goal_success(self, achieved: np.ndarray, desired: np.ndarray) -> np.ndarray:
        """Batched goal test (for relabelled goals)."""
        if self.obs_spec.goals == "raw":
            d = np.linalg.norm(np.asarray(achieved) - np.asarray(desired), axis=-1)
            return d < self.radius
        return np.asarray(self.encoding.is_success(achieved, desired))


class OperatorEnv(gym.Env):
    """The operator MDP of a family's world; see the module docstring."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(
        self,
        family: Any,
        world: Any,
        operator: str | None = None,
        *,
        observation: ObservationSpec | None = None,
        success: str = "beta",
        max_episode_steps: int | None = None,
        terminate_on_success: bool = True,
        start: str = "prefix",
        impasse: Any = None,
        library: Any = None,
        render_mode: str | None = None,
        free_actions: bool = False,
        where: Conjunction[Atom] | None = None,
        reward: SparseTaskReward | None = None,
    ):
        if success not in SUCCESS_MODES:
            raise ValidationError(
                f"success must be 'beta' (the operator's expected effects) or 'env' (the family's own test), got {success!r}"
            )
        if start not in START_MODES:
            raise ValidationError(f"start must be one of {', '.join(START_MODES)}, got {start!r}")
        if start == "impasse" and (
            impasse is None or impasse.snapshot is None or not isinstance(world, RestorableWorld)
        ):
            raise ValidationError(
                "start='impasse' needs an impasse with a snapshot and a world that restores one"
            )
        if render_mode not in (None, "rgb_array"):
            raise ValidationError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        if operator is not None:
            world.task.domain.operator(operator)  # an unknown operator: a clear error
        self.family, self.world, self.operator_name = family, world, operator
        self.obs_spec = observation or ObservationSpec()
        self.success_mode, self.start, self.impasse = success, start, impasse
        self.terminate_on_success, self.render_mode = terminate_on_success, render_mode
        self.reward = reward or SparseTaskReward(family.rewards.success, family.rewards.step)
        """The task reward of every step and of :attr:`compute_reward` (default: the family's)."""
        self.where = where
        """With ``start="prefix"``: the episode starts at the first step of the plan with the
        operator's name where this holds (I of an impasse: the failure's place); None: the first.
        When the prefix to that place fails for the same reason ``SAME_FAILURE_LIMIT`` times
        running (a global novelty breaks the operators before it too: Driving's Ice, every
        turn), the env gives ``where`` up for good, with a warning, and starts episodes at the
        first step of that name it can reach; :attr:`where_given_up` then says why."""
        self.where_given_up: str | None = None
        self.max_episode_steps = max_episode_steps or (500 if operator else world.config.horizon)
        self.actions = ActionMap.of(family.held_actions(operator) if operator else {}, free_actions)
        self.observe = ObservationBuilder(family, self.obs_spec)
        self.encoding = self.observe.encoding
        self._prefix_agent = PlanningAgent(
            world, library or family.make_library(), make_planner(), AgentConfig(max_replans=0)
        )
        self._goals: list[np.ndarray] = []
        self._op: GroundOperator | None = None
        self._beta: Conjunction[Atom] | None = None
        self._t = 0
        self._desired: np.ndarray | None = None
        dim = self.actions.policy_dim(world.action_dim)
        self.action_space = spaces.Box(-1.0, 1.0, (dim,), dtype=np.float32)
        self.observation_space = self.observe.space(world)

    # ------------------------------------------------------------------ goals

    def default_goal(self) -> np.ndarray:
        """The operator's expected effects (the task goal for the full task), as a goal."""
        return self.observe.default_goal(self.world, self._op)

    def goal_from_current_state(self, keys) -> np.ndarray:
        """The current state as a goal over ``keys``: the detector's values, those predicates masked in."""
        vec = self.world.goal_vector()
        enc = self.encoding
        index = {k: i for i, k in enumerate(enc.keys)}
        return enc.goal(
            {
                k: float(vec[index[k]]) if enc.specs[index[k]].has_distance else bool(vec[index[k]] > 0.5)
                for k in keys
            }
        )

    def set_goals(self, goals: list[np.ndarray]) -> None:
        """Goals sampled uniformly at each reset (HyGOAL's goal set); empty: the default goal."""
        self._goals = [np.asarray(g, dtype=np.float32) for g in goals]

    def set_desired(self, goal: np.ndarray) -> None:
        """The desired goal of the current episode."""
        self._desired = np.asarray(goal, dtype=np.float32).copy()

    def goal_success(self, achieved: np.ndarray, desired: np.ndarray) -> np.ndarray:
        return self.observe.goal_success(achieved, desired)

    @property
    def compute_reward(self):
        """The batched task reward of (relabelled) goals, the reward :meth:`step` gives for the
        same goals (reward terms stacked on it add theirs, :mod:`surmount.envs.rewards`); only
        with goals, since SB3 takes any env with ``compute_reward`` for a goal env."""
        if self.obs_spec.goals == "none":
            raise AttributeError("compute_reward: this operator MDP has no goals")
        return self._compute_reward

    def _compute_reward(self, achieved_goal, desired_goal, info) -> np.ndarray:
        return self.reward(self.goal_success(achieved_goal, desired_goal))

    # ------------------------------------------------------------------ gym API

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        world_seed = training_seed_from(self.np_random)  # never an evaluation scene
        if self.start == "impasse":
            self.world.restore_state(self.impasse.snapshot)
            self._set_operator(self.impasse.operator)
        else:
            self._start_by_prefix(world_seed)
        self._t = 0
        if self.obs_spec.goals != "none":
            self._desired = (
                self._goals[int(self.np_random.integers(len(self._goals)))]
                if self._goals
                else self.default_goal()
            )
        return self.observation(), {"is_success": False}

    def _start_by_prefix(self, world_seed: int) -> None:
        """Run a drawn task's plan prefix to the operator (where :attr:`where` holds); a prefix
        that cannot get there raises RuntimeError after ``MISSES_LIMIT`` tasks that never pass it,
        or ``PREFIX_RETRIES`` failed prefixes. Prefixes that fail in the same operator are not given up after ``SAME_FAILURE_LIMIT``,
        as :attr:`where` is: under Obstacle+Ice the pre-novelty turn before the parked car's road
        fails on some tasks' plans, and 121 of 200 drawn tasks reach that road without a turn."""

        reasons: list[str] = []
        tasks: list[tuple[Any, Any]] = []
        attempt = misses = 0
        while len(reasons) < PREFIX_RETRIES:
            target = self.where
            where = None if target is None else target.holds
            self.world.reset(world_seed + attempt)
            attempt += 1
            if self.operator_name is None:
                return
            op, result = self._prefix_agent.reach(self.operator_name, where=where)
            if op is not None:
                self._set_operator(op)
                return
            if result.reason.startswith(NOT_ON_PLAN):  # a task that never gets there: draw another
                misses += 1
                if misses >= MISSES_LIMIT:
                    raise RuntimeError(
                        f"none of {misses} drawn tasks has a plan that reaches {self.operator_name!r} where {target} holds"
                    )
                continue
            reasons.append(_failure_reason(result))
            tasks.append((self.world.task.init, self.world.task.goal))
            if len(reasons) < SAME_FAILURE_LIMIT or len(set(reasons[-SAME_FAILURE_LIMIT:])) > 1:
                continue
            if self.where is not None:
                self.where_given_up = (
                    f"the prefix to {self.operator_name!r} where {self.where} holds failed "
                    f"{SAME_FAILURE_LIMIT} times: {reasons[-1]}"
                )
                warnings.warn(
                    f"{self.where_given_up}; episodes start at the first {self.operator_name!r} reached",
                    stacklevel=2,
                )
                self.where, reasons, tasks = None, [], []
            elif len(set(tasks[-SAME_FAILURE_LIMIT:])) == 1:
                break  # the same task each time (a family with one task): it cannot succeed
        raise RuntimeError(
            f"the plan prefix before {self.operator_name!r} failed {len(reasons)} times: {reasons[-1]}"
        )

    def _set_operator(self, op: GroundOperator) -> None:
        self._op, self._beta = op, self.world.expected_effects(op)

    def step(self, action):
        a = self.actions.to_world(np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0))
        self.world.step(a)
        self._t += 1
        obs = self.observation()
        success = self._success(obs)
        truncated = (not success) and (self._t >= self.max_episode_steps or self.world.time_up)
        reward = self.reward.value(success)
        info = {"is_success": success, "rewards": {self.reward.key: reward}}
        return obs, reward, bool(success and self.terminate_on_success), bool(truncated), info

    def _success(self, obs) -> bool:
        if self.obs_spec.goals != "none":
            return bool(self.goal_success(obs["achieved_goal"], obs["desired_goal"]))
        state = self.world.detect()
        if self._beta is None:
            return self.world.task.goal_reached(state)
        if self.success_mode == "env" and self.family.env_success is not None and self._op is not None:
            verdict = self.family.env_success(self.world, self._op, state)
            if verdict is not None:
                return bool(verdict)
        return self._beta.holds(state)

    def observation(self):
        """The observation of the current state (the one the deployed policy sees too)."""
        return self.observe(self.world, self._op, self._desired)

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


def _failure_reason(result) -> str:
    failed = [r for r in result.executed if not r.succeeded]
    if failed:
        return (
            f"{failed[-1].executor} on {failed[-1].operator}: {failed[-1].status.value} ({failed[-1].reason})"
        )
    return result.reason


def make_env(
    env: str = DEFAULT_FAMILY,
    operator: str | None = None,
    *,
    novelty: str | None = None,
    novelty_seed: int = 0,
    config: Any = None,
    goals: str = "none",
    goal_mode: str = "mask",
    augment_detector: bool = False,
    reward_success: float | None = None,
    reward_step: float | None = None,
    success: str = "beta",
    max_episode_steps: int | None = None,
    terminate_on_success: bool = True,
    render_mode: str | None = None,
    world: Any = None,
    start: str = "prefix",
    impasse: Any = None,
    free_actions: bool = False,
    where: Conjunction[Atom] | None = None,
) -> gym.Env:
    """An operator MDP of family ``env`` with the sparse task reward: the Gymnasium entry point.

    ``world`` (a built world, novelties applied) takes the place of ``config``/``novelty``: a
    learner is given its world by the harness and never builds one from a novelty's name.
    """

    fam = get_family(env)
    if world is None:
        overrides = fam.image_settings() if render_mode == "rgb_array" else {}
        world = fam.world(config, **overrides)
        if novelty:
            # The novelty's random draws are seeded: the same scene in every process, and the same
            # as the harness's evaluation world for the same seed.
            apply_novelties(world, novelty, seed=novelty_seed)
    spec = ObservationSpec(augment_detector, goals, goal_mode)
    return OperatorEnv(
        fam,
        world,
        operator,
        observation=spec,
        success=success,
        max_episode_steps=max_episode_steps,
        terminate_on_success=terminate_on_success,
        start=start,
        impasse=impasse,
        render_mode=render_mode,
        free_actions=free_actions,
        where=where,
        reward=SparseTaskReward(
            fam.rewards.success if reward_success is None else reward_success,
            fam.rewards.step if reward_step is None else reward_step,
        ),
    )
