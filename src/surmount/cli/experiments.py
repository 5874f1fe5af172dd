"""Experiment commands: ``adapt``, ``sweep``, ``table``, ``plot``, ``agents``."""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from surmount.cli.family_options import add_family_options, world_overrides
from surmount.cli.settings import merge_settings, set_overrides
from surmount.config import from_dict, load_yaml
from surmount.envs import DEFAULT_FAMILY
from surmount.errors import ValidationError
from surmount.experiments import report as page
from surmount.experiments.harness import AdaptConfig, run_adaptation, run_dir_name, status
from surmount.experiments.protocol import ProtocolConfig as P
from surmount.experiments.results import plot as make_plot
from surmount.experiments.results import table as make_table
from surmount.experiments.sequence import SequenceConfig, run_sequence
from surmount.experiments.sweep import load_sweep, run_sweep


def _add_protocol_args(p: argparse.ArgumentParser, transfer_help: str) -> None:
    """The protocol's options, shared by ``adapt`` and ``sequence`` (defaults: the paper's, from
    :class:`~surmount.experiments.protocol.ProtocolConfig`), and the family's world options."""
    p.add_argument(
        "--env",
        default=DEFAULT_FAMILY,
        help=f"environment family (see `surmount envs`; default {DEFAULT_FAMILY})",
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--max-steps", type=int, default=P.max_steps, help=f"training-step cap (default {P.max_steps})"
    )
    p.add_argument(
        "--eval-every",
        type=int,
        default=P.eval_every,
        help=f"training steps between evaluations (default {P.eval_every})",
    )
    p.add_argument(
        "--eval-episodes",
        type=int,
        default=P.eval_episodes,
        help=f"full-task episodes per evaluation (default {P.eval_episodes})",
    )
    p.add_argument(
        "--threshold",
        type=float,
        default=P.threshold,
        help=f"convergence success rate (default {P.threshold})",
    )
    add_family_options(p)
    p.add_argument(
        "--set",
        action="extend",
        nargs="+",
        default=[],
        metavar="KEY=VALUE",
        help="hyper-parameter overrides, e.g. --set net_arch=[256,256] gamma=0.95; a dotted key sets one "
        "key of a nested mapping, e.g. residual_sac.gamma=0.9 (the same as 'residual_sac={gamma: 0.9}'); "
        "one or more pairs, repeatable; they win over --agent-config",
    )
    p.add_argument("--transfer", action="store_true", help=transfer_help)


def add_adapt_parser(sub) -> None:
    p = sub.add_parser(
        "adapt",
        help="one adaptation run (the paper's protocol); rerun to resume",
        description="Meet the novelty, hit the impasse, learn a new executor; evaluate the whole agent every --eval-every steps. Writes results.csv, summary.json, config.yaml, meta.json, events.jsonl, TensorBoard logs and checkpoints to --out.",
    )
    p.add_argument(
        "--eval-workers",
        type=int,
        default=1,
        help="processes an evaluation's episodes are spread over (same results; default 1)",
    )
    p.add_argument(
        "--novelty", required=True, help="novelty name(s) joined with + (see `surmount novelties`)"
    )
    p.add_argument(
        "--agent", default="unified", help="adaptation agent (see `surmount agents`; default unified)"
    )
    _add_protocol_args(p, transfer_help="warm start from the closest --prior executor of the same operator")
    p.add_argument(
        "--eval-fallback",
        dest="eval_fallback",
        action="store_true",
        help="after the learned executor fails in an evaluation, try its operator's scripted one (the "
        "paper's agent library; sweep key eval_fallback: true). Default: the learned executor alone",
    )
    p.add_argument(
        "--no-eval-fallback",
        dest="eval_fallback",
        action="store_false",
        help=argparse.SUPPRESS,  # the default since issue 32; kept so that old commands still run
    )
    p.add_argument(
        "--agent-config",
        default=None,
        help="YAML file of the agent's hyper-parameters (see `surmount agents -v`)",
    )
    p.add_argument(
        "--prior",
        action="append",
        default=[],
        metavar="DIR",
        help="a saved executor (a run's executor/ folder) already in the library (repeatable)",
    )
    p.add_argument(
        "--selection",
        default="label",
        help="how the agent that meets the novelty, and every evaluation, picks among an operator's "
        "executors: label (default, the paper's: told the novelty) or observed (told nothing)",
    )
    p.add_argument("--out", default=None, help="run directory (default runs/AGENT__NOVELTY__seedS)")
    p.add_argument(
        "--extend",
        action="store_true",
        help="raise a saved run's --max-steps: a finished run that did not converge goes on from its "
        "last checkpoint (every other option must be the run's own)",
    )
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=adapt)


