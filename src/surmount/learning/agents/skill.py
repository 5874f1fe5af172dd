"""Learned skill executors and the nested hierarchy's dispatch (seed §IV-A, prior-work-notes §7.3-7.4).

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

**The hierarchy** (``hierarchy``): the paper's dispatch by the novelty's *given* class (§7.4, quirk
4 fixed; ``locality=label``, the faithful setting): a local novelty (a single novelty labelled
local) gets a new skill, a global one (one labelled global, or several together: the original's
``len(novelty_list) > 1``) a new control executor. The default, ``locality=parts``, dispatches a
single novelty the same way and gives a composite with a local part a skill first (below). The
control executor is the residual SAC on the operator's pre-novelty executor (:mod:`.residual`):
it starts as that executor, which is what "warm-started from the closest one" gives when the
pre-novelty executors are scripted; ``control=sac`` trains plain SAC from scratch instead.
``locality=local|global`` overrides the label; the ``unified`` agent finds the class by itself.

**Escalation** (``locality=escalate``, or ``parts`` for a label of several novelties with a local
one among them): a skill first, the cheaper repair; once an evaluation after ``escalate_after``
skill steps misses the run's threshold, a control for the rest of the run. The original's rule
calls every composite global, but a composite's global part need not break the plan: under
Driving's Obstacle+Mist the skill over the lane options converges as it does under Obstacle (the
skill does not read the sensor that Mist shortens), while the control, whose pass reads that
sensor, seldom does. By default (``escalate_on=where``) the skill escalates as soon as most of
an evaluation's failures began elsewhere than where it applies, and at ``escalate_after`` (5 000)
skill steps at the latest: on Driving's composites this converged in 8 of 14 runs against 4 of
14 under ``label`` (BENCHMARKS.md, "A skill first for a composite novelty").
"""

from __future__ import annotations

import json
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Any

import gymnasium as gym
from gymnasium import spaces

from surmount.envs.operator_mdp import ObservationBuilder, ObservationSpec, OperatorEnv
from surmount.errors import UnknownNameError, ValidationError
from surmount.executors.base import Executor, ExecutorStatus, Option
from surmount.io import atomic_write_json
from surmount.learning.agents.base import AdaptationAgent, AdaptContext, StepCallback, register_agent
from surmount.learning.agents.sb3 import check_start, start_where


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
        import torch
        from stable_baselines3 import PPO
        from stable_baselines3.common.monitor import Monitor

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
        from stable_baselines3.common.callbacks import BaseCallback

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
        self.model._last_obs = None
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
        path.mkdir(parents=True, exist_ok=True)
        self.model.policy.save(str(path / "policy.pth"))
        atomic_write_json(path / "executor.json", self.describe_executor())

    @classmethod
    def load_executor(cls, path: Path, task, family, name: str | None = None) -> Executor:
        from stable_baselines3.common.policies import ActorCriticPolicy

        from surmount.config import from_dict
        from surmount.executors.store import initiation_from_literals

        meta = json.loads((Path(path) / "executor.json").read_text())
        op = meta["operator"].strip("()").split()[0]
        options = family_options(family, op)
        if [x.name for x in options] != meta["options"]:
            raise ValidationError(
                f"{path}: the skill chose among options {meta['options']}; family {family.name} now has {[x.name for x in options]}"
            )
        policy = ActorCriticPolicy.load(str(Path(path) / "policy.pth"), device="cpu")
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
        from surmount.experiments.checkpoint import save_rng

        path.mkdir(parents=True, exist_ok=True)
        self.model.save(path / "model.zip")
        atomic_write_json(path / "skill.json", {"control_steps": self.env.control_steps})
        save_rng(path / "rng.npz", {"action_space": self.model.action_space, "env": self.env.core})

    def load(self, path: Path) -> None:
        from stable_baselines3 import PPO

        from surmount.experiments.checkpoint import load_rng

        self.model = PPO.load(
            path / "model.zip",
            env=self.model.get_env(),
            device="cpu",
            tensorboard_log=str(self.context.out / "tensorboard"),
        )
        vec = self.model.get_env()
        assert vec is not None
        vec._seeds = [None] * vec.num_envs  # as SB3Agent.load: no pending seed after a load
        self.env.control_steps = int(json.loads((path / "skill.json").read_text())["control_steps"])
        load_rng(path / "rng.npz", {"action_space": self.model.action_space, "env": self.env.core})

    def close(self) -> None:
        self.env.close()


