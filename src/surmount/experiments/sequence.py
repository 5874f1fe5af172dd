"""The novelty sequence of the paper (prior-work-notes §5.5).

The environment family's novelties in its novelty order (the paper's: Hole → Elevated → Obstacle
→ Door → Light-off). For each novelty: evaluate the current agent before the novelty and right
after it, adapt (an adaptation run whose library holds every executor learned so far), evaluate
after training, and re-evaluate every earlier novelty (forgetting). Each adaptation is a run
directory ``DIR/NN_<novelty>/`` that ``surmount table`` and ``surmount plot`` read; the phases go
to ``DIR/sequence.csv``. Rerunning resumes.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from surmount.config import dump_yaml
from surmount.envs import DEFAULT_FAMILY
from surmount.envs.family import family
from surmount.experiments.evaluator import EvaluationSpec, Evaluator, WorldSpec, novelty_field
from surmount.experiments.harness import AdaptConfig, run_adaptation
from surmount.experiments.protocol import ProtocolConfig
from surmount.experiments.rundir import check_saved_config
from surmount.io import atomic_write_text
from surmount.novelties import NoveltySpec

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
class SequenceConfig(ProtocolConfig):
    """A novelty sequence: the protocol's fields (:class:`ProtocolConfig`) and what is adapted."""

    agent: str = "hygoal"
    seed: int = 0
    novelties: tuple[NoveltySpec, ...] = ()
    """The novelties in order (each parsed once, here); empty: the family's novelty order (the
    paper's sequence)."""
    agent_params: dict[str, Any] = field(default_factory=dict)
    env: str = DEFAULT_FAMILY
    world: dict[str, Any] = field(default_factory=dict)
    """Simulator settings of the environment family."""
    transfer: bool = False
    """Warm start each new executor from the closest earlier one (Q3 of §12: default from scratch)."""

    def __post_init__(self) -> None:
        super().__post_init__()
        names = self.novelties or family(self.env).novelty_order  # saved resolved (STYLE habit 5)
        specs = tuple(novelty_field(n, self.env, where="novelties") for n in names)
        object.__setattr__(self, "novelties", specs)

    def run_config(self, novelty: NoveltySpec, prior: tuple[str, ...]) -> AdaptConfig:
        """The adaptation run for one novelty of the sequence, with the executors learned before it."""
        return AdaptConfig(
            **self.protocol_fields(),
            env=self.env,
            novelty=novelty,
            agent=self.agent,
            seed=self.seed,
            agent_params=dict(self.agent_params),
            world=dict(self.world),
            prior_executors=prior,
            transfer=self.transfer,
        )


def run_sequence(cfg: SequenceConfig, out: Path, progress: bool = True) -> list[dict[str, Any]]:
    """Run (or resume) the sequence into ``out``; returns the rows of ``sequence.csv``."""
    out = Path(out)
    for novelty in cfg.novelties:  # every name and value checked before anything is written
        cfg.run_config(novelty, ()).validate()
    check_saved_config(out / "sequence.yaml", cfg, what="sequence")
    out.mkdir(parents=True, exist_ok=True)
    dump_yaml(cfg, out / "sequence.yaml")
    rows: list[dict[str, Any]] = _read_rows(out)
    done = {(r["index"], r["phase"], r["evaluated_on"]) for r in rows}
    prior: list[str] = []
    for i, novelty in enumerate(cfg.novelties):
        run_cfg = cfg.run_config(novelty, tuple(prior))
        run_cfg.validate()
        run_dir = out / f"{i + 1:02d}_{novelty}"
        if (i, "pre_novelty", "none") not in done:
            rows.append(_evaluate(run_cfg, i, "pre_novelty", None))
        if (i, "post_injection", str(novelty)) not in done:
            rows.append(_evaluate(run_cfg, i, "post_injection", novelty))
        _write(out, rows)
        summary = run_adaptation(run_cfg, run_dir, progress=progress)
        if (run_dir / "executor" / "executor.json").exists():
            prior.append(str(run_dir / "executor"))
        if (i, "post_training", str(novelty)) not in done:
            rows.append(_trained_row(i, novelty, summary))
        after = cfg.run_config(novelty, tuple(prior))
        for earlier in cfg.novelties[:i]:
            if (i, "forgetting", str(earlier)) not in done:
                rows.append(_evaluate(after, i, "forgetting", earlier))
        _write(out, rows)
    return rows


def _evaluate(run_cfg: AdaptConfig, index: int, phase: str, on: NoveltySpec | None) -> dict[str, Any]:
    """Evaluate the library (base + ``run_cfg``'s prior executors) on ``on`` (None: no novelty).

    The agent is told ``run_cfg``'s novelty when no novelty is applied (the pre-novelty phase).
    """
    world = WorldSpec(run_cfg.env, dict(run_cfg.world), on or NoveltySpec(), run_cfg.seed)
    patterns = (on or run_cfg.novelty).patterns
    spec = EvaluationSpec(
        world,
        run_cfg.eval_episodes,
        run_cfg.eval_seed,
        patterns,
        run_cfg.prior_executors,
        run_cfg.eval_fallback,
    )
    with Evaluator(spec) as evaluator:
        scores = evaluator.evaluate()
    return {
        "index": index,
        "novelty": str(run_cfg.novelty),
        "phase": phase,
        "evaluated_on": str(on) if on else "none",
        "success_rate": scores.success_rate,
        "operator_success_rate": scores.operator_success_rate,
        "steps": "",
    }


def _trained_row(index: int, novelty: NoveltySpec, summary: dict[str, Any]) -> dict[str, Any]:
    return {
        "index": index,
        "novelty": str(novelty),
        "phase": "post_training",
        "evaluated_on": str(novelty),
        "success_rate": summary["success_post"],
        "operator_success_rate": "",
        "steps": summary["steps"],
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
