"""What a new user hits (issue 13): each bad input is one line on stderr, exit 2, no traceback,
nothing written; and the small things every command shows."""

import subprocess
import sys

import pytest

from surmount.cli.main import build_parser, main


def one_line_error(capsys, argv, message):
    code = main(list(argv))
    err = capsys.readouterr().err
    assert code == 2, err
    assert message in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1, err
    return err


@pytest.mark.parametrize(
    "argv,message",
    [
        (
            ["--novelty", "Door", "--inject-at", "99", "--episodes", "2"],
            "--inject-at 99 is at or past the last",
        ),
        (
            ["--novelty", "Door", "--inject-at", "2", "--episodes", "2"],
            "--inject-at 2 is at or past the last",
        ),
    ],
)
def test_run_refuses_an_injection_at_or_past_the_last_episode(capsys, tmp_path, argv, message):
    out = tmp_path / "o"
    one_line_error(capsys, ["run", *argv, "--out", str(out)], message)
    assert not out.exists()


def test_summary_printer_takes_a_run_without_post_novelty_episodes(capsys, tmp_path):
    from surmount.cli.run import print_summary

    summary = {"env": "PickPlaceCan", "novelty": "Door", "inject_at": 99, "episodes": 2, "successes": 2}
    summary |= {"success_rate": 1.0, "success_rate_pre": 1.0, "success_rate_post": None}
    summary |= {"impasses": {}, "impasse_rate": {}, "steps": 10, "mean_steps": 5.0, "wall_s": 1.0}
    print_summary(summary, tmp_path)  # the summary.json of the old behaviour: no TypeError
    assert "before/after  1.00 / -" in capsys.readouterr().out


@pytest.mark.parametrize("command", [["adapt", "--novelty", "Door"], ["sweep", "SWEEP"]])
def test_out_that_is_a_file_is_one_line(capsys, tmp_path, command):
    sweep = tmp_path / "s.yaml"
    sweep.write_text("agents: [sac]\nnovelties: [Door]\nseeds: [0]\n")
    out = tmp_path / "file"
    out.write_text("mine\n")
    argv = [str(sweep) if a == "SWEEP" else a for a in command]
    one_line_error(capsys, [*argv, "--out", str(out)], f"--out {out} exists and is not a directory")
    assert out.read_text() == "mine\n"


@pytest.mark.parametrize("text", ["", "# a comment and nothing else\n", "{}\n"])
def test_an_empty_sweep_file_is_an_error(capsys, tmp_path, text):
    sweep = tmp_path / "s.yaml"
    sweep.write_text(text)
    out = tmp_path / "o"
    one_line_error(capsys, ["sweep", str(sweep), "--out", str(out)], "the sweep file is empty")
    assert not out.exists()


def test_sweep_workers_below_one_is_refused_before_anything_is_written(capsys, tmp_path):
    sweep = tmp_path / "s.yaml"
    sweep.write_text("agents: [sac]\nnovelties: [Door]\nseeds: [0]\n")
    out = tmp_path / "o"
    one_line_error(
        capsys, ["sweep", str(sweep), "--out", str(out), "--workers", "0"], "--workers must be >= 1"
    )
    assert not out.exists()


def test_set_takes_several_pairs_after_one_flag(capsys, tmp_path):
    args = build_parser().parse_args(["adapt", "--novelty", "Door", "--set", "a=1", "b=2", "--set", "c=3"])
    assert args.set == ["a=1", "b=2", "c=3"]
    # both pairs reach the validation: the second one's typo is the one reported
    out = tmp_path / "o"
    argv = [
        "adapt",
        "--novelty",
        "Door",
        "--agent",
        "sac",
        "--set",
        "learning_starts=5",
        "gama=0.9",
        "--out",
        str(out),
    ]
    one_line_error(capsys, argv, "did you mean 'gamma'")
    assert not out.exists()


