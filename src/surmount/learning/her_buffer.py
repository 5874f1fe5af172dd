"""HER whose relabelled transitions end where their goal is reached (issue 14).

SB3's ``HerReplayBuffer`` recomputes the *reward* of a relabelled transition for its new goal but
keeps the *done* flag stored with the real transition. In an operator MDP that ends on success
(``terminate_on_success``), a real transition is terminal only where β was reached; a relabelled
one whose goal is reached stays non-terminal, so the critic bootstraps past it and the success
reward is paid again on every following step where the goal still holds. With symbolic goals
(HyGOAL) that is most of them: a symbolic state holds for many steps, and the "future" strategy
relabels with it. Measured (``benchmarks/diag_hygoal.py``): about three quarters of relabelled
transitions are rewarded as successes and virtually none of them is terminal, and the critic's Q
grows several times past the largest return a success can bring (r_success, once).

:class:`GoalTerminalHerReplayBuffer` makes a relabelled transition terminal exactly where its goal
is reached (the environment's batched ``goal_success``), as a real one is where β is: the
relabelled MDP is then the same episodic MDP as the real one, only with another goal.
"""

from __future__ import annotations

import numpy as np
from stable_baselines3 import HerReplayBuffer

HER_DONES = ("goal", "stored")
"""``goal``: a relabelled transition is terminal where its goal is reached (this module);
``stored``: SB3's, the done flag of the real transition (the original's)."""


class GoalTerminalHerReplayBuffer(HerReplayBuffer):
    """See the module docstring."""

    def _get_virtual_samples(self, batch_indices, env_indices, env=None):
        samples = super()._get_virtual_samples(batch_indices, env_indices, env)
        assert self.env is not None
        achieved = samples.next_observations["achieved_goal"].cpu().numpy()
        desired = samples.observations["desired_goal"].cpu().numpy()
        reached = self.env.env_method("goal_success", achieved, desired, indices=[0])[0]
        dones = self.to_torch(np.asarray(reached, dtype=np.float32).reshape(-1, 1))
        return samples._replace(dones=dones)
