"""Stable-Baselines3 adaptation agents: the flat ``sac`` baseline and its relatives.

Every agent trains SB3 SAC on the failed operator's MDP (an environment that starts where the
operator starts: for *move*, the can grasped and lifted by the scripted pick) with the paper's
hyper-parameters (prior-work-notes §10) as the faithful default. They differ in what they see and
what rewards them:

- ``sac``: the environment's sparse reward of §6.1 (+1000 when ``at(can, ?to)``, else -1);
- ``sac_augmented``: the same, with the detector vector appended to the observation;
- ``rapid``: RAPid-Learn style: the reward is the operator's expected effects β, I the failure state;
- ``her`` (in :mod:`.goal_agents`): HER with raw-state goals; ``hygoal``: HER with symbolic goals.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from surmount.errors import ValidationError
from surmount.experiments.agents.base import AdaptationAgent, AdaptContext, StepCallback, register_agent
from surmount.experiments.checkpoint import load_buffer, load_rng, save_buffer, save_rng


@dataclass(frozen=True)
class SACConfig:
    """SB3 SAC hyper-parameters; defaults are the paper's (§10)."""

    learning_rate: float = 3e-4
    buffer_size: int = 1_000_000
    learning_starts: int = 10_000
    batch_size: int = 256
    tau: float = 0.005
    gamma: float = 0.99
    train_freq: int = 1
    gradient_steps: int = 1
    net_arch: tuple[int, ...] = (512, 512, 256)
    ent_coef: str = "auto"
    max_episode_steps: int = 500
    """Episode cap of the operator MDP (the executor step cap of §5.2)."""
    reward_success: float = 1000.0
    reward_step: float = -1.0

    def __post_init__(self) -> None:
        if self.learning_starts < 0 or self.buffer_size <= 0 or self.batch_size <= 0:
            raise ValidationError("learning_starts >= 0, buffer_size > 0 and batch_size > 0 are required")
        if not self.net_arch or any(n <= 0 for n in self.net_arch):
            raise ValidationError(f"net_arch must be positive layer sizes, got {self.net_arch}")


class SB3Policy:
    """π of a learned executor: an SB3 model acting on the world's observation."""

    def __init__(self, model, observe, lock_gripper: bool = True):
        self.model, self.observe, self.lock_gripper = model, observe, lock_gripper

    def reset(self, world, operator) -> None:
        pass

    def act(self, world):
        action, _ = self.model.predict(self.observe(world), deterministic=True)
        action = np.asarray(action, dtype=np.float64).copy()
        if self.lock_gripper:
            action[-1] = 0.0
        return action


