"""Residual control learning (issue 11, stage 3): SAC on top of an executor the agent already has.

The learned policy outputs a correction ``r`` to a *base* executor's action ``b`` (the family's
parametrised executor of the operator at the best searched parameters, or its nominal motion):

    a = clip(b + residual_scale · r, −1, 1)

- The actor's last layer (the mean) starts at zero, so the deterministic policy starts as the base
  executor, step for step; its log-standard-deviation starts at ``initial_log_std`` so that the
  first exploration stays near the base motion.
- The observation is the operator MDP's with ``b`` appended (the base's phase is internal to it).
- ``learning_starts = 0``: the first actions come from the actor (the base plus a little noise),
  not from uniform random actions, so the replay buffer starts near the base executor's rollouts.
- The policy acts on the components the operator does not hold (``free_actions = True``): an
  output the environment overwrites stops SAC learning on this code base's measurements.
- ``residual_scale = 2`` lets the correction reach every action from every base action: the base is
  a prior, not a constraint (a mirrored motor needs the opposite of the base's action).
- ``operators = "family"``: one residual for every operator that has a parametrised executor,
  not only the failed one (a global novelty changes the dynamics under each: Driving's ice
  breaks every turn). Each training episode draws one of them uniformly
  (:class:`~surmount.envs.operator_mix.OperatorMix`); the observation gets a one-hot of the
  operator; the executor serves all of them (:attr:`Executor.also`).
- ``end_on_give_up``: an episode ends as a failure when the base executor gives up (a crash, the
  car off its path, its own step cap), and costs the step rewards of the rest of the episode, so
  that failing early never pays (the skill's rule); the deployed executor gives up with it.
  Without it (the first version) the episode runs on with the base's action held at zero, up to
  ``max_episode_steps``: on Driving's ice, 420 of 500 steps of an average episode after the car
  had left the road.

- ``correction = "parameters"``: the policy does not correct the base's action; every step it
  sets the base executor's parameters (its numeric parameters active at the base, each
  ``θ = clip(θ₀ + (residual_scale / 2) · r · (high − low), low, high)``, so that r = 0 is the
  base and the default scale reaches the whole range), and the action is the base's under them
  (:class:`ParameterMap`; the base's policy must have ``retune(params)``). On Driving that is the
  scripted controller's speeds and throttle gain, and ``pass_offset``, how far the car moves over
  around an obstacle its sensor sees: the steering the speeds lack to pass a parked car. It is a control-only
  parameter (``ParametrisedExecutor.control_parameters``), never searched; ``tune`` picks a subset
  (the first version: the five speeds and gains). The correction a turn under TireRain needs is
  then one steady value (the turn speed 8 → 4 m/s), which exploration noise around it does not
  spoil: with it and σ = 0.22 on every parameter the turns succeed in 20 of 20 tasks, where a
  steady throttle correction gets 10 at best and none with that noise
  (``benchmarks/diag_driving_outcomes.py setpoints``). ``action`` (the default) is the first
  version. The policy then reads no base action (there is none before it has chosen).
  ``auto``: ``parameters`` where the family's parametrised executors can be retuned every step
  (Driving's controller), ``action`` elsewhere (the hierarchy's global control).

``residual`` is also an agent of its own (base: the nominal motion); the ``unified`` agent runs it
as its stage 3 on the best executor its search found.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import torch
from stable_baselines3.sac.policies import SACPolicy

from surmount.config import from_dict
from surmount.envs.operator_mdp import ActionMap, ObservationBuilder, ObservationSpec
from surmount.envs.operator_mix import OperatorMix
from surmount.errors import UnknownNameError, ValidationError
from surmount.executors import Executor
from surmount.executors.store import (
    initiation_from_literals,
    load_policy_executor,
    register_executor_type,
    save_policy_executor,
)
from surmount.io import atomic_write_json
from surmount.learning.agents.base import AdaptContext, register_agent
from surmount.learning.agents.corrections import (
    ParameterMap,
    ResidualAction,
    ResidualPolicy,
    base_factory,
    check_tune,
    parameter_map,
    require_retune,
    resolve_correction,
)
from surmount.learning.agents.sb3 import Recipe, SACConfig, SB3Agent

CORRECTIONS = ("action", "parameters", "auto")
OPERATOR_SCOPES = ("failed", "family")


@dataclass(frozen=True)
class ResidualConfig(SACConfig):
    """SAC's settings for a residual on a base executor (see the module docstring)."""

    learning_starts: int = 0
    net_arch: tuple[int, ...] = (256, 256)
    layer_norm: bool = True
    gradient_steps: int = 2
    """LayerNorm networks at two updates per step: on PointRooms' Mirror the residual converged
    in 1 833 steps against 4 250 for plain SAC (``benchmarks/bench_residual_learners.py``, 3 seeds;
    ``layer_norm=False, gradient_steps=1`` is the first version)."""
    free_actions: bool = True
    residual_scale: float = 2.0
    """a = clip(base + residual_scale · r, −1, 1) with r in [−1, 1]."""
    initial_log_std: float = -1.5
    """The actor's log σ at the start (σ ≈ 0.22 before tanh): exploration near the base."""
    operators: str = "failed"
    """``failed``: a residual for the failed operator; ``family``: one for every operator of
    the family with a parametrised executor (see the module docstring)."""
    end_on_give_up: bool = False
    """End an episode as a failure when the base executor gives up (see the module docstring)."""
    correction: str = "action"
    """``action``: the policy corrects the base's action (the first version); ``parameters``: it
    sets the base executor's parameters every step; ``auto``: ``parameters`` where the family
    retunes (see the module docstring)."""
    tune: tuple[str, ...] = ()
    """With ``correction = "parameters"``: the names of the parameters the policy sets; empty:
    every numeric one active at the base, its control-only ones included (Driving's
    ``pass_offset``). The first version set the searchable ones alone (Driving's five speeds and
    gains)."""

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.residual_scale <= 0:
            raise ValidationError(f"residual_scale must be > 0, got {self.residual_scale}")
        if self.operators not in OPERATOR_SCOPES:
            raise UnknownNameError("operators", self.operators, OPERATOR_SCOPES)
        if self.correction not in CORRECTIONS:
            raise UnknownNameError("correction", self.correction, CORRECTIONS)