@pytest.mark.integration
def test_a_robot_that_cannot_work_is_refused_in_one_line_and_robosuite_is_quiet(tmp_path):
    out = tmp_path / "o"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "surmount.cli",
            "run",
            "--robot",
            "Jaco",
            "--episodes",
            "1",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 2, r.stderr
    # exactly one line: robosuite's five start-up warnings (macro file, robosuite_models, mink) are gone
    assert r.stderr.strip().splitlines() == [
        "surmount run: error: robot Jaco is not offered: its gripper JacoThreeFingerGripper has three "
        "fingers, and the detector and the scripted executors need a parallel two-finger gripper; "
        "choices: Kinova3, Panda, Sawyer, IIWA, UR5e"
    ]
    assert not out.exists()


def test_robosuite_start_up_warnings_are_filtered_and_others_pass():
    import logging

    from surmount.envs.pickplace.robosuite_log import LOGGER, StartupNoiseFilter

    noise = StartupNoiseFilter()

    def record(msg):
        return logging.LogRecord(LOGGER, logging.WARNING, "x", 1, msg, None, None)

    for msg in (
        "No private macro file found!",
        "It is recommended to use a private macro file",
        "To setup, run: python /x/setup_macros.py",
        "Could not import robosuite_models. Some robots may not be available.",
        "Could not load the mink-based whole-body IK.",
    ):
        assert not noise.filter(record(msg))
    assert noise.filter(record("Cannot place all objects"))
    assert any(isinstance(f, StartupNoiseFilter) for f in logging.getLogger(LOGGER).filters)


@pytest.mark.parametrize(
    "extra,message",
    [
        (["--agent", "skill"], "family PickPlaceCan has no skill options"),
        (["--agent", "hierarchy"], "family PickPlaceCan has no skill options"),  # Door is local
        (["--agent", "hierarchy", "--set", "locality=nowhere"], "unknown locality 'nowhere'"),
        (
            ["--agent", "hierarchy", "--set", "escalate_after=0"],
            "escalate_after must be >= 1 skill steps, got 0",
        ),
        (["--agent", "hierarchy", "--set", "escalate_on=there"], "unknown escalate_on 'there'"),
        (  # a skill first: the family needs skill options, whatever the control
            ["--agent", "hierarchy", "--set", "locality=escalate"],
            "family PickPlaceCan has no skill options",
        ),
        (["--agent", "sac", "--set", "start=nowhere"], "unknown start 'nowhere'"),
        (["--agent", "sac", "--set", "device=gpu"], "unknown device 'gpu'"),
        (["--agent", "hierarchy", "--set", "control.operators=all"], "unknown operators 'all'"),
        (["--agent", "hierarchy", "--set", "control_learner=ppo"], "unknown control_learner 'ppo'"),
        (["--agent", "residual", "--set", "correction=gains"], "unknown correction 'gains'"),
        (
            ["--agent", "residual", "--set", "correction=parameters"],
            "family PickPlaceCan has none (its parametrised executors: drop, move, pick); use correction=action",
        ),
        (["--agent", "hierarchy", "--set", "control.correction=gains"], "unknown correction 'gains'"),
        (["--agent", "hierarchy", "--set", "control.gamma=1.5"], "gamma must be in (0, 1], got 1.5"),
        (["--agent", "sac", "--set", "gamma=0"], "gamma must be in (0, 1], got 0"),
        (
            ["--agent", "hierarchy", "--set", "locality=global", "control.correction=parameters"],
            "needs parametrised executors whose policies have retune(params)",
        ),
        pytest.param(
            ["--agent", "sac", "--set", "device=cuda"],
            "device=cuda: this machine has no CUDA GPU",
            marks=pytest.mark.skipif(__import__("torch").cuda.is_available(), reason="a CUDA GPU is here"),
        ),
        pytest.param(  # an agent with checks of its own keeps the SB3 agents' check
            ["--agent", "residual", "--set", "device=cuda"],
            "device=cuda: this machine has no CUDA GPU",
            marks=pytest.mark.skipif(__import__("torch").cuda.is_available(), reason="a CUDA GPU is here"),
        ),
    ],
)
def test_a_learner_the_family_cannot_serve_is_refused_before_anything_is_written(
    capsys, tmp_path, extra, message
):
    out = tmp_path / "o"
    one_line_error(
        capsys, ["adapt", "--novelty", "Door", *extra, "--max-steps", "10", "--out", str(out)], message
    )
    assert not out.exists()


