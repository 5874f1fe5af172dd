"""``--plugin``: a module name or a ``.py`` path, before or after the command; imported in every
sweep worker (local processes and Ray tasks), with a plug-in written by the test."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from surmount.cli.main import main
from surmount.novelties import NOVELTIES

NARROW = """
from surmount.envs.pickplace.novelties import LayoutNovelty
from surmount.novelties import register_novelty


@register_novelty("{name}", "the drop bin moved 10 cm toward the robot")
class Narrow(LayoutNovelty):
    def change(self, layout):
        x, y, z = layout.bin2_pos
        return layout.replace(bin2_pos=(x - 0.10, y, z))
"""
# A plug-in's novelty for the sweeps: the raised bin of Elevated under another name, so that the
# worker must have imported the plug-in to know it.
WALL = """
from surmount.envs.pickplace.novelties import Elevated
from surmount.novelties import register_novelty


@register_novelty("Wall", "the drop bin raised (a plug-in's novelty)")
class Wall(Elevated):
    pass
"""
TINY = "{learning_starts: 40, net_arch: [16, 16], buffer_size: 2000, batch_size: 16, max_episode_steps: 40}"


@pytest.fixture
def clean_imports():
    """Registry entries and modules added by a test are removed after it."""
    entries, modules = NOVELTIES.snapshot(), set(sys.modules)
    yield
    NOVELTIES.restore(entries)
    for name in set(sys.modules) - modules:
        sys.modules.pop(name)


def write_plugin(directory: Path, module: str, novelty: str) -> Path:
    path = directory / f"{module}.py"
    path.write_text(NARROW.format(name=novelty))
    return path


@pytest.mark.parametrize(
    "argv",
    [
        ["--plugin", "PATH", "novelties"],  # a path, before the command
        ["novelties", "--plugin", "PATH"],  # after it
        ["novelties", "--plugin=PATH"],
    ],
)
def test_plugin_by_path_before_or_after_the_command(tmp_path, capsys, clean_imports, argv):
    path = write_plugin(tmp_path, "by_path_plugin", "NarrowByPath")
    assert main([str(path) if a == "PATH" else a.replace("PATH", str(path)) for a in argv]) == 0
    assert "NarrowByPath" in capsys.readouterr().out


def test_plugin_by_module_name_in_the_current_directory(tmp_path, capsys, clean_imports, monkeypatch):
    write_plugin(tmp_path, "cwd_plugin", "NarrowInCwd")
    monkeypatch.chdir(tmp_path)  # not on sys.path, no PYTHONPATH
    assert main(["novelties", "--plugin", "cwd_plugin"]) == 0
    assert "NarrowInCwd" in capsys.readouterr().out


def test_plugin_relative_path_and_a_novelty_it_registers_are_accepted(
    tmp_path, capsys, clean_imports, monkeypatch
):
    write_plugin(tmp_path, "rel_plugin", "NarrowRel")
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "o"
    # the novelty name is known to validation; the run itself is cut short by a bad --inject-at
    argv = ["--plugin", "./rel_plugin.py", "--novelty", "NarrowRel", "--episodes", "1", "--inject-at", "1"]
    code = main(["run", *argv, "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and "--inject-at 1 is at or past the last episode" in err and not out.exists()


@pytest.mark.parametrize(
    "plugin,message",
    [
        ("nosuchmodule", "cannot import plugin module 'nosuchmodule': No module named 'nosuchmodule'"),
        ("./nosuchfile.py", "no such .py file"),
        ("BROKEN", "plugin "),
    ],
)
def test_a_bad_plugin_is_one_line_that_says_what_is_accepted(
    tmp_path, capsys, clean_imports, plugin, message
):
    broken = tmp_path / "broken_plugin.py"
    broken.write_text("raise RuntimeError('boom')\n")
    code = main(["novelties", "--plugin", str(broken) if plugin == "BROKEN" else plugin])
    err = capsys.readouterr().err
    assert code == 2 and message in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    if plugin != "BROKEN":
        assert "--plugin takes a module name" in err
    else:
        assert "RuntimeError: boom" in err


def test_the_plugin_specs_travel_to_a_worker(tmp_path, clean_imports, monkeypatch):
    """What a sweep hands a worker is enough to import the plug-in from another directory."""
    import pickle

    from surmount.plugins import import_plugins, load_plugins

    write_plugin(tmp_path, "travel_plugin", "NarrowTravels")
    monkeypatch.chdir(tmp_path)
    specs = load_plugins(["travel_plugin", "./travel_plugin.py"])
    assert all(s.path and Path(s.path).is_absolute() for s in specs)
    sys.modules.pop("travel_plugin")  # as in a fresh worker process, started elsewhere
    NOVELTIES.unregister("NarrowTravels")
    monkeypatch.chdir("/")
    import_plugins(pickle.loads(pickle.dumps(specs[:1])))
    assert "NarrowTravels" in NOVELTIES


def sweep_file(tmp_path: Path, name: str) -> Path:
    path = tmp_path / "sweep.yaml"
    path.write_text(
        f"name: {name}\nagents: [sac]\nnovelties: [Wall]\nseeds: [0, 1]\nmax_steps: 80\neval_every: 80\n"
        f"eval_episodes: 1\nagent_params: {TINY}\n"
    )
    return path


def assert_sweep_finished(r: subprocess.CompletedProcess, out: Path) -> None:
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "unknown novelty" not in r.stdout + r.stderr
    for seed in (0, 1):
        summary = json.loads((out / f"sac__Wall__seed{seed}" / "summary.json").read_text())
        assert summary["steps"] == 80
    assert "2/2 runs finished" in r.stdout


@pytest.mark.integration
def test_a_plugin_reaches_two_local_sweep_workers(tmp_path):
    (tmp_path / "wall_plugin.py").write_text(WALL)
    out = tmp_path / "out"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    r = subprocess.run(
        [sys.executable, "-m", "surmount.cli", "sweep", str(sweep_file(tmp_path, "local-plugin"))]
        + ["--plugin", "./wall_plugin.py", "--out", str(out), "--workers", "2"],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=1500,
    )
    assert_sweep_finished(r, out)
    assert "with 2 local worker(s)" in r.stdout


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.slow  # 1-3 min: a Ray head's start; the default run's Ray sweep test covers Ray itself
def test_a_plugin_reaches_ray_tasks_on_a_local_head(tmp_path):
    pytest.importorskip("ray")
    (tmp_path / "wall_plugin.py").write_text(WALL)
    ray_bin = Path(sys.executable).parent / "ray"
    port = _free_port()
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0", "OMP_NUM_THREADS": "1"}
    head = [str(ray_bin), "start", "--head", "--node-ip-address=127.0.0.1", f"--port={port}"]
    head += ["--num-cpus=2", "--include-dashboard=false", "--disable-usage-stats"]
    subprocess.run(head, check=True, env=env, capture_output=True, timeout=120)
    try:
        out = tmp_path / "out"
        r = subprocess.run(
            [sys.executable, "-m", "surmount.cli", "--plugin", "wall_plugin", "sweep"]
            + [
                str(sweep_file(tmp_path, "ray-plugin")),
                "--out",
                str(out),
                "--ray-address",
                f"127.0.0.1:{port}",
            ],
            cwd=tmp_path,  # a module in the current directory, not on PYTHONPATH
            env=env,
            capture_output=True,
            text=True,
            timeout=1500,
        )
        assert_sweep_finished(r, out)
    finally:
        subprocess.run([str(ray_bin), "stop", "--force"], env=env, capture_output=True, timeout=120)


# A plug-in novelty that kills the process that applies it, as MetaDrive's engine sometimes does
# (on the fast test family, so that the sweep's other run takes seconds).
CRASH = """
import os
import signal

