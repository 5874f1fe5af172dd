"""Sweep files, Table I and learning curves on fixture run directories, and a sweep on Ray."""

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from surmount.errors import ConfigError, ValidationError
from surmount.experiments.results import load_runs, plot, table
from surmount.experiments.sweep import load_sweep

REPO = Path(__file__).parents[2]


def write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def test_sweep_files_in_the_repo_load():
    from tests.families.pointrooms import register

    register()  # the PointRooms sweeps name the test family (alone, nothing else registers it)
    for f in sorted((REPO / "sweeps").glob("*.yaml")):
        cfg = load_sweep(f)
        assert cfg.runs(), f


def test_the_grid_runs_seed_by_seed_with_per_agent_overrides():
    from surmount.experiments.sweep import SweepConfig

    cfg = SweepConfig(
        agents=("hygoal", "sac"),
        novelties=("Door", "Elevated"),
        seeds=(0, 1),
        agent_params={"learning_starts": 10},
        agent_overrides={"sac": {"learning_starts": 20}},
    )
    runs = cfg.runs()
    assert [(r.seed, str(r.novelty), r.agent) for r in runs[:4]] == [
        (0, "Door", "hygoal"),
        (0, "Door", "sac"),
        (0, "Elevated", "hygoal"),
        (0, "Elevated", "sac"),
    ]
    assert len(runs) == 8 and {r.seed for r in runs[4:]} == {1}
    assert {r.agent: r.agent_params["learning_starts"] for r in runs} == {"hygoal": 10, "sac": 20}


def test_sweep_loader_is_strict(tmp_path):
    with pytest.raises(ConfigError, match="unknown key 'novelty'; did you mean 'novelties'"):
        load_sweep(write(tmp_path / "a.yaml", "agents: [sac]\nnovelty: [Door]\n"))
    with pytest.raises(ConfigError, match="max_steps: expected an integer"):
        load_sweep(write(tmp_path / "b.yaml", "max_steps: lots\n"))
    with pytest.raises(ConfigError, match="unknown key 'agent_params.gama'; did you mean 'gamma'"):
        load_sweep(write(tmp_path / "c.yaml", "agent_params: {gama: 0.9}\n"))
    from surmount.errors import UnknownNameError

    with pytest.raises(UnknownNameError, match="did you mean 'Door'"):
        load_sweep(write(tmp_path / "d.yaml", "novelties: [Dor]\n"))
    with pytest.raises(ValidationError, match="at least one agent, one novelty and one seed"):
        load_sweep(write(tmp_path / "e.yaml", "seeds: []\n"))
    with pytest.raises(ConfigError, match="not in agents"):
        load_sweep(write(tmp_path / "f.yaml", "agents: [sac]\nagent_overrides: {hygoal: {gamma: 0.9}}\n"))


def fixture_runs(root: Path) -> Path:
    """Run directories as the harness writes them, with made-up curves."""
    curves = {
        ("sac", "Door", 0): [0.0, 0.1, 0.5, 0.85],
        ("sac", "Door", 1): [0.0, 0.2, 0.6, 0.7],
        ("hygoal", "Door", 0): [0.0, 0.9],
        ("hygoal", "Door", 1): [0.0, 0.5, 0.95],
        ("sac", "Elevated", 0): [0.0, 0.0, 0.0, 0.0],
    }
    for (agent, novelty, seed), curve in curves.items():
        d = root / f"{agent}__{novelty}__seed{seed}"
        d.mkdir(parents=True)
        cfg = {"agent": agent, "novelty": novelty, "seed": seed, "max_steps": 3000, "threshold": 0.8}
        (d / "config.yaml").write_text(yaml.safe_dump(cfg))
        lines = ["steps,success_rate,operator_success_rate,mean_reward,mean_episode_length,wall_s"]
        lines += [f"{i * 1000},{v},{v},0,0,0" for i, v in enumerate(curve)]
        (d / "results.csv").write_text("\n".join(lines) + "\n")
        first = next((i * 1000 for i, v in enumerate(curve) if v >= 0.8), None)
        summary = {
            "T_adapt": first if first is not None else 3000,
            "success_post": next((v for v in curve if v >= 0.8), curve[-1]),
        }
        (d / "summary.json").write_text(json.dumps(summary))
    return root