def test_a_parameter_the_driving_control_cannot_set_is_refused_before_anything_is_written(capsys, tmp_path):
    out = tmp_path / "o"
    one_line_error(
        capsys,
        [
            "adapt",
            "--env",
            "Driving",
            "--novelty",
            "Ice",
            "--agent",
            "hierarchy",
            "--set",
            "control.tune=[steer]",
        ]
        + ["--out", str(out)],
        "tune: family Driving has no numeric parameter 'steer'; accepted: approach_m",
    )
    assert not out.exists()


UNWRITABLE = pytest.mark.skipif(not __import__("os").path.isdir("/proc"), reason="no /proc here")


@pytest.mark.parametrize(
    "command",
    [
        pytest.param(["plot", "RUNS", "--out", "/proc/curves.png"], marks=UNWRITABLE),
        pytest.param(["render", "--out", "/proc/x.png"], marks=UNWRITABLE),
        ["plot", "RUNS", "--out", "FILE/curves.png"],
        ["render", "--out", "FILE/x.png"],
    ],
)
def test_an_output_file_that_cannot_be_written_is_refused_before_the_work(capsys, tmp_path, command):
    (tmp_path / "file").write_text("mine\n")
    argv = [
        a.replace("RUNS", str(tmp_path / "runs")).replace("FILE", str(tmp_path / "file")) for a in command
    ]
    err = one_line_error(capsys, argv, "--out ")
    assert "cannot create a file in /proc" in err or "file is not a directory" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]


def test_plot_into_a_directory_says_it_is_one(capsys, tmp_path):
    one_line_error(
        capsys, ["plot", str(tmp_path), "--out", str(tmp_path)], "is a directory; give a file path"
    )


def test_render_refuses_a_size_below_one_pixel(capsys, tmp_path):
    out = tmp_path / "x.png"
    one_line_error(
        capsys, ["render", "--size", "0", "-5", "--out", str(out)], "--size takes a width and a height"
    )
    assert not out.exists()


@pytest.mark.parametrize(
    "argv,flag",
    [
        (["render", "--env", "Driving", "--camera", "frontview", "--out", "OUT.png"], "--camera"),
        (["run", "--env", "Driving", "--robot", "Panda", "--out", "OUT"], "--robot"),
        (["adapt", "--env", "Driving", "--novelty", "Ice", "--robot", "Panda", "--out", "OUT"], "--robot"),
        (["sequence", "--env", "Driving", "--camera", "frontview", "--out", "OUT"], "--camera"),
    ],
)
def test_an_option_of_another_family_is_said_not_to_apply(capsys, tmp_path, argv, flag):
    out = tmp_path / "o"
    argv = [a.replace("OUT", str(out)) for a in argv]
    err = one_line_error(capsys, argv, f"{flag} does not apply to family Driving")
    assert "world." not in err
    assert not list(tmp_path.iterdir())


def test_set_with_a_dotted_key_sets_a_key_of_a_nested_mapping():
    from surmount.cli.settings import merge_settings
    from surmount.cli.settings import set_overrides as _overrides

    dotted = _overrides(["residual_sac.gamma=0.9", "residual_sac.tau=0.01", "gamma=0.5"])
    assert dotted == {"residual_sac": {"gamma": 0.9, "tau": 0.01}, "gamma": 0.5}
    braces = _overrides(["residual_sac={gamma: 0.9}", "residual_sac.tau=0.01"])
    assert braces == {"residual_sac": {"gamma": 0.9, "tau": 0.01}}
    from_file = {"residual_sac": {"gamma": 0.5, "buffer_size": 100}}
    assert merge_settings(from_file, _overrides(["residual_sac.gamma=0.9"])) == {
        "residual_sac": {"gamma": 0.9, "buffer_size": 100}
    }
    from surmount.errors import ConfigError

    with pytest.raises(ConfigError, match="--set a is given both as a value and as a mapping"):
        _overrides(["a=1", "a.b=2"])
    with pytest.raises(ConfigError, match="--set takes KEY=VALUE"):
        _overrides(["a..b=2"])


