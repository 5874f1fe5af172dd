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

import functools
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from surmount.envs.operator_mdp import ActionMap, ObservationBuilder, ObservationSpec, OperatorEnv
from surmount.errors import ValidationError
from surmount.experiments.checkpoint import load_buffer, load_rng, save_buffer, save_rng
from surmount.learning.agents.base import AdaptationAgent, AdaptContext, StepCallback, register_agent

ALGORITHMS = ("sac", "crossq")
NOISES = ("white", "pink", "held", "bandit")
BANDIT_COUNTS = ("all", "impasse")
DEVICES = ("cpu", "cuda")


@dataclass(frozen=True)
class SACConfig:
    """SB3 SAC hyper-parameters; defaults are the paper's (§10).

    The update-to-data ratio is ``gradient_steps / train_freq`` (one update per step by default).
    """

    algorithm: str = "sac"
    """``sac`` (SB3's SAC, the paper's) or ``crossq`` (sb3-contrib's CrossQ: no target networks,
    batch renormalisation; flat observations only: sb3-contrib 2.9.2 has no Dict-observation
    CrossQ policy, so goal-conditioned agents keep SAC)."""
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
    noise: str = "white"
    """The exploration noise of the actions the agent acts with in training: ``white`` (SAC's
    own: the squashed Gaussian's sample, independent every step) or ``pink`` (the same Gaussian
    with its standard normal draws replaced by pink noise, a 1/f spectrum over
    ``max_episode_steps``, drawn anew every episode: ``pink-noise-rl``'s process, as in
    Eberhard et al., ICLR 2023). Pink noise drifts slowly, so an output held away from the mean
    for many steps (Driving's ``pass_offset`` around a parked car) is explored. Only the
    rollouts change: the updates, the entropy term and the deployed (deterministic) policy are
    SAC's. ``held``: each standard normal draw is held for ``noise_hold`` steps (piecewise
    constant, white from one hold to the next; a new hold at every episode's start): the
    temporally extended exploration of an action repeat, on a time scale of its own, where pink
    noise's drift spans the whole episode. ``bandit``: every training episode explores with white
    or held noise, chosen by Thompson sampling on the success of the earlier training episodes
    with each (:class:`BanditNoise`): the agent keeps the noise whose episodes reach the
    operator's effects, without being told which repair the novelty needs. SAC only (CrossQ's
    actor has no such hook here)."""
    noise_hold: int = 10
    """With ``noise = "held"`` or ``"bandit"``: the steps each draw is held (10: a skill's option,
    one second of Driving's control)."""
    bandit_counts: str = "all"
    """With ``noise = "bandit"``: the training episodes whose success it counts: ``all`` (the
    first version) or ``impasse``, those that start where I of the impasse holds (the failure's
    place and heading, ``family.initiation`` of the failure state; on Driving the parked car's
    road and heading), also where the learned executor's own I is everywhere. Under
    Obstacle+Mist about one episode in eight drives that road, and on the others white noise
    fails less often than held, so ``all`` prefers white noise where the one road that matters
    needs held. The others still explore with the noise drawn for them; they are not counted.
    Measured (BENCHMARKS.md, "Choosing white or held noise"): few episodes start there and
    almost none succeed before the pass is learnt, so the choice stays a coin."""
    rollback: float = 0.0
    """How far an evaluation's success may fall below the best evaluation's before the next
    slice restores the learner that the best evaluation (of equal ones, the latest) measured:
    its actor, critics, entropy coefficient and optimisers; the replay buffer, the step count
    and the generators go on. Training then starts again from the best policy with the data
    gathered since. 0: never (the
    default, SAC's). An off-policy learner's success can swing by half between two evaluations
    (Driving's control: 0.60, 0.00, 0.15, 1.00); a fall of ``rollback`` or more is taken as a
    lost policy rather than the noise of the evaluation."""
    start: str = "first"
    """Where a training episode starts: ``first``, the plan's first step with the failed
    operator's name; ``failure``, the first such step where I of the impasse holds (the failure's
    place: on Driving the road with the obstacle; the original's "reset at the failure")."""

    def __post_init__(self) -> None:
        check_start(self.start)
        if self.algorithm not in ALGORITHMS:
            from surmount.errors import UnknownNameError

            raise UnknownNameError("algorithm", self.algorithm, ALGORITHMS)
        if self.noise not in NOISES:
            from surmount.errors import UnknownNameError

            raise UnknownNameError("noise", self.noise, NOISES)
        if self.noise != "white" and self.algorithm != "sac":
            raise ValidationError(f"noise={self.noise} takes algorithm=sac, got {self.algorithm}")
        if self.bandit_counts not in BANDIT_COUNTS:
            from surmount.errors import UnknownNameError

            raise UnknownNameError("bandit_counts", self.bandit_counts, BANDIT_COUNTS)
        if self.noise_hold < 1:
            raise ValidationError(f"noise_hold must be a whole number of steps >= 1, got {self.noise_hold}")
        if self.device not in DEVICES:
            from surmount.errors import UnknownNameError

            raise UnknownNameError("device", self.device, DEVICES)
        if self.learning_starts < 0 or self.buffer_size <= 0 or self.batch_size <= 0:
            raise ValidationError("learning_starts >= 0, buffer_size > 0 and batch_size > 0 are required")
        if not self.net_arch or any(n <= 0 for n in self.net_arch):
            raise ValidationError(f"net_arch must be positive layer sizes, got {self.net_arch}")
        if not 0.0 < self.gamma <= 1.0:
            raise ValidationError(f"gamma must be in (0, 1], got {self.gamma}")
        if not 0.0 <= self.rollback <= 1.0:
            raise ValidationError(
                f"rollback must be a fall in success rate in [0, 1] (0: never), got {self.rollback}"
            )


