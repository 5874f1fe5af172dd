"""Results from run directories only: Table I (Markdown) and learning curves (PNG)."""

from __future__ import annotations

import csv
import json
import math
import warnings
from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from surmount.envs import DEFAULT_FAMILY
from surmount.envs.family import family
from surmount.errors import UnknownNameError, ValidationError
from surmount.io import atomic_output, check_output_file


@dataclass
class Run:
    path: Path
    agent: str
    novelty: str
    seed: int
    curve: list[tuple[int, float]]
    summary: dict | None
    max_steps: int
    threshold: float
    env: str | None = None
    """The environment family (None: :data:`~surmount.envs.DEFAULT_FAMILY`)."""
    protocol: dict = field(default_factory=dict)
    """The settings a table must not pool across (:data:`PROTOCOL_KEYS`, from ``config.yaml``)."""
    commit: str | None = None
    """The commit the run started on (``meta.json``; None where it has none)."""

    @property
    def finished(self) -> bool:
        return self.summary is not None

    @property
    def converged(self) -> bool:
        if self.summary is not None:
            return bool(self.summary.get("converged", self.t_adapt < self.max_steps))
        return any(v >= self.threshold for _, v in self.curve)

    @property
    def t_adapt(self) -> int:
        """Steps to the first evaluation ≥ threshold; the cap if none (also for unfinished runs)."""
        if self.summary is not None:
            return int(self.summary["T_adapt"])
        return next((s for s, v in self.curve if v >= self.threshold), self.max_steps)

    @property
    def success_post(self) -> float:
        if self.summary is not None:
            return float(self.summary["success_post"])
        first = next((v for s, v in self.curve if v >= self.threshold), None)
        return first if first is not None else (self.curve[-1][1] if self.curve else 0.0)


PROTOCOL_KEYS = (
    "env",
    "max_steps",
    "eval_every",
    "eval_episodes",
    "threshold",
    "eval_seed",
    "eval_fallback",
    "world",
)
"""A run's settings that one table cell may not mix (issue 32): runs of different caps, evaluation
sizes, thresholds, evaluation seeds, fallback settings, families or world options measure different
things. ``eval_fallback`` missing from an old ``config.yaml`` is the default of its time, true."""
OLD_DEFAULTS = {
    "eval_fallback": True,
    "eval_seed": 100_000,
    "eval_every": 20_000,
    "eval_episodes": 20,
    "world": {},
}


def protocol_of(cfg: dict) -> dict:
    """The :data:`PROTOCOL_KEYS` of a saved ``config.yaml``."""
    return {k: cfg.get(k, OLD_DEFAULTS.get(k)) for k in PROTOCOL_KEYS}


def labelled_root(spec: str | Path) -> tuple[Path, str | None]:
    """``DIR`` or ``DIR=LABEL`` (a directory whose name holds ``=`` is taken whole)."""
    text = str(spec)
    if Path(text).is_dir() or "=" not in text:
        return Path(text), None
    path, label = text.rsplit("=", 1)
    if not label.strip():
        raise ValidationError(f"an empty label in {text!r}: DIR=LABEL names its runs 'AGENT (LABEL)'")
    return Path(path), label.strip()


def load_runs(root: str | Path | list) -> list[Run]:
    """Every run directory under ``root`` (one directory or several; a run dir holds
    ``config.yaml`` and ``results.csv``). A root given as ``DIR=LABEL`` shows its runs as
    ``AGENT (LABEL)``: two variants of one agent, each in a directory of its own, side by side."""
    specs = list(root) if isinstance(root, list | tuple) else [root]
    roots = [labelled_root(r) for r in specs]
    for r, _ in roots:
        if not r.is_dir():
            raise ValidationError(f"no such directory: {r}")
    runs = []
    # by path alone: a directory given twice, once with a label, has a None and a str to compare
    found = sorted(((p, label) for r, label in roots for p in r.rglob("config.yaml")), key=lambda x: x[0])
    for cfg_path, label in found:
        d = cfg_path.parent
        if not (d / "results.csv").exists():
            continue
        cfg = yaml.safe_load(cfg_path.read_text()) or {}
        if "agent" not in cfg or "novelty" not in cfg:
            continue
        with open(d / "results.csv") as f:
            curve = [(int(r["steps"]), float(r["success_rate"])) for r in csv.DictReader(f)]
        summary = json.loads((d / "summary.json").read_text()) if (d / "summary.json").exists() else None
        meta = json.loads((d / "meta.json").read_text()) if (d / "meta.json").exists() else {}
        runs.append(
            Run(
                d,
                cfg["agent"] if label is None else f"{cfg['agent']} ({label})",
                cfg["novelty"],
                int(cfg["seed"]),
                curve,
                summary,
                int(cfg["max_steps"]),
                float(cfg.get("threshold", 0.8)),
                cfg.get("env"),
                protocol_of(cfg),
                meta.get("git_commit"),
            )
        )
    if not runs:
        raise ValidationError(
            f"no run directories (config.yaml + results.csv) under {', '.join(str(r) for r, _ in roots)}"
        )
    return runs


