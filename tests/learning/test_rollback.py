"""``SACConfig.rollback`` (the hierarchy's ``control_rollback``): after an evaluation that falls
``rollback`` or more below the best one, the next slice restores the learner that the best
evaluation measured; the data and the generators go on, and a cut run resumes exactly."""

from __future__ import annotations

import json

import pytest
import torch

from surmount.errors import ValidationError
from surmount.experiments.harness import AdaptConfig, run_adaptation
from surmount.learning.agents.sb3 import SACAgent, SACConfig
from surmount.learning.agents.skill import HierarchyAgent, HierarchyConfig
from tests.families.pointrooms import adapt_context, register
from tests.resume import cut_after_first_checkpoint, rows

register()

SMALL = dict(learning_starts=0, net_arch=(16,), buffer_size=2000, batch_size=16, max_episode_steps=40)


def _agent(tmp_path, name: str, rollback: float = 0.3) -> SACAgent:
    agent = SACAgent(SACConfig(**SMALL, rollback=rollback), adapt_context("Mirror", tmp_path / name))
    agent.setup()
    return agent


def _weights(agent) -> dict[str, torch.Tensor]:
    return {k: v.clone() for k, v in agent.model.policy.state_dict().items()}


def _same(a: dict[str, torch.Tensor], b: dict[str, torch.Tensor]) -> bool:
    return set(a) == set(b) and all(torch.equal(a[k], b[k]) for k in a)


def test_a_fall_below_the_best_restores_its_learner_at_the_next_slice(tmp_path):
    agent = _agent(tmp_path, "a")
    agent.evaluated(0.0, False)  # the pre-novelty agent's evaluation (no step yet): not a best
    assert agent.best is None
    agent.learn(60)
    agent.evaluated(0.6, False)
    best, best_ent = _weights(agent), agent.model.log_ent_coef.detach().clone()
    agent.learn(60)
    agent.evaluated(0.4, False)  # a fall of 0.2 < 0.3: the evaluation's noise, training goes on
    agent.learn(0)
    assert not _same(_weights(agent), best) and agent.rollbacks == []
    agent.learn(60)
    agent.evaluated(0.3, False)  # a fall of 0.3: lost
    assert not _same(_weights(agent), best)  # the evaluated policy stays until the next slice
    at = agent.steps
    agent.learn(0)
    assert _same(_weights(agent), best) and torch.equal(agent.model.log_ent_coef.detach(), best_ent)
    assert agent.rollbacks == [at] and agent.model.replay_buffer.pos == at  # the data goes on
    agent.learn(60)
    agent.evaluated(0.6, False)  # as good as the best: the later learner is the best now
    assert agent.best == {"success_rate": 0.6, "steps": agent.steps} and not agent._rollback
    agent.learn(60)
    agent.evaluated(0.9, False)  # a new best
    assert agent.best == {"success_rate": 0.9, "steps": agent.steps}
    assert agent.describe_run()["rollback"] == {"best": agent.best, "rolled_back_at": [at]}
    agent.close()


def test_rollback_zero_keeps_nothing(tmp_path):
    agent = _agent(tmp_path, "a", rollback=0.0)
    agent.learn(40)
    agent.evaluated(1.0, True)
    agent.learn(40)
    agent.evaluated(0.0, False)
    agent.learn(0)
    assert agent.best is None and agent.rollbacks == [] and "rollback" not in agent.describe_run()
    agent.close()


def test_an_agent_saved_with_a_rollback_pending_resumes_exactly(tmp_path):
    a = _agent(tmp_path, "a")
    a.learn(60)
    a.evaluated(0.8, False)
    a.learn(60)
    a.evaluated(0.1, False)
    a.save(tmp_path / "ckpt")
    a.learn(60)  # before b: loading restores the process's generators to the checkpoint's
    b = _agent(tmp_path, "b")
    b.load(tmp_path / "ckpt")
    assert b.best == a.best and b._rollback
    b.learn(60)
    assert a.rollbacks == b.rollbacks == [120]
    assert _same(_weights(a), _weights(b))  # the same restored learner, trained on the same data
    a.close()
    b.close()


def test_the_hierarchy_hands_its_evaluations_to_the_control(tmp_path):
    ctx = adapt_context("Mirror", tmp_path)
    config = HierarchyConfig(locality="global", control="sac", control_rollback=0.5)
    agent = HierarchyAgent(config, ctx)
    assert agent.inner.config.rollback == 0.5
    agent.setup()
    agent.learn(20)
    agent.evaluated(0.7, False)
    assert agent.inner.best == {"success_rate": 0.7, "steps": 20}
    agent.close()
    with pytest.raises(ValidationError, match="control_rollback must be"):
        HierarchyConfig(control_rollback=1.5)
    with pytest.raises(ValidationError, match="rollback must be"):
        SACConfig(rollback=-0.1)


def _cfg() -> AdaptConfig:
    return AdaptConfig(
        env="PointRooms",
        novelty="Mirror",
        agent="residual",
        seed=1,
        max_steps=200,
        eval_every=100,
        eval_episodes=3,
        threshold=1.0,
        stop_at_convergence=False,
        agent_params={"rollback": 0.3, "net_arch": [32, 32], "buffer_size": 5000, "batch_size": 32},
    )


def test_a_run_with_rollback_cut_after_a_checkpoint_resumes_exactly(tmp_path, monkeypatch):
    summary = run_adaptation(_cfg(), tmp_path / "a", progress=False)
    assert set(summary["rollback"]) == {"best", "rolled_back_at"}
    cut_after_first_checkpoint(_cfg(), tmp_path / "b", monkeypatch)
    again = run_adaptation(_cfg(), tmp_path / "b", progress=False)
    assert rows(tmp_path / "a") == rows(tmp_path / "b") and again["rollback"] == summary["rollback"]
    saved = json.loads((tmp_path / "b" / "checkpoints" / "latest" / "rollback.json").read_text())
    assert saved["best"] == summary["rollback"]["best"]
