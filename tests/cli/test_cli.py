"""The command line: outputs and bad-input answers (exit 2, one line, no traceback)."""

import json
import subprocess
import sys

import pytest

from surmount.cli.main import main
from tests.conftest import IPC, PICKPLACE_DIR


def run_cli(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_plan_prints_pddl_actions(capsys):
    code, out, _ = run_cli(
        capsys, "plan", str(PICKPLACE_DIR / "domain.pddl"), str(PICKPLACE_DIR / "problem.pddl")
    )
    assert code == 0
    assert out.splitlines() == [
        "(pick can pick gripper)",
        "(move pick drop gripper)",
        "(drop can drop gripper)",
    ]


@pytest.mark.integration
def test_plan_with_fast_downward(capsys):
    code, out, _ = run_cli(
        capsys,
        "plan",
        str(IPC / "depot" / "domain.pddl"),
        str(IPC / "depot" / "p01.pddl"),
        "--planner",
        "fast-downward",
    )
    assert code == 0 and len(out.splitlines()) >= 5


def test_plan_unsolvable_exits_1(capsys, tmp_path):
    problem = tmp_path / "p.pddl"
    problem.write_text("(define (problem x) (:domain pickplace) (:init (at can pick)) (:goal (at can drop)))")
    code, out, _ = run_cli(capsys, "plan", str(PICKPLACE_DIR / "domain.pddl"), str(problem))
    assert code == 1 and out.strip() == "unsolvable"


def test_plan_malformed_file_exits_2(capsys, tmp_path):
    bad = tmp_path / "bad.pddl"
    bad.write_text("(define (domain x)\n (:predicates (p))\n (:action a :parameters () :effect (and (p)))\n")
    code, out, err = run_cli(capsys, "plan", str(bad), str(PICKPLACE_DIR / "problem.pddl"))
    assert code == 2 and f"{bad}:" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize(
    "argv,message",
    [
        (["run", "--env", "PickPlaceCann", "--episodes", "1"], "did you mean 'PickPlaceCan'"),
        (["run", "--novelty", "Hol", "--episodes", "1"], "did you mean 'Hole'"),
        (["run", "--episodes", "0"], "--episodes must be > 0"),
        (["run", "--planner", "ff"], "unknown planner 'ff'"),
        (["run", "--robot", "Pandaa"], "did you mean 'Panda'"),
        (["plan", "/nonexistent.pddl", "x.pddl"], "no such file"),
        (
            [
                "plan",
                str(PICKPLACE_DIR / "domain.pddl"),
                str(PICKPLACE_DIR / "problem.pddl"),
                "--planner",
                "pyperplam",
            ],
            "did you mean 'pyperplan'",
        ),
        (["runn"], "did you mean 'run'"),
        (["render", "--camera", "topview", "--out", "x.png"], "unknown camera 'topview'"),
        (["run", "--inject-at", "3"], "--inject-at needs --novelty"),
        (["run", "--executor", "/nonexistent"], "no executor.json there"),
        (["adapt", "--novelty", "Dor"], "did you mean 'Door'"),
        (["adapt", "--novelty", "Door", "--set", "net_arch"], "--set takes KEY=VALUE"),
        (
            ["adapt", "--novelty", "Door", "--agent", "sac", "--set", "learning_start=5"],
            "did you mean 'learning_starts'",
        ),
        (["adapt", "--novelty", "Door", "--eval-every", "-1"], "eval_every must be > 0"),
        (["sequence", "--agent", "hygol"], "did you mean 'hygoal'"),
        (["sequence", "--novelties", "Hole,Elevatd", "--transfer"], "did you mean 'Elevated'"),
        (["sequence", "--max-steps", "0"], "max_steps must be > 0"),
    ],
)
def test_bad_input_exits_2_with_one_line(capsys, tmp_path, argv, message):
    code, _, err = run_cli(
        capsys, *argv, *(["--out", str(tmp_path / "o")] if argv[0] in ("run", "adapt", "sequence") else [])
    )
    assert code == 2
    assert message in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()  # nothing half-written


def test_run_rejects_unknown_config_key(capsys, tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text("episodes: 2\nagent:\n  planer: pyperplan\n")
    code, _, err = run_cli(capsys, "run", "--config", str(cfg), "--out", str(tmp_path / "o"))
    assert code == 2 and "unknown key 'agent.planer'; did you mean 'planner'" in err


def test_listings(capsys):
    code, out, _ = run_cli(capsys, "envs")
    assert code == 0 and "PickPlaceCan" in out and "surmount/PickPlaceCan-v0" in out
    code, out, _ = run_cli(capsys, "novelties")
    assert code == 0 and all(n in out for n in ("Hole", "Elevated", "Obstacle", "Door", "Lightoff"))


@pytest.mark.integration
def test_run_writes_summary_and_resumes(capsys, tmp_path):
    out = tmp_path / "run"
    code, stdout, _ = run_cli(capsys, "run", "--episodes", "1", "--seed", "5", "--out", str(out), "--quiet")
    assert code == 0 and "success rate 1.00" in stdout
    summary = json.loads((out / "summary.json").read_text())
    assert (
        summary["episodes"] == 1
        and summary["successes"] == 1
        and summary["success_rate"] == 1.0
        and summary["impasses"] == {}
    )
    assert (out / "config.yaml").exists() and (out / "events.jsonl").read_text().count('"episode_end"') == 1
    assert "git_commit" in json.loads((out / "meta.json").read_text())  # provenance, as adapt's
    # more episodes: the finished one is kept, one more runs
    code, _, _ = run_cli(capsys, "run", "--episodes", "2", "--seed", "5", "--out", str(out), "--quiet")
    assert code == 0 and json.loads((out / "summary.json").read_text())["episodes"] == 2
    events = [json.loads(line) for line in (out / "events.jsonl").read_text().splitlines()]
    assert sum(e["event"] == "episode_end" for e in events) == 2
    # where the second process's events start (a killed episode's would come again after it)
    assert [e["episode"] for e in events if e["event"] == "restart"] == [1]
    # same again: finished, not re-run
    code, stdout, _ = run_cli(capsys, "run", "--episodes", "2", "--seed", "5", "--out", str(out), "--quiet")
    assert code == 0 and "not re-run" in stdout
    # another config into the same directory is refused
    code, _, err = run_cli(capsys, "run", "--episodes", "2", "--seed", "6", "--out", str(out), "--quiet")
    assert code == 2 and "different config (seed: 5 there, 6 now)" in err


def test_console_script_entry_point():
    r = subprocess.run([sys.executable, "-m", "surmount.cli", "--version"], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.startswith("surmount ")


@pytest.mark.integration
def test_render_writes_an_image(tmp_path):
    import ctypes.util
    import os

    if ctypes.util.find_library("OSMesa") is None:
        pytest.skip("OSMesa is not installed (Debian: libosmesa6); scripts/setup.sh installs it when it can")
    out = tmp_path / "hole.png"
    env = {**os.environ, "MUJOCO_GL": "osmesa"}
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "surmount.cli",
            "render",
            "--novelty",
            "Hole",
            "--size",
            "160",
            "120",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr[-2000:]
    import matplotlib.pyplot as plt

    img = plt.imread(out)
    assert img.shape[:2] == (120, 160) and img[..., :3].std() > 0.05  # a picture, not a blank
    bad = subprocess.run(
        [sys.executable, "-m", "surmount.cli", "render", "--out", str(tmp_path / "x.jpg")],
        capture_output=True,
        text=True,
        env=env,
    )
    assert bad.returncode == 2 and "must be a .png" in bad.stderr


@pytest.mark.integration
def test_render_of_driving_has_the_size_asked_for(tmp_path):
    """``--size`` was ignored on Driving (always 900×900)."""
    pytest.importorskip("metadrive", reason="the driving family needs the 'driving' extra (MetaDrive)")
    out = tmp_path / "town.png"
    argv = ["render", "--env", "Driving", "--novelty", "Obstacle", "--size", "400", "260", "--out", str(out)]
    r = subprocess.run(
        [sys.executable, "-m", "surmount.cli", *argv], capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.startswith(f"wrote {out} (400x260")
    import matplotlib.pyplot as plt

    img = plt.imread(out)
    assert img.shape[:2] == (260, 400) and img[..., :3].std() > 0.05


def test_agents_lists_every_registered_agent_with_its_defaults(capsys):
    from surmount.cli.main import main

    assert main(["agents", "-v"]) == 0
    out = capsys.readouterr().out
    for name in ("unified", "residual", "sac", "hygoal", "hygoal_stored", "her"):
        assert f"  {name} " in out
    assert "her_dones = 'goal'" in out and "search_trials = 60" in out
