"""Sweeps: the grid agents × novelties × seeds, run locally or on a Ray cluster.

A sweep file is strict YAML (an unknown key is an error that names it). Each run goes to
``OUT/<agent>__<novelty>__seed<S>/``; re-running a sweep skips finished runs and resumes unfinished
ones from their checkpoints. Locally, ``workers`` processes run side by side (one per core, torch
single-threaded); with a Ray address each run is a Ray task, retried when its worker dies.
"""

from __future__ import annotations

import ctypes
import json
import multiprocessing as mp
import os
import signal
import sys
import time
import traceback
from collections.abc import Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import yaml

from surmount.config import from_dict, load_yaml, to_dict
from surmount.envs import DEFAULT_FAMILY
from surmount.envs.family import family
from surmount.errors import ConfigError, MissingDependencyError, ValidationError
from surmount.experiments.evaluator import novelty_field
from surmount.experiments.harness import AdaptConfig, run_adaptation, run_dir_name, status
from surmount.experiments.protocol import ProtocolConfig
from surmount.novelties import NoveltySpec
from surmount.plugins import PluginSpec, import_plugins


@dataclass(frozen=True)
class SweepConfig(ProtocolConfig):
    """A grid of adaptation runs: the protocol's fields (:class:`ProtocolConfig`) and the grid."""

    name: str = "sweep"
    env: str = DEFAULT_FAMILY
    agents: tuple[str, ...] = ("sac",)
    novelties: tuple[NoveltySpec, ...] = (NoveltySpec(("Door",)),)
    """The grid's novelties (each parsed once, here, in the family of ``env``)."""
    seeds: tuple[int, ...] = (0,)
    agent_params: dict[str, Any] = field(default_factory=dict)
    """Hyper-parameter overrides for every agent."""
    agent_overrides: dict[str, dict[str, Any]] = field(default_factory=dict)
    """Per-agent overrides, on top of agent_params: {agent: {key: value}}."""
    world: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.agents or not self.novelties or not self.seeds:
            raise ValidationError("a sweep needs at least one agent, one novelty and one seed")
        specs = tuple(novelty_field(n, self.env, where="novelties") for n in self.novelties)
        object.__setattr__(self, "novelties", specs)
        unknown = set(self.agent_overrides) - set(self.agents)
        if unknown:
            raise ConfigError(
                f"agent_overrides names {sorted(unknown)}, which are not in agents {list(self.agents)}"
            )

    def runs(self) -> list[AdaptConfig]:
        """The grid, seed by seed: a sweep cut short has covered every (agent, novelty) cell first."""
        out = []
        for seed in self.seeds:
            for novelty in self.novelties:
                for agent in self.agents:
                    params = {**self.agent_params, **self.agent_overrides.get(agent, {})}
                    out.append(
                        AdaptConfig(
                            **self.protocol_fields(),
                            env=self.env,
                            novelty=novelty,
                            agent=agent,
                            seed=seed,
                            agent_params=params,
                            world=dict(self.world),
                        )
                    )
        return out


def load_sweep(path: str | Path) -> SweepConfig:
    """Read and validate a sweep file: every run's names and hyper-parameters are checked.

    An empty file is an error, not the paper's full protocol by default.
    """
    data = load_yaml(path)
    if not data:
        raise ConfigError(
            f"{path}: the sweep file is empty; give at least agents, novelties and seeds "
            f"(keys: {', '.join(f.name for f in fields(SweepConfig))}; examples in sweeps/)"
        )
    cfg = from_dict(SweepConfig, data, where="")
    for run in cfg.runs():
        run.validate()
    return cfg