def adapt(args: argparse.Namespace) -> int:

    params = load_yaml(args.agent_config) if args.agent_config else {}
    merge_settings(params, set_overrides(args.set), where="--set ")
    cfg = from_dict(
        AdaptConfig,
        {
            "env": args.env,
            "novelty": args.novelty,
            "agent": args.agent,
            "seed": args.seed,
            "max_steps": args.max_steps,
            "eval_every": args.eval_every,
            "eval_episodes": args.eval_episodes,
            "threshold": args.threshold,
            "eval_fallback": args.eval_fallback,
            "agent_params": params,
            "world": world_overrides(args, args.env),
            "prior_executors": list(args.prior),
            "transfer": args.transfer,
            "selection": args.selection,
        },
    )
    cfg.validate()
    out = _out_dir(args.out) if args.out else Path("runs") / run_dir_name(cfg)
    summary = run_adaptation(
        cfg, out, progress=not args.quiet, eval_workers=args.eval_workers, extend=args.extend
    )
    _print_story(summary)
    print(
        f"{out}: T_adapt={summary['T_adapt']} success_post={summary['success_post']:.2f} converged={summary['converged']} "
        f"steps={summary['steps']} wall={summary['wall_s']} s"
    )
    return 0


def _print_story(summary: dict) -> None:
    """impasse -> stages tried -> steps -> result, where the agent told it (``describe_run``)."""
    if summary.get("operator") is None:
        print("no impasse: the pre-novelty agent still reaches the goal")
        return
    print(f"impasse on {summary['operator']}")
    for entry in summary.get("story") or []:
        parts = ", ".join(f"{k} {v}" for k, v in entry.items() if k != "stage")
        print(f"  {entry.get('stage', '?')}: {parts}")
    if summary.get("stage_resolved"):
        print(
            f"resolved by {summary['stage_resolved']} ({summary.get('novelty_class')}; plan changed: {summary.get('plan_changed')})"
        )


def add_sweep_parser(sub) -> None:
    p = sub.add_parser(
        "sweep",
        help="run a grid of adaptation runs (local processes or Ray)",
        description="Run agents × novelties × seeds from a strict YAML sweep file. Re-running skips finished runs and resumes unfinished ones.",
    )
    p.add_argument("config", help="sweep YAML file (see sweeps/)")
    p.add_argument("--out", required=True, help="sweep directory (one run directory per run inside)")
    p.add_argument("--workers", type=int, default=2, help="local worker processes (default 2: one per core)")
    p.add_argument(
        "--ray-address", default=None, help="run on a Ray cluster: 'auto', 'HOST:PORT' or 'ray://HOST:PORT'"
    )
    p.set_defaults(func=sweep)


def sweep(args: argparse.Namespace) -> int:

    cfg = load_sweep(args.config)
    total = len(cfg.runs())
    _out_dir(args.out)
    if args.workers < 1:
        raise ValidationError(f"--workers must be >= 1, got {args.workers}")
    summaries = run_sweep(
        cfg,
        Path(args.out),
        workers=args.workers,
        ray_address=args.ray_address,
        plugins=getattr(args, "plugin", ()),
    )

    finished = sum(
        status(Path(args.out) / d.name) == "finished" for d in Path(args.out).iterdir() if d.is_dir()
    )
    print(
        f"sweep {cfg.name}: {finished}/{total} runs finished ({len(summaries)} this time); `surmount table {args.out}` for Table I"
    )
    return 0 if finished >= total else 1


def _out_dir(path: str) -> Path:
    """``--out`` as a directory: one that exists must be a directory (checked before anything runs)."""

    out = Path(path)
    if out.exists() and not out.is_dir():
        raise ValidationError(f"--out {out} exists and is not a directory")
    return out


DIRS_HELP = (
    "sweep directories, or any directories holding run directories; DIR=LABEL shows the runs "
    "under DIR as 'AGENT (LABEL)' (two variants of one agent side by side)"
)


def add_table_parser(sub) -> None:
    p = sub.add_parser(
        "table",
        help="print Table I (Markdown) from run directories",
        description="Print Table I of the paper as Markdown from the run directories under DIR: per "
        "agent and novelty, the success rate after training, T_adapt and the peak evaluated success, "
        "mean ± 95% CI over seeds, the best in bold. A cell that would pool runs of different protocol settings is refused "
        "(--allow-mixed marks it instead).",
    )
    p.add_argument("dir", nargs="+", help=DIRS_HELP)
    p.add_argument(
        "--allow-mixed",
        action="store_true",
        help="mark, instead of refusing, a cell that pools runs of different protocol settings",
    )
    p.set_defaults(func=table)


def table(args: argparse.Namespace) -> int:

    print(make_table(args.dir, allow_mixed=args.allow_mixed))
    return 0


def add_plot_parser(sub) -> None:
    p = sub.add_parser(
        "plot",
        help="plot learning curves from run directories",
        description="Plot the learning curves of the run directories under DIR to a PNG: the "
        "full-task success rate against training steps, a panel per novelty, a line per agent "
        "(mean over seeds, each seed thin, a 95% CI band) and the runs' convergence threshold.",
    )
    p.add_argument("dir", nargs="+", help=DIRS_HELP)
    p.add_argument("--out", required=True, help="output PNG")
    p.set_defaults(func=plot)