def mean_ci(values: list[float]) -> tuple[float, float]:
    """Mean and the half-width of its 95% confidence interval (Student t; 0 for one value)."""
    n = len(values)
    m = sum(values) / n
    if n < 2:
        return m, 0.0
    from scipy import stats  # lazy: scipy (heavy, and only an interval needs it)

    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    return m, float(stats.t.ppf(0.975, n - 1)) * sd / math.sqrt(n)


def novelty_order(envs: Iterable[str | None]) -> list[str]:
    """The novelty orders of the families ``envs`` (None: the default family), joined.

    A family not registered in this process (one a test defined) adds nothing.
    """
    order: list[str] = []
    for env in sorted({e or DEFAULT_FAMILY for e in envs}):
        try:
            order += [n for n in family(env).novelty_order if n not in order]
        except UnknownNameError:
            continue
    return order


def _order(runs: list[Run]) -> list[str]:
    """The runs' novelties in their families' order; compositions and unknown ones after, by name."""
    order = novelty_order(r.env for r in runs)
    novelties = {r.novelty for r in runs}
    return sorted(novelties, key=lambda n: (order.index(n) if n in order else len(order), n))


def _mixed(group: list[Run]) -> list[str]:
    """The protocol settings in which the runs of one cell differ."""
    return [
        k for k in PROTOCOL_KEYS if len({json.dumps(r.protocol.get(k), sort_keys=True) for r in group}) > 1
    ]


def table(root, allow_mixed: bool = False) -> str:
    """Table I: success rate and T_adapt (×10³ steps), then each run's peak evaluated success; mean
    ± 95% CI over seeds and n in every cell.

    A cell never pools runs of different protocol settings (:data:`PROTOCOL_KEYS`): that is a
    :class:`ValidationError` naming the cell and the setting, unless ``allow_mixed``, which marks
    such a cell ``(mixed: KEY)``. A T_adapt cell whose runs did not all converge is a lower bound:
    ``> cap`` when none did, else ``≥ mean (k/n converged)`` with the others counted at their cap;
    only cells whose runs all converged compete for bold.
    """
    runs = load_runs(root)
    groups: dict[tuple[str, str], list[Run]] = defaultdict(list)
    for r in runs:
        groups[(r.agent, r.novelty)].append(r)
    mixed = {k: _mixed(g) for k, g in groups.items()}
    for (agent, novelty), keys in mixed.items():
        if keys and not allow_mixed:
            values = sorted(
                {json.dumps(r.protocol.get(keys[0]), sort_keys=True) for r in groups[(agent, novelty)]}
            )
            raise ValidationError(
                f"the cell {agent} × {novelty} pools runs of different {keys[0]} ({', '.join(values)}); "
                "give the variants separate directories (DIR=LABEL) or pass --allow-mixed to mark the cell"
            )
    agents = sorted({r.agent for r in runs})
    novelties = _order(runs)
    big = max(r.max_steps for r in runs) >= 100_000
    lines = []
    for title, metric, best_is_max, fmt, is_t in (
        ("Success rate (post-training)", lambda r: r.success_post, True, "{:.2f} ± {:.2f}", False),
        (
            "T_adapt (×10³ env steps)",
            lambda r: r.t_adapt / 1000.0,
            False,
            "{:.0f} ± {:.0f}" if big else "{:.2f} ± {:.2f}",
            True,
        ),
        # Not in the paper's table: SAC's evaluations swing from one interval to the next, and
        # under a reduced cap the best evaluation says what a run reached at all.
        (
            "Peak evaluated success (best evaluation of each run)",
            lambda r: max((v for _, v in r.curve), default=0.0),
            True,
            "{:.2f} ± {:.2f}",
            False,
        ),
    ):
        stats = {k: mean_ci([metric(r) for r in v]) for k, v in groups.items()}
        complete = {k: (not is_t) or all(r.converged for r in v) for k, v in groups.items()}
        lines.append(f"**{title}**\n")
        lines.append("| agent | " + " | ".join(novelties) + " |")
        lines.append("|---|" + "---|" * len(novelties))
        best = {}
        for n in novelties:
            every = [stats[(a, n)][0] for a in agents if (a, n) in stats]
            vals = [stats[(a, n)][0] for a in agents if (a, n) in stats and complete[(a, n)]]
            if vals and max(every) - min(every) > 1e-12:  # a tie everywhere has no best
                best[n] = max(vals) if best_is_max else min(vals)
        for a in agents:
            cells = []
            for n in novelties:
                if (a, n) not in stats:
                    cells.append("–")
                    continue
                m, ci = stats[(a, n)]
                g = groups[(a, n)]
                k = sum(r.converged for r in g)
                if is_t and k == 0:
                    caps = sorted({r.max_steps for r in g})
                    cell = "> " + "/".join(f"{c / 1000:g}" for c in caps)
                elif is_t and k < len(g):
                    cell = "≥ " + fmt.format(m, ci) + f" ({k}/{len(g)} converged)"
                else:
                    cell = fmt.format(m, ci)
                    if len(agents) > 1 and complete[(a, n)] and n in best and abs(m - best[n]) < 1e-12:
                        cell = f"**{cell}**"
                unfinished = sum(not r.finished for r in g)
                cell += f" (n={len(g)}" + (f", {unfinished} unfinished" if unfinished else "") + ")"
                if mixed[(a, n)]:
                    cell += f" (mixed: {', '.join(mixed[(a, n)])})"
                cells.append(cell)
            lines.append(f"| {a} | " + " | ".join(cells) + " |")
        lines.append("")
    lines.append(_protocol_line(runs))
    return "\n".join(lines)


