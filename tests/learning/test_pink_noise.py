"""``SACConfig.noise = "pink"``: the training actions explore with pink noise (pink-noise-rl's
process), which drifts slowly; a run cut after a checkpoint resumes to the same evaluations."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from surmount.experiments import harness
from surmount.experiments.harness import AdaptConfig, run_adaptation
from surmount.learning.agents.sb3 import SACAgent, SACConfig
from tests.families.pointrooms import adapt_context, register

register()


def _lag1(agent) -> float:
    """The lag-1 autocorrelation of the stored actions' first component within episodes."""
    buf = agent.model.replay_buffer
    a, done = buf.actions[: buf.pos, 0, 0], buf.dones[: buf.pos, 0] + buf.timeouts[: buf.pos, 0]
    same = done[:-1] == 0  # pairs of steps of one episode
    x, y = a[:-1][same], a[1:][same]
    return float(np.corrcoef(x, y)[0, 1])


def test_pink_noise_drifts_where_white_noise_does_not(tmp_path):
    lag = {}
    for noise in ("white", "pink"):
        config = SACConfig(
            noise=noise, learning_starts=0, net_arch=(16,), buffer_size=1000, max_episode_steps=60
        )
        agent = SACAgent(config, adapt_context("Mirror", tmp_path / noise))
        agent.setup()
        agent.model.learning_rate = 0.0  # the policy stays as it starts: the noise alone differs
        agent.model.lr_schedule = lambda _: 0.0
        agent.learn(300)
        lag[noise] = _lag1(agent)
        agent.close()
    assert lag["pink"] > 0.5 > lag["white"] + 0.2, lag


def _rows(run) -> list[dict]:
    with open(run / "results.csv") as f:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]


class _Cut(Exception):
    pass


def _cfg() -> AdaptConfig:
    return AdaptConfig(
        env="PointRooms",
        novelty="Mirror",
        agent="residual",
        seed=1,
        max_steps=300,
        eval_every=100,
        eval_episodes=3,
        threshold=1.0,
        stop_at_convergence=False,
        agent_params={"noise": "pink", "net_arch": [32, 32], "buffer_size": 5000, "batch_size": 32},
    )


def test_a_pink_noise_run_cut_after_a_checkpoint_resumes_exactly(tmp_path, monkeypatch):
    run_adaptation(_cfg(), tmp_path / "a", progress=False)
    saved = harness._Adaptation._checkpoint

    def cut_after_the_first(self, agent):
        saved(self, agent)
        raise _Cut

    monkeypatch.setattr(harness._Adaptation, "_checkpoint", cut_after_the_first)
    with pytest.raises(_Cut):
        run_adaptation(_cfg(), tmp_path / "b", progress=False)
    monkeypatch.setattr(harness._Adaptation, "_checkpoint", saved)
    run_adaptation(_cfg(), tmp_path / "b", progress=False)
    assert _rows(tmp_path / "a") == _rows(tmp_path / "b")
    a, b = (np.load(tmp_path / r / "checkpoints" / "latest" / "replay_buffer.npz") for r in "ab")
    np.testing.assert_array_equal(a["actions"], b["actions"])  # the same noise, step for step