class SB3Agent(AdaptationAgent):
    """Shared SB3 SAC plumbing: environment, model, learning in slices, checkpoints."""

    Config = SACConfig
    success = "env"
    augment_detector = False
    goal_conditioned = False

    def __init__(self, config: SACConfig, context: AdaptContext):
        super().__init__(config, context)
        self.model = None
        self.env = None

    # ------------------------------------------------------------------ setup

    def make_env(self):
        from surmount.envs.pickplace.gym_env import make_env

        return make_env(
            operator=self.context.operator.name,
            goal_conditioned=self.goal_conditioned,
            novelty=self.context.novelty,
            novelty_seed=self.context.seed,
            config=self.context.world_config,
            max_episode_steps=self.config.max_episode_steps,
            augment_detector=self.augment_detector,
            reward_success=self.config.reward_success,
            reward_step=self.config.reward_step,
            success=self.success,
        )

    def model_kwargs(self) -> dict[str, Any]:
        c = self.config
        return dict(
            learning_rate=c.learning_rate,
            buffer_size=c.buffer_size,
            learning_starts=c.learning_starts,
            batch_size=c.batch_size,
            tau=c.tau,
            gamma=c.gamma,
            train_freq=c.train_freq,
            gradient_steps=c.gradient_steps,
            ent_coef=c.ent_coef,
            policy_kwargs={"net_arch": list(c.net_arch)},
        )

    def setup(self) -> None:
        import torch
        from stable_baselines3 import SAC
        from stable_baselines3.common.monitor import Monitor

        torch.set_num_threads(1)
        self.gym_env = self.make_env()
        self.env = Monitor(self.gym_env)
        policy = "MultiInputPolicy" if self.goal_conditioned else "MlpPolicy"
        self.model = SAC(
            policy,
            self.env,
            seed=self.context.seed,
            device="cpu",
            verbose=0,
            tensorboard_log=str(self.context.out / "tensorboard"),
            **self.model_kwargs(),
        )
        self.gym_env.reset(seed=self.context.seed)

    def warm_start(self, executor) -> None:
        """Copy the weights of a prior executor's policy when the architectures match."""
        source = getattr(executor.policy, "model", None)
        state = getattr(source, "state_dict", None)
        if state is None:
            return
        mine = self.model.policy.state_dict()
        theirs = source.state_dict()
        if set(mine) != set(theirs) or any(mine[k].shape != theirs[k].shape for k in mine):
            from surmount.errors import ValidationError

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
        from stable_baselines3.common.callbacks import BaseCallback

        outer = callback

        class _Step(BaseCallback):
            def _on_step(self) -> bool:
                if outer is None:
                    return True
                infos = self.locals.get("infos") or [{}]
                dones = self.locals.get("dones")
                metrics = {}
                if dones is not None and bool(dones[0]):
                    metrics["episode/success"] = float(infos[0].get("is_success", False))
                return outer(int(self.model.num_timesteps), metrics)

        # Every slice starts a fresh episode, in an uninterrupted run as in a resumed one, so that
        # a resumed run continues exactly (the environment's state is not checkpointed).
        self._end_episode()
        self.model.learn(
            total_timesteps=steps,
            callback=_Step(),
            reset_num_timesteps=False,
            tb_log_name="sac",
            progress_bar=False,
        )

    def _end_episode(self) -> None:
        self.model._last_obs = None
        buf = self.model.replay_buffer
        unfinished = (
            hasattr(buf, "_current_ep_start") and buf.pos > 0 and np.any(buf._current_ep_start != buf.pos)
        )
        if unfinished:  # HER: close the cut episode so that its goals are not relabelled across the cut
            buf.truncate_last_trajectory()

    # ------------------------------------------------------------------ executor

    @classmethod
    def make_observer(cls, operator, config):
        """How the learned policy sees the world at deployment (the training observation)."""
        augment = cls.augment_detector

        def observe(world):
            obs = world.observation()
            if augment:
                obs = np.concatenate([obs, world.detect_vector()]).astype(np.float32)
            return obs

        return observe

    def executor(self, name: str):
        return self._executor(
            name,
            self.model,
            self.context.operator,
            self.context.initiation,
            self.context.novelty,
            self.config,
            self.steps,
        )

    @classmethod
    def _executor(cls, name, model, operator, initiation, novelty, config, steps):
        from surmount.executors import Executor

        return Executor(
            name,
            operator.name,
            SB3Policy(model, cls.make_observer(operator, config), lock_gripper=operator.name == "move"),
            max_steps=config.max_episode_steps,
            initiation=initiation,
            novelty_pattern=frozenset((novelty or "").split("+")) - {""},
            meta={"agent": cls.name, "steps": steps},
        )

    def describe_executor(self) -> dict[str, Any]:
        """The JSON sidecar of a saved executor: what it was trained for (STYLE habit 7)."""
        from surmount.config import to_dict

        ctx = self.context
        return {
            "agent": self.name,
            "operator": str(ctx.operator),
            "novelty": ctx.novelty,
            "initiation": ctx.initiation.literals() if ctx.initiation else None,
            "steps": self.steps,
            "config": to_dict(self.config),
        }

    def save_executor(self, path: Path) -> None:
        """The final executor: the policy in SB3's own format and a JSON sidecar."""
        from surmount.io import atomic_write_json

        path.mkdir(parents=True, exist_ok=True)
        self.model.policy.save(str(path / "policy.pth"))
        atomic_write_json(path / "executor.json", self.describe_executor())

    @classmethod
    def load_executor(cls, path: Path, task, name: str | None = None):
        """Rebuild a saved executor (``executor/`` of a finished run) for ``task``'s world."""
        import json

        from stable_baselines3.sac.policies import MultiInputPolicy, SACPolicy

        from surmount.config import from_dict
        from surmount.symbolic.structs import Conjunction

        meta = json.loads((Path(path) / "executor.json").read_text())
        op = task.ground_operator(*meta["operator"].strip("()").split())
        config = from_dict(cls.Config, meta["config"])
        initiation = None
        if meta.get("initiation") is not None:
            pos = [lit for lit in meta["initiation"] if not lit.startswith("(not ")]
            neg = [lit[5:-1] for lit in meta["initiation"] if lit.startswith("(not ")]
            atom = lambda lit: task.atom(*lit.strip("()").split())  # noqa: E731
            initiation = Conjunction(frozenset(map(atom, pos)), frozenset(map(atom, neg)))
        policy_cls = MultiInputPolicy if cls.goal_conditioned else SACPolicy
        model = policy_cls.load(str(Path(path) / "policy.pth"), device="cpu")
        return cls._executor(
            name or f"{op.name}/{cls.name}/{meta['novelty']}",
            model,
            op,
            initiation,
            meta["novelty"],
            config,
            meta["steps"],
        )

    # ------------------------------------------------------------------ checkpoints

    def save(self, path: Path) -> None:
        path.mkdir(parents=True, exist_ok=True)
        self.model.save(path / "model.zip")
        save_buffer(self.model.replay_buffer, path / "replay_buffer.npz")
        save_rng(path / "rng.npz", {"action_space": self.model.action_space, "env": self.gym_env})

    def load(self, path: Path) -> None:
        from stable_baselines3 import SAC

        self.model = SAC.load(path / "model.zip", env=self.env, device="cpu", **self._load_kwargs())
        # SB3's load re-seeds the environment for its next reset; an uninterrupted run has no such
        # pending seed, so drop it (the generator states are restored below).
        vec = self.model.get_env()
        vec._seeds = [None] * vec.num_envs
        load_buffer(self.model.replay_buffer, path / "replay_buffer.npz")
        load_rng(path / "rng.npz", {"action_space": self.model.action_space, "env": self.gym_env})

    def _load_kwargs(self) -> dict[str, Any]:
        return {"tensorboard_log": str(self.context.out / "tensorboard")}

    def close(self) -> None:
        if self.env is not None:
            self.env.close()


@register_agent(
    "sac", "flat SB3 SAC on the failed operator's MDP with the environment's sparse reward (§6.1)"
)
class SACAgent(SB3Agent):
    success = "env"


@register_agent("sac_augmented", "SAC whose observation is extended with the 16-dim detector vector")
class SACAugmentedAgent(SB3Agent):
    success = "env"
    augment_detector = True


@register_agent(
    "rapid",
    "RAPid-Learn style: reward from the operator's expected effects, I from the failure state, no HER",
)
class RapidAgent(SB3Agent):
    success = "beta"


def seed_everything(seed: int) -> None:
    import torch

    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)