def test_a_failed_run_is_reported_when_it_fails(tmp_path, capsys):
    from surmount.experiments.sweep import _run_local

    # an invalid agent name fails inside the worker; the other run goes on
    bad = {"agent": "no_such_agent"}
    results = _run_local([(bad, str(tmp_path / "bad_run"), ())], workers=1)
    assert results[0][1] is None and "no_such_agent" in results[0][2]
    out = capsys.readouterr().out
    assert "[1/1] bad_run: FAILED:" in out and "no_such_agent" in out


def test_progress_line_shows_the_running_runs(tmp_path):
    import time as _time

    from surmount.experiments.sweep import PROGRESS_EVERY_S, progress_line

    running, finished, stale, queued = (tmp_path / n for n in ("running", "finished", "stale", "queued"))
    for d in (running, finished, stale):
        d.mkdir()
        (d / "progress.json").write_text(
            json.dumps({"steps": 1500, "max_steps": 50000, "steps_per_s": 17.4, "last_success": 0.2})
        )
    (finished / "summary.json").write_text("{}")
    old = _time.time() - 3 * PROGRESS_EVERY_S
    os.utime(stale / "progress.json", (old, old))
    line = progress_line([str(p) for p in (running, finished, stale, queued)], 1, 4, _time.perf_counter())
    assert line.startswith("[1/4 done, 0 min] ")
    assert "running 1500/50000 (17 steps/s, eval success 0.20)" in line
    assert "finished" not in line and "stale" not in line and "queued" not in line


def test_table_from_run_directories(tmp_path):
    text = table(fixture_runs(tmp_path / "sweep"))
    assert "| agent | Elevated | Door |" in text
    # Door: hygoal converges at 1000 and 2000 steps (mean 1.5k) beats sac (3000, cap 3000): bold
    assert "**1.50 ± 6.35** (n=2)" in text
    # sac Elevated never converged (cap 3 000): a lower bound, never bold
    assert "| sac | > 3 (n=1) | > 3 (n=2) |" in text
    # a column with one agent has no best: Elevated is not bold
    assert "| sac | 0.00 ± 0.00 (n=1) | 0.77 ± 0.95 (n=2) |" in text
    assert "| hygoal | – | **0.93 ± 0.32** (n=2) |" in text
    # peak: sac Door seeds reach 0.85 and 0.7 (mean 0.775); hygoal 0.9 and 0.95
    peak = text.split("**Peak evaluated success")[1]
    assert "| sac | 0.00 ± 0.00 (n=1) | 0.77 ± 0.95 (n=2) |" in peak
    assert "| hygoal | – | **0.93 ± 0.32** (n=2) |" in peak


def test_a_cell_partly_converged_is_a_lower_bound_and_a_pooled_cell_is_refused(tmp_path):
    import yaml

    from surmount.errors import ValidationError

    root = fixture_runs(tmp_path / "sweep")
    run = next(p for p in root.iterdir() if p.name.startswith("sac__Door"))
    summary = json.loads((run / "summary.json").read_text())
    (run / "summary.json").write_text(json.dumps({**summary, "T_adapt": 500, "converged": True}))
    text = table(root)
    t_rows = text.split("**T_adapt")[1].split("**Peak")[0]
    assert "| sac | > 3 (n=1) | ≥ 1.75 ± 15.88 (1/2 converged) (n=2) |" in t_rows  # 0.5k and the cap
    assert "**1.50 ± 6.35** (n=2)" in t_rows  # hygoal's: every run converged, the best that did
    cfg = yaml.safe_load((run / "config.yaml").read_text())
    (run / "config.yaml").write_text(yaml.safe_dump({**cfg, "eval_episodes": 5}))
    with pytest.raises(ValidationError, match="pools runs of different eval_episodes"):
        table(root)
    assert "(mixed: eval_episodes)" in table(root, allow_mixed=True)


