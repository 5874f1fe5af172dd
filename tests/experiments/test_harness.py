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
from surmount.seeds import training_seed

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
def test_sigkill_and_resume_gives_the_same_evaluations(tmp_path, request):
    script = tmp_path / "run.py"
    script.write_text(SCRIPT)
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    # the uninterrupted run "a" goes on beside the run "b" that is killed (two cores)
    uninterrupted = subprocess.Popen(
        [sys.executable, str(script), str(tmp_path / "a")], env=env, stdout=subprocess.DEVNULL
    )
    request.addfinalizer(uninterrupted.kill)  # nothing left running if the test fails early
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
    assert uninterrupted.wait(timeout=600) == 0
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
    from surmount.config import to_dict

    assert meta["agent_config"] == to_dict(cfg.agent_config())  # every setting, defaults included
    assert meta["agent_config"]["gamma"] == cfg.agent_config().gamma and "gamma" not in cfg.agent_params
    # a finished run is not re-run
    t = time.time()
    assert run_adaptation(cfg, out, progress=False) == summary and time.time() - t < 5
    # `surmount run --executor` puts the learned executor in the library, ahead of the scripted one
    from surmount.cli.main import main

    argv = ["run", "--novelty", "Door", "--executor", str(out / "executor"), "--episodes", "1"]
    assert main([*argv, "--out", str(tmp_path / "replay"), "--quiet"]) == 0
    events = [json.loads(line) for line in (tmp_path / "replay" / "events.jsonl").read_text().splitlines()]
    # named after the run it comes from (`prior_name`): the repairs of several runs share a library
    moves = [e for e in events if e["event"] == "operator_start" and e["operator"].startswith("(move")]
    assert moves[0]["candidates"][0] == "move/rapid/Door@r"
    assert any(e["event"] == "executor" and e["executor"] == "move/rapid/Door@r" for e in events)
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
        run_adaptation(
            AdaptConfig(agent="sac", agent_params={"learning_rat": 1.0}), tmp_path / "x", progress=False
        )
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


# ---------------------------------------------------------------------- the harness's parts


def test_the_protocol_is_embedded_in_every_config_and_passed_on_whole():
    import dataclasses

    from surmount.experiments.protocol import ProtocolConfig
    from surmount.experiments.sequence import SequenceConfig
    from surmount.experiments.sweep import SweepConfig

    protocol = ProtocolConfig(
        max_steps=900, eval_every=300, eval_episodes=3, threshold=0.5, stop_at_convergence=False, eval_seed=7
    )
    names = {f.name for f in dataclasses.fields(ProtocolConfig)}
    for cls in (AdaptConfig, SweepConfig, SequenceConfig):
        assert issubclass(cls, ProtocolConfig) and names <= {f.name for f in dataclasses.fields(cls)}
    sweep = SweepConfig(**protocol.protocol_fields(), agents=("sac", "hygoal"), seeds=(0, 1))
    sequence = SequenceConfig(**protocol.protocol_fields(), novelties=("Hole", "Door"))
    runs = [*sweep.runs(), sequence.run_config("Door", ())]
    assert len(runs) == 5 and all(r.protocol == protocol for r in runs)
    with pytest.raises(ValidationError, match="eval_episodes must be > 0"):
        SweepConfig(eval_episodes=0)


def test_a_sequence_follows_the_family_novelty_order_and_resumes_across_added_fields(tmp_path):
    import yaml

    from surmount.config import to_dict
    from surmount.envs.family import family
    from surmount.experiments.rundir import check_saved_config
    from surmount.experiments.sequence import SequenceConfig

    cfg = SequenceConfig()
    assert tuple(map(str, cfg.novelties)) == tuple(family(cfg.env).novelty_order) and cfg.novelties
    saved = to_dict(cfg)
    del saved["world"], saved["eval_seed"]  # fields a sequence started before them lacks
    (tmp_path / "sequence.yaml").write_text(yaml.safe_dump(saved))
    check_saved_config(tmp_path / "sequence.yaml", cfg, what="sequence")
    with pytest.raises(ConfigError, match="holds a sequence with a different config .agent: 'hygoal' there"):
        check_saved_config(tmp_path / "sequence.yaml", SequenceConfig(agent="sac"), what="sequence")