def _protocol_line(runs: list[Run]) -> str:
    """The settings of the table's runs, said once under it."""

    def values(key: str) -> str:
        return ", ".join(sorted({json.dumps(r.protocol.get(key), sort_keys=True) for r in runs}))

    fallback = {r.protocol.get("eval_fallback") for r in runs}
    alone = (
        "learned executor alone"
        if fallback == {False}
        else ("scripted fallback after the learned executor" if fallback == {True} else "fallback mixed")
    )
    commits = sorted({r.commit[:7] if r.commit else "no meta.json" for r in runs})
    return (
        f"Cap {values('max_steps')} steps, {values('eval_episodes')} evaluation episodes every "
        f"{values('eval_every')} steps, threshold {values('threshold')}, {alone}. "
        "T_adapt: training steps at the first evaluation reaching the threshold (a run that does not "
        "converge counts at its cap, and its cell is a lower bound). Mean ± 95% CI (Student t) over "
        f"seeds. Commits: {', '.join(commits)}."
    )


def plot(root, out: str | Path) -> Path:
    """Learning curves: success vs training steps, mean and 95% CI band over seeds, a panel per novelty."""
    import matplotlib  # lazy: matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: matplotlib

    out = check_output_file(out, suffix=".png")
    runs = load_runs(root)
    novelties = _order(runs)
    agents = sorted({r.agent for r in runs})
    fig, axes = plt.subplots(
        1, len(novelties), figsize=(4.2 * len(novelties), 3.6), squeeze=False, sharey=True
    )
    colors = {a: plt.cm.tab10(i % 10) for i, a in enumerate(agents)}
    for ax, novelty in zip(axes[0], novelties, strict=True):
        for agent in agents:
            group = [r for r in runs if r.agent == agent and r.novelty == novelty and r.curve]
            if not group:
                continue
            grid = sorted({s for r in group for s, _ in r.curve})
            ys = np.array([[_value(r, s) for s in grid] for r in group])
            x = np.array(grid) / 1000.0
            n = (~np.isnan(ys)).sum(axis=0)
            with warnings.catch_warnings():  # a step no run reached yet is NaN, not a warning
                warnings.simplefilter("ignore", RuntimeWarning)
                mean = np.nanmean(ys, axis=0)
            for y in ys:  # each seed, thin: with few seeds the band alone hides what happened
                ax.plot(x, y, color=colors[agent], alpha=0.35, linewidth=0.8)
            ax.plot(x, mean, color=colors[agent], linewidth=2, label=f"{agent} (n={len(group)})")
            if len(group) > 1:
                from scipy import stats  # lazy: scipy

                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)
                    sd = np.nanstd(ys, axis=0, ddof=1)
                    half = np.where(n > 1, stats.t.ppf(0.975, np.maximum(n - 1, 1)) * sd / np.sqrt(n), np.nan)
                ax.fill_between(
                    x, np.clip(mean - half, 0, 1), np.clip(mean + half, 0, 1), color=colors[agent], alpha=0.15
                )
        ax.legend(loc="upper left", fontsize=8)
        for threshold in sorted({r.threshold for r in runs if r.novelty == novelty}):
            ax.axhline(threshold, color="grey", linestyle="--", linewidth=1)  # the runs' own
        ax.set_title(novelty)
        ax.set_xlabel("training steps (×10³)")
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("success rate (full task)")
    fig.tight_layout()
    try:
        with atomic_output(out) as tmp:
            fig.savefig(tmp, dpi=120)
    finally:
        plt.close(fig)
    return out


def _value(run: Run, step: int) -> float:
    """A run's success at ``step``: a converged run stopped training and its success is carried
    forward (the protocol's value); an unfinished or capped run has no value past its last evaluation."""
    if step > run.curve[-1][0] and not (run.summary or {}).get("converged"):
        return float("nan")
    return _at(run.curve, step)


def _at(curve: list[tuple[int, float]], step: int) -> float:
    value = curve[0][1]
    for s, v in curve:
        if s <= step:
            value = v
    return value
