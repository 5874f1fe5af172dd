"""The adaptation harness: protocol outputs, kill-and-resume determinism, configs."""

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from surmount.errors import ConfigError, ValidationError
from surmount.experiments.harness import AdaptConfig, run_adaptation

TINY = {
    "learning_starts": 40,
    "net_arch": [16, 16],
    "buffer_size": 2000,
    "batch_size": 16,
    "max_episode_steps": 40,
}
SCRIPT = """
import sys
from pathlib import Path
from surmount.experiments.harness import AdaptConfig, run_adaptation
cfg = AdaptConfig(novelty="Elevated", agent="sac", seed=4, max_steps=240, eval_every=80, eval_episodes=1, agent_params={tiny})
run_adaptation(cfg, Path(sys.argv[1]), progress=False)
""".replace("{tiny}", repr(TINY))


def rows(run: Path) -> list[dict]:
    with open(run / "results.csv") as f:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]


@pytest.mark.integration
def test_sigkill_and_resume_gives_the_same_evaluations(tmp_path):
    script = tmp_path / "run.py"
    script.write_text(SCRIPT)
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    subprocess.run(
        [sys.executable, str(script), str(tmp_path / "a")], check=True, env=env, capture_output=True
    )
    proc = subprocess.Popen(
        [sys.executable, str(script), str(tmp_path / "b")],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    marker = tmp_path / "b" / "checkpoints" / "latest" / "harness.json"
    deadline = time.time() + 300
    while not marker.exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.1)
    assert marker.exists(), "no checkpoint was written"
    time.sleep(1.0)  # mid-way through the next training slice
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not (tmp_path / "b" / "summary.json").exists()
    subprocess.run(
        [sys.executable, str(script), str(tmp_path / "b")], check=True, env=env, capture_output=True
    )
    a, b = rows(tmp_path / "a"), rows(tmp_path / "b")
    assert [r["steps"] for r in a] == ["0", "80", "160", "240"]
    assert a == b
    events = (tmp_path / "b" / "events.jsonl").read_text()
    assert '"resumed"' in events and '"impasse"' in events


@pytest.mark.integration
def test_outputs_of_a_run(tmp_path, monkeypatch):
    from surmount.experiments import harness

    monkeypatch.setattr(harness, "PROGRESS_EVERY_STEPS", 50)
    cfg = AdaptConfig(
        novelty="Door", agent="rapid", seed=1, max_steps=80, eval_every=80, eval_episodes=1, agent_params=TINY
    )
    summary = run_adaptation(cfg, tmp_path / "r", progress=False)
    out = tmp_path / "r"
    progress = json.loads((out / "progress.json").read_text())
    assert progress["steps"] == 50 and progress["max_steps"] == 80 and progress["last_success"] == 0.0
    for name in (
        "results.csv",
        "summary.json",
        "config.yaml",
        "meta.json",
        "events.jsonl",
        "tensorboard",
        "checkpoints",
        "executor",
    ):
        assert (out / name).exists(), name
    assert set(summary) >= {
        "T_adapt",
        "success_post",
        "converged",
        "steps",
        "wall_s",
        "agent",
        "novelty",
        "seed",
    }
    assert summary["T_adapt"] == 80 and summary["converged"] is False and summary["operator"] == "move"
    with open(out / "results.csv") as f:
        header = f.readline().strip().split(",")
    assert header == [
        "steps",
        "success_rate",
        "operator_success_rate",
        "mean_reward",
        "mean_episode_length",
        "wall_s",
    ]
    meta = json.loads((out / "meta.json").read_text())
    assert meta["packages"]["stable-baselines3"] == "2.9.2" and "git_commit" in meta
    # a finished run is not re-run
    t = time.time()
    assert run_adaptation(cfg, out, progress=False) == summary and time.time() - t < 5
    # `surmount run --executor` puts the learned executor in the library, ahead of the scripted one
    from surmount.cli.main import main

    argv = ["run", "--novelty", "Door", "--executor", str(out / "executor"), "--episodes", "1"]
    assert main([*argv, "--out", str(tmp_path / "replay"), "--quiet"]) == 0
    events = [json.loads(line) for line in (tmp_path / "replay" / "events.jsonl").read_text().splitlines()]
    moves = [e for e in events if e["event"] == "operator_start" and e["operator"].startswith("(move")]
    assert moves[0]["candidates"][0] == "move/rapid/Door"
    assert any(e["event"] == "executor" and e["executor"] == "move/rapid/Door" for e in events)
    # another config in the same directory is refused
    with pytest.raises(ConfigError, match="different config"):
        run_adaptation(
            AdaptConfig(
                novelty="Door",
                agent="rapid",
                seed=2,
                max_steps=80,
                eval_every=80,
                eval_episodes=1,
                agent_params=TINY,
            ),
            out,
            progress=False,
        )


def test_bad_configs_are_rejected_before_anything_is_written(tmp_path):
    with pytest.raises(ValidationError, match="eval_every must be > 0"):
        AdaptConfig(eval_every=0)
    with pytest.raises(
        ConfigError, match="unknown key 'agent_params.learning_rat'; did you mean 'learning_rate'"
    ):
        run_adaptation(AdaptConfig(agent_params={"learning_rat": 1.0}), tmp_path / "x", progress=False)
    from surmount.errors import UnknownNameError

    with pytest.raises(UnknownNameError, match="did you mean 'hygoal'"):
        run_adaptation(AdaptConfig(agent="hygoa"), tmp_path / "x", progress=False)
    with pytest.raises(ValidationError, match="learning_starts .* must exceed max_episode_steps"):
        run_adaptation(
            AdaptConfig(agent="hygoal", agent_params={"learning_starts": 100}), tmp_path / "x", progress=False
        )
    assert not (tmp_path / "x").exists()


def test_a_run_saved_before_a_config_field_existed_still_resumes(tmp_path):
    # A field added to AdaptConfig after a run started (``transfer`` was) takes its default, so the
    # old run directory resumes instead of being refused as "a different config".
    import yaml

    from surmount.config import to_dict

    cfg = AdaptConfig(novelty="Door", agent="sac", seed=1, max_steps=80, eval_every=80, eval_episodes=1)
    out = tmp_path / "old"
    out.mkdir()
    saved = to_dict(cfg)
    del saved["transfer"]
    (out / "config.yaml").write_text(yaml.safe_dump(saved))
    summary = {"T_adapt": 80, "success_post": 0.0, "converged": False}
    (out / "summary.json").write_text(json.dumps(summary))
    assert run_adaptation(cfg, out, progress=False) == summary
    # a real difference is still refused
    saved["seed"] = 2
    (out / "config.yaml").write_text(yaml.safe_dump(saved))
    with pytest.raises(ConfigError, match="seed: 2 there, 1 now"):
        run_adaptation(cfg, out, progress=False)