def test_the_report_page_is_generated_and_checked(tmp_path):
    from surmount.experiments import report

    fixture_runs(tmp_path / "runs")
    config = tmp_path / "report.yaml"
    config.write_text(
        "title: Results\nsections:\n- title: Door\n  runs: [runs]\n  command: surmount sweep x.yaml\n"
    )
    page = tmp_path / "BENCHMARKS.md"
    assert report.check(config, page, tmp_path) is not None  # no page yet
    report.write(config, page, tmp_path)
    text = page.read_text()
    assert "## Door" in text and "surmount sweep x.yaml" in text and "**1.50 ± 6.35** (n=2)" in text
    assert str(tmp_path) not in text  # directories as the report names them
    assert report.check(config, page, tmp_path) is None
    page.write_text(text.replace("1.50 ± 6.35", "1.20 ± 6.35"))  # a number typed by hand
    assert "differs" in report.check(config, page, tmp_path)


def test_a_report_section_may_hold_a_script_s_markdown(tmp_path):
    from surmount.experiments import report

    (tmp_path / "stages.py").write_text(
        "import sys\nprint('| stage | runs |')\nprint('|---|---|')\nprint('| ' + sys.argv[1] + ' | 3 |')\n"
    )
    (tmp_path / "r.yaml").write_text("title: R\nsections:\n- title: Stages\n  script: stages.py search\n")
    page = report.render(tmp_path / "r.yaml", tmp_path)
    assert "| search | 3 |" in page and "From `python stages.py search`." in page
    (tmp_path / "stages.py").write_text("raise SystemExit('no runs under results/x')\n")
    with pytest.raises(ValidationError, match="failed: no runs under results/x"):
        report.render(tmp_path / "r.yaml", tmp_path)


def test_surmount_report_check_fails_on_a_stale_page(tmp_path, monkeypatch, capsys):
    from surmount.cli.main import main

    fixture_runs(tmp_path / "runs")
    (tmp_path / "report.yaml").write_text("title: Results\nsections:\n- title: Door\n  runs: [runs]\n")
    monkeypatch.chdir(tmp_path)
    assert main(["report", "--config", "report.yaml", "--out", "B.md"]) == 0
    assert main(["report", "--config", "report.yaml", "--out", "B.md", "--check"]) == 0
    (tmp_path / "B.md").write_text("# typed by hand\n")
    assert main(["report", "--config", "report.yaml", "--out", "B.md", "--check"]) == 1
    assert "B.md differs from `surmount report` at line 1" in capsys.readouterr().err
    (tmp_path / "report.yaml").write_text("title: Results\nsections:\n- title: Door\n  runs: [nowhere]\n")
    assert main(["report", "--config", "report.yaml", "--out", "C.md"]) == 2
    assert not (tmp_path / "C.md").exists()  # nothing half-written
    (tmp_path / "report.yaml").write_text(
        "title: R\nsections:\n- {title: D, runs: [runs], goal: {Door: lots}}\n"
    )
    assert main(["report", "--config", "report.yaml", "--out", "C.md"]) == 2
    assert main(["report", "--config", str(tmp_path), "--out", "C.md"]) == 2
    assert main(["report", "--out", "/proc/B.md"]) == 2
    err = capsys.readouterr().err
    assert "goal maps novelties to steps" in err and "is a directory" in err and "cannot create a file" in err


