"""Stable-Baselines3 adaptation agents, each a composition: algorithm + replay buffer + env recipe.

Every agent trains SB3 SAC on the failed operator's MDP (:mod:`surmount.envs.operator_mdp`: an
environment that starts where the operator starts) with the paper's hyper-parameters
(prior-work-notes §10) as the faithful default. What differs is a :class:`Recipe`: what the policy
sees (an :class:`ObservationSpec`), what counts as success, whether the buffer is HER, and the
wrappers stacked on the environment (reward terms, HyGOAL's goal set). The registered agents:

- ``sac``: the family's own success test and the sparse reward of §6.1 (+1000 / -1);
- ``sac_augmented``: the same, with the detector vector appended to the observation;
- ``rapid``: RAPid-Learn style: the reward is the operator's expected effects β, I the failure state;
- ``her`` (HER with raw-state goals) and ``hygoal`` (HER with symbolic goals) in :mod:`.hygoal`.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3 import SAC, HerReplayBuffer
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.sac.policies import MultiInputPolicy, SACPolicy

from surmount.config import from_dict
from surmount.envs.operator_mdp import ActionMap, ObservationBuilder, ObservationSpec, OperatorEnv, make_env
from surmount.errors import UnknownNameError, ValidationError
from surmount.executors import Executor
from surmount.executors.store import initiation_from_literals, load_policy_executor, save_policy_executor
from surmount.learning.agents.base import AdaptationAgent, AdaptContext, StepCallback, register_agent
from surmount.learning.her_buffer import GoalTerminalHerReplayBuffer
from surmount.learning.nets import LayerNormReLU
from surmount.learning.persistence import (
    load_buffer,
    load_model,
    load_rng,
    new_episode,
    save_buffer,
    save_rng,
)

DEVICES = ("cpu", "cuda")

TRUNCATION_WARNING = "The last trajectory in the replay buffer will be truncated"
"""SB3's warning when a HER episode is ended mid-way: no news here (see :func:`_quiet_truncation`)."""


def _quiet_truncation() -> None:
    """Filter SB3's truncation warning (that message, of its HER buffer's module).

    Every training slice ends its HER episode on purpose (:meth:`SB3Agent._end_episode`), so the
    warning and its advice for a reloaded buffer are no news; it was shown once a process, twice
    in a resumed run. The filter is added where it is missing (a ``catch_warnings`` block around
    an import would drop one added at import), and only then: each change of the filters makes
    Python show again every warning it had shown once, which a ``catch_warnings`` around each
    call would do every slice.
    """
    for action, message, *_ in warnings.filters:
        if action == "ignore" and message is not None and message.pattern == TRUNCATION_WARNING:
            return
    warnings.filterwarnings(
        "ignore", TRUNCATION_WARNING, UserWarning, "stable_baselines3.her.her_replay_buffer"
    )


@dataclass(frozen=True)
class SACConfig:
    """SB3 SAC hyper-parameters; defaults are the paper's (§10).

    The update-to-data ratio is ``gradient_steps / train_freq`` (one update per step by default).
    Exploration is SAC's own: the squashed Gaussian's sample, drawn anew every step.
    """

    learning_rate: float = 3e-4
    buffer_size: int = 1_000_000
    learning_starts: int = 10_000
    batch_size: int = 256
    tau: float = 0.005
    gamma: float = 0.99
    train_freq: int = 1
    gradient_steps: int = 1
    net_arch: tuple[int, ...] = (512, 512, 256)
    layer_norm: bool = False
    """Layer normalisation (no learned scale) before every hidden activation of the actor and the
    critics: the "SAC with LayerNorm critics" of RLPD, which keeps Q bounded at update-to-data
    ratios above one (``gradient_steps > train_freq``)."""
    ent_coef: str = "auto"
    max_episode_steps: int = 500
    """Episode cap of the operator MDP (the executor step cap of §5.2)."""
    free_actions: bool = False
    """The policy acts on the components the operator does not hold only (Pick&Place's move:
    3-D, no gripper); False: the original's 4-D action with the gripper overwritten (§2.1)."""
    reward_success: float | None = None
    """The sparse reward on success (None: the family's, §6.1's +1000 for Pick&Place)."""
    reward_step: float | None = None
    """The sparse reward of every other step (None: the family's, -1)."""
    device: str = "cpu"
    """Where the networks train: ``cpu`` or ``cuda`` (a GPU, where one is lent: issue 9, item 4).
    A saved executor is read back on the CPU either way."""
    start: str = "first"
    """Where a training episode starts: ``first``, the plan's first step with the failed
    operator's name; ``failure``, the first such step where I of the impasse holds (the failure's
    place: on Driving the road with the obstacle; the original's "reset at the failure")."""

    def __post_init__(self) -> None:
        check_start(self.start)
        if self.device not in DEVICES:
            raise UnknownNameError("device", self.device, DEVICES)
        if self.learning_starts < 0 or self.buffer_size <= 0 or self.batch_size <= 0:
            raise ValidationError("learning_starts >= 0, buffer_size > 0 and batch_size > 0 are required")
        if not self.net_arch or any(n <= 0 for n in self.net_arch):
            raise ValidationError(f"net_arch must be positive layer sizes, got {self.net_arch}")
        if not 0.0 < self.gamma <= 1.0:
            raise ValidationError(f"gamma must be in (0, 1], got {self.gamma}")