STARTS = ("first", "failure")


def check_start(start: str) -> None:
    if start not in STARTS:
        from surmount.errors import UnknownNameError

        raise UnknownNameError("start", start, STARTS)


def start_where(start: str, context: AdaptContext):
    """The ``where`` of the operator MDP for a config's ``start``."""
    return context.initiation if start == "failure" else None


Wrap = Callable[[Any, "SB3Agent"], Any]
"""Stacks a wrapper on the training env: ``wrap(env, agent) -> env``."""


class HeldNoise:
    """``noise = "held"``: standard normal draws of ``dim`` components, each held for ``hold``
    steps; ``reset`` (an episode's start) begins a new hold. The interface of pink-noise-rl's
    ``ColoredNoiseProcess`` that the sampler uses: ``rng``, ``reset()``, ``sample()``."""

    def __init__(self, dim: int, hold: int, rng: np.random.Generator):
        self.dim, self.hold, self.rng = dim, hold, rng
        self.reset()

    def reset(self) -> None:
        self.left = 0

    def sample(self) -> np.ndarray:
        if self.left == 0:
            self.draw, self.left = self.rng.standard_normal(self.dim), self.hold
        self.left -= 1
        return self.draw


class BanditNoise:
    """``noise = "bandit"``: each episode explores with one of :attr:`ARMS`, white (a fresh
    standard normal draw every step, SAC's own noise) or held (:class:`HeldNoise`), chosen at the
    episode's start by Thompson sampling: a draw from Beta(1 + successes, 1 + failures) of the
    earlier training episodes with each arm, the larger wins. Until either arm succeeds the choice
    is a fair coin; once one succeeds more often it is chosen more often. :meth:`record` counts an
    episode that ended (one cut by a slice's end is not counted), unless :attr:`counted` was set
    False after its :meth:`reset` (``bandit_counts = "impasse"``: one that did not start at the
    impasse's place)."""

    ARMS = ("white", "held")

    def __init__(self, dim: int, hold: int, rng: np.random.Generator):
        self.dim, self.rng = dim, rng
        self.held = HeldNoise(dim, hold, rng)
        self.episodes = [0] * len(self.ARMS)
        self.successes = [0] * len(self.ARMS)
        self.arm: int | None = None
        """The arm of the episode under way; None before the first or after it was recorded."""
        self.counted = True
        """Whether :meth:`record` counts the episode under way."""

    def reset(self) -> None:
        failures = np.subtract(self.episodes, self.successes)
        self.arm = int(np.argmax(self.rng.beta(1 + np.asarray(self.successes), 1 + failures)))
        self.counted = True
        self.held.reset()

    def sample(self) -> np.ndarray:
        if self.arm is not None and self.ARMS[self.arm] == "held":
            return self.held.sample()
        return self.rng.standard_normal(self.dim)

    def record(self, success: bool) -> None:
        if self.arm is None:  # an episode the noise did not act in (before learning_starts)
            return
        if self.counted:
            self.episodes[self.arm] += 1
            self.successes[self.arm] += int(success)
        self.arm = None

    def counts(self) -> dict[str, dict[str, int]]:
        """Training episodes and successes per arm (checkpointed; in the run's summary)."""
        return {
            arm: {"episodes": self.episodes[i], "successes": self.successes[i]}
            for i, arm in enumerate(self.ARMS)
        }

    def load_counts(self, counts: dict[str, dict[str, int]]) -> None:
        for i, arm in enumerate(self.ARMS):
            self.episodes[i], self.successes[i] = counts[arm]["episodes"], counts[arm]["successes"]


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
        if getattr(config, "device", "cpu") == "cuda":
            import torch

            if not torch.cuda.is_available():
                raise ValidationError(
                    "device=cuda: this machine has no CUDA GPU that torch can use; use device=cpu"
                )

    def __init__(self, config: SACConfig, context: AdaptContext):
        super().__init__(config, context)
        self.model: Any = None
        self.env: Any = None
        self.core: OperatorEnv | None = None
        self.wrappers: list[Any] = []
        self.noise: Any = None
        """``noise = "pink"``, ``"held"`` or ``"bandit"``: the noise process of the training actions."""
        self.best: Any = None
        """``rollback > 0``: the best evaluation so far, ``{"success_rate", "steps"}``, and its learner (``_best_state``)."""
        self._best_state: dict[str, Any] | None = None
        self._rollback = False
        """An evaluation fell by ``rollback`` below the best; the next slice restores it."""
        self.rollbacks: list[int] = []
        """The steps at which a slice restored the best evaluation's learner."""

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
        from surmount.envs.operator_mdp import make_env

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
            policy_kwargs={"net_arch": list(c.net_arch)},
        )
        if c.layer_norm:
            from surmount.learning.nets import LayerNormReLU

            kw["policy_kwargs"]["activation_fn"] = LayerNormReLU
        if c.algorithm == "sac":
            kw["tau"] = c.tau  # CrossQ has no target networks
        if self.recipe.her:
            from stable_baselines3 import HerReplayBuffer

            from surmount.learning.her_buffer import GoalTerminalHerReplayBuffer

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
        import torch
        from stable_baselines3.common.monitor import Monitor

        torch.set_num_threads(1)
        if self.config.algorithm == "crossq" and self._policy_name != "MlpPolicy":
            raise ValidationError(
                f"agent {self.name!r} has goal (Dict) observations, which sb3-contrib's CrossQ does not take; use algorithm=sac"
            )
        top = self.make_env()
        self.core = top.unwrapped
        self.env = Monitor(top)
        self.model = algorithm_class(self.config.algorithm)(
            self._policy_name,
            self.env,
            seed=self.context.seed,
            device=self.config.device,
            verbose=0,
            tensorboard_log=str(self.context.out / "tensorboard"),
            **self.model_kwargs(),
        )
        self.core.reset(seed=self.context.seed)
        self._colored_noise()

    def _colored_noise(self) -> None:
        """``noise = "pink"``, ``"held"`` or ``"bandit"``: the model samples its training actions with that
        noise (see :attr:`SACConfig.noise`); its generator is seeded by the run's seed and
        checkpointed."""
        if self.config.noise == "white":
            self.noise = None
            return
        import torch as th

        model, dim = self.model, int(np.prod(self.model.action_space.shape))
        rng = np.random.default_rng(self.context.seed)
        if self.config.noise == "held":
            self.noise = HeldNoise(dim, self.config.noise_hold, rng)
        elif self.config.noise == "bandit":
            self.noise = BanditNoise(dim, self.config.noise_hold, rng)
        else:
            from pink import ColoredNoiseProcess

            self.noise = ColoredNoiseProcess(beta=1.0, size=(dim, self.config.max_episode_steps), rng=rng)
        seen = {"episode": -1}
        noise, colored = self.noise, self.colored_components()
        place = None
        if self.config.noise == "bandit" and self.config.bandit_counts == "impasse":
            place = self.context.family.initiation(self.context.failure_state)

        def sample_action(learning_starts, action_noise=None, n_envs=1):
            if model.num_timesteps < learning_starts or n_envs != 1:
                return None  # SB3's own (uniform) start-up sampling
            if model._episode_num != seen["episode"]:  # a new episode: a new signal
                seen["episode"] = model._episode_num
                noise.reset()
                if place is not None:  # bandit_counts = "impasse": counted at the impasse's place
                    noise.counted = place.holds(self.core.world.detect())
            obs, _ = model.policy.obs_to_tensor(model._last_obs)
            with th.no_grad():
                mean, log_std, _ = model.actor.get_action_dist_params(obs)
                draw = noise.sample()
                if not colored.all():  # the other components explore with white noise
                    draw = np.where(colored, draw, rng.standard_normal(dim))
                eps = th.as_tensor(draw, dtype=mean.dtype).reshape(mean.shape)
                scaled = th.tanh(mean + log_std.exp() * eps).cpu().numpy()
            return model.policy.unscale_action(scaled), scaled

        def new_episode() -> None:
            seen["episode"] = -1  # every slice starts a fresh episode (see learn)

        model.add_action_hook(sample_action)
        self._noise_new_episode = new_episode

    def colored_components(self) -> np.ndarray:
        """With ``noise = "pink"``, ``"held"`` or ``"bandit"``: which components of the action explore with that
        noise (the others with white); all of them here."""
        return np.ones(int(np.prod(self.model.action_space.shape)), dtype=bool)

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
        if hasattr(self.model, "critic_target"):
            # The target critic starts from the transferred critic, as after a fresh initialisation.
            self.model.critic_target.load_state_dict(self.model.critic.state_dict())

    # ------------------------------------------------------------------ learning

    @property
    def steps(self) -> int:
        return int(self.model.num_timesteps) if self.model is not None else 0

    def evaluated(self, success_rate: float, met: bool, failures_where: float | None = None) -> None:
        """``rollback > 0``: keep the learner of the best evaluation (of equal ones the latest,
        which has learnt the most); after a fall of ``rollback`` below it, the next slice restores
        that learner (see :attr:`SACConfig.rollback`)."""
        if self.config.rollback <= 0.0 or self.steps == 0:  # steps 0: the pre-novelty agent's
            return
        if self.best is None or success_rate >= self.best["success_rate"]:  # a tie: the later learner
            self.best = {"success_rate": success_rate, "steps": self.steps}
            self._best_state, self._rollback = self._learner_state(), False
        elif self.best["success_rate"] - success_rate >= self.config.rollback - 1e-9:
            self._rollback = True

    def _optimizers(self) -> dict[str, Any]:
        m = self.model
        found = {
            "actor": getattr(getattr(m, "actor", None), "optimizer", None),
            "critic": getattr(getattr(m, "critic", None), "optimizer", None),
            "ent_coef": getattr(m, "ent_coef_optimizer", None),
        }
        return {k: v for k, v in found.items() if v is not None}

    def _learner_state(self) -> dict[str, Any]:
        """A copy of what training changes besides the data: the networks, the optimisers and
        SAC's learned entropy coefficient."""
        import copy

        state: dict[str, Any] = {"policy": self.model.policy.state_dict()}
        state.update({f"optimizer/{k}": o.state_dict() for k, o in self._optimizers().items()})
        if getattr(self.model, "log_ent_coef", None) is not None:
            state["log_ent_coef"] = self.model.log_ent_coef.detach()
        return copy.deepcopy(state)

    def _restore(self, state: dict[str, Any]) -> None:
        import torch

        self.model.policy.load_state_dict(state["policy"])
        for k, o in self._optimizers().items():
            o.load_state_dict(state[f"optimizer/{k}"])
        if "log_ent_coef" in state:
            with torch.no_grad():  # in place: the entropy optimiser holds this tensor
                self.model.log_ent_coef.copy_(state["log_ent_coef"])

    def learn(self, steps: int, callback: StepCallback | None = None) -> None:
        from stable_baselines3.common.callbacks import BaseCallback

        if self._rollback and self._best_state is not None:
            self._restore(self._best_state)
            self.rollbacks.append(self.steps)
            self._rollback = False
        outer, noise = callback, self.noise

        class _Step(BaseCallback):
            def _on_step(self) -> bool:
                infos = self.locals.get("infos") or [{}]
                dones = self.locals.get("dones")
                metrics = {}
                if dones is not None and bool(dones[0]):
                    metrics["episode/success"] = float(infos[0].get("is_success", False))
                    if isinstance(noise, BanditNoise):
                        noise.record(bool(metrics["episode/success"]))
                return True if outer is None else outer(int(self.model.num_timesteps), metrics)

        # Every slice starts a fresh episode, in an uninterrupted run as in a resumed one, so that
        # a resumed run continues exactly (the environment's state is not checkpointed).
        self._end_episode()
        if self.noise is not None:
            self._noise_new_episode()
        self.model.learn(
            total_timesteps=steps,
            callback=[_Step(), *self.callbacks()],
            reset_num_timesteps=False,
            tb_log_name="sac",
            progress_bar=False,
        )

    def callbacks(self) -> list[Any]:
        """SB3 callbacks of the agent's own (e.g. the ICM's training), run at every step."""
        return []

    def _end_episode(self) -> None:
        self.model._last_obs = None
        buf = self.model.replay_buffer
        unfinished = (
            hasattr(buf, "_current_ep_start") and buf.pos > 0 and np.any(buf._current_ep_start != buf.pos)
        )
        if unfinished:  # HER: close the cut episode so that its goals are not relabelled across the cut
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
        from surmount.executors import Executor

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
        from surmount.io import atomic_write_json

        path.mkdir(parents=True, exist_ok=True)
        self.model.policy.save(str(path / "policy.pth"))
        atomic_write_json(path / "executor.json", self.describe_executor())

    @classmethod
    def load_executor(cls, path: Path, task, family, name: str | None = None):
        """Rebuild a saved executor (``executor/`` of a finished run) for ``task``'s world."""
        import json

        from stable_baselines3.sac.policies import MultiInputPolicy, SACPolicy

        from surmount.config import from_dict
        from surmount.executors.store import initiation_from_literals

        meta = json.loads((Path(path) / "executor.json").read_text())
        op = task.ground_operator(*meta["operator"].strip("()").split())
        config = from_dict(cls.Config, meta["config"])
        initiation = initiation_from_literals(meta.get("initiation"), task)
        goals = cls._spec_for(cls.recipe.observation, config).goals
        policy_cls: Any = SACPolicy if goals == "none" else MultiInputPolicy
        if config.algorithm == "crossq":
            from sb3_contrib.crossq.policies import CrossQPolicy

            policy_cls = CrossQPolicy
        model = policy_cls.load(str(Path(path) / "policy.pth"), device="cpu")
        return cls._executor(
            name or f"{op.name}/{cls.name}/{meta['novelty']}",
            model,
            op,
            initiation,
            meta["novelty"],
            config,
            meta["steps"],
            family,
        )

    # ------------------------------------------------------------------ checkpoints

    def save(self, path: Path) -> None:
        path.mkdir(parents=True, exist_ok=True)
        self.model.save(path / "model.zip")  # without its action hooks (ActionHooks)
        save_buffer(self.model.replay_buffer, path / "replay_buffer.npz")
        save_rng(path / "rng.npz", {"action_space": self.model.action_space, "env": self.core})
        if self.noise is not None:
            from surmount.io import atomic_write_json

            atomic_write_json(path / "noise.json", self.noise.rng.bit_generator.state)
            if isinstance(self.noise, BanditNoise):
                atomic_write_json(path / "bandit.json", self.noise.counts())
        if self.config.rollback > 0.0:
            self._save_rollback(path)

    def load(self, path: Path) -> None:
        cls = algorithm_class(self.config.algorithm)
        self.model = cls.load(
            path / "model.zip", env=self.env, device=self.config.device, **self._load_kwargs()
        )
        # SB3's load re-seeds the environment for its next reset; an uninterrupted run has no such
        # pending seed, so drop it (the generator states are restored below).
        vec = self.model.get_env()
        vec._seeds = [None] * vec.num_envs
        load_buffer(self.model.replay_buffer, path / "replay_buffer.npz")
        load_rng(path / "rng.npz", {"action_space": self.model.action_space, "env": self.core})
        self._colored_noise()
        if self.noise is not None:
            import json

            self.noise.rng.bit_generator.state = json.loads((path / "noise.json").read_text())
            if isinstance(self.noise, BanditNoise):
                self.noise.load_counts(json.loads((path / "bandit.json").read_text()))
        if self.config.rollback > 0.0:
            self._load_rollback(path)

    def _save_rollback(self, path: Path) -> None:
        import torch

        from surmount.io import atomic_write_json

        if self._best_state is not None:
            torch.save(self._best_state, path / "best_learner.pt")
        state = {"best": self.best, "pending": self._rollback, "rollbacks": self.rollbacks}
        atomic_write_json(path / "rollback.json", state)

    def _load_rollback(self, path: Path) -> None:
        import json

        import torch

        state = json.loads((path / "rollback.json").read_text())
        self.best, self._rollback = state["best"], bool(state["pending"])
        self.rollbacks = [int(n) for n in state["rollbacks"]]
        best = path / "best_learner.pt"
        self._best_state = torch.load(best, weights_only=True) if best.exists() else None

    def describe_run(self) -> dict[str, Any]:
        """``noise = "bandit"``: the training episodes and successes of each noise;
        ``rollback > 0``: the best evaluation and the steps at which training went back to it."""
        out: dict[str, Any] = {}
        if isinstance(self.noise, BanditNoise):
            out["noise_arms"] = self.noise.counts()
        if self.config.rollback > 0.0:
            out["rollback"] = {"best": self.best, "rolled_back_at": self.rollbacks}
        return out

    def _load_kwargs(self) -> dict[str, Any]:
        return {"tensorboard_log": str(self.context.out / "tensorboard")}

    def close(self) -> None:
        if self.env is not None:
            self.env.close()


