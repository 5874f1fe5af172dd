"""Evaluation spread over worker processes gives the sequential evaluation's results."""

import csv

from surmount.experiments.harness import AdaptConfig, run_adaptation
from surmount.plugins import load_plugins

TINY = {
    "learning_starts": 40,
    "net_arch": [16, 16],
    "buffer_size": 2000,
    "batch_size": 16,
    "max_episode_steps": 15,
}


def _rows(path):
    with path.open() as f:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]


def test_two_workers_give_the_same_results_as_one(tmp_path):
    load_plugins(["tests.families.pointrooms_plugin"])  # the workers import it too
    cfg = AdaptConfig(
        env="PointRooms",
        novelty="Mirror",
        agent="sac",
        seed=0,
        max_steps=80,
        eval_every=40,
        eval_episodes=5,
        agent_params=TINY,
    )
    one = run_adaptation(cfg, tmp_path / "one", progress=False)
    two = run_adaptation(cfg, tmp_path / "two", progress=False, eval_workers=2)
    assert _rows(tmp_path / "one" / "results.csv") == _rows(tmp_path / "two" / "results.csv")
    assert {k: v for k, v in one.items() if "wall" not in k and "per_s" not in k} == {
        k: v for k, v in two.items() if "wall" not in k and "per_s" not in k
    }
