"""How a residual's action reaches the world (:mod:`.residual`): a correction of its base
executor's action, or the base executor's parameters set every step.

- :class:`BaseAction`: the base executor's next action in the policy's action space;
- :class:`ParameterMap`: ``correction = "parameters"``, the policy's action → the base's parameters;
- :class:`ResidualAction`: the training wrapper of the operator MDP (or a mix of several);
- :class:`ResidualPolicy`: π of the deployed executor, which reads what the wrapper shows.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np

from surmount.envs.operator_mdp import ActionMap, ObservationBuilder
from surmount.errors import ValidationError

BaseFactory = Callable[[str], Any]
"""Makes a fresh base executor of an operator name (its policy is stateful: one per episode)."""


class ParameterMap:
    """``correction = "parameters"``: the policy's action r in [−1, 1]^k → the base executor's
    parameters. The tuned ones are the numeric parameters active at the base (θ₀: ``base_params``
    over the defaults), its control-only ones included, each
    ``θ = clip(θ₀ + (scale / 2) · r · (high − low), low, high)``; ``names`` picks some of them."""

    def __init__(self, spec: Any, base_params: dict[str, Any], scale: float, names: tuple[str, ...] = ()):
        values = {**spec.defaults(), **base_params}
        numeric = tuple(
            p
            for p in (*spec.parameters, *spec.control_parameters)
            if not p.choices and (p.active_if is None or values.get(p.active_if[0]) == p.active_if[1])
        )
        unknown = [n for n in names if n not in {p.name for p in numeric}]
        if unknown:
            raise ValidationError(
                f"tune: the executor of {spec.operator!r} has no numeric parameter "
                f"{', '.join(map(repr, unknown))}; it has: {', '.join(p.name for p in numeric) or 'none'}"
            )
        self.tuned = tuple(p for p in numeric if not names or p.name in names)
        if not self.tuned:
            raise ValidationError(
                f"correction=parameters: the executor of {spec.operator!r} has no numeric parameter"
            )
        self.names = tuple(p.name for p in self.tuned)
        self.centre = np.array([float(values[p.name]) for p in self.tuned])
        self.low = np.array([p.low for p in self.tuned], dtype=np.float64)
        self.high = np.array([p.high for p in self.tuned], dtype=np.float64)
        self.half = scale / 2.0 * (self.high - self.low)

    @property
    def dim(self) -> int:
        return len(self.tuned)

    def __call__(self, r: np.ndarray) -> dict[str, float]:
        x = np.clip(self.centre + self.half * np.asarray(r, dtype=np.float64), self.low, self.high)
        return dict(zip(self.names, map(float, x), strict=True))


def parameter_map(
    family: Any,
    operators: tuple[str, ...],
    base_params: dict[str, Any],
    scale: float,
    names: tuple[str, ...] = (),
) -> ParameterMap:
    """The :class:`ParameterMap` of ``operators[0]``'s parametrised executor; every operator served
    must tune the same parameters (one policy outputs them)."""
    maps = [ParameterMap(family.parametrised[o], base_params, scale, names) for o in operators]
    for o, m in zip(operators[1:], maps[1:], strict=True):
        if m.names != maps[0].names:
            raise ValidationError(
                f"correction=parameters: {o!r} tunes {', '.join(m.names)}, {operators[0]!r} "
                f"{', '.join(maps[0].names)}; one control serves operators with the same parameters"
            )
    return maps[0]


def check_tune(family: Any, names: tuple[str, ...]) -> None:
    """Refuse, before a run starts, a ``tune`` name that no parametrised executor of ``family``
    has as a numeric parameter active at its defaults (the base of the hierarchy's control and
    of the ``residual`` agent)."""
    known = {n for spec in family.parametrised.values() for n in ParameterMap(spec, {}, 2.0).names}
    unknown = [n for n in names if n not in known]
    if unknown:
        raise ValidationError(
            f"tune: family {family.name} has no numeric parameter {', '.join(map(repr, unknown))}; "
            f"accepted: {', '.join(sorted(known)) or 'none'}"
        )


def retunable(family: Any) -> bool:
    """Whether every parametrised executor of ``family`` can be retuned every step (its policy
    has ``retune``), and there is one."""
    ops = sorted(family.parametrised)
    return bool(ops) and all(
        hasattr(family.parametrised[o].make(f"{o}/check", {}).policy, "retune") for o in ops
    )


def resolve_correction(setting: str, family: Any) -> str:
    """The ``correction`` a residual on ``family`` makes of ``setting`` (``auto``: ``parameters``
    where the family retunes, :func:`retunable`, else ``action``)."""
    if setting != "auto":
        return setting
    return "parameters" if retunable(family) else "action"


def require_retune(family: Any) -> None:
    """Refuse ``correction=parameters`` on a family whose parametrised executors cannot be
    retuned every step (see :func:`retunable`)."""
    ops = sorted(family.parametrised)
    if not retunable(family):
        raise ValidationError(
            f"correction=parameters needs parametrised executors whose policies have retune(params); "
            f"family {family.name} has none (its parametrised executors: {', '.join(ops) or 'none'}); "
            f"use correction=action"
        )


class BaseAction:
    """The base executor's next action in the policy's action space (zeros once it gives up).

    ``done`` says the base has given up: its policy returned None, or (``cap``) it has run its
    executor's ``max_steps``. ``tune`` (a :class:`ParameterMap`): each call takes the policy's
    action and retunes the base with it first."""

    def __init__(
        self,
        make_base: BaseFactory,
        actions: ActionMap,
        world_dim: int,
        cap: bool = False,
        tune: ParameterMap | None = None,
    ):
        self.make_base, self.actions, self.world_dim, self.cap = make_base, actions, world_dim, cap
        self.tune = tune

    def reset(self, world, operator) -> None:
        base = self.make_base(operator.name)
        self.policy, self.max_steps = base.policy, base.max_steps
        if self.tune is not None and not hasattr(self.policy, "retune"):
            raise ValidationError(
                f"correction=parameters: the executor of {operator.name!r} has no retune(params)"
            )
        self.policy.reset(world, operator)
        self.done = False
        self.t = 0

    def __call__(self, world, r: np.ndarray | None = None) -> np.ndarray:
        if r is not None and self.tune is not None and not self.done:
            self.policy.retune(self.tune(r))
        a = None if self.done or (self.cap and self.t >= self.max_steps) else self.policy.act(world)
        self.t += 1
        if not isinstance(a, np.ndarray):  # gave up (None) or handed over to an option: hold
            self.done, a = True, np.zeros(self.world_dim)
        return self.actions.from_world(np.clip(a, -1.0, 1.0))


def one_hot(names: tuple[str, ...], name: str) -> np.ndarray:
    """The operator's one-hot among ``names`` (empty for a single operator)."""
    if len(names) < 2:
        return np.zeros(0)
    v = np.zeros(len(names))
    v[names.index(name)] = 1.0
    return v