class ActionHooks:
    """Mixin for an SB3 off-policy algorithm: ``_sample_action`` asks :attr:`action_hooks` in
    turn (each ``hook(learning_starts, action_noise, n_envs)`` returns ``(action, scaled)`` or
    None to pass) before SB3's own sampling. The agents' exploration (coloured noise, a residual's
    base-first steps) plugs in here instead of replacing the method on the instance; the hooks
    are not saved with the model (they hold the environment)."""

    action_hooks: list

    def _sample_action(self, learning_starts, action_noise=None, n_envs=1):
        for hook in self.__dict__.get("action_hooks", ()):
            out = hook(learning_starts, action_noise, n_envs)
            if out is not None:
                return out
        return super()._sample_action(learning_starts, action_noise, n_envs)  # type: ignore[misc]

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "action_hooks"]  # type: ignore[misc]

    def add_action_hook(self, hook, first: bool = False) -> None:
        hooks = self.__dict__.setdefault("action_hooks", [])
        hooks.insert(0, hook) if first else hooks.append(hook)


@functools.cache
def algorithm_class(name: str) -> Any:
    """The SB3 algorithm class of ``SACConfig.algorithm``, with :class:`ActionHooks`."""
    base: Any
    if name == "crossq":
        from sb3_contrib import CrossQ as base
    else:
        from stable_baselines3 import SAC as base
    return type(base.__name__, (ActionHooks, base), {"__module__": __name__, "__doc__": base.__doc__})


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