# ---------------------------------------------------------------------------- the hierarchy

LOCALITIES = ("label", "local", "global", "escalate", "parts")
CONTROLS = ("residual", "sac")
CONTROL_OPERATORS = ("family", "failed")
CONTROL_INITIATIONS = ("everywhere", "failure")
CONTROL_NOISES = (
    "white",
    "pink",
    "pink_control_only",
    "held",
    "held_control_only",
    "bandit",
    "bandit_impasse",
)
CONTROL_CORRECTIONS = ("auto", "action", "parameters")
ESCALATE_ON = ("steps", "where")


@dataclass(frozen=True)
class HierarchyConfig(SkillConfig):
    """The skill's settings (the local branch) and how the class is chosen."""

    locality: str = "parts"
    """``label``: the novelty's given class (the paper's); ``local`` / ``global``: forced;
    ``escalate``: a skill first, and a control once an evaluation after ``escalate_after`` skill
    steps misses the run's threshold (the class found by trying, without the label); ``parts``:
    each part of the label, a single novelty by its class, several of them with a local part
    ``escalate`` (the local part may be all that breaks the plan: under Obstacle+Mist the skill
    alone converges), several global ones ``global``; on a family without skill options a
    composite is ``global``, as under ``label``. ``parts`` is the default; the paper's rule is
    ``label``."""
    escalate_after: int = 5000
    """With ``escalate`` and ``escalate_on=steps``: the skill steps before an evaluation below
    the threshold hands the run to a control (measured with 2000: two evaluations; on Driving
    the skill of Obstacle+Mist met 0.9 at its first evaluation in four seeds, but needed 3.6k and
    4.2k steps in the other two). With ``escalate_on=where``: the skill's cap."""
    escalate_on: str = "where"
    """With ``escalate``: ``steps``, a missed evaluation escalates once the skill has had
    ``escalate_after`` steps; ``where``, it escalates as soon as fewer than half of its failed
    episodes failed where the skill applies (the failed operator, its I): the others failed
    elsewhere in the task, which the skill's options do not reach; ``escalate_after`` is then
    the skill's cap."""
    control: str = "residual"
    """The global branch: ``residual`` (SAC on the pre-novelty executor) or ``sac`` (from scratch)."""
    control_operators: str = "family"
    """The global residual's operators: ``family``, one control for every operator with a
    parametrised executor (a global novelty changes the dynamics under each); ``failed``, the
    failed operator's alone (the first version). With ``control=sac`` it has no effect."""
    control_initiation: str = "everywhere"
    """I of the global control: ``everywhere`` (a global novelty is not of one place; the
    original's global learner reset at random places) or ``failure`` (where the impasse was, as
    a local skill's; the first version)."""
    control_give_up: bool = True
    """The global residual's episodes end as failures when its base executor gives up (its
    ``end_on_give_up``); False: the first version. With ``control=sac`` it has no effect."""
    control_progress: float = 0.0
    """The global residual's reward per unit of its base executor's progress along its path (its
    ``progress_reward``; 0: the sparse reward alone). With ``control=sac`` it has no effect."""
    control_smoothing: float = 0.0
    """α of the moving average over what the global residual reads (its ``obs_smoothing``;
    0: none). With ``control=sac`` it has no effect."""
    control_observe_base: bool = True
    """Whether the global residual reads its base executor's action (its ``observe_base``).
    With ``control=sac`` it has no effect."""
    control_stack: int = 1
    """How many of its last readings the global residual reads (its ``obs_stack``; 1: the
    current one, the first version). With ``control=sac`` it has no effect."""
    control_log_std: float = -1.5
    """The global residual actor's log σ at the start (its ``initial_log_std``; −1.5: σ ≈ 0.22
    before tanh, the first version). With ``control=sac`` it has no effect."""
    control_mix: str = "uniform"
    """How the global residual's episodes draw their operator (its ``mix``): ``uniform``,
    ``failures`` (the operators where it still fails) or ``places`` (half of them at the ground
    operators where it, or the impasse, failed: the road of a parked car). With ``control=sac``
    it has no effect."""
    control_gamma: float = 0.99
    """The global residual's discount (its ``gamma``; 0.99: the first version). Under the task's
    reward (+1000 when the operator succeeds, −1 a step) and γ = 0.99, a turn done in 70 steps
    is worth 0.99^70 ≈ 0.49 of the success reward and one in 150 steps 0.99^150 ≈ 0.22: the fast
    turn pays even when it fails half the time, while a whole task needs every turn. With γ =
    0.999 (0.93 against 0.86) it pays only below a failure rate of about 7 %. With
    ``control=sac`` it has no effect."""
    control_correction: str = "auto"
    """What the global residual's policy outputs (its ``correction``): ``action``, a correction
    of the pre-novelty executor's action (the first version: a control over primitive actions);
    ``parameters``, the pre-novelty executor's parameters every step; ``auto``, ``parameters``
    where the family's parametrised executors can be retuned every step (Driving's controller)
    and ``action`` elsewhere. With ``control=sac`` it has no effect."""
    control_noise: str = "white"
    """The global residual's exploration noise: ``white`` (SAC's, the first version), ``pink``
    (slowly drifting, on every output: its ``noise``) or ``pink_control_only`` (pink on the
    control-only parameters of the parameter control, Driving's ``pass_offset``, white on the
    others: its ``noise_on``), ``held`` (each draw held for 10 steps, on every output) or
    ``held_control_only`` (held on the control-only parameters, white on the others), or
    ``bandit`` (white or held, chosen every episode by Thompson sampling on the success of the
    training episodes with each: :class:`~surmount.learning.agents.sb3.BanditNoise`), or
    ``bandit_impasse`` (the same, counting only the episodes that start at the impasse's place:
    its ``bandit_counts = "impasse"``). With ``control=sac`` it has no effect."""
    control_tune: tuple[str, ...] = ()
    """With the parameter control: the names of the parameters it sets (its ``tune``); empty:
    every numeric one, Driving's ``pass_offset`` included. The first version set Driving's five
    speeds and gains alone (``[cruise_mps, approach_mps, approach_m, turn_mps, speed_gain]``).
    With ``control=sac`` or the action control it has no effect."""

    control_rollback: float = 0.0
    """The global control's ``rollback`` (:attr:`~surmount.learning.agents.sb3.SACConfig.rollback`):
    after an evaluation that falls this far below the control's best, its next slice starts
    again from the learner of that best evaluation. 0: never (the default)."""

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.locality not in LOCALITIES:
            raise UnknownNameError("locality", self.locality, LOCALITIES)
        if self.escalate_after < 1:
            raise ValidationError(f"escalate_after must be >= 1 skill steps, got {self.escalate_after}")
        if self.escalate_on not in ESCALATE_ON:
            raise UnknownNameError("escalate_on", self.escalate_on, ESCALATE_ON)
        if self.control not in CONTROLS:
            raise UnknownNameError("control", self.control, CONTROLS)
        if self.control_operators not in CONTROL_OPERATORS:
            raise UnknownNameError("control_operators", self.control_operators, CONTROL_OPERATORS)
        if self.control_initiation not in CONTROL_INITIATIONS:
            raise UnknownNameError("control_initiation", self.control_initiation, CONTROL_INITIATIONS)
        from surmount.envs.operator_mdp import MIX_DRAWS

        if self.control_mix not in MIX_DRAWS:
            raise UnknownNameError("control_mix", self.control_mix, MIX_DRAWS)
        if self.control_correction not in CONTROL_CORRECTIONS:
            raise UnknownNameError("control_correction", self.control_correction, CONTROL_CORRECTIONS)
        if not 0.0 < self.control_gamma <= 1.0:
            raise ValidationError(f"control_gamma must be in (0, 1], got {self.control_gamma}")
        if self.control_noise not in CONTROL_NOISES:
            raise UnknownNameError("control_noise", self.control_noise, CONTROL_NOISES)
        if not 0.0 <= self.control_rollback <= 1.0:
            raise ValidationError(
                f"control_rollback must be a fall in success rate in [0, 1] (0: never), got {self.control_rollback}"
            )
        if self.control_stack < 1:
            raise ValidationError(f"control_stack must be >= 1, got {self.control_stack}")
        if self.control_progress < 0 or not 0.0 <= self.control_smoothing < 1.0:
            raise ValidationError(
                f"control_progress must be >= 0 and control_smoothing in [0, 1), got "
                f"{self.control_progress} and {self.control_smoothing}"
            )


