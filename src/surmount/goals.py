"""Symbolic goals as vectors, for goal-conditioned RL and HER (prior-work-notes §5.4, Q5 of §12).

One consistent encoding: a goal over ``n`` grounded predicates is a ``2n`` vector ``[values, mask]``.
``values`` holds each predicate in distance form (metres for predicates that have a distance, 0/1
for booleans) and ``mask`` says which predicates the goal specifies. An achieved goal is the
detector's vector with the *mask of the episode's desired goal*, so that HER's relabelling
(desired := a later achieved goal) yields a goal over the same predicates, with the truth values of
a state the agent reached: the relabelled goals stay in the distribution of the real ones (with a
full mask they would not: the policy would never see a partial goal succeed). A goal is met when
every specified predicate has the same truth value in the achieved state (a distance below its
threshold, or a boolean equal); the reward is computed on the specified predicates only.

How a specified predicate is compared: a boolean by equality; a predicate with a distance by
distance, ``|achieved - desired| < threshold`` (as the original compared ``at(can,drop)``, §5.4).
For a goal "at the area" (desired 0) that is the predicate's truth; for a relabelled goal it asks
for the distance the agent reached, which is what gives HER its curriculum; a goal "not at area X"
names the distance it means (e.g. that of the area the goal is at, as the original did).
``mode="index0"`` reproduces the original HyGOAL reward (§11 quirk 2): only the first predicate of
the family's table counts (the original's sorted keys put ``at(can,drop)`` there; a family orders
its :class:`~surmount.detection.PredicateTable` so that its main goal predicate comes first).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from surmount.errors import UnknownNameError, ValidationError


@dataclass(frozen=True)
class PredicateSpec:
    """How one grounded predicate is read from its value: true when ``value < threshold`` if
    ``below`` (a distance), else when ``value > threshold`` (a boolean or an aperture)."""

    key: str
    threshold: float
    below: bool
    has_distance: bool


SUCCESS_REWARD = 1000.0
"""The sparse reward of reaching a goal (§6.1); a family may set its own (``EnvFamily.rewards``)."""
STEP_REWARD = -1.0
"""The sparse reward of every other step (§6.1)."""


@dataclass(frozen=True)
class GoalEncoding:
    """Encodes symbolic goals and computes batched rewards on them."""

    specs: tuple[PredicateSpec, ...]
    mode: str = "mask"
    reward_success: float = SUCCESS_REWARD
    reward_step: float = STEP_REWARD

    def __post_init__(self) -> None:
        if self.mode not in ("mask", "index0"):
            raise ValidationError(f"goal reward mode must be 'mask' or 'index0', got {self.mode!r}")

    @property
    def n(self) -> int:
        return len(self.specs)

    @property
    def keys(self) -> tuple[str, ...]:
        return tuple(s.key for s in self.specs)

    @property
    def dim(self) -> int:
        return 2 * self.n

    # ------------------------------------------------------------------ encoding

    def achieved(self, values: np.ndarray, desired: np.ndarray | None = None) -> np.ndarray:
        """The achieved goal for a detector vector, over the predicates ``desired`` specifies
        (all of them when ``desired`` is None)."""
        values = np.asarray(values, dtype=np.float32)
        mask = (
            np.ones(self.n, dtype=np.float32)
            if desired is None
            else np.asarray(desired[self.n :], dtype=np.float32)
        )
        return np.concatenate([values, mask])

    def goal(self, literals: Mapping[str, bool | float]) -> np.ndarray:
        """A desired goal from ``{key: truth or value}``; unspecified predicates are masked out.

        A truth value becomes the canonical value of that truth: 0 m for a true distance predicate
        (at the area), twice the threshold for a false one (give a distance to mean another), 1/0
        for booleans.
        """
        out = np.zeros(self.dim, dtype=np.float32)
        index = {s.key: i for i, s in enumerate(self.specs)}
        for key, value in literals.items():
            if key not in index:
                raise UnknownNameError("goal predicate", key, index)
            i = index[key]
            out[i] = self._canonical(self.specs[i], value)
            out[self.n + i] = 1.0
        return out

    @staticmethod
    def _canonical(spec: PredicateSpec, value: bool | float) -> float:
        if isinstance(value, bool | np.bool_):
            if spec.below:
                return 0.0 if value else 2.0 * spec.threshold
            return 1.0 if value else 0.0
        return float(value)

    def truth(self, values: np.ndarray) -> np.ndarray:
        """Truth of each predicate for value arrays of shape (..., n)."""
        thr = np.array([s.threshold for s in self.specs], dtype=np.float32)
        below = np.array([s.below for s in self.specs])
        return np.where(below, values < thr, values > thr)

    # ------------------------------------------------------------------ reward

    def is_success(self, achieved: np.ndarray, desired: np.ndarray) -> np.ndarray:
        """Batched: does each achieved goal meet its desired goal? Shapes (..., 2n) -> (...)."""
        achieved = np.asarray(achieved, dtype=np.float32)
        desired = np.asarray(desired, dtype=np.float32)
        a_truth = self.truth(achieved[..., : self.n])
        d_truth = self.truth(desired[..., : self.n])
        mask = desired[..., self.n :] > 0.5
        if self.mode == "index0":
            # The original HyGOAL reward (§11 quirk 2): |achieved[0] - desired[0]| below threshold.
            return np.abs(achieved[..., 0] - desired[..., 0]) < self.specs[0].threshold
        dist = np.array([s.has_distance for s in self.specs])
        tol = np.array([s.threshold for s in self.specs], dtype=np.float32)
        close = np.abs(achieved[..., : self.n] - desired[..., : self.n]) < tol
        agree = np.where(dist, close, a_truth == d_truth) | ~mask
        return np.all(agree, axis=-1)

    def compute_reward(self, achieved: np.ndarray, desired: np.ndarray, info=None) -> np.ndarray:
        """``reward_success`` where the goal is met, else ``reward_step`` (batched, float32)."""
        ok = self.is_success(achieved, desired)
        return np.where(ok, self.reward_success, self.reward_step).astype(np.float32)

    def describe(self, desired: np.ndarray) -> list[str]:
        """The literals a desired goal specifies, as text."""
        truth = self.truth(desired[: self.n])
        return [
            (k if t else f"not {k}")
            for k, t, m in zip(self.keys, truth, desired[self.n :] > 0.5, strict=True)
            if m
        ]
