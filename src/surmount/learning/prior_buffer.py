"""A replay buffer whose first transitions are prior data, sampled half and half with the rest.

RLPD (Ball et al., 2023) trains off-policy from a buffer of prior data and a buffer of new data,
each batch drawn in equal parts from both, so that a few prior demonstrations are not drowned by
the new data as the buffer grows. Here the prior data are the buffer's first ``prior_steps``
transitions (the residual's base executor acting alone, :mod:`surmount.learning.agents.residual`):
one SB3 ``ReplayBuffer``, checkpointed as any other, whose :meth:`sample` draws ``prior_ratio`` of
each batch from that head and the rest from what follows.
"""

from __future__ import annotations

import numpy as np
from stable_baselines3.common.buffers import ReplayBuffer

from surmount.errors import ValidationError


class PriorReplayBuffer(ReplayBuffer):
    """``ReplayBuffer`` with RLPD's symmetric sampling of its first ``prior_steps`` transitions."""

    def __init__(self, *args, prior_steps: int = 0, prior_ratio: float = 0.5, **kwargs):
        super().__init__(*args, **kwargs)
        if prior_steps < 0 or not 0.0 <= prior_ratio <= 1.0:
            raise ValidationError(
                f"prior_steps must be >= 0 and prior_ratio in [0, 1], got {prior_steps} and {prior_ratio}"
            )
        if prior_steps >= self.buffer_size:
            raise ValidationError(
                f"prior_steps ({prior_steps}) must be below buffer_size ({self.buffer_size})"
            )
        if self.optimize_memory_usage:
            raise ValidationError("PriorReplayBuffer does not take optimize_memory_usage")
        self.prior_steps, self.prior_ratio = prior_steps, prior_ratio

    def sample(self, batch_size: int, env=None):
        n = self.buffer_size if self.full else self.pos
        prior = min(self.prior_steps, n)
        if self.full or prior == 0 or n <= prior:  # no prior yet, only prior, or the prior overwritten
            return super().sample(batch_size, env=env)
        k = int(round(self.prior_ratio * batch_size))
        idx = np.concatenate(
            [np.random.randint(0, prior, size=k), np.random.randint(prior, n, size=batch_size - k)]
        )
        return self._get_samples(idx, env=env)
