"""The intrinsic curiosity module (ICM) of PRM&ICM (prior-work-notes §6.2, §11 quirk 6).

Three parts, usable on their own:

- :class:`ICM`, the torch module: a feature encoder φ (``obs_dim → 256 → 64 → 32``), a forward
  model ``f([φ(s), a]) ≈ φ(s')`` and an inverse model ``g([φ(s), φ(s')]) ≈ a`` with the original
  layer sizes and dropout, trained on ``L_fwd + L_inv`` (both flow into φ, no β weighting, as in
  the original). Its intrinsic reward is ``weight · η · L_fwd`` per transition (0.5 · 10 · MSE in
  the paper runs), computed in eval mode: the original computed it with dropout active (quirk 6),
  which made the reward of one transition a random variable.
- :class:`ICMTrainer`, which trains it from a replay buffer on the schedule of an
  :class:`ICMConfig`: the faithful one (every 1000 steps, one Adam step on 1000 samples with a fresh
  optimiser; §6.2 and §10) or the frequent one (a small batch every few steps with one persistent
  optimiser). :class:`ICMCallback` runs it inside SB3's ``learn``.
- :class:`CuriosityReward`, the reward-term wrapper ``intrinsic/icm``. Stack it outside the plan
  machine, ``CuriosityReward(PlanRewardMachine(...))``: the original added ``r_int`` after the
  ``max`` with the machine and after the −2 of a lost grasp (§6.1).

Saved as data, not pickles (STYLE habit 7): a torch ``state_dict`` and a JSON sidecar.
"""

from __future__ import annotations

import dataclasses
import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback
from torch import nn

from surmount.config import from_dict
from surmount.envs.rewards import RewardTerm
from surmount.errors import UnknownNameError, ValidationError
from surmount.io import atomic_write_json

OBS_KEY = "observation"
"""The key of a ``Dict`` observation (SB3's HER layout) that the ICM reads."""


@dataclass(frozen=True)
class ICMConfig:
    """Sizes, reward scale and training schedule of the ICM (defaults: the paper runs, §6.2)."""

    feature_dim: int = 32
    """Size of φ(s)."""
    eta: float = 10.0
    """η of ``r_int = η · L_fwd``; the original's ``--small_icm_ratio`` is 1.0."""
    reward_weight: float = 0.5
    """The ICMWrapper's weight on ``r_int``: the term is ``reward_weight · η · L_fwd``."""
    dropout: float = 0.2
    lr: float = 1e-3
    """Adam learning rate."""
    train_freq_steps: int = 1000
    """Train every this many environment steps."""
    batch_size: int = 1000
    """Transitions sampled from the replay buffer for each gradient step."""
    gradient_steps: int = 1
    """Gradient steps per training call (the original: one)."""
    fresh_optimizer: bool = True
    """A new Adam at every training call (the original) or one for the whole run."""

    def __post_init__(self) -> None:
        for name in ("feature_dim", "train_freq_steps", "batch_size", "gradient_steps"):
            if getattr(self, name) < 1:
                raise ValidationError(f"ICMConfig.{name} must be >= 1, got {getattr(self, name)}")
        if not 0.0 <= self.dropout < 1.0:
            raise ValidationError(f"ICMConfig.dropout must be in [0, 1), got {self.dropout}")
        if self.eta < 0 or self.reward_weight < 0 or self.lr <= 0:
            raise ValidationError("ICMConfig.eta and reward_weight must be >= 0 and lr > 0")

    @classmethod
    def faithful(cls, **overrides: Any) -> ICMConfig:
        """The original schedule: every 1000 steps, 1 step on 1000 samples, fresh Adam (§6.2)."""
        return cls(**overrides)

    @classmethod
    def frequent(cls, **overrides: Any) -> ICMConfig:
        """One gradient step on 128 samples every 8 steps with one persistent Adam.

        125× the original's updates (16× its samples) per step, so the curiosity signal tracks the
        buffer instead of lagging it by up to 1000 steps, for a few percent of a SAC update's cost
        (``benchmarks/bench_icm_cost.py``).
        """
        base = {"train_freq_steps": 8, "batch_size": 128, "gradient_steps": 1, "fresh_optimizer": False}
        return cls(**{**base, **overrides})

    @classmethod
    def schedule(cls, name: str, **overrides: Any) -> ICMConfig:
        """The named schedule, ``"faithful"`` or ``"frequent"`` (for configs and the CLI)."""
        presets = {"faithful": cls.faithful, "frequent": cls.frequent}
        if name not in presets:
            raise UnknownNameError("ICM schedule", name, presets)
        return presets[name](**overrides)