def plot(args: argparse.Namespace) -> int:

    print(f"wrote {make_plot(args.dir, args.out)}")
    return 0


def add_agents_parser(sub) -> None:
    p = sub.add_parser(
        "agents",
        help="list the adaptation agents",
        description="List the registered adaptation agents (for `surmount adapt --agent NAME`) with "
        "a line each; -v adds every hyper-parameter and its default (set them with --set KEY=VALUE "
        "or --agent-config FILE).",
    )
    p.add_argument(
        "-v", "--verbose", action="store_true", help="show each agent's hyper-parameters and defaults"
    )
    p.set_defaults(func=agents)


def agents(args: argparse.Namespace) -> int:
    from surmount.learning.agents import AGENTS  # lazy: torch, stable_baselines3 (the agents)

    for name in AGENTS.names():
        cls = AGENTS.get(name)
        print(f"  {name:<14} {AGENTS.description(name)}")
        if args.verbose and dataclasses.is_dataclass(cls.Config):
            for f in dataclasses.fields(cls.Config):
                default = f.default if f.default is not dataclasses.MISSING else f.default_factory()  # type: ignore[misc,operator]
                print(f"      {f.name} = {default!r}")
    return 0


def add_sequence_parser(sub) -> None:
    p = sub.add_parser(
        "sequence",
        help="the paper's novelty sequence (Hole → Elevated → Obstacle → Door → Light-off)",
        description="Adapt to each novelty in order, evaluating before it, right after it, after training, and every earlier novelty again (forgetting). Writes DIR/sequence.csv and one run directory per novelty; rerun to resume.",
    )
    p.add_argument(
        "--agent", default="hygoal", help="adaptation agent (see `surmount agents`; default hygoal)"
    )
    p.add_argument(
        "--novelties",
        default="",
        help="comma-separated order (default: the family's, for Pick&Place the paper's)",
    )
    _add_protocol_args(
        p, transfer_help="warm start each new executor from the closest earlier one (default: from scratch)"
    )
    p.add_argument(
        "--selection",
        default="label",
        help="comma-separated rules each phase is evaluated under: label (the paper's, told the "
        "novelty), observed (told nothing); default label",
    )
    p.add_argument(
        "--adapt-selection",
        default="label",
        help="the rule of the adaptation runs, which meet each novelty with the earlier phases' "
        "executors: label (default, told the novelty) or observed (told nothing)",
    )
    p.add_argument("--out", required=True)
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=sequence)


def sequence(args: argparse.Namespace) -> int:

    cfg = from_dict(
        SequenceConfig,
        {
            "env": args.env,
            "world": world_overrides(args, args.env),
            "agent": args.agent,
            "seed": args.seed,
            "novelties": [n.strip() for n in args.novelties.split(",") if n.strip()],
            "max_steps": args.max_steps,
            "eval_every": args.eval_every,
            "eval_episodes": args.eval_episodes,
            "threshold": args.threshold,
            "agent_params": set_overrides(args.set),
            "transfer": args.transfer,
            "selections": [s.strip() for s in args.selection.split(",") if s.strip()],
            "adapt_selection": args.adapt_selection,
        },
    )
    rows = run_sequence(cfg, Path(args.out), progress=not args.quiet)
    print(
        f"{'novelty':<10} {'phase':<15} {'evaluated on':<12} {'selection':<9} success  learned executors used"
    )
    for r in rows:
        print(
            f"{r['novelty']:<10} {r['phase']:<15} {r['evaluated_on']:<12} {r['selection']:<9} "
            f"{float(r['success_rate']):.2f}     {r['executors'] or '-'}"
        )
    print(f"written to {args.out}/sequence.csv")
    return 0


def add_report_parser(sub) -> None:
    p = sub.add_parser(
        "report",
        help="write the results page (BENCHMARKS.md) from committed run directories",
        description="Every table of the page is `surmount table` of the run directories that "
        "benchmarks/report.yaml names; --check fails (exit 1) when the committed page differs.",
    )
    p.add_argument("--config", default="benchmarks/report.yaml", help="the page's sections (YAML)")
    p.add_argument("--out", default="BENCHMARKS.md", help="the page (default BENCHMARKS.md)")
    p.add_argument("--check", action="store_true", help="compare instead of writing; exit 1 when it differs")
    p.set_defaults(func=report)


def report(args: argparse.Namespace) -> int:

    if args.check:
        problem = page.check(args.config, args.out)
        if problem is not None:
            print(problem, file=sys.stderr)
            return 1
        print(f"{args.out} is up to date")
        return 0
    print(f"wrote {page.write(args.config, args.out)}")
    return 0