def _residual_wrap(env, agent: SB3Agent):
    assert isinstance(agent, ResidualAgent)
    c = agent.config
    step = None
    if c.end_on_give_up:
        step = agent.context.family.rewards.step if c.reward_step is None else c.reward_step
    return ResidualAction(
        env,
        agent.make_base,
        c.residual_scale,
        give_up_step=step,
        tune=agent.parameter_map(),
    )


@register_agent("residual", "SAC residual on the operator's parametrised executor (stage 3 of unified)")
class ResidualAgent(SB3Agent):
    """See the module docstring. ``base_params`` (set before :meth:`setup`) are the base
    executor's parameters; empty: the nominal motion."""

    name = "residual"
    Config = ResidualConfig
    config: ResidualConfig
    recipe = Recipe(success="beta", wrappers=(_residual_wrap,))
    base_params: dict[str, Any] = {}

    def __init__(self, config: ResidualConfig, context: AdaptContext):
        correction = resolve_correction(config.correction, context.family)
        super().__init__(replace(config, correction=correction), context)

    def _spec(self):
        ctx = self.context
        spec = ctx.family.parametrised.get(ctx.operator.name)
        if spec is None:
            raise ValidationError(
                f"agent 'residual' needs a parametrised executor of {ctx.operator.name!r}; "
                f"family {ctx.family.name} has them for: {', '.join(sorted(ctx.family.parametrised)) or 'none'}"
            )
        return spec

    def parameter_map(self) -> ParameterMap | None:
        """What the policy's action sets with ``correction = "parameters"`` (else None)."""
        if self.config.correction != "parameters":
            return None
        return parameter_map(
            self.context.family,
            self.operator_names,
            self.base_params,
            self.config.residual_scale,
            tuple(self.config.tune),
        )

    @classmethod
    def check(cls, config: Any, family: Any, novelty: str) -> None:
        super().check(config, family, novelty)
        if config.correction == "parameters":
            require_retune(family)
        if resolve_correction(config.correction, family) == "parameters":
            check_tune(family, tuple(config.tune))

    def make_base(self, operator: str | None = None):
        """A fresh base executor of ``operator`` (default: the failed one) at :attr:`base_params`."""
        return base_factory(self.context.family, self.context.operator.name, self.base_params)(operator)

    @property
    def operator_names(self) -> tuple[str, ...]:
        """The operators the residual serves, the failed one first."""
        ctx = self.context
        if self.config.operators == "failed":
            return (ctx.operator.name,)
        names = {o.name for o in ctx.task.domain.operators}
        others = sorted(n for n in ctx.family.parametrised if n in names and n != ctx.operator.name)
        return (ctx.operator.name, *others)

    def base_env(self):
        """The failed operator's MDP, or (``operators=family``) a mix of every served operator's,
        on one world."""
        if self.config.operators == "failed":
            return super().base_env()
        world = self.context.make_world()
        failed = self.context.operator.name
        return OperatorMix(
            [self.operator_env(name, world, where=name == failed) for name in self.operator_names]
        )

    def setup(self) -> None:
        self._spec()
        super().setup()
        actor = self.model.policy.actor
        with torch.no_grad():
            actor.mu.weight.zero_()
            actor.mu.bias.zero_()
            actor.log_std.weight.zero_()
            actor.log_std.bias.fill_(self.config.initial_log_std)

    def save(self, path: Path) -> None:
        super().save(path)
        mix = self._mix()
        if mix is not None:
            atomic_write_json(path / "operator_mix.json", mix.state_dict())

    def load(self, path: Path) -> None:
        super().load(path)
        mix = self._mix()
        if mix is not None and (path / "operator_mix.json").exists():
            mix.load_state_dict(json.loads((path / "operator_mix.json").read_text()))

    def _mix(self) -> Any:
        """The operator mix under the wrappers (``operators=family``), else None."""
        env = self.env
        while env is not None and not isinstance(env, OperatorMix):
            env = getattr(env, "env", None)
        return env

    def executor(self, name: str):
        ctx = self.context
        return _executor(
            name,
            self.model,
            ctx.family,
            ctx.operator.name,
            self.operator_names,
            self.config,
            self.make_base,
            ctx.initiation,
            ctx.novelty_pattern,
            self.describe_executor(),
            self.parameter_map(),
        )

    def describe_executor(self) -> dict[str, Any]:
        return {
            **super().describe_executor(),
            "type": "residual",
            "base_params": dict(self.base_params),
            "operators": list(self.operator_names),
            **({"tuned": list(tune.names)} if (tune := self.parameter_map()) is not None else {}),
        }

    @classmethod
    def load_executor(cls, path: Path, task, family, name: str | None = None):
        meta, model = load_policy_executor(path, lambda meta: SACPolicy)
        op = task.ground_operator(*meta["operator"].strip("()").split())
        c = from_dict(ResidualConfig, meta["config"])
        base_params = meta.get("base_params") or {}
        make_base = base_factory(family, op.name, base_params)
        operators = tuple(meta.get("operators") or (op.name,))
        tune = None
        if c.correction == "parameters":
            # an executor saved before control-only parameters existed tuned the searchable ones
            spec = family.parametrised[op.name]
            names = meta.get("tuned") or [
                n
                for n in ParameterMap(spec, base_params, c.residual_scale).names
                if n in {p.name for p in spec.parameters}
            ]
            tune = parameter_map(family, operators, base_params, c.residual_scale, tuple(names))
        return _executor(
            name or f"{op.name}/residual/{meta['novelty']}",
            model,
            family,
            op.name,
            operators,
            c,
            make_base,
            initiation_from_literals(meta.get("initiation"), task),
            frozenset((meta.get("novelty") or "").split("+")) - {""},
            meta,
            tune,
        )


