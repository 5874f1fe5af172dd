"""The novelty sequence of the paper (prior-work-notes §5.5).

Hole → Elevated → Obstacle → Door → Light-off, in order. For each novelty: evaluate the current
agent before the novelty and right after it, adapt (an adaptation run whose library holds every
executor learned so far), evaluate after training, and re-evaluate every earlier novelty
(forgetting). Each adaptation is a run directory ``DIR/NN_<novelty>/`` that ``surmount table`` and
``surmount plot`` read; the phases go to ``DIR/sequence.csv``. Rerunning resumes.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from surmount.config import dump_yaml, from_dict, load_yaml, to_dict
from surmount.errors import ConfigError
from surmount.experiments.harness import AdaptConfig, _Run, run_adaptation
from surmount.io import atomic_write_text

PAPER_ORDER = ("Hole", "Elevated", "Obstacle", "Door", "Lightoff")
SEQUENCE_COLUMNS = (
    "index",
    "novelty",
    "phase",
    "evaluated_on",
    "success_rate",
    "operator_success_rate",
    "steps",
)


@dataclass(frozen=True)
class SequenceConfig:
    agent: str = "hygoal"
    seed: int = 0
    novelties: tuple[str, ...] = PAPER_ORDER
    max_steps: int = 500_000
    eval_every: int = 20_000
    eval_episodes: int = 20
    threshold: float = 0.8
    agent_params: dict[str, Any] = field(default_factory=dict)
    env: str = "PickPlaceCan"
    transfer: bool = False
    """Warm start each new executor from the closest earlier one (Q3 of §12: default from scratch)."""

    def run_config(self, novelty: str, prior: tuple[str, ...]) -> AdaptConfig:
        """The adaptation run for one novelty of the sequence, with the executors learned before it."""
        return AdaptConfig(
            env=self.env,
            novelty=novelty,
            agent=self.agent,
            seed=self.seed,
            max_steps=self.max_steps,
            eval_every=self.eval_every,
            eval_episodes=self.eval_episodes,
            threshold=self.threshold,
            agent_params=dict(self.agent_params),
            prior_executors=prior,
            transfer=self.transfer,
        )


def run_sequence(cfg: SequenceConfig, out: Path, progress: bool = True) -> list[dict[str, Any]]:
    out = Path(out)
    for novelty in cfg.novelties:  # every name and value checked before anything is written
        cfg.run_config(novelty, ()).validate()
    saved = out / "sequence.yaml"
    # through the dataclass: a field added since the sequence started takes its default
    if saved.exists() and to_dict(from_dict(SequenceConfig, load_yaml(saved))) != to_dict(cfg):
        raise ConfigError(f"{out} holds a sequence with a different config; use another --out")
    out.mkdir(parents=True, exist_ok=True)
    dump_yaml(cfg, saved)
    rows: list[dict[str, Any]] = _read_rows(out)
    done = {(r["index"], r["phase"], r["evaluated_on"]) for r in rows}
    prior: list[str] = []
    for i, novelty in enumerate(cfg.novelties):
        run_cfg = cfg.run_config(novelty, tuple(prior))
        run_cfg.validate()
        run_dir = out / f"{i + 1:02d}_{novelty}"
        if (i, "pre_novelty", "none") not in done:
            rows.append(_evaluate(cfg, run_cfg, run_dir, i, "pre_novelty", None))
        if (i, "post_injection", novelty) not in done:
            rows.append(_evaluate(cfg, run_cfg, run_dir, i, "post_injection", novelty))
        _write(out, rows)
        summary = run_adaptation(run_cfg, run_dir, progress=progress)
        if (run_dir / "executor" / "executor.json").exists():
            prior.append(str(run_dir / "executor"))
        if (i, "post_training", novelty) not in done:
            rows.append(
                {
                    "index": i,
                    "novelty": novelty,
                    "phase": "post_training",
                    "evaluated_on": novelty,
                    "success_rate": summary["success_post"],
                    "operator_success_rate": "",
                    "steps": summary["steps"],
                }
            )
        for _j, earlier in enumerate(cfg.novelties[:i]):
            if (i, "forgetting", earlier) not in done:
                rows.append(
                    _evaluate(
                        cfg, replace(run_cfg, prior_executors=tuple(prior)), run_dir, i, "forgetting", earlier
                    )
                )
        _write(out, rows)
    return rows


def _evaluate(
    cfg: SequenceConfig, run_cfg: AdaptConfig, run_dir: Path, index: int, phase: str, on: str | None
) -> dict[str, Any]:
    """Evaluate the library (base + prior executors) on ``on`` (None: no novelty)."""
    from surmount.envs.families import family
    from surmount.novelties import apply_novelties
    from surmount.planning import make_planner

    runner = _Run(replace(run_cfg, novelty=on or run_cfg.novelty), run_dir, progress=False)
    fam = family(cfg.env)
    runner.fam = fam
    runner.world = fam.make_world(from_dict(fam.config_cls, {}))
    if on:
        apply_novelties(runner.world, on, seed=cfg.seed)
    runner.planner = make_planner()
    ev = runner._evaluate_executor(None, 0, 0.0)
    runner.world.close()
    runner.events.close()
    return {
        "index": index,
        "novelty": run_cfg.novelty,
        "phase": phase,
        "evaluated_on": on or "none",
        "success_rate": ev.success_rate,
        "operator_success_rate": ev.operator_success_rate,
        "steps": "",
    }


def _read_rows(out: Path) -> list[dict[str, Any]]:
    p = out / "sequence.csv"
    if not p.exists():
        return []
    with open(p) as f:
        return [{**r, "index": int(r["index"])} for r in csv.DictReader(f)]


def _write(out: Path, rows: list[dict[str, Any]]) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=SEQUENCE_COLUMNS, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow(r)
    atomic_write_text(out / "sequence.csv", buf.getvalue())