def test_two_variants_of_one_agent_are_told_apart_by_a_label(tmp_path, capsys):
    from surmount.cli.main import main

    fixture_runs(tmp_path / "a")
    fixture_runs(tmp_path / "b")
    merged = table([tmp_path / "a", tmp_path / "b"])
    assert "| sac | 0.00 ± 0.00 (n=2) | 0.77 ± 0.14 (n=4) |" in merged  # one agent, 4 seeds
    text = table([f"{tmp_path / 'a'}=first", f"{tmp_path / 'b'}=second"])
    assert "| sac (first) | 0.00 ± 0.00 (n=1) | 0.77 ± 0.95 (n=2) |" in text  # a tie: no best
    assert "| sac (second) | 0.00 ± 0.00 (n=1) | 0.77 ± 0.95 (n=2) |" in text
    assert "| sac |" not in text
    both = table([tmp_path / "a", f"{tmp_path / 'a'}=again"])  # one directory, with and without a label
    assert "| sac |" in both and "| sac (again) |" in both
    with pytest.raises(ValidationError, match="an empty label"):
        load_runs(f"{tmp_path / 'a'}=")
    assert main(["table", f"{tmp_path / 'nowhere'}=x"]) == 2
    assert "no such directory" in capsys.readouterr().err
    out = tmp_path / "curves.png"
    assert main(["plot", f"{tmp_path / 'a'}=first", f"{tmp_path / 'b'}=second", "--out", str(out)]) == 0
    assert out.stat().st_size > 10_000


def test_a_curve_ends_where_its_run_stopped_unless_it_converged():
    import math

    from surmount.experiments.results import Run, _value

    def run(summary):
        return Run(Path("r"), "sac", "Door", 0, [(0, 0.0), (1000, 0.9)], summary, 3000, 0.8)

    converged, capped, unfinished = run({"converged": True}), run({"converged": False}), run(None)
    assert _value(converged, 3000) == 0.9 and _value(unfinished, 1000) == 0.9
    assert math.isnan(_value(unfinished, 2000)) and math.isnan(_value(capped, 2000))


def test_plot_from_run_directories(tmp_path):
    out = plot(fixture_runs(tmp_path / "sweep"), tmp_path / "curves.png")
    assert out.exists() and out.stat().st_size > 10_000
    with pytest.raises(ValidationError, match="must be a .png"):
        plot(tmp_path / "sweep", tmp_path / "curves.jpg")
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValidationError, match="no run directories"):
        load_runs(tmp_path / "empty")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.integration
def test_ray_sweep_survives_a_killed_worker(tmp_path):
    pytest.importorskip("ray")
    ray_bin = Path(sys.executable).parent / "ray"
    port = _free_port()
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0", "OMP_NUM_THREADS": "1"}
    subprocess.run(
        [
            str(ray_bin),
            "start",
            "--head",
            "--node-ip-address=127.0.0.1",
            f"--port={port}",
            "--num-cpus=2",
            "--include-dashboard=false",
            "--disable-usage-stats",
        ],
        check=True,
        env=env,
        capture_output=True,
        timeout=120,
    )
    try:
        sweep = write(
            tmp_path / "s.yaml",
            "name: ray-test\nagents: [sac]\nnovelties: [Elevated]\nseeds: [0, 1]\nmax_steps: 160\neval_every: 80\neval_episodes: 1\n"
            "agent_params: {learning_starts: 40, net_arch: [16, 16], buffer_size: 2000, batch_size: 16, max_episode_steps: 40}\n",
        )
        out = tmp_path / "out"
        proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "surmount.cli",
                "sweep",
                str(sweep),
                "--out",
                str(out),
                "--ray-address",
                f"127.0.0.1:{port}",
            ],
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
        )
        pid_file = out / "sac__Elevated__seed0" / "worker.pid"
        deadline = time.time() + 900  # generous: a loaded machine is slow
        while (
            not (out / "sac__Elevated__seed0" / "checkpoints" / "latest").exists() and time.time() < deadline
        ):
            time.sleep(0.2)
        os.kill(int(pid_file.read_text()), signal.SIGKILL)  # the Ray worker running that task dies
        stdout, _ = proc.communicate(timeout=1500)
        assert proc.returncode == 0, stdout
        for seed in (0, 1):
            summary = json.loads((out / f"sac__Elevated__seed{seed}" / "summary.json").read_text())
            assert summary["steps"] == 160
        assert "2/2 runs finished" in stdout
    finally:
        subprocess.run([str(ray_bin), "stop", "--force"], env=env, capture_output=True, timeout=120)


