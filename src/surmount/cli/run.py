"""``surmount run``: run the planning agent for N episodes and summarise them.

A novelty may be injected at an episode and removed at a later one, unannounced; with ``--adapt``
the agent adapts on the spot at an impasse (:mod:`surmount.experiments.online`, which runs the
episodes). Writes ``DIR/config.yaml`` (fully resolved), ``DIR/events.jsonl`` (every decision),
``DIR/episodes.jsonl`` (one line per finished episode), ``DIR/summary.json`` and ``DIR/meta.json``
(commit, versions, host). Rerunning the same
command on a killed run resumes after its last finished episode; a finished run is not re-run.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import shutil
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tqdm import tqdm

from surmount.agent import AgentConfig, EventLog, PlanningAgent
from surmount.cli.family_options import add_family_options, world_overrides
from surmount.cli.settings import merge_settings, set_overrides
from surmount.config import dump_yaml, from_dict, load_yaml, to_dict
from surmount.envs import DEFAULT_FAMILY
from surmount.envs.family import family
from surmount.errors import ConfigError, ValidationError
from surmount.executors.selection import SELECTIONS, ExecutorRecord, record_context
from surmount.executors.store import load_executor
from surmount.experiments.evaluator import novelty_field
from surmount.experiments.library import prior_name
from surmount.experiments.online import (
    Deployment,
    NoveltyPhase,
    OnlineAdaptConfig,
    OnlineAdapter,
    check_phases,
    summarise_phases,
)
from surmount.experiments.rundir import run_metadata
from surmount.io import JsonLines, atomic_write_json, read_jsonl
from surmount.novelties import NoveltySpec
from surmount.planning import PLANNERS, make_planner


@dataclass(frozen=True)
class RunConfig:
    """Everything that determines a ``surmount run``."""

    env: str = DEFAULT_FAMILY
    episodes: int = 50
    seed: int = 0
    """Episode ``i`` is seeded with ``seed + i``."""
    novelty: NoveltySpec = NoveltySpec()
    """The novelty injected (its text parsed once, here; none by default, null in config.yaml)."""
    inject_at: int = 0
    """Episode index at which the novelty is injected (0: from the start)."""
    remove_at: int | None = None
    """Episode index at which the novelty is removed, unannounced (None: it stays to the end)."""
    agent: AgentConfig = field(default_factory=AgentConfig)
    world: dict[str, Any] = field(default_factory=dict)
    """Simulator settings of the environment family (e.g. robot, horizon)."""
    executors: tuple[str, ...] = ()
    """Learned executors (a run's ``executor/`` folder) added to the library, e.g. from ``adapt``."""
    adapt: OnlineAdaptConfig | None = None
    """Adapt on the spot at an impasse (``--adapt``); None: the agent only re-plans."""
    schedule: tuple[str, ...] = ()
    """Novelties one after another, unannounced (``--schedule``, instead of ``--novelty``): each
    ``NAME@START`` or ``NAME@START-END`` (episode indices; NAME as ``--novelty``), on from START
    until END, or else until the next one starts (the last: to the end)."""

    def __post_init__(self) -> None:
        if self.episodes <= 0:
            raise ValidationError(f"--episodes must be > 0, got {self.episodes}")
        if self.schedule:
            if self.novelty or self.inject_at or self.remove_at is not None:
                raise ValidationError("--schedule replaces --novelty, --inject-at and --remove-at: give one or the other")
            object.__setattr__(self, "schedule", tuple(self.schedule))
            check_phases(self.phases)
        if isinstance(self.novelty, str) and not self.novelty.strip():
            raise ValidationError(
                f"--novelty {self.novelty!r} names no novelty: give one or more names joined with '+' "
                "(see `surmount novelties`), or leave --novelty out for none"
            )
        object.__setattr__(self, "novelty", novelty_field(self.novelty, self.env))
        if self.inject_at < 0:
            raise ValidationError(f"--inject-at must be >= 0, got {self.inject_at}")
        if self.inject_at and not self.novelty:
            raise ValidationError("--inject-at needs --novelty")
        if self.inject_at >= self.episodes:
            raise ValidationError(
                f"--inject-at {self.inject_at} is at or past the last episode (episodes 0..{self.episodes - 1}); "
                f"inject at an episode below --episodes {self.episodes}"
            )
        if self.remove_at is not None:
            if not self.novelty:
                raise ValidationError("--remove-at needs --novelty")
            if not self.inject_at < self.remove_at < self.episodes:
                raise ValidationError(
                    f"--remove-at {self.remove_at} must come after --inject-at {self.inject_at} "
                    f"and before --episodes {self.episodes}"
                )

    @property
    def phases(self) -> list[NoveltyPhase]:
        """The novelty's phase, or the schedule's (none without a novelty)."""
        if self.schedule:
            return parse_schedule(self.schedule, self.env, self.episodes)
        return [NoveltyPhase(self.novelty, self.inject_at, self.remove_at)] if self.novelty else []


def parse_schedule(items: tuple[str, ...], env: str, episodes: int) -> list[NoveltyPhase]:
    """``("Hole@20-60", "Door@80")`` -> the phases (see :attr:`RunConfig.schedule`)."""
    usage = "give NAME@START or NAME@START-END, e.g. --schedule Hole@20-60,Elevated@80,Door@140"
    parsed: list[tuple[NoveltySpec, int, int | None]] = []
    for item in items:
        name, at, span = item.partition("@")
        start, _, end = span.partition("-")
        if not at or not name.strip() or not start.strip().isdigit() or (end and not end.strip().isdigit()):
            raise ValidationError(f"--schedule item {item!r} is not NAME@START[-END]: {usage}")
        parsed.append((novelty_field(name.strip(), env, where="schedule"), int(start), int(end) if end else None))
    parsed.sort(key=lambda p: p[1])
    phases = []
    for i, (spec, first, last) in enumerate(parsed):
        if last is None and i + 1 < len(parsed):
            last = parsed[i + 1][1]  # until the next one starts
        if first >= episodes or (last is not None and last > episodes):
            raise ValidationError(
                f"--schedule {spec}@{first}{'-' + str(last) if last is not None else ''} lies past the last "
                f"episode (episodes 0..{episodes - 1})"
            )
        phases.append(NoveltyPhase(spec, first, last if last != episodes else None))
    return phases


def add_parser(sub) -> None:
    p = sub.add_parser(
        "run",
        help="run the planning agent for N episodes",
        description="Run the plan-execute-monitor agent; writes summary.json, events.jsonl and the resolved config to --out. Rerun to resume.",
    )
    p.add_argument(
        "--env", default=DEFAULT_FAMILY, help=f"environment (see `surmount envs`; default {DEFAULT_FAMILY})"
    )
    p.add_argument("--episodes", type=int, default=50, help="number of episodes (default 50)")
    p.add_argument("--seed", type=int, default=0, help="base seed; episode i uses seed+i (default 0)")
    p.add_argument("--novelty", default=None, help="novelty name(s) joined with + (see `surmount novelties`)")
    p.add_argument(
        "--inject-at", type=int, default=0, help="episode at which the novelty is injected (default 0)"
    )
    p.add_argument(
        "--remove-at",
        type=int,
        default=None,
        help="episode at which the novelty is removed, unannounced (default: it stays)",
    )
    p.add_argument(
        "--schedule",
        default=None,
        metavar="NAME@START[-END],...",
        help="novelties one after another, unannounced, instead of --novelty: each on from episode START until "
        "END or the next one's START, e.g. Hole@20-60,Elevated@80,Door@140",
    )
    p.add_argument(
        "--executor",
        action="append",
        default=[],
        metavar="DIR",
        help="a learned executor (an adaptation run's executor/ folder) added to the library; with --selection label the agent is then told the --novelty's name so that it picks the executor learned for it (repeatable)",
    )
    p.add_argument(
        "--selection",
        choices=SELECTIONS,
        default=None,
        help="how an operator's executors are chosen: label, the paper's rule, by the novelty's name the agent is told "
        "(default without --adapt); observed, from their initiation sets and this run's record of them, never a "
        "novelty's name (default with --adapt)",
    )
    p.add_argument(
        "--stall-steps",
        type=int,
        default=None,
        metavar="N",
        help="fail a running executor after N steps without progress toward its effects, so that the next one is "
        "tried from where the agent is (default 0: off)",
    )
    p.add_argument(
        "--adapt",
        action="store_true",
        help="adapt on the spot at an impasse: an adaptation agent trains in this world, its executor joins the library",
    )
    p.add_argument("--agent", default=None, help="with --adapt: the adaptation agent (default unified)")
    p.add_argument(
        "--adapt-steps",
        type=int,
        default=None,
        metavar="N",
        help="with --adapt: training steps per impasse (default 5000)",
    )
    p.add_argument(
        "--set",
        nargs="+",
        default=[],
        metavar="KEY=VALUE",
        help="with --adapt: the adaptation agent's hyper-parameters (see `surmount agents -v`)",
    )
    p.add_argument("--planner", default=None, help="pyperplan (default) or fast-downward")
    add_family_options(p)
    p.add_argument("--config", default=None, help="YAML file with RunConfig keys (command-line flags win)")
    p.add_argument("--out", default=None, help="output directory (default runs/run__ENV__NOVELTY__seedS)")
    p.add_argument("--overwrite", action="store_true", help="start afresh even if --out holds another run")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def resolve_config(args: argparse.Namespace) -> RunConfig:
    data: dict[str, Any] = load_yaml(args.config) if args.config else {}
    flags = {
        "env": args.env,
        "episodes": args.episodes,
        "seed": args.seed,
        "novelty": args.novelty,
        "inject_at": args.inject_at,
        "remove_at": args.remove_at,
        "schedule": [x.strip() for x in (args.schedule or "").split(",") if x.strip()],
    }
    defaults = to_dict(RunConfig())
    for key, value in flags.items():
        if value != defaults[key] or key not in data:
            data[key] = value
    if args.planner:
        data.setdefault("agent", {})["planner"] = args.planner
    data.setdefault("world", {}).update(world_overrides(args, str(data["env"])))
    if args.executor:
        data["executors"] = [str(Path(d)) for d in args.executor]
    _adapt_flags(args, data)
    agent = data.setdefault("agent", {})
    if args.selection:
        agent["selection"] = args.selection
    elif data.get("adapt") is not None:
        agent.setdefault("selection", "observed")  # an online agent is told nothing
    if args.stall_steps is not None:
        agent["stall_steps"] = args.stall_steps
    cfg = from_dict(RunConfig, data)
    _validate_names(cfg)
    return cfg


def _adapt_flags(args: argparse.Namespace, data: dict[str, Any]) -> None:
    """``--adapt`` and its options into ``data["adapt"]`` (over a config file's)."""
    given = {"--agent": args.agent, "--adapt-steps": args.adapt_steps, "--set": args.set or None}
    if not args.adapt and data.get("adapt") is None:
        for flag, value in given.items():
            if value is not None:
                raise ValidationError(f"{flag} needs --adapt")
        return
    adapt = data.get("adapt") or {}
    if args.agent:
        adapt["agent"] = args.agent
    if args.adapt_steps is not None:
        adapt["budget_steps"] = args.adapt_steps
    if args.set:
        adapt["agent_params"] = merge_settings(dict(adapt.get("agent_params") or {}), set_overrides(args.set))
    data["adapt"] = adapt


def _validate_names(cfg: RunConfig) -> None:
    """The names the config holds (its novelty's were checked when it was made)."""
    from_dict(family(cfg.env).config_cls, cfg.world, where="world")
    PLANNERS.get(cfg.agent.planner)
    for d in cfg.executors:
        if not (Path(d) / "executor.json").exists():
            raise ValidationError(
                f"--executor {d}: no executor.json there (expected an adaptation run's executor/ folder)"
            )
    if cfg.adapt is not None:
        cfg.adapt.validate(family(cfg.env))


def default_out(cfg: RunConfig) -> Path:
    names = [n for p in cfg.phases for n in p.novelty.names]
    return Path("runs") / f"run__{cfg.env}__{'-'.join(names) or 'none'}__seed{cfg.seed}"


def run(args: argparse.Namespace) -> int:
    cfg = resolve_config(args)
    out = Path(args.out) if args.out else default_out(cfg)
    resumed = _resumed(out, cfg, args.overwrite)
    if resumed is not None and len(resumed) >= cfg.episodes:
        summary = (
            json.loads((out / "summary.json").read_text())
            if (out / "summary.json").exists()
            else summarise(cfg, resumed, 0.0)
        )
        print(f"{out} already holds a finished run of this config; not re-run.")
        print_summary(summary, out)
        return 0
    # Built before anything is written: a robot whose gripper cannot work is refused here.
    world = _make_world(cfg)
    done = resumed if resumed is not None else _start_out(out, cfg, args.overwrite)
    summary = execute(cfg, out, done, progress=not args.quiet, world=world)
    print_summary(summary, out)
    return 0


def _make_world(cfg: RunConfig):
    return family(cfg.env).world(cfg.world)


def _resumed(out: Path, cfg: RunConfig, overwrite: bool) -> list[dict] | None:
    """The episodes already finished in ``out`` by a run of the same config (``None``: a new run).
    Validates ``out`` and writes nothing."""
    if out.exists() and not out.is_dir():
        raise ValidationError(f"--out {out} exists and is not a directory")
    saved = out / "config.yaml"
    if not saved.exists() or overwrite:
        return None
    # through the dataclass: a field added since the run started takes its default
    old = to_dict(from_dict(RunConfig, load_yaml(saved)))
    diff = _first_difference(old, to_dict(cfg), ignore={"episodes"})
    if diff:
        raise ConfigError(
            f"{out} holds a run with a different config ({diff}); use another --out or --overwrite"
        )
    return read_jsonl(out / "episodes.jsonl") if (out / "episodes.jsonl").exists() else []


def _start_out(out: Path, cfg: RunConfig, overwrite: bool) -> list[dict]:
    """Start a new run in ``out``: its resolved config, and no episodes yet."""
    if overwrite and out.exists():
        for name in ("config.yaml", "meta.json", "events.jsonl", "episodes.jsonl", "summary.json"):
            (out / name).unlink(missing_ok=True)
        shutil.rmtree(out / "adapted", ignore_errors=True)
    out.mkdir(parents=True, exist_ok=True)
    dump_yaml(cfg, out / "config.yaml")
    atomic_write_json(out / "meta.json", run_metadata())  # the commit and versions, as adapt's
    return []


def _first_difference(old: Any, new: Any, ignore: set[str], path: str = "") -> str:
    if isinstance(old, dict) and isinstance(new, dict):
        for key in sorted(set(old) | set(new)):
            if key in ignore and not path:
                continue
            d = _first_difference(old.get(key), new.get(key), ignore, f"{path}.{key}" if path else key)
            if d:
                return d
        return ""
    if isinstance(old, list | tuple) and isinstance(new, list | tuple):
        old, new = list(old), list(new)
    return "" if old == new else f"{path}: {old!r} there, {new!r} now"


def execute(cfg: RunConfig, out: Path, done: list[dict], progress: bool = True, world=None) -> dict:
    """Run the remaining episodes of ``cfg`` into ``out`` (in ``world``, else a new one) and write
    the summary."""
    import torch  # lazy: torch (learned executors run in-process; keep one thread)

    torch.set_num_threads(1)
    fam = family(cfg.env)
    world = world if world is not None else _make_world(cfg)
    log = out / "events.jsonl"
    restarted = log.exists() and log.stat().st_size > 0
    events = EventLog(log, run=out.name)
    if restarted:  # a killed run goes on: the events of its unfinished episode come again
        events.emit("restart", episode=len(done))
    planner = make_planner(cfg.agent.planner, timeout_s=cfg.agent.planner_timeout_s)
    library = fam.make_library()
    if cfg.executors:
        import surmount.learning.agents  # noqa: F401  # lazy: torch (registers the loaders of learned executors)

        for d in cfg.executors:
            x = load_executor(d, world.task, fam)
            library.add(dataclasses.replace(x, name=prior_name(x, d)))
            events.emit("executor_loaded", path=d)
    agent = PlanningAgent(
        world, library, planner, cfg.agent, events, record=ExecutorRecord(record_context(fam))
    )
    adapter = None if cfg.adapt is None else OnlineAdapter(cfg.adapt, fam, world, cfg.seed, out, cfg.agent)
    # Without learned executors the agent is not told (it meets the impasse); with them, under the
    # label rule, it is told the novelty's name while it is on, as in the harness's evaluations (Q7:
    # a supplied label), so that §5.2 picks the executor learned for it before the scripted one.
    tell = bool(cfg.executors) and cfg.agent.selection == "label"
    deployment = Deployment(agent, cfg.phases, cfg.seed, adapter, tell_label=tell)
    deployment.resume(done)
    start_wall = time.perf_counter()
    prior_wall = sum(e.get("wall_s", 0.0) for e in done)
    bar = _progress(cfg.episodes, len(done), progress, cfg)
    records = JsonLines(out / "episodes.jsonl")
    steps = sum(e["steps"] for e in done)
    successes = sum(e["success"] for e in done)
    try:
        for ep in range(len(done), cfg.episodes):
            rec = deployment.episode(ep)
            result_steps, result_success = rec["steps"], rec["success"]
            records.write(rec)
            done.append(rec)
            steps += result_steps
            successes += result_success
            if bar is not None:
                elapsed = time.perf_counter() - start_wall
                new_steps = (
                    sum(e["steps"] for e in done[-(ep + 1 - bar.initial) :]) if ep + 1 > bar.initial else 0
                )
                bar.set_postfix_str(
                    f"success={successes / len(done):.2f} steps/s={new_steps / max(elapsed, 1e-9):.0f}"
                )
                bar.update(1)
    finally:
        records.close()
        events.close()
        if bar is not None:
            bar.close()
    wall = prior_wall + (time.perf_counter() - start_wall)
    summary = summarise(cfg, done, wall, planner)
    atomic_write_json(out / "summary.json", summary)
    return summary


def _progress(total: int, initial: int, enabled: bool, cfg: RunConfig):
    if not enabled:
        return None
    return tqdm(
        total=total,
        initial=initial,
        desc=f"{cfg.env}{'/' + str(cfg.novelty) if cfg.novelty else ''}",
        unit="ep",
        dynamic_ncols=True,
    )


def summarise(cfg: RunConfig, episodes: list[dict], wall_s: float, planner=None) -> dict:
    n = len(episodes)
    impasses = Counter(op for e in episodes for op in e["impasses"])
    episodes_with = Counter(op for e in episodes for op in set(e["impasses"]))
    steps = sum(e["steps"] for e in episodes)
    summary = {
        "env": cfg.env,
        "novelty": cfg.novelty.to_config(),
        "inject_at": cfg.inject_at,
        "seed": cfg.seed,
        "episodes": n,
        "successes": sum(bool(e["success"]) for e in episodes),
        "success_rate": round(sum(bool(e["success"]) for e in episodes) / n, 4) if n else 0.0,
        "impasses": dict(sorted(impasses.items())),
        "impasse_rate": {op: round(c / n, 4) for op, c in sorted(episodes_with.items())},
        "mean_steps": round(steps / n, 1) if n else 0.0,
        "steps": steps,
        "wall_s": round(wall_s, 2),
        "steps_per_s": round(steps / wall_s, 1) if wall_s > 0 else None,
    }
    if cfg.novelty and cfg.inject_at:
        post = [e for e in episodes if cfg.phases[0].on(e["episode"])]
        pre = [e for e in episodes if e["episode"] < cfg.inject_at]
        summary["success_rate_pre"] = round(sum(e["success"] for e in pre) / len(pre), 4) if pre else None
        summary["success_rate_post"] = round(sum(e["success"] for e in post) / len(post), 4) if post else None
    if cfg.schedule:
        summary["schedule"] = list(cfg.schedule)
    if cfg.adapt is not None or cfg.remove_at is not None or cfg.schedule:
        summary["remove_at"] = cfg.remove_at
        summary["selection"] = cfg.agent.selection
        summary["novelties"] = summarise_phases(cfg.phases, episodes)
        summary["adaptations"] = [e["adaptation"] for e in episodes if "adaptation" in e]
    if planner is not None and hasattr(planner, "hits"):
        summary["planner"] = {
            "name": planner.name,
            "calls": planner.hits + planner.misses,
            "cache_hits": planner.hits,
        }
    return summary


def print_summary(summary: dict, out: Path) -> None:
    lines = [
        f"environment   {summary['env']}"
        + (
            f"  novelty {summary['novelty']} (from episode {summary['inject_at']})"
            if summary.get("novelty")
            else ""
        ),
        f"episodes      {summary['episodes']}",
        f"successes     {summary['successes']}  (success rate {summary['success_rate']:.2f})",
    ]
    if summary.get("success_rate_pre") is not None or summary.get("success_rate_post") is not None:
        pre, post = (summary.get(k) for k in ("success_rate_pre", "success_rate_post"))
        lines.append(f"before/after  {_rate(pre)} / {_rate(post)}")
    imp = summary.get("impasses") or {}
    lines.append(
        "impasses      "
        + (
            ", ".join(f"{op}: {c} ({summary['impasse_rate'][op]:.0%} of episodes)" for op, c in imp.items())
            if imp
            else "none"
        )
    )
    lines += [_phase_line(p) for p in summary.get("novelties") or ()]
    lines.append(
        f"steps         {summary['steps']} (mean {summary['mean_steps']} per episode, {summary.get('steps_per_s')} steps/s)"
    )
    lines.append(f"wall time     {summary['wall_s']} s")
    lines.append(f"written to    {out}/summary.json, events.jsonl, episodes.jsonl, config.yaml, meta.json")
    print("\n".join(lines))


def _phase_line(p: dict) -> str:
    """One novelty phase of an online run: its impasse, the adaptation, the recovery, the removal."""
    head = f"{'novelty ' + p['novelty']:<13} "
    if p["impasse_episode"] is None:
        text = f"no impasse in {p['episodes']} episodes"
    else:
        accepted = [a for a in p["adaptations"] if a["accepted"]]
        adapted = (
            f"adapted in {accepted[0]['train_steps']} steps ({accepted[0]['stage'] or accepted[0]['executor']})"
            if accepted
            else f"{len(p['adaptations'])} adaptations, none accepted"
        )
        first = (
            f"first success at episode {p['first_success_episode']} ({p['steps_to_first_success']} steps)"
            if p["first_success_episode"] is not None
            else "no success after it"
        )
        text = (
            f"impasse at episode {p['impasse_episode']} ({p['impasse_operator']}), {adapted}, {first}, "
            f"success after {_rate(p['success_rate_after'])}"
        )
    if p.get("remove_at") is not None:
        by = p.get("executors_after_removal", {}).get(p["impasse_operator"] or "", {})
        used = ", ".join(f"{x} x{n}" for x, n in by.items()) or "none"
        text += f"; removed at {p['remove_at']}: success {_rate(p['success_rate_after_removal'])} ({used})"
    return head + text


def _rate(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"