def _executor(
    name, model, family, operator, operators, c, make_base, initiation, novelty_pattern, meta, tune=None
):
    """The residual executor of ``operator`` (and of ``operators[1:]`` when it serves several)."""
    several = tuple(operators) if len(operators) > 1 else ()
    # with end_on_give_up the policy gives up at its base's cap: the executor's is the largest
    max_steps = c.max_episode_steps
    if c.end_on_give_up:
        max_steps = max(make_base(o).max_steps for o in operators)
    return Executor(
        name,
        operator,
        ResidualPolicy(
            model,
            ObservationBuilder(family, ObservationSpec()),
            ActionMap.of(family.held_actions(operator), c.free_actions),
            make_base,
            c.residual_scale,
            operators=several,
            give_up=c.end_on_give_up,
            tune=tune,
        ),
        max_steps=max_steps,
        initiation=initiation,
        novelty_pattern=novelty_pattern,
        meta=meta,
        also=tuple(o for o in operators if o != operator),
    )


def _save_residual(executor, path: Path) -> None:
    """The store's saver of a residual executor (the unified agent's stage 3)."""
    sidecar = {
        k: v for k, v in executor.meta.items() if k != "path"
    }  # where it was read from, not what it is
    save_policy_executor(path, executor.policy.model.policy, sidecar)


def _load_residual(path: Path, meta: dict, task, family):
    return ResidualAgent.load_executor(path, task, family)


register_executor_type("residual", _load_residual, _save_residual)
