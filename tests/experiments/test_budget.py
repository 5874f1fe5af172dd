"""One budget, one grid and disjoint seeds for every agent (issue 32).

Every environment step an agent takes counts against ``max_steps``, a hard cap; the harness
evaluates at every multiple of ``eval_every`` (and where an agent offers a repair); no training
episode is ever an evaluation scene.
"""

from __future__ import annotations

import csv

import numpy as np
import pytest

from surmount.errors import ValidationError
from surmount.experiments.harness import AdaptConfig, run_adaptation
from surmount.experiments.library import agent_class
from surmount.experiments.protocol import ProtocolConfig
from surmount.learning.agents import AGENTS
from surmount.seeds import STREAMS, TRAINING_SEED_BASE, is_training_seed, training_seed, training_seed_from
from tests.families.pointrooms import PointRoomsWorld, register

register()


def test_no_training_seed_is_an_evaluation_seed_for_run_seeds_0_to_19():
    protocol = ProtocolConfig()
    evaluation = set(range(protocol.eval_seed, protocol.eval_seed + protocol.eval_episodes))
    for run_seed in range(20):
        drawn = [training_seed(run_seed, s, k) for s in STREAMS for k in range(500)]
        rng = np.random.default_rng(run_seed)
        drawn += [training_seed_from(rng) for _ in range(500)]
        assert all(is_training_seed(x) and x >= TRAINING_SEED_BASE for x in drawn)
        assert not evaluation & set(drawn)
        # independent streams: one kind of training episode does not replay another's (here)
        per_stream = [{training_seed(run_seed, s, k) for k in range(500)} for s in STREAMS]
        assert sum(map(len, per_stream)) == len(set().union(*per_stream))


def test_evaluation_seeds_may_not_reach_the_training_range():
    with pytest.raises(ValidationError, match="eval_seed must be in"):
        ProtocolConfig(eval_seed=TRAINING_SEED_BASE - 5, eval_episodes=20)
    with pytest.raises(ValidationError, match="unknown seed stream"):
        training_seed(0, "evaluation", 0)


@pytest.mark.parametrize("agent", sorted(AGENTS))
def test_max_steps_is_a_hard_cap_evaluated_on_the_grid_with_training_seeds_only(agent, tmp_path, monkeypatch):
    seeds: list[int | None] = []
    reset = PointRoomsWorld.reset

    def recording_reset(self, seed=None):
        seeds.append(seed)
        reset(self, seed)

    if agent_class(agent).__name__ == "SkillAgent":
        pytest.skip("PointRooms has no skill options; test_skill checks the skill's exact slices")
    monkeypatch.setattr(PointRoomsWorld, "reset", recording_reset)
    cfg = AdaptConfig(
        env="PointRooms",
        novelty="Mirror",
        agent=agent,
        seed=1,
        max_steps=300,
        eval_every=100,
        eval_episodes=2,
    )
    summary = run_adaptation(cfg, tmp_path / agent, progress=False)
    assert summary["steps"] <= 300, f"{agent} took {summary['steps']} steps under max_steps=300"
    with open(tmp_path / agent / "results.csv") as f:
        evaluated = [int(r["steps"]) for r in csv.DictReader(f)]
    assert all(s <= 300 for s in evaluated)
    grid = {0, 100, 200, 300}
    if summary["converged"]:
        assert evaluated[-1] == summary["T_adapt"]
    else:  # every grid point up to the cap was evaluated (an offered repair may add others)
        assert grid <= set(evaluated)
        if agent != "unified":
            assert evaluated == sorted(grid)
    evaluation = set(range(cfg.eval_seed, cfg.eval_seed + cfg.eval_episodes))
    assert seeds and all(s in evaluation or is_training_seed(s) for s in seeds if s is not None), seeds
