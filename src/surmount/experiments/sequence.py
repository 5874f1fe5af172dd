"""The novelty sequence of the paper (prior-work-notes §5.5).

The environment family's novelties in its novelty order (the paper's: Hole → Elevated → Obstacle
→ Door → Light-off). For each novelty: evaluate the current agent before the novelty and right
after it, adapt (an adaptation run whose library holds every executor learned so far), evaluate
after training, and re-evaluate every earlier novelty (forgetting; after the last phase also the
pre-novelty task). Each evaluation runs under every rule of ``selections``: the paper's label rule
and the observed one, told nothing (:mod:`surmount.executors.selection`). Each adaptation is a run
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
from surmount.errors import ValidationError
from surmount.executors.selection import SELECTIONS, check_selection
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
    "selection",
    "success_rate",
    "operator_success_rate",
    "steps",
    "library_size",
    "executors",
)
"""``selection``: the rule that chose among the executors (``label``, told the novelty evaluated
on; ``observed``, told nothing); ``library_size``: the executors learned before this evaluation;
``executors``: each learned executor that ran, ``name:episodes``, ``;``-separated."""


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
    selections: tuple[str, ...] = ("label",)
    """The selection rules each phase is evaluated under (``label``, ``observed``; see
    :attr:`~surmount.agent.AgentConfig.selection`): one row per rule."""
    adapt_selection: str = "label"
    """The rule of the adaptation runs (:attr:`~surmount.experiments.harness.AdaptConfig.selection`):
    ``label``, told the novelty they adapt to (the paper's); ``observed``, told nothing, so that an
    earlier phase's repair that serves the new novelty is found without its name."""

    def __post_init__(self) -> None:
        super().__post_init__()
        check_selection(self.adapt_selection, "adapt_selection")
        bad = [s for s in self.selections if s not in SELECTIONS]
        if bad or not self.selections or len(set(self.selections)) < len(self.selections):
            raise ValidationError(
                f"selections must be distinct names among {', '.join(SELECTIONS)}, got {list(self.selections)}"
            )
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
            selection=self.adapt_selection,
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
    done = {(r["index"], r["phase"], r["evaluated_on"], r["selection"]) for r in rows}

    def evaluate(run_cfg: AdaptConfig, i: int, phase: str, on: NoveltySpec | None) -> None:
        for selection in cfg.selections:
            if (i, phase, str(on) if on else "none", selection) not in done:
                rows.append(_evaluate(run_cfg, i, phase, on, selection))

    prior: list[str] = []
    for i, novelty in enumerate(cfg.novelties):
        run_cfg = cfg.run_config(novelty, tuple(prior))
        run_cfg.validate()
        run_dir = out / f"{i + 1:02d}_{novelty}"
        evaluate(run_cfg, i, "pre_novelty", None)
        evaluate(run_cfg, i, "post_injection", novelty)
        _write(out, rows)
        summary = run_adaptation(run_cfg, run_dir, progress=progress)
        if (run_dir / "executor" / "executor.json").exists():
            prior.append(str(run_dir / "executor"))
        if (i, "post_training", str(novelty), "label") not in done:
            rows.append(_trained_row(i, novelty, summary, len(prior)))
        after = cfg.run_config(novelty, tuple(prior))
        for earlier in cfg.novelties[:i]:
            evaluate(after, i, "forgetting", earlier)
        if i == len(cfg.novelties) - 1:  # the pre-novelty task after the last phase (the others':
            evaluate(after, i, "forgetting", None)  # the next phase's pre_novelty row)
        _write(out, rows)
    return rows


def _evaluate(
    run_cfg: AdaptConfig, index: int, phase: str, on: NoveltySpec | None, selection: str = "label"
) -> dict[str, Any]:
    """Evaluate the library (base + ``run_cfg``'s prior executors) on ``on`` (None: no novelty).

    Under the ``label`` rule the agent is told the novelty evaluated on, and ``run_cfg``'s when
    none is applied (the pre-novelty phases: the paper's agent still believes it); under
    ``observed`` it is told nothing.
    """
    world = WorldSpec(run_cfg.env, dict(run_cfg.world), on or NoveltySpec(), run_cfg.seed)
    patterns = (on or run_cfg.novelty).patterns if selection == "label" else frozenset()
    spec = EvaluationSpec(
        world,
        run_cfg.eval_episodes,
        run_cfg.eval_seed,
        patterns,
        run_cfg.prior_executors,
        run_cfg.eval_fallback,
        selection,
    )
    with Evaluator(spec) as evaluator:
        scores = evaluator.evaluate()
        learned = {x.name for x in evaluator.priors.executors}
    return {
        "index": index,
        "novelty": str(run_cfg.novelty),
        "phase": phase,
        "evaluated_on": str(on) if on else "none",
        "selection": selection,
        "success_rate": scores.success_rate,
        "operator_success_rate": scores.operator_success_rate,
        "steps": "",
        "library_size": len(run_cfg.prior_executors),
        "executors": ";".join(f"{name}:{n}" for name, n in scores.executors if name in learned),
    }


def _trained_row(
    index: int, novelty: NoveltySpec, summary: dict[str, Any], library_size: int
) -> dict[str, Any]:
    """The adaptation run's last evaluation (the harness's: told the novelty, the repair alone)."""
    return {
        "index": index,
        "novelty": str(novelty),
        "phase": "post_training",
        "evaluated_on": str(novelty),
        "selection": "label",
        "success_rate": summary["success_post"],
        "operator_success_rate": "",
        "steps": summary["steps"],
        "library_size": library_size,
        "executors": "",
    }


def _read_rows(out: Path) -> list[dict[str, Any]]:
    p = out / "sequence.csv"
    if not p.exists():
        return []
    with open(p) as f:
        # rows written before the selection column were all of the label rule
        return [
            {**r, "index": int(r["index"]), "selection": r.get("selection") or "label"}
            for r in csv.DictReader(f)
        ]


def _write(out: Path, rows: list[dict[str, Any]]) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=SEQUENCE_COLUMNS, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow(r)
    atomic_write_text(out / "sequence.csv", buf.getvalue())