def _run_one(cfg_dict: dict[str, Any], out: str, plugins: tuple[PluginSpec, ...] = ()) -> dict[str, Any]:
    """Run one adaptation (in a worker process or a Ray task), after importing the plug-ins that
    register the names it uses: a worker starts without the driver's imports."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    import_plugins(plugins)
    cfg = from_dict(AdaptConfig, cfg_dict)
    Path(out).mkdir(parents=True, exist_ok=True)
    pid_file = Path(out) / "worker.pid"
    other = _live_claim(pid_file)
    if other is not None:
        raise ValidationError(
            f"{out} is being run by process {other} (another sweep on the same directory); not run twice"
        )
    pid_file.write_text(str(os.getpid()))
    return run_adaptation(cfg, Path(out), progress=False)


def _live_claim(pid_file: Path) -> int | None:
    """The live process, other than this one, that wrote ``pid_file`` for an unfinished run, if
    any. (Process ids are this host's: a Ray task on another node is not seen.)"""
    if not pid_file.exists() or status(pid_file.parent) == "finished":
        return None
    try:
        pid = int(pid_file.read_text())
    except ValueError:
        return None
    if pid == os.getpid():
        return None
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return None
    except PermissionError:
        return pid
    return pid


def _safe_run_one(
    args: tuple[dict[str, Any], str, tuple[PluginSpec, ...]],
) -> tuple[str, dict[str, Any] | None, str | None]:
    cfg_dict, out, plugins = args
    try:
        return out, _run_one(cfg_dict, out, plugins), None
    except Exception:  # report and go on with the other runs
        return out, None, traceback.format_exc(limit=3)


def run_sweep(
    cfg: SweepConfig,
    out: Path,
    workers: int = 2,
    ray_address: str | None = None,
    plugins: Sequence[PluginSpec] = (),
) -> list[dict[str, Any]]:
    """Run every run of the grid not finished yet; returns their summaries.

    ``plugins`` (from :func:`surmount.plugins.load_plugins`) are imported in every worker.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "sweep.yaml").write_text(yaml.safe_dump(to_dict(cfg), sort_keys=False))
    jobs = [(to_dict(r), str(out / run_dir_name(r)), tuple(plugins)) for r in cfg.runs()]
    todo = [j for j in jobs if status(Path(j[1])) != "finished"]
    print(
        f"sweep {cfg.name}: {len(jobs)} runs, {len(jobs) - len(todo)} finished, {len(todo)} to run"
        + (f" on Ray at {ray_address}" if ray_address else f" with {workers} local worker(s)")
    )
    results = _run_ray(todo, ray_address) if ray_address else _run_local(todo, workers)
    failed = [r for r in results if r[2] is not None]
    for path, _, err in failed:
        print(f"FAILED {path}:\n{err}", file=sys.stderr)
    return [r[1] for r in results if r[1] is not None]


def _report(
    path: str, summary: dict[str, Any] | None, done: int, total: int, start: float, err: str | None = None
) -> None:
    if summary is None:  # say so now, not hours later when the sweep ends
        last = (err or "").strip().splitlines()[-1:] or ["unknown error"]
        print(f"[{done}/{total}] {Path(path).name}: FAILED: {last[0]}", flush=True)
        return
    print(
        f"[{done}/{total}] {Path(path).name}: T_adapt={summary['T_adapt']} success={summary['success_post']:.2f} "
        f"converged={summary['converged']} ({time.perf_counter() - start:.0f} s)",
        flush=True,
    )


def _run_local(
    jobs: list[tuple[dict, str, tuple[PluginSpec, ...]]], workers: int
) -> list[tuple[str, dict | None, str | None]]:
    if workers < 1:
        raise ValidationError(f"--workers must be >= 1, got {workers}")
    results = []
    start = time.perf_counter()
    if workers == 1 and not _fresh_process_per_run(jobs):
        for i, job in enumerate(jobs, 1):
            results.append(_safe_run_one(job))
            path, summary, err = results[-1]
            _report(path, summary, i, len(jobs), start, err)
        return results
    todo, crashes = list(jobs), dict.fromkeys((j[1] for j in jobs), 0)
    while todo:
        before = len(results) + sum(crashes.values())
        todo, broken = _run_pool(todo, workers, results, len(jobs), start, crashes)
        if broken and workers > 1:  # which run killed its worker is unknown: go on one at a time
            print("a worker process died; the sweep goes on with 1 worker", flush=True)
            workers = 1
        elif todo and len(results) + sum(crashes.values()) == before:
            for job in todo:  # a pool of one worker that died before any run started
                results.append((job[1], None, "not run: its worker process died before it started"))
                _report(job[1], None, len(results), len(jobs), start, results[-1][2])
            break
    return results


def _die_with_parent(parent: int) -> None:
    """A pool worker's initializer: the worker gets SIGTERM when the sweep process dies. Without it
    a sweep killed by a signal it cannot pass on (SIGTERM or SIGKILL to its own pid, not to its
    process group) left its workers running their runs, writing into the run directories that a
    restarted sweep then ran as well. Linux only (``prctl``); elsewhere a no-op."""
    if not sys.platform.startswith("linux"):
        return
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:  # the sweep died before the call
        os.kill(os.getpid(), signal.SIGTERM)


CRASHES_PER_RUN = 2
"""Times a run may kill its worker (alone in its pool) before the sweep reports it failed."""


def _run_pool(
    jobs: list[tuple[dict, str, tuple[PluginSpec, ...]]],
    workers: int,
    results: list[tuple[str, dict | None, str | None]],
    total: int,
    start: float,
    crashes: dict[str, int],
) -> tuple[list[tuple[dict, str, tuple[PluginSpec, ...]]], bool]:
    """Run ``jobs`` in a pool of worker processes, appending to ``results``; return the jobs still
    to run and whether the pool broke. A worker runs one run after another (it pays its imports
    once), except for a family that allows one world per process, whose runs get a fresh process
    each. A worker that dies (MetaDrive's engine can
    segfault at start-up) breaks the pool and stops every run in it; they go on, resumed, in the
    next pool. With one worker the run that died is known (the first one not done): after
    ``CRASHES_PER_RUN`` deaths it is reported failed."""
    ctx = mp.get_context("spawn")
    broken = False
    per_child = 1 if _fresh_process_per_run(jobs) else None
    with ProcessPoolExecutor(
        workers,
        mp_context=ctx,
        max_tasks_per_child=per_child,
        initializer=_die_with_parent,
        initargs=(os.getpid(),),
    ) as pool:
        order = [(pool.submit(_safe_run_one, job), job) for job in jobs]
        pending = dict(order)
        while pending and not broken:
            done, _ = wait(pending, timeout=PROGRESS_EVERY_S, return_when=FIRST_COMPLETED)
            if not done:
                print(progress_line([j[1] for j in jobs], len(results), total, start), flush=True)
                continue
            for future, job in order:
                if future not in done or future not in pending:
                    continue
                del pending[future]
                try:
                    res = future.result()
                except BrokenProcessPool:
                    if workers == 1 and not broken:
                        crashes[job[1]] += 1
                    broken = True
                    if crashes[job[1]] < CRASHES_PER_RUN:
                        continue
                    res = (
                        job[1],
                        None,
                        f"its worker process died {CRASHES_PER_RUN} times (a crash in the simulator?)",
                    )
                results.append(res)
                _report(res[0], res[1], len(results), total, start, res[2])
    finished = {r[0] for r in results}
    return [j for j in jobs if j[1] not in finished], broken


def _fresh_process_per_run(jobs: list[tuple[dict, str, tuple[PluginSpec, ...]]]) -> bool:
    """True when a run's family allows one world per process (MetaDrive's engine cannot start
    twice in one process), so that even one worker runs each run in a process of its own."""
    return any(family(job[0].get("env", DEFAULT_FAMILY)).one_world_per_process for job in jobs)


PROGRESS_EVERY_S = 300.0
"""How often a local or Ray sweep prints the progress of its running runs."""


def progress_line(paths: list[str], done: int, total: int, start: float) -> str:
    """One line: runs done, and steps, steps/s and last evaluated success of each running run."""
    running = []
    for path in paths:
        p = Path(path)
        if (p / "summary.json").exists() or not (p / "progress.json").exists():
            continue
        try:
            prog = json.loads((p / "progress.json").read_text())
        except (OSError, ValueError):
            continue
        if time.time() - (p / "progress.json").stat().st_mtime > 2 * PROGRESS_EVERY_S:
            continue  # not running now (killed earlier, or waiting in the queue)
        last = prog.get("last_success")
        running.append(
            f"{p.name} {prog['steps']}/{prog['max_steps']} ({prog['steps_per_s']:.0f} steps/s, "
            f"eval success {'-' if last is None else f'{last:.2f}'})"
        )
    elapsed = time.perf_counter() - start
    return f"[{done}/{total} done, {elapsed / 60:.0f} min] " + ("; ".join(running) or "starting")


def _run_ray(
    jobs: list[tuple[dict, str, tuple[PluginSpec, ...]]], address: str
) -> list[tuple[str, dict | None, str | None]]:
    try:
        import ray  # lazy: ray
    except ImportError:
        raise MissingDependencyError("Ray", "ray") from None
    ray.init(address=address, ignore_reinit_error=True, log_to_driver=False, include_dashboard=False)
    remote = ray.remote(num_cpus=1, max_retries=5)(_run_one)
    pending = {remote.remote(cfg, path, plugins): path for cfg, path, plugins in jobs}
    results: list[tuple[str, dict | None, str | None]] = []
    start = time.perf_counter()
    try:
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1, timeout=PROGRESS_EVERY_S)
            if not ready:
                print(progress_line([j[1] for j in jobs], len(results), len(jobs), start), flush=True)
                continue
            ref = ready[0]
            path = pending.pop(ref)
            try:
                summary = ray.get(ref)
                results.append((path, summary, None))
            except Exception as e:  # a task that failed for good (retries spent, or its own error)
                results.append((path, None, f"{type(e).__name__}: {e}"))
            _report(path, results[-1][1], len(results), len(jobs), start, results[-1][2])
    finally:
        ray.shutdown()
    return results