from surmount.novelties import register_novelty
from tests.families.pointrooms import Gate, register

register()


@register_novelty("Crash", "kills the worker process that applies it")
class Crash(Gate):
    def _apply(self, world):
        os.kill(os.getpid(), signal.SIGSEGV)
"""


@pytest.mark.integration
def test_a_sweep_worker_that_dies_fails_its_run_and_the_others_finish(tmp_path):
    """A dead worker breaks a process pool; the sweep must not hang on it (it did, with
    multiprocessing.Pool), must rerun the runs that the broken pool stopped, and must report
    the run that kills its worker every time as failed."""
    (tmp_path / "crash_plugin.py").write_text(CRASH)
    sweep = tmp_path / "s.yaml"
    sweep.write_text(
        "name: crash\nenv: PointRooms\nagents: [sac]\nnovelties: [Crash, Gate]\nseeds: [0]\n"
        "max_steps: 60\neval_every: 60\neval_episodes: 1\n"
        "agent_params: {learning_starts: 20, net_arch: [16, 16], buffer_size: 500, batch_size: 16, max_episode_steps: 15}\n"
    )
    out = tmp_path / "out"
    root = str(Path(__file__).resolve().parents[2])
    r = subprocess.run(
        [sys.executable, "-m", "surmount.cli", "sweep", str(sweep), "--plugin", "./crash_plugin.py"]
        + ["--out", str(out), "--workers", "2"],
        cwd=tmp_path,
        env={**os.environ, "OMP_NUM_THREADS": "1", "PYTHONPATH": root},
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert "sac__Crash__seed0: FAILED: its worker process died 2 times" in r.stdout, r.stdout + r.stderr
    summary = json.loads((out / "sac__Gate__seed0" / "summary.json").read_text())
    assert summary["steps"] == 60


@pytest.mark.parametrize(
    "body,where,error",
    [
        ("x = 1\n\n\ndef f():\n    raise RuntimeError('boom')\n\n\nf()\n", 5, "RuntimeError: boom"),
        ("import os\nfrom surmount.novelties import NoSuchHelper\n", 2, "ImportError: cannot import name"),
        ("x = 1\ndef f(:\n    pass\n", 2, "SyntaxError"),
    ],
)
@pytest.mark.parametrize("by", ["path", "module"])
def test_a_plugin_that_raises_at_import_names_its_file_and_line(
    tmp_path, capsys, clean_imports, monkeypatch, body, where, error, by
):
    # a module name per case: a folder put on sys.path stays there for the next case
    path = tmp_path / f"raising_plugin_{by}_{where}_{error.split(':')[0].lower()}.py"
    path.write_text(body)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "tracebacklimit", 0, raising=False)  # as a failed pddl parse leaves it
    assert main(["--plugin", str(path) if by == "path" else path.stem, "novelties"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"surmount: error: plugin {path}:{where}: {error}"), err
    assert len(err.strip().splitlines()) == 1