STARTS = ("first", "failure")


def check_start(start: str) -> None:
    if start not in STARTS:
        raise UnknownNameError("start", start, STARTS)


def start_where(start: str, context: AdaptContext):
    """The ``where`` of the operator MDP for a config's ``start``."""
    return context.initiation if start == "failure" else None


Wrap = Callable[[Any, "SB3Agent"], Any]
"""Stacks a wrapper on the training env: ``wrap(env, agent) -> env``."""


@dataclass(frozen=True)
class Recipe:
    """What an SB3 agent is made of, besides SAC itself."""

    observation: ObservationSpec = ObservationSpec()
    success: str = "beta"
    """``beta`` (the operator's expected effects) or ``env`` (the family's own test)."""
    her: bool = False
    """HerReplayBuffer (future strategy) instead of the plain buffer."""
    wrappers: tuple[Wrap, ...] = field(default=())


class SB3Policy:
    """π of a learned executor: an SB3 model acting on the training observation of the world."""

    def __init__(self, model, observe: ObservationBuilder, actions: ActionMap | None = None):
        self.model, self.observe, self.actions = model, observe, actions or ActionMap()
        self._operator = None
        self._desired: np.ndarray | None = None

    def reset(self, world, operator) -> None:
        self._operator = operator
        if self.observe.obs_spec.goals != "none":  # β, the operator's expected effects, as the goal
            self._desired = self.observe.default_goal(world, operator)

    def act(self, world):
        obs = self.observe(world, self._operator, self._desired)
        action, _ = self.model.predict(obs, deterministic=True)
        return self.actions.to_world(np.asarray(action, dtype=np.float64).copy())