def combine(base: np.ndarray, residual: np.ndarray, scale: float) -> np.ndarray:
    return np.clip(base + scale * np.asarray(residual, dtype=np.float64), -1.0, 1.0)


class ResidualAction(gym.Wrapper):
    """The operator MDP (or an :class:`~surmount.envs.operator_mix.OperatorMix` of several) with
    the learner's action as a correction of the base executor's; the observation is the MDP's,
    the operator's one-hot (several operators only) and the base action.

    ``give_up_step`` (not None): the episode ends as a failure when the base gives up, with the
    step reward of each remaining step of the episode added.

    ``tune`` (a :class:`ParameterMap`, ``correction = "parameters"``): the learner's action sets the
    base's parameters instead, and the world takes the base's action under them; the policy reads
    no base action. A base that gives up before its action ends the episode in that step, and the
    world does not move."""

    def __init__(
        self,
        env,
        make_base: BaseFactory,
        scale: float,
        give_up_step: float | None = None,
        tune: ParameterMap | None = None,
    ):
        super().__init__(env)
        self.tune = tune
        self.core = env.unwrapped
        self.names: tuple[str, ...] = getattr(self.core, "operator_names", ())
        world = self.core.world
        self.base = BaseAction(
            make_base, self.core.actions, world.action_dim, cap=give_up_step is not None, tune=tune
        )
        self.give_up_step = give_up_step
        obs, n = env.observation_space, env.action_space.shape[0]
        if tune is not None:
            self.action_space = gym.spaces.Box(-1.0, 1.0, (tune.dim,), dtype=np.float32)
        if not isinstance(obs, gym.spaces.Box):
            raise ValidationError("a residual policy takes flat (Box) observations, not goal dictionaries")
        k = len(self.names) if len(self.names) > 1 else 0  # the one-hot's length
        n = n if tune is None else 0  # the base action, read by an action correction
        self.observation_space = gym.spaces.Box(
            np.concatenate([obs.low, np.zeros(k), -np.ones(n)]).astype(np.float32),
            np.concatenate([obs.high, np.ones(k), np.ones(n)]).astype(np.float32),
            dtype=np.float32,
        )
        self.scale = scale

    def _obs(self, obs) -> np.ndarray:
        return np.concatenate([obs, self._hot, self._b]).astype(np.float32)

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        op = self.core._op
        self._hot = one_hot(self.names, op.name)
        self.base.reset(self.core.world, op)
        self._b = self.base(self.core.world) if self.tune is None else np.zeros(0)
        self._t = 0
        self._last = self._obs(obs)
        return self._last, info

    def step(self, action):
        if self.tune is not None:
            a = self.base(self.core.world, action)
            if self.give_up_step is not None and self.base.done:  # gave up before acting
                reward = self.give_up_step * max(1, self.core.max_episode_steps - self._t)
                self._t += 1
                return self._last, reward, True, False, {"is_success": False, "gave_up": True}
        else:
            a = combine(self._b, action, self.scale)
        obs, reward, terminated, truncated, info = self.env.step(a)
        self._t += 1
        if self.tune is None:
            self._b = self.base(self.core.world)
        if self.give_up_step is not None and self.base.done and not terminated:
            # the base gave up: a failure, which costs the rest of the episode's step rewards
            reward += self.give_up_step * max(0, self.core.max_episode_steps - self._t)
            terminated, truncated = True, False
            info = {**info, "gave_up": True}
        self._last = self._obs(obs)
        return self._last, reward, terminated, truncated, info