def _mlp(sizes: list[int], dropout: float | None) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i, (a, b) in enumerate(zip(sizes[:-1], sizes[1:], strict=True)):
        layers.append(nn.Linear(a, b))
        if i < len(sizes) - 2:
            layers.append(nn.ReLU())
            if dropout is not None:
                layers.append(nn.Dropout(dropout))
    return nn.Sequential(*layers)


class ICM(nn.Module):
    """Feature encoder, forward and inverse models of §6.2 (sizes of ``icm_big.py``)."""

    def __init__(
        self, obs_dim: int, action_dim: int, config: ICMConfig | None = None, seed: int | None = None
    ):
        super().__init__()
        if obs_dim < 1 or action_dim < 1:
            raise ValidationError(f"ICM needs obs_dim and action_dim >= 1, got {obs_dim}, {action_dim}")
        # Tiny networks on a shared 2-core machine: intra-op threads only add overhead.
        torch.set_num_threads(1)
        self.obs_dim, self.action_dim = int(obs_dim), int(action_dim)
        self.config = config or ICMConfig()
        c, k = self.config.feature_dim, self.config.dropout
        with torch.random.fork_rng(enabled=seed is not None):
            if seed is not None:
                torch.manual_seed(seed)
            self.encoder = _mlp([self.obs_dim, 256, 64, c], None)
            self.forward_model = _mlp([c + self.action_dim, 256, 256, 128, c], k)
            self.inverse_model = _mlp([2 * c, 256, 256, 32, self.action_dim], k)
        self.updates = 0
        """Gradient steps taken so far (saved with the weights)."""

    def losses(
        self, obs: torch.Tensor, action: torch.Tensor, next_obs: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Per-transition forward and inverse MSEs, shapes (batch,) each."""
        phi, phi_next = self.encoder(obs), self.encoder(next_obs)
        pred_next = self.forward_model(torch.cat([phi, action], dim=-1))
        pred_action = self.inverse_model(torch.cat([phi, phi_next], dim=-1))
        return ((pred_next - phi_next) ** 2).mean(-1), ((pred_action - action) ** 2).mean(-1)

    def loss(self, obs: torch.Tensor, action: torch.Tensor, next_obs: torch.Tensor) -> torch.Tensor:
        """The training loss ``L_fwd + L_inv`` (batch means)."""
        fwd, inv = self.losses(obs, action, next_obs)
        return fwd.mean() + inv.mean()

    def intrinsic_reward(self, obs: Any, action: Any, next_obs: Any) -> np.ndarray:
        """``reward_weight · η · L_fwd`` per transition, in eval mode (no dropout; quirk 6).

        Inputs are arrays of shape (obs_dim,) or (batch, obs_dim) (actions alike); the result has
        shape () or (batch,). The module's train/eval mode is not touched.
        """
        o, a, n = (_as_tensor(x) for x in (obs, action, next_obs))
        single = o.dim() == 1
        if single:
            o, a, n = o[None], a[None], n[None]
        with torch.inference_mode():
            # Eval-mode semantics without switching the module's mode (a traversal per call):
            # dropout is the identity in eval mode, so the reward skips it. Only the forward
            # error is needed: one encoder pass over s and s' together.
            phi = self.encoder(torch.cat([o, n]))
            x, phi_next = torch.cat([phi[: len(o)], a], dim=-1), phi[len(o) :]
            for layer in self.forward_model:
                if not isinstance(layer, nn.Dropout):
                    x = layer(x)
            fwd = ((x - phi_next) ** 2).mean(-1)
        scale = self.config.reward_weight * self.config.eta
        out = (scale * fwd).numpy().astype(np.float32)
        return out[0] if single else out

    # ------------------------------------------------------------------ persistence

    def save(self, path: str | Path) -> Path:
        """Write ``path`` (``.pt``: the state_dict) and its JSON sidecar (``.json``); returns the ``.pt``."""
        pt = Path(path).with_suffix(".pt")
        pt.parent.mkdir(parents=True, exist_ok=True)
        tmp = pt.with_name(f".{pt.name}.tmp")
        torch.save(self.state_dict(), tmp)
        os.replace(tmp, pt)  # a kill never leaves half a weights file
        sidecar = {
            "format": "surmount.icm/1",
            "obs_dim": self.obs_dim,
            "action_dim": self.action_dim,
            "updates": self.updates,
            "config": dataclasses.asdict(self.config),
        }
        atomic_write_json(pt.with_suffix(".json"), sidecar)
        return pt

    @classmethod
    def load(cls, path: str | Path) -> ICM:
        """An ICM saved by :meth:`save` (weights loaded with ``weights_only=True``)."""

        pt = Path(path).with_suffix(".pt")
        meta = json.loads(pt.with_suffix(".json").read_text())
        icm = cls(meta["obs_dim"], meta["action_dim"], from_dict(ICMConfig, meta["config"], where="icm"))
        icm.load_state_dict(torch.load(pt, weights_only=True))
        icm.updates = int(meta.get("updates", 0))
        return icm


def _as_tensor(x: Any) -> torch.Tensor:
    if isinstance(x, torch.Tensor):
        return x.detach().to(torch.float32).cpu()
    return torch.as_tensor(np.asarray(x, dtype=np.float32))


def _flat_obs(obs: Any) -> Any:
    return obs[OBS_KEY] if isinstance(obs, dict) else obs


# ---------------------------------------------------------------------- replay-buffer samples


def transitions(samples: Any) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """``(obs, action, next_obs)`` tensors from SB3 samples or a plain ``(obs, action, next_obs)``.

    SB3's ``ReplayBufferSamples`` and ``DictReplayBufferSamples`` (what ``HerReplayBuffer``
    returns) are accepted; of a ``Dict`` observation the ``"observation"`` entry is used.
    """
    if hasattr(samples, "observations") and hasattr(samples, "next_observations"):
        obs, action, next_obs = samples.observations, samples.actions, samples.next_observations
    elif isinstance(samples, tuple | list) and len(samples) == 3:
        obs, action, next_obs = samples
    else:
        raise ValidationError(
            f"ICM training data must be SB3 replay samples or (obs, action, next_obs), got {type(samples).__name__}"
        )
    o, a, n = (_as_tensor(_flat_obs(x)) for x in (obs, action, next_obs))
    if o.dim() == 1:
        o, a, n = o[None], a[None], n[None]
    return o, a, n


def sample_buffer(buffer: Any, batch_size: int, rng: np.random.Generator) -> tuple[torch.Tensor, ...]:
    """``batch_size`` real transitions (with replacement) from an SB3 replay buffer.

    The stored arrays are read directly, so that a ``HerReplayBuffer`` is not asked to relabel
    goals (and recompute goal rewards) that the ICM does not look at; a buffer that stores each
    observation once (``optimize_memory_usage``) is sampled with its own ``sample``.
    """
    size = buffer.size()
    if size == 0:
        raise ValidationError("cannot train the ICM on an empty replay buffer")
    if getattr(buffer, "optimize_memory_usage", False) or not hasattr(buffer, "next_observations"):
        return transitions(buffer.sample(batch_size))
    idx = rng.integers(size, size=batch_size)
    env = rng.integers(buffer.n_envs, size=batch_size)
    obs, next_obs = _flat_obs(buffer.observations), _flat_obs(buffer.next_observations)
    return transitions((obs[idx, env], buffer.actions[idx, env], next_obs[idx, env]))


class ICMTrainer:
    """Trains an :class:`ICM` on the schedule of its config (see :class:`ICMConfig`)."""

    def __init__(self, icm: ICM, seed: int | None = None):
        self.icm = icm
        self.config = icm.config
        self.rng = np.random.default_rng(seed)
        self._optimizer: torch.optim.Optimizer | None = None
        self.last_metrics: dict[str, float] = {}

    @property
    def optimizer(self) -> torch.optim.Optimizer | None:
        """The Adam of the last training call (a new one per call when ``fresh_optimizer``)."""
        return self._optimizer

    def due(self, num_timesteps: int) -> bool:
        """True on the steps the schedule trains at (every ``train_freq_steps``)."""
        return num_timesteps > 0 and num_timesteps % self.config.train_freq_steps == 0

    def maybe_train(self, num_timesteps: int, buffer: Any) -> dict[str, float] | None:
        """Train if the schedule says so and the buffer holds data; the metrics, or None."""
        if not self.due(num_timesteps) or buffer.size() == 0:
            return None
        return self.train_from_buffer(buffer)

    def train_from_buffer(self, buffer: Any) -> dict[str, float]:
        """``gradient_steps`` steps, each on a fresh sample of ``batch_size`` transitions."""
        metrics: dict[str, float] = {}
        optimizer = self._optimizer_for_call()
        for _ in range(self.config.gradient_steps):
            metrics = self._step(sample_buffer(buffer, self.config.batch_size, self.rng), optimizer)
        return metrics

    def train_on(self, samples: Any) -> dict[str, float]:
        """One gradient step on the given transitions (SB3 samples or arrays)."""
        return self._step(transitions(samples), self._optimizer_for_call())

    def _optimizer_for_call(self) -> torch.optim.Optimizer:
        # §6.2: the original built a new Adam at each training call (its moments restart).
        if self.config.fresh_optimizer or self._optimizer is None:
            self._optimizer = torch.optim.Adam(self.icm.parameters(), lr=self.config.lr)
        return self._optimizer

    def _step(self, batch: tuple[torch.Tensor, ...], optimizer: torch.optim.Optimizer) -> dict[str, float]:
        self.icm.train()
        fwd, inv = self.icm.losses(*batch)
        loss = fwd.mean() + inv.mean()
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        self.icm.updates += 1
        self.last_metrics = {
            "losses/icm_forward": float(fwd.detach().mean()),
            "losses/icm_inverse": float(inv.detach().mean()),
        }
        return self.last_metrics


class ICMCallback(BaseCallback):
    """Trains the ICM on the SB3 model's replay buffer, on the trainer's schedule."""

    def __init__(self, trainer: ICMTrainer, verbose: int = 0):
        super().__init__(verbose)
        self.trainer = trainer

    def _init_callback(self) -> None:
        if getattr(self.model, "replay_buffer", None) is None:
            raise ValidationError(
                f"ICMCallback trains on a replay buffer; {type(self.model).__name__} has none "
                "(use an off-policy algorithm: SAC, TD3, DDPG)"
            )

    def _on_step(self) -> bool:
        buffer = self.model.replay_buffer  # type: ignore[attr-defined]
        metrics = self.trainer.maybe_train(self.num_timesteps, buffer)
        for key, value in (metrics or {}).items():
            self.logger.record(key, value)
        return True


# ---------------------------------------------------------------------- reward term


class CuriosityReward(RewardTerm):
    """Adds the ICM's intrinsic reward of each transition (``intrinsic/icm``, §6.1 and §6.2).

    The term does not depend on the goal, so relabelled transitions keep the value stored in
    their ``info`` (the default :meth:`RewardTerm.compute_term`), as the original ICMWrapper did.
    """

    key = "intrinsic/icm"

    def __init__(self, env: gym.Env, icm: ICM):
        super().__init__(env)
        self.icm = icm
        self._prev_obs: np.ndarray | None = None
        # SB3 stores Box actions rescaled to [-1, 1], and the ICM is trained on those: score the
        # online action on the same scale (the identity for the usual [-1, 1] action space).
        self._low: np.ndarray | None = None
        self._high: np.ndarray | None = None
        space = env.action_space
        if isinstance(space, gym.spaces.Box) and np.all(np.isfinite(space.low) & np.isfinite(space.high)):
            self._low = np.asarray(space.low, dtype=np.float32)
            self._high = np.asarray(space.high, dtype=np.float32)

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        obs, info = self.env.reset(**kwargs)
        self._prev_obs = np.asarray(_flat_obs(obs), dtype=np.float32)
        return obs, info

    def term(self, obs: Any, action: np.ndarray, info: dict[str, Any]) -> float:
        if self._prev_obs is None:
            raise ValidationError("CuriosityReward.step called before reset")
        next_obs = np.asarray(_flat_obs(obs), dtype=np.float32)
        a = np.asarray(action, dtype=np.float32)
        if self._low is not None and self._high is not None:
            a = 2.0 * (a - self._low) / (self._high - self._low) - 1.0
        value = float(self.icm.intrinsic_reward(self._prev_obs, a, next_obs))
        self._prev_obs = next_obs
        return value