class SB3Agent(AdaptationAgent):
    """SB3 SAC on the operator MDP, made by its :attr:`recipe`; plumbing for learning in slices,
    checkpoints and executors."""

    Config = SACConfig
    recipe = Recipe()

    @classmethod
    def check(cls, config: Any, family: Any, novelty: str) -> None:
        if getattr(config, "device", "cpu") == "cuda" and not torch.cuda.is_available():
            raise ValidationError(
                "device=cuda: this machine has no CUDA GPU that torch can use; use device=cpu"
            )

    def __init__(self, config: SACConfig, context: AdaptContext):
        super().__init__(config, context)
        self.model: Any = None
        self.env: Any = None
        self.core: OperatorEnv | None = None
        self.wrappers: list[Any] = []

    # ------------------------------------------------------------------ setup

    def observation_spec(self) -> ObservationSpec:
        return self.recipe.observation

    def make_env(self):
        """The operator MDP with the sparse reward (:meth:`base_env`), then the recipe's wrappers."""
        env = self.base_env()
        for wrap in self.recipe.wrappers:
            env = wrap(env, self)
            self.wrappers.append(env)
        return env

    def base_env(self):
        """The environment the recipe's wrappers go on: the failed operator's MDP."""
        return self.operator_env(self.context.operator.name, self.context.make_world())

    def operator_env(self, operator: str, world: Any, where: bool = True):
        """The MDP of ``operator`` on ``world`` with the sparse reward (no wrappers); ``where``:
        its episodes start as the config's ``start`` says, else at the operator's first step."""
        ctx, c = self.context, self.config
        spec = self.observation_spec()
        return make_env(
            ctx.family.name,
            operator,
            world=world,
            goals=spec.goals,
            goal_mode=spec.goal_mode,
            augment_detector=spec.augment_detector,
            reward_success=c.reward_success,
            reward_step=c.reward_step,
            success=self.recipe.success,
            max_episode_steps=c.max_episode_steps,
            free_actions=c.free_actions,
            where=start_where(c.start, ctx) if where else None,
        )

    def model_kwargs(self) -> dict[str, Any]:
        c = self.config
        kw: dict[str, Any] = dict(
            learning_rate=c.learning_rate,
            buffer_size=c.buffer_size,
            learning_starts=c.learning_starts,
            batch_size=c.batch_size,
            gamma=c.gamma,
            train_freq=c.train_freq,
            gradient_steps=c.gradient_steps,
            ent_coef=c.ent_coef,
            tau=c.tau,
            policy_kwargs={"net_arch": list(c.net_arch)},
        )
        if c.layer_norm:
            kw["policy_kwargs"]["activation_fn"] = LayerNormReLU
        if self.recipe.her:
            goal_terminal = c.her_dones == "goal"  # type: ignore[attr-defined]
            kw["replay_buffer_class"] = GoalTerminalHerReplayBuffer if goal_terminal else HerReplayBuffer
            kw["replay_buffer_kwargs"] = {
                "n_sampled_goal": c.n_sampled_goal,  # type: ignore[attr-defined]
                "goal_selection_strategy": c.goal_selection_strategy,  # type: ignore[attr-defined]
            }
        return kw

    @property
    def _policy_name(self) -> str:
        return "MlpPolicy" if self.observation_spec().goals == "none" else "MultiInputPolicy"

    def setup(self) -> None:
        torch.set_num_threads(1)
        top = self.make_env()
        self.core = top.unwrapped
        self.env = Monitor(top)
        self.model = SAC(
            self._policy_name,
            self.env,
            seed=self.context.seed,
            device=self.config.device,
            verbose=0,
            tensorboard_log=str(self.context.out / "tensorboard"),
            **self.model_kwargs(),
        )
        self.core.reset(seed=self.context.seed)

    def warm_start(self, executor) -> None:
        """Copy the weights of a prior executor's policy when the architectures match."""
        source = getattr(executor.policy, "model", None)
        if getattr(source, "state_dict", None) is None:
            return
        mine = self.model.policy.state_dict()
        theirs = source.state_dict()  # type: ignore[union-attr]
        if set(mine) != set(theirs) or any(mine[k].shape != theirs[k].shape for k in mine):
            raise ValidationError(
                f"cannot warm start from {executor.name!r}: its policy has another architecture"
            )
        self.model.policy.load_state_dict(theirs)
        # The target critic starts from the transferred critic, as after a fresh initialisation.
        self.model.critic_target.load_state_dict(self.model.critic.state_dict())

    # ------------------------------------------------------------------ learning

    @property
    def steps(self) -> int:
        return int(self.model.num_timesteps) if self.model is not None else 0

    def learn(self, steps: int, callback: StepCallback | None = None) -> None:
        # Every slice starts a fresh episode, in an uninterrupted run as in a resumed one, so that
        # a resumed run continues exactly (the environment's state is not checkpointed).
        self._end_episode()
        self.model.learn(
            total_timesteps=steps,
            callback=[step_callback(callback), *self.callbacks()],
            reset_num_timesteps=False,
            tb_log_name="sac",
            progress_bar=False,
        )

    def callbacks(self) -> list[Any]:
        """SB3 callbacks of the agent's own (e.g. the ICM's training), run at every step."""
        return []

    def _end_episode(self) -> None:
        new_episode(self.model)
        buf = self.model.replay_buffer
        unfinished = (
            hasattr(buf, "_current_ep_start") and buf.pos > 0 and np.any(buf._current_ep_start != buf.pos)
        )
        if unfinished:  # HER: close the cut episode so that its goals are not relabelled across the cut
            _quiet_truncation()
            buf.truncate_last_trajectory()

    # ------------------------------------------------------------------ executor

    def executor(self, name: str):
        ctx = self.context
        return self._executor(
            name,
            self.model,
            ctx.operator,
            ctx.initiation,
            ctx.novelty_label,
            self.config,
            self.steps,
            ctx.family,
        )

    @classmethod
    def _executor(cls, name, model, operator, initiation, novelty, config, steps, family):
        spec = cls.recipe.observation if cls.recipe is not None else ObservationSpec()
        spec = cls._spec_for(spec, config)
        observe = ObservationBuilder(family, spec)
        return Executor(
            name,
            operator.name,
            SB3Policy(model, observe, ActionMap.of(family.held_actions(operator.name), config.free_actions)),
            max_steps=config.max_episode_steps,
            initiation=initiation,
            novelty_pattern=frozenset((novelty or "").split("+")) - {""},
            meta={"agent": cls.name, "steps": steps},
        )

    @classmethod
    def _spec_for(cls, spec: ObservationSpec, config: Any) -> ObservationSpec:
        """The observation spec as configured (HyGOAL's goal mode comes from its config)."""
        return spec

    def save_executor(self, path: Path) -> None:
        """The final executor: the policy in SB3's own format and a JSON sidecar."""
        save_policy_executor(path, self.model.policy, self.describe_executor())

    @classmethod
    def load_executor(cls, path: Path, task, family, name: str | None = None):
        """Rebuild a saved executor (``executor/`` of a finished run) for ``task``'s world."""

        def policy_class(meta: dict[str, Any]) -> Any:
            goals = cls._spec_for(cls.recipe.observation, from_dict(cls.Config, meta["config"])).goals
            return SACPolicy if goals == "none" else MultiInputPolicy

        meta, policy = load_policy_executor(path, policy_class)
        op = task.ground_operator(*meta["operator"].strip("()").split())
        return cls._executor(
            name or f"{op.name}/{cls.name}/{meta['novelty']}",
            policy,
            op,
            initiation_from_literals(meta.get("initiation"), task),
            meta["novelty"],
            from_dict(cls.Config, meta["config"]),
            meta["steps"],
            family,
        )

    # ------------------------------------------------------------------ checkpoints

    def save(self, path: Path) -> None:
        path.mkdir(parents=True, exist_ok=True)
        self.model.save(path / "model.zip")
        save_buffer(self.model.replay_buffer, path / "replay_buffer.npz")
        save_rng(path / "rng.npz", {"action_space": self.model.action_space, "env": self.core})

    def load(self, path: Path) -> None:
        self.model = load_model(
            SAC, path / "model.zip", self.env, device=self.config.device, **self._load_kwargs()
        )
        load_buffer(self.model.replay_buffer, path / "replay_buffer.npz")
        load_rng(path / "rng.npz", {"action_space": self.model.action_space, "env": self.core})

    def _load_kwargs(self) -> dict[str, Any]:
        return {"tensorboard_log": str(self.context.out / "tensorboard")}

    def close(self) -> None:
        if self.env is not None:
            self.env.close()