class ResidualPolicy:
    """π of the learned executor: the base executor's action corrected by the SB3 model's.

    ``operators``: the operators it serves when several (their one-hot is in the observation);
    ``give_up``: it gives up (None) when its base does, as in training with ``end_on_give_up``."""

    def __init__(
        self,
        model,
        observe: ObservationBuilder,
        actions: ActionMap,
        make_base: BaseFactory,
        scale: float,
        operators: tuple[str, ...] = (),
        give_up: bool = False,
        tune: ParameterMap | None = None,
    ):
        self.model, self.observe, self.actions, self.scale = model, observe, actions, scale
        self.make_base, self.operators, self.give_up = make_base, operators, give_up
        self.tune = tune

    def reset(self, world, operator) -> None:
        self._operator = operator
        self._hot = one_hot(self.operators, operator.name)
        self.base = BaseAction(
            self.make_base, self.actions, world.action_dim, cap=self.give_up, tune=self.tune
        )
        self.base.reset(world, operator)

    def act(self, world):
        if self.tune is not None:
            obs = np.concatenate([self.observe(world, self._operator, None), self._hot])
            r, _ = self.model.predict(obs.astype(np.float32), deterministic=True)
            b = self.base(world, r)
            return None if self.give_up and self.base.done else self.actions.to_world(b)
        b = self.base(world)
        if self.give_up and self.base.done:
            return None
        obs = np.concatenate([self.observe(world, self._operator, None), self._hot, b]).astype(np.float32)
        r, _ = self.model.predict(obs, deterministic=True)
        return self.actions.to_world(combine(b, r, self.scale))


def base_factory(family: Any, default: str, params: dict[str, Any]) -> Callable[[str | None], Any]:
    """``make(operator=None)``: a fresh base executor of ``operator`` (``default`` when None),
    the family's parametrised executor at ``params``."""
    params = dict(params)

    def make(operator: str | None = None):
        op = operator or default
        return family.parametrised[op].make(f"{op}/base", dict(params))

    return make