def test_sequence_uses_only_public_names_of_the_harness():
    import ast

    import surmount.experiments.sequence as sequence

    tree = ast.parse(Path(sequence.__file__).read_text())
    imported = [a.name for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) for a in node.names]
    assert imported and not [n for n in imported if n.startswith("_")]
    private = [
        node.attr
        for node in ast.walk(tree)
        if isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__")
    ]
    assert private == []


def test_scores_use_the_family_reward_constants():
    from surmount.experiments.evaluator import EpisodeOutcome, Evaluation, Scores

    class Rewards:
        success, step = 10.0, -0.5

    outcomes = [
        EpisodeOutcome(True, True, 4, executors=("pick", "repair")),
        EpisodeOutcome(False, True, 6, failed_where_evaluated=True, executors=("pick",)),
        EpisodeOutcome(False, False, 3),
    ]
    scores = Scores.of(outcomes, Rewards())
    # returns: 10 - 0.5 * 3, -0.5 * 6, -0.5 * 3; one of the two failed episodes failed where the
    # evaluated executor applies; each executor counted once per episode it ran in
    assert scores == Scores(
        0.3333, 0.6667, round((8.5 - 3.0 - 1.5) / 3, 2), 4.3, 0.5, (("pick", 2), ("repair", 1))
    )
    assert Evaluation.at(80, scores, 12.345).row() == {
        "steps": 80,
        "success_rate": 0.3333,
        "operator_success_rate": 0.6667,
        "mean_reward": 1.33,
        "mean_episode_length": 4.3,
        "wall_s": 12.3,
    }


def test_a_checkpoint_survives_a_kill_between_its_two_renames(tmp_path):
    from surmount.experiments.checkpointer import Checkpointer

    ckpt = Checkpointer(tmp_path / "checkpoints")
    assert ckpt.latest() is None and ckpt.restore(lambda p: None) is None

    def write(text):
        return lambda folder: (folder.mkdir(parents=True), (folder / "policy.txt").write_text(text))

    ckpt.save(write("one"), {"steps": 1})
    ckpt.save(write("two"), {"steps": 2})
    assert sorted(p.name for p in (tmp_path / "checkpoints").iterdir()) == ["latest"]
    # killed after "latest -> old", before "tmp -> latest"; and a half-written tmp of a later one
    (tmp_path / "checkpoints" / "latest").rename(tmp_path / "checkpoints" / "old")
    (tmp_path / "checkpoints" / "tmp").mkdir()
    read = []
    state = ckpt.restore(lambda folder: read.append((folder / "policy.txt").read_text()))
    assert state == {"steps": 2} and read == ["two"]
    ckpt.save(write("three"), {"steps": 3})
    assert ckpt.restore(lambda folder: None) == {"steps": 3}
    assert sorted(p.name for p in (tmp_path / "checkpoints").iterdir()) == ["latest"]


def test_a_run_directory_claims_refuses_and_reports(tmp_path):
    from surmount.experiments.evaluator import Evaluation
    from surmount.experiments.rundir import RunDir, status

    cfg = AdaptConfig(max_steps=80, eval_every=80, eval_episodes=1)
    run = RunDir(tmp_path / "r")
    assert run.status() == "new"
    assert run.open(cfg) is None and run.status() == "partial"
    assert {"config.yaml", "meta.json"} <= {p.name for p in run.path.iterdir()}
    with pytest.raises(ConfigError, match="different config .seed: 0 there, 1 now"):
        run.open(AdaptConfig(max_steps=80, eval_every=80, eval_episodes=1, seed=1))
    with pytest.raises(ConfigError, match="max_steps 80; to raise it to 160, rerun with --extend"):
        run.open(AdaptConfig(max_steps=160, eval_every=80, eval_episodes=1))
    run.write_results([Evaluation(0, 0.0, 0.0, -40.0, 40.0, 1.0), Evaluation(80, 0.5, 1.0, 480.0, 30.0, 9.0)])
    assert rows(run.path) == [
        {
            "steps": "0",
            "success_rate": "0.0",
            "operator_success_rate": "0.0",
            "mean_reward": "-40.0",
            "mean_episode_length": "40.0",
        },
        {
            "steps": "80",
            "success_rate": "0.5",
            "operator_success_rate": "1.0",
            "mean_reward": "480.0",
            "mean_episode_length": "30.0",
        },
    ]
    run.write_summary({"T_adapt": 80})
    assert status(run.path) == "finished" and run.open(cfg) == {"T_adapt": 80}