def step_callback(outer: StepCallback | None) -> Any:
    """The SB3 callback that tells ``outer`` every step (``episode/success`` when one ended) and
    stops the learner when it returns False."""

    class _Step(BaseCallback):
        def _on_step(self) -> bool:
            infos = self.locals.get("infos") or [{}]
            dones = self.locals.get("dones")
            metrics = {}
            if dones is not None and bool(dones[0]):
                metrics["episode/success"] = float(infos[0].get("is_success", False))
            return True if outer is None else outer(int(self.model.num_timesteps), metrics)

    return _Step()


def sb3_agent(name: str, description: str, recipe: Recipe, config: type = SACConfig, base: type = SB3Agent):
    """Register an SB3 agent made of ``recipe`` (and its ``config`` dataclass): one line per agent."""
    cls = type(
        f"{name.title().replace('_', '')}Agent",
        (base,),
        {"recipe": recipe, "Config": config, "__doc__": description, "__module__": __name__},
    )
    return register_agent(name, description)(cls)


SACAgent = sb3_agent(
    "sac",
    "flat SB3 SAC on the failed operator's MDP with the environment's sparse reward (§6.1)",
    Recipe(success="env"),
)
SACAugmentedAgent = sb3_agent(
    "sac_augmented",
    "SAC whose observation is extended with the detector vector",
    Recipe(ObservationSpec(augment_detector=True), success="env"),
)
RapidAgent = sb3_agent(
    "rapid",
    "RAPid-Learn style: reward from the operator's expected effects, I from the failure state, no HER",
    Recipe(success="beta"),
)
