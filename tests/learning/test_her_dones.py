"""Issue 14: a relabelled transition whose goal is reached must be terminal, as a real one is."""

from __future__ import annotations

import numpy as np
import pytest

from surmount.learning.agents import AGENTS
from tests.families.pointrooms import adapt_context, register

register()
SMALL = {
    "net_arch": (32, 32),
    "buffer_size": 5000,
    "batch_size": 32,
    "max_episode_steps": 15,
    "learning_starts": 100,
}


def _trained(tmp_path, agent_name: str, steps: int = 600):
    ctx = adapt_context("Gate", tmp_path)
    cls = AGENTS.get(agent_name)
    agent = cls(cls.Config(**SMALL), ctx)
    agent.setup()
    agent.learn(steps)
    return agent


def _relabelled(agent, n: int = 2048):
    buf = agent.model.replay_buffer
    idx = np.random.default_rng(0).choice(np.flatnonzero(buf.ep_length[: buf.pos, 0] > 0), n)
    s = buf._get_virtual_samples(idx, np.zeros_like(idx))
    reached = s.rewards.numpy().ravel() > 0  # +success, else the step penalty
    return reached, s.dones.numpy().ravel()


def test_relabelled_transitions_end_where_their_goal_is_reached(tmp_path):
    reached, dones = _relabelled(_trained(tmp_path, "hygoal"))
    assert reached.mean() > 0.2  # symbolic goals hold for many steps: relabelling reaches them often
    np.testing.assert_array_equal(dones, reached.astype(np.float32))


def test_sb3s_stored_flags_bootstrap_past_reached_goals(tmp_path):
    """The original (``her_dones=stored``): the cause measured in BENCHMARKS.md."""
    reached, dones = _relabelled(_trained(tmp_path, "hygoal_stored"))
    assert reached.mean() > 0.2 and dones[reached].mean() < 0.05


def test_an_unknown_her_dones_is_refused():
    from surmount.errors import ValidationError

    with pytest.raises(ValidationError, match="her_dones must be one of goal, stored"):
        AGENTS.get("hygoal").Config(her_dones="never", **SMALL)


def test_a_slice_that_cuts_an_episode_ends_it_without_sb3s_truncation_warning(tmp_path):
    """Every slice ends its HER episode on purpose; SB3's "will be truncated" warning (shown once,
    and twice in a resumed run) is filtered where the agents are defined."""
    import warnings

    ctx = adapt_context("Gate", tmp_path)
    cls = AGENTS.get("her")
    agent = cls(cls.Config(**SMALL), ctx)
    agent.setup()
    with warnings.catch_warnings(record=True) as caught:
        agent.learn(20)  # 15 steps end an episode; 5 steps of the next
        agent.learn(20)  # starts by ending the cut one
    buf = agent.model.replay_buffer
    assert buf.dones[19, 0] and buf.ep_length[15, 0] == 5  # the cut episode was ended
    assert not [w for w in caught if "will be truncated" in str(w.message)]