@pytest.mark.parametrize("extend", [False, True])
def test_a_larger_cap_on_a_run_that_converged_says_it_converged(tmp_path, extend):
    from surmount.experiments.rundir import RunDir

    run = RunDir(tmp_path / "r")
    run.open(AdaptConfig(max_steps=80, eval_every=40, eval_episodes=1))
    summary = {"T_adapt": 40, "success_post": 0.95, "converged": True}
    run.write_summary(summary)
    with pytest.raises(ConfigError, match="converged at 40 steps .success 0.95.*nothing to extend"):
        run.open(AdaptConfig(max_steps=160, eval_every=40, eval_episodes=1), extend=extend)
    assert run.summary() == summary  # left as it was
    assert run.open(AdaptConfig(max_steps=80, eval_every=40, eval_episodes=1), extend=extend) == summary


def test_progress_is_written_every_n_steps_of_a_training_slice(tmp_path):
    from surmount.experiments.progress import Progress

    progress = Progress(tmp_path / "progress.json", 1000, "test", every_steps=100, bar=False)
    callback = progress.callback()
    for step in range(1, 100):
        assert callback(step, {}) is True
    assert not (tmp_path / "progress.json").exists()
    callback(100, {})
    first = json.loads((tmp_path / "progress.json").read_text())
    assert first["steps"] == 100 and first["max_steps"] == 1000 and first["last_success"] is None
    progress.evaluated(0.25)
    callback = progress.callback(100)  # the next slice counts from where the last one ended
    for step in range(101, 201):
        callback(step, {})
    second = json.loads((tmp_path / "progress.json").read_text())
    assert second["steps"] == 200 and second["last_success"] == 0.25
    progress.close()


def test_progress_follows_steps_when_the_agent_reports_once_an_episode(tmp_path):
    """The unified agent calls back once an episode, a few hundred steps apart: the bar moves."""
    from surmount.experiments.progress import Progress

    progress = Progress(tmp_path / "progress.json", 3000, "test", every_steps=500, bar=False)
    callback = progress.callback(0)
    for step in (230, 470, 720):
        callback(step, {})
    assert json.loads((tmp_path / "progress.json").read_text())["steps"] == 720
    progress.close()


def test_a_lent_world_passes_everything_through_but_close():
    from types import SimpleNamespace

    from surmount.world import LentWorld

    closed = []
    world = SimpleNamespace(steps=3, close=lambda: closed.append(1), reset=lambda seed: seed * 2)
    lent = LentWorld(world)
    assert lent.steps == 3 and lent.reset(4) == 8
    lent.gate = True
    assert world.gate is True
    lent.close()
    assert closed == []


def test_an_agent_that_takes_no_step_stops_the_run_instead_of_evaluating_forever(tmp_path, monkeypatch):
    """A slice without an environment step is evaluated again and again otherwise (seen on
    Driving, when the unified agent's trials could not start: every one was NOT_APPLICABLE)."""
    from surmount.experiments import harness
    from surmount.learning.agents.sb3 import SB3Agent
    from tests.families.pointrooms import register

    register()
    monkeypatch.setattr(SB3Agent, "learn", lambda self, steps, callback=None: None)
    cfg = AdaptConfig(
        env="PointRooms",
        novelty="Gate",
        agent="sac",
        max_steps=500,
        eval_every=100,
        eval_episodes=1,
        agent_params=TINY,
    )
    with pytest.raises(RuntimeError, match=f"no environment step in {harness.STALL_SLICES} learning slices"):
        run_adaptation(cfg, tmp_path / "run", progress=False)
    with open(tmp_path / "run" / "results.csv") as f:
        assert (
            len(list(csv.DictReader(f))) == harness.STALL_SLICES
        )  # the first evaluation, then the stalls before the last