def test_a_family_with_one_world_per_process_gets_a_fresh_process_per_run():
    """MetaDrive's engine cannot start twice in one process: even one worker runs each driving
    run in a process of its own (a second in-process run failed with "Can not call this API
    after engine initialization")."""
    from surmount.experiments.sweep import _fresh_process_per_run

    assert _fresh_process_per_run([({"env": "Driving"}, "a", ())])
    assert not _fresh_process_per_run([({"env": "PickPlaceCan"}, "a", ())])


def test_a_run_that_another_live_process_runs_is_not_run_twice(tmp_path):
    """Two sweeps on one directory ran the same run side by side, interleaving its events; the
    second now refuses while the first one's process lives, and takes over once it is dead."""
    import subprocess
    import sys

    from surmount.experiments.sweep import _live_claim

    pid_file = tmp_path / "run" / "worker.pid"
    pid_file.parent.mkdir()
    sleeper = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        pid_file.write_text(str(sleeper.pid))
        assert _live_claim(pid_file) == sleeper.pid
    finally:
        sleeper.kill()
        sleeper.wait()
    assert _live_claim(pid_file) is None  # its process is gone: a resume may take the run
    pid_file.write_text(str(os.getpid()))
    assert _live_claim(pid_file) is None  # this process's own claim


def _alive(pid: int) -> bool:
    """Running (a zombie that nobody has reaped yet is not)."""
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except FileNotFoundError:
        return False
    return "\nState:\tZ" not in status


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="prctl(PR_SET_PDEATHSIG) is Linux's")
def test_the_workers_of_a_killed_sweep_stop_with_it(tmp_path):
    """A sweep killed by SIGKILL (or SIGTERM to its own pid) left its pool workers running their
    runs; a restarted sweep then ran the same runs beside them, both writing one directory."""
    sweep = write(
        tmp_path / "s.yaml",
        "name: orphans\nenv: PointRooms\nagents: [sac]\nnovelties: [Mirror]\nseeds: [0, 1]\n"
        "max_steps: 1000000\neval_every: 500000\neval_episodes: 1\n"
        "agent_params: {net_arch: [16, 16], learning_starts: 50, buffer_size: 2000, batch_size: 16}\n",
    )
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONPATH": str(REPO), "OMP_NUM_THREADS": "1"}
    plugin = str(REPO / "tests" / "families" / "pointrooms_plugin.py")
    cmd = [sys.executable, "-m", "surmount.cli", "--plugin", plugin, "sweep", str(sweep), "--out", str(out)]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    pid_files = [out / f"sac__Mirror__seed{s}" / "worker.pid" for s in (0, 1)]
    deadline = time.time() + 300
    while not all(f.exists() and f.read_text() for f in pid_files) and time.time() < deadline:
        time.sleep(0.2)
    workers = [int(f.read_text()) for f in pid_files]
    try:
        assert all(_alive(pid) for pid in workers)
        proc.kill()
        proc.wait()
        deadline = time.time() + 30
        while any(_alive(pid) for pid in workers) and time.time() < deadline:
            time.sleep(0.2)
        assert not any(_alive(pid) for pid in workers), "a worker outlived its sweep"
    finally:  # whatever the outcome, leave nothing running
        proc.kill()
        for pid in filter(_alive, workers):
            os.kill(pid, signal.SIGKILL)