def given_locality(label: str | None, family: Any, setting: str = "label") -> str:
    """The class the novelty's label gives (§7.4): local iff one novelty, labelled local. With
    ``setting="parts"``, several novelties with a local one among them give ``escalate`` (on a
    family with skill options)."""
    from surmount.novelties import parse_novelty_spec

    if not label:
        raise ValidationError(
            f"locality={setting} needs the novelty's label; this run has none (set locality=local, global or escalate)"
        )
    classes = parse_novelty_spec(label, family.name)
    composite_with_local = len(classes) > 1 and any(c.local for c in classes)
    if setting == "parts" and composite_with_local and family.skill_options is not None:
        return "escalate"
    return "local" if len(classes) == 1 and classes[0].local else "global"


def _correction(setting: str, family: Any) -> str:
    """The global residual's ``correction`` for the hierarchy's ``control_correction``."""
    if setting != "auto":
        return setting
    from surmount.learning.agents.residual import retunable

    return "parameters" if retunable(family) else "action"


def _locality(config: HierarchyConfig, label: str | None, family: Any) -> str:
    """``local``, ``global`` or ``escalate`` (a skill first, then a control)."""
    if config.locality in ("label", "parts"):
        return given_locality(label, family, config.locality)
    return config.locality


@register_agent(
    "hierarchy", "nested hierarchy: a new skill for a local novelty, a new control for a global one (§IV-A)"
)
class HierarchyAgent(AdaptationAgent):
    """See the module docstring; everything but the choice is the chosen learner's.

    With ``locality=escalate`` (or ``parts`` on a composite label with a local part) the skill
    learns first; once the harness tells of an evaluation below its threshold after
    ``escalate_after`` skill steps, the next slice drops the skill and trains a control (the
    global branch) for the rest of the run. :attr:`steps` counts both: the skill's steps, then the
    control's. The switch waits for the next :meth:`learn`, so that a run whose last evaluation
    missed keeps, as its executor, the skill that evaluation measured."""

    name = "hierarchy"
    Config = HierarchyConfig
    config: HierarchyConfig

    def __init__(self, config: HierarchyConfig, context: AdaptContext):
        super().__init__(config, context)
        self.locality = _locality(config, context.novelty_label, context.family)
        self.skill_steps: int | None = None
        """The skill's steps when the run escalated to a control (None: it did not)."""
        self._escalate = False
        """An evaluation asked to escalate; the next slice does."""
        self._source: Any = None
        self.failures_where: list[float | None] = []
        """Per evaluation of the skill: the share of its failed episodes that failed where it applies."""
        self.inner: AdaptationAgent = self._control() if self.locality == "global" else self._skill()

    def _skill(self) -> AdaptationAgent:
        c = self.config
        return SkillAgent(
            SkillConfig(**{f.name: getattr(c, f.name) for f in fields(SkillConfig)}), self.context
        )

    def _control(self) -> AdaptationAgent:
        c, context = self.config, self.context
        if c.control_initiation == "everywhere":
            context = replace(context, initiation=None)
        if c.control == "sac":
            from surmount.learning.agents.sb3 import SACAgent, SACConfig

            sac = SACConfig(
                learning_starts=1000, buffer_size=200_000, net_arch=(256, 256), rollback=c.control_rollback
            )
            return SACAgent(sac, context)
        from surmount.learning.agents.residual import ResidualAgent, ResidualConfig

        residual = ResidualConfig(
            operators=c.control_operators,
            end_on_give_up=c.control_give_up,
            mix=c.control_mix,
            progress_reward=c.control_progress,
            obs_smoothing=c.control_smoothing,
            observe_base=c.control_observe_base,
            obs_stack=c.control_stack,
            initial_log_std=c.control_log_std,
            correction=_correction(c.control_correction, context.family),
            gamma=c.control_gamma,
            tune=tuple(c.control_tune),
            noise=c.control_noise.removesuffix("_control_only").removesuffix("_impasse"),
            noise_on="control_only" if c.control_noise.endswith("_control_only") else "all",
            bandit_counts="impasse" if c.control_noise == "bandit_impasse" else "all",
            rollback=c.control_rollback,
        )
        return ResidualAgent(residual, context)

    @classmethod
    def check(cls, config: Any, family: Any, novelty: str) -> None:
        locality = _locality(config, novelty, family)
        if locality in ("local", "escalate"):
            SkillAgent.check(config, family, novelty)
        if locality == "local":
            return
        if config.control == "residual" and config.control_correction != "action":
            from surmount.learning.agents.residual import check_tune, require_retune

            if config.control_correction == "parameters":
                require_retune(family)
            if _correction(config.control_correction, family) == "parameters":
                check_tune(family, tuple(config.control_tune))
        if config.control_noise.endswith("_control_only") and (
            config.control != "residual" or _correction(config.control_correction, family) != "parameters"
        ):
            raise ValidationError(
                f"control_noise={config.control_noise} takes the parameter control (control=residual, "
                f"control_correction=parameters or auto on a family that retunes); family {family.name} "
                "with these settings has none"
            )

    def setup(self) -> None:
        self.inner.setup()

    def evaluated(self, success_rate: float, met: bool, failures_where: float | None = None) -> None:
        self.inner.evaluated(success_rate, met, failures_where)  # the control's rollback
        if self.locality != "escalate" or self.skill_steps is not None or self.inner.steps == 0:
            return
        self.failures_where.append(failures_where)
        if met:
            return
        c = self.config
        elsewhere = c.escalate_on == "where" and failures_where is not None and failures_where < 0.5
        if elsewhere or self.inner.steps >= c.escalate_after:
            self._escalate = True

    def _to_control(self) -> None:
        """Drop the skill; a control (set up, and warm-started from the run's prior executor
        where that is a control) learns from here."""
        self.skill_steps, self._escalate = self.inner.steps, False
        self.inner.close()
        self.inner = self._control()
        self.inner.setup()
        if self._source is not None and self._source.kind != "skill":
            self.inner.warm_start(self._source)

    def learn(self, steps: int, callback: StepCallback | None = None) -> None:
        if self._escalate:
            self._to_control()
        if self.skill_steps is None or callback is None:
            self.inner.learn(steps, callback)
            return
        before, outer = self.skill_steps, callback
        self.inner.learn(steps, lambda n, metrics: outer(before + n, metrics))

    @property
    def steps(self) -> int:
        return self.inner.steps + (self.skill_steps or 0)

    def executor(self, name: str):
        return self.inner.executor(name)

    def warm_start(self, executor) -> None:
        self._source = executor
        self.inner.warm_start(executor)

    def describe_run(self) -> dict[str, Any]:
        """The class the run ended with (``locality``: ``local``, the skill, or ``global``, a
        control), and with ``escalate`` the skill steps it escalated after."""
        locality = self.locality
        if locality == "escalate":
            locality = "local" if self.skill_steps is None else "global"
        out: dict[str, Any] = {"locality": locality, "learner": self.inner.name}
        if self.locality == "escalate":
            out["escalated_after"] = self.skill_steps
            out["skill_failures_where"] = self.failures_where
        correction = getattr(self.inner.config, "correction", None)
        if correction is not None:  # the global residual: what its policy outputs
            out["correction"] = correction
        inner = getattr(self.inner, "describe_run", None)
        return {**out, **(inner() if inner is not None else {})}

    def save(self, path: Path) -> None:
        self.inner.save(path)
        state = {"skill_steps": self.skill_steps, "escalate": self._escalate}  # + describe_run's
        atomic_write_json(path / "hierarchy.json", {**self.describe_run(), **state})

    def load(self, path: Path) -> None:
        state = json.loads((path / "hierarchy.json").read_text())
        if state.get("skill_steps") is not None and self.skill_steps is None:
            self._to_control()  # the checkpoint is the control's
            self.skill_steps = int(state["skill_steps"])
        self._escalate = bool(state.get("escalate", False))
        self.failures_where = list(state.get("skill_failures_where") or [])
        self.inner.load(path)

    def save_executor(self, path: Path) -> None:
        """The chosen learner's executor (its sidecar names that learner, which reads it back)."""
        self.inner.save_executor(path)
        atomic_write_json(path / "agent.json", {"agent": self.name, **self.describe_run()})

    def close(self) -> None:
        self.inner.close()
