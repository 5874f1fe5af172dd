"""CrossQ (sb3-contrib) as the algorithm of an SAC agent (issue 9): it trains, a run cut after a
checkpoint resumes to the same evaluations, and its executor reads back as a CrossQ policy."""

from __future__ import annotations

import numpy as np

from surmount.experiments.harness import AdaptConfig, run_adaptation
from tests.families.pointrooms import register
from tests.resume import cut_after_first_checkpoint, rows

register()
PARAMS = {
    "algorithm": "crossq",
    "free_actions": True,
    "learning_starts": 50,
    "net_arch": [32, 32],
    "buffer_size": 5000,
    "batch_size": 32,
    "max_episode_steps": 15,
}


def _cfg() -> AdaptConfig:
    return AdaptConfig(
        env="PointRooms",
        novelty="Mirror",
        agent="sac",
        seed=3,
        max_steps=300,
        eval_every=100,
        eval_episodes=3,
        threshold=1.0,
        stop_at_convergence=False,  # every run goes to the cap
        agent_params=PARAMS,
    )


def test_crossq_resumes_a_cut_run_exactly_and_its_executor_reads_back(tmp_path, monkeypatch):
    from surmount.envs import family
    from surmount.experiments.library import load_executor

    whole = run_adaptation(_cfg(), tmp_path / "a", progress=False)
    assert whole["steps"] == 300
    cut_after_first_checkpoint(_cfg(), tmp_path / "b", monkeypatch)
    assert [r["steps"] for r in rows(tmp_path / "b")] == ["0", "100"]
    run_adaptation(_cfg(), tmp_path / "b", progress=False)
    assert rows(tmp_path / "a") == rows(tmp_path / "b")
    assert "resumed" in (tmp_path / "b" / "events.jsonl").read_text()

    world = family("PointRooms").world()
    executor = load_executor(tmp_path / "a" / "executor", world.task)
    assert type(executor.policy.model).__name__ == "CrossQPolicy"
    world.reset(0)
    op = world.task.ground_operator("move", "home", "goal", "r")
    executor.policy.reset(world, op)
    action = executor.policy.act(world)
    assert action.shape == (world.action_dim,) and np.all(np.abs(action) <= 1.0)