@pytest.mark.parametrize(
    "pair,message",
    [
        ("residual_sac.gama=0.9", "unknown key 'agent_params.residual_sac.gama'; did you mean 'gamma'"),
        ("residual_sac.gamma=1.5", "gamma must be in (0, 1], got 1.5"),  # reached the nested config
    ],
)
def test_adapt_takes_a_dotted_set_for_a_nested_hyper_parameter(capsys, tmp_path, pair, message):
    out = tmp_path / "o"
    one_line_error(capsys, ["adapt", "--novelty", "Door", "--set", pair, "--out", str(out)], message)
    assert not out.exists()


@pytest.mark.parametrize(
    "argv,message",
    [
        (["run", "--novelty", "", "--episodes", "1", "--out", "OUT"], "--novelty '' names no novelty"),
        (["run", "--novelty", " ", "--episodes", "1", "--out", "OUT"], "--novelty ' ' names no novelty"),
        (["render", "--novelty", "", "--out", "OUT.png"], "empty novelty spec ''"),
        (["adapt", "--novelty", "", "--out", "OUT"], "empty novelty spec ''"),
    ],
)
def test_an_empty_novelty_is_refused_not_read_as_none(capsys, tmp_path, argv, message):
    out = tmp_path / "o"
    one_line_error(capsys, [a.replace("OUT", str(out)) for a in argv], message)
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize(
    "argv,message",
    [
        (["plan", "DIR", "DIR"], "DIR: is a directory, not a file"),
        (["learn-operators", "DIR", "--out", "OUT.pddl"], "DIR: is a directory, not a file"),
        (["run", "--config", "DIR", "--out", "OUT"], "config file DIR is a directory; give a YAML file"),
        (
            ["adapt", "--novelty", "Door", "--agent-config", "DIR", "--out", "OUT"],
            "config file DIR is a directory",
        ),
        (["sweep", "DIR", "--out", "OUT"], "config file DIR is a directory"),
        (["--plugin", "DIR", "novelties"], "cannot import plugin 'DIR': it is a directory, not a .py file"),
    ],
)
def test_a_directory_where_a_file_is_expected_is_said_to_be_one(capsys, tmp_path, argv, message):
    folder, out = tmp_path / "folder", tmp_path / "o"
    folder.mkdir()
    err = one_line_error(
        capsys,
        [a.replace("DIR", str(folder)).replace("OUT", str(out)) for a in argv],
        message.replace("DIR", str(folder)),
    )
    assert "no such" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["folder"]


def test_novelties_say_what_each_breaks_and_that_the_locality_label_is_the_papers(capsys):
    assert main(["novelties"]) == 0
    out = capsys.readouterr().out
    assert "?" not in out
    mist = next(line for line in out.splitlines() if line.strip().startswith("Mist"))
    assert mist.endswith("[global; breaks no operator alone (composed only)]")
    note = out.strip().splitlines()[-1]  # the label is the paper's; the unified agent finds its own
    assert (
        note.startswith("[local]/[global] is the paper's given label") and "unified agent classifies" in note
    )


def test_a_novelty_that_declares_nothing_it_breaks_is_listed_as_not_declared(capsys):
    from surmount.novelties import NOVELTIES, Novelty, register_novelty

    before = NOVELTIES.snapshot()
    try:

        @register_novelty("Undeclared", "a plug-in's novelty", family="PickPlaceCan")
        class Undeclared(Novelty):
            def _apply(self, world): ...

            def _revert(self, world): ...

        assert main(["novelties"]) == 0
    finally:
        NOVELTIES.restore(before)
    line = next(x for x in capsys.readouterr().out.splitlines() if "Undeclared" in x)
    assert line.endswith("[local; breaks: not declared]")


def test_every_command_has_a_description_in_its_help():
    parser = build_parser()
    commands = parser._subparsers._group_actions[0].choices  # type: ignore[union-attr]
    missing = [name for name, sub in commands.items() if not sub.description]
    assert not missing, f"no description= for: {', '.join(missing)}"


@pytest.mark.parametrize("command", [["run"], ["adapt", "--novelty", "Door"], ["render"]])
def test_an_unknown_object_is_one_line_with_the_choices(capsys, tmp_path, command):
    out = tmp_path / ("o.png" if command == ["render"] else "o")
    err = one_line_error(capsys, [*command, "--object", "box", "--out", str(out)], "unknown object 'box'")
    assert "Known: bread, can, cereal, milk" in err
    assert not out.exists()
