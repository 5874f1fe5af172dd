"""Learned skill executors: PPO over a family's options (seed §IV-A, prior-work-notes §7.3).

**The skill** (``skill``): a policy over the family's *options* for the failed operator
(:attr:`~surmount.envs.family.EnvFamily.skill_options`; on Driving the pre-novelty controller in
its lane, one lane to the left, one to the right). Every ``option_steps`` control steps (10, as in
the original) it chooses one, which runs as a nested option of the skill executor: an
``events.jsonl`` result nests the options it ran. The learner is SB3 PPO on :class:`OptionEnv`:

- the operator MDP (:class:`~surmount.envs.operator_mdp.OperatorEnv`: each episode starts where the
  operator starts, by the agent's own plan prefix, and succeeds when β holds) with ``Discrete(n)``
  actions;
- the reward of a choice is the sum of its control steps' sparse rewards (the family's −1 a step,
  +1000 on success), times ``reward_scale``; an option that gives up (a crash, the car off its path) ends the episode as a
  failure and costs the step rewards of the rest of the episode, so that failing early never pays.

T_adapt counts control steps. The original ran PPO with SB3's defaults (``n_steps=2048``, which
is 20 480 control steps a rollout, ``ent_coef=0``); the defaults here update every 64 choices
(640 control steps) with a little entropy, so that a 10k-step budget holds 15 updates. Set
``n_steps=2048 ent_coef=0`` for the original's settings.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import torch
from gymnasium import spaces
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.policies import ActorCriticPolicy

from surmount.config import from_dict
from surmount.envs.operator_mdp import ObservationBuilder, ObservationSpec, OperatorEnv
from surmount.errors import ValidationError
from surmount.executors.base import Executor, ExecutorStatus, Option
from surmount.executors.store import initiation_from_literals, load_policy_executor, save_policy_executor
from surmount.io import atomic_write_json
from surmount.learning.agents.base import AdaptationAgent, StepCallback, register_agent
from surmount.learning.agents.sb3 import check_start, start_where
from surmount.learning.persistence import load_model, load_rng, new_episode, save_rng


@dataclass(frozen=True)
class SkillConfig:
    """PPO over options; see the module docstring (the defaults are measured, not the original's)."""

    option_steps: int = 10
    """Control steps an option runs per choice (the original: 10)."""
    max_episode_steps: int = 600
    """Control steps per training episode and the skill executor's step cap."""
    learning_rate: float = 3e-4
    n_steps: int = 64
    """Choices per PPO rollout (SB3's default, the original's: 2048)."""
    batch_size: int = 64
    n_epochs: int = 10
    gamma: float = 0.99
    gae_lambda: float = 0.95
    ent_coef: float = 0.01
    """Entropy bonus (SB3's default, the original's: 0)."""
    net_arch: tuple[int, ...] = (64, 64)
    reward_success: float | None = None
    """The reward on success (None: the family's, +1000)."""
    reward_step: float | None = None
    """The reward of every control step (None: the family's, −1)."""
    reward_scale: float = 0.001
    """Every reward times this (PPO learns on +1 / −0.001). SB3's PPO clips the gradient norm of
    the policy and value losses together; with returns near ±1000 the value loss takes the whole
    norm and the policy did not move (measured on PointRooms' Gate: P(option) stayed 0.50)."""
    start: str = "failure"
    """Where an episode starts: ``failure`` (the original's reset at the failure's place) or
    ``first`` (see :class:`~surmount.learning.agents.sb3.SACConfig`)."""

    def __post_init__(self) -> None:
        check_start(self.start)
        if self.option_steps <= 0 or self.max_episode_steps < self.option_steps:
            raise ValidationError(
                f"option_steps must be > 0 and at most max_episode_steps, got {self.option_steps} and {self.max_episode_steps}"
            )
        if self.n_steps < 2 or self.batch_size <= 0 or self.n_epochs <= 0:
            raise ValidationError(
                f"n_steps >= 2, batch_size > 0 and n_epochs > 0 are required, got {self.n_steps}, {self.batch_size}, {self.n_epochs}"
            )
        if not self.net_arch or any(n <= 0 for n in self.net_arch):
            raise ValidationError(f"net_arch must be positive layer sizes, got {self.net_arch}")
        if self.reward_scale <= 0:
            raise ValidationError(f"reward_scale must be > 0, got {self.reward_scale}")


def require_options(family: Any) -> None:
    if family.skill_options is None:
        raise ValidationError(
            f"family {family.name} has no skill options (EnvFamily.skill_options), which a learned skill chooses among"
        )


def family_options(family: Any, operator: str) -> list[Executor]:
    """The family's skill options of ``operator``, or a clear error where it has none."""
    require_options(family)
    options = list(family.skill_options(operator))
    if not options:
        raise ValidationError(f"family {family.name} has no skill options for operator {operator!r}")
    return options


class OptionEnv(gym.Env):
    """The operator MDP with a ``Discrete`` choice among options (see the module docstring)."""

    def __init__(
        self,
        core: OperatorEnv,
        options: list[Executor],
        option_steps: int,
        max_steps: int,
        reward_success: float,
        reward_step: float,
    ):
        self.core, self.world, self.options = core, core.world, options
        self.option_steps, self.max_steps = option_steps, max_steps
        self.r_success, self.r_step = reward_success, reward_step
        self.action_space = spaces.Discrete(len(options))
        self.observation_space = core.observation_space
        self.control_steps = 0
        """Control steps taken so far, over every episode (T_adapt counts these)."""
        self.limit: int | None = None
        """:attr:`control_steps` never passes it: an option is cut short there (a slice's end)."""

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        _, info = self.core.reset(seed=seed)
        self._op = self.core.operator
        assert self._op is not None
        self._beta = self.world.expected_effects(self._op)
        self.options[0].policy.reset(self.world, self._op)  # the options' view of the world
        self._t = 0
        return self.core.observation(), info

    def step(self, action):
        option = self.options[int(action)]
        budget = min(self.option_steps, self.max_steps - self._t)
        if self.limit is not None:
            budget = min(budget, max(self.limit - self.control_steps, 0))
        result = option.execute(self.world, self._op, self._beta, max_steps=budget)
        self._t += result.steps
        self.control_steps += result.steps
        success = self._beta.holds(self.world.detect())
        failed = not success and result.status in (ExecutorStatus.FAILED, ExecutorStatus.NOT_APPLICABLE)
        reward = self.r_step * result.steps
        if success:
            reward += self.r_success
        elif failed:  # failing never pays: the rest of the episode's step rewards
            reward += self.r_step * (self.max_steps - self._t)
        terminated = success or failed
        capped = self.limit is not None and self.control_steps >= self.limit
        truncated = not terminated and (self._t >= self.max_steps or self.world.time_up or capped)
        info = {"is_success": success, "control_steps": result.steps, "option": option.name}
        return self.core.observation(), float(reward), terminated, truncated, info

    def close(self) -> None:
        self.core.close()


class SkillPolicy:
    """π of a learned skill executor: the PPO policy's choice of option, every ``option_steps``."""

    def __init__(self, model, observe: ObservationBuilder, options: list[Executor], option_steps: int):
        self.model, self.observe, self.options, self.option_steps = model, observe, options, option_steps

    def reset(self, world, operator) -> None:
        self._operator = operator
        self.options[0].policy.reset(world, operator)  # the view OptionEnv trains on

    def act(self, world) -> Option:
        k, _ = self.model.predict(self.observe(world, self._operator, None), deterministic=True)
        return Option(self.options[int(k)], self._operator, self.option_steps)


@register_agent(
    "skill", "PPO over the family's options for the failed operator: a learned skill executor (§7.3)"
)
class SkillAgent(AdaptationAgent):
    """See the module docstring."""

    name = "skill"
    Config = SkillConfig
    config: SkillConfig

    @classmethod
    def check(cls, config: Any, family: Any, novelty: str) -> None:
        require_options(family)

    def setup(self) -> None:
        torch.set_num_threads(1)
        ctx, c = self.context, self.config
        self.options = family_options(ctx.family, ctx.operator.name)
        core = OperatorEnv(
            ctx.family,
            ctx.make_world(),
            ctx.operator.name,
            max_episode_steps=c.max_episode_steps,
            where=start_where(c.start, ctx),
        )
        r = ctx.family.rewards
        self.env = OptionEnv(
            core,
            self.options,
            c.option_steps,
            c.max_episode_steps,
            c.reward_scale * (r.success if c.reward_success is None else c.reward_success),
            c.reward_scale * (r.step if c.reward_step is None else c.reward_step),
        )
        self.model = PPO(
            "MlpPolicy",
            Monitor(self.env),
            seed=ctx.seed,
            device="cpu",
            verbose=0,
            tensorboard_log=str(ctx.out / "tensorboard"),
            **self._ppo_kwargs(),
        )
        core.reset(seed=ctx.seed)

    def _ppo_kwargs(self) -> dict[str, Any]:
        c = self.config
        return dict(
            learning_rate=c.learning_rate,
            n_steps=c.n_steps,
            batch_size=c.batch_size,
            n_epochs=c.n_epochs,
            gamma=c.gamma,
            gae_lambda=c.gae_lambda,
            ent_coef=c.ent_coef,
            policy_kwargs={"net_arch": list(c.net_arch)},
        )

    @property
    def steps(self) -> int:
        return self.env.control_steps

    def learn(self, steps: int, callback: StepCallback | None = None) -> None:
        """PPO rollouts (``n_steps`` choices each) until ``steps`` more control steps, exactly: the
        option under way at the slice's end is cut short there, and the unfinished rollout is
        not trained on (SB3 stops collecting when the callback says so)."""
        agent, outer = self, callback

        class _Step(BaseCallback):
            stopped = False

            def _on_step(self) -> bool:
                dones, infos = self.locals.get("dones"), self.locals.get("infos") or [{}]
                metrics = {}
                if dones is not None and bool(dones[0]):
                    metrics["episode/success"] = float(infos[0].get("is_success", False))
                go = outer(agent.steps, metrics) if outer is not None else True
                go = go and agent.steps < target
                self.stopped = self.stopped or not go
                return go

        # Every slice starts a fresh episode, in an uninterrupted run as in a resumed one (the
        # environment's state is not checkpointed).
        new_episode(self.model)
        step, target = _Step(), self.steps + steps
        self.env.limit = target
        while self.steps < target and not step.stopped:
            self.model.learn(
                total_timesteps=self.config.n_steps,
                callback=step,
                reset_num_timesteps=False,
                tb_log_name="ppo",
                progress_bar=False,
            )

    # ------------------------------------------------------------------ executor

    def executor(self, name: str) -> Executor:
        ctx = self.context
        return self._executor(
            name, self.model.policy, ctx.operator.name, ctx.initiation, ctx.novelty_label, self.config,
            self.steps, ctx.family, self.options,
        )  # fmt: skip

    @classmethod
    def _executor(cls, name, policy, operator, initiation, novelty, config, steps, family, options):
        observe = ObservationBuilder(family, ObservationSpec())
        return Executor(
            name,
            operator,
            SkillPolicy(policy, observe, options, config.option_steps),
            max_steps=config.max_episode_steps,
            initiation=initiation,
            novelty_pattern=frozenset((novelty or "").split("+")) - {""},
            kind="skill",
            meta={"agent": cls.name, "steps": steps},
        )

    def describe_executor(self) -> dict[str, Any]:
        return {**super().describe_executor(), "options": [x.name for x in self.options]}

    def save_executor(self, path: Path) -> None:
        save_policy_executor(path, self.model.policy, self.describe_executor())

    @classmethod
    def load_executor(cls, path: Path, task, family, name: str | None = None) -> Executor:
        meta, policy = load_policy_executor(path, lambda meta: ActorCriticPolicy)
        op = meta["operator"].strip("()").split()[0]
        options = family_options(family, op)
        if [x.name for x in options] != meta["options"]:
            raise ValidationError(
                f"{path}: the skill chose among options {meta['options']}; family {family.name} now has {[x.name for x in options]}"
            )
        return cls._executor(
            name or f"{op}/{cls.name}/{meta['novelty']}",
            policy,
            op,
            initiation_from_literals(meta.get("initiation"), task),
            meta["novelty"],
            from_dict(cls.Config, meta["config"]),
            meta["steps"],
            family,
            options,
        )

    # ------------------------------------------------------------------ checkpoints

    def save(self, path: Path) -> None:
        path.mkdir(parents=True, exist_ok=True)
        self.model.save(path / "model.zip")
        atomic_write_json(path / "skill.json", {"control_steps": self.env.control_steps})
        save_rng(path / "rng.npz", {"action_space": self.model.action_space, "env": self.env.core})

    def load(self, path: Path) -> None:
        self.model = load_model(
            PPO,
            path / "model.zip",
            self.model.get_env(),
            device="cpu",
            tensorboard_log=str(self.context.out / "tensorboard"),
        )
        self.env.control_steps = int(json.loads((path / "skill.json").read_text())["control_steps"])
        load_rng(path / "rng.npz", {"action_space": self.model.action_space, "env": self.env.core})

    def close(self) -> None:
        self.env.close()