@pytest.mark.parametrize("passing", [2, 99])
def test_meet_novelty_runs_more_episodes_until_one_ends_in_an_impasse(monkeypatch, passing):
    """A novelty that breaks only some tasks (a short drive on ice may pass) is met on a later
    episode instead of being reported as no impasse; the seeds are fixed, so a resume meets it again."""
    from surmount.agent import EventLog, PlanningAgent
    from surmount.experiments import harness
    from surmount.experiments.evaluator import Evaluator
    from tests.families.pointrooms import register

    register()
    seeds: list[int] = []
    real = PlanningAgent.run_episode

    def run_episode(self, episode, seed=None):
        seeds.append(seed)
        result = real(self, episode, seed=seed)
        if len(seeds) <= passing:  # pretend this task passed the novelty
            result.impasses.clear()
            result.success = True
        return result

    monkeypatch.setattr(PlanningAgent, "run_episode", run_episode)
    with Evaluator(AdaptConfig(env="PointRooms", novelty="Gate", seed=3).evaluation_spec()) as ev:
        impasse = harness.meet_novelty(ev, EventLog(None), "Gate", 3)
    if passing < harness.MEET_ATTEMPTS:
        assert impasse is not None and impasse.operator.name == "move"
        assert seeds == [training_seed(3, "meet", k) for k in range(passing + 1)]
    else:
        assert impasse is None and len(seeds) == harness.MEET_ATTEMPTS


def test_a_run_with_no_impasse_reports_its_wall_time(tmp_path, monkeypatch):
    """The summary's wall_s counts the meeting and the evaluation (it said 0.0 after 26 s)."""
    from surmount.experiments import harness
    from tests.families.pointrooms import register

    register()

    def meet_nothing(*args, **kwargs):
        time.sleep(0.3)  # the pre-novelty agent's episodes
        return None

    monkeypatch.setattr(harness, "meet_novelty", meet_nothing)
    cfg = AdaptConfig(env="PointRooms", novelty="Gate", agent="sac", eval_episodes=1, agent_params=TINY)
    summary = run_adaptation(cfg, tmp_path / "run", progress=False)
    assert summary["operator"] is None and summary["wall_s"] >= 0.3


def test_a_library_below_the_threshold_without_an_impasse_meets_the_novelty_on_more_tasks(
    tmp_path, monkeypatch
):
    """A carried repair that passed the first meeting episodes but fails on some evaluation tasks
    is not reported as "nothing to learn": the run meets the novelty on more tasks first (issue 36)."""
    from surmount.experiments import harness
    from tests.families.pointrooms import register

    register()
    calls: list[range] = []

    def meet_nothing(
        evaluator, events, novelty, seed, transitions=None, attempts=range(harness.MEET_ATTEMPTS)
    ):
        calls.append(attempts)
        return None

    monkeypatch.setattr(harness, "meet_novelty", meet_nothing)
    cfg = AdaptConfig(env="PointRooms", novelty="Gate", agent="sac", eval_episodes=2, agent_params=TINY)
    summary = run_adaptation(cfg, tmp_path / "run", progress=False)
    assert summary["success_post"] < cfg.threshold  # the pre-novelty library under the gate
    assert calls == [range(harness.MEET_ATTEMPTS), range(harness.MEET_ATTEMPTS, harness.MEET_MORE)]
    events = [
        json.loads(line)["event"] for line in (tmp_path / "run" / "events.jsonl").read_text().splitlines()
    ]
    assert "below_threshold_without_impasse" in events and events[-1] == "no_impasse"


def test_a_restart_before_the_first_checkpoint_marks_where_its_events_start(tmp_path, monkeypatch):
    """A killed run that goes on meets the novelty again: a ``restart`` event says that the events
    after it (the meeting, the step-0 evaluation) come again, and whether a checkpoint was kept."""
    from surmount.experiments import harness
    from tests.families.pointrooms import register

    register()

    def killed(self, impasse):
        raise KeyboardInterrupt  # the kill, after the meeting and before any checkpoint

    monkeypatch.setattr(harness._Adaptation, "_make_agent", killed)
    cfg = AdaptConfig(env="PointRooms", novelty="Gate", agent="sac", eval_episodes=1, agent_params=TINY)
    for _ in range(2):
        with pytest.raises(KeyboardInterrupt):
            run_adaptation(cfg, tmp_path / "run", progress=False)
    events = [json.loads(line) for line in (tmp_path / "run" / "events.jsonl").read_text().splitlines()]
    kinds = [e["event"] for e in events]
    assert kinds.count("meet_novelty") == 2 and kinds.count("restart") == 1
    restart = kinds.index("restart")
    assert kinds.index("meet_novelty") < restart < len(kinds) - 1 - kinds[::-1].index("meet_novelty")
    assert events[restart]["checkpoint"] is False
